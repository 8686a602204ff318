/* One-third-octave band RMS from a one-sided PSD, and the ISS vibratory
 * requirement in those bands.
 *
 * Band RMS = sqrt(sum of PSD(f_k) df over the bins with lower <= f_k <
 * upper), f_k = k df. A band that holds no bin has no RMS (it is left out
 * of tables and plots). Compliance: RMS <= the band's limit.
 */
#ifndef MGISO_OTO_H
#define MGISO_OTO_H

#include <stdbool.h>
#include <stddef.h>

#include "mgiso/status.h"

typedef struct {
    double lower_hz, center_hz, upper_hz;
    double limit_m_s2; /* RMS limit in the band */
} mgi_oto_band;

/* The ISS vibratory requirement (ISS Microgravity Control Plan, as
 * tabulated by NASA's PIMS group): 46 bands from 0.0088 Hz to 362 Hz,
 * 1.8 ug up to a centre of 0.1 Hz, 18 ug/Hz x f_c from 0.1 to 100 Hz,
 * 1800 ug above. Returns the number of bands; *bands points at a static
 * table. */
size_t mgi_oto_iss_requirement(const mgi_oto_band **bands);

/* RMS over [lower_hz, upper_hz) of n_freq PSD values at k df. *n_bins (may
 * be NULL) receives the number of bins summed; 0 means the band is empty
 * and the result is 0. */
double mgi_oto_band_rms(const double *psd, size_t n_freq, double df_hz, double lower_hz,
                        double upper_hz, size_t *n_bins);

/* Checks a band table: positive, finite, lower < center < upper, bands in
 * ascending order and not overlapping, positive limits. */
mgi_status mgi_oto_validate(const mgi_oto_band *bands, size_t n, mgi_error *err);

#endif
