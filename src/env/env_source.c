/* Disturbance sources as closed-form functions of time with exact
 * integrals (see env_source.h for why). */
#include "mgiso/env_source.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include "mgiso/units.h"

static mgi_status positive(mgi_error *err, const char *what, double v, const char *unit)
{
    if (!isfinite(v) || v <= 0.0)
        return mgi_error_set(err, MGI_EINVAL, "%s = %g out of range (> 0 %s)", what, v, unit);
    return MGI_OK;
}

static void clear(mgi_env_source *s, mgi_env_kind kind, double amp)
{
    memset(s, 0, sizeof *s);
    s->kind = kind;
    s->amp = amp;
}

mgi_status mgi_env_sine(mgi_env_source *s, double amp, double freq_hz, double phase_rad,
                        mgi_error *err)
{
    mgi_status st;
    clear(s, MGI_ENV_SINE, amp);
    if (!isfinite(amp) || (st = positive(err, "sine frequency", freq_hz, "Hz")))
        return isfinite(amp) ? st : mgi_error_set(err, MGI_EINVAL, "sine amplitude not finite");
    if (!isfinite(phase_rad))
        return mgi_error_set(err, MGI_EINVAL, "sine phase not finite");
    s->freq_hz = freq_hz;
    s->phase_rad = phase_rad;
    return MGI_OK;
}

mgi_status mgi_env_stepped_sine(mgi_env_source *s, double amp, const double *freq_hz,
                                size_t n, double dwell_s, mgi_error *err)
{
    mgi_status st;
    clear(s, MGI_ENV_STEPPED_SINE, amp);
    if (n < 1 || n > MGI_ENV_MAX_STEPS)
        return mgi_error_set(err, MGI_EINVAL, "stepped sine: %zu frequencies (accepted: 1 to %d)",
                             n, MGI_ENV_MAX_STEPS);
    if ((st = positive(err, "stepped sine dwell", dwell_s, "s")))
        return st;
    s->n_steps = n;
    s->step_t0[0] = 0.0;
    for (size_t k = 0; k < n; k++) {
        if ((st = positive(err, "stepped sine frequency", freq_hz[k], "Hz")))
            return st;
        /* Whole cycles, so that the integrals return to zero at the end. */
        const double cycles = ceil(dwell_s * freq_hz[k] - 1e-9);
        s->step_hz[k] = freq_hz[k];
        s->step_t0[k + 1] = s->step_t0[k] + fmax(cycles, 1.0) / freq_hz[k];
    }
    return MGI_OK;
}

mgi_status mgi_env_random(mgi_env_source *s, double amp, double f_lo_hz, double f_hi_hz,
                          size_t n_comp, unsigned long seed, mgi_error *err)
{
    mgi_status st;
    clear(s, MGI_ENV_RANDOM, amp);
    if ((st = positive(err, "random band low edge", f_lo_hz, "Hz")))
        return st;
    if (!(f_hi_hz > f_lo_hz) || !isfinite(f_hi_hz))
        return mgi_error_set(err, MGI_EINVAL, "random band high edge %g Hz out of range (> %g Hz)",
                             f_hi_hz, f_lo_hz);
    if (n_comp < 1 || n_comp > MGI_ENV_MAX_COMPONENTS)
        return mgi_error_set(err, MGI_EINVAL, "random: %zu components (accepted: 1 to %d)",
                             n_comp, MGI_ENV_MAX_COMPONENTS);
    s->comp_w = malloc(3 * n_comp * sizeof *s->comp_w);
    gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
    if (!s->comp_w || !r) {
        gsl_rng_free(r);
        mgi_env_source_free(s);
        return mgi_error_set(err, MGI_ENOMEM, "random source: out of memory");
    }
    gsl_rng_set(r, seed);
    s->comp_amp = s->comp_w + n_comp;
    s->comp_phase = s->comp_amp + n_comp;
    s->n_comp = n_comp;
    s->f_lo_hz = f_lo_hz;
    s->f_hi_hz = f_hi_hz;
    double power = 0.0;
    for (size_t k = 0; k < n_comp; k++) {
        s->comp_w[k] = MGI_TWO_PI * (f_lo_hz + (f_hi_hz - f_lo_hz) * gsl_rng_uniform(r));
        s->comp_amp[k] = gsl_ran_rayleigh(r, 1.0);
        s->comp_phase[k] = MGI_TWO_PI * gsl_rng_uniform(r);
        power += 0.5 * s->comp_amp[k] * s->comp_amp[k];
    }
    gsl_rng_free(r);
    /* Scale to the requested RMS exactly (sum of A^2/2 = amp^2). */
    const double scale = power > 0.0 ? amp / sqrt(power) : 0.0;
    for (size_t k = 0; k < n_comp; k++)
        s->comp_amp[k] *= scale;
    return MGI_OK;
}

