/* One-third-octave bands: the built-in ISS table against the data file and
 * the requirement's stated rule, the band membership rule by hand, table
 * checks, and interval RMS against hand values. */
#include "test_util.h"

#include <string.h>

#include "mgiso/interval_rms.h"
#include "mgiso/oto.h"
#include "mgiso/units.h"

static void test_table_matches_file(void **state)
{
    (void)state;
    char path[1024], line[256];
    snprintf(path, sizeof path, "%s/data/iss-requirement-oto.csv", mgi_test_src());
    FILE *f = fopen(path, "r");
    assert_non_null(f);
    assert_non_null(fgets(line, sizeof line, f));
    assert_string_equal(line, "band_lower_hz,band_center_hz,band_upper_hz,requirement_rms_g\n");
    const mgi_oto_band *b;
    const size_t n = mgi_oto_iss_requirement(&b);
    size_t i = 0;
    double lo, c, hi, g;
    while (fscanf(f, "%lf,%lf,%lf,%lf", &lo, &c, &hi, &g) == 4) {
        assert_true(i < n);
        assert_close(b[i].lower_hz, lo, 1e-15, 0);
        assert_close(b[i].center_hz, c, 1e-15, 0);
        assert_close(b[i].upper_hz, hi, 1e-15, 0);
        assert_close(b[i].limit_m_s2 / MGI_G0_M_S2, g, 1e-15, 0);
        i++;
    }
    fclose(f);
    assert_int_equal(i, n);
    assert_int_equal(n, 46);
    assert_int_equal(mgi_oto_validate(b, n, NULL), MGI_OK);
}

/* 1.8 ug up to 0.1 Hz, 18 ug/Hz x fc to 100 Hz, 1800 ug above. */
static void test_table_follows_rule(void **state)
{
    (void)state;
    const mgi_oto_band *b;
    const size_t n = mgi_oto_iss_requirement(&b);
    for (size_t i = 0; i < n; i++) {
        const double fc = b[i].center_hz, g = b[i].limit_m_s2 / MGI_G0_M_S2;
        const double want = fc <= 0.1 ? 1.8e-6 : fc <= 100.0 ? 18e-6 * fc : 1.8e-3;
        /* Band 101.59 Hz is capped at 1800 ug: 18 ug x 101.59 would exceed it. */
        assert_close(g, fmin(want, 1.8e-3), 1e-3, 0);
        /* Centres are near the geometric mean of the edges. */
        assert_close(fc, sqrt(b[i].lower_hz * b[i].upper_hz), 0.01, 0);
    }
}

static void test_band_rule(void **state)
{
    (void)state;
    double psd[10];
    size_t bins;
    for (int k = 0; k < 10; k++)
        psd[k] = (double)(k + 1); /* bin k at k Hz holds k + 1 */
    /* [2.5, 5): bins 3 and 4 -> sqrt((4 + 5) x 1). */
    assert_close(mgi_oto_band_rms(psd, 10, 1.0, 2.5, 5.0, &bins), 3.0, 1e-15, 0);
    assert_int_equal(bins, 2);
    /* Lower edge inclusive, upper exclusive: [3, 5) -> bins 3, 4. */
    assert_close(mgi_oto_band_rms(psd, 10, 1.0, 3.0, 5.0, &bins), 3.0, 1e-15, 0);
    assert_int_equal(bins, 2);
    /* Upper edge just above a bin takes it: bins 3, 4, 5 -> sqrt(15). */
    assert_close(mgi_oto_band_rms(psd, 10, 1.0, 3.0, 5.0000001, &bins), sqrt(15.0), 1e-15, 0);
    assert_int_equal(bins, 3);
    /* Between bins: empty. */
    assert_close(mgi_oto_band_rms(psd, 10, 1.0, 3.2, 3.9, &bins), 0.0, 0, 0);
    assert_int_equal(bins, 0);
    /* Beyond the last bin: only what exists (bin 9). */
    assert_close(mgi_oto_band_rms(psd, 10, 1.0, 8.5, 100.0, &bins), sqrt(10.0), 1e-15, 0);
    assert_int_equal(bins, 1);
    /* Bin width scales: df 0.1, [0.3, 0.5) holds bins 3 and 4 (0.3 exactly
     * is 3 x 0.1 rounded up, and counts). */
    assert_close(mgi_oto_band_rms(psd, 10, 0.1, 0.3, 0.5, &bins), sqrt(0.9), 1e-14, 0);
    assert_int_equal(bins, 2);
}

static void test_validate(void **state)
{
    (void)state;
    mgi_error err;
    mgi_oto_band b[2] = { { 1.0, 1.1, 1.2, 1e-5 }, { 1.2, 1.3, 1.4, 1e-5 } };
    assert_int_equal(mgi_oto_validate(b, 2, &err), MGI_OK);
    b[1].lower_hz = 1.1;
    assert_int_equal(mgi_oto_validate(b, 2, &err), MGI_EINVAL);
    assert_non_null(strstr(err.msg, "band 2"));
    b[1].lower_hz = 1.2;
    b[0].limit_m_s2 = 0.0;
    assert_int_equal(mgi_oto_validate(b, 2, &err), MGI_EINVAL);
    b[0].limit_m_s2 = 1e-5;
    b[0].center_hz = 2.0;
    assert_int_equal(mgi_oto_validate(b, 2, &err), MGI_EINVAL);
    assert_int_equal(mgi_oto_validate(b, 0, &err), MGI_EINVAL);
}

typedef struct {
    size_t n;
    double rms[8][2];
} rms_log;

static void on_interval(void *ctx, size_t index, const double *rms, size_t nc)
{
    rms_log *l = ctx;
    assert_int_equal(index, l->n);
    assert_int_equal(nc, 2);
    l->rms[l->n][0] = rms[0];
    l->rms[l->n][1] = rms[1];
    l->n++;
}

/* Channel 0: 1e3 bias plus +-a alternating (RMS a exactly); channel 1: a
 * ramp 0..9 in each interval (RMS sqrt(99/12) = sqrt(8.25)). */
static void test_interval_rms(void **state)
{
    (void)state;
    double x[35], y[35];
    for (int i = 0; i < 35; i++) {
        const int interval = i / 10;
        const double a = 1.0 + interval;
        x[i] = 1e3 + (i % 2 ? a : -a);
        y[i] = (double)(i % 10);
    }
    rms_log log = { 0 };
    mgi_interval_rms s;
    mgi_interval_rms_init(&s, 2, 10, on_interval, &log);
    const double *p[2] = { x, y };
    mgi_interval_rms_push(&s, p, 13); /* state carries across calls */
    const double *q[2] = { x + 13, y + 13 };
    mgi_interval_rms_push(&s, q, 22);
    assert_int_equal(log.n, 3); /* the last 5 samples are an incomplete interval */
    for (size_t k = 0; k < 3; k++) {
        assert_close(log.rms[k][0], 1.0 + (double)k, 1e-12, 0);
        assert_close(log.rms[k][1], sqrt(8.25), 1e-12, 0);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_table_matches_file),
        cmocka_unit_test(test_table_follows_rule),
        cmocka_unit_test(test_band_rule),
        cmocka_unit_test(test_validate),
        cmocka_unit_test(test_interval_rms),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
