/* Drift-free velocity from an accelerometer: a leaky integrator.
 *
 *   V(s) = A(s) / (s + wl)              (dcblock_hz = 0, the default)
 *   V(s) = A(s) s / ((s + wd)(s + wl))  (with a DC-blocking high-pass)
 *
 * A pure integrator turns any accelerometer bias b into a velocity ramp b t
 * that grows without bound. The leak bounds it: a constant bias gives the
 * constant b / wl, and an optional first-order high-pass ahead of the leak
 * removes even that. Above a few wl the estimate is the true integral (see
 * docs/theory-ctrl.md). Both sections are Tustin, prewarped at their
 * corners. The first of the two models is the one mgiso's analytic
 * `feedforward` model uses (ff_highpass_hz = leak_hz). */
#ifndef MGISO_CTRL_VELOCITY_H
#define MGISO_CTRL_VELOCITY_H

#include "mgiso/ctrl_biquad.h"

typedef struct {
    mgi_biquad dcblock; /* s / (s + wd); bypassed when dcblock_hz = 0 */
    mgi_biquad leak;    /* 1 / (s + wl) */
    bool use_dcblock;
    bool fault;         /* this step's sample was rejected (held) */
} mgi_velocity_est;

/* 0 < leak_hz < fs/2; dcblock_hz = 0 (off) or 0 < dcblock_hz < fs/2. */
mgi_ctrl_status mgi_velocity_est_init(mgi_velocity_est *s, mgi_real leak_hz,
                                      mgi_real dcblock_hz, mgi_real fs_hz);
void mgi_velocity_est_reset(mgi_velocity_est *s);
/* One accelerometer sample (m/s^2) in, velocity estimate (m/s) out. */
static inline mgi_real mgi_velocity_est_step(mgi_velocity_est *s, mgi_real accel_mps2)
{
    mgi_real a = accel_mps2;
    if (s->use_dcblock)
        a = mgi_biquad_step(&s->dcblock, a);
    mgi_real v = mgi_biquad_step(&s->leak, a);
    s->fault = s->use_dcblock ? s->dcblock.fault : s->leak.fault;
    return v;
}

#endif
