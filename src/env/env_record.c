/* Recorded base acceleration: CSV reading, and velocity and position that
 * are exact integrals of the linearly joined samples, with no trend. */
#include "mgiso/env_source.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mgiso/units.h"

/* Least-squares line c0 + c1 t through y. */
static void fit_line(const double *t, const double *y, size_t n, double *c0, double *c1)
{
    double st = 0.0, sy = 0.0, stt = 0.0, sty = 0.0;
    for (size_t i = 0; i < n; i++) {
        st += t[i];
        sy += y[i];
        stt += t[i] * t[i];
        sty += t[i] * y[i];
    }
    const double den = (double)n * stt - st * st;
    *c1 = den != 0.0 ? ((double)n * sty - st * sy) / den : 0.0;
    *c0 = (sy - *c1 * st) / (double)n;
}

/* v and p as exact integrals of the piecewise-linear a, then a constant
 * taken from a (and a line from v) so that v has no trend, then a constant
 * from v (and a line from p) so that p has no trend. Each correction
 * keeps a = v' and v = p' exact. */
static void integrate_detrended(mgi_env_record *r)
{
    const size_t n = r->n;
    double c0, c1;
    r->v[0] = 0.0;
    for (size_t i = 0; i + 1 < n; i++)
        r->v[i + 1] = r->v[i] + 0.5 * (r->t_s[i + 1] - r->t_s[i]) * (r->a[i] + r->a[i + 1]);
    fit_line(r->t_s, r->v, n, &c0, &c1);
    for (size_t i = 0; i < n; i++) {
        r->v[i] -= c0 + c1 * r->t_s[i];
        r->a[i] -= c1;
    }
    r->p[0] = 0.0;
    for (size_t i = 0; i + 1 < n; i++) {
        const double dt = r->t_s[i + 1] - r->t_s[i];
        r->p[i + 1] = r->p[i] + dt * r->v[i] + dt * dt * (2.0 * r->a[i] + r->a[i + 1]) / 6.0;
    }
    fit_line(r->t_s, r->p, n, &c0, &c1);
    for (size_t i = 0; i < n; i++) {
        r->p[i] -= c0 + c1 * r->t_s[i];
        r->v[i] -= c1;
    }
}

mgi_status mgi_env_record_from(mgi_env_source *s, const double *t_s, const double *a,
                               size_t n, mgi_error *err)
{
    memset(s, 0, sizeof *s);
    s->kind = MGI_ENV_RECORD;
    if (n < 2)
        return mgi_error_set(err, MGI_EINVAL, "record: %zu samples (accepted: >= 2)", n);
    for (size_t i = 0; i < n; i++) {
        if (!isfinite(t_s[i]) || !isfinite(a[i]))
            return mgi_error_set(err, MGI_EINVAL, "record: sample %zu is not finite", i + 1);
        if (i > 0 && !(t_s[i] > t_s[i - 1]))
            return mgi_error_set(err, MGI_EINVAL,
                                 "record: time %g s at sample %zu is not after %g s", t_s[i],
                                 i + 1, t_s[i - 1]);
    }
    mgi_env_record *r = &s->rec;
    r->t_s = malloc(4 * n * sizeof *r->t_s);
    if (!r->t_s)
        return mgi_error_set(err, MGI_ENOMEM, "record: out of memory");
    r->a = r->t_s + n;
    r->v = r->a + n;
    r->p = r->v + n;
    r->n = n;
    memcpy(r->t_s, t_s, n * sizeof *t_s);
    memcpy(r->a, a, n * sizeof *a);
    integrate_detrended(r);
    return MGI_OK;
}

typedef struct {
    double *t, *a;
    size_t n, cap;
} series;

static int push(series *s, double t, double a)
{
    if (s->n == s->cap) {
        size_t cap = s->cap ? 2 * s->cap : 1024;
        double *nt = realloc(s->t, cap * sizeof *nt);
        if (!nt)
            return -1;
        s->t = nt;
        double *na = realloc(s->a, cap * sizeof *na);
        if (!na)
            return -1;
        s->a = na;
        s->cap = cap;
    }
    s->t[s->n] = t;
    s->a[s->n++] = a;
    return 0;
}

/* Up to 4 comma-separated numbers; returns how many, -1 on a bad field. */
static int split_numbers(char *line, double *val)
{
    int k = 0;
    char *p = line;
    while (k < 4) {
        char *end;
        errno = 0;
        val[k] = strtod(p, &end);
        if (end == p || errno)
            return -1;
        k++;
        while (*end == ' ' || *end == '\t' || *end == '\r' || *end == '\n')
            end++;
        if (*end == '\0')
            return k;
        if (*end != ',')
            return -1;
        p = end + 1;
    }
    return -1;
}

static mgi_status read_csv(FILE *f, const char *path, int column, series *out, mgi_error *err)
{
    char line[512];
    long lineno = 0;
    while (fgets(line, sizeof line, f)) {
        lineno++;
        if (lineno == 1 && strncmp(line, "t_s", 3) == 0)
            continue; /* the header */
        if (line[strspn(line, " \t\r\n")] == '\0' || line[0] == '#')
            continue;
        double v[4];
        int k = split_numbers(line, v);
        if (k != 2 && k != 4)
            return mgi_error_set(err, MGI_EFORMAT,
                                 "%s:%ld: expected t_s,ax_g or t_s,ax_g,ay_g,az_g numbers",
                                 path, lineno);
        if (column + 1 >= k)
            return mgi_error_set(err, MGI_EFORMAT, "%s:%ld: no column %d (the file has %d)",
                                 path, lineno, column + 2, k);
        if (push(out, v[0], v[column + 1] * MGI_G0_M_S2))
            return mgi_error_set(err, MGI_ENOMEM, "%s: out of memory", path);
    }
    return MGI_OK;
}

mgi_status mgi_env_record_csv(mgi_env_source *s, const char *path, int column,
                              mgi_error *err)
{
    memset(s, 0, sizeof *s);
    s->kind = MGI_ENV_RECORD;
    if (column < 0 || column > 2)
        return mgi_error_set(err, MGI_EINVAL, "record column %d out of range (0 to 2)", column);
    FILE *f = fopen(path, "r");
    if (!f)
        return mgi_error_set(err, MGI_EIO, "%s: cannot open base-acceleration record", path);
    series ser = { 0 };
    mgi_status st = read_csv(f, path, column, &ser, err);
    fclose(f);
    if (!st) {
        st = mgi_env_record_from(s, ser.t, ser.a, ser.n, err);
        if (st && err) { /* name the file */
            char msg[sizeof err->msg];
            snprintf(msg, sizeof msg, "%s", err->msg);
            mgi_error_set(err, st, "%s: %s", path, msg);
        }
    }
    free(ser.t);
    free(ser.a);
    return st;
}
