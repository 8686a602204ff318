/* PAD headers and records: the real SAMS record (header fields; per-axis
 * RMS from the PSD against the time domain, with the samples read here
 * independently of the reader), and every malformed file rejected with a
 * message naming the culprit. */
#include "test_util.h"

#include <stdint.h>
#include <string.h>
#include <unistd.h>

#include "mgiso/accel.h"
#include "mgiso/pad.h"
#include "mgiso/units.h"
#include "mgiso/welch.h"

#define SAMS "data/sams/2014_10_22_09_36_36.324-2014_10_22_09_37_35.317.121f03006"

static const char good_header[] =
    "<?xml version=\"1.0\" encoding=\"US-ASCII\"?><sams2_accel>\n"
    "<SensorID>121f03006</SensorID>\n"
    "<TimeZero>2014_10_22_09_36_36.324</TimeZero>\n"
    "<Gain>10.0</Gain>\n"
    "<SampleRate>100.0</SampleRate>\n"
    "<CutoffFreq>6.00</CutoffFreq>\n"
    "<GData file=\"f\" format=\"binary 32 bit IEEE float little endian\"/>\n"
    "<SensorCoordinateSystem name=\"121f03\" r=\"0\" p=\"30.0\" w=\"-90\" x=\"1\" y=\"2\" z=\"3\"/>\n"
    "<DataCoordinateSystem name=\"SSAnalysis\" comment=\"S0\"/>\n"
    "<DataQualityMeasure>Valid</DataQualityMeasure>\n"
    "</sams2_accel>\n";

static char dir[] = "/tmp/mgi_test_pad_XXXXXX";

static int setup(void **state)
{
    (void)state;
    return mkdtemp(dir) ? 0 : -1;
}

static int teardown(void **state)
{
    (void)state;
    char cmd[256];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    return system(cmd);
}

static void sams_path(char *out, size_t cap)
{
    snprintf(out, cap, "%s/" SAMS, mgi_test_src());
}

static void test_real_header(void **state)
{
    (void)state;
    char path[1024];
    sams_path(path, sizeof path - 8);
    strcat(path, ".header");
    mgi_pad_header h;
    mgi_error err;
    assert_int_equal(mgi_pad_header_read(path, &h, &err), MGI_OK);
    assert_string_equal(h.sensor_id, "121f03006");
    assert_string_equal(h.time_zero, "2014_10_22_09_36_36.324");
    assert_close(h.gain, 10.0, 0, 0);
    assert_close(h.sample_rate_hz, 142.0, 0, 0);
    assert_close(h.cutoff_hz, 6.0, 0, 0);
    assert_string_equal(h.data_coords.name, "SSAnalysis");
    assert_string_equal(h.data_coords.comment, "S0, Geom. Ctr. ITA");
    assert_string_equal(h.sensor_coords.name, "121f03");
    assert_close(h.sensor_coords.pitch_deg, 30.0, 0, 0);
    assert_close(h.sensor_coords.yaw_deg, -90.0, 0, 0);
    assert_close(h.sensor_coords.x, 191.54, 0, 0);
    assert_non_null(strstr(h.data_quality, "resampled from 500.00 Hz"));
    assert_non_null(strstr(h.iss_configuration, "ULF7"));
    /* The archive's GData name differs from the file's: kept, not used. */
    assert_string_equal(h.data_file, "2014_10_22_09_36_36.324-2014_10_22_09_37_35.323.121f03006");
}

/* The good header with one substring replaced. */
static mgi_status parse_edited(const char *from, const char *to, mgi_error *err)
{
    char buf[4096];
    const char *at = strstr(good_header, from);
    assert_non_null(at);
    snprintf(buf, sizeof buf, "%.*s%s%s", (int)(at - good_header), good_header, to,
             at + strlen(from));
    mgi_pad_header h;
    return mgi_pad_header_parse(buf, strlen(buf), "h.header", &h, err);
}

static void bad_header(const char *from, const char *to, const char *culprit)
{
    mgi_error err;
    assert_int_equal(parse_edited(from, to, &err), MGI_EFORMAT);
    if (!strstr(err.msg, culprit) || !strstr(err.msg, "h.header"))
        fail_msg("message '%s' does not name '%s'", err.msg, culprit);
    assert_null(strchr(err.msg, '\n'));
}

