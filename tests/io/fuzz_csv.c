/* libFuzzer target: any bytes as a CSV acceleration record, read to the
 * end. Every sample delivered must be finite with increasing time. */
#define _GNU_SOURCE /* fmemopen */
#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mgiso/accel.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static void check_block(const mgi_accel_block *b, double *t_prev, size_t *seen)
{
    for (size_t i = 0; i < b->n; i++, (*seen)++) {
        if (!isfinite(b->t_s[i]) || (*seen > 0 && !(b->t_s[i] > *t_prev)))
            abort();
        for (int c = 0; c < 3; c++)
            if (!isfinite(b->a_m_s2[c][i]))
                abort();
        *t_prev = b->t_s[i];
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size == 0)
        return 0; /* fmemopen needs a non-empty buffer */
    char *buf = malloc(size);
    if (!buf)
        return 0;
    memcpy(buf, data, size);
    FILE *f = fmemopen(buf, size, "r");
    mgi_accel_reader *r = NULL;
    mgi_error err;
    if (f && mgi_accel_open_csv_stream(f, "fuzz.csv", MGI_UNITS_G, &r, &err) == MGI_OK) {
        const mgi_accel_block *b;
        double t_prev = 0.0;
        size_t seen = 0;
        const size_t n = mgi_accel_info_of(r)->n_samples;
        while (mgi_accel_next(r, &b, &err) == MGI_OK && b->n > 0)
            check_block(b, &t_prev, &seen);
        if (seen != 0 && seen != n)
            abort(); /* a clean read delivers every counted row */
        mgi_accel_close(r);
    }
    if (f)
        fclose(f);
    free(buf);
    return 0;
}
