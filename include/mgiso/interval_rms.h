/* RMS against time: the mean-removed RMS of each channel over consecutive
 * intervals of a fixed number of samples, streamed (Welford's running
 * mean and variance, so a large bias does not cost precision). An
 * incomplete last interval is dropped.
 */
#ifndef MGISO_INTERVAL_RMS_H
#define MGISO_INTERVAL_RMS_H

#include <stddef.h>

#define MGI_INTERVAL_MAX_CHANNELS 8

/* Called when interval `index` (0-based, samples index*n .. +n-1) is
 * complete, with the RMS of each channel. */
typedef void (*mgi_interval_fn)(void *ctx, size_t index, const double *rms, size_t n_channels);

typedef struct {
    size_t n_channels;
    size_t samples_per_interval;
    size_t count; /* samples in the current interval */
    size_t index; /* intervals completed */
    double mean[MGI_INTERVAL_MAX_CHANNELS];
    double m2[MGI_INTERVAL_MAX_CHANNELS];
    mgi_interval_fn on_interval;
    void *ctx;
} mgi_interval_rms;

/* n_channels 1..MGI_INTERVAL_MAX_CHANNELS, samples_per_interval >= 1. */
void mgi_interval_rms_init(mgi_interval_rms *s, size_t n_channels, size_t samples_per_interval,
                           mgi_interval_fn on_interval, void *ctx);
void mgi_interval_rms_push(mgi_interval_rms *s, const double *const *x, size_t n);

#endif