static void test_bad_headers(void **state)
{
    (void)state;
    mgi_error err;
    mgi_pad_header h;
    assert_int_equal(mgi_pad_header_parse(good_header, strlen(good_header), "h.header", &h, &err),
                     MGI_OK);
    assert_close(h.sample_rate_hz, 100.0, 0, 0);
    bad_header("<SampleRate>100.0</SampleRate>", "", "SampleRate");
    bad_header("100.0</SampleRate>", "0</SampleRate>", "SampleRate");
    bad_header("100.0</SampleRate>", "-142</SampleRate>", "SampleRate");
    bad_header("100.0</SampleRate>", "nan</SampleRate>", "SampleRate");
    bad_header("100.0</SampleRate>", "1e999</SampleRate>", "SampleRate");
    bad_header("100.0</SampleRate>", "100 Hz</SampleRate>", "SampleRate");
    bad_header("6.00</CutoffFreq>", "60</CutoffFreq>", "CutoffFreq");
    bad_header("<CutoffFreq>6.00</CutoffFreq>", "", "CutoffFreq");
    bad_header("10.0</Gain>", "0</Gain>", "Gain");
    bad_header("<SensorID>121f03006</SensorID>", "<SensorID> </SensorID>", "SensorID");
    bad_header("<SensorID>121f03006</SensorID>", "", "SensorID");
    bad_header("09_36_36.324", "09:36:36.324", "TimeZero");
    bad_header("<TimeZero>2014_10_22_09_36_36.324</TimeZero>", "", "TimeZero");
    /* Found by fuzzing: a value quoted in the message must not break its
     * one line (bad_header checks for a newline). */
    bad_header("09_36_36.324", "09\n\t36_36.324", "TimeZero");
    bad_header("p=\"30.0\"", "p=\"3\n0\"", "SensorCoordinateSystem");
    bad_header("little endian", "big endian", "GData");
    bad_header("<DataCoordinateSystem name=\"SSAnalysis\"", "<DataCoordinateSystem",
               "DataCoordinateSystem");
    bad_header("<DataCoordinateSystem name=\"SSAnalysis\" comment=\"S0\"/>", "",
               "DataCoordinateSystem");
    bad_header("p=\"30.0\"", "p=\"thirty\"", "SensorCoordinateSystem");
    bad_header("<DataQualityMeasure>Valid</DataQualityMeasure>", "", "DataQualityMeasure");
    bad_header("</sams2_accel>", "", "XML");
    bad_header("<Gain>", "<Gain", "XML");
    assert_int_equal(mgi_pad_header_parse("", 0, "h.header", &h, &err), MGI_EFORMAT);
    assert_non_null(strstr(err.msg, "empty"));
}

/* The real record read here with plain fread: the independent reference. */
static float *raw_record(size_t *n)
{
    char path[1024];
    sams_path(path, sizeof path);
    FILE *f = fopen(path, "rb");
    assert_non_null(f);
    fseek(f, 0, SEEK_END);
    *n = (size_t)ftell(f) / 16;
    rewind(f);
    float *v = malloc(*n * 16);
    assert_int_equal(fread(v, 16, *n, f), *n);
    fclose(f);
    return v; /* the test host is little-endian, as PAD is */
}

