/* Drift-free base velocity: the leaky integrator against the closed form
 * V/A = 1/(s + wl) at the Tustin frequency, against the true velocity of
 * a sinusoidal motion, and bounded under an accelerometer bias where a
 * pure integrator would ramp without bound. */
#include "ctrl_test.h"

#include "mgiso/ctrl_velocity.h"

#define FS 5000.0

/* A sinusoidal base motion u = U sin(w t): a = -w^2 U sin, v = w U cos.
 * Above a few leak corners the estimate is the velocity within the
 * closed-form factor jW/(jW + wl) (W = 2 fs tan(w T/2)). Two blocks. */
static void test_sine_velocity(void **st)
{
    (void)st;
    mgi_velocity_est s;
    double fl = 0.01, wl = 2.0 * TEST_PI * fl;
    assert_int_equal(mgi_velocity_est_init(&s, (mgi_real)fl, 0, (mgi_real)FS), MGI_CTRL_OK);
    static const double freqs[] = { 0.5, 2.0, 17.0, 100.0 };
    enum { N = 20000 };
    static double v[N];
    for (size_t j = 0; j < sizeof freqs / sizeof freqs[0]; j++) {
        double w = 2.0 * TEST_PI * freqs[j], U = 1e-3;
        mgi_velocity_est_reset(&s);
        /* Block 1: settle 200 s (the leak's time constant is 16 s). */
        for (long n = 0; n < 1000000; n++)
            mgi_velocity_est_step(&s, (mgi_real)(-w * w * U * sin(w * (double)n / FS)));
        for (size_t i = 0; i < N; i++) {
            double t = (double)(1000000 + i) / FS;
            v[i] = (double)mgi_velocity_est_step(&s, (mgi_real)(-w * w * U * sin(w * t)));
        }
        double wd = w / FS, W = 2.0 * FS * tan(wd / 2.0);
        double complex got = ctest_fit(v, N, 1000000, wd);
        /* a = Re(-w^2 U (-j) e^{jwt}) -> complex amplitude of a is j w^2 U. */
        double complex ref = I * w * w * U / (I * W + wl);
        assert_close(cabs(got - ref), 0.0, 0.0, TOL(1e-6, 1e-3) * cabs(ref));
        /* and it is the true velocity w U to within the leak and warp */
        assert_close(cabs(got), w * U, 2e-3, 0.0);
    }
}

/* An accelerometer bias b: the pure integral would be b t (0.5 m/s after
 * 1000 s for b = 5e-4); the leak holds it at b / wl, the DC block at 0. */
static void test_bias_no_drift(void **st)
{
    (void)st;
    double b = 5e-4, fl = 0.05, wl = 2.0 * TEST_PI * fl;
    mgi_velocity_est leak, blocked;
    assert_int_equal(mgi_velocity_est_init(&leak, (mgi_real)fl, 0, (mgi_real)FS), MGI_CTRL_OK);
    assert_int_equal(mgi_velocity_est_init(&blocked, (mgi_real)fl, MGI_R(0.02), (mgi_real)FS),
                     MGI_CTRL_OK);
    double vl = 0.0, vb = 0.0, vmax = 0.0;
    for (long n = 0; n < 5000000; n++) { /* 1000 s */
        vl = (double)mgi_velocity_est_step(&leak, (mgi_real)b);
        vb = (double)mgi_velocity_est_step(&blocked, (mgi_real)b);
        vmax = fmax(vmax, fabs(vl));
    }
    assert_close(vl, b / wl, TOL(1e-9, 2e-3), 0.0);
    assert_true(vmax <= b / wl * (1.0 + TOL(1e-9, 2e-3)));
    /* Float: the DC block's pole near 1 has a rounding dead band of about
     * ulp(b) / (1 - p), here 2e-3 of b / wl; double leaves nothing. */
    assert_close(vb, 0.0, 0.0, TOL(1e-6, 5e-3) * b / wl);
}

static void test_naninf(void **st)
{
    (void)st;
    mgi_velocity_est s;
    assert_int_equal(mgi_velocity_est_init(&s, MGI_R(0.1), MGI_R(0.05), (mgi_real)FS), MGI_CTRL_OK);
    for (int n = 0; n < 1000; n++) {
        bool bad = n > 500 && n < 520;
        mgi_real v = mgi_velocity_est_step(&s, bad ? (mgi_real)NAN : MGI_R(1.0));
        assert_true(isfinite((double)v));
        assert_int_equal(s.fault, bad);
    }
    assert_int_equal(mgi_velocity_est_init(&s, 0, 0, (mgi_real)FS), MGI_CTRL_ARGUMENT_ERROR);
    assert_int_equal(mgi_velocity_est_init(&s, 1, -1, (mgi_real)FS), MGI_CTRL_ARGUMENT_ERROR);
    assert_int_equal(mgi_velocity_est_init(&s, 1, (mgi_real)NAN, (mgi_real)FS), MGI_CTRL_NANINF);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_sine_velocity),
        cmocka_unit_test(test_bias_no_drift),
        cmocka_unit_test(test_naninf),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
