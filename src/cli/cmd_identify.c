/* mgiso identify: stepped-sine identification of the simulated digital
 * loop beside the continuous model. */
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

#include "cli/cli.h"
#include "cli/sim_args.h"
#include "cli/six_cmd.h"
#include "mgiso/json.h"
#include "mgiso/plot.h"
#include "mgiso/scenario.h"
#include "mgiso/sim_analytic.h"
#include "mgiso/sim_identify.h"
#include "mgiso/units.h"

static const char *const cmd = "identify";

static void help(void)
{
    puts("usage: mgiso identify SCENARIO [--f-min HZ] [--f-max HZ] [--points N]\n"
         "                      [--input base|force] [--json] [--plot FILE.png|svg]\n\n"
         "A stepped-sine test of the simulated closed loop, as on a bench with a\n"
         "shaker: at each frequency a fresh run with one sine input, a settling time,\n"
         "then a least-squares fit of amplitude and phase over whole cycles.\n"
         "  --input base   base acceleration in, payload acceleration out: X/U (default)\n"
         "  --input force  force on the payload in, relative displacement out: X/F (m/N)\n"
         "  --f-min, --f-max  sweep ends (default 0.01 fn and 50 fn, fn the loop's\n"
         "                 natural frequency; below half the controller rate)\n"
         "  --points N     log-spaced frequencies (default 24, 2 to 1000)\n"
         "  --json         JSON on stdout instead of CSV\n"
         "  --plot FILE    magnitude of the identified curve over the analytic one\n"
         "CSV on stdout: freq_hz,magnitude,phase_deg,analytic_magnitude,analytic_phase_deg\n"
         "where analytic is the continuous model of the scenario's loop (no sampling).\n\n"
         "A scenario with a `sixdof` group: the base is shaken in one DOF at a time\n"
         "(--input x|y|z|rx|ry|rz|all, default all; --points 1 to 200, default 12;\n"
         "--f-min/--f-max default 0.1 and 20 Hz) and every payload DOF is fitted:\n"
         "  freq_hz,input,output,magnitude,phase_deg,analytic_magnitude,analytic_phase_deg\n"
         "analytic being the 1-DOF eq (19) model on the diagonal (0 off it); --plot\n"
         "draws |T| on the diagonal and the largest cross term per input.");
}

typedef struct {
    mgi_identify_args a;
    int input; /* 0 base, 1 force */
} options;

/* Sweep ends: defaults from the loop's natural frequency, then checks. */
static int sweep(const options *op, const mgi_axis_setup *s, double *lo, double *hi)
{
    const double fn = mgi_axis_natural_hz(s), nyq = 0.5 * s->sim.rate_hz;
    *lo = op->a.f_min > 0.0 ? op->a.f_min : 0.01 * fn;
    *hi = op->a.f_max > 0.0 ? op->a.f_max : fmin(50.0 * fn, 0.9 * nyq);
    if (!isfinite(*lo) || !isfinite(*hi))
        return mgi_cli_fail(cmd, "%s: the loop has no stiffness to take fn from; give --f-min "
                            "and --f-max", op->a.scenario);
    if (!(*hi < nyq))
        return mgi_cli_fail(cmd, "--f-max %g: out of range (accepted: < %g Hz, half the "
                            "controller rate)", *hi, nyq);
    if (!(*hi > *lo))
        return mgi_cli_fail(cmd, "--f-max %g: out of range (accepted: > --f-min %g Hz)", *hi, *lo);
    return 0;
}

/* Identified phase unwrapped to lie within 180 deg of the analytic one. */
static double near_phase(double deg, double ref)
{
    while (deg - ref > 180.0)
        deg -= 360.0;
    while (deg - ref < -180.0)
        deg += 360.0;
    return deg;
}

static void write_csv(const mgi_identify_point *p, const double *aph, size_t n)
{
    puts("freq_hz,magnitude,phase_deg,analytic_magnitude,analytic_phase_deg");
    for (size_t k = 0; k < n; k++)
        printf("%.9g,%.9g,%.6f,%.9g,%.6f\n", p[k].freq_hz, cabs(p[k].h),
               near_phase(carg(p[k].h) * 180.0 / MGI_PI, aph[k]), cabs(p[k].model), aph[k]);
}

static void write_json(const options *op, const mgi_identify_point *p, const double *aph,
                       size_t n)
{
    mgi_json j;
    double worst = 0.0;
    mgi_json_init(&j, stdout, 2);
    mgi_json_begin_object(&j);
    mgi_json_kv_string(&j, "scenario", op->a.scenario);
    mgi_json_kv_string(&j, "input", op->input ? "force" : "base");
    mgi_json_key(&j, "points");
    mgi_json_begin_array(&j);
    for (size_t k = 0; k < n; k++) {
        const double m = cabs(p[k].h), am = cabs(p[k].model);
        worst = fmax(worst, fabs(m / am - 1.0));
        mgi_json_begin_object(&j);
        mgi_json_kv_number(&j, "freq_hz", p[k].freq_hz);
        mgi_json_kv_number(&j, "magnitude", m);
        mgi_json_kv_number(&j, "phase_deg", near_phase(carg(p[k].h) * 180.0 / MGI_PI, aph[k]));
        mgi_json_kv_number(&j, "analytic_magnitude", am);
        mgi_json_kv_number(&j, "analytic_phase_deg", aph[k]);
        mgi_json_kv_number(&j, "amplitude", p[k].amplitude);
        mgi_json_end_object(&j);
    }
    mgi_json_end_array(&j);
    mgi_json_kv_number(&j, "max_relative_magnitude_error", worst);
    mgi_json_end_object(&j);
    mgi_json_finish(&j);
}

