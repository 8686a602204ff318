/* 6-DOF layouts: geometry by hand, the span check, NNLS. */
#include "test_util.h"

#include <string.h>

#include "mgiso/six_layout.h"

static void make(mgi_six_layout_kind k, mgi_six_layout *l)
{
    mgi_six_geometry g;
    mgi_error err;
    mgi_six_geometry_default(&g);
    assert_int_equal(mgi_six_layout_make(k, &g, l, &err), MGI_OK);
}

static const double down[3] = { 0, 0, -1 };

static void prototype9_geometry(void **state)
{
    (void)state;
    mgi_six_layout l;
    make(MGI_SIX_PROTOTYPE_9, &l);
    assert_int_equal(l.n_magnets, 9);
    assert_int_equal(l.n_sites, 3);
    /* kappa = F h^2 / i^2 = 444.822 * 0.003175^2 / 16 (hand) */
    assert_close(l.mag[0].kappa_n_m2_per_a2, 444.822 * 0.003175 * 0.003175 / 16.0, 1e-12, 0);
    for (size_t s = 0; s < 3; s++) { /* 120 deg apart at 0.25 m, 0.05 m below the CG */
        double r = hypot(l.site[s].pos_m[0], l.site[s].pos_m[1]);
        assert_close(r, 0.25, 1e-12, 0);
        assert_close(l.site[s].pos_m[2], -0.05, 1e-12, 0);
        const double *a = l.site[s].pos_m, *b = l.site[(s + 1) % 3].pos_m;
        double cosang = (a[0] * b[0] + a[1] * b[1]) / (0.25 * 0.25);
        assert_close(cosang, -0.5, 1e-12, 1e-12);
    }
    /* inertia of a thin regular hexagon, circumradius 0.3 m, 20 kg:
     * Izz = 5/12 m a^2 = 0.75, Ixx = Iyy = 0.375 */
    assert_close(l.inertia_kg_m2[2][2], 0.75, 1e-12, 0);
    assert_close(l.inertia_kg_m2[0][0], 0.375, 1e-12, 0);
}

/* The six horizontal pulls alone must give +/-Fx, +/-Fy, +/-Mz. */
static void horizontal_pulls_span(void **state)
{
    (void)state;
    mgi_six_layout l;
    make(MGI_SIX_PROTOTYPE_9, &l);
    double a[3 * 6], x[6], w[6];
    size_t n = 0;
    for (size_t j = 0; j < l.n_magnets; j++) {
        if (fabs(l.mag[j].dir[2]) > 0.5)
            continue;
        mgi_six_magnet_wrench(&l.mag[j], w);
        a[0 * 6 + n] = w[0], a[1 * 6 + n] = w[1], a[2 * 6 + n] = w[5];
        n++;
    }
    assert_int_equal(n, 6);
    for (int k = 0; k < 3; k++)
        for (int sg = -1; sg <= 1; sg += 2) {
            double b[3] = { 0, 0, 0 };
            b[k] = sg;
            assert_true(mgi_six_nnls(a, 3, 6, b, x) < 1e-9);
        }
    /* Hand: pure +Fx = 1 N needs net tangential pulls (-2/3, 1/3, 1/3) N
     * at the sites on +y, 210 deg and 330 deg (sum of -sin th f = 1,
     * cos th f balanced, R sum f = 0). */
    double b[3] = { 1, 0, 0 };
    mgi_six_nnls(a, 3, 6, b, x);
    double net[3] = { x[0] - x[1], x[2] - x[3], x[4] - x[5] };
    assert_close(net[0], -2.0 / 3.0, 1e-9, 1e-9);
    assert_close(net[1], 1.0 / 3.0, 1e-9, 1e-9);
    assert_close(net[2], 1.0 / 3.0, 1e-9, 1e-9);
}

