/* Drift-free velocity estimate: optional DC block, then a leaky integrator. */
#include "mgiso/ctrl_velocity.h"

void mgi_velocity_est_reset(mgi_velocity_est *s)
{
    mgi_biquad_reset(&s->dcblock);
    mgi_biquad_reset(&s->leak);
    s->fault = false;
}
