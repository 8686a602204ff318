/* Closed-loop throughput of examples/lorentz-1dof.cfg: controller steps per
 * second and simulated seconds per wall second. Usage:
 *   bench_sim_lorentz [SCENARIO] [STEPS]   (default the example, 1e6 steps)
 * Prints one line of key=value pairs for scripts/bench.d/30-sim.sh. */
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "mgiso/scenario.h"
#include "mgiso/sim_axis.h"

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

int main(int argc, char **argv)
{
    const char *path = argc > 1 ? argv[1] : "examples/lorentz-1dof.cfg";
    const long steps = argc > 2 ? atol(argv[2]) : 1000000L;
    mgi_axis_setup setup;
    mgi_axis_sim sim;
    mgi_error err;
    if (steps < 1 || mgi_scenario_load(path, NULL, &setup, &err) ||
        mgi_axis_sim_init(&sim, &setup, &err)) {
        fprintf(stderr, "bench_sim_lorentz: %s\n", steps < 1 ? "STEPS must be >= 1" : err.msg);
        return 1;
    }
    double best = 1e300;
    for (int rep = 0; rep < 5; rep++) { /* best of 5: the machine is shared */
        mgi_axis_sim_reset(&sim);
        const double t0 = now_s();
        if (mgi_axis_sim_run(&sim, (uint64_t)steps)) {
            fprintf(stderr, "bench_sim_lorentz: the run failed\n");
            return 1;
        }
        const double dt = now_s() - t0;
        best = dt < best ? dt : best;
    }
    const double rate = setup.sim.rate_hz;
    printf("steps=%ld rate_hz=%g wall_s=%.6f steps_per_s=%.6g realtime=%.6g payload_rms=%.6g\n",
           steps, rate, best, (double)steps / best, (double)steps / rate / best,
           mgi_axis_stats_payload_rms(&sim.stats));
    mgi_axis_sim_free(&sim);
    mgi_axis_setup_free(&setup);
    return 0;
}
