/* mgiso simulate: run a scenario in the time domain with the digital
 * controller in the loop; summary, time series and plot. */
#include <errno.h>
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "cli/cli.h"
#include "cli/sim_args.h"
#include "cli/six_cmd.h"
#include "mgiso/json.h"
#include "mgiso/plot.h"
#include "mgiso/scenario.h"
#include "mgiso/sim_axis.h"
#include "mgiso/units.h"

static const char *const cmd = "simulate";

static void help(void)
{
    puts("usage: mgiso simulate SCENARIO [--duration S] [--seed N] [--out DIR]\n"
         "                      [--decimate N] [--json] [--plot] [--quiet]\n\n"
         "Runs the scenario's plant, disturbance environment and digital controller\n"
         "in the time domain (RK4 plant, controller at sim.rate_hz, zero-order hold).\n"
         "  --duration S   simulated time (default: sim.duration_s)\n"
         "  --seed N       noise and random-source seed (default: sim.seed)\n"
         "  --out DIR      write DIR/timeseries.csv and DIR/summary.json (DIR is\n"
         "                 created if its parent exists); without it nothing is written\n"
         "  --decimate N   keep every Nth controller sample in the time series (1)\n"
         "  --json         the summary as JSON on stdout instead of text on stderr\n"
         "  --plot         also DIR/timeseries.png: base and payload acceleration,\n"
         "                 RMS over 0.1 s windows on a log axis\n"
         "  --quiet        no text summary, no progress bar\n"
         "Examples: examples/lorentz-1dof.cfg, magnet-1dof-lab.cfg,\n"
         "          feedforward-1dof.cfg, shuttle-mix.cfg\n\n"
         "A scenario with a `sixdof` group runs the 6-DOF prototype (examples/\n"
         "lab-liftoff.cfg, lab-isolation.cfg, orbit-shuttle.cfg, learjet.cfg): the\n"
         "platform on its magnets, the base moved in 6 DOF, a gravity profile, the\n"
         "coupled or independent controller. --out DIR then holds timeseries.csv\n"
         "(every --decimate-th step, default 10) and summary.json, --plot DIR/gaps.png.\n"
         "Its summary keys: liftoff_time_s (null if never), touchdowns_after_liftoff,\n"
         "settle_time_s, max_gap_error_m (last 10%), max_current_a, payload_rms and\n"
         "base_rms per DOF (last half; g or rad/s^2), attenuation_db, contact counts.");
}

typedef mgi_simulate_args options;

/* --- time series and plot -------------------------------------------------- */

typedef struct {
    FILE *csv;
    long decimate, count;
    /* For the plot: RMS of base and payload over windows of `stride`
     * samples (0.1 s or longer), which shows both on one log axis. */
    double *t, *base, *payload;
    size_t n, cap, stride, in_win;
    double sq_b, sq_p;
} recorder;

static void window_sample(recorder *r, const mgi_axis_sample *s)
{
    const double b = s->base_accel_m_s2 / MGI_G0_M_S2, p = s->payload_accel_m_s2 / MGI_G0_M_S2;
    r->sq_b += b * b;
    r->sq_p += p * p;
    if (++r->in_win < r->stride || r->n >= r->cap)
        return;
    r->t[r->n] = s->t_s;
    r->base[r->n] = sqrt(r->sq_b / (double)r->in_win);
    r->payload[r->n++] = sqrt(r->sq_p / (double)r->in_win);
    r->in_win = 0;
    r->sq_b = r->sq_p = 0.0;
}

static void on_sample(void *ctx, const mgi_axis_sample *s)
{
    recorder *r = ctx;
    const long k = r->count++;
    if (r->csv && k % r->decimate == 0) {
        fprintf(r->csv, "%.9g,%.9g,%.9g,%.9g", s->t_s, s->base_accel_m_s2 / MGI_G0_M_S2,
                s->payload_accel_m_s2 / MGI_G0_M_S2, s->rel_m);
        for (unsigned c = 0; c < s->n_coils; c++)
            fprintf(r->csv, ",%.9g", s->current_a[c]);
        fprintf(r->csv, ",%.9g,%u\n", s->force_cmd_n, (unsigned)s->faults);
    }
    if (r->t)
        window_sample(r, s);
}

