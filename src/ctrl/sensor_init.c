/* Raw sensor guard: parameter checks. */
#include "mgiso/ctrl_sensor.h"

mgi_ctrl_status mgi_sensor_init(mgi_sensor *s, mgi_real initial, mgi_real min, mgi_real max,
                                uint32_t stuck_limit)
{
    if (!mgi_ctrl_finite(initial) || min != min || max != max)
        return MGI_CTRL_NANINF;
    if (stuck_limit == 1)
        return MGI_CTRL_ARGUMENT_ERROR; /* every sample would be "stuck" */
    s->initial = initial;
    s->min = min;
    s->max = max;
    s->stuck_limit = stuck_limit;
    mgi_sensor_reset(s);
    return MGI_CTRL_OK;
}
