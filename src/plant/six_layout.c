/* Named 6-DOF layouts and the check that a layout can hold the payload. */
#include "mgiso/six_layout.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "mgiso/magnet.h"
#include "mgiso/units.h"

const char *const mgi_six_dof_names[6] = { "x", "y", "z", "rx", "ry", "rz" };
const char *const mgi_six_wrench_names[6] = { "Fx", "Fy", "Fz", "Mx", "My", "Mz" };

static const char *const layout_names[] = { "prototype-9", "push-pull-12", "custom" };

const char *mgi_six_layout_name(mgi_six_layout_kind k)
{
    return (k >= MGI_SIX_PROTOTYPE_9 && k <= MGI_SIX_CUSTOM) ? layout_names[k] : "?";
}

void mgi_six_geometry_default(mgi_six_geometry *g)
{
    const double m = 20.0, a = 0.30; /* thin regular hexagon, circumradius a */
    memset(g, 0, sizeof *g);
    g->mass_kg = m;
    g->inertia_kg_m2[0] = 5.0 / 24.0 * m * a * a;
    g->inertia_kg_m2[1] = 5.0 / 24.0 * m * a * a;
    g->inertia_kg_m2[2] = 5.0 / 12.0 * m * a * a;
    g->site_radius_m = 0.25;
    g->cg_height_m = 0.05;
    g->gap_m = 0.005;
    g->current_limit_a = 6.0;
    g->stroke_m = MGI_SIX_MIN_STROKE_M;
    /* Stiff, damped contact: 1e6 N/m rings at ~60 Hz on a third of 20 kg,
     * well resolved by RK4 at 5 kHz; damping ratio about 0.5. */
    g->stop_stiffness_n_m = 1.0e6;
    g->stop_damping_n_s_m = 2.5e3;
}

static void cross3(const double a[3], const double b[3], double out[3])
{
    out[0] = a[1] * b[2] - a[2] * b[1];
    out[1] = a[2] * b[0] - a[0] * b[2];
    out[2] = a[0] * b[1] - a[1] * b[0];
}

void mgi_six_magnet_wrench(const mgi_six_magnet *m, double w[6])
{
    memcpy(w, m->dir, 3 * sizeof(double));
    cross3(m->pos_m, m->dir, w + 3);
}

void mgi_six_sensor_row(const mgi_six_site *s, int a, double row[6])
{
    memcpy(row, s->axis[a], 3 * sizeof(double));
    cross3(s->pos_m, s->axis[a], row + 3);
}

static void add_magnet(mgi_six_layout *l, int site, const double dir[3], double sign,
                       const mgi_six_geometry *g, double kappa)
{
    mgi_six_magnet *m = &l->mag[l->n_magnets++];
    memcpy(m->pos_m, l->site[site].pos_m, sizeof m->pos_m);
    for (int k = 0; k < 3; k++)
        m->dir[k] = sign * dir[k];
    m->gap_m = g->gap_m;
    m->kappa_n_m2_per_a2 = kappa;
    m->current_limit_a = g->current_limit_a;
    m->site = site;
}

static mgi_status check_geometry(const mgi_six_geometry *g, mgi_error *err)
{
    if (!(g->mass_kg > 0.0 && isfinite(g->mass_kg)))
        return mgi_error_set(err, MGI_EINVAL, "mass_kg = %g out of range (> 0 kg)", g->mass_kg);
    for (int k = 0; k < 3; k++)
        if (!(g->inertia_kg_m2[k] > 0.0 && isfinite(g->inertia_kg_m2[k])))
            return mgi_error_set(err, MGI_EINVAL, "inertia_kg_m2[%d] = %g out of range (> 0)",
                                 k, g->inertia_kg_m2[k]);
    if (!(g->site_radius_m > 0.0 && g->site_radius_m < 10.0))
        return mgi_error_set(err, MGI_EINVAL, "site_radius_m = %g out of range (0 < r < 10 m)",
                             g->site_radius_m);
    if (!(fabs(g->cg_height_m) < 10.0))
        return mgi_error_set(err, MGI_EINVAL, "cg_height_m = %g out of range (|h| < 10 m)",
                             g->cg_height_m);
    return MGI_OK;
}

