/* mgiso simulate: placeholder until its issue lands. */
#include "cli/cli.h"

int mgi_cmd_simulate(int argc, char **argv)
{
    (void)argc;
    (void)argv;
    return mgi_cli_runtime("simulate", "not implemented yet");
}