static void test_real_record(void **state)
{
    (void)state;
    char path[1024];
    sams_path(path, sizeof path);
    size_t n;
    float *raw = raw_record(&n);
    mgi_accel_reader *r;
    mgi_error err;
    assert_int_equal(mgi_accel_open(path, MGI_UNITS_UNSET, &r, &err), MGI_OK);
    const mgi_accel_info *in = mgi_accel_info_of(r);
    assert_int_equal(in->n_samples, 8378);
    assert_int_equal(n, 8378);
    assert_close(in->sample_rate_hz, 142.0, 0, 0);
    assert_string_equal(in->coord_system, "SSAnalysis");
    /* Same samples, in m/s^2, streamed in blocks; and a Welch PSD on them. */
    const size_t nfft = 1024, nover = 512;
    mgi_welch *w;
    const mgi_welch_config cfg = { 3, nfft, nover, 142.0, NULL, NULL };
    assert_int_equal(mgi_welch_create(&cfg, &w, NULL), MGI_OK);
    size_t seen = 0, blocks = 0;
    for (;;) {
        const mgi_accel_block *b;
        assert_int_equal(mgi_accel_next(r, &b, &err), MGI_OK);
        if (b->n == 0)
            break;
        for (size_t i = 0; i < b->n; i++, seen++) {
            assert_true(b->t_s[i] == raw[4 * seen]);
            for (int c = 0; c < 3; c++)
                assert_true(b->a_m_s2[c][i] == (double)raw[4 * seen + 1 + c] * MGI_G0_M_S2);
        }
        const double *x[3] = { b->a_m_s2[0], b->a_m_s2[1], b->a_m_s2[2] };
        mgi_welch_push(w, x, b->n);
        blocks++;
    }
    assert_int_equal(seen, n);
    assert_int_equal(blocks, (n + MGI_ACCEL_BLOCK - 1) / MGI_ACCEL_BLOCK);
    mgi_accel_close(r);

    const size_t nf = nfft / 2 + 1, step = nfft - nover, nseg = (n - nover) / step;
    double psd[513], s2 = 0.0;
    for (size_t i = 0; i < nfft; i++)
        s2 += pow(0.5 - 0.5 * cos(2.0 * MGI_PI * (double)i / (double)nfft), 2);
    /* README of the data: mean-removed RMS about 18, 24 and 31 ug. */
    const double readme_ug[3] = { 18.0, 24.0, 31.0 };
    for (int c = 0; c < 3; c++) {
        assert_int_equal(mgi_welch_psd(w, (size_t)c, psd, NULL), MGI_OK);
        double var_f = 0.0, mean = 0.0, var_t = 0.0, var_seg = 0.0;
        for (size_t k = 0; k < nf; k++)
            var_f += psd[k] * 142.0 / (double)nfft;
        for (size_t i = 0; i < n; i++)
            mean += raw[4 * i + 1 + c] / (double)n;
        for (size_t i = 0; i < n; i++)
            var_t += pow(raw[4 * i + 1 + c] - mean, 2) / (double)n;
        /* Time domain, segment by segment: mean-removed, Hann-weighted power
         * (Parseval makes this equal to the PSD's integral). */
        for (size_t s = 0; s < nseg; s++) {
            double m = 0.0, p = 0.0;
            for (size_t i = 0; i < nfft; i++)
                m += raw[4 * (s * step + i) + 1 + c] / (double)nfft;
            for (size_t i = 0; i < nfft; i++)
                p += pow((raw[4 * (s * step + i) + 1 + c] - m) *
                         (0.5 - 0.5 * cos(2.0 * MGI_PI * (double)i / (double)nfft)), 2);
            var_seg += p / s2 / (double)nseg;
        }
        const double rms_f_g = sqrt(var_f) / MGI_G0_M_S2, rms_t_g = sqrt(var_t);
        assert_close(rms_f_g, sqrt(var_seg), 1e-9, 0);
        /* Against the plain whole-record RMS: the record is not stationary
         * (y's 10 s RMS ranges 8 to 33 ug) and Hann weights segment centres,
         * so the two agree only to ~10% (measured: -5%, -9%, +2%). */
        assert_close(rms_f_g, rms_t_g, 0.12, 0);
        assert_close(rms_t_g * 1e6, readme_ug[c], 0.05, 0);
    }
    mgi_welch_free(w);
    free(raw);
}

/* --- Malformed data files ----------------------------------------------- */

static void write_file(const char *name, const void *data, size_t len, char *path, size_t cap)
{
    snprintf(path, cap, "%s/%s", dir, name);
    FILE *f = fopen(path, "wb");
    assert_non_null(f);
    if (len)
        assert_int_equal(fwrite(data, 1, len, f), len);
    fclose(f);
}

/* A PAD pair: n records at 100 Hz with an optional edit of record k. */
static void write_pad(const char *name, size_t n, size_t k, int field, float value,
                      char *path, size_t cap)
{
    float *v = calloc(n ? 4 * n : 4, sizeof *v);
    for (size_t i = 0; i < n; i++) {
        v[4 * i] = (float)((double)i / 100.0);
        v[4 * i + 1] = 1e-6f * (float)(i % 7);
    }
    if (k < n)
        v[4 * k + field] = value;
    char hpath[1100], hname[300];
    snprintf(hname, sizeof hname, "%s.header", name);
    write_file(hname, good_header, strlen(good_header), hpath, sizeof hpath);
    write_file(name, v, n * 16, path, cap);
    free(v);
}

/* Opens and reads everything; returns the first failure. */
static mgi_status read_all(const char *path, mgi_accel_units u, mgi_error *err)
{
    mgi_accel_reader *r;
    mgi_status st = mgi_accel_open(path, u, &r, err);
    if (st)
        return st;
    const mgi_accel_block *b;
    do
        st = mgi_accel_next(r, &b, err);
    while (!st && b->n > 0);
    mgi_accel_close(r);
    return st;
}

static void expect_bad(const char *path, mgi_status want, const char *culprit)
{
    mgi_error err;
    mgi_status st = read_all(path, MGI_UNITS_UNSET, &err);
    if (st != want)
        fail_msg("%s: status %d, want %d (%s)", path, st, want, st ? err.msg : "");
    if (!strstr(err.msg, culprit))
        fail_msg("message '%s' does not name '%s'", err.msg, culprit);
}