static void span_check(void **state)
{
    (void)state;
    mgi_six_layout l9, l12;
    mgi_error err;
    make(MGI_SIX_PROTOTYPE_9, &l9);
    make(MGI_SIX_PUSH_PULL_12, &l12);
    assert_int_equal(mgi_six_layout_check(&l9, down, &err), MGI_OK);
    assert_int_equal(mgi_six_layout_check(&l12, NULL, &err), MGI_OK);
    /* In orbit nothing pulls prototype-9 down. */
    assert_int_equal(mgi_six_layout_check(&l9, NULL, &err), MGI_EINVAL);
    assert_non_null(strstr(err.msg, "-Fz"));
    assert_non_null(strstr(err.msg, "prototype-9"));
}

static void missing_direction_named(void **state)
{
    (void)state;
    mgi_six_layout l;
    mgi_error err;
    make(MGI_SIX_PROTOTYPE_9, &l);
    /* Drop every "tangential -" magnet: no site can pull along -t. The
     * three +t pulls still span Fx, Fy but all give +Mz: -Mz is missing. */
    size_t n = 0;
    for (size_t j = 0; j < l.n_magnets; j++)
        if (j % 3 != 2)
            l.mag[n++] = l.mag[j];
    l.n_magnets = n;
    assert_int_equal(mgi_six_layout_check(&l, down, &err), MGI_EINVAL);
    assert_non_null(strstr(err.msg, "-Mz"));
    /* Only vertical magnets: no horizontal force at all. */
    make(MGI_SIX_PUSH_PULL_12, &l);
    n = 0;
    for (size_t j = 0; j < l.n_magnets; j++)
        if (fabs(l.mag[j].dir[2]) > 0.5)
            l.mag[n++] = l.mag[j];
    l.n_magnets = n;
    assert_int_equal(mgi_six_layout_check(&l, down, &err), MGI_EINVAL);
    assert_non_null(strstr(err.msg, "+Fx"));
}

static void ranges_rejected(void **state)
{
    (void)state;
    mgi_six_layout l;
    mgi_error err;
    make(MGI_SIX_PROTOTYPE_9, &l);
    l.stroke_m = 0.005; /* below the paper's 0.762 cm */
    assert_int_equal(mgi_six_layout_check(&l, down, &err), MGI_EINVAL);
    assert_non_null(strstr(err.msg, "stroke_m"));
    make(MGI_SIX_PROTOTYPE_9, &l);
    l.mag[4].gap_m = 0.003; /* stops at 3.81 mm would not protect the pole face */
    assert_int_equal(mgi_six_layout_check(&l, down, &err), MGI_EINVAL);
    assert_non_null(strstr(err.msg, "magnet 4"));
    make(MGI_SIX_PROTOTYPE_9, &l);
    l.mag[2].dir[0] += 0.1;
    assert_int_equal(mgi_six_layout_check(&l, down, &err), MGI_EINVAL);
    assert_non_null(strstr(err.msg, "unit"));
}

/* NNLS against a hand case: b = (1, -1) from columns (1,0), (0,1), (-1,-1)
 * is reached with x = (2, 0, 1)? No: (1,0)*a + (-1,-1)*c = (a - c, -c)
 * = (1, -1) gives c = 1, a = 2, residual 0. And (-1, 0) from (1,0), (0,1)
 * alone is out of the cone: best is x = 0, residual 1. */
static void nnls_hand(void **state)
{
    (void)state;
    double a[2 * 3] = { 1, 0, -1, 0, 1, -1 }, b[2] = { 1, -1 }, x[3];
    assert_true(mgi_six_nnls(a, 2, 3, b, x) < 1e-12);
    assert_close(x[0] - x[2], 1.0, 1e-12, 1e-12);
    assert_close(x[1] - x[2], -1.0, 1e-12, 1e-12);
    for (int k = 0; k < 3; k++)
        assert_true(x[k] >= 0);
    double a2[2 * 2] = { 1, 0, 0, 1 }, b2[2] = { -1, 0 };
    assert_close(mgi_six_nnls(a2, 2, 2, b2, x), 1.0, 1e-12, 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(prototype9_geometry), cmocka_unit_test(horizontal_pulls_span),
        cmocka_unit_test(span_check),          cmocka_unit_test(missing_direction_named),
        cmocka_unit_test(ranges_rejected),     cmocka_unit_test(nnls_hand),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
