/* Trapezoidal integrator with output clamp and anti-windup.
 *
 *   y[n] = clamp(y[n-1] + gain T/2 (x[n] + x[n-1]), y_min, y_max)
 *
 * Anti-windup by conditional integration: when the caller reports that the
 * loop's output is saturated (sat_dir = +1 at its upper limit, -1 at its
 * lower one) an increment that would push further into saturation is
 * dropped, so the integrator never winds up behind an actuator limit; the
 * clamp bounds it whatever the caller says. Non-finite x: rejected, last
 * good sample used, `fault` set. The first sample after a reset is its own
 * predecessor, so a constant x integrates to exactly n gain x / fs. The
 * sum is compensated (Kahan), so in float increments far below the
 * resolution of y still add up. */
#ifndef MGISO_CTRL_INTEGRATOR_H
#define MGISO_CTRL_INTEGRATOR_H

#include "mgiso/ctrl_math.h"
#include "mgiso/ctrl_types.h"

typedef struct {
    mgi_real half_gain_dt; /* gain * T / 2 */
    mgi_real y_min, y_max;
    mgi_real y;            /* output (the state) */
    mgi_real comp;         /* Kahan compensation of y (added after first publication) */
    mgi_real last_x;       /* last good input */
    bool primed;           /* last_x holds a sample (false right after reset) */
    bool fault;            /* this step's input was rejected */
    bool limited;          /* this step was clamped or frozen */
    uint32_t fault_count;
} mgi_integrator;

/* gain: y' = gain x (1/s, may be negative); fs_hz > 0; y_min < y_max (may be
 * +-INFINITY for no clamp); y0 within [y_min, y_max] is the initial output. */
mgi_ctrl_status mgi_integrator_init(mgi_integrator *s, mgi_real gain, mgi_real fs_hz,
                                    mgi_real y_min, mgi_real y_max, mgi_real y0);
/* Output back to y0 (clamped), input history and counters zeroed. */
void mgi_integrator_reset(mgi_integrator *s, mgi_real y0);
/* One sample; sat_dir in {-1, 0, +1} (see above). Returns y. Inline: it
 * runs every controller step. */
static inline mgi_real mgi_integrator_step(mgi_integrator *s, mgi_real x, int sat_dir)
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

#endif
