/* Step time of the 1-DOF controller core (ns per step).
 *
 * Two configurations: the eq. (19) law alone (mgi_axis_law_step: PD with
 * filtered derivative, integral, base-velocity feedforward) and the whole
 * controller (mgi_axis_ctrl_step: sensor guards, law, exact push-pull
 * magnet inversion with current and slew limits). Inputs come from a
 * precomputed table; results go to a volatile sink; best of 7 runs of
 * 2 000 000 steps. Built in double (bench_ctrl_step) and, through
 * tests/ctrl/extra.cmake, in float (bench_ctrl_step_float).
 *
 * Output, one line per configuration:
 *   ctrl_step <precision> <config> <ns_per_step>
 */
#include <math.h>
#include <stdio.h>
#include <time.h>

#include "mgiso/ctrl_axis.h"

#define N_TABLE 4096
#define N_STEPS 2000000L
#define N_RUNS 7

#if defined(MGI_CTRL_FLOAT) && MGI_CTRL_FLOAT
#define PREC "float"
#else
#define PREC "double"
#endif

static mgi_real gap[N_TABLE], acc[N_TABLE];
static volatile double sink;

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static void fill_inputs(void)
{
    for (int i = 0; i < N_TABLE; i++) {
        double t = i / 5000.0;
        gap[i] = (mgi_real)(0.003175 + 1e-4 * sin(2.0 * 3.14159265 * 3.0 * t));
        acc[i] = (mgi_real)(0.02 * sin(2.0 * 3.14159265 * 17.0 * t));
    }
}

static int params(mgi_axis_ctrl_params *p)
{
    mgi_axis_ctrl_default(p);
    p->gap_nominal_m = (mgi_real)0.003175;
    p->gap_sign = -1;
    if (mgi_axis_gains_modal(10, (mgi_real)0.5, (mgi_real)0.7, (mgi_real)0.05, &p->law.gains))
        return 1;
    p->act.kind = MGI_ACT_MAGNET_PAIR;
    p->act.kappa_n_m2_per_a2 = (mgi_real)2.8025e-4;
    p->act.bias_current_a = 2;
    p->act.gap0_m = (mgi_real)0.003175;
    p->act.min_gap_m = (mgi_real)0.0005;
    p->act.current_max_a = 6;
    p->act.slew_a_per_s = 5000;
    return 0;
}

static double run_law(mgi_axis_law *law)
{
    mgi_axis_law_out o;
    mgi_axis_law_in in = { 0, 0, 0, 0 };
    double acc_sum = 0.0, t0 = now_s();
    for (long n = 0; n < N_STEPS; n++) {
        in.rel_m = gap[n & (N_TABLE - 1)] - (mgi_real)0.003175;
        in.base_accel_mps2 = acc[n & (N_TABLE - 1)];
        mgi_axis_law_step(law, &in, &o);
        acc_sum += (double)o.force_n;
    }
    double dt = now_s() - t0;
    sink = acc_sum;
    return dt;
}

static double run_ctrl(mgi_axis_ctrl *c)
{
    mgi_axis_ctrl_out o;
    mgi_axis_ctrl_in in = { 0, 0, 0 };
    double acc_sum = 0.0, t0 = now_s();
    for (long n = 0; n < N_STEPS; n++) {
        in.gap_m = gap[n & (N_TABLE - 1)];
        in.base_accel_mps2 = acc[n & (N_TABLE - 1)];
        mgi_axis_ctrl_step(c, &in, &o);
        acc_sum += (double)o.current_a[0];
    }
    double dt = now_s() - t0;
    sink = acc_sum;
    return dt;
}

int main(void)
{
    static mgi_axis_ctrl c;
    static mgi_axis_law law;
    mgi_axis_ctrl_params p;
    fill_inputs();
    if (params(&p) || mgi_axis_ctrl_init(&c, &p) != MGI_CTRL_OK ||
        mgi_axis_law_init(&law, &c.p.law) != MGI_CTRL_OK) {
        fprintf(stderr, "bench_ctrl_step: controller init failed\n");
        return 1;
    }
    double best_law = INFINITY, best_ctrl = INFINITY;
    for (int r = 0; r < N_RUNS; r++) {
        best_law = fmin(best_law, run_law(&law));
        best_ctrl = fmin(best_ctrl, run_ctrl(&c));
    }
    printf("ctrl_step %s law %.2f\n", PREC, 1e9 * best_law / (double)N_STEPS);
    printf("ctrl_step %s axis_ctrl %.2f\n", PREC, 1e9 * best_ctrl / (double)N_STEPS);
    return 0;
}
