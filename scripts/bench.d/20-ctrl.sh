# Controller core step time (sourced by scripts/bench with $BUILD set).
# The C step in double and float, beside a per-sample Python/scipy step of
# the same law (scipy.signal.lfilter with carried state, as a Python
# controller would run it) timed in the same run; prints the ratio.
cmake --build "$BUILD" --target bench_ctrl_step bench_ctrl_step_float >/dev/null
echo "== controller step (1-DOF eq. 19 law, 5 kHz) =="
c_out=$("$BUILD/bench_ctrl_step")
echo "$c_out"
"$BUILD/bench_ctrl_step_float"
law_ns=$(echo "$c_out" | awk '$3 == "law" { print $4 }')
py_ns=$(/usr/bin/python3 - <<'PY'
import math, time
import numpy as np
from scipy import signal
fs = 5000.0
m, wn, zeta = 10.0, 2 * math.pi * 0.5, 0.7
K, c, Ki = m * wn * wn, 2 * zeta * wn * m, m * wn * wn * 2 * math.pi * 0.05
wd, wl = 2 * math.pi * fs / 10, 2 * math.pi * 0.01
bd, ad = signal.bilinear([wd, 0], [1, wd], fs)   # filtered derivative
bl, al = signal.bilinear([1], [1, wl], fs)       # leaky integrator
zd, zl = np.zeros(1), np.zeros(1)
n = 20000
r = 1e-4 * np.sin(2 * math.pi * 3 * np.arange(n) / fs)
a = 0.02 * np.sin(2 * math.pi * 17 * np.arange(n) / fs)
best = float("inf")
for _ in range(3):
    integ, t0 = 0.0, time.perf_counter()
    for k in range(n):
        d, zd = signal.lfilter(bd, ad, r[k:k + 1], zi=zd)
        v, zl = signal.lfilter(bl, al, a[k:k + 1], zi=zl)
        integ += -Ki * r[k] / fs
        f = -K * r[k] - c * (d[0] + v[0]) + integ
    best = min(best, time.perf_counter() - t0)
print("%.1f" % (1e9 * best / n))
PY
)
echo "ctrl_step python-scipy law $py_ns"
awk -v c="$law_ns" -v p="$py_ns" 'BEGIN { if (c > 0) printf "ctrl_step ratio: C law step %.0fx faster than the scipy per-sample step\n", p / c }'
