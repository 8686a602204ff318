/* 6-DOF summaries, time series and plots. */
#include "mgiso/six_output.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "mgiso/json.h"
#include "mgiso/plot.h"
#include "mgiso/units.h"

static const char *const rms_keys[6] = { "x_g", "y_g", "z_g", "rx_rad_s2", "ry_rad_s2",
                                         "rz_rad_s2" };

static double edge_unit(int dof, double v)
{
    return dof < 3 ? v / MGI_G0_M_S2 : v;
}

double mgi_six_attenuation_db(const mgi_six_summary *s, int dof)
{
    if (!(s->base_rms[dof] > 0.0))
        return NAN;
    return 20.0 * log10(s->payload_rms[dof] / s->base_rms[dof]);
}

static void rms_object(mgi_json *j, const char *key, const double *v)
{
    mgi_json_key(j, key);
    mgi_json_begin_object(j);
    for (int k = 0; k < 6; k++)
        mgi_json_kv_number(j, rms_keys[k], edge_unit(k, v[k]));
    mgi_json_end_object(j);
}

void mgi_six_summary_json(FILE *f, const char *scenario, const mgi_six_scenario *sc,
                          const mgi_six_summary *s)
{
    mgi_json j;
    mgi_json_init(&j, f, 2);
    mgi_json_begin_object(&j);
    mgi_json_kv_string(&j, "scenario", scenario);
    mgi_json_kv_string(&j, "layout", sc->layout.name);
    mgi_json_kv_string(&j, "mode", sc->ctrl.mode == MGI_CTRL_SIX_COUPLED ? "coupled" : "independent");
    mgi_json_kv_int(&j, "magnets", (long long)sc->layout.n_magnets);
    mgi_json_kv_int(&j, "sensor_channels", (long long)(6 * sc->layout.n_sites));
    mgi_json_kv_number(&j, "duration_s", s->duration_s);
    mgi_json_kv_number(&j, "controller_rate_hz", s->rate_hz);
    mgi_json_kv_number(&j, "liftoff_time_s", s->liftoff_time_s); /* NAN -> null */
    mgi_json_kv_int(&j, "touchdowns_after_liftoff", s->touchdowns_after_liftoff);
    mgi_json_kv_number(&j, "settle_time_s", s->settle_time_s);
    mgi_json_kv_number(&j, "max_gap_error_m", s->max_gap_error_m);
    mgi_json_kv_number(&j, "max_current_a", s->max_current_a);
    mgi_json_kv_number(&j, "max_rel_disp_m", s->max_rel_disp_m);
    mgi_json_kv_number(&j, "stroke_limit_m", s->stroke_limit_m);
    mgi_json_kv_number(&j, "max_stop_penetration_m", fmax(s->max_penetration_m, 0.0));
    mgi_json_kv_int(&j, "contact_events", s->contact_events);
    mgi_json_kv_int(&j, "upper_stop_contacts", s->upper_stop_contacts);
    mgi_json_kv_int(&j, "faults", s->faults);
    rms_object(&j, "payload_rms", s->payload_rms);
    rms_object(&j, "base_rms", s->base_rms);
    mgi_json_key(&j, "attenuation_db");
    mgi_json_begin_object(&j);
    for (int k = 0; k < 6; k++)
        mgi_json_kv_number(&j, mgi_six_dof_names[k], mgi_six_attenuation_db(s, k));
    mgi_json_end_object(&j);
    mgi_json_end_object(&j);
    mgi_json_finish(&j);
}

