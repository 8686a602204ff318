/* Base motion lines, transients and gravity profiles for 6 DOF. */
#include "mgiso/six_env.h"

#include <math.h>
#include <string.h>

#include <gsl/gsl_rng.h>

#include "mgiso/units.h"

void mgi_six_env_spec_init(mgi_six_env_spec *s)
{
    memset(s, 0, sizeof *s);
    s->gravity.kind = MGI_SIX_GRAVITY_CONSTANT;
    s->gravity.g_g[2] = -1.0;
    mgi_six_learjet j = { 5.0, 5.0, 20.0, 5.0, 2.0, 1.8, 0.0 };
    s->gravity.jet = j;
}

static mgi_status check_dof(int dof, mgi_error *err)
{
    if (dof < 0 || dof > 5)
        return mgi_error_set(err, MGI_EINVAL, "base dof %d out of range (x y z rx ry rz)", dof);
    return MGI_OK;
}

mgi_status mgi_six_env_add_sine(mgi_six_env_spec *s, int dof, double amp, double freq_hz,
                                double phase_rad, mgi_error *err)
{
    mgi_status st = check_dof(dof, err);
    if (st)
        return st;
    if (!(freq_hz > 0.0 && freq_hz < 1e5) || !isfinite(amp) || !isfinite(phase_rad))
        return mgi_error_set(err, MGI_EINVAL,
                             "base line: freq %g Hz out of range (0 < f < 1e5) or amplitude not "
                             "finite", freq_hz);
    if (s->n_lines >= MGI_SIX_ENV_MAX_LINES)
        return mgi_error_set(err, MGI_EINVAL, "too many base lines (at most %d)",
                             MGI_SIX_ENV_MAX_LINES);
    mgi_six_line l = { dof, amp, freq_hz, phase_rad };
    s->line[s->n_lines++] = l;
    return MGI_OK;
}

mgi_status mgi_six_env_add_random(mgi_six_env_spec *s, int dof, double rms, double f_lo_hz,
                                  double f_hi_hz, size_t n, unsigned long seed, mgi_error *err)
{
    if (!(f_lo_hz > 0.0 && f_hi_hz > f_lo_hz) || n < 1 || n > 256 || !(rms >= 0.0))
        return mgi_error_set(err, MGI_EINVAL,
                             "random base motion: need 0 < f_lo < f_hi, rms >= 0, 1..256 lines "
                             "(got %g..%g Hz, %zu)", f_lo_hz, f_hi_hz, n);
    gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
    if (!r)
        return mgi_error_set(err, MGI_ENOMEM, "random base motion: no memory");
    gsl_rng_set(r, seed);
    double amp = rms * sqrt(2.0 / (double)n), bin = (f_hi_hz - f_lo_hz) / (double)n;
    mgi_status st = MGI_OK;
    for (size_t k = 0; k < n && !st; k++) {
        double f = f_lo_hz + bin * ((double)k + gsl_rng_uniform(r));
        st = mgi_six_env_add_sine(s, dof, amp, f, MGI_TWO_PI * gsl_rng_uniform(r), err);
    }
    gsl_rng_free(r);
    return st;
}

mgi_status mgi_six_env_add_pulse(mgi_six_env_spec *s, int dof, double amp, double freq_hz,
                                 double t0_s, mgi_error *err)
{
    mgi_status st = check_dof(dof, err);
    if (st)
        return st;
    if (!(freq_hz > 0.0 && freq_hz < 1e5) || !isfinite(amp) || !(t0_s >= 0.0))
        return mgi_error_set(err, MGI_EINVAL, "base pulse: freq %g Hz or t0 %g s out of range",
                             freq_hz, t0_s);
    if (s->n_pulses >= MGI_SIX_ENV_MAX_PULSES)
        return mgi_error_set(err, MGI_EINVAL, "too many base pulses (at most %d)",
                             MGI_SIX_ENV_MAX_PULSES);
    mgi_six_pulse p = { dof, amp, freq_hz, t0_s };
    s->pulse[s->n_pulses++] = p;
    return MGI_OK;
}

