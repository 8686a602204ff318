/* The 1-DOF digital controller: raw sensor samples in, coil currents out.
 *
 *   gap reading -> guard -> r = gap_sign (gap - gap_nominal) --+
 *   base accel  -> guard ---------------------------------------+-> axis law
 *   payload acc -> guard ---------------------------------------+   (ctrl_law.h)
 *        force command -> actuator (ctrl_actuator.h) -> coil currents
 *
 * Sign convention: +axis is the direction the law's force and r are
 * measured in; r > 0 when the payload has moved along +axis relative to
 * the base. gap_sign = +1 when the gap reading grows with r, -1 when it
 * shrinks (e.g. the sensor reads the gap of a magnet on the +x side; then
 * gap_nominal_m = h0 and the reading IS that magnet's gap).
 *
 * One step: guard the samples (NaN/Inf, range, stuck: ctrl_sensor.h),
 * run the law with the actuator's saturation of the previous step for
 * anti-windup, map the force to currents with limits. Sample rate fs_hz
 * (default 5 kHz) overrides law.fs_hz and act.fs_hz. No allocation, no
 * globals, no I/O: the caller owns the state. */
#ifndef MGISO_CTRL_AXIS_H
#define MGISO_CTRL_AXIS_H

#include "mgiso/ctrl_actuator.h"
#include "mgiso/ctrl_law.h"
#include "mgiso/ctrl_sensor.h"

typedef struct {
    mgi_real fs_hz;          /* controller rate (> 0), default 5000 */
    mgi_real gap_nominal_m;  /* gap reading at r = 0 */
    mgi_real gap_sign;       /* +1 or -1 (see above) */
    mgi_real gap_min_m;      /* plausible gap readings; min >= max: no check */
    mgi_real gap_max_m;
    mgi_real accel_max_mps2; /* |accel| beyond this rejected (> 0, INFINITY = off);
                              * reported with the accelerometer's NANINF bit */
    uint32_t stuck_samples;  /* identical readings flagged stuck (0 = off) */
    mgi_axis_law_params law;
    mgi_actuator_params act;
} mgi_axis_ctrl_params;

typedef struct {
    mgi_real gap_m;              /* raw gap sensor reading */
    mgi_real base_accel_mps2;    /* raw base accelerometer along +axis */
    mgi_real payload_accel_mps2; /* raw payload accelerometer (if used) */
} mgi_axis_ctrl_in;

typedef struct {
    mgi_real current_a[MGI_ACT_MAX_COILS]; /* coil commands (A) */
    unsigned n_coils;
    mgi_real force_cmd_n;    /* the law's force command */
    mgi_real force_n;        /* force the limited currents give at the measured gap,
                              * along +axis (single magnet: its total pull,
                              * bias_force_n included) */
    mgi_real rel_m;          /* r used this step */
    mgi_real base_vel_mps;   /* base velocity estimate */
    uint32_t faults;         /* MGI_FAULT_* of this step */
} mgi_axis_ctrl_out;

enum {
    MGI_AXIS_USES_GAP = 1u << 0,
    MGI_AXIS_USES_BASE = 1u << 1,
    MGI_AXIS_USES_PAYLOAD = 1u << 2
};

typedef struct {
    mgi_axis_ctrl_params p;
    mgi_sensor gap, base, payload;
    mgi_axis_law law;
    mgi_actuator act;
    uint32_t uses;           /* MGI_AXIS_USES_*: sensors read (others ignored) */
    int sat_dir;             /* actuator saturation of the previous step */
    uint32_t faults_sticky;  /* OR of every step's faults since reset */
    uint64_t steps;
} mgi_axis_ctrl;

/* 5 kHz, gap_sign +1, no range/stuck checks, default law (ctrl_law.h),
 * a Lorentz actuator of 1 N/A with no current or slew limit. */
void mgi_axis_ctrl_default(mgi_axis_ctrl_params *p);
/* Validates p (own fields, then law with prefix-free names such as
 * "leak_hz ...", then actuator) without touching any state; on failure
 * *culprit (if not NULL) is a string literal naming the parameter and its
 * accepted range, else NULL. Added after the first API publication: use it
 * to turn an init failure into a one-line message. */
mgi_ctrl_status mgi_axis_ctrl_check(const mgi_axis_ctrl_params *p, const char **culprit);
/* Validates everything; the state is usable only after MGI_CTRL_OK. */
mgi_ctrl_status mgi_axis_ctrl_init(mgi_axis_ctrl *s, const mgi_axis_ctrl_params *p);
void mgi_axis_ctrl_reset(mgi_axis_ctrl *s);
void mgi_axis_ctrl_step(mgi_axis_ctrl *s, const mgi_axis_ctrl_in *in, mgi_axis_ctrl_out *out);

#endif
