/* A continuous-time system for the simulation engine, laid out like
 * gsl_odeiv2_system: a derivative function, a dimension and opaque
 * parameters. Plants (1-DOF here, 6-DOF elsewhere) provide the function;
 * their inputs (held commands, disturbances) travel through params. */
#ifndef MGISO_SIM_SYSTEM_H
#define MGISO_SIM_SYSTEM_H

#include <stddef.h>

/* dydt = f(t, y); returns 0, or nonzero to stop the integration. */
typedef int (*mgi_sim_deriv_fn)(double t, const double *y, double *dydt, void *params);

typedef struct {
    mgi_sim_deriv_fn function;
    size_t dimension;
    void *params;
} mgi_sim_system;

#endif
