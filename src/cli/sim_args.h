/* Options of `mgiso simulate` and `mgiso identify`, parsed once for both
 * the 1-DOF and the 6-DOF paths (which one runs depends on the scenario). */
#ifndef MGISO_CLI_SIM_ARGS_H
#define MGISO_CLI_SIM_ARGS_H

#include <stdbool.h>

#include "mgiso/scenario.h"

typedef struct {
    const char *scenario, *out;
    mgi_scenario_opts o; /* --duration, --seed */
    long decimate;       /* 0: the path's default */
    bool json, plot, quiet;
} mgi_simulate_args;

typedef struct {
    const char *scenario, *plot;
    double f_min, f_max; /* 0: the path's default */
    long points;         /* 0: the path's default */
    const char *input;   /* NULL: the path's default */
    bool json;
} mgi_identify_args;

/* 0 to go on, -1 after --help (exit 0), otherwise the exit code. */
int mgi_simulate_args_parse(int argc, char **argv, mgi_simulate_args *a, void (*help)(void));
int mgi_identify_args_parse(int argc, char **argv, mgi_identify_args *a, void (*help)(void));

/* --out DIR: a writable folder, or a new one in a writable folder. */
bool mgi_cli_out_dir_ok(const char *cmd, const char *dir);

#endif
