/* 6-DOF scenario files (libconfig). A file is a 6-DOF scenario when its
 * root holds a group `sixdof`. Groups (examples/lab-liftoff.cfg documents
 * every setting):
 *   sixdof      { layout, geometry { ... }, sites ( ... ), magnets ( ... ),
 *                 umbilical { ... } }
 *   control     { mode, rate_hz, fn_hz, zeta, integral_hz, ... }
 *   sensors     { gap { ... }, accel { ... } }
 *   environment { gravity, gravity_g, learjet { ... }, base ( ... ) }
 *   simulation  { duration_s, plant_substeps, start, seed, compute_delay }
 * Every number is range-checked, unknown settings are errors, and every
 * message names the file, the line and the setting. */
#ifndef MGISO_SIX_SCENARIO_H
#define MGISO_SIX_SCENARIO_H

#include <stdbool.h>

#include "mgiso/six_sim.h"
#include "mgiso/status.h"

/* True when path parses and has a root group `sixdof`. */
bool mgi_six_scenario_is_sixdof(const char *path);

/* Reads and checks (mgi_six_scenario_check) the whole scenario. */
mgi_status mgi_six_scenario_load(const char *path, mgi_six_scenario *out, mgi_error *err);

#endif
