/* Actuator mapping: parameter checks and derived constants. */
#include "mgiso/ctrl_actuator.h"
#include "mgiso/ctrl_math.h"

/* > 0 and not NaN; +INFINITY allowed (no limit). */
static bool positive_or_inf(mgi_real x)
{
    return x == x && x > MGI_R(0.0);
}

static mgi_ctrl_status check_common(const mgi_actuator_params *p)
{
    if (p->fs_hz != p->fs_hz || p->current_max_a != p->current_max_a ||
        p->slew_a_per_s != p->slew_a_per_s)
        return MGI_CTRL_NANINF;
    if (!mgi_ctrl_positive(p->fs_hz) || !positive_or_inf(p->current_max_a) ||
        !(p->slew_a_per_s >= MGI_R(0.0)))
        return MGI_CTRL_ARGUMENT_ERROR;
    if ((unsigned)p->kind > MGI_ACT_MAGNET_SINGLE || (unsigned)p->mode > MGI_ACT_LINEAR)
        return MGI_CTRL_ARGUMENT_ERROR;
    return MGI_CTRL_OK;
}

static mgi_ctrl_status check_magnet(const mgi_actuator_params *p)
{
    if (!mgi_ctrl_finite(p->kappa_n_m2_per_a2) || !mgi_ctrl_finite(p->gap0_m) ||
        !mgi_ctrl_finite(p->min_gap_m) || !mgi_ctrl_finite(p->bias_current_a) ||
        !mgi_ctrl_finite(p->bias_force_n))
        return MGI_CTRL_NANINF;
    if (!(p->kappa_n_m2_per_a2 > MGI_R(0.0)) || !(p->gap0_m > MGI_R(0.0)) ||
        !(p->min_gap_m > MGI_R(0.0)) || !(p->min_gap_m < p->gap0_m))
        return MGI_CTRL_ARGUMENT_ERROR;
    bool needs_bias = p->kind == MGI_ACT_MAGNET_PAIR || p->mode == MGI_ACT_LINEAR;
    if (needs_bias && !(p->bias_current_a > MGI_R(0.0) && p->bias_current_a <= p->current_max_a))
        return MGI_CTRL_ARGUMENT_ERROR;
    if (p->kind == MGI_ACT_MAGNET_SINGLE && !(p->bias_force_n >= MGI_R(0.0)))
        return MGI_CTRL_ARGUMENT_ERROR;
    return MGI_CTRL_OK;
}

static void derive(mgi_actuator *a)
{
    const mgi_actuator_params *p = &a->p;
    a->pair.kappa_n_m2_per_a2 = p->kappa_n_m2_per_a2;
    a->pair.bias_current_a = p->bias_current_a;
    a->pair.gap0_m = p->gap0_m;
    a->k_i_n_per_a = MGI_R(0.0);
    a->f_bias_n = MGI_R(0.0);
    if (p->kind == MGI_ACT_MAGNET_PAIR) {
        a->k_i_n_per_a = mgi_ctrl_pair_current_gain(&a->pair);
    } else if (p->kind == MGI_ACT_MAGNET_SINGLE) {
        mgi_real h0 = p->gap0_m;
        a->k_i_n_per_a = MGI_R(2.0) * p->kappa_n_m2_per_a2 * p->bias_current_a / (h0 * h0);
        a->f_bias_n = mgi_ctrl_magnet_force_n(p->kappa_n_m2_per_a2, p->bias_current_a, h0);
    }
    bool slew = p->slew_a_per_s > MGI_R(0.0) && mgi_ctrl_finite(p->slew_a_per_s);
    a->max_step_a = slew ? p->slew_a_per_s / p->fs_hz : (mgi_real)INFINITY;
}

mgi_ctrl_status mgi_actuator_init(mgi_actuator *a, const mgi_actuator_params *p)
{
    mgi_ctrl_status st = check_common(p);
    if (st != MGI_CTRL_OK)
        return st;
    if (p->kind == MGI_ACT_LORENTZ) {
        if (!mgi_ctrl_finite(p->gain_n_per_a))
            return MGI_CTRL_NANINF;
        if (!(p->gain_n_per_a > MGI_R(0.0)))
            return MGI_CTRL_ARGUMENT_ERROR;
    } else if ((st = check_magnet(p)) != MGI_CTRL_OK) {
        return st;
    }
    a->p = *p;
    derive(a);
    mgi_actuator_reset(a);
    return MGI_CTRL_OK;
}
