/* Status codes and error messages shared by the hosted layers. */
#ifndef MGISO_STATUS_H
#define MGISO_STATUS_H

#include <stddef.h>

/* 0 is success; callers of the hosted layers see these named codes. */
typedef enum {
    MGI_OK = 0,
    MGI_EINVAL = 1,   /* a parameter is out of range (message names it) */
    MGI_EUNSTABLE = 2,/* a closed loop has poles in the closed right half-plane */
    MGI_ENUMERIC = 3, /* a numerical method failed */
    MGI_EIO = 4,      /* a file could not be read or written */
    MGI_ENOMEM = 5,
    MGI_EFORMAT = 6   /* a file's contents are malformed */
} mgi_status;

/* One line of human-readable detail, filled by the function that fails. */
typedef struct {
    char msg[512];
} mgi_error;

/* printf-style fill of err->msg; err may be NULL. Returns code. */
mgi_status mgi_error_set(mgi_error *err, mgi_status code, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));

#endif
