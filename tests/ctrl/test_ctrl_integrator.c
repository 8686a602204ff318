/* Trapezoidal integrator: hand-calculated ramps, clamp, anti-windup
 * recovery, NaN hold. Runs in two blocks (separate loops on one state). */
#include "ctrl_test.h"

#include "mgiso/ctrl_integrator.h"

#define FS 1000.0

static double run(mgi_integrator *s, double x, int sat, int n)
{
    double y = 0.0;
    for (int i = 0; i < n; i++)
        y = (double)mgi_integrator_step(s, (mgi_real)x, sat);
    return y;
}

/* Constant x: y_n = n g x / fs exactly (the first sample is its own
 * predecessor). A linear input x_n = n: trapezoids are exact,
 * y_n = g (n^2 / 2) / fs. */
static void test_hand_ramps(void **st)
{
    (void)st;
    mgi_integrator s;
    assert_int_equal(mgi_integrator_init(&s, MGI_R(3.0), (mgi_real)FS, -(mgi_real)INFINITY,
                                         (mgi_real)INFINITY, MGI_R(0.0)),
                     MGI_CTRL_OK);
    double y = run(&s, 2.0, 0, 250);
    assert_close(y, 250 * 3.0 * 2.0 / FS, TOL(1e-12, 1e-4), 0.0);
    y = run(&s, 2.0, 0, 750); /* second block */
    assert_close(y, 1000 * 3.0 * 2.0 / FS, TOL(1e-12, 1e-4), 0.0);
    mgi_integrator_reset(&s, MGI_R(0.0));
    for (int n = 0; n <= 400; n++)
        y = (double)mgi_integrator_step(&s, (mgi_real)n, 0);
    assert_close(y, 3.0 * (400.0 * 400.0 / 2.0) / FS, TOL(1e-12, 1e-4), 0.0);
}

/* Clamp holds the output; a reversed input leaves the clamp at once. */
static void test_clamp_and_recovery(void **st)
{
    (void)st;
    mgi_integrator s;
    assert_int_equal(mgi_integrator_init(&s, MGI_R(1.0), (mgi_real)FS, MGI_R(-1.0), MGI_R(1.0),
                                         MGI_R(0.0)),
                     MGI_CTRL_OK);
    assert_close(run(&s, 10.0, 0, 5000), 1.0, 0.0, 0.0);
    assert_true(s.limited);
    /* First reversed sample: the trapezoid still holds half of the last
     * +10, (10 - 1)/2 / fs > 0, so the output stays clamped; from then on
     * each sample takes 1/fs off. No stored excess: no windup. */
    double y = run(&s, -1.0, 0, 1);
    assert_close(y, 1.0, 0.0, 0.0);
    y = run(&s, -1.0, 0, 499);
    assert_close(y, 1.0 - 499.0 / FS, TOL(1e-12, 1e-4), 0.0);
}

/* Anti-windup: while the loop reports saturation the integrator freezes
 * in the pushing direction, so it recovers immediately afterwards; a
 * naive integrator winds up and needs as long to unwind as it was held. */
static void test_antiwindup(void **st)
{
    (void)st;
    mgi_integrator aw, naive;
    mgi_real big = (mgi_real)INFINITY;
    assert_int_equal(mgi_integrator_init(&aw, 1, (mgi_real)FS, -big, big, 0), MGI_CTRL_OK);
    assert_int_equal(mgi_integrator_init(&naive, 1, (mgi_real)FS, -big, big, 0), MGI_CTRL_OK);
    run(&aw, 1.0, 0, 100);
    run(&naive, 1.0, 0, 100); /* both at 0.1 */
    double y_aw = run(&aw, 1.0, +1, 2000);  /* saturated high for 2 s */
    double y_nv = run(&naive, 1.0, 0, 2000);
    assert_close(y_aw, 0.1, TOL(1e-12, 1e-4), 0.0);
    assert_true(aw.limited);
    assert_close(y_nv, 2.1, TOL(1e-12, 1e-4), 0.0);
    /* Decreasing increments are still taken while saturated high. */
    double y = run(&aw, -1.0, +1, 50);
    assert_true(y < 0.1 - 0.04);
    /* Recovery to below zero: tens of samples for aw, seconds for naive. */
    int n_aw = 0, n_nv = 0;
    while (mgi_integrator_step(&aw, -1, 0) > 0 && n_aw < 10000)
        n_aw++;
    while (mgi_integrator_step(&naive, -1, 0) > 0 && n_nv < 10000)
        n_nv++;
    assert_true(n_aw < 60);
    assert_true(n_nv > 2000);
    /* Saturated low: increasing increments still taken, decreasing dropped. */
    mgi_integrator_reset(&aw, MGI_R(0.0));
    assert_close(run(&aw, -1.0, -1, 100), 0.0, 0.0, 0.0);
    assert_true(run(&aw, 1.0, -1, 100) > 0.09);
}

/* Increments far below the resolution of y (1e-9 on 100: half an ulp of
 * 100 is 3.8e-6 in float) still add up: 1e6 of them make 1e-3. */
static void test_small_increments(void **st)
{
    (void)st;
    mgi_integrator s;
    mgi_real big = (mgi_real)INFINITY;
    assert_int_equal(mgi_integrator_init(&s, 1, (mgi_real)FS, -big, big, 100), MGI_CTRL_OK);
    double y = run(&s, 1e-6, 0, 500000);
    y = run(&s, 1e-6, 0, 500000);
    assert_close(y, 100.001, 0.0, TOL(1e-10, 1e-5));
}

static void test_naninf_and_params(void **st)
{
    (void)st;
    mgi_integrator s, twin;
    assert_int_equal(mgi_integrator_init(&s, 2, (mgi_real)FS, -5, 5, 1), MGI_CTRL_OK);
    assert_int_equal(mgi_integrator_init(&twin, 2, (mgi_real)FS, -5, 5, 1), MGI_CTRL_OK);
    assert_close((double)s.y, 1.0, 0.0, 0.0);
    for (int n = 0; n < 200; n++) {
        bool bad = n % 7 == 3;
        mgi_real x = (mgi_real)cos(0.05 * n);
        mgi_real y = mgi_integrator_step(&s, bad ? (mgi_real)NAN : x, 0);
        mgi_real yt = mgi_integrator_step(&twin, bad ? twin.last_x : x, 0);
        assert_true(isfinite((double)y));
        assert_int_equal(s.fault, bad);
        assert_true((double)y == (double)yt);
    }
    assert_true(s.fault_count > 0);
    assert_int_equal(mgi_integrator_init(&s, 1, 0, -1, 1, 0), MGI_CTRL_ARGUMENT_ERROR);
    assert_int_equal(mgi_integrator_init(&s, 1, 10, 1, 1, 1), MGI_CTRL_ARGUMENT_ERROR);
    assert_int_equal(mgi_integrator_init(&s, 1, 10, -1, 1, 2), MGI_CTRL_ARGUMENT_ERROR);
    assert_int_equal(mgi_integrator_init(&s, (mgi_real)NAN, 10, -1, 1, 0), MGI_CTRL_NANINF);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_hand_ramps),
        cmocka_unit_test(test_clamp_and_recovery),
        cmocka_unit_test(test_antiwindup),
        cmocka_unit_test(test_small_increments),
        cmocka_unit_test(test_naninf_and_params),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
