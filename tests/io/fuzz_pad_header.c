/* libFuzzer target: any bytes as a PAD header. The parser must return a
 * status (and a one-line message) without crashing, leaking or reading
 * past the buffer. */
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "mgiso/pad.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    mgi_pad_header h;
    mgi_error err;
    /* A copy of exactly size bytes, so ASan sees any overread. */
    char *buf = malloc(size ? size : 1);
    if (!buf)
        return 0;
    memcpy(buf, data, size);
    mgi_status st = mgi_pad_header_parse(buf, size, "fuzz.header", &h, &err);
    if (st != MGI_OK && (strchr(err.msg, '\n') || !err.msg[0]))
        abort(); /* messages are one non-empty line */
    if (st == MGI_OK && !(h.sample_rate_hz > 0.0 && h.cutoff_hz <= 0.5 * h.sample_rate_hz))
        abort(); /* an accepted header satisfies its checks */
    free(buf);
    return 0;
}
