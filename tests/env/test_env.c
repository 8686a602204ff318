/* Disturbance sources: velocity and position are the integrals of the
 * acceleration (checked by numerical differentiation, independent of the
 * closed forms), nothing drifts, levels and bands are the requested ones. */
#include "test_util.h"

#include <string.h>

#include "mgiso/env.h"
#include "mgiso/units.h"

/* v = a', p = v' by central differences at several times. */
static void check_consistent(const mgi_env_source *s, double t0, double t1, double scale)
{
    const double h = 1e-5;
    for (int k = 0; k <= 40; k++) {
        const double t = t0 + (t1 - t0) * k / 40.0;
        double v, p, vm, pm, vp, pp;
        mgi_env_source_eval(s, t, &v, &p);
        const double am = mgi_env_source_eval(s, t - h, &vm, &pm);
        const double ap = mgi_env_source_eval(s, t + h, &vp, &pp);
        (void)am;
        (void)ap;
        assert_close((vp - vm) / (2 * h), mgi_env_source_eval(s, t, NULL, NULL), 1e-4,
                     1e-6 * scale);
        assert_close((pp - pm) / (2 * h), v, 1e-4, 1e-6 * scale);
    }
}

static void test_sine(void **state)
{
    (void)state;
    mgi_env_source s;
    assert_int_equal(mgi_env_sine(&s, 2.0, 3.0, 0.3, NULL), MGI_OK);
    check_consistent(&s, 0.0, 2.0, 2.0);
    /* Zero-mean velocity and position over whole cycles: no drift. */
    double vs = 0.0, ps = 0.0;
    for (int k = 0; k < 3000; k++) {
        double v, p;
        mgi_env_source_eval(&s, k / 3000.0, &v, &p); /* 3 whole cycles */
        vs += v;
        ps += p;
    }
    assert_close(vs / 3000.0, 0.0, 0.0, 1e-12);
    assert_close(ps / 3000.0, 0.0, 0.0, 1e-12);
    /* Cosine phase: zero velocity at t = 0, so switching on is smooth. */
    mgi_env_source c;
    mgi_env_sine(&c, 1.0, 2.0, 0.0, NULL);
    double v0;
    assert_close(mgi_env_source_eval(&c, 0.0, &v0, NULL), 1.0, 1e-15, 0.0);
    assert_close(v0, 0.0, 0.0, 1e-15);
}

static void test_stepped(void **state)
{
    (void)state;
    mgi_env_source s;
    const double f[3] = { 1.0, 2.5, 4.0 };
    assert_int_equal(mgi_env_stepped_sine(&s, 1.0, f, 3, 1.1, NULL), MGI_OK);
    /* Whole cycles: 1.1 s dwell -> 2 cycles at 1 Hz (2 s), 3 at 2.5 Hz. */
    assert_close(s.step_t0[1], 2.0, 1e-12, 0.0);
    assert_close(s.step_t0[2], 2.0 + 3.0 / 2.5, 1e-12, 0.0);
    check_consistent(&s, 0.01, s.step_t0[3] - 0.01, 1.0);
    for (int k = 1; k <= 3; k++) { /* integrals back at zero after each step */
        double v, p;
        mgi_env_source_eval(&s, s.step_t0[k] - 1e-12, &v, &p);
        assert_close(v, 0.0, 0.0, 1e-9);
        assert_close(p, 0.0, 0.0, 1e-9);
    }
}

static void test_random(void **state)
{
    (void)state;
    mgi_env_source a, b, c;
    assert_int_equal(mgi_env_random(&a, 0.02, 5.0, 20.0, 200, 3, NULL), MGI_OK);
    assert_int_equal(mgi_env_random(&b, 0.02, 5.0, 20.0, 200, 3, NULL), MGI_OK);
    assert_int_equal(mgi_env_random(&c, 0.02, 5.0, 20.0, 200, 4, NULL), MGI_OK);
    for (size_t k = 0; k < a.n_comp; k++) {
        const double f = a.comp_w[k] / MGI_TWO_PI;
        assert_true(f >= 5.0 && f <= 20.0);
    }
    double sq = 0.0;
    const int n = 200000; /* 100 s at 2 kHz */
    for (int k = 0; k < n; k++) {
        const double x = mgi_env_source_eval(&a, k / 2000.0, NULL, NULL);
        sq += x * x;
    }
    assert_close(sqrt(sq / n), 0.02, 0.03, 0.0); /* the RMS asked for */
    assert_true(mgi_env_source_eval(&a, 1.234, NULL, NULL) ==
                mgi_env_source_eval(&b, 1.234, NULL, NULL));
    assert_true(mgi_env_source_eval(&a, 1.234, NULL, NULL) !=
                mgi_env_source_eval(&c, 1.234, NULL, NULL));
    check_consistent(&a, 0.0, 1.0, 0.02);
    mgi_env_source_free(&a);
    mgi_env_source_free(&b);
    mgi_env_source_free(&c);
}

static void test_pulse(void **state)
{
    (void)state;
    mgi_env_source s;
    assert_int_equal(mgi_env_pulse(&s, 1e-3, 1.0, 2.0, 10.0, true, NULL), MGI_OK);
    check_consistent(&s, 2.01, 2.99, 1e-3);
    double v, p;
    /* After one pulse: at rest (no net velocity), displaced. */
    mgi_env_source_eval(&s, 5.0, &v, &p);
    assert_close(v, 0.0, 0.0, 1e-15);
    const double d = 1e-3 / (MGI_TWO_PI * 1.0); /* A T / w */
    assert_close(p, d, 1e-12, 0.0);
    /* The alternating second pulse takes the displacement back. */
    mgi_env_source_eval(&s, 15.0, &v, &p);
    assert_close(p, 0.0, 0.0, 1e-15);
    assert_int_equal(mgi_env_pulse(&s, 1e-3, 1.0, 0.0, 0.5, true, NULL), MGI_EINVAL);
}