static int write_plot(const options *op, const mgi_identify_point *p, size_t n)
{
    double *buf = malloc(3 * n * sizeof *buf);
    if (!buf)
        return mgi_cli_runtime(cmd, "out of memory");
    double *f = buf, *m = buf + n, *am = buf + 2 * n;
    for (size_t k = 0; k < n; k++) {
        f[k] = p[k].freq_hz;
        m[k] = cabs(p[k].h);
        am[k] = cabs(p[k].model);
    }
    const mgi_plot_series s[2] = { { f, am, n, "analytic (continuous)", 0 },
                                   { f, m, n, "identified (digital loop)", 2 } };
    const mgi_plot_axes ax = { op->input ? "Identified mobility" : "Identified transmissibility",
                               "frequency (Hz)", op->input ? "|X/F| (m/N)" : "|X/U|",
                               true, true, 0, 0, 0, 0, 0, 0, 0 };
    mgi_error err;
    mgi_status st = mgi_plot_lines(op->a.plot, &ax, s, 2, &err);
    free(buf);
    return st ? mgi_cli_runtime(cmd, "%s", err.msg) : 0;
}

static int identify(const options *op, const mgi_axis_setup *s, const mgi_tf *tf, double lo,
                    double hi)
{
    const size_t n = (size_t)op->a.points;
    double *w = malloc(3 * n * sizeof *w);
    mgi_identify_point *p = malloc(n * sizeof *p);
    int rc = 0;
    if (!w || !p) {
        rc = mgi_cli_runtime(cmd, "out of memory");
        goto done;
    }
    double *f = w + n, *aph = w + 2 * n;
    mgi_logspace(lo, hi, n, f);
    for (size_t k = 0; k < n; k++)
        w[k] = MGI_TWO_PI * f[k];
    mgi_tf_freqresp(tf, w, n, NULL, aph);
    mgi_identify_opts o;
    mgi_identify_opts_default(&o);
    o.input = op->input ? MGI_AXIS_INPUT_FORCE : MGI_AXIS_INPUT_BASE;
    const bool bar = isatty(fileno(stderr));
    for (size_t k = 0; k < n; k++) {
        mgi_error err;
        if (mgi_identify_point_run(s, tf, &o, f[k], &p[k], &err)) {
            rc = mgi_cli_runtime(cmd, "%s: at %g Hz: %s", op->a.scenario, f[k], err.msg);
            goto done;
        }
        if (bar)
            fprintf(stderr, "\ridentify: %zu/%zu frequencies", k + 1, n);
    }
    if (bar)
        fputs("\n", stderr);
    if (op->a.plot && (rc = write_plot(op, p, n)))
        goto done;
    if (op->a.json)
        write_json(op, p, aph, n);
    else
        write_csv(p, aph, n);
done:
    free(w);
    free(p);
    return rc;
}

int mgi_cmd_identify(int argc, char **argv)
{
    static const char *const inputs[] = { "base", "force", NULL };
    options op = { { 0 }, 0 };
    int rc = mgi_identify_args_parse(argc, argv, &op.a, help);
    if (rc)
        return rc < 0 ? MGI_EXIT_OK : rc;
    /* A scenario with a root `sixdof` group runs the 6-DOF prototype. */
    if (mgi_six_cmd_wants(op.a.scenario))
        return mgi_six_cmd_identify(&op.a);
    if (op.a.input && !mgi_cli_choice(cmd, "--input", op.a.input, inputs, &op.input))
        return MGI_EXIT_USAGE;
    if (op.a.points == 0)
        op.a.points = 24;
    else if (op.a.points < 2)
        return mgi_cli_fail(cmd, "--points %ld: out of range (accepted: 2 to 1000)", op.a.points);
    mgi_axis_setup setup;
    mgi_error err;
    mgi_tf tf;
    double lo, hi;
    if (mgi_scenario_load(op.a.scenario, NULL, &setup, &err)) {
        rc = mgi_cli_fail(cmd, "%s", err.msg);
        goto done;
    }
    if ((rc = sweep(&op, &setup, &lo, &hi)))
        goto done;
    if (mgi_axis_analytic_tf(&setup, op.input ? MGI_AXIS_INPUT_FORCE : MGI_AXIS_INPUT_BASE, &tf,
                             &err)) {
        rc = mgi_cli_fail(cmd, "%s: %s", op.a.scenario, err.msg);
        goto done;
    }
    if (!mgi_tf_is_stable(&tf)) { /* a sweep of an unstable loop measures nothing */
        rc = mgi_cli_fail(cmd, "%s: the loop's continuous model is unstable (closed-loop poles "
                          "in the right half-plane); raise the controller's stiffness or "
                          "damping", op.a.scenario);
        goto done;
    }
    rc = identify(&op, &setup, &tf, lo, hi);
done:
    mgi_axis_setup_free(&setup);
    return rc;
}
