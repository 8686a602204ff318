#!/bin/sh
# src/ctrl is the flight code: it may include only <stdint.h> <stddef.h>
# <stdbool.h> <math.h> and mgiso/ctrl_*.h, its built libraries may call
# nothing but a few libm functions (no malloc, no stdio), and they hold no
# writable globals.
set -eu
src=${MGI_SRC:?MGI_SRC unset}
bin=${MGI_BIN:?MGI_BIN unset}
allowed='^[[:space:]]*#[[:space:]]*include[[:space:]]*(<(stdint|stddef|stdbool|math)\.h>|"mgiso/ctrl_[a-z0-9_]+\.h")'

# The filter must catch a forbidden line, or this test proves nothing.
if printf '#include <stdio.h>\n' | grep -qE "$allowed"; then
    echo "self-check: the include filter accepts <stdio.h>"; exit 1
fi

files=$(ls "$src"/src/ctrl/*.c "$src"/include/mgiso/ctrl_*.h)
[ -n "$files" ] || { echo "no controller sources found"; exit 1; }
bad=$(grep -nE '^[[:space:]]*#[[:space:]]*include' $files | sed 's/^[^:]*:[0-9]*://' |
      grep -vE "$allowed" || true)
if [ -n "$bad" ]; then
    echo "forbidden include in the controller core:"; echo "$bad"; exit 1
fi

# Undefined symbols of each core library, less what it defines itself and
# the sanitizer runtime, must be libm.
libm='^(sqrt|sqrtf|tan|fabs|fabsf)$'
for prec in double float; do
    lib="$bin/libmgiso_ctrl_$prec.a"
    [ -f "$lib" ] || { echo "missing $lib"; exit 1; }
    nm --defined-only "$lib" | awk 'NF == 3 { print $3 }' | sort -u >"$bin/ctrl_def.$$"
    calls=$(nm -u "$lib" | awk 'NF >= 2 { print $2 }' | sort -u |
            comm -23 - "$bin/ctrl_def.$$" |
            grep -vE '^(__asan|__ubsan|__sanitizer|_GLOBAL_OFFSET_TABLE_)' || true)
    rm -f "$bin/ctrl_def.$$"
    extra=$(printf '%s\n' $calls | grep -vE "$libm" | grep -v '^$' || true)
    if [ -n "$extra" ]; then
        echo "$lib calls outside libm:"; echo "$extra"; exit 1
    fi
    if ! nm -u "$lib" | grep -q __asan; then
        data=$(nm --defined-only "$lib" | awk 'NF == 3 && $2 ~ /^[BbDdCcGgSsVv]$/ { print $3 }')
        if [ -n "$data" ]; then
            echo "$lib has writable globals:"; echo "$data"; exit 1
        fi
    fi
done
echo "controller core: includes, calls and globals OK"
