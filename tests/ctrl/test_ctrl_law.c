/* The eq. (19) axis law: each term against hand calculation, the
 * feedforward making the damping act on inertial velocity (physical
 * check), clamps with anti-windup, shaping, input faults. */
#include "ctrl_test.h"

#include "mgiso/ctrl_law.h"

#define FS 5000.0

static mgi_axis_law_params params(double k, double c, double ki)
{
    mgi_axis_law_params p;
    mgi_axis_law_default(&p);
    p.fs_hz = (mgi_real)FS;
    p.gains.k_n_per_m = (mgi_real)k;
    p.gains.c_ns_per_m = (mgi_real)c;
    p.gains.ki_n_per_ms = (mgi_real)ki;
    return p;
}

static void step(mgi_axis_law *s, double r, double ab, double ap, mgi_axis_law_out *o)
{
    mgi_axis_law_in in = { (mgi_real)r, (mgi_real)ab, (mgi_real)ap, 0 };
    mgi_axis_law_step(s, &in, o);
}

static void test_modal_gains(void **st)
{
    (void)st;
    mgi_axis_gains g;
    assert_int_equal(mgi_axis_gains_modal(10, MGI_R(0.5), MGI_R(0.7), MGI_R(0.05), &g),
                     MGI_CTRL_OK);
    double wn = 2.0 * TEST_PI * 0.5;
    assert_close((double)g.k_n_per_m, 10.0 * wn * wn, TOL(1e-14, 1e-6), 0.0); /* 98.696 N/m */
    assert_close((double)g.c_ns_per_m, 2.0 * 0.7 * wn * 10.0, TOL(1e-14, 1e-6), 0.0);
    assert_close((double)g.ki_n_per_ms, 10.0 * wn * wn * 2.0 * TEST_PI * 0.05, TOL(1e-14, 1e-6),
                 0.0);
    assert_close((double)g.ff_gain, 1.0, 0.0, 0.0);
    assert_int_equal(mgi_axis_gains_modal(0, 1, 1, 0, &g), MGI_CTRL_ARGUMENT_ERROR);
    assert_int_equal(mgi_axis_gains_modal(1, 1, -1, 0, &g), MGI_CTRL_ARGUMENT_ERROR);
    assert_int_equal(mgi_axis_gains_modal(1, (mgi_real)NAN, 1, 0, &g), MGI_CTRL_NANINF);
}

/* Constant r: P = -K r, no derivative kick, I = -Ki r n / fs exactly.
 * A ramp r = v t: D -> -c v. Two blocks each. */
static void test_pid_terms(void **st)
{
    (void)st;
    mgi_axis_law s;
    mgi_axis_law_params p = params(1000.0, 50.0, 200.0);
    assert_int_equal(mgi_axis_law_init(&s, &p), MGI_CTRL_OK);
    mgi_axis_law_out o;
    for (int n = 1; n <= 300; n++) {
        step(&s, 1e-3, 0, 0, &o);
        assert_close((double)o.p_n, -1.0, TOL(1e-15, 1e-6), 0.0);
        assert_close((double)o.d_n, 0.0, 0.0, TOL(1e-15, 1e-9));
        assert_close((double)o.i_n, -200.0 * 1e-3 * n / FS, TOL(1e-12, 1e-4), 0.0);
    }
    for (int n = 301; n <= 1000; n++)
        step(&s, 1e-3, 0, 0, &o);
    assert_close((double)o.i_n, -200.0 * 1e-3 * 1000 / FS, TOL(1e-12, 1e-4), 0.0);
    assert_close((double)o.force_n, -1.0 - 0.04, TOL(1e-12, 1e-5), 0.0);
    p = params(0.0, 50.0, 0.0);
    assert_int_equal(mgi_axis_law_init(&s, &p), MGI_CTRL_OK);
    for (int n = 0; n < 500; n++)
        step(&s, 2e-3 * n / FS, 0, 0, &o);
    for (int n = 500; n < 1000; n++)
        step(&s, 2e-3 * n / FS, 0, 0, &o);
    assert_close((double)o.d_n, -50.0 * 2e-3, TOL(1e-9, 1e-3), 0.0);
}

/* Eq. (19): c (x' - u') + c u' = c x'. A payload fixed in inertial space
 * (x = 0) over a base moving u = U sin(w t) sees r = -u and a_b = -w^2 U
 * sin(w t): the damping and feedforward terms must cancel, leaving only the
 * filters' residual c U |D(jW) + w^2 L(jW) P(jW)| with D = wd jW/(jW + wd),
 * the feedforward's low-pass P = wd/(jW + wd) and L = 1/(jW + wl) at the
 * Tustin frequency W: about c U wl, the leak's share. Without feedforward
 * the damping force is the full c w U. */
