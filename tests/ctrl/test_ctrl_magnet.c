/* Magnet law in the core against the hosted plant model (magnet.h):
 * exact inversions round-trip to 1e-12, the push-pull pair's linearization
 * against the paper's B8 with the hand-derived remainder. */
#include "ctrl_test.h"

#include "mgiso/ctrl_magnet.h"
#include "mgiso/magnet.h"

/* The paper's prototype magnet: 444.822 N at 4 A and 0.003175 m. */
static mgi_magnet proto(void)
{
    mgi_magnet m;
    assert_int_equal(mgi_magnet_from_rated(444.822, 4.0, 0.003175, &m, NULL), MGI_OK);
    return m;
}

static void test_single_round_trip(void **st)
{
    (void)st;
    mgi_magnet m = proto();
    mgi_real kappa = (mgi_real)m.kappa_n_m2_per_a2;
    /* The rated point by hand: 4 A. */
    assert_close((double)mgi_ctrl_magnet_current_a(kappa, MGI_R(444.822), MGI_R(0.003175)), 4.0,
                 TOL(1e-14, 1e-6), 0.0);
    for (double f = 0.5; f < 2000.0; f *= 1.7)
        for (double h = 1e-3; h < 1e-2; h *= 1.3) {
            double i = (double)mgi_ctrl_magnet_current_a(kappa, (mgi_real)f, (mgi_real)h);
            assert_close(mgi_magnet_force_n(&m, i, h), f, TOL(1e-12, 3e-7), 0.0);
            assert_close((double)mgi_ctrl_magnet_force_n(kappa, (mgi_real)i, (mgi_real)h),
                         mgi_magnet_force_n(&m, i, h), TOL(1e-14, 3e-7), 0.0);
        }
    assert_true(mgi_ctrl_magnet_current_a(kappa, MGI_R(-1.0), MGI_R(0.003)) == 0);
}

static mgi_ctrl_pair pair_of(const mgi_magnet *m, double ib, double h0)
{
    mgi_ctrl_pair p = { (mgi_real)m->kappa_n_m2_per_a2, (mgi_real)ib, (mgi_real)h0 };
    return p;
}

/* Hosted force of the pair: positive magnet at h0 - x, negative at h0 + x. */
static double hosted_pair(const mgi_magnet *m, double ip, double in, double h0, double x)
{
    return mgi_magnet_force_n(m, ip, h0 - x) - mgi_magnet_force_n(m, in, h0 + x);
}

/* Exact pair inversion: the hosted law gives the commanded force back over
 * the biased range and the one-coil ranges beyond, with coil currents >= 0
 * and i_pos + i_neg = 2 i_b while biased. */
static void test_pair_round_trip(void **st)
{
    (void)st;
    mgi_magnet m = proto();
    double ib = 2.0, h0 = 0.003175, fb = mgi_magnet_force_n(&m, ib, h0);
    mgi_ctrl_pair p = pair_of(&m, ib, h0);
    for (double xr = -0.8; xr <= 0.8; xr += 0.1)
        for (double fr = -6.0; fr <= 6.0; fr += 0.25) {
            double x = xr * h0, f = fr * fb;
            mgi_real ip, in;
            mgi_ctrl_pair_currents(&p, (mgi_real)f, (mgi_real)x, &ip, &in);
            assert_true(ip >= 0 && in >= 0);
            double got = hosted_pair(&m, (double)ip, (double)in, h0, x);
            assert_close(got, f, 0.0, TOL(1e-12, 2e-6) * fmax(fabs(f), fb));
            /* Range ends 4 F(i_b) at each gap; rounding decides right at them. */
            double top = 4.0 * fb * h0 * h0 / ((h0 - x) * (h0 - x));
            double bot = -4.0 * fb * h0 * h0 / ((h0 + x) * (h0 + x));
            if (f < top * (1 - 1e-5) && f > bot * (1 - 1e-5))
                assert_close((double)(ip + in), 2.0 * ib, TOL(1e-12, 1e-6), 0.0);
            else if (f > top * (1 + 1e-5) || f < bot * (1 + 1e-5))
                assert_true(ip == 0 || in == 0);
        }
}

/* At the switch to one coil the currents are continuous. */
static void test_pair_switch_continuous(void **st)
{
    (void)st;
    mgi_magnet m = proto();
    double ib = 1.5, h0 = 0.003, x = 0.4e-3;
    mgi_ctrl_pair p = pair_of(&m, ib, h0);
    double fsw = 4.0 * mgi_magnet_force_n(&m, ib, h0 - x); /* all of 2 i_b in coil + */
    mgi_real a0, a1, b0, b1;
    mgi_ctrl_pair_currents(&p, (mgi_real)(fsw * (1 - 1e-6)), (mgi_real)x, &a0, &a1);
    mgi_ctrl_pair_currents(&p, (mgi_real)(fsw * (1 + 1e-6)), (mgi_real)x, &b0, &b1);
    assert_close((double)a0, (double)b0, TOL(1e-5, 1e-4), 0.0);
    assert_close((double)a1, (double)b1, 0.0, TOL(1e-5, 1e-4) * ib);
    assert_close((double)b0, 2.0 * ib, TOL(1e-5, 1e-4), 0.0);
}

