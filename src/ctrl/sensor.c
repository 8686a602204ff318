/* Raw sensor guard: reject NaN/Inf and out-of-range samples, flag stuck. */
#include "mgiso/ctrl_sensor.h"

#include <math.h>

void mgi_sensor_reset(mgi_sensor *s)
{
    s->last_good = s->initial;
    s->last_raw = NAN; /* equal to nothing: the first sample is no repeat */
    s->same_count = 0;
    s->flags = 0;
}