mgi_status mgi_six_layout_make(mgi_six_layout_kind k, const mgi_six_geometry *g,
                               mgi_six_layout *out, mgi_error *err)
{
    mgi_status st = check_geometry(g, err);
    if (st)
        return st;
    if (k != MGI_SIX_PROTOTYPE_9 && k != MGI_SIX_PUSH_PULL_12)
        return mgi_error_set(err, MGI_EINVAL, "layout %d is not a named layout", (int)k);
    mgi_magnet mag;
    if ((st = mgi_magnet_from_rated(MGI_SIX_RATED_FORCE_N, MGI_SIX_RATED_CURRENT_A,
                                    MGI_SIX_RATED_GAP_M, &mag, err)))
        return st;
    memset(out, 0, sizeof *out);
    snprintf(out->name, sizeof out->name, "%s", mgi_six_layout_name(k));
    out->mass_kg = g->mass_kg;
    for (int i = 0; i < 3; i++)
        out->inertia_kg_m2[i][i] = g->inertia_kg_m2[i];
    out->stroke_m = g->stroke_m;
    out->stop_stiffness_n_m = g->stop_stiffness_n_m;
    out->stop_damping_n_s_m = g->stop_damping_n_s_m;
    out->n_sites = 3;
    for (int s = 0; s < 3; s++) {
        /* Sites at 90, 210, 330 deg: one site on +y, the others mirrored. */
        double th = MGI_PI / 2.0 + s * MGI_TWO_PI / 3.0, c = cos(th), sn = sin(th);
        mgi_six_site *site = &out->site[s];
        site->pos_m[0] = g->site_radius_m * c;
        site->pos_m[1] = g->site_radius_m * sn;
        site->pos_m[2] = -g->cg_height_m;
        double ax[3][3] = { { 0, 0, 1 }, { -sn, c, 0 }, { c, sn, 0 } };
        memcpy(site->axis, ax, sizeof ax);
        add_magnet(out, s, ax[0], 1.0, g, mag.kappa_n_m2_per_a2);  /* up, against g */
        add_magnet(out, s, ax[1], 1.0, g, mag.kappa_n_m2_per_a2);  /* tangential + */
        add_magnet(out, s, ax[1], -1.0, g, mag.kappa_n_m2_per_a2); /* tangential - */
        if (k == MGI_SIX_PUSH_PULL_12)
            add_magnet(out, s, ax[0], -1.0, g, mag.kappa_n_m2_per_a2); /* down */
    }
    return MGI_OK;
}

/* --- Non-negative least squares ------------------------------------------ */

/* Least squares on the columns in set[]: normal equations by Cholesky.
 * Lawson-Hanson keeps the passive columns independent, so the system is
 * positive definite; a tiny ridge guards round-off. */
static void ls_subset(const double *a, size_t m, size_t n, const double *b, const int *set,
                      size_t ns, double *z)
{
    double g[24][24], r[24];
    for (size_t p = 0; p < ns; p++) {
        r[p] = 0.0;
        for (size_t i = 0; i < m; i++)
            r[p] += a[i * n + (size_t)set[p]] * b[i];
        for (size_t q = 0; q < ns; q++) {
            double s = 0.0;
            for (size_t i = 0; i < m; i++)
                s += a[i * n + (size_t)set[p]] * a[i * n + (size_t)set[q]];
            g[p][q] = s + (p == q ? 1e-14 : 0.0);
        }
    }
    for (size_t p = 0; p < ns; p++) { /* in-place Cholesky, lower */
        for (size_t q = 0; q <= p; q++) {
            double s = g[p][q];
            for (size_t k = 0; k < q; k++)
                s -= g[p][k] * g[q][k];
            g[p][q] = (p == q) ? sqrt(fmax(s, 1e-300)) : s / g[q][q];
        }
    }
    for (size_t p = 0; p < ns; p++) { /* forward, then back substitution */
        for (size_t k = 0; k < p; k++)
            r[p] -= g[p][k] * r[k];
        r[p] /= g[p][p];
    }
    for (size_t p = ns; p-- > 0;) {
        for (size_t k = p + 1; k < ns; k++)
            r[p] -= g[k][p] * r[k];
        r[p] /= g[p][p];
    }
    for (size_t j = 0; j < n; j++)
        z[j] = 0.0;
    for (size_t p = 0; p < ns; p++)
        z[set[p]] = r[p];
}

static double residual(const double *a, size_t m, size_t n, const double *b, const double *x,
                       double *res)
{
    double s2 = 0.0;
    for (size_t i = 0; i < m; i++) {
        double s = b[i];
        for (size_t j = 0; j < n; j++)
            s -= a[i * n + j] * x[j];
        res[i] = s;
        s2 += s * s;
    }
    return sqrt(s2);
}

