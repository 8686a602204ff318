/* Option parsing shared by the 1-DOF and 6-DOF simulate and identify. */
#include "cli/sim_args.h"

#include <getopt.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "cli/cli.h"

/* The scenario operand: exactly one. */
static int operand(const char *cmd, int argc, char **argv, const char **out)
{
    if (optind >= argc)
        return mgi_cli_fail(cmd, "a SCENARIO file is required (see 'mgiso %s --help')", cmd);
    *out = argv[optind++];
    if (optind < argc)
        return mgi_cli_fail(cmd, "unexpected argument '%s' (see 'mgiso %s --help')",
                            argv[optind], cmd);
    return 0;
}

int mgi_simulate_args_parse(int argc, char **argv, mgi_simulate_args *a, void (*help)(void))
{
    static const struct option opts[] = {
        { "duration", required_argument, 0, 'd' }, { "seed", required_argument, 0, 's' },
        { "out", required_argument, 0, 'o' },      { "decimate", required_argument, 0, 'n' },
        { "json", no_argument, 0, 'j' },           { "plot", no_argument, 0, 'p' },
        { "quiet", no_argument, 0, 'q' },          { "help", no_argument, 0, 'H' },
        { 0, 0, 0, 0 }
    };
    const char *cmd = "simulate";
    long seed;
    int c;
    optind = 1;
    opterr = 0;
    while ((c = getopt_long(argc, argv, ":", opts, NULL)) != -1) {
        bool ok = true;
        switch (c) {
        case 'd':
            ok = mgi_cli_double(cmd, "--duration", optarg,
                                MGI_RANGE_CLOSED(1e-6, 1e7, "1e-6 to 1e7 s"), &a->o.duration_s);
            a->o.has_duration = true;
            break;
        case 's':
            ok = mgi_cli_long(cmd, "--seed", optarg, 0, 4294967295L, &seed);
            a->o.seed = (unsigned long)seed;
            a->o.has_seed = true;
            break;
        case 'o': a->out = optarg; break;
        case 'n': ok = mgi_cli_long(cmd, "--decimate", optarg, 1, 1000000000L, &a->decimate); break;
        case 'j': a->json = true; break;
        case 'p': a->plot = true; break;
        case 'q': a->quiet = true; break;
        case 'H': help(); return -1;
        default: return mgi_cli_bad_option(cmd, c, argv);
        }
        if (!ok)
            return MGI_EXIT_USAGE;
    }
    int rc = operand(cmd, argc, argv, &a->scenario);
    if (rc)
        return rc;
    if (a->plot && !a->out)
        return mgi_cli_fail(cmd, "--plot needs --out DIR (the plot is written in DIR)");
    if (a->out && !mgi_cli_out_dir_ok(cmd, a->out))
        return MGI_EXIT_USAGE;
    return 0;
}

int mgi_identify_args_parse(int argc, char **argv, mgi_identify_args *a, void (*help)(void))
{
    static const struct option opts[] = {
        { "f-min", required_argument, 0, 'a' }, { "f-max", required_argument, 0, 'b' },
        { "points", required_argument, 0, 'n' }, { "input", required_argument, 0, 'i' },
        { "json", no_argument, 0, 'j' },         { "plot", required_argument, 0, 'p' },
        { "help", no_argument, 0, 'H' },         { 0, 0, 0, 0 }
    };
    const char *cmd = "identify";
    int c;
    optind = 1;
    opterr = 0;
    while ((c = getopt_long(argc, argv, ":", opts, NULL)) != -1) {
        bool ok = true;
        switch (c) {
        case 'a': ok = mgi_cli_double(cmd, "--f-min", optarg, MGI_RANGE_POSITIVE("> 0 Hz"), &a->f_min); break;
        case 'b': ok = mgi_cli_double(cmd, "--f-max", optarg, MGI_RANGE_POSITIVE("> 0 Hz"), &a->f_max); break;
        case 'n': ok = mgi_cli_long(cmd, "--points", optarg, 1, 1000, &a->points); break;
        case 'i': a->input = optarg; break;
        case 'j': a->json = true; break;
        case 'p': ok = mgi_cli_plot_path(cmd, "--plot", optarg); a->plot = optarg; break;
        case 'H': help(); return -1;
        default: return mgi_cli_bad_option(cmd, c, argv);
        }
        if (!ok)
            return MGI_EXIT_USAGE;
    }
    return operand(cmd, argc, argv, &a->scenario);
}

bool mgi_cli_out_dir_ok(const char *cmd, const char *dir)
{
    static const char *const accepted =
        "(accepted: a writable folder, or a new one in an existing folder)";
    struct stat sb;
    if (stat(dir, &sb) == 0) {
        if (S_ISDIR(sb.st_mode) && access(dir, W_OK | X_OK) == 0)
            return true;
        mgi_cli_fail(cmd, "--out '%s': not a writable folder %s", dir, accepted);
        return false;
    }
    /* The folder would be created: its parent must be writable. */
    char parent[4096];
    snprintf(parent, sizeof parent, "%s", dir);
    char *slash = strrchr(parent, '/');
    if (slash && slash[1] == '\0') {
        *slash = '\0';
        slash = strrchr(parent, '/');
    }
    const char *p = slash ? (slash == parent ? "/" : (*slash = '\0', parent)) : ".";
    if (access(p, W_OK | X_OK) != 0) {
        mgi_cli_fail(cmd, "--out '%s': cannot create it %s", dir, accepted);
        return false;
    }
    return true;
}