mgi_status mgi_six_env_add_table1(mgi_six_env_spec *s, int dof, unsigned long seed,
                                  mgi_error *err)
{
    if (dof < 0 || dof > 2)
        return mgi_error_set(err, MGI_EINVAL, "table1 applies to x, y or z (got dof %d)", dof);
    const double g = MGI_G0_M_S2, f_orb = 1.0 / 5400.0; /* 90 min orbit */
    gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
    if (!r)
        return mgi_error_set(err, MGI_ENOMEM, "table1: no memory");
    gsl_rng_set(r, seed);
    double ph[4];
    for (int k = 0; k < 4; k++)
        ph[k] = MGI_TWO_PI * gsl_rng_uniform(r);
    gsl_rng_free(r);
    mgi_status st = mgi_six_env_add_sine(s, dof, 1e-7 * g, f_orb, ph[0], err); /* drag */
    if (!st) /* gravity gradient, twice per orbit */
        st = mgi_six_env_add_sine(s, dof, 1e-7 * g, 2.0 * f_orb, ph[1], err);
    if (!st) /* light pressure */
        st = mgi_six_env_add_sine(s, dof, 1e-8 * g, f_orb, ph[2], err);
    if (!st) /* orbital thruster */
        st = mgi_six_env_add_sine(s, dof, 2e-2 * g, 9.0, ph[3], err);
    if (!st) /* Ku-band antenna */
        st = mgi_six_env_add_sine(s, dof, 2e-4 * g, 17.0, ph[3] * 0.5, err);
    if (!st) /* crew motion, band-limited random */
        st = mgi_six_env_add_random(s, dof, 2e-3 * g, 5.0, 20.0, 16, seed + 7, err);
    if (!st) /* attitude thruster transient, ~1 Hz */
        st = mgi_six_env_add_pulse(s, dof, 1e-4 * g, 1.0, 1.0, err);
    if (!st) /* crew push-off */
        st = mgi_six_env_add_pulse(s, dof, 1e-4 * g, 2.0, 3.0, err);
    return st;
}

mgi_status mgi_six_env_set_record(mgi_six_env_spec *s, int dof, const mgi_env_source *rec,
                                  mgi_error *err)
{
    if (dof < 0 || dof > 2)
        return mgi_error_set(err, MGI_EINVAL, "a recorded base applies to x, y or z (got dof %d)",
                             dof);
    if (!rec || rec->kind != MGI_ENV_RECORD)
        return mgi_error_set(err, MGI_EINVAL, "recorded base on dof %d: not a record source", dof);
    s->record[dof] = rec;
    return MGI_OK;
}

double mgi_six_env_max_freq_hz(const mgi_six_env_spec *s)
{
    double f = 0.0;
    for (int k = 0; k < 3; k++)
        if (s->record[k])
            f = fmax(f, mgi_env_source_max_hz(s->record[k]));
    for (size_t k = 0; k < s->n_lines; k++)
        f = fmax(f, s->line[k].freq_hz);
    for (size_t k = 0; k < s->n_pulses; k++)
        f = fmax(f, s->pulse[k].freq_hz);
    return f;
}

/* --- gravity ------------------------------------------------------------- */

static double blend(double a, double b, double x)
{
    double w = x <= 0 ? 0 : x >= 1 ? 1 : 0.5 - 0.5 * cos(MGI_PI * x);
    return a + (b - a) * w;
}

/* |g| in g along -z of the Learjet parabola at t. */
static double jet_g(const mgi_six_learjet *j, double t)
{
    const double lv[5] = { 1.0, j->pullup_g, j->lowg_g, j->pullup_g, 1.0 };
    const double dur[4] = { j->cruise_s, j->pullup_s, j->lowg_s, j->pullout_s };
    double t0 = 0.0;
    for (int k = 0; k < 4; k++) {
        /* segment k holds lv[k], then blends to lv[k+1] over ramp_s */
        if (t < t0 + dur[k])
            return lv[k];
        if (t < t0 + dur[k] + j->ramp_s)
            return blend(lv[k], lv[k + 1], (t - t0 - dur[k]) / j->ramp_s);
        t0 += dur[k] + j->ramp_s;
    }
    return 1.0;
}

