#!/bin/sh
# A second method: every model's transmissibility from `mgiso response`
# against scipy.signal.freqs on transfer functions written here from the
# equations of motion. Skips (passes) when Debian's python3-scipy is absent.
set -u
M=$1
PY=/usr/bin/python3
$PY -c 'import scipy.signal' 2>/dev/null || { echo "scipy absent: skipped"; exit 0; }
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
"$M" response --model inertial-acceleration-velocity --fn 0.7 --zeta 0.3 --beta 1.5 --points 1000 >"$T/aav.csv" || exit 1
"$M" response --model feedforward --fn 0.2 --zeta 0.7 --ff-scale-error 0.02 --ff-highpass-hz 0.003 --points 1000 >"$T/ff.csv" || exit 1
"$M" response --model relative-magnet --points 1000 >"$T/rm.csv" || exit 1
"$M" response --model relative-magnet --quantity mobility --points 1000 >"$T/rmm.csv" || exit 1
$PY - "$T" <<'PY'
import sys, numpy as np
from scipy.signal import freqs
d = sys.argv[1]
def check(name, b, a):
    x = np.loadtxt(f"{d}/{name}.csv", delimiter=",", skiprows=1)
    _, h = freqs(b, a, worN=2*np.pi*x[:, 0])
    err = np.max(np.abs(x[:, 4] - np.abs(h)) / np.abs(h))
    dph = (x[:, 5] - np.degrees(np.angle(h)) + 180) % 360 - 180
    assert err < 1e-9, (name, err)
    assert np.max(np.abs(dph)) < 1e-6, (name, np.max(np.abs(dph)))
    print(f"{name}: max rel error {err:.2e}, phase {np.max(np.abs(dph)):.2e} deg")
wn = 2*np.pi*0.7; z = 0.3; beta = 1.5
check("aav", [wn**2], [1 + beta, 2*z*wn, wn**2])
# Feedforward, eq. (19) with V = (1+E) s^2 U/(s+wh): polynomials by numpy.
wn = 2*np.pi*0.2; m = 1.0; K = m*wn**2; c = 2*0.7*wn*m; E = 0.02; wh = 2*np.pi*0.003
num = np.polyadd(np.polymul([c, K], [1, wh]), [-c*(1+E), 0, 0])
den = np.polymul([m, c, K], [1, wh])
check("ff", num, den)
# relative-magnet from appendix B, paper magnet at 1 A, default loop.
kappa = 444.822*0.003175**2/16; ib = 1.0; h0 = 0.003175; m = 1.0
ki = 2*kappa*ib/h0**2; kn = 2*kappa*ib**2/h0**3
kp, t1, kg, kr, t2, ka = 1000.0, 5e-5, 0.386, 0.471, 1e-3, 1.0
G = ki*ka*kp
Nc = [(kg + kr)*t2, kg]; Dc = np.polymul([t2, 1], [t1, 1])
den = np.polyadd(np.polymul([m, 0, -kn], Dc), np.multiply(G, Nc))
check("rm", np.polyadd(np.multiply(G, Nc), np.multiply(-kn, Dc)), den)
check("rmm", Dc, den)
PY
