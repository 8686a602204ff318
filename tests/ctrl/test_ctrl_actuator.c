/* Actuator mapping: Lorentz, push-pull pair and single magnet, exact and
 * linearized, with current and slew limits, against hand calculations and
 * the hosted force law (magnet.h). */
#include "ctrl_test.h"

#include "mgiso/ctrl_actuator.h"
#include "mgiso/magnet.h"

#define FS 5000.0
#define G0 9.80665

static mgi_actuator_params base_params(mgi_act_kind kind, mgi_act_mode mode)
{
    mgi_magnet m;
    assert_int_equal(mgi_magnet_from_rated(444.822, 4.0, 0.003175, &m, NULL), MGI_OK);
    mgi_actuator_params p = { 0 };
    p.kind = kind;
    p.mode = mode;
    p.fs_hz = (mgi_real)FS;
    p.gain_n_per_a = MGI_R(20.0);
    p.kappa_n_m2_per_a2 = (mgi_real)m.kappa_n_m2_per_a2;
    p.bias_current_a = MGI_R(2.0);
    p.gap0_m = MGI_R(0.003175);
    p.min_gap_m = MGI_R(0.0005);
    p.current_max_a = MGI_R(6.0);
    p.slew_a_per_s = MGI_R(0.0);
    return p;
}

static void test_lorentz(void **st)
{
    (void)st;
    mgi_actuator_params p = base_params(MGI_ACT_LORENTZ, MGI_ACT_EXACT);
    mgi_actuator a;
    mgi_actuator_out o;
    assert_int_equal(mgi_actuator_init(&a, &p), MGI_CTRL_OK);
    mgi_actuator_step(&a, MGI_R(50.0), MGI_R(0.0), &o);
    assert_int_equal(o.n_coils, 1);
    assert_close((double)o.current_a[0], 2.5, TOL(1e-15, 1e-7), 0.0);
    assert_close((double)o.force_n, 50.0, TOL(1e-15, 1e-7), 0.0);
    assert_int_equal(o.flags, 0);
    assert_int_equal(o.sat_dir, 0);
    mgi_actuator_step(&a, MGI_R(-500.0), MGI_R(0.0), &o); /* wants -25 A */
    assert_close((double)o.current_a[0], -6.0, 0.0, 0.0);
    assert_int_equal(o.flags, MGI_FAULT_CURRENT_SAT);
    assert_int_equal(o.sat_dir, -1);
    /* Slew 1000 A/s at 5 kHz: 0.2 A per step. */
    p.slew_a_per_s = MGI_R(1000.0);
    assert_int_equal(mgi_actuator_init(&a, &p), MGI_CTRL_OK);
    for (int n = 1; n <= 10; n++) {
        mgi_actuator_step(&a, MGI_R(100.0), MGI_R(0.0), &o); /* wants 5 A */
        assert_close((double)o.current_a[0], 0.2 * n, TOL(1e-12, 1e-5), 0.0);
        assert_int_equal(o.flags, MGI_FAULT_SLEW);
        assert_int_equal(o.sat_dir, 1);
    }
}