void mgi_six_gravity_at(const mgi_six_gravity *g, double t, double out[3])
{
    if (g->kind == MGI_SIX_GRAVITY_LEARJET) {
        out[0] = out[1] = 0.0;
        out[2] = -jet_g(&g->jet, t) * MGI_G0_M_S2;
        return;
    }
    for (int k = 0; k < 3; k++)
        out[k] = g->g_g[k] * MGI_G0_M_S2;
}

double mgi_six_gravity_min_g(const mgi_six_gravity *g)
{
    if (g->kind == MGI_SIX_GRAVITY_LEARJET)
        return fmin(fabs(g->jet.lowg_g), fmin(1.0, fabs(g->jet.pullup_g)));
    return sqrt(g->g_g[0] * g->g_g[0] + g->g_g[1] * g->g_g[1] + g->g_g[2] * g->g_g[2]);
}

void mgi_six_gravity_support_dir(const mgi_six_gravity *g, double dir[3])
{
    dir[0] = dir[1] = dir[2] = 0.0;
    double m = mgi_six_gravity_min_g(g);
    if (m < 0.1)
        return;
    if (g->kind == MGI_SIX_GRAVITY_LEARJET) {
        dir[2] = -1.0;
        return;
    }
    for (int k = 0; k < 3; k++)
        dir[k] = g->g_g[k] / m;
}

double mgi_six_gravity_end_s(const mgi_six_gravity *g)
{
    const mgi_six_learjet *j = &g->jet;
    if (g->kind != MGI_SIX_GRAVITY_LEARJET)
        return 0.0;
    return j->cruise_s + j->pullup_s + j->lowg_s + j->pullout_s + 4.0 * j->ramp_s;
}

/* --- run time -------------------------------------------------------------- */

static void start_phasor(const mgi_six_line *l, double dt, mgi_six_phasor *p)
{
    double w = MGI_TWO_PI * l->freq_hz;
    p->amp = l->amp;
    p->freq_hz = l->freq_hz;
    p->vel_amp = l->amp / w;
    p->pos_amp = l->amp / (w * w);
    p->dof = l->dof;
    p->c = cos(l->phase_rad), p->s = sin(l->phase_rad);
    p->ch = cos(0.5 * w * dt), p->sh = sin(0.5 * w * dt);
    p->cf = cos(w * dt), p->sf = sin(w * dt);
}

void mgi_six_env_start(mgi_six_env *e, const mgi_six_env_spec *spec, double dt)
{
    e->spec = spec;
    e->t = 0.0;
    e->dt = dt;
    e->n = spec->n_lines;
    /* Phasors grouped by DOF, in line order within each: the sums are
     * those of line order, bit for bit, but kept in registers. */
    size_t n = 0;
    e->n_groups = 0;
    for (int d = 0; d < 6; d++) {
        size_t n0 = n;
        for (size_t k = 0; k < spec->n_lines; k++)
            if (spec->line[k].dof == d)
                start_phasor(&spec->line[k], dt, &e->ph[n++]);
        if (n > n0) {
            e->group_dof[e->n_groups] = d;
            e->group_end[e->n_groups++] = n;
        }
    }
}

/* One full cycle of A sin(w (t - t0)) from t0: a, v and x (x left shifted
 * by A T / w after the pulse). */
static void pulse_at(const mgi_six_pulse *p, double t, double *a, double *v, double *x)
{
    double w = MGI_TWO_PI * p->freq_hz, tau = t - p->t0_s, per = 1.0 / p->freq_hz;
    *a = *v = *x = 0.0;
    if (tau <= 0.0)
        return;
    if (tau >= per) {
        *x = p->amp / w * per;
        return;
    }
    *a = p->amp * sin(w * tau);
    *v = p->amp / w * (1.0 - cos(w * tau));
    *x = p->amp / w * (tau - sin(w * tau) / w);
}

