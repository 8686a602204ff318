# Issue 2: frequency response of inertial-acceleration-velocity, 10^6 points,
# beside scipy.signal.freqs on the same transfer function.
N=1000000
echo "== frequency response: inertial-acceleration-velocity, $N points (fn 1, zeta 0.1, beta 0.5)"
C=$("$BUILD/bench_freqresp" $N 2>/dev/null)
echo "$C" | sed 's/^/  /'
PEER=""
if /usr/bin/python3 -c 'import scipy.signal' 2>/dev/null; then
    PEER=$(/usr/bin/python3 - $N <<'PY'
import sys, time, numpy as np
from scipy.signal import freqs
n = int(sys.argv[1]); wn = 2*np.pi; z = 0.1; beta = 0.5
b = [wn**2]; a = [1 + beta, 2*z*wn, wn**2]
w = np.logspace(np.log10(2*np.pi*0.01), np.log10(2*np.pi*100), n)
best = best_mp = 1e30
for _ in range(7):
    t0 = time.perf_counter(); _, h = freqs(b, a, worN=w); t1 = time.perf_counter()
    m = np.abs(h); p = np.unwrap(np.angle(h)) * 180 / np.pi; t2 = time.perf_counter()
    best = min(best, t1 - t0); best_mp = min(best_mp, t2 - t0)
print("scipy_freqs_points_per_s %.6g" % (n / best))
print("scipy_freqs_mag_phase_points_per_s %.6g" % (n / best_mp))
PY
)
    echo "$PEER" | sed 's/^/  /'
    c=$(echo "$C" | awk '/mgiso_complex/ {print $2}')
    cmp=$(echo "$C" | awk '/mgiso_mag_phase/ {print $2}')
    s=$(echo "$PEER" | awk '$1 == "scipy_freqs_points_per_s" {print $2}')
    smp=$(echo "$PEER" | awk '$1 == "scipy_freqs_mag_phase_points_per_s" {print $2}')
    awk -v c="$c" -v s="$s" -v cmp="$cmp" -v smp="$smp" 'BEGIN {
        printf "  ratio complex H(jw): mgiso/scipy = %.1fx (target >= 10x)\n", c / s
        printf "  ratio with magnitude + unwrapped phase: mgiso/scipy = %.1fx\n", cmp / smp }'
else
    echo "  scipy absent (Debian python3-scipy): no peer ratio this run"
fi
