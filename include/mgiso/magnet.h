/* Attractive electromagnet: F = kappa i^2 / h^2 (TP-2984 eq. B4).
 *
 * Sign convention (used everywhere in mgiso): every quantity here is a
 * positive magnitude. The magnet pulls the armature toward its pole face;
 * F falls as the gap h grows. Its small-signal constants at (i, h) are
 *   current gain      k_i   = dF/di  = 2 kappa i / h^2      (> 0)
 *   negative stiffness k_neg = -dF/dh = 2 kappa i^2 / h^3   (> 0)
 * With x the displacement that OPENS the gap (h = h0 + x), the magnet's
 * force on the payload along +x is  -F0 + k_neg x - k_i i_c : a spring of
 * stiffness -k_neg (TP-2984's k_theta = -k_neg, eq. B12) that the control
 * current must overcome. See docs/paper-notes.md for the paper's signs.
 */
#ifndef MGISO_MAGNET_H
#define MGISO_MAGNET_H

#include "mgiso/status.h"

typedef struct {
    double kappa_n_m2_per_a2; /* F = kappa i^2 / h^2 */
} mgi_magnet;

/* From a rated point: force F at current i and gap h (all > 0). */
mgi_status mgi_magnet_from_rated(double force_n, double current_a, double gap_m,
                                 mgi_magnet *out, mgi_error *err);
/* From the pole-face area and ampere-turns: kappa = mu0 A N^2 (eq. B4). */
mgi_status mgi_magnet_from_geometry(double area_m2, double turns, mgi_magnet *out,
                                    mgi_error *err);

double mgi_magnet_force_n(const mgi_magnet *m, double current_a, double gap_m);
double mgi_magnet_current_gain_n_per_a(const mgi_magnet *m, double current_a, double gap_m);
double mgi_magnet_negative_stiffness_n_per_m(const mgi_magnet *m, double current_a,
                                             double gap_m);
/* Current that gives force_n at gap_m: i = h sqrt(F / kappa). */
double mgi_magnet_current_for_force_a(const mgi_magnet *m, double force_n, double gap_m);

#endif
