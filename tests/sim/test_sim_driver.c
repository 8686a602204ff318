/* The simulation engine against independent references: GSL's adaptive
 * rk8pd on the same sampled loop, RK4's order of convergence, the
 * zero-order hold and delay by hand, determinism for a seed. */
#include "test_util.h"

#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>

#include "mgiso/scenario.h"
#include "mgiso/sim_axis.h"
#include "mgiso/sim_driver.h"

/* A forced, damped oscillator y'' + 2 z w y' + w^2 y = u + sin(3 t). */
typedef struct {
    double u;
} osc;

static int osc_f(double t, const double *y, double *dy, void *p)
{
    const osc *o = p;
    const double w = 2.0, z = 0.1;
    dy[0] = y[1];
    dy[1] = -w * w * y[0] - 2.0 * z * w * y[1] + o->u + sin(3.0 * t);
    return 0;
}

static int osc_gsl(double t, const double y[], double dy[], void *p)
{
    return osc_f(t, y, dy, p) ? GSL_EBADFUNC : GSL_SUCCESS;
}

/* A sampled PD law on the measured state. */
static double law(double t, const double *y)
{
    return -3.0 * y[0] - 1.0 * y[1] + 0.5 * cos(t);
}

typedef struct {
    int calls;
} loop_ctx;

static int control(void *ctx, double t, const double *y, double *u)
{
    ((loop_ctx *)ctx)->calls++;
    u[0] = law(t, y);
    return 0;
}

/* The same sampled loop integrated period by period with rk8pd. */
static void reference(double rate, int n, double *y)
{
    osc o = { 0 };
    gsl_odeiv2_system sys = { osc_gsl, NULL, 2, &o };
    gsl_odeiv2_driver *d = gsl_odeiv2_driver_alloc_y_new(&sys, gsl_odeiv2_step_rk8pd, 1e-6,
                                                         1e-13, 1e-13);
    double t = 0.0;
    for (int k = 0; k < n; k++) {
        o.u = law(t, y);
        const double t1 = (k + 1) / rate;
        assert_int_equal(gsl_odeiv2_driver_apply(d, &t, t1, y), GSL_SUCCESS);
        gsl_odeiv2_driver_reset(d);
    }
    gsl_odeiv2_driver_free(d);
}

static void run_driver(double rate, unsigned sub, int n, double *y_out)
{
    osc o = { 0 };
    loop_ctx lc = { 0 };
    const mgi_sim_system sys = { osc_f, 2, &o };
    const mgi_sim_loop loop = { control, NULL, &lc };
    const mgi_sim_driver_config cfg = { rate, sub, false, 1, &o.u };
    const double y0[2] = { 1.0, 0.0 };
    mgi_sim_driver d;
    assert_int_equal(mgi_sim_driver_alloc(&d, &sys, mgi_sim_rk4, &loop, &cfg, y0, NULL), MGI_OK);
    assert_int_equal(mgi_sim_driver_run(&d, (uint64_t)n), 0);
    assert_int_equal(lc.calls, n);
    memcpy(y_out, d.y, 2 * sizeof *y_out);
    mgi_sim_driver_free(&d);
}

static void test_rk4_vs_rk8pd(void **state)
{
    (void)state;
    double ref[2] = { 1.0, 0.0 }, y[2];
    reference(100.0, 1000, ref); /* 10 s at 100 Hz */
    run_driver(100.0, 4, 1000, y);
    assert_close(y[0], ref[0], 0.0, 1e-9);
    assert_close(y[1], ref[1], 0.0, 1e-9);
}

static void test_rk4_order(void **state)
{
    (void)state;
    double ref[2] = { 1.0, 0.0 }, y1[2], y2[2];
    reference(10.0, 100, ref);
    run_driver(10.0, 1, 100, y1);
    run_driver(10.0, 2, 100, y2);
    const double e1 = fabs(y1[0] - ref[0]), e2 = fabs(y2[0] - ref[0]);
    /* Fourth order: halving h divides the global error by about 16. */
    assert_true(e1 / e2 > 12.0 && e1 / e2 < 20.0);
}

