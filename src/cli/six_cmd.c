/* mgiso simulate / identify for 6-DOF scenarios (a file with a root
 * `sixdof` group); the options are parsed in cli/sim_args.c. */
#include "cli/six_cmd.h"

#include <complex.h>
#include <errno.h>
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "cli/cli.h"
#include "mgiso/six_output.h"
#include "mgiso/six_scenario.h"
#include "mgiso/units.h"

bool mgi_six_cmd_wants(const char *scenario)
{
    struct stat st;
    return stat(scenario, &st) == 0 && S_ISREG(st.st_mode) && mgi_six_scenario_is_sixdof(scenario);
}

/* --- simulate ------------------------------------------------------------- */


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

static FILE *open_in(const char *dir, const char *name, char *path, size_t n)
{
    snprintf(path, n, "%s/%s", dir, name);
    return fopen(path, "w");
}

static int write_outputs(const mgi_simulate_args *o, const mgi_six_scenario *sc, const mgi_six_summary *sum,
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
    /* The summary as JSON on stdout, or else as text on stderr. */
    if (o->json)
        mgi_six_summary_json(stdout, o->scenario, sc, sum);
    else if (!o->quiet)
        mgi_six_summary_text(stderr, o->scenario, sc, sum);
    return MGI_EXIT_OK;
}

int mgi_six_cmd_simulate(const mgi_simulate_args *args)
{
    mgi_simulate_args o = *args;
    if (o.decimate == 0)
        o.decimate = 10;
    int rc = MGI_EXIT_OK;
    mgi_six_scenario *sc = malloc(sizeof *sc);
    sim_sink k = { 0 };
    mgi_error err;
    if (!sc)
        return mgi_cli_runtime("simulate", "no memory");
    if (mgi_six_scenario_load(o.scenario, sc, &err)) {
        rc = mgi_cli_fail("simulate", "%s", err.msg);
        goto done;
    }
    if (o.o.has_duration)
        sc->duration_s = o.o.duration_s;
    if (o.o.has_seed)
        sc->seed = o.o.seed;
    char path[4096];
    if (o.out && mkdir(o.out, 0777) != 0 && errno != EEXIST) {
        rc = mgi_cli_runtime("simulate", "--out '%s': cannot create it", o.out);
        goto done;
    }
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


static void analytic(const mgi_six_scenario *sc, int dof, double f_hz, double *mag, double *ph)
{
    double complex h = mgi_six_dof_transmissibility(&sc->ctrl, dof, f_hz);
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

int mgi_six_cmd_identify(const mgi_identify_args *a)
{
    static const char *const inputs[] = { "x", "y", "z", "rx", "ry", "rz", "all", NULL };
    const char *cmd = "identify";
    struct {
        double f_min, f_max;
        long points;
        int input; /* 0..5, 6 = all */
    } o = { a->f_min > 0 ? a->f_min : 0.1, a->f_max > 0 ? a->f_max : 20.0,
            a->points > 0 ? a->points : 12, 6 };
    if (a->input && !mgi_cli_choice(cmd, "--input", a->input, inputs, &o.input))
        return MGI_EXIT_USAGE;
    if (o.points > 200)
        return mgi_cli_fail(cmd, "--points %ld: out of range (accepted: 1 to 200 for 6-DOF)",
                            o.points);
    if (!(o.f_max > o.f_min))
        return mgi_cli_fail(cmd, "--f-max %g: out of range (accepted: > --f-min %g Hz)", o.f_max,
                            o.f_min);
    int rc = MGI_EXIT_OK;
    mgi_six_scenario *sc = malloc(sizeof *sc);
    size_t nf = (size_t)o.points;
    double *freq = malloc(nf * sizeof *freq);
    double complex *t = calloc(nf * 36, sizeof *t);
    mgi_error err;
    if (!sc || !freq || !t) {
        rc = mgi_cli_runtime("identify", "no memory");
        goto done;
    }
    if (mgi_six_scenario_load(a->scenario, sc, &err)) {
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
    if (a->plot && mgi_six_plot_transmissibility(a->plot, "6-DOF transmissibility", freq, t, nf, &err)) {
        rc = mgi_cli_runtime("identify", "%s", err.msg);
        goto done;
    }
    print_rows(sc, freq, t, nf, in0, in1, a->json);
done:
    free(sc);
    free(freq);
    free(t);
    return rc;
}
