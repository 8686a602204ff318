/* mgiso simulate / identify for 6-DOF scenarios. */
#include "cli/six_cmd.h"

#include <complex.h>
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "cli/cli.h"
#include "mgiso/models.h"
#include "mgiso/six_output.h"
#include "mgiso/six_scenario.h"
#include "mgiso/units.h"

bool mgi_six_cmd_wants(int argc, char **argv)
{
    for (int i = 1; i < argc; i++) {
        struct stat st;
        if (argv[i][0] != '-' && stat(argv[i], &st) == 0 && S_ISREG(st.st_mode))
            return mgi_six_scenario_is_sixdof(argv[i]);
    }
    return false;
}

/* --- simulate ------------------------------------------------------------- */

static void simulate_help(void)
{
    puts("usage: mgiso simulate SIXDOF.cfg [--duration S] [--seed N] [--out DIR]\n"
         "                      [--decimate N] [--json] [--plot] [--quiet]\n\n"
         "Runs a 6-DOF scenario (a file with a `sixdof` group, see examples/lab-liftoff.cfg):\n"
         "payload rigid body on its magnets, base moved in 6 DOF, gravity profile, the\n"
         "coupled or independent flight controller at its rate. With --out writes\n"
         "DIR/timeseries.csv (every --decimate-th step, default 10) and DIR/summary.json,\n"
         "with --plot also DIR/gaps.png. Human summary on stderr, or JSON on stdout\n"
         "with --json. Summary keys: liftoff_time_s (null if never), touchdowns_after_liftoff,\n"
         "settle_time_s, max_gap_error_m (last 10%), max_current_a, payload_rms and base_rms\n"
         "per DOF (last half; g or rad/s^2), attenuation_db per DOF, contact counts.");
}

typedef struct {
    FILE *csv;
    double *t, *gap;
    size_t n, cap, n_mag;
    bool alloc_failed;
    double progress_of_s; /* > 0: draw a progress bar on stderr for this duration */
    int shown;
} sim_sink;

static void progress(sim_sink *k, double t)
{
    int pct = (int)(100.0 * t / k->progress_of_s);
    if (pct == k->shown || pct > 100)
        return;
    k->shown = pct;
    fprintf(stderr, "\r[%-40.*s] %3d%%", pct * 40 / 100,
            "########################################", pct);
    if (pct == 100)
        fputc('\n', stderr);
}

static void sink_sample(void *ctx, const mgi_six_sample *s)
{
    sim_sink *k = ctx;
    if (k->progress_of_s > 0)
        progress(k, s->t_s);
    if (k->csv)
        mgi_six_csv_row(k->csv, s);
    if (k->alloc_failed || !k->t)
        return;
    if (k->n == k->cap) {
        size_t cap = 2 * k->cap;
        double *t = realloc(k->t, cap * sizeof *t), *g = t ? realloc(k->gap, cap * k->n_mag * sizeof *g) : NULL;
        if (t)
            k->t = t;
        if (!t || !g) {
            k->alloc_failed = true;
            return;
        }
        k->gap = g;
        k->cap = cap;
    }
    k->t[k->n] = s->t_s;
    memcpy(k->gap + k->n * k->n_mag, s->gap_m, k->n_mag * sizeof(double));
    k->n++;
}

typedef struct {
    const char *scenario, *out;
    double duration;
    long seed, decimate;
    bool json, plot, quiet;
} sim_opts;