static int open_outputs(const options *op, const mgi_axis_sim *sim, recorder *r)
{
    char path[4200];
    if (mkdir(op->out, 0777) != 0 && errno != EEXIST)
        return mgi_cli_runtime(cmd, "--out '%s': cannot create the folder: %s", op->out,
                               strerror(errno));
    snprintf(path, sizeof path, "%s/timeseries.csv", op->out);
    if (!(r->csv = fopen(path, "w")))
        return mgi_cli_runtime(cmd, "%s: cannot write: %s", path, strerror(errno));
    fputs("t_s,base_accel_g,payload_accel_g,rel_disp_m", r->csv);
    for (unsigned c = 0; c < sim->plant.n_coils; c++)
        fprintf(r->csv, ",current_%u_a", c);
    fputs(",force_cmd_n,faults\n", r->csv);
    if (op->plot) {
        const uint64_t total = mgi_axis_sim_total_steps(sim);
        const uint64_t win = (uint64_t)ceil(0.1 * sim->setup->sim.rate_hz);
        r->cap = 5000;
        r->stride = total / r->cap + 1 > win ? total / r->cap + 1 : win;
        r->t = malloc(3 * r->cap * sizeof *r->t);
        if (!r->t)
            return mgi_cli_runtime(cmd, "out of memory");
        r->base = r->t + r->cap;
        r->payload = r->base + r->cap;
    }
    return 0;
}

static int write_plot(const options *op, const recorder *r)
{
    char path[4200];
    snprintf(path, sizeof path, "%s/timeseries.png", op->out);
    const mgi_plot_series s[2] = { { r->t, r->base, r->n, "base", 0 },
                                   { r->t, r->payload, r->n, "payload", 0 } };
    const mgi_plot_axes ax = { "Base and payload acceleration (RMS over 0.1 s)", "time (s)",
                               "acceleration (g RMS)", false, true, 0, 0, 0, 0, 0, 0, 0 };
    mgi_error err;
    if (mgi_plot_lines(path, &ax, s, 2, &err))
        return mgi_cli_runtime(cmd, "%s", err.msg);
    return 0;
}

/* --- running --------------------------------------------------------------- */

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static void progress(double frac)
{
    const int w = 40, k = (int)(frac * w);
    fprintf(stderr, "\r[%.*s%*s] %3.0f%%", k, "########################################",
            w - k, "", 100.0 * frac);
}

/* In chunks, with a bar once the run looks longer than about a second. */
static int run(mgi_axis_sim *sim, bool bar_allowed, double *wall_s)
{
    const uint64_t total = mgi_axis_sim_total_steps(sim), chunk = total / 200 + 1;
    const double t0 = now_s();
    bool bar = false;
    for (uint64_t done = 0; done < total;) {
        const uint64_t n = total - done < chunk ? total - done : chunk;
        int st = mgi_axis_sim_run(sim, n);
        if (st)
            return st;
        done += n;
        const double el = now_s() - t0;
        if (bar_allowed && !bar && el > 0.2 && el * (double)total / (double)done > 1.0)
            bar = true;
        if (bar)
            progress((double)done / (double)total);
    }
    if (bar)
        fputs("\n", stderr);
    *wall_s = now_s() - t0;
    return 0;
}

/* --- summary ---------------------------------------------------------------- */

static double attenuation_db(double base, double payload)
{
    return payload > 0.0 && base > 0.0 ? 20.0 * log10(base / payload) : NAN;
}

static void summary_json(FILE *f, const options *op, const mgi_axis_sim *sim)
{
    const mgi_axis_stats *st = &sim->stats;
    const mgi_axis_setup *su = sim->setup;
    const double b = mgi_axis_stats_base_rms(st) / MGI_G0_M_S2;
    const double p = mgi_axis_stats_payload_rms(st) / MGI_G0_M_S2;
    mgi_json j;
    mgi_json_init(&j, f, 2);
    mgi_json_begin_object(&j);
    mgi_json_kv_string(&j, "scenario", op->scenario);
    mgi_json_kv_number(&j, "duration_s", (double)st->steps / su->sim.rate_hz);
    mgi_json_kv_number(&j, "controller_rate_hz", su->sim.rate_hz);
    mgi_json_kv_int(&j, "substeps", su->sim.substeps);
    mgi_json_kv_bool(&j, "delay", su->sim.delay);
    mgi_json_kv_int(&j, "seed", (long long)su->sim.seed);
    mgi_json_kv_int(&j, "controller_steps", (long long)st->steps);
    mgi_json_kv_number(&j, "settle_s", su->sim.settle_s);
    mgi_json_kv_number(&j, "base_rms_g", b);
    mgi_json_kv_number(&j, "payload_rms_g", p);
    mgi_json_kv_number(&j, "attenuation_db", attenuation_db(b, p));
    mgi_json_kv_number(&j, "max_rel_disp_m", st->max_rel_m);
    mgi_json_kv_number(&j, "stroke_limit_m", su->plant.stop.stroke_m);
    mgi_json_kv_int(&j, "contact_events", (long long)st->contact_events);
    mgi_json_kv_number(&j, "max_penetration_m", st->max_penetration_m);
    mgi_json_kv_number(&j, "max_current_a", st->max_current_a);
    mgi_json_kv_int(&j, "faults", (long long)st->fault_steps);
    mgi_json_kv_int(&j, "fault_flags", st->fault_flags);
    mgi_json_key(&j, "fault_names");
    mgi_json_begin_array(&j);
    for (uint32_t bit = 1; bit; bit <<= 1)
        if ((st->fault_flags & bit) && mgi_axis_fault_name(bit))
            mgi_json_string(&j, mgi_axis_fault_name(bit));
    mgi_json_end_array(&j);
    mgi_json_end_object(&j);
    mgi_json_finish(&j);
}

