/* Biquad section: transposed direct form II with input checking. */
#include "mgiso/ctrl_biquad.h"

static void zero_state(mgi_biquad *f)
{
    f->s1 = MGI_R(0.0);
    f->s2 = MGI_R(0.0);
}

void mgi_biquad_recover(mgi_biquad *f)
{
    zero_state(f);
    if (f->state_resets < UINT32_MAX)
        f->state_resets++;
}

void mgi_biquad_reset(mgi_biquad *f)
{
    zero_state(f);
    f->last_x = MGI_R(0.0);
    f->fault = false;
    f->fault_count = 0;
    f->state_resets = 0;
}

mgi_real mgi_biquad_dc_gain(const mgi_biquad_coeffs *c)
{
    return (c->b0 + c->b1 + c->b2) / (MGI_R(1.0) + c->a1 + c->a2);
}

void mgi_biquad_reset_to(mgi_biquad *f, mgi_real x)
{
    mgi_biquad_reset(f);
    const mgi_biquad_coeffs *c = &f->c;
    mgi_real den = MGI_R(1.0) + c->a1 + c->a2;
    /* A pole at z = 1 (an integrator) has no steady state: start from 0. */
    if (!mgi_ctrl_finite(x) || den == MGI_R(0.0))
        return;
    mgi_real y = (c->b0 + c->b1 + c->b2) / den * x;
    f->s2 = c->b2 * x - c->a2 * y;
    f->s1 = c->b1 * x - c->a1 * y + f->s2;
    f->last_x = x;
}
