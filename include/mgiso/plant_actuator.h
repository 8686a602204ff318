/* Plant side of the actuator: coil currents to force on the payload.
 *
 * Kinds and signs match the controller's (ctrl_actuator.h), x = payload
 * displacement relative to the base along +axis:
 *  - LORENTZ: F = gain i (one bipolar coil);
 *  - MAGNET_PAIR: coil 0 on the +x side (gap h0 - x), coil 1 on the -x
 *    side (gap h0 + x): F = kappa (i0^2/(h0-x)^2 - i1^2/(h0+x)^2);
 *  - MAGNET_SINGLE: one magnet on the +x side: F = kappa i^2/(h0-x)^2.
 * The real force law (magnet.h), not its linearization. A gap is floored at
 * 1% of h0 so that the law stays finite if the contact model lets the
 * armature reach the pole (the stops normally prevent it).
 *
 * Amplifier per coil: the command is clipped to the current limit
 * ([-max, max] Lorentz, [0, max] magnets, a unipolar drive). With
 * bandwidth_hz > 0 the coil current follows by di/dt = wa (i_cmd - i); with
 * also inductance and a supply voltage, the drive voltage
 * V = R i + L wa (i_cmd - i) is clipped to +-supply_v and L di/dt = V - R i,
 * so large steps slew at the voltage limit. bandwidth_hz = 0: ideal
 * (current = clipped command). */
#ifndef MGISO_PLANT_ACTUATOR_H
#define MGISO_PLANT_ACTUATOR_H

#include <stdbool.h>

#include "mgiso/magnet.h"
#include "mgiso/status.h"

typedef enum {
    MGI_PLANT_LORENTZ = 0,
    MGI_PLANT_MAGNET_PAIR = 1,
    MGI_PLANT_MAGNET_SINGLE = 2
} mgi_plant_act_kind;

#define MGI_PLANT_MAX_COILS 2

typedef struct {
    mgi_plant_act_kind kind;
    double gain_n_per_a;   /* Lorentz, > 0 */
    mgi_magnet magnet;     /* magnets */
    double gap0_m;         /* magnets: nominal gap h0 > 0 */
    double current_max_a;  /* amplifier limit per coil, > 0 (INFINITY = none) */
    double bandwidth_hz;   /* current loop, >= 0 (0 = ideal) */
    double resistance_ohm; /* >= 0 */
    double inductance_h;   /* >= 0 (0 = no voltage limit modelled) */
    double supply_v;       /* > 0 with inductance, INFINITY = none */
} mgi_plant_actuator;

void mgi_plant_actuator_default(mgi_plant_actuator *a);
mgi_status mgi_plant_actuator_validate(const mgi_plant_actuator *a, mgi_error *err);
unsigned mgi_plant_actuator_coils(const mgi_plant_actuator *a);
/* Coil currents have states when the amplifier has a bandwidth. */
bool mgi_plant_actuator_dynamic(const mgi_plant_actuator *a);
/* The command after the amplifier's current limit (a NaN drives none). */
static inline double mgi_plant_actuator_clip(const mgi_plant_actuator *a, double i_cmd_a)
{
    const double lo = a->kind != MGI_PLANT_LORENTZ ? 0.0 : -a->current_max_a;
    if (!(i_cmd_a == i_cmd_a))
        return 0.0;
    return i_cmd_a < lo ? lo : (i_cmd_a > a->current_max_a ? a->current_max_a : i_cmd_a);
}
/* di/dt of one coil at current i for command i_cmd. */
double mgi_plant_actuator_di_dt(const mgi_plant_actuator *a, double i_a, double i_cmd_a);
/* Force along +axis from coil currents i[] at relative displacement x. */
double mgi_plant_actuator_magnet_force_n(const mgi_plant_actuator *a, const double *i_a,
                                         double x_m);
static inline double mgi_plant_actuator_force_n(const mgi_plant_actuator *a, const double *i_a,
                                                double x_m)
{
    if (a->kind == MGI_PLANT_LORENTZ)
        return a->gain_n_per_a * i_a[0];
    return mgi_plant_actuator_magnet_force_n(a, i_a, x_m);
}

#endif
