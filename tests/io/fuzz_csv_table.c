/* libFuzzer target: any bytes as a requirement table (mgi_csv_table_read,
 * which reads a path: the input goes through a scratch file). Every value
 * returned must be finite. */
#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "mgiso/csv_table.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char path[64];
    snprintf(path, sizeof path, "/tmp/mgi_fuzz_table_%ld.csv", (long)getpid());
    FILE *f = fopen(path, "wb");
    if (!f)
        return 0;
    fwrite(data, 1, size, f);
    fclose(f);
    double *rows = NULL;
    size_t n = 0;
    mgi_error err;
    mgi_status st = mgi_csv_table_read(path, "a,b,c,d", 4, 64, &rows, &n, &err);
    if (st == MGI_OK) {
        if (n == 0 || n > 64)
            abort();
        for (size_t i = 0; i < 4 * n; i++)
            if (!isfinite(rows[i]))
                abort();
    } else if (strchr(err.msg, '\n') || rows) {
        abort(); /* one-line messages; nothing handed out on failure */
    }
    free(rows);
    remove(path);
    return 0;
}
