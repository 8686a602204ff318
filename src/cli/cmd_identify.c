/* mgiso identify: placeholder until its issue lands. */
#include "cli/cli.h"

int mgi_cmd_identify(int argc, char **argv)
{
    (void)argc;
    (void)argv;
    return mgi_cli_runtime("identify", "not implemented yet");
}
