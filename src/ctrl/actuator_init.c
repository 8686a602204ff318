/* Actuator mapping: parameter checks and derived constants. */
#include "mgiso/ctrl_actuator.h"
#include "mgiso/ctrl_math.h"

/* > 0 and not NaN; +INFINITY allowed (no limit). */
static bool positive_or_inf(mgi_real x)
{
    return x == x && x > MGI_R(0.0);
}

/* NaN is NANINF, anything else out of range ARGUMENT_ERROR. */
static mgi_ctrl_status st_of(mgi_real v)
{
    return v != v ? MGI_CTRL_NANINF : MGI_CTRL_ARGUMENT_ERROR;
}

/* Records the culprit and returns st. */
static mgi_ctrl_status bad(mgi_ctrl_status st, const char *msg, const char **why)
{
    *why = msg;
    return st;
}

static mgi_ctrl_status check_common(const mgi_actuator_params *p, const char **why)
{
    if (!mgi_ctrl_positive(p->fs_hz))
        return bad(st_of(p->fs_hz), "fs_hz must be finite and > 0", why);
    if (!positive_or_inf(p->current_max_a))
        return bad(st_of(p->current_max_a), "current_max_a must be > 0 (INFINITY allowed)", why);
    if (!(p->slew_a_per_s >= MGI_R(0.0)))
        return bad(st_of(p->slew_a_per_s), "slew_a_per_s must be >= 0 (0 = unlimited)", why);
    if ((unsigned)p->kind > MGI_ACT_MAGNET_SINGLE)
        return bad(MGI_CTRL_ARGUMENT_ERROR, "kind must be LORENTZ, MAGNET_PAIR or MAGNET_SINGLE",
                   why);
    if ((unsigned)p->mode > MGI_ACT_LINEAR)
        return bad(MGI_CTRL_ARGUMENT_ERROR, "mode must be EXACT or LINEAR", why);
    return MGI_CTRL_OK;
}

static mgi_ctrl_status check_magnet(const mgi_actuator_params *p, const char **why)
{
    if (!mgi_ctrl_positive(p->kappa_n_m2_per_a2))
        return bad(st_of(p->kappa_n_m2_per_a2), "kappa_n_m2_per_a2 must be finite and > 0", why);
    if (!mgi_ctrl_positive(p->gap0_m))
        return bad(st_of(p->gap0_m), "gap0_m must be finite and > 0", why);
    if (!mgi_ctrl_positive(p->min_gap_m) || !(p->min_gap_m < p->gap0_m))
        return bad(st_of(p->min_gap_m), "min_gap_m out of range (0 < min_gap_m < gap0_m)",
                   why);
    bool needs_bias = p->kind == MGI_ACT_MAGNET_PAIR || p->mode == MGI_ACT_LINEAR;
    if (needs_bias &&
        !(mgi_ctrl_positive(p->bias_current_a) && p->bias_current_a <= p->current_max_a))
        return bad(st_of(p->bias_current_a),
                   "bias_current_a out of range (0 < bias_current_a <= current_max_a)", why);
    if (p->kind == MGI_ACT_MAGNET_SINGLE &&
        !(mgi_ctrl_finite(p->bias_force_n) && p->bias_force_n >= MGI_R(0.0)))
        return bad(st_of(p->bias_force_n), "bias_force_n must be finite and >= 0", why);
    return MGI_CTRL_OK;
}

mgi_ctrl_status mgi_actuator_check(const mgi_actuator_params *p, const char **culprit)
{
    const char *why = "";
    mgi_ctrl_status st = check_common(p, &why);
    if (st == MGI_CTRL_OK && p->kind == MGI_ACT_LORENTZ && !mgi_ctrl_positive(p->gain_n_per_a))
        st = bad(st_of(p->gain_n_per_a), "gain_n_per_a must be finite and > 0", &why);
    else if (st == MGI_CTRL_OK && p->kind != MGI_ACT_LORENTZ)
        st = check_magnet(p, &why);
    if (culprit)
        *culprit = st == MGI_CTRL_OK ? NULL : why;
    return st;
}

static void derive(mgi_actuator *a)
{
    const mgi_actuator_params *p = &a->p;
    a->pair.kappa_n_m2_per_a2 = p->kappa_n_m2_per_a2;
    a->pair.bias_current_a = p->bias_current_a;
    a->pair.gap0_m = p->gap0_m;
    a->k_i_n_per_a = MGI_R(0.0);
    a->f_bias_n = MGI_R(0.0);
    a->inv_gain = p->kind == MGI_ACT_LORENTZ ? MGI_R(1.0) / p->gain_n_per_a : MGI_R(0.0);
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
    mgi_ctrl_status st = mgi_actuator_check(p, NULL);
    if (st != MGI_CTRL_OK)
        return st;
    a->p = *p;
    derive(a);
    mgi_actuator_reset(a);
    return MGI_CTRL_OK;
}