static size_t build_set(const bool *passive, size_t n, int *set)
{
    size_t ns = 0;
    for (size_t j = 0; j < n; j++)
        if (passive[j])
            set[ns++] = (int)j;
    return ns;
}

/* Inner loop of Lawson-Hanson: step back until the passive solution is
 * feasible. */
static void nnls_inner(const double *a, size_t m, size_t n, const double *b, bool *passive,
                       double *x)
{
    int set[24];
    double z[24];
    for (int guard = 0; guard < 3 * (int)n; guard++) {
        size_t ns = build_set(passive, n, set);
        ls_subset(a, m, n, b, set, ns, z);
        double alpha = 2.0;
        for (size_t p = 0; p < ns; p++) {
            size_t j = (size_t)set[p];
            if (z[j] <= 0.0)
                alpha = fmin(alpha, x[j] / (x[j] - z[j]));
        }
        if (alpha > 1.0) {
            memcpy(x, z, n * sizeof(double));
            return;
        }
        for (size_t j = 0; j < n; j++) {
            x[j] += alpha * (z[j] - x[j]);
            if (passive[j] && x[j] <= 1e-15)
                passive[j] = false, x[j] = 0.0;
        }
    }
}

double mgi_six_nnls(const double *a, size_t m, size_t n, const double *b, double *x)
{
    bool passive[24] = { false };
    double res[6];
    for (size_t j = 0; j < n; j++)
        x[j] = 0.0;
    for (int iter = 0; iter < 3 * (int)n; iter++) {
        residual(a, m, n, b, x, res);
        int best = -1;
        double wbest = 1e-12;
        for (size_t j = 0; j < n; j++) {
            double w = 0.0;
            for (size_t i = 0; i < m; i++)
                w += a[i * n + j] * res[i];
            if (!passive[j] && w > wbest)
                wbest = w, best = (int)j;
        }
        if (best < 0)
            break;
        passive[best] = true;
        nnls_inner(a, m, n, b, passive, x);
    }
    return residual(a, m, n, b, x, res);
}

/* --- Layout check ---------------------------------------------------------- */

static bool unit(const double v[3])
{
    double n = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    return isfinite(n) && fabs(n - 1.0) < 1e-6;
}

static mgi_status check_magnet(const mgi_six_layout *l, size_t j, mgi_error *err)
{
    const mgi_six_magnet *m = &l->mag[j];
    for (int k = 0; k < 3; k++)
        if (!isfinite(m->pos_m[k]) || fabs(m->pos_m[k]) > 10.0)
            return mgi_error_set(err, MGI_EINVAL,
                                 "magnet %zu: position out of range (finite, |x| <= 10 m)", j);
    if (!unit(m->dir))
        return mgi_error_set(err, MGI_EINVAL, "magnet %zu: dir is not a unit vector", j);
    if (!(m->gap_m > 0.0 && m->gap_m < 0.1))
        return mgi_error_set(err, MGI_EINVAL, "magnet %zu: gap_m = %g out of range (0 < h < 0.1 m)",
                             j, m->gap_m);
    if (!(l->stroke_m / 2.0 < m->gap_m))
        return mgi_error_set(err, MGI_EINVAL,
                             "magnet %zu: gap_m = %g must exceed half the stroke (%g m) so the "
                             "stops act before the pole faces touch", j, m->gap_m, l->stroke_m / 2.0);
    if (!(m->kappa_n_m2_per_a2 > 0.0 && isfinite(m->kappa_n_m2_per_a2)))
        return mgi_error_set(err, MGI_EINVAL, "magnet %zu: kappa out of range (> 0)", j);
    if (!(m->current_limit_a > 0.0 && m->current_limit_a <= 100.0))
        return mgi_error_set(err, MGI_EINVAL,
                             "magnet %zu: current_limit_a = %g out of range (0 < i <= 100 A)", j,
                             m->current_limit_a);
    return MGI_OK;
}

static mgi_status check_sites(const mgi_six_layout *l, mgi_error *err)
{
    if (l->n_sites < 2 || l->n_sites > MGI_SIX_MAX_SITES)
        return mgi_error_set(err, MGI_EINVAL, "layout '%s': %zu sites out of range (2..%d)",
                             l->name, l->n_sites, MGI_SIX_MAX_SITES);
    for (size_t s = 0; s < l->n_sites; s++)
        for (int a = 0; a < 3; a++)
            if (!unit(l->site[s].axis[a]))
                return mgi_error_set(err, MGI_EINVAL, "site %zu: axis %d is not a unit vector",
                                     s, a);
    return MGI_OK;
}