static double residual(double ff, double f_hz, double *expect)
{
    double c = 40.0, U = 1e-3, w = 2.0 * TEST_PI * f_hz, fd = 500.0, fl = 0.01;
    mgi_axis_law_params p = params(0.0, c, 0.0);
    p.gains.ff_gain = (mgi_real)ff;
    p.deriv_hz = (mgi_real)fd;
    p.leak_hz = (mgi_real)fl;
    mgi_axis_law s;
    assert_int_equal(mgi_axis_law_init(&s, &p), MGI_CTRL_OK);
    mgi_axis_law_out o;
    enum { SETTLE = 1000000, N = 50000 }; /* 200 s settle (leak tau 16 s), 10 s fit */
    static double y[N];
    for (long n = 0; n < SETTLE + N; n++) {
        double t = (double)n / FS;
        step(&s, -U * sin(w * t), -w * w * U * sin(w * t), 0, &o);
        if (n >= SETTLE)
            y[n - SETTLE] = (double)(o.d_n + o.ff_n);
    }
    double W = 2.0 * FS * tan(w / FS / 2.0), wd = 2.0 * TEST_PI * fd, wl = 2.0 * TEST_PI * fl;
    double complex D = wd * I * W / (I * W + wd), L = 1.0 / (I * W + wl);
    double complex P = wd / (I * W + wd);
    *expect = c * U * cabs(D + ff * w * w * L * P);
    return cabs(ctest_fit(y, N, SETTLE, w / FS));
}

static void test_feedforward_inertial_damping(void **st)
{
    (void)st;
    double expect, full = 40.0 * 2.0 * TEST_PI * 5.0 * 1e-3;
    double r_ff = residual(1.0, 5.0, &expect);
    assert_close(r_ff, expect, 0.05, TOL(0.0, 2e-4 * full));
    assert_true(r_ff < 0.003 * full); /* c U wl / (c w U) = 0.2 % */
    double r_no = residual(0.0, 5.0, &expect);
    assert_close(r_no, expect, TOL(1e-3, 2e-3), 0.0);
    assert_close(r_no, full, 0.01, 0.0);
}

/* Appendix C payload terms: -G_v v_p - G_a a_p. */
static void test_payload_feedback(void **st)
{
    (void)st;
    mgi_axis_law_params p = params(0, 0, 0);
    p.gains.ga_ns2_per_m = MGI_R(3.0);
    p.gains.gv_ns_per_m = MGI_R(7.0);
    p.leak_hz = MGI_R(0.001);
    mgi_axis_law s;
    assert_int_equal(mgi_axis_law_init(&s, &p), MGI_CTRL_OK);
    assert_false(s.use_rel);
    assert_false(s.use_base);
    assert_true(s.use_payload);
    mgi_axis_law_out o;
    /* a_p = 0.2 m/s^2 for 0.1 s: v_p ~ 0.02 m/s (leak tau 160 s). */
    for (int n = 0; n < 500; n++)
        step(&s, (mgi_real)NAN, (mgi_real)NAN, 0.2, &o); /* unused inputs: no fault */
    assert_int_equal(o.flags, 0);
    assert_close((double)o.payload_vel_mps, 0.2 * 0.1, 2e-3, 0.0);
    assert_close((double)o.payload_n, -3.0 * 0.2 - 7.0 * (double)o.payload_vel_mps,
                 TOL(1e-12, 1e-6), 0.0);
}

/* The clamp bounds the output; meanwhile the integrator may not wind up,
 * so it leaves the clamp within a few samples of the error reversing. */
static void test_clamp_antiwindup(void **st)
{
    (void)st;
    mgi_axis_law_params p = params(100.0, 0.0, 5000.0);
    p.force_min_n = MGI_R(-1.0);
    p.force_max_n = MGI_R(1.0);
    mgi_axis_law s;
    assert_int_equal(mgi_axis_law_init(&s, &p), MGI_CTRL_OK);
    mgi_axis_law_out o;
    for (int n = 0; n < 20000; n++) /* 4 s at r = -5 mm: wants +0.5 N + integral */
        step(&s, -5e-3, 0, 0, &o);
    assert_close((double)o.force_n, 1.0, 0.0, 0.0);
    assert_true(o.flags & MGI_FAULT_FORCE_SAT);
    assert_true(o.flags & MGI_FAULT_INTEGRATOR_SAT);
    /* Frozen from the first clamped sample on: i_n stays near 0.5 N
     * (the clamp is hit once P + I > 1 N), not 5000 * 5e-3 * 4 = 100 N. */
    assert_true(o.i_n < 0.6);
    int n_out = 0;
    do {
        step(&s, 5e-3, 0, 0, &o);
        n_out++;
    } while (o.force_n > 0.99 && n_out < 100000);
    assert_true(n_out < 200); /* a windup of 100 N would take > 0.8 s = 4000 samples */
}