void mgi_six_summary_text(FILE *f, const char *scenario, const mgi_six_scenario *sc,
                          const mgi_six_summary *s)
{
    fprintf(f, "6-DOF %s: %s, %s control, %zu magnets, %zu channels, %g Hz, %g s\n", scenario,
            sc->layout.name, sc->ctrl.mode == MGI_CTRL_SIX_COUPLED ? "coupled" : "independent",
            sc->layout.n_magnets, 6 * sc->layout.n_sites, s->rate_hz, s->duration_s);
    if (isnan(s->liftoff_time_s))
        fprintf(f, "  never lifted off the stops\n");
    else {
        char settled[32] = "never settled";
        if (!isnan(s->settle_time_s))
            snprintf(settled, sizeof settled, "settled %.3f s", s->settle_time_s);
        fprintf(f, "  lift-off %.3f s, %s, touchdowns after lift-off %ld, "
                   "upper-stop contacts %ld\n", s->liftoff_time_s, settled,
                s->touchdowns_after_liftoff, s->upper_stop_contacts);
    }
    fprintf(f, "  stroke used %.3f of %.3f mm, max current %.3f A, gap error (last 10%%) %.3g um, "
               "faults %ld\n", 1e3 * s->max_rel_disp_m, 1e3 * s->stroke_limit_m,
            s->max_current_a, 1e6 * s->max_gap_error_m, s->faults);
    fprintf(f, "  %-3s %14s %14s %10s   (last half; g or rad/s^2)\n", "dof", "base_rms",
            "payload_rms", "atten_dB");
    for (int k = 0; k < 6; k++) {
        fprintf(f, "  %-3s %14.4g %14.4g ", mgi_six_dof_names[k], edge_unit(k, s->base_rms[k]),
                edge_unit(k, s->payload_rms[k]));
        double db = mgi_six_attenuation_db(s, k);
        if (isnan(db)) /* no base motion on this DOF: as the 1-DOF summary says */
            fprintf(f, "%10s\n", "n/a");
        else
            fprintf(f, "%10.1f\n", db);
    }
}

void mgi_six_csv_header(FILE *f, size_t n_mag)
{
    static const char *const pu[6] = { "m", "m", "m", "rad", "rad", "rad" };
    static const char *const au[6] = { "g", "g", "g", "rad_s2", "rad_s2", "rad_s2" };
    fprintf(f, "t_s");
    for (int k = 0; k < 6; k++)
        fprintf(f, ",payload_%s_%s", mgi_six_dof_names[k], pu[k]);
    for (int k = 0; k < 6; k++)
        fprintf(f, ",base_%s_%s", mgi_six_dof_names[k], pu[k]);
    for (int k = 0; k < 6; k++)
        fprintf(f, ",payload_accel_%s_%s", mgi_six_dof_names[k], au[k]);
    for (int k = 0; k < 6; k++)
        fprintf(f, ",base_accel_%s_%s", mgi_six_dof_names[k], au[k]);
    for (size_t j = 0; j < n_mag; j++)
        fprintf(f, ",gap%zu_m", j);
    for (size_t j = 0; j < n_mag; j++)
        fprintf(f, ",current%zu_a", j);
    for (size_t j = 0; j < n_mag; j++)
        fprintf(f, ",force%zu_n", j);
    fprintf(f, ",flags\n");
}

void mgi_six_csv_row(FILE *f, const mgi_six_sample *s)
{
    fprintf(f, "%.6f", s->t_s);
    for (int k = 0; k < 6; k++)
        fprintf(f, ",%.9g", s->payload[k]);
    for (int k = 0; k < 6; k++)
        fprintf(f, ",%.9g", s->base[k]);
    for (int k = 0; k < 6; k++)
        fprintf(f, ",%.6g", edge_unit(k, s->payload_acc[k]));
    for (int k = 0; k < 6; k++)
        fprintf(f, ",%.6g", edge_unit(k, s->base_acc[k]));
    for (size_t j = 0; j < s->n_mag; j++)
        fprintf(f, ",%.7g", s->gap_m[j]);
    for (size_t j = 0; j < s->n_mag; j++)
        fprintf(f, ",%.6g", s->current_a[j]);
    for (size_t j = 0; j < s->n_mag; j++)
        fprintf(f, ",%.6g", s->force_n[j]);
    fprintf(f, ",%u\n", (unsigned)s->flags);
}