static inline void add_dof(mgi_six_base_motion *m, int dof, double a, double v, double x)
{
    if (dof < 3) {
        m->acc_m_s2[dof] += a, m->vel_m_s[dof] += v, m->pos_m[dof] += x;
    } else {
        m->angacc_rad_s2[dof - 3] += a, m->angvel_rad_s[dof - 3] += v, m->rot_rad[dof - 3] += x;
    }
}

/* The records' exact a, v, x at t: nothing when there is none, so a spec
 * without one is evaluated as before, bit for bit. */
static void add_records(const mgi_six_env_spec *s, double t, mgi_six_base_motion *m)
{
    for (int k = 0; k < 3; k++) {
        if (!s->record[k])
            continue;
        double v, x, a = mgi_env_source_eval(s->record[k], t, &v, &x);
        add_dof(m, k, a, v, x);
    }
}

void mgi_six_env_eval(const mgi_six_env *e, int stage, mgi_six_base_motion *m)
{
    static const mgi_six_base_motion still; /* all zero */
    *m = still; /* inline stores, not a memset call */
    size_t i = 0;
    for (size_t g = 0; g < e->n_groups; g++) {
        double a = 0.0, v = 0.0, x = 0.0;
        for (; i < e->group_end[g]; i++) {
            const mgi_six_phasor *p = &e->ph[i];
            double c = p->c, s = p->s;
            if (stage == 1)
                c = p->c * p->ch - p->s * p->sh, s = p->s * p->ch + p->c * p->sh;
            else if (stage == 2)
                c = p->c * p->cf - p->s * p->sf, s = p->s * p->cf + p->c * p->sf;
            a += p->amp * c, v += p->vel_amp * s, x += -p->pos_amp * c;
        }
        add_dof(m, e->group_dof[g], a, v, x);
    }
    const mgi_six_env_spec *sp = e->spec;
    if (!sp->n_pulses && !sp->record[0] && !sp->record[1] && !sp->record[2])
        return; /* lines only: the common case */
    double t = e->t + 0.5 * e->dt * stage;
    for (size_t k = 0; k < sp->n_pulses; k++) {
        double a, v, x;
        pulse_at(&sp->pulse[k], t, &a, &v, &x);
        add_dof(m, sp->pulse[k].dof, a, v, x);
    }
    add_records(sp, t, m);
}

void mgi_six_env_eval_at(const mgi_six_env_spec *s, double t, mgi_six_base_motion *m)
{
    memset(m, 0, sizeof *m);
    for (size_t k = 0; k < s->n_lines; k++) {
        const mgi_six_line *l = &s->line[k];
        double w = MGI_TWO_PI * l->freq_hz, ph = w * t + l->phase_rad;
        double c = cos(ph), sn = sin(ph);
        add_dof(m, l->dof, l->amp * c, l->amp / w * sn, -l->amp / (w * w) * c);
    }
    for (size_t k = 0; k < s->n_pulses; k++) {
        double a, v, x;
        pulse_at(&s->pulse[k], t, &a, &v, &x);
        add_dof(m, s->pulse[k].dof, a, v, x);
    }
    add_records(s, t, m);
}

void mgi_six_env_advance(mgi_six_env *e)
{
    for (size_t k = 0; k < e->n; k++) {
        mgi_six_phasor *p = &e->ph[k];
        double c = p->c * p->cf - p->s * p->sf, s = p->s * p->cf + p->c * p->sf;
        double fix = 0.5 * (3.0 - (c * c + s * s)); /* keeps |phasor| = 1 */
        p->c = c * fix, p->s = s * fix;
    }
    e->t += e->dt;
}

void mgi_six_env_slow_velocity(const mgi_six_env *e, double f_max_hz, double vel[3],
                               double angvel[3])
{
    for (int k = 0; k < 3; k++)
        vel[k] = angvel[k] = 0.0;
    for (size_t k = 0; k < e->n; k++) {
        const mgi_six_phasor *p = &e->ph[k];
        if (p->freq_hz >= f_max_hz)
            continue;
        if (p->dof < 3)
            vel[p->dof] += p->vel_amp * p->s;
        else
            angvel[p->dof - 3] += p->vel_amp * p->s;
    }
}