/* Exact pair: the hosted law gives the command back at the measured x. */
static void test_pair_exact(void **st)
{
    (void)st;
    mgi_actuator_params p = base_params(MGI_ACT_MAGNET_PAIR, MGI_ACT_EXACT);
    mgi_magnet m = { (double)p.kappa_n_m2_per_a2 };
    mgi_actuator a;
    mgi_actuator_out o;
    assert_int_equal(mgi_actuator_init(&a, &p), MGI_CTRL_OK);
    assert_close((double)a.current_a[0], 2.0, 0.0, 0.0); /* rest: bias on both */
    assert_close((double)a.current_a[1], 2.0, 0.0, 0.0);
    double h0 = (double)p.gap0_m;
    for (double x = -1e-3; x <= 1e-3; x += 2.5e-4)
        for (double f = -300.0; f <= 300.0; f += 75.0) {
            mgi_actuator_step(&a, (mgi_real)f, (mgi_real)x, &o);
            double got = mgi_magnet_force_n(&m, (double)o.current_a[0], h0 - x) -
                         mgi_magnet_force_n(&m, (double)o.current_a[1], h0 + x);
            assert_int_equal(o.n_coils, 2);
            assert_int_equal(o.flags, 0);
            assert_close(got, f, 0.0, TOL(1e-10, 1e-3));
            assert_close((double)o.force_n, f, 0.0, TOL(1e-10, 1e-3));
        }
    /* Beyond 6 A on coil 0 (kappa 36 / h0^2) the force falls short. */
    double f6 = mgi_magnet_force_n(&m, 6.0, h0);
    mgi_actuator_step(&a, (mgi_real)(2.0 * f6), MGI_R(0.0), &o);
    assert_int_equal(o.flags, MGI_FAULT_CURRENT_SAT);
    assert_int_equal(o.sat_dir, 1);
    assert_close((double)o.force_n, f6, TOL(1e-12, 1e-6), 0.0);
    mgi_actuator_step(&a, (mgi_real)(-2.0 * f6), MGI_R(0.0), &o);
    assert_int_equal(o.sat_dir, -1);
    assert_close((double)o.current_a[1], 6.0, 0.0, 0.0);
}

/* Linear pair: i = i_b +- F / k_i with k_i = 4 kappa i_b / h0^2 (hand). */
static void test_pair_linear(void **st)
{
    (void)st;
    mgi_actuator_params p = base_params(MGI_ACT_MAGNET_PAIR, MGI_ACT_LINEAR);
    double kappa = (double)p.kappa_n_m2_per_a2, h0 = (double)p.gap0_m;
    double ki = 4.0 * kappa * 2.0 / (h0 * h0);
    mgi_actuator a;
    mgi_actuator_out o;
    assert_int_equal(mgi_actuator_init(&a, &p), MGI_CTRL_OK);
    mgi_actuator_step(&a, MGI_R(120.0), MGI_R(1e-4), &o);
    assert_close((double)o.current_a[0], 2.0 + 120.0 / ki, TOL(1e-14, 1e-6), 0.0);
    assert_close((double)o.current_a[1], 2.0 - 120.0 / ki, TOL(1e-14, 1e-6), 0.0);
    /* A command past the bias would reverse coil 1: clipped at 0. */
    mgi_actuator_step(&a, (mgi_real)(3.0 * ki), MGI_R(0.0), &o);
    assert_close((double)o.current_a[1], 0.0, 0.0, 0.0);
    assert_true(o.flags & MGI_FAULT_CURRENT_SAT);
}

/* Single magnet levitating 10 kg: i = h0 sqrt(m g / kappa) = 4 sqrt(m g / 444.822)
 * by hand; linear mode around i_b; a pushing command is clipped. */