mgi_status mgi_six_plot_gaps(const char *path, const char *title, const double *t,
                             const double *gap_m, size_t n, size_t n_mag, mgi_error *err)
{
    double *y = malloc(n * n_mag * sizeof *y);
    mgi_plot_series *s = calloc(n_mag, sizeof *s);
    char (*labels)[32] = calloc(n_mag, sizeof *labels);
    mgi_status st = MGI_OK;
    if (!y || !s || !labels) {
        st = mgi_error_set(err, MGI_ENOMEM, "plot: no memory");
        goto done;
    }
    for (size_t j = 0; j < n_mag; j++) {
        for (size_t i = 0; i < n; i++)
            y[j * n + i] = 1e3 * gap_m[i * n_mag + j];
        snprintf(labels[j], sizeof labels[j], "magnet %zu", j);
        s[j].x = t;
        s[j].y = y + j * n;
        s[j].n = n;
        s[j].label = labels[j];
        s[j].style = (int)(j % 2);
    }
    mgi_plot_axes ax = { 0 };
    ax.title = title;
    ax.xlabel = "time (s)";
    ax.ylabel = "gap (mm)";
    ax.legend = MGI_LEGEND_OUTSIDE_RIGHT;
    st = mgi_plot_lines(path, &ax, s, n_mag, err);
done:
    free(y);
    free(s);
    free(labels);
    return st;
}

double mgi_six_max_cross(const double complex *t, size_t n_freq, int *in, int *out, size_t *at)
{
    double best = 0.0;
    for (size_t f = 0; f < n_freq; f++)
        for (int i = 0; i < 6; i++)
            for (int j = 0; j < 6; j++) {
                double m = cabs(t[(f * 6 + (size_t)i) * 6 + (size_t)j]);
                if (i != j && m > best) {
                    best = m;
                    if (in)
                        *in = i, *out = j, *at = f;
                }
            }
    return best;
}

mgi_status mgi_six_plot_transmissibility(const char *path, const char *title,
                                         const double *freq_hz, const double complex *t,
                                         size_t n_freq, mgi_error *err)
{
    double *y = malloc(12 * n_freq * sizeof *y);
    if (!y)
        return mgi_error_set(err, MGI_ENOMEM, "plot: no memory");
    mgi_plot_series s[12];
    char labels[12][40];
    for (int i = 0; i < 6; i++) {
        for (size_t f = 0; f < n_freq; f++) {
            const double complex *row = t + (f * 6 + (size_t)i) * 6;
            double cross = 0.0;
            for (int j = 0; j < 6; j++)
                if (j != i)
                    cross = fmax(cross, cabs(row[j]));
            y[(size_t)i * n_freq + f] = cabs(row[i]);
            y[(size_t)(6 + i) * n_freq + f] = cross;
        }
        snprintf(labels[i], sizeof labels[i], "%s -> %s", mgi_six_dof_names[i],
                 mgi_six_dof_names[i]);
        snprintf(labels[6 + i], sizeof labels[6 + i], "%s -> max other", mgi_six_dof_names[i]);
        for (int k = 0; k < 2; k++) {
            mgi_plot_series *p = &s[6 * k + i];
            p->x = freq_hz;
            p->y = y + (size_t)(6 * k + i) * n_freq;
            p->n = n_freq;
            p->label = labels[6 * k + i];
            p->style = k;
        }
    }
    mgi_plot_axes ax = { 0 };
    ax.title = title;
    ax.xlabel = "frequency (Hz)";
    ax.ylabel = "|T| (payload DOF / base DOF)";
    ax.logx = ax.logy = true;
    ax.ymin = 1e-5; /* below: numerical floor of the fit, not coupling */
    ax.ymax = 10.0;
    ax.legend = MGI_LEGEND_OUTSIDE_RIGHT; /* twelve entries: beside, not over, the curves */
    mgi_status st = mgi_plot_lines(path, &ax, s, 12, err);
    free(y);
    return st;
}