static int parse_simulate(int argc, char **argv, sim_opts *o)
{
    static const struct option opts[] = {
        { "duration", required_argument, 0, 'd' }, { "seed", required_argument, 0, 's' },
        { "out", required_argument, 0, 'o' },      { "decimate", required_argument, 0, 'n' },
        { "json", no_argument, 0, 'j' },           { "plot", no_argument, 0, 'p' },
        { "quiet", no_argument, 0, 'q' },          { "help", no_argument, 0, 'H' },
        { 0, 0, 0, 0 }
    };
    const char *cmd = "simulate";
    int c;
    optind = 1;
    opterr = 0;
    while ((c = getopt_long(argc, argv, ":", opts, NULL)) != -1) {
        bool ok = true;
        switch (c) {
        case 'd': ok = mgi_cli_double(cmd, "--duration", optarg, MGI_RANGE_CLOSED(1e-3, 1e6, "1e-3..1e6 s"), &o->duration); break;
        case 's': ok = mgi_cli_long(cmd, "--seed", optarg, 0, 4294967295L, &o->seed); break;
        case 'o': o->out = optarg; break;
        case 'n': ok = mgi_cli_long(cmd, "--decimate", optarg, 1, 1000000, &o->decimate); break;
        case 'j': o->json = true; break;
        case 'p': o->plot = true; break;
        case 'q': o->quiet = true; break;
        case 'H': simulate_help(); return -1;
        default: return mgi_cli_bad_option(cmd, c, argv);
        }
        if (!ok)
            return MGI_EXIT_USAGE;
    }
    if (optind != argc - 1)
        return mgi_cli_fail(cmd, "one scenario file expected (see 'mgiso simulate --help')");
    o->scenario = argv[optind];
    if (o->plot && !o->out)
        return mgi_cli_fail(cmd, "--plot needs --out DIR (the plot is DIR/gaps.png)");
    struct stat st;
    if (o->out && (stat(o->out, &st) != 0 || !S_ISDIR(st.st_mode)))
        return mgi_cli_fail(cmd, "--out %s: not an existing folder", o->out);
    return MGI_EXIT_OK;
}

static FILE *open_in(const char *dir, const char *name, char *path, size_t n)
{
    snprintf(path, n, "%s/%s", dir, name);
    return fopen(path, "w");
}

static int write_outputs(const sim_opts *o, const mgi_six_scenario *sc, const mgi_six_summary *sum,
                         sim_sink *k)
{
    char path[4096];
    if (o->out) {
        FILE *f = open_in(o->out, "summary.json", path, sizeof path);
        if (!f)
            return mgi_cli_runtime("simulate", "%s: cannot write", path);
        mgi_six_summary_json(f, o->scenario, sc, sum);
        fclose(f);
    }
    if (o->plot) {
        mgi_error err;
        snprintf(path, sizeof path, "%s/gaps.png", o->out);
        if (k->alloc_failed)
            return mgi_cli_runtime("simulate", "no memory for the plot data");
        if (mgi_six_plot_gaps(path, "6-DOF magnet gaps", k->t, k->gap, k->n, k->n_mag, &err))
            return mgi_cli_runtime("simulate", "%s", err.msg);
    }
    if (o->json)
        mgi_six_summary_json(stdout, o->scenario, sc, sum);
    if (!o->quiet)
        mgi_six_summary_text(stderr, o->scenario, sc, sum);
    return MGI_EXIT_OK;
}

int mgi_six_cmd_simulate(int argc, char **argv)
{
    sim_opts o = { .duration = NAN, .seed = -1, .decimate = 10 };
    int rc = parse_simulate(argc, argv, &o);
    if (rc)
        return rc < 0 ? MGI_EXIT_OK : rc;
    mgi_six_scenario *sc = malloc(sizeof *sc);
    sim_sink k = { 0 };
    mgi_error err;
    if (!sc)
        return mgi_cli_runtime("simulate", "no memory");
    if (mgi_six_scenario_load(o.scenario, sc, &err)) {
        rc = mgi_cli_fail("simulate", "%s", err.msg);
        goto done;
    }
    if (!isnan(o.duration))
        sc->duration_s = o.duration;
    if (o.seed >= 0)
        sc->seed = (unsigned long)o.seed;
    char path[4096];
    if (o.out && !(k.csv = open_in(o.out, "timeseries.csv", path, sizeof path))) {
        rc = mgi_cli_runtime("simulate", "%s: cannot write", path);
        goto done;
    }
    k.n_mag = sc->layout.n_magnets;
    if (o.plot) {
        k.cap = 1024;
        k.t = malloc(k.cap * sizeof *k.t);
        k.gap = malloc(k.cap * k.n_mag * sizeof *k.gap);
        k.alloc_failed = !k.t || !k.gap;
    }
    if (k.csv)
        mgi_six_csv_header(k.csv, k.n_mag);
    mgi_six_summary sum;
    /* A progress bar when someone watches and the run takes over ~1 s
     * (about 1e6 steps here). */
    double steps = sc->duration_s * (double)sc->ctrl.rate_hz;
    if (!o.quiet && !o.json && isatty(fileno(stderr)) && steps > 1e6)
        k.progress_of_s = sc->duration_s;
    bool sink = k.csv || o.plot || k.progress_of_s > 0;
    size_t dec = (k.csv || o.plot) ? (size_t)o.decimate : (size_t)(steps / 200.0);
    if (mgi_six_run(sc, dec, sink ? sink_sample : NULL, &k, &sum, &err)) {
        rc = mgi_cli_runtime("simulate", "%s", err.msg);
        goto done;
    }
    if (k.progress_of_s > 0)
        progress(&k, sc->duration_s); /* 100 % and the newline */
    if (k.csv && fclose(k.csv) != 0) {
        k.csv = NULL;
        rc = mgi_cli_runtime("simulate", "timeseries.csv: write failed");
        goto done;
    }
    k.csv = NULL;
    rc = write_outputs(&o, sc, &sum, &k);
done:
    if (k.csv)
        fclose(k.csv);
    free(k.t);
    free(k.gap);
    free(sc);
    return rc;
}

