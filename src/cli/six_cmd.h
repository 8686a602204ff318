/* The 6-DOF paths of `mgiso simulate` and `mgiso identify`: the commands
 * parse their options, then hand a scenario for which mgi_six_cmd_wants()
 * is true (a file with a root group `sixdof`) to these. */
#ifndef MGISO_CLI_SIX_CMD_H
#define MGISO_CLI_SIX_CMD_H

#include <stdbool.h>

#include "cli/sim_args.h"

bool mgi_six_cmd_wants(const char *scenario);
int mgi_six_cmd_simulate(const mgi_simulate_args *a);
int mgi_six_cmd_identify(const mgi_identify_args *a);

#endif
