# Closed-loop throughput of examples/lorentz-1dof.cfg (controller at 5 kHz,
# RK4 plant, the digital controller in the loop) beside scipy.signal.lsim
# on the equivalent continuous 2-state system (the loop's transmissibility
# (2 zp wn s + wn^2) / (s^2 + 2 (z + zp) wn s + wn^2), fn 0.5 Hz, zp 0.05,
# z 0.7) over the same number of samples, in the same run.
# Sourced by scripts/bench with $BUILD set. Targets: >= 30x scipy's
# samples/s, >= 2000x real time.
SIM_N=${SIM_N:-1000000}
sim_line=$("$BUILD/bench_sim_lorentz" examples/lorentz-1dof.cfg "$SIM_N") || {
    echo "30-sim: bench_sim_lorentz failed" >&2
    return 1 2>/dev/null || exit 1
}
sim_sps=$(echo "$sim_line" | sed 's/.*steps_per_s=\([^ ]*\).*/\1/')
sim_rt=$(echo "$sim_line" | sed 's/.*realtime=\([^ ]*\).*/\1/')
py_sps=$(/usr/bin/python3 - "$SIM_N" <<'PY'
import sys, time
import numpy as np
from scipy import signal
n = int(sys.argv[1])
fs, fn, zp, z = 5000.0, 0.5, 0.05, 0.7
wn = 2 * np.pi * fn
sys_tf = signal.TransferFunction([2 * zp * wn, wn * wn], [1, 2 * (z + zp) * wn, wn * wn])
t = np.arange(n) / fs
w = 2 * np.pi * 2.0
u = -9.80665e-3 / w**2 * np.cos(w * t)  # base displacement of the 1e-3 g, 2 Hz sine
best = 1e300
for _ in range(3):
    t0 = time.perf_counter()
    signal.lsim(sys_tf, u, t)
    best = min(best, time.perf_counter() - t0)
print(n / best)
PY
) || { echo "30-sim: scipy run failed" >&2; return 1 2>/dev/null || exit 1; }
awk -v s="$sim_sps" -v p="$py_sps" -v rt="$sim_rt" -v n="$SIM_N" 'BEGIN {
    printf "sim  lorentz-1dof closed loop, %d steps at 5 kHz\n", n
    printf "     mgiso       %12.4g controller steps/s, %8.0fx real time (target >= 2000x)\n", s, rt
    printf "     scipy lsim  %12.4g samples/s (continuous 2-state, same samples)\n", p
    printf "     ratio       %12.1fx scipy (target >= 30x)\n", s / p
}'
