/* mgiso predict: placeholder until its issue lands. */
#include "cli/cli.h"

int mgi_cmd_predict(int argc, char **argv)
{
    (void)argc;
    (void)argv;
    return mgi_cli_runtime("predict", "not implemented yet");
}
