/* Drift-free velocity estimate: optional DC block, then a leaky integrator. */
#include "mgiso/ctrl_velocity.h"

void mgi_velocity_est_reset(mgi_velocity_est *s)
{
    mgi_biquad_reset(&s->dcblock);
    mgi_biquad_reset(&s->leak);
    s->fault = false;
}

mgi_real mgi_velocity_est_step(mgi_velocity_est *s, mgi_real accel_mps2)
{
    mgi_real a = accel_mps2;
    if (s->use_dcblock)
        a = mgi_biquad_step(&s->dcblock, a);
    mgi_real v = mgi_biquad_step(&s->leak, a);
    s->fault = s->use_dcblock ? s->dcblock.fault : s->leak.fault;
    return v;
}
