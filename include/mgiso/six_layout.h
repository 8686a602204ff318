/* Geometry of the 6-DOF isolator of TP-2984 (figure 9): a hexagonal
 * platform (the isolated payload) on attractive electromagnets grouped in
 * triaxial actuator sites.
 *
 * Frames: the payload body frame has its origin at the payload's centre of
 * gravity; at the nominal pose it coincides with the base frame. Every
 * position here is in that frame, metres. A magnet's pole face is fixed to
 * the base; its armature is a point on the payload. The magnet pulls the
 * armature toward the pole face along the unit vector dir (attractive only):
 * the gap is h = h0 - dir . (armature displacement).
 *
 * Each site also carries a triaxial relative gap sensor and a triaxial base
 * accelerometer along its three axes (vertical, tangential, radial), and
 * hard stops at +/- stroke/2 along the same axes.
 */
#ifndef MGISO_SIX_LAYOUT_H
#define MGISO_SIX_LAYOUT_H

#include <stdbool.h>
#include <stddef.h>

#include "mgiso/status.h"

#define MGI_SIX_MAX_SITES 6
#define MGI_SIX_MAX_MAGNETS 18
#define MGI_SIX_MAX_CHANNELS (3 * MGI_SIX_MAX_SITES)

/* Paper's magnet (TP-2984): about 444.822 N (100 lb) at 4 A and 0.318 cm. */
#define MGI_SIX_RATED_FORCE_N 444.822
#define MGI_SIX_RATED_CURRENT_A 4.0
#define MGI_SIX_RATED_GAP_M 0.003175
/* Paper: at least 0.762 cm (0.3 in) displacement at the actuator sites. */
#define MGI_SIX_MIN_STROKE_M 0.00762

typedef struct {
    double pos_m[3]; /* armature point on the payload, from the CG */
    double dir[3];   /* unit pull direction on the payload */
    double gap_m;    /* nominal gap h0 */
    double kappa_n_m2_per_a2;
    double current_limit_a;
    int site; /* index of the site it belongs to, -1 if none */
} mgi_six_magnet;

typedef struct {
    double pos_m[3];     /* sensor and stop point, from the CG */
    double axis[3][3];   /* rows: the three sensing / stop axes (unit) */
} mgi_six_site;

typedef struct {
    char name[32];
    double mass_kg;
    double inertia_kg_m2[3][3]; /* about the CG, body frame */
    size_t n_sites, n_magnets;
    mgi_six_site site[MGI_SIX_MAX_SITES];
    mgi_six_magnet mag[MGI_SIX_MAX_MAGNETS];
    double stroke_m; /* total travel per site axis; stops at +/- stroke/2 */
    double stop_stiffness_n_m;
    double stop_damping_n_s_m;
} mgi_six_layout;

/* Parameters of the named layouts. */
typedef struct {
    double mass_kg;
    double inertia_kg_m2[3]; /* principal, about the CG */
    double site_radius_m;    /* sites 120 deg apart at this radius */
    double cg_height_m;      /* CG above the plane of the actuators */
    double gap_m;            /* nominal gap of every magnet */
    double current_limit_a;
    double stroke_m;
    double stop_stiffness_n_m, stop_damping_n_s_m;
} mgi_six_geometry;

/* The documented prototype values (docs/design-sixdof.md): 20 kg regular
 * hexagonal plate of 0.30 m circumradius, sites at 0.25 m, CG 0.05 m above
 * the actuator plane, 5 mm gaps, 6 A limit, 0.762 cm stroke. */
void mgi_six_geometry_default(mgi_six_geometry *g);

typedef enum { MGI_SIX_PROTOTYPE_9, MGI_SIX_PUSH_PULL_12, MGI_SIX_CUSTOM } mgi_six_layout_kind;

const char *mgi_six_layout_name(mgi_six_layout_kind k);

/* Sites and magnets of a named layout (not MGI_SIX_CUSTOM). */
mgi_status mgi_six_layout_make(mgi_six_layout_kind k, const mgi_six_geometry *g,
                               mgi_six_layout *out, mgi_error *err);

/* Wrench of a unit pull of magnet j about the CG: [dir; pos x dir]. */
void mgi_six_magnet_wrench(const mgi_six_magnet *m, double w[6]);

/* Checks ranges (unit directions, gaps, stroke < 2 gap, limits) and that
 * the magnets, together with gravity along gravity_dir (a unit vector, or
 * NULL / zero vector for none), can produce a wrench in every one of the
 * twelve directions +/-Fx .. +/-Mz: the positive span of the pull wrenches
 * plus gravity is all of R^6. The message names a missing direction. */
mgi_status mgi_six_layout_check(const mgi_six_layout *l, const double gravity_dir[3],
                                mgi_error *err);

/* Small-angle sensor matrix: channel 3 s + a of site s reads
 * axis_a . (t + theta x pos_s), i.e. row [axis; pos x axis]. */
void mgi_six_sensor_row(const mgi_six_site *s, int a, double row[6]);

/* Non-negative least squares (Lawson-Hanson) for small problems: min
 * |A x - b| with x >= 0; A is m x n row-major, m <= 6, n <= 24. Returns the
 * residual norm. */
double mgi_six_nnls(const double *a, size_t m, size_t n, const double *b, double *x);

extern const char *const mgi_six_dof_names[6];    /* x y z rx ry rz */
extern const char *const mgi_six_wrench_names[6]; /* Fx Fy Fz Mx My Mz */

#endif
