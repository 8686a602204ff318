/* Base motion and gravity for the 6-DOF isolator.
 *
 * Base motion is a sum of lines, each an acceleration a = A cos(w t + phi)
 * on one DOF (m/s^2 or rad/s^2) with the exactly consistent velocity
 * (A/w) sin(w t + phi) and position -(A/w^2) cos(w t + phi): no numerical
 * integration, so no drift. Band-limited random noise is a multisine of
 * equal lines at jittered frequencies with random phases (GSL mt19937,
 * seeded); TP-2984 Table I is a preset of such lines plus two transients,
 * each one full sine cycle of acceleration (velocity returns to zero, the
 * base is left displaced). At run time the lines are complex phasors
 * advanced by rotation, so a step costs a few multiplies per line.
 *
 * Gravity is a world vector: constant (1 g lab, 0 in orbit) or the Learjet
 * parabola along -z: cruise at 1 g, pull-up, low g, pull-out, 1 g, with
 * raised-cosine blends between segments.
 *
 * A measured record may drive the x, y, z translation besides: a record
 * source of env_source.h (samples joined linearly, integrated exactly,
 * mean and trends removed), added to the lines and pulses.
 */
#ifndef MGISO_SIX_ENV_H
#define MGISO_SIX_ENV_H

#include <stddef.h>

#include "mgiso/env_source.h"
#include "mgiso/rigid6.h"
#include "mgiso/status.h"

#define MGI_SIX_ENV_MAX_LINES 512
#define MGI_SIX_ENV_MAX_PULSES 32

typedef struct {
    int dof; /* 0..5: x y z rx ry rz */
    double amp, freq_hz, phase_rad;
} mgi_six_line;

typedef struct {
    int dof;
    double amp, freq_hz, t0_s;
} mgi_six_pulse;

typedef enum { MGI_SIX_GRAVITY_CONSTANT = 0, MGI_SIX_GRAVITY_LEARJET = 1 } mgi_six_gravity_kind;

typedef struct {
    double cruise_s, pullup_s, lowg_s, pullout_s, ramp_s;
    double pullup_g, lowg_g;
} mgi_six_learjet;

typedef struct {
    mgi_six_gravity_kind kind;
    double g_g[3]; /* constant: world vector in g */
    mgi_six_learjet jet;
} mgi_six_gravity;

typedef struct {
    size_t n_lines, n_pulses;
    mgi_six_line line[MGI_SIX_ENV_MAX_LINES];
    mgi_six_pulse pulse[MGI_SIX_ENV_MAX_PULSES];
    const mgi_env_source *record[3]; /* x y z, m/s^2; NULL: none (not owned) */
    mgi_six_gravity gravity;
} mgi_six_env_spec;

/* Empty spec with 1 g lab gravity; Learjet defaults: 5 s cruise, 5 s at
 * 1.8 g, 20 s at 0 g, 5 s at 1.8 g, 2 s blends. */
void mgi_six_env_spec_init(mgi_six_env_spec *s);
mgi_status mgi_six_env_add_sine(mgi_six_env_spec *s, int dof, double amp, double freq_hz,
                                double phase_rad, mgi_error *err);
/* rms acceleration over [f_lo, f_hi] as n equal lines. */
mgi_status mgi_six_env_add_random(mgi_six_env_spec *s, int dof, double rms, double f_lo_hz,
                                  double f_hi_hz, size_t n, unsigned long seed, mgi_error *err);
mgi_status mgi_six_env_add_pulse(mgi_six_env_spec *s, int dof, double amp, double freq_hz,
                                 double t0_s, mgi_error *err);
/* TP-2984 Table I on translational DOF dof (0..2). */
mgi_status mgi_six_env_add_table1(mgi_six_env_spec *s, int dof, unsigned long seed,
                                  mgi_error *err);
/* A record source (mgi_env_record_from, m/s^2) on translational DOF dof
 * (0..2), replacing any record there. The spec only points at it: the
 * caller keeps it alive while the spec is run and frees it. */
mgi_status mgi_six_env_set_record(mgi_six_env_spec *s, int dof, const mgi_env_source *rec,
                                  mgi_error *err);
/* Highest line, pulse or record frequency (a record: half its rate), Hz. */
double mgi_six_env_max_freq_hz(const mgi_six_env_spec *s);

/* Gravity at t (world, m/s^2) and the weakest |g| over the profile, g. */
void mgi_six_gravity_at(const mgi_six_gravity *g, double t_s, double out_m_s2[3]);
double mgi_six_gravity_min_g(const mgi_six_gravity *g);
/* The direction gravity keeps over the whole profile (unit), or zero when
 * it ever becomes weaker than 0.1 g: a layout may lean on it only then. */
void mgi_six_gravity_support_dir(const mgi_six_gravity *g, double dir[3]);
double mgi_six_gravity_end_s(const mgi_six_gravity *g);

typedef struct {
    double c, s;       /* cos, sin of the phase at t */
    double ch, sh;     /* rotation by half a step */
    double cf, sf;     /* rotation by a step */
    double amp, vel_amp, pos_amp; /* A, A/w, A/w^2 */
    double freq_hz;
    int dof;
} mgi_six_phasor;

typedef struct {
    const mgi_six_env_spec *spec;
    double t, dt;
    size_t n;
    mgi_six_phasor ph[MGI_SIX_ENV_MAX_LINES]; /* grouped by DOF */
    /* Group g: the lines on DOF group_dof[g], ph[group_end[g-1] ..
     * group_end[g] - 1]; only DOF with lines have a group. */
    size_t n_groups, group_end[6];
    int group_dof[6];
} mgi_six_env;

void mgi_six_env_start(mgi_six_env *e, const mgi_six_env_spec *spec, double dt);
/* Base motion at t (stage 0), t + dt/2 (1) or t + dt (2). */
void mgi_six_env_eval(const mgi_six_env *e, int stage, mgi_six_base_motion *m);
void mgi_six_env_advance(mgi_six_env *e);
/* Base motion at any time t straight from the spec (sin and cos per
 * line): for drivers that evaluate the plant at arbitrary times. */
void mgi_six_env_eval_at(const mgi_six_env_spec *s, double t_s, mgi_six_base_motion *m);
/* Base velocities (linear, angular) at the current t of the lines below
 * f_max_hz only: the quasi-steady motion a payload shares at the start,
 * as opposed to the vibration it is isolated from. */
void mgi_six_env_slow_velocity(const mgi_six_env *e, double f_max_hz, double vel[3],
                               double angvel[3]);

#endif
