/* Attractive-magnet force law and its inversions, for the controller core.
 *
 * Same law and signs as the hosted model include/mgiso/magnet.h: every
 * magnet quantity is a positive magnitude, F = kappa i^2 / h^2 pulls the
 * armature toward the pole face and falls as the gap h opens.
 *
 * Axis convention (push-pull pair, TP-2984 B7 with two opposed magnets):
 * x is the payload's displacement relative to the base along +axis. The
 * POSITIVE magnet sits on the +x side and pulls toward +x; x closes its gap
 * (h+ = h0 - x). The NEGATIVE magnet sits on the -x side and pulls toward
 * -x; x opens its gap (h- = h0 + x, as in magnet.h). Net force along +x:
 *
 *   F = kappa [ (i_b + i_c)^2 / (h0 - x)^2 - (i_b - i_c)^2 / (h0 + x)^2 ]
 *
 * Linearized about x = 0, i_c = 0 (the paper's B8 applied to each magnet):
 *   F ~= k_i i_c + k_neg x,   k_i = 4 kappa i_b / h0^2,
 *                             k_neg = 4 kappa i_b^2 / h0^3
 * (twice the single-magnet constants of magnet.h; k_neg > 0 is the
 * destabilizing negative stiffness, the paper's k_theta = -k_neg). */
#ifndef MGISO_CTRL_MAGNET_H
#define MGISO_CTRL_MAGNET_H

#include "mgiso/ctrl_types.h"

/* F = kappa i^2 / h^2 (magnitude). */
mgi_real mgi_ctrl_magnet_force_n(mgi_real kappa, mgi_real current_a, mgi_real gap_m);
/* Exact inversion i = h sqrt(F / kappa); 0 for F <= 0. */
mgi_real mgi_ctrl_magnet_current_a(mgi_real kappa, mgi_real force_n, mgi_real gap_m);

typedef struct {
    mgi_real kappa_n_m2_per_a2; /* of each magnet */
    mgi_real bias_current_a;    /* i_b > 0 */
    mgi_real gap0_m;            /* h0: each magnet's gap at x = 0 */
} mgi_ctrl_pair;

/* Net force along +x of the pair with coil currents i_pos, i_neg at x. */
mgi_real mgi_ctrl_pair_force_n(const mgi_ctrl_pair *p, mgi_real i_pos_a, mgi_real i_neg_a,
                               mgi_real x_m);
/* k_i = 4 kappa i_b / h0^2 (N/A) and k_neg = 4 kappa i_b^2 / h0^3 (N/m). */
mgi_real mgi_ctrl_pair_current_gain(const mgi_ctrl_pair *p);
mgi_real mgi_ctrl_pair_neg_stiffness(const mgi_ctrl_pair *p);

/* Exact inversion at gaps h+ = h0 - x, h- = h0 + x (both > 0): coil
 * currents i_pos = i_b + i_c, i_neg = i_b - i_c solving the pair law for
 * force_n. Beyond |i_c| = i_b (one coil would reverse, and a reversed
 * attractive coil still pulls) the weak coil is switched off and the other
 * carries h sqrt(|F| / kappa), which is continuous at the switch. */
void mgi_ctrl_pair_currents(const mgi_ctrl_pair *p, mgi_real force_n, mgi_real x_m,
                            mgi_real *i_pos_a, mgi_real *i_neg_a);

#endif