static void summary_text(const options *op, const mgi_axis_sim *sim, double wall_s)
{
    const mgi_axis_stats *st = &sim->stats;
    const mgi_axis_setup *su = sim->setup;
    const double b = mgi_axis_stats_base_rms(st) / MGI_G0_M_S2;
    const double p = mgi_axis_stats_payload_rms(st) / MGI_G0_M_S2;
    const double dur = (double)st->steps / su->sim.rate_hz;
    fprintf(stderr, "%s: %.6g s at %.6g Hz (%llu controller steps, %.3g s wall, %.0fx real time)\n",
            op->scenario, dur, su->sim.rate_hz, (unsigned long long)st->steps, wall_s,
            wall_s > 0.0 ? dur / wall_s : 0.0);
    fprintf(stderr, "  base RMS        %.4g g\n  payload RMS     %.4g g\n", b, p);
    const double att = attenuation_db(b, p);
    if (isfinite(att))
        fprintf(stderr, "  attenuation     %.3g dB\n", att);
    else
        fputs("  attenuation     n/a (no base motion)\n", stderr);
    fprintf(stderr, "  max |x - u|     %.4g m of %.4g m stroke, %llu contact events\n",
            st->max_rel_m, su->plant.stop.stroke_m, (unsigned long long)st->contact_events);
    fprintf(stderr, "  max current     %.4g A\n", st->max_current_a);
    fprintf(stderr, "  faults          %llu steps with sensor faults; flags:",
            (unsigned long long)st->fault_steps);
    for (uint32_t bit = 1; bit; bit <<= 1)
        if ((st->fault_flags & bit) && mgi_axis_fault_name(bit))
            fprintf(stderr, " %s", mgi_axis_fault_name(bit));
    fputs(st->fault_flags ? "\n" : " none\n", stderr);
}

static int write_summary(const options *op, const mgi_axis_sim *sim)
{
    char path[4200];
    snprintf(path, sizeof path, "%s/summary.json", op->out);
    FILE *f = fopen(path, "w");
    if (!f)
        return mgi_cli_runtime(cmd, "%s: cannot write: %s", path, strerror(errno));
    summary_json(f, op, sim);
    return fclose(f) == 0 ? 0 : mgi_cli_runtime(cmd, "%s: write failed", path);
}

static int simulate(const options *op, mgi_axis_sim *sim, recorder *rec)
{
    int rc;
    if (op->out && (rc = open_outputs(op, sim, rec)))
        return rc;
    sim->on_sample = on_sample;
    sim->sample_ctx = rec;
    double wall = 0.0;
    int st = run(sim, !op->quiet && isatty(fileno(stderr)), &wall);
    if (rec->csv && fclose(rec->csv) != 0)
        st = st ? st : -1;
    rec->csv = NULL;
    if (st)
        return mgi_cli_runtime(cmd, "%s: the simulation failed at t = %g s (%s)", op->scenario,
                               mgi_sim_driver_time(&sim->drv),
                               st == MGI_ENUMERIC ? "the plant state went non-finite"
                                                  : "could not write the time series");
    if (op->out && ((rc = write_summary(op, sim)) || (op->plot && (rc = write_plot(op, rec)))))
        return rc;
    if (op->json)
        summary_json(stdout, op, sim);
    else if (!op->quiet)
        summary_text(op, sim, wall);
    return MGI_EXIT_OK;
}

int mgi_cmd_simulate(int argc, char **argv)
{
    options op = { 0 };
    int rc = mgi_simulate_args_parse(argc, argv, &op, help);
    if (rc)
        return rc < 0 ? MGI_EXIT_OK : rc;
    /* A scenario with a root `sixdof` group runs the 6-DOF prototype. */
    if (mgi_six_cmd_wants(op.scenario))
        return mgi_six_cmd_simulate(&op);
    if (op.decimate == 0)
        op.decimate = 1;
    mgi_axis_setup setup;
    mgi_axis_sim sim;
    mgi_error err;
    recorder rec = { .decimate = op.decimate };
    if (mgi_scenario_load(op.scenario, &op.o, &setup, &err)) {
        mgi_axis_setup_free(&setup);
        return mgi_cli_fail(cmd, "%s", err.msg);
    }
    if (mgi_axis_sim_init(&sim, &setup, &err)) {
        mgi_axis_setup_free(&setup);
        return mgi_cli_fail(cmd, "%s: %s", op.scenario, err.msg);
    }
    rc = simulate(&op, &sim, &rec);
    if (rec.csv)
        fclose(rec.csv);
    free(rec.t);
    mgi_axis_sim_free(&sim);
    mgi_axis_setup_free(&setup);
    return rc;
}
