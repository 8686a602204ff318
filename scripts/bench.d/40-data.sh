# Issue 5: PSD + one-third-octave RMS of 24 h of 500 sa/s triaxial data
# (43.2 M samples per axis, a temporary PAD file), then a 1 h slice beside
# scipy.signal.welch on the same file (read with numpy, same nfft/overlap,
# band sums in numpy): records/s and the ratio.
echo "== PSD + OTO: 24 h at 500 sa/s triaxial, PAD file streamed (nfft 8192, overlap 0.5)"
"$BUILD/bench_psd_oto" 24 | sed 's/^/  /'
D=$(mktemp -d)
"$BUILD/bench_psd_oto" 1 "$D/slice" >"$D/c.txt"
echo "== same pipeline on a 1 h slice (1.8 M records), beside scipy"
sed 's/^/  /' "$D/c.txt"
if /usr/bin/python3 -c 'import scipy.signal' 2>/dev/null; then
    /usr/bin/python3 - "$D/slice" "${MGI_SRC:-.}/data/iss-requirement-oto.csv" >"$D/p.txt" <<'PY'
import sys, time, numpy as np
from scipy.signal import welch
path, bands = sys.argv[1], np.loadtxt(sys.argv[2], delimiter=",", skiprows=1)
best = 1e30
for _ in range(3):
    t0 = time.perf_counter()
    d = np.fromfile(path, dtype="<f4").reshape(-1, 4).astype(float)
    f, p = welch(d[:, 1:].T, 500.0, window="hann", nperseg=8192, noverlap=4096,
                 detrend="constant", scaling="density")
    s = p.sum(axis=0); df = f[1]
    rms = [np.sqrt(s[(f >= lo) & (f < hi)].sum() * df) for lo, _, hi, _ in bands]
    best = min(best, time.perf_counter() - t0)
print("scipy_records_per_s %.6g" % (d.shape[0] / best))
print("scipy_loudest_band_rms_g %.4g" % max(rms))
PY
    sed 's/^/  /' "$D/p.txt"
    awk '$1 == "mgiso_records_per_s" { c = $2 } $1 == "scipy_records_per_s" { s = $2 }
         END { printf "  ratio mgiso/scipy (records/s, file read included in both) = %.2fx\n", c / s }' \
        "$D/c.txt" "$D/p.txt"
else
    echo "  scipy absent (Debian python3-scipy): no peer ratio this run"
fi
rm -rf "$D"
