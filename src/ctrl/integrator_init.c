/* Trapezoidal integrator: parameter checks and wiring. */
#include "mgiso/ctrl_integrator.h"
#include "mgiso/ctrl_math.h"

mgi_ctrl_status mgi_integrator_init(mgi_integrator *s, mgi_real gain, mgi_real fs_hz,
                                    mgi_real y_min, mgi_real y_max, mgi_real y0)
{
    if (!mgi_ctrl_finite(gain) || !mgi_ctrl_finite(fs_hz) || !mgi_ctrl_finite(y0) ||
        y_min != y_min || y_max != y_max)
        return MGI_CTRL_NANINF;
    if (!(fs_hz > MGI_R(0.0)) || !(y_min < y_max) || y0 < y_min || y0 > y_max)
        return MGI_CTRL_ARGUMENT_ERROR;
    s->half_gain_dt = MGI_R(0.5) * gain / fs_hz;
    s->y_min = y_min;
    s->y_max = y_max;
    mgi_integrator_reset(s, y0);
    return MGI_CTRL_OK;
}