static void test_single(void **st)
{
    (void)st;
    mgi_actuator_params p = base_params(MGI_ACT_MAGNET_SINGLE, MGI_ACT_EXACT);
    double w = 10.0 * G0, h0 = (double)p.gap0_m;
    p.bias_force_n = (mgi_real)w;
    mgi_actuator a;
    mgi_actuator_out o;
    assert_int_equal(mgi_actuator_init(&a, &p), MGI_CTRL_OK);
    assert_close((double)a.current_a[0], 4.0 * sqrt(w / 444.822), TOL(1e-12, 1e-6), 0.0);
    mgi_actuator_step(&a, MGI_R(0.0), MGI_R(0.0), &o);
    assert_close((double)o.current_a[0], 4.0 * sqrt(w / 444.822), TOL(1e-12, 1e-6), 0.0);
    assert_close((double)o.force_n, w, TOL(1e-12, 1e-6), 0.0);
    /* Payload 0.5 mm up (toward the magnet): gap h0 - 0.5 mm. */
    mgi_actuator_step(&a, MGI_R(20.0), MGI_R(0.5e-3), &o);
    double kappa_rated = 444.822 * h0 * h0 / 16.0;
    assert_close((double)o.current_a[0], (h0 - 0.5e-3) * sqrt((w + 20.0) / kappa_rated),
                 TOL(1e-12, 1e-6), 0.0);
    mgi_actuator_step(&a, (mgi_real)(-2.0 * w), MGI_R(0.0), &o);
    assert_close((double)o.current_a[0], 0.0, 0.0, 0.0);
    assert_int_equal(o.flags, MGI_FAULT_CURRENT_SAT);
    assert_int_equal(o.sat_dir, -1);
    /* Linear: i = i_b + (F_total - F_b) / k_i, F_b = kappa i_b^2/h0^2, k_i = 2 kappa i_b/h0^2. */
    p.mode = MGI_ACT_LINEAR;
    assert_int_equal(mgi_actuator_init(&a, &p), MGI_CTRL_OK);
    double kappa = (double)p.kappa_n_m2_per_a2;
    double fb = kappa * 4.0 / (h0 * h0), ki = 2.0 * kappa * 2.0 / (h0 * h0);
    mgi_actuator_step(&a, MGI_R(15.0), MGI_R(0.0), &o);
    assert_close((double)o.current_a[0], 2.0 + (w + 15.0 - fb) / ki, TOL(1e-13, 1e-6), 0.0);
    /* A gap closed past min_gap: clamped for the inversion, flagged. */
    p.mode = MGI_ACT_EXACT;
    assert_int_equal(mgi_actuator_init(&a, &p), MGI_CTRL_OK);
    mgi_actuator_step(&a, MGI_R(0.0), MGI_R(0.003), &o);
    assert_true(o.flags & MGI_FAULT_GAP_CLAMP);
    assert_close((double)o.current_a[0], 0.0005 * sqrt(w / kappa), TOL(1e-12, 1e-6), 0.0);
}

static void test_rejects(void **st)
{
    (void)st;
    mgi_actuator a;
    mgi_actuator_params p = base_params(MGI_ACT_MAGNET_PAIR, MGI_ACT_EXACT);
    p.min_gap_m = p.gap0_m;
    assert_int_equal(mgi_actuator_init(&a, &p), MGI_CTRL_ARGUMENT_ERROR);
    p = base_params(MGI_ACT_MAGNET_PAIR, MGI_ACT_EXACT);
    p.bias_current_a = MGI_R(7.0);
    assert_int_equal(mgi_actuator_init(&a, &p), MGI_CTRL_ARGUMENT_ERROR);
    p = base_params(MGI_ACT_MAGNET_PAIR, MGI_ACT_EXACT);
    p.kappa_n_m2_per_a2 = (mgi_real)NAN;
    assert_int_equal(mgi_actuator_init(&a, &p), MGI_CTRL_NANINF);
    p = base_params(MGI_ACT_LORENTZ, MGI_ACT_EXACT);
    p.gain_n_per_a = 0;
    assert_int_equal(mgi_actuator_init(&a, &p), MGI_CTRL_ARGUMENT_ERROR);
    p = base_params(MGI_ACT_LORENTZ, MGI_ACT_EXACT);
    p.kind = (mgi_act_kind)7;
    assert_int_equal(mgi_actuator_init(&a, &p), MGI_CTRL_ARGUMENT_ERROR);
    p = base_params(MGI_ACT_LORENTZ, MGI_ACT_EXACT);
    p.slew_a_per_s = -1;
    assert_int_equal(mgi_actuator_init(&a, &p), MGI_CTRL_ARGUMENT_ERROR);
    /* Non-finite command: rest currents, finite. */
    p = base_params(MGI_ACT_MAGNET_PAIR, MGI_ACT_EXACT);
    assert_int_equal(mgi_actuator_init(&a, &p), MGI_CTRL_OK);
    mgi_actuator_out o;
    mgi_actuator_step(&a, (mgi_real)NAN, MGI_R(0.0), &o);
    assert_close((double)o.current_a[0], 2.0, 1e-6, 0.0);
    assert_close((double)o.current_a[1], 2.0, 1e-6, 0.0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_lorentz),
        cmocka_unit_test(test_pair_exact),
        cmocka_unit_test(test_pair_linear),
        cmocka_unit_test(test_single),
        cmocka_unit_test(test_rejects),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
