/* Run settings shared by every closed-loop simulation (1-DOF, 6-DOF): the
 * scenario's `sim` group. */
#ifndef MGISO_SIM_SETTINGS_H
#define MGISO_SIM_SETTINGS_H

#include <stdbool.h>

typedef struct {
    double rate_hz;     /* controller rate (> 0), default 5000 */
    unsigned substeps;  /* plant RK4 steps per controller period (>= 1), default 1 */
    bool delay;         /* one-sample computational delay, default false */
    double duration_s;  /* default 10 */
    double settle_s;    /* statistics start here, default 0 */
    unsigned long seed; /* sensor noise and random sources, default 1 */
} mgi_sim_settings;

void mgi_sim_settings_default(mgi_sim_settings *s);

#endif
