/* Frequency-response throughput of inertial-acceleration-velocity over 10^6
 * log-spaced frequencies (points/s). Prints one line per variant; the peer
 * (scipy.signal.freqs) runs in scripts/bench.d/10-freqresp.sh. */
#include <complex.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "mgiso/models.h"

static double now_s(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

int main(int argc, char **argv)
{
    const size_t n = argc > 1 ? (size_t)atol(argv[1]) : 1000000;
    const int reps = 7;
    mgi_model_params p;
    mgi_model_params_default(&p);
    p.fn_hz = 1.0;
    p.zeta = 0.1;
    p.beta = 0.5;
    mgi_tf tf;
    if (mgi_model_tf(MGI_MODEL_INERTIAL_ACCELERATION_VELOCITY, MGI_QTY_TRANSMISSIBILITY, &p, &tf,
                     NULL))
        return 1;
    double *w = malloc(n * sizeof *w), *mag = malloc(n * sizeof *mag), *ph = malloc(n * sizeof *ph);
    double complex *h = malloc(n * sizeof *h);
    if (!w || !mag || !ph || !h)
        return 1;
    mgi_logspace(2 * 3.14159265358979 * 0.01, 2 * 3.14159265358979 * 100.0, n, w);

    double best_c = 1e30, best_mp = 1e30, sink = 0;
    for (int r = 0; r < reps; r++) {
        double t0 = now_s();
        mgi_tf_eval_jw_many(&tf, w, n, h);
        double t1 = now_s();
        mgi_tf_freqresp(&tf, w, n, mag, ph);
        double t2 = now_s();
        best_c = t1 - t0 < best_c ? t1 - t0 : best_c;
        best_mp = t2 - t1 < best_mp ? t2 - t1 : best_mp;
        sink += creal(h[n / 2]) + mag[n / 3] + ph[n - 1];
    }
    printf("mgiso_complex_points_per_s %.6g\n", (double)n / best_c);
    printf("mgiso_mag_phase_points_per_s %.6g\n", (double)n / best_mp);
    fprintf(stderr, "(checksum %g)\n", sink);
    free(w);
    free(mag);
    free(ph);
    free(h);
    return 0;
}
