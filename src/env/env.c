/* The environment: summed base and force sources, and Table I. */
#include "mgiso/env.h"

#include <math.h>
#include <string.h>

#include "mgiso/units.h"

void mgi_env_init(mgi_env *e)
{
    memset(e, 0, sizeof *e);
}

void mgi_env_free(mgi_env *e)
{
    for (size_t i = 0; i < e->n_base; i++)
        mgi_env_source_free(&e->base[i]);
    for (size_t i = 0; i < e->n_force; i++)
        mgi_env_source_free(&e->force[i]);
    e->n_base = e->n_force = 0;
}

static mgi_status add(mgi_env_source *list, size_t *n, mgi_env_source *s, mgi_error *err)
{
    if (*n >= MGI_ENV_MAX_SOURCES) {
        mgi_env_source_free(s);
        return mgi_error_set(err, MGI_EINVAL, "environment: more than %d sources",
                             MGI_ENV_MAX_SOURCES);
    }
    list[(*n)++] = *s;
    memset(s, 0, sizeof *s);
    return MGI_OK;
}

mgi_status mgi_env_add_base(mgi_env *e, mgi_env_source *s, mgi_error *err)
{
    return add(e->base, &e->n_base, s, err);
}

mgi_status mgi_env_add_force(mgi_env *e, mgi_env_source *s, mgi_error *err)
{
    return add(e->force, &e->n_force, s, err);
}

static double sum(const mgi_env_source *list, size_t n, int axis, double t)
{
    double a = 0.0;
    for (size_t i = 0; i < n; i++)
        if (list[i].axis == axis)
            a += mgi_env_source_eval(&list[i], t, NULL, NULL);
    return a;
}

double mgi_env_base_accel(const mgi_env *e, int axis, double t)
{
    return sum(e->base, e->n_base, axis, t);
}

double mgi_env_force(const mgi_env *e, int axis, double t)
{
    return sum(e->force, e->n_force, axis, t);
}

static void fill(const mgi_env_source *list, size_t n_src, int axis, double t0, double dt,
                 size_t n, double *out)
{
    memset(out, 0, n * sizeof *out);
    for (size_t i = 0; i < n_src; i++)
        if (list[i].axis == axis)
            mgi_env_source_fill(&list[i], t0, dt, n, out);
}

void mgi_env_fill(const mgi_env *e, int axis, double t0, double dt, size_t n, double *base,
                  double *force)
{
    fill(e->base, e->n_base, axis, t0, dt, n, base);
    fill(e->force, e->n_force, axis, t0, dt, n, force);
}

void mgi_env_base_motion(const mgi_env *e, int axis, double t, double *a, double *v, double *p)
{
    double as = 0.0, vs = 0.0, ps = 0.0;
    for (size_t i = 0; i < e->n_base; i++) {
        if (e->base[i].axis != axis)
            continue;
        double vi, pi;
        as += mgi_env_source_eval(&e->base[i], t, &vi, &pi);
        vs += vi;
        ps += pi;
    }
    *a = as;
    *v = vs;
    *p = ps;
}

double mgi_env_max_hz(const mgi_env *e)
{
    double m = 0.0;
    for (size_t i = 0; i < e->n_base; i++)
        m = fmax(m, mgi_env_source_max_hz(&e->base[i]));
    for (size_t i = 0; i < e->n_force; i++)
        m = fmax(m, mgi_env_source_max_hz(&e->force[i]));
    return m;
}

/* --- TP-2984 Table I ------------------------------------------------------ */

static const struct {
    const char *name;
    double level_g;
} table1[MGI_TABLE1_COUNT] = {
    [MGI_TABLE1_DRAG] = { "drag", 1e-7 },
    [MGI_TABLE1_GRAVITY_GRADIENT] = { "gravity-gradient", 1e-7 },
    [MGI_TABLE1_LIGHT_PRESSURE] = { "light-pressure", 1e-8 },
    [MGI_TABLE1_ORBITAL_THRUSTER] = { "orbital-thruster", 2e-2 },
    [MGI_TABLE1_CREW_MOTION] = { "crew-motion", 2e-3 },
    [MGI_TABLE1_KU_ANTENNA] = { "ku-antenna", 2e-4 },
    [MGI_TABLE1_ATTITUDE_THRUSTER] = { "attitude-thruster", 1e-4 },
    [MGI_TABLE1_CREW_PUSHOFF] = { "crew-pushoff", 1e-4 },
};

void mgi_table1_defaults(mgi_table1_opts *o)
{
    o->orbit_s = 5400.0;
    o->attitude_period_s = 20.0;
    o->pushoff_period_s = 30.0;
    o->attitude_start_s = 3.0;
    o->pushoff_start_s = 7.0;
    o->crew_components = 200;
    o->seed = 1;
}

const char *mgi_table1_name(mgi_table1_source k)
{
    return (unsigned)k < MGI_TABLE1_COUNT ? table1[k].name : "?";
}

double mgi_table1_level_g(mgi_table1_source k)
{
    return (unsigned)k < MGI_TABLE1_COUNT ? table1[k].level_g : 0.0;
}

mgi_status mgi_table1_make(mgi_table1_source k, double scale, const mgi_table1_opts *o,
                           mgi_env_source *out, mgi_error *err)
{
    if ((unsigned)k >= MGI_TABLE1_COUNT)
        return mgi_error_set(err, MGI_EINVAL, "unknown Table I source");
    const double amp = scale * table1[k].level_g * MGI_G0_M_S2, f_orbit = 1.0 / o->orbit_s;
    switch (k) {
    case MGI_TABLE1_DRAG:
        return mgi_env_sine(out, amp, f_orbit, 0.0, err);
    case MGI_TABLE1_GRAVITY_GRADIENT: /* quarter-orbit apart from drag */
        return mgi_env_sine(out, amp, f_orbit, 0.5 * MGI_PI, err);
    case MGI_TABLE1_LIGHT_PRESSURE:
        return mgi_env_sine(out, amp, f_orbit, 0.25 * MGI_PI, err);
    case MGI_TABLE1_ORBITAL_THRUSTER:
        return mgi_env_sine(out, amp, 9.0, 0.0, err);
    case MGI_TABLE1_CREW_MOTION:
        return mgi_env_random(out, amp, 5.0, 20.0, o->crew_components, o->seed, err);
    case MGI_TABLE1_KU_ANTENNA:
        return mgi_env_sine(out, amp, 17.0, 0.0, err);
    case MGI_TABLE1_ATTITUDE_THRUSTER:
        return mgi_env_pulse(out, amp, 1.0, o->attitude_start_s, o->attitude_period_s, true, err);
    case MGI_TABLE1_CREW_PUSHOFF:
        return mgi_env_pulse(out, amp, 1.0, o->pushoff_start_s, o->pushoff_period_s, true, err);
    default:
        return mgi_error_set(err, MGI_EINVAL, "unknown Table I source");
    }
}
