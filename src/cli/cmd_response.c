#include "cli/cli.h"
int mgi_cmd_response(int argc, char **argv)
{
    (void)argc; (void)argv;
    return mgi_cli_runtime("response", "not implemented yet");
}
