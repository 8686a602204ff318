/* Helpers shared by the cmocka tests. */
#ifndef MGI_TEST_UTIL_H
#define MGI_TEST_UTIL_H

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

#include <cmocka.h>

/* |a - b| <= rel * max(|a|, |b|) + abs_tol, with a readable failure. */
#define assert_close(a, b, rel, abs_tol)                                                      \
    do {                                                                                      \
        double a_ = (a), b_ = (b);                                                            \
        double tol_ = (rel) * fmax(fabs(a_), fabs(b_)) + (abs_tol);                           \
        if (!(fabs(a_ - b_) <= tol_))                                                         \
            fail_msg("%s = %.17g, %s = %.17g, differ by %.3g > %.3g", #a, a_, #b, b_,        \
                     fabs(a_ - b_), tol_);                                                    \
    } while (0)

/* Source tree root (set by CTest), for data files. */
static inline const char *mgi_test_src(void)
{
    const char *s = getenv("MGI_SRC");
    return s ? s : ".";
}

/* Write text to a new temporary file and put its name in path (at least
 * 32 bytes); the caller removes it. */
static inline void mgi_test_temp_file(const char *text, char *path, size_t n)
{
    snprintf(path, n, "/tmp/mgi_test_XXXXXX");
    int fd = mkstemp(path);
    assert_true(fd >= 0);
    FILE *f = fdopen(fd, "w");
    assert_non_null(f);
    fputs(text, f);
    fclose(f);
}

#endif
