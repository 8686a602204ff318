/* Force command to coil currents, with current and slew limits.
 *
 * Kinds (signs as in ctrl_magnet.h; x = relative displacement along +axis,
 * force positive along +axis):
 *  - LORENTZ: one bipolar coil, i = F / gain_n_per_a, |i| <= current_max_a.
 *  - MAGNET_PAIR: push-pull pair biased at i_b, coil 0 = positive magnet
 *    (gap h0 - x, pulls +x), coil 1 = negative magnet (gap h0 + x, pulls -x).
 *  - MAGNET_SINGLE: one magnet on the +x side pulling +x (e.g. up, against
 *    gravity along -x), gap h0 - x. The law's force is ADDED to bias_force_n
 *    (the static load, e.g. m g) and the total can only pull: below 0 it
 *    is clipped (CURRENT_SAT).
 * Modes for magnets:
 *  - EXACT: i = h sqrt(F / kappa) at the gaps from the measured x (pair:
 *    mgi_ctrl_pair_currents); the magnet's force then equals the command,
 *    and its negative stiffness is cancelled by the inversion itself.
 *  - LINEAR: the paper's linearization about (i_b, h0): pair i_c = F / k_i,
 *    single i = i_b + (F_total - F_b) / k_i with F_b = kappa i_b^2/h0^2 and
 *    k_i = 2 kappa i_b / h0^2. The negative stiffness stays in the loop
 *    (the law's K must exceed it); x is used only for the force estimate.
 * Limits per coil: magnets 0 <= i <= current_max_a (unipolar amplifier),
 * Lorentz |i| <= current_max_a; then |di| <= slew_a_per_s / fs per step
 * (slew_a_per_s = 0: no slew limit). Gaps below min_gap_m are taken as
 * min_gap_m for the inversion (GAP_CLAMP). */
#ifndef MGISO_CTRL_ACTUATOR_H
#define MGISO_CTRL_ACTUATOR_H

#include "mgiso/ctrl_fault.h"
#include "mgiso/ctrl_magnet.h"

typedef enum {
    MGI_ACT_LORENTZ = 0,
    MGI_ACT_MAGNET_PAIR = 1,
    MGI_ACT_MAGNET_SINGLE = 2
} mgi_act_kind;

typedef enum {
    MGI_ACT_EXACT = 0,
    MGI_ACT_LINEAR = 1
} mgi_act_mode;

#define MGI_ACT_MAX_COILS 2

typedef struct {
    mgi_act_kind kind;
    mgi_act_mode mode;         /* magnets only */
    mgi_real fs_hz;            /* sample rate (for the slew limit) */
    mgi_real gain_n_per_a;     /* Lorentz: force per ampere (> 0) */
    mgi_real kappa_n_m2_per_a2; /* magnets: F = kappa i^2 / h^2 (> 0) */
    mgi_real bias_current_a;   /* pair: i_b (> 0); single, LINEAR mode: i_b */
    mgi_real gap0_m;           /* magnets: nominal gap h0 at x = 0 (> 0) */
    mgi_real min_gap_m;        /* magnets: smallest gap used to invert (> 0, < h0) */
    mgi_real bias_force_n;     /* single: static force added to the command (>= 0) */
    mgi_real current_max_a;    /* per coil (> 0) */
    mgi_real slew_a_per_s;     /* per coil (>= 0, 0 = unlimited) */
} mgi_actuator_params;

typedef struct {
    mgi_actuator_params p;
    mgi_ctrl_pair pair;        /* magnets: kappa, i_b, h0 */
    mgi_real k_i_n_per_a;      /* linearized current gain at (i_b, h0) */
    mgi_real f_bias_n;         /* single, LINEAR: kappa i_b^2 / h0^2 */
    mgi_real max_step_a;       /* slew limit per step (INFINITY if none) */
    mgi_real current_a[MGI_ACT_MAX_COILS]; /* last output (slew reference) */
    mgi_real inv_gain;         /* Lorentz: 1 / gain_n_per_a (added after first
                                * publication) */
} mgi_actuator;

typedef struct {
    mgi_real current_a[MGI_ACT_MAX_COILS]; /* commands; unused coils 0 */
    unsigned n_coils;          /* 1 (Lorentz, single) or 2 (pair) */
    mgi_real force_n;          /* force the limited currents give at the measured x */
    int sat_dir;               /* +1 force short of a higher command, -1 of a lower, 0 */
    uint32_t flags;            /* MGI_FAULT_CURRENT_SAT | SLEW | GAP_CLAMP */
} mgi_actuator_out;

/* Validates p; on failure *culprit (if not NULL) names the parameter and
 * its accepted range (a string literal), else it is NULL. Added after the
 * first API publication; init calls it. */
mgi_ctrl_status mgi_actuator_check(const mgi_actuator_params *p, const char **culprit);
mgi_ctrl_status mgi_actuator_init(mgi_actuator *a, const mgi_actuator_params *p);
/* Currents back to rest: 0 (Lorentz), i_b on both coils (pair), the
 * current holding bias_force_n at h0 (single). */
void mgi_actuator_reset(mgi_actuator *a);
/* force_n along +x and the measured x (both finite: the caller's sensor
 * guards ensure it; a non-finite argument gives rest currents). */
void mgi_actuator_step(mgi_actuator *a, mgi_real force_n, mgi_real x_m, mgi_actuator_out *out);

#endif
