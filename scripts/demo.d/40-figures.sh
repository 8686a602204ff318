# Issue 2: the paper's figure families (TP-2984 figs. 4, 5, 7, 8, 14-19) and
# a short table of what each isolator does at a few frequency ratios.
echo "== TP-2984 figure families -> $OUT/fig*.png"
Z="0.05,0.1,0.3,0.7,1.0"
fig() { name=$1; shift; "$M" response "$@" --plot "$OUT/$name.png" >/dev/null; }
fig fig04-relative-transmissibility    --model relative --zeta $Z
fig fig05-inertial-velocity-transmissibility --model inertial-velocity --zeta $Z
fig fig07-relative-effectiveness       --model relative --quantity effectiveness --zeta $Z
fig fig08-inertial-velocity-effectiveness --model inertial-velocity --quantity effectiveness --zeta $Z
fig fig15-inertial-acceleration        --model inertial-acceleration --beta 0,0.5,1,2,5
fig fig16-inertial-acceleration-velocity --model inertial-acceleration-velocity --zeta 0.1,0.7 --beta 0,1,4
fig fig18-inertial-acceleration-effectiveness --model inertial-acceleration --quantity effectiveness --beta 0,0.5,1,2,5
fig fig19-inertial-acceleration-velocity-effectiveness --model inertial-acceleration-velocity --quantity effectiveness --zeta 0.1,0.7 --beta 0,1,4
fig feedforward-imperfect --model feedforward --fn 0.1 --zeta 0.7 --ff-highpass-hz 0.001 --ff-scale-error 0.01 --f-min 1e-4 --f-max 100
fig relative-magnet --model relative-magnet
echo
echo "Transmissibility |X/U| (zeta 0.7 where damped; feedforward: 1% scale error)"
printf "  %-32s %10s %10s %10s %10s\n" model "f/fn=0.5" "f/fn=1" "f/fn=10" "f/fn=100"
for m in passive relative inertial-velocity inertial-acceleration-velocity feedforward; do
    extra=""
    [ $m = feedforward ] && extra="--ff-scale-error 0.01"
    [ $m = inertial-acceleration-velocity ] && extra="--beta 1"
    row=""
    for r in 0.5 1 10 100; do
        v=$("$M" response --model $m --zeta 0.7 $extra --f-min $r --f-max $(awk -v r=$r "BEGIN{print 2*r}") --points 2 \
            | awk -F, 'NR == 2 {printf "%.3g", $5}')
        row="$row $(printf '%10s' "$v")"
    done
    printf "  %-32s%s\n" "$m" "$row"
done
echo
