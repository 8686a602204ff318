/* The axis law: defaults, modal gains, parameter checks and filter design. */
#include "mgiso/ctrl_law.h"
#include "mgiso/ctrl_math.h"

void mgi_axis_law_default(mgi_axis_law_params *p)
{
    static const mgi_biquad_coeffs unit = { MGI_R(1.0), MGI_R(0.0), MGI_R(0.0), MGI_R(0.0),
                                            MGI_R(0.0) };
    mgi_axis_gains g = { MGI_R(0.0), MGI_R(0.0), MGI_R(0.0), MGI_R(1.0), MGI_R(0.0),
                         MGI_R(0.0) };
    p->fs_hz = MGI_R(5000.0);
    p->gains = g;
    p->deriv_hz = MGI_R(0.0);
    p->leak_hz = MGI_R(0.01);
    p->dcblock_hz = MGI_R(0.0);
    p->force_min_n = -(mgi_real)INFINITY;
    p->force_max_n = (mgi_real)INFINITY;
    p->integral_max_n = (mgi_real)INFINITY;
    p->n_shaping = 0;
    for (unsigned k = 0; k < MGI_AXIS_MAX_SHAPING; k++)
        p->shaping[k] = unit;
}

mgi_ctrl_status mgi_axis_gains_modal(mgi_real mass_kg, mgi_real fn_hz, mgi_real zeta,
                                     mgi_real integral_hz, mgi_axis_gains *out)
{
    if (!mgi_ctrl_finite(mass_kg) || !mgi_ctrl_finite(fn_hz) || !mgi_ctrl_finite(zeta) ||
        !mgi_ctrl_finite(integral_hz))
        return MGI_CTRL_NANINF;
    if (!(mass_kg > MGI_R(0.0)) || !(fn_hz > MGI_R(0.0)) || !(zeta >= MGI_R(0.0)) ||
        !(integral_hz >= MGI_R(0.0)))
        return MGI_CTRL_ARGUMENT_ERROR;
    mgi_real wn = MGI_CTRL_TWO_PI * fn_hz;
    out->k_n_per_m = mass_kg * wn * wn;
    out->c_ns_per_m = MGI_R(2.0) * zeta * wn * mass_kg;
    out->ki_n_per_ms = out->k_n_per_m * MGI_CTRL_TWO_PI * integral_hz;
    out->ff_gain = MGI_R(1.0);
    out->gv_ns_per_m = MGI_R(0.0);
    out->ga_ns2_per_m = MGI_R(0.0);
    return MGI_CTRL_OK;
}

static mgi_ctrl_status check_gains(const mgi_axis_gains *g)
{
    const mgi_real v[6] = { g->k_n_per_m, g->c_ns_per_m, g->ki_n_per_ms,
                            g->ff_gain, g->gv_ns_per_m, g->ga_ns2_per_m };
    for (unsigned k = 0; k < 6; k++)
        if (!mgi_ctrl_finite(v[k]))
            return MGI_CTRL_NANINF;
    for (unsigned k = 0; k < 6; k++)
        if (k != 3 && v[k] < MGI_R(0.0))
            return MGI_CTRL_ARGUMENT_ERROR;
    return MGI_CTRL_OK;
}

static mgi_ctrl_status check_limits(const mgi_axis_law_params *p)
{
    if (p->force_min_n != p->force_min_n || p->force_max_n != p->force_max_n ||
        p->integral_max_n != p->integral_max_n)
        return MGI_CTRL_NANINF;
    if (!(p->force_min_n < p->force_max_n) || !(p->integral_max_n > MGI_R(0.0)))
        return MGI_CTRL_ARGUMENT_ERROR;
    if (p->n_shaping > MGI_AXIS_MAX_SHAPING)
        return MGI_CTRL_ARGUMENT_ERROR;
    for (unsigned k = 0; k < p->n_shaping; k++) {
        const mgi_biquad_coeffs *c = &p->shaping[k];
        if (!mgi_ctrl_finite(c->b0) || !mgi_ctrl_finite(c->b1) || !mgi_ctrl_finite(c->b2) ||
            !mgi_ctrl_finite(c->a1) || !mgi_ctrl_finite(c->a2))
            return MGI_CTRL_NANINF;
    }
    return MGI_CTRL_OK;
}

static mgi_ctrl_status design_filters(mgi_axis_law *s)
{
    const mgi_axis_law_params *p = &s->p;
    mgi_real ki = p->gains.ki_n_per_ms, fd = p->deriv_hz;
    if (fd == MGI_R(0.0))
        fd = p->fs_hz / MGI_R(10.0);
    mgi_biquad_coeffs d;
    mgi_ctrl_status st = mgi_biquad_derivative(fd, p->fs_hz, &d);
    if (st == MGI_CTRL_OK)
        st = mgi_velocity_est_init(&s->base_vel, p->leak_hz, p->dcblock_hz, p->fs_hz);
    if (st == MGI_CTRL_OK)
        st = mgi_velocity_est_init(&s->payload_vel, p->leak_hz, p->dcblock_hz, p->fs_hz);
    if (st == MGI_CTRL_OK)
        st = mgi_integrator_init(&s->integ, -ki, p->fs_hz, -p->integral_max_n,
                                 p->integral_max_n, MGI_R(0.0));
    if (st != MGI_CTRL_OK)
        return st;
    mgi_biquad_init(&s->deriv, &d);
    for (unsigned k = 0; k < MGI_AXIS_MAX_SHAPING; k++)
        mgi_biquad_init(&s->shaping[k], &p->shaping[k < p->n_shaping ? k : 0]);
    return MGI_CTRL_OK;
}

mgi_ctrl_status mgi_axis_law_init(mgi_axis_law *s, const mgi_axis_law_params *p)
{
    if (!mgi_ctrl_finite(p->fs_hz))
        return MGI_CTRL_NANINF;
    if (!(p->fs_hz > MGI_R(0.0)))
        return MGI_CTRL_ARGUMENT_ERROR;
    mgi_ctrl_status st = check_gains(&p->gains);
    if (st == MGI_CTRL_OK)
        st = check_limits(p);
    if (st != MGI_CTRL_OK)
        return st;
    s->p = *p;
    if ((st = design_filters(s)) != MGI_CTRL_OK)
        return st;
    const mgi_axis_gains *g = &p->gains;
    s->use_rel = g->k_n_per_m != MGI_R(0.0) || g->c_ns_per_m != MGI_R(0.0) ||
                 g->ki_n_per_ms != MGI_R(0.0);
    s->use_base = g->ff_gain * g->c_ns_per_m != MGI_R(0.0);
    s->use_payload = g->gv_ns_per_m != MGI_R(0.0) || g->ga_ns2_per_m != MGI_R(0.0);
    mgi_axis_law_reset(s);
    return MGI_CTRL_OK;
}
