/* Fixed-step integrators for mgi_sim_system, in the manner of GSL's
 * gsl_odeiv2_step_type: a const table of functions per method, passed by
 * pointer; the stepper instance owns its workspace. */
#ifndef MGISO_SIM_STEPPER_H
#define MGISO_SIM_STEPPER_H

#include "mgiso/sim_system.h"
#include "mgiso/status.h"

typedef struct {
    const char *name;
    unsigned order;
    /* Workspace, in doubles, for a system of dimension dim. */
    size_t (*work_size)(size_t dim);
    /* Advance y from t to t + h in place; returns the system's status. */
    int (*apply)(double *work, const mgi_sim_system *sys, double t, double h, double *y);
} mgi_sim_stepper_type;

/* Classical fourth-order Runge-Kutta (4 evaluations per step). */
extern const mgi_sim_stepper_type *const mgi_sim_rk4;

typedef struct {
    const mgi_sim_stepper_type *type;
    size_t dim;
    double *work;
} mgi_sim_stepper;

mgi_status mgi_sim_stepper_alloc(mgi_sim_stepper *s, const mgi_sim_stepper_type *type,
                                 size_t dim, mgi_error *err);
void mgi_sim_stepper_free(mgi_sim_stepper *s);

static inline int mgi_sim_stepper_apply(mgi_sim_stepper *s, const mgi_sim_system *sys,
                                        double t, double h, double *y)
{
    return s->type->apply(s->work, sys, t, h, y);
}

#endif
