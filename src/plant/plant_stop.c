/* Hard stops: one-sided stiff damped contact. */
#include "mgiso/plant_stop.h"

#include <math.h>

void mgi_stop_default(mgi_stop *s)
{
    s->stroke_m = 0.00762; /* TP-2984's prototype: 0.762 cm (0.3 in.) */
    s->stiffness_n_per_m = 1e7;
    s->damping_n_s_per_m = 1e3;
}

mgi_status mgi_stop_validate(const mgi_stop *s, mgi_error *err)
{
    if (!(s->stroke_m > 0.0))
        return mgi_error_set(err, MGI_EINVAL, "stroke limit %g m out of range (> 0)", s->stroke_m);
    if (!(isfinite(s->stiffness_n_per_m) && s->stiffness_n_per_m > 0.0))
        return mgi_error_set(err, MGI_EINVAL, "stop stiffness %g N/m out of range (> 0)",
                             s->stiffness_n_per_m);
    if (!(isfinite(s->damping_n_s_per_m) && s->damping_n_s_per_m >= 0.0))
        return mgi_error_set(err, MGI_EINVAL, "stop damping %g N s/m out of range (>= 0)",
                             s->damping_n_s_per_m);
    return MGI_OK;
}

double mgi_stop_force_n(const mgi_stop *s, double x, double xd)
{
    const double d = fabs(x) - s->stroke_m;
    if (!(d > 0.0))
        return 0.0;
    const double dir = x > 0.0 ? 1.0 : -1.0;
    const double push = s->stiffness_n_per_m * d + s->damping_n_s_per_m * dir * xd;
    return push > 0.0 ? -dir * push : 0.0;
}

void mgi_stop_observe(const mgi_stop *s, mgi_stop_state *st, double x)
{
    const double d = fabs(x) - s->stroke_m;
    const bool in = d > 0.0;
    if (in && !st->in_contact)
        st->events++;
    st->in_contact = in;
    if (in && d > st->max_penetration_m)
        st->max_penetration_m = d;
}
