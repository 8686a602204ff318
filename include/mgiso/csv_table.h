/* Small numeric CSV tables with a fixed header line (e.g. a one-third-octave
 * requirement: band_lower_hz,band_center_hz,band_upper_hz,requirement_rms_g).
 * Blank lines and lines starting with '#' are skipped. */
#ifndef MGISO_CSV_TABLE_H
#define MGISO_CSV_TABLE_H

#include <stddef.h>

#include "mgiso/status.h"

/* Reads rows of n_cols finite numbers after the exact header line into a
 * malloc'ed row-major array (*data, caller frees), at most max_rows rows.
 * MGI_EFORMAT with "FILE:LINE: ..." for anything else. */
mgi_status mgi_csv_table_read(const char *path, const char *header, size_t n_cols,
                              size_t max_rows, double **data, size_t *n_rows, mgi_error *err);

#endif
