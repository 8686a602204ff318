/* The digital eq. (19) law closes a loop as the continuous theory says.
 *
 * Plant: a free mass m driven by a Lorentz actuator (force held over each
 * period, integrated exactly), base moving u = U (1 - cos w t) (starts at
 * rest). The controller sees r = x - u and the base acceleration. With
 * the leaky base-velocity estimate v = s^2 U/(s + wl), the closed loop is,
 * by hand from m s^2 X = -K (X - U) - c (s X - s U + v):
 *
 *   X/U = (K + c s wl/(s + wl)) / (m s^2 + c s + K)          (feedforward)
 *   X/U = (K + c s) / (m s^2 + c s + K)                      (ff = 0)
 *
 * The measured transmissibility must match within 1 % from 0.1 fn to 20 fn
 * at 5 kHz (the sample rate is 250 times the highest frequency). What is
 * left (0.7 % at 20 fn) is the derivative filter's corner (fs/10) and the
 * zero-order hold; before the feedforward shared the derivative's
 * low-pass, the uncancelled c s^2 U / wd doubled the response at 20 fn. */
#include "ctrl_test.h"

#include "mgiso/ctrl_axis.h"

#define FS 5000.0
#define MASS 10.0

static double transmissibility(double ff, double f_hz, double *model)
{
    mgi_axis_ctrl_params p;
    mgi_axis_ctrl_default(&p);
    p.fs_hz = (mgi_real)FS;
    assert_int_equal(mgi_axis_gains_modal((mgi_real)MASS, 1, MGI_R(0.7), 0, &p.law.gains),
                     MGI_CTRL_OK);
    p.law.gains.ff_gain = (mgi_real)ff;
    p.law.leak_hz = MGI_R(0.01);
    p.act.gain_n_per_a = MGI_R(25.0);
    mgi_axis_ctrl c;
    assert_int_equal(mgi_axis_ctrl_init(&c, &p), MGI_CTRL_OK);
    double w = 2.0 * TEST_PI * f_hz, U = 1e-4, T = 1.0 / FS, x = 0.0, v = 0.0;
    long periods = (long)ceil(20.0 * f_hz) + 10; /* >= 20 s to settle */
    long n_settle = (long)llround(periods * FS / f_hz), n_fit = (long)llround(10.0 * FS / f_hz);
    double complex acc_x = 0.0, acc_u = 0.0;
    mgi_axis_ctrl_out o;
    for (long n = 0; n < n_settle + n_fit; n++) {
        double t = n * T, u = U * (1.0 - cos(w * t)), a = U * w * w * cos(w * t);
        mgi_axis_ctrl_in in = { (mgi_real)(x - u), (mgi_real)a, 0 };
        mgi_axis_ctrl_step(&c, &in, &o);
        double f = (double)o.force_n;
        x += v * T + 0.5 * f / MASS * T * T; /* exact under a held force */
        v += f / MASS * T;
        if (n >= n_settle) {
            acc_x += x * cexp(-I * w * t);
            acc_u += u * cexp(-I * w * t);
        }
    }
    double wn = 2.0 * TEST_PI, k = MASS * wn * wn, cc = 2.0 * 0.7 * wn * MASS;
    double wl = 2.0 * TEST_PI * 0.01;
    double complex s = I * w;
    double complex num = ff != 0.0 ? k + cc * s * wl / (s + wl) : k + cc * s;
    *model = cabs(num / (MASS * s * s + cc * s + k));
    return cabs(acc_x / acc_u);
}

static void test_feedforward_loop(void **st)
{
    (void)st;
    static const double freqs[] = { 0.1, 0.5, 1.0, 2.0, 5.0, 20.0 };
    for (size_t i = 0; i < sizeof freqs / sizeof freqs[0]; i++) {
        double model, got = transmissibility(1.0, freqs[i], &model);
        assert_close(got, model, TOL(0.01, 0.015), 0.0);
    }
}

/* Without feedforward the damping acts on relative velocity: at 20 fn the
 * transmissibility is ~ 2 zeta fn / f = 0.07, not ~ (fn / f)^2 = 0.0025. */
static void test_relative_damping_loop(void **st)
{
    (void)st;
    double model, got = transmissibility(0.0, 20.0, &model);
    assert_close(got, model, TOL(0.01, 0.015), 0.0);
    double model_ff, got_ff = transmissibility(1.0, 20.0, &model_ff);
    assert_true(got > 20.0 * got_ff);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_feedforward_loop),
        cmocka_unit_test(test_relative_damping_loop),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