/* --- identify ------------------------------------------------------------- */

static void identify_help(void)
{
    puts("usage: mgiso identify SIXDOF.cfg [--f-min HZ] [--f-max HZ] [--points N]\n"
         "                      [--input x|y|z|rx|ry|rz|all] [--json] [--plot FILE]\n\n"
         "Stepped-sine test of the simulated 6-DOF closed loop: the base is shaken in one\n"
         "DOF at a time (1e-4 m or 4e-4 rad), every payload DOF is fitted after settling.\n"
         "CSV on stdout, one row per frequency, input and output DOF:\n"
         "  freq_hz,input,output,magnitude,phase_deg,analytic_magnitude,analytic_phase_deg\n"
         "where analytic is the 1-DOF eq (19) model (mgiso response --model feedforward)\n"
         "with the DOF's fn_hz, zeta and base_highpass_hz, on the diagonal only (0 off it).\n"
         "The scenario's own base motion is replaced; gravity, sensors and control kept.\n"
         "--plot FILE (.png/.svg): |T| diagonal and the largest cross term per input.");
}

typedef struct {
    const char *scenario, *plot;
    double f_min, f_max;
    long points;
    int input; /* 0..5, 6 = all */
    bool json;
} id_opts;

static int parse_identify(int argc, char **argv, id_opts *o)
{
    static const struct option opts[] = {
        { "f-min", required_argument, 0, 'a' }, { "f-max", required_argument, 0, 'b' },
        { "points", required_argument, 0, 'n' }, { "input", required_argument, 0, 'i' },
        { "json", no_argument, 0, 'j' },        { "plot", required_argument, 0, 'p' },
        { "help", no_argument, 0, 'H' },        { 0, 0, 0, 0 }
    };
    static const char *const inputs[] = { "x", "y", "z", "rx", "ry", "rz", "all", NULL };
    const char *cmd = "identify";
    int c;
    optind = 1;
    opterr = 0;
    while ((c = getopt_long(argc, argv, ":", opts, NULL)) != -1) {
        bool ok = true;
        switch (c) {
        case 'a': ok = mgi_cli_double(cmd, "--f-min", optarg, MGI_RANGE_POSITIVE("> 0 Hz"), &o->f_min); break;
        case 'b': ok = mgi_cli_double(cmd, "--f-max", optarg, MGI_RANGE_POSITIVE("> 0 Hz"), &o->f_max); break;
        case 'n': ok = mgi_cli_long(cmd, "--points", optarg, 1, 200, &o->points); break;
        case 'i': ok = mgi_cli_choice(cmd, "--input", optarg, inputs, &o->input); break;
        case 'j': o->json = true; break;
        case 'p': ok = mgi_cli_plot_path(cmd, "--plot", optarg); o->plot = optarg; break;
        case 'H': identify_help(); return -1;
        default: return mgi_cli_bad_option(cmd, c, argv);
        }
        if (!ok)
            return MGI_EXIT_USAGE;
    }
    if (optind != argc - 1)
        return mgi_cli_fail(cmd, "one scenario file expected (see 'mgiso identify --help')");
    o->scenario = argv[optind];
    if (!(o->f_max > o->f_min))
        return mgi_cli_fail(cmd, "--f-max %g must exceed --f-min %g", o->f_max, o->f_min);
    return MGI_EXIT_OK;
}

