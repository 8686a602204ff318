# Demo part of the simulator (sourced by scripts/demo with $M and $OUT):
# the Table I mix on the eq. (19) isolator in the time domain, and a
# stepped-sine identification of the Lorentz loop over its analytic curve.
"$M" simulate examples/shuttle-mix.cfg --out "$OUT/shuttle-mix" --decimate 10 --plot --quiet
echo "demo: $OUT/shuttle-mix/{timeseries.csv,summary.json,timeseries.png}"
"$M" identify examples/lorentz-1dof.cfg --plot "$OUT/identify-lorentz.png" \
    >"$OUT/identify-lorentz.csv"
echo "demo: $OUT/identify-lorentz.{csv,png}"
