/* `mgiso predict --scenario`: the record drives a scenario's base in the
 * time domain and the simulated payload is analysed like the record. */
#ifndef MGISO_CLI_PREDICT_SIM_H
#define MGISO_CLI_PREDICT_SIM_H

#include "cli/record.h"

/* One axis (0 x, 1 y, 2 z) of the record o->path replaces the base sources
 * of the 1-DOF scenario, which runs for the record's span. On success
 * out->psd_g2hz[3] holds the simulated base's PSD and payload (n_freq
 * values, caller frees) the payload's, both at the controller rate after
 * the scenario's settle time; out->info describes the record. */
int mgi_predict_sim(const char *cmd, const char *scenario, const mgi_rec_opts *o, int axis,
                    mgi_rec_psd *out, double **payload, double *rate_hz);

#endif