/* y' = u: y at each tick is the sum of the held commands times T. */
static int integ_f(double t, const double *y, double *dy, void *p)
{
    (void)t;
    (void)y;
    dy[0] = *(const double *)p;
    return 0;
}

static int tick_cmd(void *ctx, double t, const double *y, double *u)
{
    (void)y;
    (void)ctx;
    u[0] = 1.0 + t * 10.0; /* 1, 2, 3, ... at 10 Hz */
    return 0;
}

static void test_hold_and_delay(void **state)
{
    (void)state;
    for (int delay = 0; delay <= 1; delay++) {
        double u = 0.0;
        const mgi_sim_system sys = { integ_f, 1, &u };
        const mgi_sim_loop loop = { tick_cmd, NULL, NULL };
        const mgi_sim_driver_config cfg = { 10.0, 3, delay != 0, 1, &u };
        const double y0 = 0.0;
        mgi_sim_driver d;
        assert_int_equal(mgi_sim_driver_alloc(&d, &sys, mgi_sim_rk4, &loop, &cfg, &y0, NULL), 0);
        assert_int_equal(mgi_sim_driver_run(&d, 5), 0);
        /* Held 1..5 -> (1+2+3+4+5) T; delayed 0..4 -> (0+1+2+3+4) T. */
        assert_close(d.y[0], delay ? 1.0 : 1.5, 1e-12, 1e-15);
        assert_close(mgi_sim_driver_time(&d), 0.5, 1e-15, 0.0);
        mgi_sim_driver_free(&d);
    }
}

static void test_bad_config(void **state)
{
    (void)state;
    double u = 0.0;
    const mgi_sim_system sys = { integ_f, 1, &u };
    const mgi_sim_loop loop = { tick_cmd, NULL, NULL };
    mgi_sim_driver_config cfg = { 0.0, 1, false, 1, &u };
    mgi_sim_driver d;
    mgi_error err;
    const double y0 = 0.0;
    assert_int_equal(mgi_sim_driver_alloc(&d, &sys, mgi_sim_rk4, &loop, &cfg, &y0, &err),
                     MGI_EINVAL);
    assert_non_null(strstr(err.msg, "rate"));
    cfg.rate_hz = 10.0;
    cfg.substeps = 0;
    assert_int_equal(mgi_sim_driver_alloc(&d, &sys, mgi_sim_rk4, &loop, &cfg, &y0, &err),
                     MGI_EINVAL);
    assert_non_null(strstr(err.msg, "substeps"));
}

static double run_summary(const char *cfg, unsigned long seed)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/examples/%s", mgi_test_src(), cfg);
    mgi_scenario_opts o = { true, seed, true, 6.0 };
    mgi_axis_setup s;
    mgi_axis_sim sim;
    assert_int_equal(mgi_scenario_load(path, &o, &s, NULL), MGI_OK);
    assert_int_equal(mgi_axis_sim_init(&sim, &s, NULL), MGI_OK);
    assert_int_equal(mgi_axis_sim_run(&sim, mgi_axis_sim_total_steps(&sim)), 0);
    const double r = mgi_axis_stats_payload_rms(&sim.stats);
    mgi_axis_sim_free(&sim);
    mgi_axis_setup_free(&s);
    return r;
}

static void test_deterministic(void **state)
{
    (void)state;
    /* Sensor noise and the random crew motion both depend on the seed. */
    const double a = run_summary("shuttle-mix.cfg", 7), b = run_summary("shuttle-mix.cfg", 7);
    const double c = run_summary("shuttle-mix.cfg", 8);
    assert_true(a == b);
    assert_true(a != c);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_rk4_vs_rk8pd),   cmocka_unit_test(test_rk4_order),
        cmocka_unit_test(test_hold_and_delay), cmocka_unit_test(test_bad_config),
        cmocka_unit_test(test_deterministic),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