static mgi_status check_ranges(const mgi_six_layout *l, mgi_error *err)
{
    if (!(l->mass_kg > 0.0 && isfinite(l->mass_kg)))
        return mgi_error_set(err, MGI_EINVAL, "mass_kg = %g out of range (> 0 kg)", l->mass_kg);
    for (int k = 0; k < 3; k++)
        if (!(l->inertia_kg_m2[k][k] > 0.0))
            return mgi_error_set(err, MGI_EINVAL, "inertia_kg_m2[%d] out of range (> 0)", k);
    if (!(l->stroke_m >= MGI_SIX_MIN_STROKE_M && l->stroke_m <= 0.1))
        return mgi_error_set(err, MGI_EINVAL,
                             "stroke_m = %g out of range (%g <= s <= 0.1 m, paper's minimum)",
                             l->stroke_m, MGI_SIX_MIN_STROKE_M);
    if (!(l->stop_stiffness_n_m > 0.0 && l->stop_damping_n_s_m >= 0.0))
        return mgi_error_set(err, MGI_EINVAL, "stop stiffness must be > 0 and damping >= 0");
    if (l->n_magnets < 6 || l->n_magnets > MGI_SIX_MAX_MAGNETS)
        return mgi_error_set(err, MGI_EINVAL, "layout '%s': %zu magnets out of range (6..%d)",
                             l->name, l->n_magnets, MGI_SIX_MAX_MAGNETS);
    mgi_status st = check_sites(l, err);
    for (size_t j = 0; !st && j < l->n_magnets; j++)
        st = check_magnet(l, j, err);
    return st;
}

/* Wrench matrix (6 x n, moments scaled by 1/L to balance the rows) with
 * gravity appended as one more non-negative column when present. */
static size_t wrench_columns(const mgi_six_layout *l, const double *gdir, double *a)
{
    double len = 1e-3, w[6];
    for (size_t j = 0; j < l->n_magnets; j++)
        len = fmax(len, sqrt(l->mag[j].pos_m[0] * l->mag[j].pos_m[0] +
                             l->mag[j].pos_m[1] * l->mag[j].pos_m[1] +
                             l->mag[j].pos_m[2] * l->mag[j].pos_m[2]));
    size_t n = l->n_magnets + (gdir ? 1 : 0);
    for (size_t j = 0; j < l->n_magnets; j++) {
        mgi_six_magnet_wrench(&l->mag[j], w);
        for (int i = 0; i < 6; i++)
            a[(size_t)i * n + j] = i < 3 ? w[i] : w[i] / len;
    }
    if (gdir)
        for (int i = 0; i < 6; i++)
            a[(size_t)i * n + l->n_magnets] = i < 3 ? gdir[i] : 0.0;
    return n;
}

mgi_status mgi_six_layout_check(const mgi_six_layout *l, const double gravity_dir[3],
                                mgi_error *err)
{
    mgi_status st = check_ranges(l, err);
    if (st)
        return st;
    const double *g = NULL;
    if (gravity_dir && (gravity_dir[0] != 0.0 || gravity_dir[1] != 0.0 || gravity_dir[2] != 0.0))
        g = gravity_dir;
    double a[6 * 24], x[24];
    size_t n = wrench_columns(l, g, a);
    char missing[96] = "";
    size_t used = 0;
    for (int k = 0; k < 6; k++) {
        for (int sgn = 1; sgn >= -1; sgn -= 2) {
            double b[6] = { 0 };
            b[k] = sgn;
            if (mgi_six_nnls(a, 6, n, b, x) <= 1e-7)
                continue;
            int w = snprintf(missing + used, sizeof missing - used, "%s%c%s", used ? ", " : "",
                             sgn > 0 ? '+' : '-', mgi_six_wrench_names[k]);
            used += (w > 0 && (size_t)w < sizeof missing - used) ? (size_t)w : 0;
        }
    }
    if (used)
        return mgi_error_set(err, MGI_EINVAL,
                             "layout '%s' cannot produce %s %s: no non-negative combination of "
                             "its %zu magnet pulls%s gives %s (add magnets pulling that way, "
                             "e.g. push-pull-12)", l->name, missing,
                             g ? "with gravity" : "without gravity", l->n_magnets,
                             g ? " and gravity" : "", strchr(missing, ',') ? "them" : "it");
    return MGI_OK;
}
