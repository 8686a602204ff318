/* `mgiso predict --scenario`: the record drives a scenario's base in the
 * time domain and the simulated payload is analysed like the record. */
#ifndef MGISO_CLI_PREDICT_SIM_H
#define MGISO_CLI_PREDICT_SIM_H

#include "cli/record.h"

/* One axis (0 x, 1 y, 2 z) of the record o->path replaces the base sources
 * of a 1-DOF scenario (axis 3: each axis in turn, PSDs summed); a 6-DOF
 * scenario instead takes all three axes on its base's x, y, z translation
 * (rotations zero) in one run, and axis picks the payload translation
 * analysed (3: the sum of the three). Either runs for the record's span. On success
 * out->psd_g2hz[3] holds the simulated base's PSD and payload (n_freq
 * values, caller frees) the payload's, both at the controller rate after
 * the settle time (1-DOF: the scenario's; 6-DOF: the first quarter of the
 * span); out->info describes the record. */
int mgi_predict_sim(const char *cmd, const char *scenario, const mgi_rec_opts *o, int axis,
                    mgi_rec_psd *out, double **payload, double *rate_hz);

#endif
