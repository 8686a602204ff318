/* Rational transfer functions in s with real coefficients.
 *
 * Every 1-DOF isolator of NASA TP-2984 is built as one of these, so that
 * magnitude, phase, poles and stability come from one piece of code.
 */
#ifndef MGISO_TF_H
#define MGISO_TF_H

#include <complex.h>
#include <stdbool.h>
#include <stddef.h>

#include "mgiso/status.h"

/* Highest polynomial degree a transfer function may carry. Fixed so that a
 * transfer function is a plain value: no allocation, copyable. */
#define MGI_TF_MAX_DEG 12

/* c[0] + c[1] s + ... + c[deg] s^deg (ascending powers). */
typedef struct {
    int deg;
    double c[MGI_TF_MAX_DEG + 1];
} mgi_poly;

typedef struct {
    mgi_poly num;
    mgi_poly den;
} mgi_tf;

/* Polynomial from ascending coefficients; trailing zeros are trimmed. */
mgi_poly mgi_poly_make(size_t n, const double *c_ascending);
/* Product and sum; MGI_EINVAL if the degree would exceed MGI_TF_MAX_DEG. */
mgi_status mgi_poly_mul(const mgi_poly *a, const mgi_poly *b, mgi_poly *out);
mgi_status mgi_poly_add(const mgi_poly *a, const mgi_poly *b, mgi_poly *out);
mgi_poly mgi_poly_scale(const mgi_poly *a, double k);
/* Horner evaluation at a complex point. */
double complex mgi_poly_eval(const mgi_poly *p, double complex s);

/* num / den. */
mgi_tf mgi_tf_make(const mgi_poly *num, const mgi_poly *den);
/* a * b (series connection) and a / b. */
mgi_status mgi_tf_mul(const mgi_tf *a, const mgi_tf *b, mgi_tf *out);
mgi_status mgi_tf_div(const mgi_tf *a, const mgi_tf *b, mgi_tf *out);

/* H(j w) for w in rad/s. */
double complex mgi_tf_eval_jw(const mgi_tf *tf, double w_rad_s);

/* H(j w[i]) for n frequencies: the batch form, vectorised across points. */
void mgi_tf_eval_jw_many(const mgi_tf *tf, const double *w_rad_s, size_t n, double complex *out);

/* Magnitude and phase over a grid of n angular frequencies (ascending).
 * Phase in degrees, unwrapped along the grid (no jump exceeds 180 deg),
 * anchored so that the first point lies in (-180, 180]. A pole exactly on
 * the grid gives an infinite magnitude and the midpoint phase (the limit of
 * vanishing damping), never a NaN. Either output may be NULL. */
void mgi_tf_freqresp(const mgi_tf *tf, const double *w_rad_s, size_t n,
                     double *mag, double *phase_deg);

/* Roots of p from the eigenvalues of its companion matrix (GSL's
 * nonsymmetric eigensolver). roots must hold p->deg entries; *n_roots is
 * set to p->deg. */
mgi_status mgi_poly_roots(const mgi_poly *p, double complex *roots, size_t *n_roots,
                          mgi_error *err);
/* Poles of tf (roots of its denominator). */
mgi_status mgi_tf_poles(const mgi_tf *tf, double complex *poles, size_t *n_poles,
                        mgi_error *err);
/* True when every pole lies in the open left half-plane. */
bool mgi_tf_is_stable(const mgi_tf *tf);

/* Log-spaced grid from lo to hi inclusive, n >= 2 points. */
void mgi_logspace(double lo, double hi, size_t n, double *out);

#endif
