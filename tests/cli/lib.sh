# Shared by the CLI shell tests (sourced): a scratch folder, a failure
# count, and the bad-input check of the project's standard: exit 2, nothing
# on stdout, exactly one line on stderr.
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }

bad() {
    "$M" "$@" >"$T/out" 2>"$T/err"
    rc=$?
    [ $rc -eq 2 ] || fail "exit $rc (want 2): $*"
    [ -s "$T/out" ] && fail "stdout not empty: $*"
    [ "$(wc -l <"$T/err")" -eq 1 ] || fail "stderr not one line: $* -> $(cat "$T/err")"
}
