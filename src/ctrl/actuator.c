/* Force command to coil currents: inversion, current and slew limits. */
#include "mgiso/ctrl_actuator.h"
#include "mgiso/ctrl_math.h"

/* Unlimited currents for force f at displacement x (x already clamped so
 * every gap is >= min_gap_m). */
static void raw_currents(const mgi_actuator *a, mgi_real f, mgi_real x, mgi_real i[2])
{
    const mgi_actuator_params *p = &a->p;
    i[1] = MGI_R(0.0);
    switch (p->kind) {
    case MGI_ACT_LORENTZ:
        i[0] = f * a->inv_gain;
        return;
    case MGI_ACT_MAGNET_PAIR:
        if (p->mode == MGI_ACT_EXACT) {
            mgi_ctrl_pair_currents(&a->pair, f, x, &i[0], &i[1]);
        } else {
            mgi_real ic = f / a->k_i_n_per_a;
            i[0] = p->bias_current_a + ic;
            i[1] = p->bias_current_a - ic;
        }
        return;
    case MGI_ACT_MAGNET_SINGLE:
    default: {
        mgi_real total = p->bias_force_n + f;
        if (p->mode == MGI_ACT_EXACT)
            i[0] = total > MGI_R(0.0) ? mgi_ctrl_magnet_current_a(p->kappa_n_m2_per_a2, total,
                                                                  p->gap0_m - x)
                                      : MGI_R(0.0);
        else
            i[0] = p->bias_current_a + (total - a->f_bias_n) / a->k_i_n_per_a;
        /* An attractive magnet cannot push: ask for a negative current,
         * which the unipolar limit clips to 0 and reports. */
        if (total < MGI_R(0.0))
            i[0] = -MGI_R(1.0);
        return;
    }
    }
}

/* Force along +x that currents i give at x (single: the total pull). */
static mgi_real force_of(const mgi_actuator *a, const mgi_real i[2], mgi_real x)
{
    const mgi_actuator_params *p = &a->p;
    if (p->kind == MGI_ACT_LORENTZ)
        return p->gain_n_per_a * i[0];
    if (p->kind == MGI_ACT_MAGNET_PAIR)
        return mgi_ctrl_pair_force_n(&a->pair, i[0], i[1], x);
    return mgi_ctrl_magnet_force_n(p->kappa_n_m2_per_a2, i[0], p->gap0_m - x);
}

/* Clip coil k to [lo, hi] and to the slew window; returns the signed
 * effect of the clip on the force: +1 if the force falls short of a
 * higher command, -1 of a lower one. Coil 1 (negative magnet) pulls -x. */
static int limit_coil(mgi_actuator *a, unsigned k, mgi_real want, mgi_real lo, mgi_real hi,
                      uint32_t *flags)
{
    mgi_real got = mgi_clamp(want, lo, hi);
    if (got != want)
        *flags |= MGI_FAULT_CURRENT_SAT;
    mgi_real prev = a->current_a[k], d = a->max_step_a, slewed = got;
    if (d != (mgi_real)INFINITY) { /* no slew limit: one test */
        slewed = mgi_clamp(got, prev - d, prev + d);
        if (slewed != got)
            *flags |= MGI_FAULT_SLEW;
    }
    a->current_a[k] = slewed;
    int dir = slewed < want ? 1 : (slewed > want ? -1 : 0);
    return k == 0 ? dir : -dir;
}

static mgi_real clamp_x(const mgi_actuator *a, mgi_real x, uint32_t *flags)
{
    if (a->p.kind == MGI_ACT_LORENTZ)
        return x;
    mgi_real span = a->p.gap0_m - a->p.min_gap_m;
    mgi_real lo = a->p.kind == MGI_ACT_MAGNET_PAIR ? -span : -INFINITY;
    mgi_real xc = mgi_clamp(x, lo, span);
    if (xc != x)
        *flags |= MGI_FAULT_GAP_CLAMP;
    return xc;
}

/* The voice coil: no gap, one bipolar coil. */
static void lorentz_step(mgi_actuator *a, mgi_real force_n, mgi_actuator_out *out)
{
    uint32_t flags = 0;
    const mgi_real max = a->p.current_max_a;
    const int dir = limit_coil(a, 0, force_n * a->inv_gain, -max, max, &flags);
    out->n_coils = 1u;
    out->current_a[0] = a->current_a[0];
    out->current_a[1] = MGI_R(0.0);
    out->force_n = a->p.gain_n_per_a * a->current_a[0];
    out->sat_dir = dir;
    out->flags = flags;
}

void mgi_actuator_step(mgi_actuator *a, mgi_real force_n, mgi_real x_m, mgi_actuator_out *out)
{
    if (!mgi_ctrl_finite(force_n) || !mgi_ctrl_finite(x_m)) {
        force_n = MGI_R(0.0);
        x_m = MGI_R(0.0);
    }
    if (a->p.kind == MGI_ACT_LORENTZ) {
        lorentz_step(a, force_n, out);
        return;
    }
    uint32_t flags = 0;
    mgi_real x = clamp_x(a, x_m, &flags), want[2];
    raw_currents(a, force_n, x, want);
    mgi_real max = a->p.current_max_a;
    mgi_real lo = a->p.kind == MGI_ACT_LORENTZ ? -max : MGI_R(0.0);
    out->n_coils = a->p.kind == MGI_ACT_MAGNET_PAIR ? 2u : 1u;
    int dir = 0;
    for (unsigned k = 0; k < out->n_coils; k++)
        dir += limit_coil(a, k, want[k], lo, max, &flags);
    for (unsigned k = 0; k < MGI_ACT_MAX_COILS; k++)
        out->current_a[k] = k < out->n_coils ? a->current_a[k] : MGI_R(0.0);
    out->force_n = force_of(a, a->current_a, x);
    out->sat_dir = dir > 0 ? 1 : (dir < 0 ? -1 : 0);
    out->flags = flags;
}

void mgi_actuator_reset(mgi_actuator *a)
{
    mgi_real rest[2];
    raw_currents(a, MGI_R(0.0), MGI_R(0.0), rest);
    mgi_real max = a->p.current_max_a;
    mgi_real lo = a->p.kind == MGI_ACT_LORENTZ ? -max : MGI_R(0.0);
    a->current_a[0] = mgi_clamp(rest[0], lo, max);
    a->current_a[1] = a->p.kind == MGI_ACT_MAGNET_PAIR ? mgi_clamp(rest[1], lo, max) : MGI_R(0.0);
}
