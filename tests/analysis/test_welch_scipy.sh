#!/bin/sh
# mgiso analyze --psd against scipy.signal.welch (the definition the issue
# names) on synthetic records and the real SAMS record. Skips (exit 77)
# when /usr/bin/python3 has no scipy.
set -u
M=$1
S=${MGI_SRC:-.}
PY=/usr/bin/python3
if ! [ -x "$PY" ] || ! "$PY" -c 'import scipy.signal' 2>/dev/null; then
    echo "skip: /usr/bin/python3 without scipy (Debian python3-scipy)"
    exit 77
fi
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
exec "$PY" - "$M" "$S" "$T" <<'PY'
import subprocess, sys
import numpy as np
from scipy.signal import welch

mgiso, src, tmp = sys.argv[1:4]
fails = 0

def mgiso_psd(path, *opts):
    out = subprocess.run([mgiso, "analyze", path, "--psd", *opts], check=True,
                         capture_output=True, text=True).stdout
    return np.loadtxt(out.splitlines()[1:], delimiter=",")

def compare(name, got, x, fs, nfft, overlap):
    global fails
    nover = int(np.floor(nfft * overlap))
    f, p = welch(x, fs, window="hann", nperseg=nfft, noverlap=nover,
                 detrend="constant", scaling="density")
    ref = np.vstack([p, p.sum(axis=0)])
    err_f = np.max(np.abs(got[:, 0] - f))
    # %.9g output: compare to 1e-8 of each channel's peak.
    err = max(np.max(np.abs(got[:, 1 + c] - ref[c])) / np.max(ref[c]) for c in range(4))
    ok = err < 1e-8 and err_f < 1e-6 * f[-1] and got.shape[0] == f.size
    print("%-34s bins %5d  max rel err %.2e  %s" % (name, f.size, err, "ok" if ok else "FAIL"))
    fails += not ok

rng = np.random.default_rng(1)
for fs, n, nfft, overlap in [(100.0, 5000, 256, 0.5), (100.0, 5000, 255, 0.3),
                             (500.0, 20000, 1000, 0.0), (37.5, 3001, 64, 0.9)]:
    t = np.arange(n) / fs
    x = rng.normal(0.0, 1e-5, (3, n)) + 3e-4 * np.sin(2 * np.pi * 3.7 * t) + [[1e-4], [0], [-2e-4]]
    path = "%s/r.csv" % tmp
    np.savetxt(path, np.column_stack([t, x.T]), delimiter=",", fmt="%.17g",
               header="t_s,ax,ay,az", comments="")
    got = mgiso_psd(path, "--units", "g", "--nfft", str(nfft), "--overlap", repr(overlap))
    compare("fs %g nfft %d overlap %g" % (fs, nfft, overlap), got, x, fs, nfft, overlap)

pad = src + "/data/sams/2014_10_22_09_36_36.324-2014_10_22_09_37_35.317.121f03006"
d = np.fromfile(pad, dtype="<f4").reshape(-1, 4).astype(float)
compare("SAMS record, default nfft 2048", mgiso_psd(pad), d[:, 1:].T, 142.0, 2048, 0.5)
sys.exit(1 if fails else 0)
PY
