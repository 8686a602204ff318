/* Trapezoidal integrator with clamp and conditional-integration anti-windup. */
#include "mgiso/ctrl_integrator.h"
#include "mgiso/ctrl_math.h"

void mgi_integrator_reset(mgi_integrator *s, mgi_real y0)
{
    s->y = mgi_ctrl_finite(y0) ? mgi_clamp(y0, s->y_min, s->y_max) : MGI_R(0.0);
    s->comp = MGI_R(0.0);
    s->last_x = MGI_R(0.0);
    s->primed = false;
    s->fault = false;
    s->limited = false;
    s->fault_count = 0;
}

mgi_real mgi_integrator_step(mgi_integrator *s, mgi_real x, int sat_dir)
{
    s->fault = !mgi_ctrl_finite(x);
    if (s->fault) {
        x = s->last_x;
        if (s->fault_count < UINT32_MAX)
            s->fault_count++;
    }
    /* The first sample after reset has no predecessor: take it as its own. */
    mgi_real prev = s->primed ? s->last_x : x;
    mgi_real inc = s->half_gain_dt * (x + prev);
    s->last_x = x;
    s->primed = true;
    s->limited = (sat_dir > 0 && inc > MGI_R(0.0)) || (sat_dir < 0 && inc < MGI_R(0.0));
    if (s->limited)
        return s->y;
    /* Compensated (Kahan) sum: in float an increment below half an ulp of
     * y would otherwise be lost, and the integral would stall short of
     * removing a small steady error. */
    mgi_real dy = inc - s->comp, y = s->y + dy;
    s->comp = (y - s->y) - dy;
    if (y > s->y_max || y < s->y_min) {
        y = mgi_clamp(y, s->y_min, s->y_max);
        s->comp = MGI_R(0.0);
        s->limited = true;
    }
    s->y = y;
    return y;
}
