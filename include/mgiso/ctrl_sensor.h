/* Guard for one raw sensor channel: NaN/Inf and range rejection, stuck
 * detection.
 *
 * A NaN or infinite sample, or one outside [min, max] (when min < max), is
 * rejected and the last good value returned instead. A reading bit-for-bit
 * identical for stuck_limit consecutive samples raises STUCK (flag only:
 * the value is still the best available). A real ADC with noise never
 * repeats that long; a noiseless simulated sensor does, so stuck detection
 * is off (0) by default. */
#ifndef MGISO_CTRL_SENSOR_H
#define MGISO_CTRL_SENSOR_H

#include "mgiso/ctrl_types.h"

enum {
    MGI_SENSOR_NANINF = 1u << 0,
    MGI_SENSOR_RANGE = 1u << 1,
    MGI_SENSOR_STUCK = 1u << 2
};

typedef struct {
    mgi_real min, max;     /* plausible range; min >= max: no range check */
    uint32_t stuck_limit;  /* identical readings that mean stuck: 0 = off, else >= 2 */
    mgi_real initial;      /* value held before the first good sample */
    mgi_real last_good;
    mgi_real last_raw;
    uint32_t same_count;
    uint32_t flags;        /* MGI_SENSOR_* of this sample */
} mgi_sensor;

/* initial must be finite; min/max may be +-INFINITY. */
mgi_ctrl_status mgi_sensor_init(mgi_sensor *s, mgi_real initial, mgi_real min, mgi_real max,
                                uint32_t stuck_limit);
void mgi_sensor_reset(mgi_sensor *s);
static inline bool mgi_sensor_in_range(const mgi_sensor *s, mgi_real x)
{
    return !(s->min < s->max) || (x >= s->min && x <= s->max);
}

/* Bitwise-equal repeats: a live ADC always has a least-significant bit of
 * noise, a dead one does not. */
static inline void mgi_sensor_track_stuck(mgi_sensor *s, mgi_real raw)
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

/* Returns the accepted value; s->flags says what happened. Inline: it
 * runs for every channel of every step. */
static inline mgi_real mgi_sensor_step(mgi_sensor *s, mgi_real raw)
{
    s->flags = 0;
    if (!mgi_ctrl_finite(raw)) {
        s->flags = MGI_SENSOR_NANINF;
        return s->last_good;
    }
    mgi_sensor_track_stuck(s, raw);
    if (!mgi_sensor_in_range(s, raw)) {
        s->flags |= MGI_SENSOR_RANGE;
        return s->last_good;
    }
    s->last_good = raw;
    return raw;
}

#endif