/* A notch in the shaping chain removes a 50 Hz line from the command. */
static void test_shaping_notch(void **st)
{
    (void)st;
    mgi_axis_law_params p = params(1000.0, 0, 0);
    p.n_shaping = 1;
    assert_int_equal(mgi_biquad_notch(50, 2, (mgi_real)FS, &p.shaping[0]), MGI_CTRL_OK);
    mgi_axis_law s;
    assert_int_equal(mgi_axis_law_init(&s, &p), MGI_CTRL_OK);
    mgi_axis_law_out o;
    double peak = 0.0;
    for (int n = 0; n < 20000; n++) {
        step(&s, 1e-3 * sin(2.0 * TEST_PI * 50.0 * n / FS), 0, 0, &o);
        if (n > 10000)
            peak = fmax(peak, fabs((double)o.force_n));
    }
    assert_true(peak < TOL(1e-6, 1e-4)); /* unshaped: 1 N */
}

/* A NaN/Inf used input: held, flagged, the output stays finite and equals
 * a twin fed the last good values. */
static void test_input_faults(void **st)
{
    (void)st;
    mgi_axis_law_params p = params(500.0, 20.0, 100.0);
    mgi_axis_law s, twin;
    assert_int_equal(mgi_axis_law_init(&s, &p), MGI_CTRL_OK);
    assert_int_equal(mgi_axis_law_init(&twin, &p), MGI_CTRL_OK);
    mgi_axis_law_out o, ot;
    double last_r = 0, last_a = 0;
    for (int n = 0; n < 2000; n++) {
        double r = 1e-3 * sin(0.003 * n), a = 0.1 * cos(0.002 * n);
        bool bad = n >= 700 && n < 760;
        step(&s, bad ? NAN : r, bad ? INFINITY : a, 0, &o);
        if (!bad) {
            last_r = r;
            last_a = a;
        }
        step(&twin, last_r, last_a, 0, &ot);
        assert_true(isfinite((double)o.force_n));
        assert_true((double)o.force_n == (double)ot.force_n);
        uint32_t want = bad ? (MGI_FAULT_GAP_NANINF | MGI_FAULT_BASE_NANINF) : 0u;
        assert_int_equal(o.flags, want);
    }
}

static void test_rejects(void **st)
{
    (void)st;
    mgi_axis_law s;
    mgi_axis_law_params p = params(-1, 0, 0);
    assert_int_equal(mgi_axis_law_init(&s, &p), MGI_CTRL_ARGUMENT_ERROR);
    p = params(1, 0, 0);
    p.leak_hz = 0;
    assert_int_equal(mgi_axis_law_init(&s, &p), MGI_CTRL_ARGUMENT_ERROR);
    p = params(1, 0, 0);
    p.deriv_hz = 2500;
    assert_int_equal(mgi_axis_law_init(&s, &p), MGI_CTRL_ARGUMENT_ERROR);
    p = params(1, 0, 0);
    p.force_min_n = 1;
    p.force_max_n = 1;
    assert_int_equal(mgi_axis_law_init(&s, &p), MGI_CTRL_ARGUMENT_ERROR);
    p = params(1, 0, 0);
    p.n_shaping = MGI_AXIS_MAX_SHAPING + 1;
    assert_int_equal(mgi_axis_law_init(&s, &p), MGI_CTRL_ARGUMENT_ERROR);
    p = params(1, (double)NAN, 0);
    assert_int_equal(mgi_axis_law_init(&s, &p), MGI_CTRL_NANINF);
    p = params(1, 0, 0);
    p.fs_hz = 0;
    assert_int_equal(mgi_axis_law_init(&s, &p), MGI_CTRL_ARGUMENT_ERROR);
    const char *why = NULL;
    p = params(1, 0, 0);
    p.gains.gv_ns_per_m = -2;
    assert_int_equal(mgi_axis_law_check(&p, &why), MGI_CTRL_ARGUMENT_ERROR);
    assert_string_equal(why, "gains.gv_ns_per_m must be finite and >= 0");
    p = params(1, 0, 0);
    p.integral_max_n = 0;
    assert_int_equal(mgi_axis_law_check(&p, &why), MGI_CTRL_ARGUMENT_ERROR);
    assert_string_equal(why, "integral_max_n must be > 0 (INFINITY allowed, not NaN)");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_modal_gains),
        cmocka_unit_test(test_pid_terms),
        cmocka_unit_test(test_feedforward_inertial_damping),
        cmocka_unit_test(test_payload_feedback),
        cmocka_unit_test(test_clamp_antiwindup),
        cmocka_unit_test(test_shaping_notch),
        cmocka_unit_test(test_input_faults),
        cmocka_unit_test(test_rejects),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
