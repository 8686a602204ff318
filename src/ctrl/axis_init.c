/* The 1-DOF controller: defaults, parameter checks and wiring. */
#include "mgiso/ctrl_axis.h"
#include "mgiso/ctrl_math.h"

void mgi_axis_ctrl_default(mgi_axis_ctrl_params *p)
{
    mgi_actuator_params act = { 0 };
    p->fs_hz = MGI_R(5000.0);
    p->gap_nominal_m = MGI_R(0.0);
    p->gap_sign = MGI_R(1.0);
    p->gap_min_m = MGI_R(0.0);
    p->gap_max_m = MGI_R(0.0);
    p->accel_max_mps2 = (mgi_real)INFINITY;
    p->stuck_samples = 0;
    mgi_axis_law_default(&p->law);
    act.kind = MGI_ACT_LORENTZ;
    act.mode = MGI_ACT_EXACT;
    act.fs_hz = p->fs_hz;
    act.gain_n_per_a = MGI_R(1.0);
    act.current_max_a = (mgi_real)INFINITY;
    p->act = act;
}

static mgi_ctrl_status check_own(const mgi_axis_ctrl_params *p, const char **why)
{
    if (!mgi_ctrl_positive(p->fs_hz))
        *why = "fs_hz must be finite and > 0";
    else if (!mgi_ctrl_finite(p->gap_nominal_m))
        *why = "gap_nominal_m must be finite";
    else if (p->gap_sign != MGI_R(1.0) && p->gap_sign != MGI_R(-1.0))
        *why = "gap_sign must be +1 or -1";
    else if (p->gap_min_m != p->gap_min_m || p->gap_max_m != p->gap_max_m)
        *why = "gap_min_m and gap_max_m must not be NaN";
    else if (p->accel_max_mps2 != p->accel_max_mps2 || !(p->accel_max_mps2 > MGI_R(0.0)))
        *why = "accel_max_mps2 must be > 0 (INFINITY = no check)";
    else if (p->stuck_samples == 1)
        *why = "stuck_samples out of range (0 = off, or >= 2)";
    else
        return MGI_CTRL_OK;
    bool nan = p->fs_hz != p->fs_hz || p->gap_nominal_m != p->gap_nominal_m ||
               p->gap_sign != p->gap_sign || p->gap_min_m != p->gap_min_m ||
               p->gap_max_m != p->gap_max_m || p->accel_max_mps2 != p->accel_max_mps2;
    return nan ? MGI_CTRL_NANINF : MGI_CTRL_ARGUMENT_ERROR;
}

mgi_ctrl_status mgi_axis_ctrl_check(const mgi_axis_ctrl_params *p, const char **culprit)
{
    const char *why = NULL;
    mgi_ctrl_status st = check_own(p, &why);
    if (st == MGI_CTRL_OK) {
        /* The sub-blocks run at the controller's rate, whatever they say. */
        mgi_axis_law_params law = p->law;
        mgi_actuator_params act = p->act;
        law.fs_hz = p->fs_hz;
        act.fs_hz = p->fs_hz;
        st = mgi_axis_law_check(&law, &why);
        if (st == MGI_CTRL_OK)
            st = mgi_actuator_check(&act, &why);
    }
    if (culprit)
        *culprit = st == MGI_CTRL_OK ? NULL : why;
    return st;
}

static mgi_ctrl_status init_sensors(mgi_axis_ctrl *s)
{
    const mgi_axis_ctrl_params *p = &s->p;
    mgi_real amax = p->accel_max_mps2;
    mgi_ctrl_status st = mgi_sensor_init(&s->gap, p->gap_nominal_m, p->gap_min_m, p->gap_max_m,
                                         p->stuck_samples);
    if (st == MGI_CTRL_OK)
        st = mgi_sensor_init(&s->base, MGI_R(0.0), -amax, amax, p->stuck_samples);
    if (st == MGI_CTRL_OK)
        st = mgi_sensor_init(&s->payload, MGI_R(0.0), -amax, amax, p->stuck_samples);
    return st;
}

mgi_ctrl_status mgi_axis_ctrl_init(mgi_axis_ctrl *s, const mgi_axis_ctrl_params *p)
{
    mgi_ctrl_status st = mgi_axis_ctrl_check(p, NULL);
    if (st != MGI_CTRL_OK)
        return st;
    s->p = *p;
    s->p.law.fs_hz = p->fs_hz;
    s->p.act.fs_hz = p->fs_hz;
    if ((st = mgi_axis_law_init(&s->law, &s->p.law)) != MGI_CTRL_OK ||
        (st = mgi_actuator_init(&s->act, &s->p.act)) != MGI_CTRL_OK ||
        (st = init_sensors(s)) != MGI_CTRL_OK)
        return st;
    s->uses = 0;
    if (s->law.use_rel || p->act.kind != MGI_ACT_LORENTZ)
        s->uses |= MGI_AXIS_USES_GAP;
    if (s->law.use_base)
        s->uses |= MGI_AXIS_USES_BASE;
    if (s->law.use_payload)
        s->uses |= MGI_AXIS_USES_PAYLOAD;
    mgi_axis_ctrl_reset(s);
    return MGI_CTRL_OK;
}
