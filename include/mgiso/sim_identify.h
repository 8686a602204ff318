/* Stepped-sine identification of the simulated 1-DOF loop, as on a bench
 * with a shaker: for each frequency a fresh run with one sine input (base
 * acceleration or direct force), a settling time, then a least-squares fit
 * of a cos + b sin + c0 + c1 t to the response over whole cycles (the
 * trend takes up what is left of slow transients). Base input: the ratio
 * of the payload's to the base's acceleration (= X/U); force input: the
 * relative displacement over the force (m/N). The true plant signals are
 * used, sampled at the controller ticks. Each run starts at equilibrium
 * (x = 0; a single magnet in 1 g is given its weight as bias force). */
#ifndef MGISO_SIM_IDENTIFY_H
#define MGISO_SIM_IDENTIFY_H

#include <complex.h>

#include "mgiso/sim_analytic.h"
#include "mgiso/sim_axis.h"
#include "mgiso/status.h"
#include "mgiso/tf.h"

typedef struct {
    mgi_axis_input input;
    double amplitude;  /* m/s^2 (base) or N; 0: chosen so the predicted
                        * relative motion is 5 % of the stroke */
    double settle_s;   /* 0: from the model's slowest relevant pole */
    unsigned cycles;   /* whole cycles fitted; 0: at least 1 and 1 s */
} mgi_identify_opts;

void mgi_identify_opts_default(mgi_identify_opts *o);

typedef struct {
    double freq_hz;
    double complex h;      /* identified response */
    double complex model;  /* analytic at the same frequency */
    double amplitude;      /* input amplitude used */
    double settle_s, measure_s;
} mgi_identify_point;

/* One frequency; setup's own environment is ignored (not modified).
 * analytic is mgi_axis_analytic_tf of setup for o->input. */
mgi_status mgi_identify_point_run(const mgi_axis_setup *setup, const mgi_tf *analytic,
                                  const mgi_identify_opts *o, double freq_hz,
                                  mgi_identify_point *out, mgi_error *err);

/* The natural frequency the default sweep refers to, Hz: sqrt(k/m)/2pi of
 * the static stiffness (controller + spring + umbilical - linearized
 * negative stiffness). */
double mgi_axis_natural_hz(const mgi_axis_setup *setup);

#endif