static void analytic(const mgi_six_scenario *sc, int dof, double f_hz, double *mag, double *ph)
{
    mgi_model_params p;
    mgi_model_params_default(&p);
    p.fn_hz = (double)sc->ctrl.fn_hz[dof];
    p.zeta = (double)sc->ctrl.zeta[dof];
    p.ff_highpass_hz = sc->ctrl.base_feedforward ? (double)sc->ctrl.base_highpass_hz : 0.0;
    mgi_tf tf;
    mgi_error err;
    *mag = *ph = NAN;
    if (mgi_model_tf(MGI_MODEL_FEEDFORWARD, MGI_QTY_TRANSMISSIBILITY, &p, &tf, &err))
        return;
    double complex h = mgi_tf_eval_jw(&tf, MGI_TWO_PI * f_hz);
    *mag = cabs(h);
    *ph = carg(h) * 180.0 / MGI_PI;
}

static void print_rows(const mgi_six_scenario *sc, const double *freq, const double complex *t,
                       size_t nf, int in0, int in1, bool json)
{
    if (!json)
        puts("freq_hz,input,output,magnitude,phase_deg,analytic_magnitude,analytic_phase_deg");
    else
        printf("[\n");
    bool first = true;
    for (int i = in0; i < in1; i++)
        for (size_t f = 0; f < nf; f++)
            for (int j = 0; j < 6; j++) {
                double complex x = t[(f * 6 + (size_t)i) * 6 + (size_t)j];
                double am = 0.0, ap = 0.0;
                if (i == j)
                    analytic(sc, i, freq[f], &am, &ap);
                const char *fmt = json ? "%s  {\"freq_hz\": %.6g, \"input\": \"%s\", \"output\": "
                                         "\"%s\", \"magnitude\": %.6g, \"phase_deg\": %.6g, "
                                         "\"analytic_magnitude\": %.6g, \"analytic_phase_deg\": %.6g}"
                                       : "%s%.6g,%s,%s,%.6g,%.6g,%.6g,%.6g";
                printf(fmt, json ? (first ? "" : ",\n") : "", freq[f], mgi_six_dof_names[i],
                       mgi_six_dof_names[j], cabs(x), carg(x) * 180.0 / MGI_PI, am, ap);
                if (!json)
                    putchar('\n');
                first = false;
            }
    if (json)
        printf("\n]\n");
}

int mgi_six_cmd_identify(int argc, char **argv)
{
    id_opts o = { .f_min = 0.1, .f_max = 20.0, .points = 12, .input = 6 };
    int rc = parse_identify(argc, argv, &o);
    if (rc)
        return rc < 0 ? MGI_EXIT_OK : rc;
    mgi_six_scenario *sc = malloc(sizeof *sc);
    size_t nf = (size_t)o.points;
    double *freq = malloc(nf * sizeof *freq);
    double complex *t = calloc(nf * 36, sizeof *t);
    mgi_error err;
    if (!sc || !freq || !t) {
        rc = mgi_cli_runtime("identify", "no memory");
        goto done;
    }
    if (mgi_six_scenario_load(o.scenario, sc, &err)) {
        rc = mgi_cli_fail("identify", "%s", err.msg);
        goto done;
    }
    if (o.f_max >= 0.5 * (double)sc->ctrl.rate_hz) {
        rc = mgi_cli_fail("identify", "--f-max %g out of range (< half the controller rate, %g Hz)",
                          o.f_max, 0.5 * (double)sc->ctrl.rate_hz);
        goto done;
    }
    for (size_t k = 0; k < nf; k++)
        freq[k] = nf == 1 ? o.f_min : o.f_min * pow(o.f_max / o.f_min, (double)k / (double)(nf - 1));
    int in0 = o.input == 6 ? 0 : o.input, in1 = o.input == 6 ? 6 : o.input + 1;
    double complex (*row)[6] = malloc(nf * sizeof *row);
    if (!row) {
        rc = mgi_cli_runtime("identify", "no memory");
        goto done;
    }
    for (int i = in0; i < in1 && !rc; i++) {
        if (mgi_six_identify(sc, i, freq, nf, row, &err))
            rc = mgi_cli_runtime("identify", "%s", err.msg);
        for (size_t f = 0; f < nf && !rc; f++)
            memcpy(&t[(f * 6 + (size_t)i) * 6], row[f], sizeof row[f]);
    }
    free(row);
    if (rc)
        goto done;
    if (o.plot && mgi_six_plot_transmissibility(o.plot, "6-DOF transmissibility", freq, t, nf, &err)) {
        rc = mgi_cli_runtime("identify", "%s", err.msg);
        goto done;
    }
    print_rows(sc, freq, t, nf, in0, in1, o.json);
done:
    free(sc);
    free(freq);
    free(t);
    return rc;
}
