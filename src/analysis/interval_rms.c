/* Interval RMS against time (see mgiso/interval_rms.h). */
#include "mgiso/interval_rms.h"

#include <math.h>
#include <string.h>

void mgi_interval_rms_init(mgi_interval_rms *s, size_t n_channels, size_t samples_per_interval,
                           mgi_interval_fn on_interval, void *ctx)
{
    memset(s, 0, sizeof *s);
    s->n_channels = n_channels > MGI_INTERVAL_MAX_CHANNELS ? MGI_INTERVAL_MAX_CHANNELS
                                                           : n_channels;
    s->samples_per_interval = samples_per_interval ? samples_per_interval : 1;
    s->on_interval = on_interval;
    s->ctx = ctx;
}

static void close_interval(mgi_interval_rms *s)
{
    double rms[MGI_INTERVAL_MAX_CHANNELS];
    for (size_t c = 0; c < s->n_channels; c++) {
        rms[c] = sqrt(s->m2[c] / (double)s->count);
        s->mean[c] = s->m2[c] = 0.0;
    }
    if (s->on_interval)
        s->on_interval(s->ctx, s->index, rms, s->n_channels);
    s->index++;
    s->count = 0;
}

void mgi_interval_rms_push(mgi_interval_rms *s, const double *const *x, size_t n)
{
    for (size_t i = 0; i < n; i++) {
        s->count++;
        for (size_t c = 0; c < s->n_channels; c++) {
            const double d = x[c][i] - s->mean[c];
            s->mean[c] += d / (double)s->count;
            s->m2[c] += d * (x[c][i] - s->mean[c]);
        }
        if (s->count == s->samples_per_interval)
            close_interval(s);
    }
}
