/* The 6-DOF paths of `mgiso simulate` and `mgiso identify`.
 *
 * Hook (one line at the top of mgi_cmd_simulate / mgi_cmd_identify):
 *   if (mgi_six_cmd_wants(argc, argv)) return mgi_six_cmd_simulate(argc, argv);
 * mgi_six_cmd_wants is true when an operand is a scenario file with a root
 * group `sixdof`. */
#ifndef MGISO_CLI_SIX_CMD_H
#define MGISO_CLI_SIX_CMD_H

#include <stdbool.h>

bool mgi_six_cmd_wants(int argc, char **argv);
int mgi_six_cmd_simulate(int argc, char **argv);
int mgi_six_cmd_identify(int argc, char **argv);

#endif
