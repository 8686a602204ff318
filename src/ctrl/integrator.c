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
