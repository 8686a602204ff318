/* Helpers shared by the controller-core tests (built in double and float). */
#ifndef MGI_CTRL_TEST_H
#define MGI_CTRL_TEST_H

#include <complex.h>

#include "test_util.h"

#include "mgiso/ctrl_biquad.h"

/* Tolerance for the double build and for the float build. */
#if defined(MGI_CTRL_FLOAT) && MGI_CTRL_FLOAT
#define TOL(d, f) (f)
#define MGI_TEST_FLOAT 1
#else
#define TOL(d, f) (d)
#define MGI_TEST_FLOAT 0
#endif

#define TEST_PI 3.14159265358979323846

/* H(z) of the section at z = exp(j w), w in rad/sample, in double. */
static inline double complex ctest_biquad_h(const mgi_biquad_coeffs *c, double w)
{
    double complex z1 = cexp(-I * w), z2 = z1 * z1;
    double complex num = (double)c->b0 + (double)c->b1 * z1 + (double)c->b2 * z2;
    double complex den = 1.0 + (double)c->a1 * z1 + (double)c->a2 * z2;
    return num / den;
}

/* Runs n samples through f (one "block"). */
static inline void ctest_run(mgi_biquad *f, const double *x, double *y, size_t n)
{
    for (size_t i = 0; i < n; i++)
        y[i] = (double)mgi_biquad_step(f, (mgi_real)x[i]);
}

/* Complex amplitude of the component exp(j w n) in y[0..n) (w = 2 pi k/n). */
static inline double complex ctest_fit(const double *y, size_t n, size_t n0, double w)
{
    double complex acc = 0.0;
    for (size_t i = 0; i < n; i++)
        acc += y[i] * cexp(-I * w * (double)(n0 + i));
    return 2.0 * acc / (double)n;
}

#endif
