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

static bool in_range(const mgi_sensor *s, mgi_real x)
{
    return !(s->min < s->max) || (x >= s->min && x <= s->max);
}

/* Bitwise-equal repeats: a live ADC always has a least-significant bit of
 * noise, a dead one does not. */
static void track_stuck(mgi_sensor *s, mgi_real raw)
{
    if (s->stuck_limit == 0)
        return;
    if (raw == s->last_raw) {
        if (s->same_count < UINT32_MAX)
            s->same_count++;
    } else {
        s->same_count = 0;
    }
    s->last_raw = raw;
    if (s->same_count + 1 >= s->stuck_limit)
        s->flags |= MGI_SENSOR_STUCK;
}

mgi_real mgi_sensor_step(mgi_sensor *s, mgi_real raw)
{
    s->flags = 0;
    if (!mgi_ctrl_finite(raw)) {
        s->flags = MGI_SENSOR_NANINF;
        return s->last_good;
    }
    track_stuck(s, raw);
    if (!in_range(s, raw)) {
        s->flags |= MGI_SENSOR_RANGE;
        return s->last_good;
    }
    s->last_good = raw;
    return raw;
}