mgi_status mgi_env_pulse(mgi_env_source *s, double amp, double freq_hz, double start_s,
                         double period_s, bool alternate, mgi_error *err)
{
    mgi_status st;
    clear(s, MGI_ENV_PULSE, amp);
    if ((st = positive(err, "pulse frequency", freq_hz, "Hz")))
        return st;
    if (!isfinite(start_s) || start_s < 0.0)
        return mgi_error_set(err, MGI_EINVAL, "pulse start %g s out of range (>= 0 s)", start_s);
    if (!isfinite(period_s) || (period_s != 0.0 && period_s < 1.0 / freq_hz))
        return mgi_error_set(err, MGI_EINVAL,
                             "pulse period %g s out of range (0 = once, or >= 1/f = %g s)",
                             period_s, 1.0 / freq_hz);
    s->freq_hz = freq_hz;
    s->start_s = start_s;
    s->period_s = period_s;
    s->alternate = alternate;
    return MGI_OK;
}

void mgi_env_source_free(mgi_env_source *s)
{
    free(s->comp_w);
    free(s->rec.t_s);
    s->comp_w = s->comp_amp = s->comp_phase = NULL;
    s->rec.t_s = s->rec.a = s->rec.v = s->rec.p = NULL;
    s->n_comp = s->rec.n = 0;
}

double mgi_env_source_max_hz(const mgi_env_source *s)
{
    switch (s->kind) {
    case MGI_ENV_SINE:
    case MGI_ENV_PULSE:
        return s->freq_hz;
    case MGI_ENV_RANDOM:
        return s->f_hi_hz;
    case MGI_ENV_STEPPED_SINE: {
        double m = 0.0;
        for (size_t k = 0; k < s->n_steps; k++)
            m = fmax(m, s->step_hz[k]);
        return m;
    }
    case MGI_ENV_RECORD: {
        const mgi_env_record *r = &s->rec;
        return 0.5 * (double)(r->n - 1) / (r->t_s[r->n - 1] - r->t_s[0]);
    }
    default:
        return 0.0;
    }
}

/* --- evaluation ------------------------------------------------------------ */

static void put(double *v, double *p, double vv, double pp)
{
    if (v)
        *v = vv;
    if (p)
        *p = pp;
}

/* Cosine convention: a = A cos(th) starts with zero velocity A/w sin(th)
 * at th = 0, so a source switched on at t = 0 gives a leaky integrator
 * (the controller's velocity estimate) no offset to bleed off. */
static double eval_sine(double amp, double w, double th, double *v, double *p)
{
    const double cs = cos(th);
    if (v || p)
        put(v, p, amp / w * sin(th), -amp / (w * w) * cs);
    return amp * cs;
}

/* Index k with t0[k] <= t < t0[k+1] in an ascending array of n+1 edges. */
static size_t bracket(const double *t0, size_t n, double t)
{
    size_t lo = 0, hi = n;
    while (hi - lo > 1) {
        size_t mid = (lo + hi) / 2;
        if (t0[mid] <= t)
            lo = mid;
        else
            hi = mid;
    }
    return lo;
}

static double eval_stepped(const mgi_env_source *s, double t, double *v, double *p)
{
    put(v, p, 0.0, 0.0);
    if (t < 0.0 || t >= s->step_t0[s->n_steps])
        return 0.0;
    const size_t k = bracket(s->step_t0, s->n_steps, t);
    const double w = MGI_TWO_PI * s->step_hz[k], tau = t - s->step_t0[k], th = w * tau;
    if (v || p)
        put(v, p, s->amp / w * sin(th), s->amp / (w * w) * (1.0 - cos(th)));
    return s->amp * cos(th);
}

