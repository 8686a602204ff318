/* Transfer functions: arithmetic, evaluation, phase unwrapping, poles. */
#include "test_util.h"

#include <complex.h>

#include "mgiso/tf.h"

/* Evaluation by the defining sum, a second method beside Horner. */
static double complex eval_by_sum(const mgi_poly *p, double complex s)
{
    double complex acc = 0.0;
    for (int i = 0; i <= p->deg; i++)
        acc += p->c[i] * cpow(s, i);
    return acc;
}

static void test_poly_mul_add(void **state)
{
    (void)state;
    const double a[] = { 1, 2 }, b[] = { 3, 0, 1 }; /* (1 + 2s)(3 + s^2) */
    mgi_poly pa = mgi_poly_make(2, a), pb = mgi_poly_make(3, b), r;
    assert_int_equal(mgi_poly_mul(&pa, &pb, &r), MGI_OK);
    assert_int_equal(r.deg, 3);
    assert_close(r.c[0], 3, 0, 0);
    assert_close(r.c[1], 6, 0, 0);
    assert_close(r.c[2], 1, 0, 0);
    assert_close(r.c[3], 2, 0, 0);
    assert_int_equal(mgi_poly_add(&pa, &pb, &r), MGI_OK);
    assert_int_equal(r.deg, 2);
    assert_close(r.c[0], 4, 0, 0);
    assert_close(r.c[1], 2, 0, 0);
    const double neg[] = { 0, 0, -1 }; /* cancelling the top term trims it */
    mgi_poly pn = mgi_poly_make(3, neg);
    mgi_poly_add(&pb, &pn, &r);
    assert_int_equal(r.deg, 0);
    /* Degree overflow is refused, not truncated. */
    double big[MGI_TF_MAX_DEG + 1];
    for (int i = 0; i <= MGI_TF_MAX_DEG; i++)
        big[i] = 1.0;
    mgi_poly pbig = mgi_poly_make(MGI_TF_MAX_DEG + 1, big);
    assert_int_equal(mgi_poly_mul(&pbig, &pa, &r), MGI_EINVAL);
}

static void test_eval_matches_sum(void **state)
{
    (void)state;
    const double c[] = { 2.5, -1.0, 0.3, 4.0, -0.7, 0.01 };
    for (int deg = 0; deg < 6; deg++) {
        mgi_poly p = mgi_poly_make((size_t)deg + 1, c);
        for (double w = 1e-3; w < 1e3; w *= 1.7) {
            double complex ref = eval_by_sum(&p, CMPLX(0.0, w));
            double complex h = mgi_poly_eval(&p, CMPLX(0.0, w));
            assert_close(cabs(h - ref), 0.0, 0, 1e-12 * cabs(ref) + 1e-300);
            /* The real-arithmetic j w path of the tf evaluator. */
            const double one = 1.0;
            mgi_poly u = mgi_poly_make(1, &one);
            mgi_tf t = mgi_tf_make(&p, &u);
            double complex e = mgi_tf_eval_jw(&t, w);
            assert_close(cabs(e - ref), 0.0, 0, 1e-12 * cabs(ref) + 1e-300);
        }
    }
}

static void test_batch_eval_every_degree(void **state)
{
    (void)state;
    double c[MGI_TF_MAX_DEG + 2];
    for (int i = 0; i <= MGI_TF_MAX_DEG + 1; i++)
        c[i] = 1.0 + 0.37 * i - 0.05 * i * i;
    enum { N = 300 };
    double w[N];
    double complex h[N];
    mgi_logspace(1e-2, 1e2, N, w);
    for (int dn = 0; dn <= MGI_TF_MAX_DEG; dn++)
        for (int dd = 0; dd <= MGI_TF_MAX_DEG; dd += 3) {
            mgi_poly num = mgi_poly_make((size_t)dn + 1, c), den = mgi_poly_make((size_t)dd + 1, c + 1);
            mgi_tf t = mgi_tf_make(&num, &den);
            mgi_tf_eval_jw_many(&t, w, N, h);
            for (int i = 0; i < N; i++) {
                double complex ref = eval_by_sum(&num, CMPLX(0, w[i])) / eval_by_sum(&den, CMPLX(0, w[i]));
                assert_close(cabs(h[i] - ref), 0.0, 0, 1e-12 * cabs(ref));
            }
        }
}

