/* Actuator plant: amplifier, coil and force law. */
#include "mgiso/plant_actuator.h"

#include <math.h>
#include <string.h>

#include "mgiso/units.h"

void mgi_plant_actuator_default(mgi_plant_actuator *a)
{
    memset(a, 0, sizeof *a);
    a->kind = MGI_PLANT_LORENTZ;
    a->gain_n_per_a = 1.0;
    a->current_max_a = INFINITY;
    a->supply_v = INFINITY;
}

static bool is_magnet(const mgi_plant_actuator *a)
{
    return a->kind != MGI_PLANT_LORENTZ;
}

mgi_status mgi_plant_actuator_validate(const mgi_plant_actuator *a, mgi_error *err)
{
    if (a->kind == MGI_PLANT_LORENTZ && !(isfinite(a->gain_n_per_a) && a->gain_n_per_a > 0.0))
        return mgi_error_set(err, MGI_EINVAL, "Lorentz gain %g N/A out of range (> 0)",
                             a->gain_n_per_a);
    if (is_magnet(a) && !(isfinite(a->gap0_m) && a->gap0_m > 0.0))
        return mgi_error_set(err, MGI_EINVAL, "magnet gap %g m out of range (> 0)", a->gap0_m);
    if (is_magnet(a) && !(isfinite(a->magnet.kappa_n_m2_per_a2) && a->magnet.kappa_n_m2_per_a2 > 0.0))
        return mgi_error_set(err, MGI_EINVAL, "magnet kappa %g out of range (> 0 N m^2/A^2)",
                             a->magnet.kappa_n_m2_per_a2);
    if (!(a->current_max_a > 0.0))
        return mgi_error_set(err, MGI_EINVAL, "current limit %g A out of range (> 0)",
                             a->current_max_a);
    if (!(isfinite(a->bandwidth_hz) && a->bandwidth_hz >= 0.0))
        return mgi_error_set(err, MGI_EINVAL, "amplifier bandwidth %g Hz out of range (>= 0)",
                             a->bandwidth_hz);
    if (!(isfinite(a->resistance_ohm) && a->resistance_ohm >= 0.0) ||
        !(isfinite(a->inductance_h) && a->inductance_h >= 0.0) || !(a->supply_v > 0.0))
        return mgi_error_set(err, MGI_EINVAL,
                             "coil R %g ohm, L %g H, supply %g V out of range (R, L >= 0, supply > 0)",
                             a->resistance_ohm, a->inductance_h, a->supply_v);
    return MGI_OK;
}

unsigned mgi_plant_actuator_coils(const mgi_plant_actuator *a)
{
    return a->kind == MGI_PLANT_MAGNET_PAIR ? 2u : 1u;
}

bool mgi_plant_actuator_dynamic(const mgi_plant_actuator *a)
{
    return a->bandwidth_hz > 0.0;
}

double mgi_plant_actuator_di_dt(const mgi_plant_actuator *a, double i, double i_cmd)
{
    const double wa = MGI_TWO_PI * a->bandwidth_hz, target = mgi_plant_actuator_clip(a, i_cmd);
    if (a->inductance_h <= 0.0 || isinf(a->supply_v))
        return wa * (target - i);
    const double l = a->inductance_h, r = a->resistance_ohm;
    const double v = fmin(fmax(r * i + l * wa * (target - i), -a->supply_v), a->supply_v);
    return (v - r * i) / l;
}

static double gap_floor(const mgi_plant_actuator *a, double h)
{
    return fmax(h, 0.01 * a->gap0_m);
}

double mgi_plant_actuator_magnet_force_n(const mgi_plant_actuator *a, const double *i, double x)
{
    switch (a->kind) {
    case MGI_PLANT_MAGNET_SINGLE:
        return mgi_magnet_force_n(&a->magnet, i[0], gap_floor(a, a->gap0_m - x));
    case MGI_PLANT_MAGNET_PAIR:
        return mgi_magnet_force_n(&a->magnet, i[0], gap_floor(a, a->gap0_m - x)) -
               mgi_magnet_force_n(&a->magnet, i[1], gap_floor(a, a->gap0_m + x));
    default:
        return 0.0;
    }
}
