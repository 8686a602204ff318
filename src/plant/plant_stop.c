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
