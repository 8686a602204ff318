# Issue 4: the 6-DOF prototype lifts off in 1 g, then isolates in orbit;
# a 6x6 transmissibility of the orbit configuration. Sourced by scripts/demo
# with $M (the mgiso binary) and $OUT (the output folder).
echo "== 6-DOF prototype (TP-2984 fig. 9) -> $OUT/six-*"
if ! "$M" simulate examples/lab-liftoff.cfg --duration 0.01 --quiet >/dev/null 2>&1; then
    echo "  skipped: this mgiso's simulate has no 6-DOF path yet (hook: src/cli/six_cmd.h)"
else
    mkdir -p "$OUT/six-liftoff" "$OUT/six-orbit"
    "$M" simulate examples/lab-liftoff.cfg --out "$OUT/six-liftoff" --plot --decimate 10 2>&1 \
        | sed 's/^/  /'
    "$M" simulate examples/orbit-shuttle.cfg --out "$OUT/six-orbit" --decimate 50 2>&1 \
        | sed 's/^/  /'
    "$M" identify examples/orbit-shuttle.cfg --f-min 0.1 --f-max 20 --points 8 \
        --plot "$OUT/six-transmissibility.png" > "$OUT/six-transmissibility.csv"
    awk -F, 'NR > 1 && $2 != $3 && $4 > m[$2] { m[$2] = $4; o[$2] = $3; f[$2] = $1 }
             NR > 1 && $2 == $3 && $1 + 0 > 4.9 && $1 + 0 < 5.1 { d[$2] = $4 }
             END { printf "  6x6 transmissibility (orbit, coupled), largest cross term per input:\n";
                   n = split("x y z rx ry rz", k, " ");
                   for (i = 1; i <= n; i++)
                       printf "    %-2s -> %-2s %.2g at %.3g Hz\n", k[i], o[k[i]], m[k[i]], f[k[i]] }' \
        "$OUT/six-transmissibility.csv"
    echo "  plots: $OUT/six-liftoff/gaps.png (lift-off gaps), $OUT/six-transmissibility.png"
fi
echo