static void test_record(void **state)
{
    (void)state;
    /* A sampled 0.7 Hz sine plus a bias: the bias must not make v ramp. */
    enum { N = 2001 };
    double t[N], a[N];
    for (int k = 0; k < N; k++) {
        t[k] = k * 0.01;
        a[k] = 0.1 * cos(MGI_TWO_PI * 0.7 * t[k]) + 0.05;
    }
    mgi_env_source s;
    assert_int_equal(mgi_env_record_from(&s, t, a, N, NULL), MGI_OK);
    double vmax = 0.0, pmean = 0.0;
    for (int k = 0; k < N; k++) {
        vmax = fmax(vmax, fabs(s.rec.v[k]));
        pmean += s.rec.p[k] / N;
    }
    /* Without detrending v would reach 0.05 * 20 s = 1 m/s. */
    assert_true(vmax < 0.1 / (MGI_TWO_PI * 0.7) * 1.5);
    assert_close(pmean, 0.0, 0.0, 1e-9);
    /* Exactness of the piecewise integrals: v = p', a = v' between samples. */
    check_consistent(&s, 0.5, 19.5, 0.1);
    mgi_env_source_free(&s);
    const double tb[3] = { 0.0, 1.0, 1.0 }, ab[3] = { 0.0, 0.0, 0.0 };
    mgi_error err;
    assert_int_equal(mgi_env_record_from(&s, tb, ab, 3, &err), MGI_EINVAL);
    assert_non_null(strstr(err.msg, "sample 3"));
}

static void test_record_csv(void **state)
{
    (void)state;
    char path[] = "/tmp/mgi_env_XXXXXX";
    int fd = mkstemp(path);
    assert_true(fd >= 0);
    FILE *f = fdopen(fd, "w");
    fputs("t_s,ax_g,ay_g,az_g\n0,0,1e-3,0\n0.5,0,2e-3,0\n1.0,0,1e-3,0\n", f);
    fclose(f);
    mgi_env_source s;
    assert_int_equal(mgi_env_record_csv(&s, path, 1, NULL), MGI_OK);
    assert_int_equal(s.rec.n, 3);
    /* g to m/s^2 at the edge; the detrend removes a constant only. */
    assert_close(s.rec.a[1] - s.rec.a[0], 1e-3 * MGI_G0_M_S2, 1e-12, 0.0);
    mgi_env_source_free(&s);
    f = fopen(path, "w");
    fputs("t_s,ax_g\n0,0\n0.5,abc\n", f);
    fclose(f);
    mgi_error err;
    assert_int_equal(mgi_env_record_csv(&s, path, 0, &err), MGI_EFORMAT);
    char want[128];
    snprintf(want, sizeof want, "%s:3:", path);
    assert_non_null(strstr(err.msg, want));
    assert_int_equal(mgi_env_record_csv(&s, path, 2, &err), MGI_EFORMAT); /* no az column */
    remove(path);
}

static void test_fill_matches_eval(void **state)
{
    (void)state;
    mgi_env e;
    mgi_env_init(&e);
    mgi_env_source s;
    mgi_env_random(&s, 0.02, 5.0, 20.0, 50, 1, NULL);
    mgi_env_add_base(&e, &s, NULL);
    mgi_env_sine(&s, 0.1, 9.0, 0.2, NULL);
    mgi_env_add_base(&e, &s, NULL);
    mgi_env_pulse(&s, 1.0, 1.0, 0.1, 0.0, false, NULL);
    mgi_env_add_force(&e, &s, NULL);
    double a[1024], f[1024];
    mgi_env_fill(&e, 0, 123.0, 1e-4, 1024, a, f);
    for (int k = 0; k < 1024; k += 37) {
        assert_close(a[k], mgi_env_base_accel(&e, 0, 123.0 + k * 1e-4), 0.0, 1e-12);
        assert_close(f[k], mgi_env_force(&e, 0, 123.0 + k * 1e-4), 0.0, 1e-12);
    }
    mgi_env_free(&e);
}

static void test_table1(void **state)
{
    (void)state;
    /* The paper's Table I levels (g) and frequencies (Hz). */
    static const double level[MGI_TABLE1_COUNT] = { 1e-7, 1e-7, 1e-8, 2e-2, 2e-3, 2e-4, 1e-4, 1e-4 };
    static const double top_hz[MGI_TABLE1_COUNT] = { 1.0 / 5400, 1.0 / 5400, 1.0 / 5400, 9, 20, 17, 1, 1 };
    mgi_table1_opts o;
    mgi_table1_defaults(&o);
    for (int k = 0; k < MGI_TABLE1_COUNT; k++) {
        mgi_env_source s;
        assert_int_equal(mgi_table1_make((mgi_table1_source)k, 1.0, &o, &s, NULL), MGI_OK);
        assert_close(mgi_table1_level_g((mgi_table1_source)k), level[k], 1e-15, 0.0);
        assert_close(s.amp, level[k] * MGI_G0_M_S2, 1e-12, 0.0);
        assert_close(mgi_env_source_max_hz(&s), top_hz[k], 1e-12, 0.0);
        mgi_env_source_free(&s);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_sine),        cmocka_unit_test(test_stepped),
        cmocka_unit_test(test_random),      cmocka_unit_test(test_pulse),
        cmocka_unit_test(test_record),      cmocka_unit_test(test_record_csv),
        cmocka_unit_test(test_fill_matches_eval), cmocka_unit_test(test_table1),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