static double eval_random(const mgi_env_source *s, double t, double *v, double *p)
{
    double a = 0.0, vs = 0.0, ps = 0.0;
    for (size_t k = 0; k < s->n_comp; k++) {
        double vk, pk;
        a += eval_sine(s->comp_amp[k], s->comp_w[k], s->comp_w[k] * t + s->comp_phase[k],
                       (v || p) ? &vk : NULL, (v || p) ? &pk : NULL);
        if (v || p) {
            vs += vk;
            ps += pk;
        }
    }
    put(v, p, vs, ps);
    return a;
}

static double eval_pulse(const mgi_env_source *s, double t, double *v, double *p)
{
    put(v, p, 0.0, 0.0);
    if (t < s->start_s)
        return 0.0;
    const double w = MGI_TWO_PI * s->freq_hz, d = 1.0 / s->freq_hz;
    const double k = s->period_s > 0.0 ? floor((t - s->start_s) / s->period_s) : 0.0;
    const double tau = t - s->start_s - k * s->period_s;
    const bool odd = fmod(k, 2.0) == 1.0;
    const double sign = (s->alternate && odd) ? -1.0 : 1.0, amp = sign * s->amp;
    /* Net displacement of one pulse, and of those before this one. */
    const double step = s->amp * d / w;
    const double before = s->alternate ? (odd ? step : 0.0) : k * step;
    if (tau >= d) {
        put(v, p, 0.0, before + amp * d / w);
        return 0.0;
    }
    const double th = w * tau;
    put(v, p, amp / w * (1.0 - cos(th)), before + amp / w * (tau - sin(th) / w));
    return amp * sin(th);
}

static double eval_record(const mgi_env_record *r, double t, double *v, double *p)
{
    const size_t last = r->n - 1;
    if (t <= r->t_s[0] || t >= r->t_s[last]) {
        const size_t i = t <= r->t_s[0] ? 0 : last;
        /* Outside the record the base coasts: no acceleration. */
        put(v, p, r->v[i], r->p[i] + r->v[i] * (t - r->t_s[i]));
        return 0.0;
    }
    const size_t i = bracket(r->t_s, last, t);
    const double dt = r->t_s[i + 1] - r->t_s[i], tau = t - r->t_s[i];
    const double slope = (r->a[i + 1] - r->a[i]) / dt;
    if (v || p)
        put(v, p, r->v[i] + r->a[i] * tau + 0.5 * slope * tau * tau,
            r->p[i] + r->v[i] * tau + 0.5 * r->a[i] * tau * tau + slope * tau * tau * tau / 6.0);
    return r->a[i] + slope * tau;
}

double mgi_env_source_eval(const mgi_env_source *s, double t, double *v, double *p)
{
    switch (s->kind) {
    case MGI_ENV_SINE: {
        const double w = MGI_TWO_PI * s->freq_hz;
        return eval_sine(s->amp, w, w * t + s->phase_rad, v, p);
    }
    case MGI_ENV_STEPPED_SINE:
        return eval_stepped(s, t, v, p);
    case MGI_ENV_RANDOM:
        return eval_random(s, t, v, p);
    case MGI_ENV_PULSE:
        return eval_pulse(s, t, v, p);
    case MGI_ENV_RECORD:
        return eval_record(&s->rec, t, v, p);
    default:
        put(v, p, 0.0, 0.0);
        return 0.0;
    }
}

/* amp cos(w (t0 + k dt) + ph) added to out[k], by rotation. */
static void fill_cos(double amp, double w, double ph, double t0, double dt, size_t n,
                     double *out)
{
    double c = cos(w * t0 + ph), sn = sin(w * t0 + ph);
    const double cd = cos(w * dt), sd = sin(w * dt);
    for (size_t k = 0; k < n; k++) {
        out[k] += amp * c;
        const double c1 = c * cd - sn * sd;
        sn = sn * cd + c * sd;
        c = c1;
    }
}

void mgi_env_source_fill(const mgi_env_source *s, double t0, double dt, size_t n, double *out)
{
    if (s->kind == MGI_ENV_SINE) {
        fill_cos(s->amp, MGI_TWO_PI * s->freq_hz, s->phase_rad, t0, dt, n, out);
        return;
    }
    if (s->kind == MGI_ENV_RANDOM) {
        for (size_t c = 0; c < s->n_comp; c++)
            fill_cos(s->comp_amp[c], s->comp_w[c], s->comp_phase[c], t0, dt, n, out);
        return;
    }
    for (size_t k = 0; k < n; k++)
        out[k] += mgi_env_source_eval(s, t0 + (double)k * dt, NULL, NULL);
}