static void test_phase_unwrap(void **state)
{
    (void)state;
    /* 1/(s+1)^5: the phase runs continuously from 0 to -450 degrees. */
    const double one = 1.0, lin[] = { 1, 1 };
    mgi_poly num = mgi_poly_make(1, &one), den = mgi_poly_make(2, lin), l = den;
    for (int i = 0; i < 4; i++)
        mgi_poly_mul(&den, &l, &den);
    mgi_tf t = mgi_tf_make(&num, &den);
    enum { N = 2000 };
    double w[N], mag[N], ph[N];
    mgi_logspace(1e-3, 1e4, N, w);
    mgi_tf_freqresp(&t, w, N, mag, ph);
    for (int i = 0; i < N; i++) {
        const double ref = -5.0 * atan(w[i]) * 180.0 / 3.14159265358979323846;
        assert_close(ph[i], ref, 1e-12, 1e-10);
        assert_close(mag[i], pow(1.0 + w[i] * w[i], -2.5), 1e-12, 0);
    }
}

static void test_roots_and_stability(void **state)
{
    (void)state;
    /* (s+1)(s+2)(s^2+2s+5): roots -1, -2, -1 +- 2j. */
    const double a[] = { 1, 1 }, b[] = { 2, 1 }, q[] = { 5, 2, 1 };
    mgi_poly pa = mgi_poly_make(2, a), pb = mgi_poly_make(2, b), pq = mgi_poly_make(3, q), p;
    mgi_poly_mul(&pa, &pb, &p);
    mgi_poly_mul(&p, &pq, &p);
    double complex r[MGI_TF_MAX_DEG];
    size_t n = 0;
    assert_int_equal(mgi_poly_roots(&p, r, &n, NULL), MGI_OK);
    assert_int_equal(n, 4);
    const double complex want[] = { -1, -2, CMPLX(-1, 2), CMPLX(-1, -2) };
    for (int k = 0; k < 4; k++) {
        double best = INFINITY;
        for (size_t i = 0; i < n; i++)
            best = fmin(best, cabs(r[i] - want[k]));
        assert_true(best < 1e-10);
    }
    const double one = 1.0;
    mgi_poly u = mgi_poly_make(1, &one);
    mgi_tf t = mgi_tf_make(&u, &p);
    assert_true(mgi_tf_is_stable(&t));
    /* s^2 + 4 (undamped) and s^2 - s + 1 (unstable) are not stable. */
    const double und[] = { 4, 0, 1 }, uns[] = { 1, -1, 1 };
    mgi_poly pu = mgi_poly_make(3, und), px = mgi_poly_make(3, uns);
    t = mgi_tf_make(&u, &pu);
    assert_false(mgi_tf_is_stable(&t));
    t = mgi_tf_make(&u, &px);
    assert_false(mgi_tf_is_stable(&t));
}

/* Routh-Hurwitz for a quartic, an independent stability test. */
static bool hurwitz4(const double *a)
{
    for (int i = 0; i < 5; i++)
        if (!(a[i] > 0))
            return false;
    const double a4 = a[4], a3 = a[3], a2 = a[2], a1 = a[1], a0 = a[0];
    return a3 * a2 > a4 * a1 && a3 * a2 * a1 > a4 * a1 * a1 + a3 * a3 * a0;
}

static void test_stability_vs_routh(void **state)
{
    (void)state;
    unsigned seed = 12345u;
    int agree = 0, stable = 0;
    for (int k = 0; k < 2000; k++) {
        double a[5];
        for (int i = 0; i < 5; i++) {
            seed = seed * 1103515245u + 12345u;
            a[i] = 0.05 + 2.0 * (double)((seed >> 8) & 0xffff) / 65536.0;
        }
        const double one = 1.0;
        mgi_poly u = mgi_poly_make(1, &one), d = mgi_poly_make(5, a);
        mgi_tf t = mgi_tf_make(&u, &d);
        bool s = mgi_tf_is_stable(&t);
        agree += s == hurwitz4(a);
        stable += s;
    }
    assert_int_equal(agree, 2000);
    assert_true(stable > 100 && stable < 1900); /* both outcomes exercised */
}

static void test_logspace(void **state)
{
    (void)state;
    double v[5];
    mgi_logspace(0.01, 100.0, 5, v);
    const double want[] = { 0.01, 0.1, 1, 10, 100 };
    for (int i = 0; i < 5; i++)
        assert_close(v[i], want[i], 1e-15, 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_poly_mul_add),     cmocka_unit_test(test_eval_matches_sum),
        cmocka_unit_test(test_batch_eval_every_degree), cmocka_unit_test(test_phase_unwrap),     cmocka_unit_test(test_roots_and_stability),
        cmocka_unit_test(test_stability_vs_routh), cmocka_unit_test(test_logspace),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
