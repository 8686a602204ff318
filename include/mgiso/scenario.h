/* Scenario files (libconfig) for the 1-DOF simulator.
 *
 * Groups, each optional unless marked:
 *   plant       (required) mass, gravity, spring, umbilical, stops
 *   actuator    (required) lorentz | magnet-pair | magnet-single, amplifier
 *   sensors     gap, base_accel, payload_accel
 *   controller  law gains, magnet mode, limits, sensor guards
 *   environment table1, base = ( sources ), force = ( sources )
 *   sim         rate, substeps, delay, duration, settle, seed
 * Every number is range-checked, unknown settings are errors, a source
 * above half the controller rate is refused; messages read
 *   FILE:LINE: setting 'plant.mass_kg' = -1: out of range (accepted: > 0 kg)
 * The readers of the shared groups (sim, environment, sensors) are public
 * so that other scenario kinds (the 6-DOF one) reuse them beside their own
 * groups. The commented examples in examples/ document every setting. */
#ifndef MGISO_SCENARIO_H
#define MGISO_SCENARIO_H

#include <stdbool.h>

#include "mgiso/config.h"
#include "mgiso/env.h"
#include "mgiso/plant_sensor.h"
#include "mgiso/sim_axis.h"
#include "mgiso/sim_settings.h"

typedef struct {
    bool has_seed;      /* replace sim.seed (and the random sources' seeds) */
    unsigned long seed;
    bool has_duration;  /* replace sim.duration_s */
    double duration_s;
} mgi_scenario_opts;

/* Read a 1-DOF scenario into out (free it with mgi_axis_setup_free, also
 * after a failure). opts may be NULL. */
mgi_status mgi_scenario_load(const char *path, const mgi_scenario_opts *opts,
                             mgi_axis_setup *out, mgi_error *err);

/* --- readers of the shared groups ----------------------------------------- */

/* The `sim` group g (NULL: defaults). */
mgi_status mgi_scenario_read_sim(const mgi_cfg *c, const config_setting_t *g,
                                 mgi_sim_settings *out, mgi_error *err);
/* The `environment` group g into env, refusing sources above rate_hz / 2.
 * n_axes: 1 for a 1-DOF scenario (no `axis` setting), 6 lets sources name
 * an axis (x, y, z, rx, ry, rz). Random sources without their own seed
 * draw from `seed`. */
mgi_status mgi_scenario_read_environment(const mgi_cfg *c, const config_setting_t *g,
                                         double rate_hz, int n_axes, unsigned long seed,
                                         mgi_env *env, mgi_error *err);
/* One gap sensor / accelerometer group (NULL: ideal). */
mgi_status mgi_scenario_read_gap_sensor(const mgi_cfg *c, const config_setting_t *g,
                                        mgi_gap_sensor *out, mgi_error *err);
mgi_status mgi_scenario_read_accelerometer(const mgi_cfg *c, const config_setting_t *g,
                                           double rate_hz, mgi_accelerometer *out,
                                           mgi_error *err);

#endif
