/* mgiso analyze: placeholder until its issue lands. */
#include "cli/cli.h"

int mgi_cmd_analyze(int argc, char **argv)
{
    (void)argc;
    (void)argv;
    return mgi_cli_runtime("analyze", "not implemented yet");
}
