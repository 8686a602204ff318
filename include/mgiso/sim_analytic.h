/* The continuous-time model of a 1-DOF setup: the plant linearized at
 * x = 0 and the controller's continuous design (every filter as the
 * s-domain section it discretizes), with no sampling, hold, delay or
 * quantization. It is what `mgiso identify` prints beside the identified
 * digital loop, built with the foundation's polynomial algebra (tf.h).
 *
 * With R = X - U, P(s) = K_p + K_u + (c_p + c_u) s (minus the magnet pair's
 * negative stiffness in the linearized actuator mode), the law
 * C(s) = K + c wd s/(s + wd) + Ki/s on the gap sensor G(s) = 1/(1 + tau s),
 * velocity estimates L(s) s^2 with L = 1/(s + wl) (times s/(s + wdc) with a
 * DC block), accelerometers E(s) = (1 + e) w0^2/(s^2 + 2 zeta w0 s + w0^2)
 * and the amplifier A(s) = wa/(s + wa):
 *
 *   m s^2 X = -P R - A [C G R + c ff D E_b L s^2 U + (G_v L + G_a) s^2 E_p X] + F
 *
 * where D = wd/(s + wd) is the derivative's low-pass, which the core also
 * puts on the base-velocity feedforward (ctrl_law.h).
 * Transmissibility X/U (F = 0) and mobility X/F (U = 0) follow. When the
 * scenario matches one of models.h (inertial-velocity, feedforward,
 * relative), the result equals mgi_model_tf's (tests/sim/test_analytic.c). */
#ifndef MGISO_SIM_ANALYTIC_H
#define MGISO_SIM_ANALYTIC_H

#include "mgiso/sim_axis.h"
#include "mgiso/status.h"
#include "mgiso/tf.h"

typedef enum {
    MGI_AXIS_INPUT_BASE,  /* transmissibility X/U */
    MGI_AXIS_INPUT_FORCE  /* mobility X/F, m/N */
} mgi_axis_input;

mgi_status mgi_axis_analytic_tf(const mgi_axis_setup *s, mgi_axis_input in, mgi_tf *out,
                                mgi_error *err);

#endif