static void test_bad_pad_files(void **state)
{
    (void)state;
    char p[1100];
    mgi_error err;
    write_pad("good", 5000, 5000, 0, 0, p, sizeof p);
    assert_int_equal(read_all(p, MGI_UNITS_UNSET, &err), MGI_OK);
    assert_int_equal(read_all(p, MGI_UNITS_G, &err), MGI_OK);
    assert_int_equal(read_all(p, MGI_UNITS_UG, &err), MGI_EINVAL); /* PAD is in g */
    strcat(p, ".header"); /* naming the header opens the pair too */
    assert_int_equal(read_all(p, MGI_UNITS_UNSET, &err), MGI_OK);

    write_pad("empty", 0, 0, 0, 0, p, sizeof p);
    expect_bad(p, MGI_EFORMAT, "empty");
    write_pad("nan", 5000, 4500, 2, NAN, p, sizeof p);
    expect_bad(p, MGI_EFORMAT, "record 4501: y = nan");
    write_pad("inf", 100, 3, 3, INFINITY, p, sizeof p);
    expect_bad(p, MGI_EFORMAT, "z = inf");
    write_pad("tnan", 100, 3, 0, NAN, p, sizeof p);
    expect_bad(p, MGI_EFORMAT, "t = nan");
    write_pad("back", 100, 50, 0, 0.3f, p, sizeof p);
    expect_bad(p, MGI_EFORMAT, "does not increase");
    write_pad("same", 100, 50, 0, 0.49f, p, sizeof p);
    expect_bad(p, MGI_EFORMAT, "does not increase");
    write_pad("gap", 100, 50, 0, 0.6f, p, sizeof p);
    expect_bad(p, MGI_EFORMAT, "time step");
    /* Every step 8 ms under a 100 Hz header: each within half a sample, the
     * span (125 Hz) not. */
    float *fast = calloc(4 * 500, sizeof *fast);
    for (int i = 0; i < 500; i++)
        fast[4 * i] = 0.008f * (float)i;
    char fh[1100];
    write_file("fast.header", good_header, strlen(good_header), fh, sizeof fh);
    write_file("fast", fast, 16 * 500, p, sizeof p);
    free(fast);
    expect_bad(p, MGI_EFORMAT, "i.e. 125 Hz");

    /* Truncated: one byte short of 10 records. */
    float v[40] = { 0 };
    for (int i = 0; i < 10; i++)
        v[4 * i] = (float)i / 100.0f;
    char hp[1100];
    write_file("trunc.header", good_header, strlen(good_header), hp, sizeof hp);
    write_file("trunc", v, sizeof v - 1, p, sizeof p);
    expect_bad(p, MGI_EFORMAT, "not a multiple of the 16-byte record");

    /* No header beside it; a header with a bad field; a missing file. */
    write_file("lonely", v, sizeof v, p, sizeof p);
    expect_bad(p, MGI_EINVAL, "lonely.header");
    const char *bad = "<a><SensorID>x</SensorID></a>";
    write_file("badhdr.header", bad, strlen(bad), hp, sizeof hp);
    write_file("badhdr", v, sizeof v, p, sizeof p);
    expect_bad(p, MGI_EFORMAT, "TimeZero");
    snprintf(p, sizeof p, "%s/nothing", dir);
    expect_bad(p, MGI_EINVAL, "nothing");
}

/* A float32 time stamp far from TimeZero cannot resolve 2 ms steps: the
 * reader accepts what the format cannot express, and still finds a real
 * step backwards. */
static void test_float32_time_resolution(void **state)
{
    (void)state;
    const size_t n = 1000;
    float *v = calloc(4 * n, sizeof *v);
    for (size_t i = 0; i < n; i++)
        v[4 * i] = (float)(50000.0 + (double)i / 500.0); /* ulp 0.0039 s > 2 ms */
    const char *h500 = strstr(good_header, "100.0");
    char hdr[4096], p[1100], hp[1100];
    snprintf(hdr, sizeof hdr, "%.*s500.0%s", (int)(h500 - good_header), good_header, h500 + 5);
    write_file("far.header", hdr, strlen(hdr), hp, sizeof hp);
    write_file("far", v, 16 * n, p, sizeof p);
    mgi_error err;
    assert_int_equal(read_all(p, MGI_UNITS_UNSET, &err), MGI_OK);
    v[4 * 500] = (float)(50000.0 + 400.0 / 500.0); /* 100 samples back */
    write_file("far", v, 16 * n, p, sizeof p);
    expect_bad(p, MGI_EFORMAT, "does not increase");
    free(v);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_real_header),
        cmocka_unit_test(test_bad_headers),
        cmocka_unit_test(test_real_record),
        cmocka_unit_test(test_bad_pad_files),
        cmocka_unit_test(test_float32_time_resolution),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
