/* Fixed-step Runge-Kutta stepper (classical RK4). */
#include "mgiso/sim_stepper.h"

#include <stdlib.h>

static size_t rk4_work_size(size_t dim)
{
    return 4 * dim; /* k, accumulated sum, stage state, y0 */
}

/* The common two-state plant (position, velocity), unrolled. */
static int rk4_apply2(double *w, const mgi_sim_system *sys, double t, double h, double *y)
{
    double *k = w, ys[2];
    const double h2 = 0.5 * h, tm = t + h2;
    mgi_sim_deriv_fn f = sys->function;
    void *p = sys->params;
    int st;
    if ((st = f(t, y, k, p)))
        return st;
    double s0 = k[0], s1 = k[1];
    ys[0] = y[0] + h2 * k[0];
    ys[1] = y[1] + h2 * k[1];
    if ((st = f(tm, ys, k, p)))
        return st;
    s0 += 2.0 * k[0];
    s1 += 2.0 * k[1];
    ys[0] = y[0] + h2 * k[0];
    ys[1] = y[1] + h2 * k[1];
    if ((st = f(tm, ys, k, p)))
        return st;
    s0 += 2.0 * k[0];
    s1 += 2.0 * k[1];
    ys[0] = y[0] + h * k[0];
    ys[1] = y[1] + h * k[1];
    if ((st = f(t + h, ys, k, p)))
        return st;
    y[0] += h / 6.0 * (s0 + k[0]);
    y[1] += h / 6.0 * (s1 + k[1]);
    return 0;
}

static int rk4_apply(double *w, const mgi_sim_system *sys, double t, double h, double *y)
{
    const size_t n = sys->dimension;
    if (n == 2)
        return rk4_apply2(w, sys, t, h, y);
    double *restrict k = w, *restrict sum = w + n, *restrict ys = w + 2 * n;
    const double h2 = 0.5 * h, h6 = h / 6.0, tm = t + h2;
    mgi_sim_deriv_fn f = sys->function;
    void *p = sys->params;
    int st;
    if ((st = f(t, y, k, p)))
        return st;
    for (size_t i = 0; i < n; i++) {
        sum[i] = k[i];
        ys[i] = y[i] + h2 * k[i];
    }
    if ((st = f(tm, ys, k, p)))
        return st;
    for (size_t i = 0; i < n; i++) {
        sum[i] += 2.0 * k[i];
        ys[i] = y[i] + h2 * k[i];
    }
    if ((st = f(tm, ys, k, p)))
        return st;
    for (size_t i = 0; i < n; i++) {
        sum[i] += 2.0 * k[i];
        ys[i] = y[i] + h * k[i];
    }
    if ((st = f(t + h, ys, k, p)))
        return st;
    for (size_t i = 0; i < n; i++)
        y[i] += h6 * (sum[i] + k[i]);
    return 0;
}

static const mgi_sim_stepper_type rk4_type = { "rk4", 4, rk4_work_size, rk4_apply };
const mgi_sim_stepper_type *const mgi_sim_rk4 = &rk4_type;

mgi_status mgi_sim_stepper_alloc(mgi_sim_stepper *s, const mgi_sim_stepper_type *type,
                                 size_t dim, mgi_error *err)
{
    s->type = type;
    s->dim = dim;
    s->work = NULL;
    if (dim == 0)
        return mgi_error_set(err, MGI_EINVAL, "stepper dimension 0 out of range (>= 1)");
    s->work = calloc(type->work_size(dim), sizeof *s->work);
    if (!s->work)
        return mgi_error_set(err, MGI_ENOMEM, "stepper workspace: out of memory");
    return MGI_OK;
}

void mgi_sim_stepper_free(mgi_sim_stepper *s)
{
    free(s->work);
    s->work = NULL;
}