/* B8 per magnet: F ~ F0 (1 + 2 xi + 2 di/ib), xi the gap closure over h0.
 * For the pair (opposed magnets, i_b +- i_c, gaps h0 -+ x) the linear part
 * is k_i i_c + k_neg x with k_i = 4 kappa ib/h0^2, k_neg = 4 kappa ib^2/h0^3,
 * and by hand the even orders cancel: with x = e h0 and i_c = e i_b the
 * remainder is (8 + 12 + 4) e^3 F_b = 24 e^3 F_b. A single magnet keeps
 * its second order: (1 + e)^2/(1 - e)^2 - (1 + 4e) = 8 e^2 + O(e^3). */
static void test_pair_linearization_b8(void **st)
{
    (void)st;
    mgi_magnet m = proto();
    double ib = 2.0, h0 = 0.003175, kappa = m.kappa_n_m2_per_a2;
    double fb = kappa * ib * ib / (h0 * h0);
    double ki = 4.0 * kappa * ib / (h0 * h0), kneg = 4.0 * kappa * ib * ib / (h0 * h0 * h0);
    mgi_ctrl_pair p = pair_of(&m, ib, h0);
    assert_close((double)mgi_ctrl_pair_current_gain(&p), ki, TOL(1e-14, 1e-6), 0.0);
    assert_close((double)mgi_ctrl_pair_neg_stiffness(&p), kneg, TOL(1e-14, 1e-6), 0.0);
    /* Twice the hosted single-magnet constants. */
    assert_close(ki, 2.0 * mgi_magnet_current_gain_n_per_a(&m, ib, h0), 1e-14, 0.0);
    assert_close(kneg, 2.0 * mgi_magnet_negative_stiffness_n_per_m(&m, ib, h0), 1e-14, 0.0);
    for (double e = 0.04; e > 0.005; e /= 2.0) {
        double x = e * h0, ic = e * ib;
        double exact = hosted_pair(&m, ib + ic, ib - ic, h0, x);
        double b8 = fb * (1 + 2 * e + 2 * e) - fb * (1 - 2 * e - 2 * e);
        assert_close(b8, ki * ic + kneg * x, 1e-13, 0.0);
        assert_close(exact - b8, 24.0 * e * e * e * fb, 0.03, 0.0);
        double core = (double)mgi_ctrl_pair_force_n(&p, (mgi_real)(ib + ic), (mgi_real)(ib - ic),
                                                    (mgi_real)x);
        assert_close(core, exact, TOL(1e-13, 1e-6), TOL(0.0, 1e-6 * fb));
        double single = mgi_magnet_force_n(&m, ib + ic, h0 - x);
        assert_close(single - fb * (1 + 2 * e + 2 * e), 8.0 * e * e * fb, 4.0 * e, 0.0);
    }
    /* At x = 0 the pair is exactly linear in i_c: (ib+ic)^2 - (ib-ic)^2 = 4 ib ic. */
    assert_close(hosted_pair(&m, ib + 0.7, ib - 0.7, h0, 0.0), ki * 0.7, 1e-13, 0.0);
}

/* Small signals: the exact inversion's control current tends to the
 * linear (F - k_neg x) / k_i. */
static void test_exact_vs_linear_small(void **st)
{
    (void)st;
    mgi_magnet m = proto();
    double ib = 2.0, h0 = 0.003175;
    mgi_ctrl_pair p = pair_of(&m, ib, h0);
    double ki = (double)mgi_ctrl_pair_current_gain(&p);
    double kneg = (double)mgi_ctrl_pair_neg_stiffness(&p);
    double fb = mgi_magnet_force_n(&m, ib, h0);
    double e = 1e-3, x = e * h0, f = 0.5 * e * fb;
    mgi_real ip, in;
    mgi_ctrl_pair_currents(&p, (mgi_real)f, (mgi_real)x, &ip, &in);
    double ic = 0.5 * ((double)ip - (double)in), lin = (f - kneg * x) / ki;
    assert_close(ic, lin, TOL(1e-5, 2e-3), 0.0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_single_round_trip),
        cmocka_unit_test(test_pair_round_trip),
        cmocka_unit_test(test_pair_switch_continuous),
        cmocka_unit_test(test_pair_linearization_b8),
        cmocka_unit_test(test_exact_vs_linear_small),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
