/* The payload as a 6-DOF rigid body on attractive magnets above a moving
 * base (see rigid6.h for frames and conventions). */
#include "mgiso/rigid6.h"

#include <math.h>
#include <string.h>

static void cross3(const double a[3], const double b[3], double o[3])
{
    o[0] = a[1] * b[2] - a[2] * b[1];
    o[1] = a[2] * b[0] - a[0] * b[2];
    o[2] = a[0] * b[1] - a[1] * b[0];
}

static double dot3(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static void matvec(const double m[3][3], const double v[3], double o[3])
{
    for (int i = 0; i < 3; i++)
        o[i] = m[i][0] * v[0] + m[i][1] * v[1] + m[i][2] * v[2];
}

static void mattvec(const double m[3][3], const double v[3], double o[3])
{
    for (int i = 0; i < 3; i++)
        o[i] = m[0][i] * v[0] + m[1][i] * v[1] + m[2][i] * v[2];
}

void mgi_quat_to_rot(const double q[4], double r[3][3])
{
    double w = q[0], x = q[1], y = q[2], z = q[3];
    r[0][0] = 1 - 2 * (y * y + z * z);
    r[0][1] = 2 * (x * y - w * z);
    r[0][2] = 2 * (x * z + w * y);
    r[1][0] = 2 * (x * y + w * z);
    r[1][1] = 1 - 2 * (x * x + z * z);
    r[1][2] = 2 * (y * z - w * x);
    r[2][0] = 2 * (x * z - w * y);
    r[2][1] = 2 * (y * z + w * x);
    r[2][2] = 1 - 2 * (x * x + y * y);
}

void mgi_rotvec_to_rot(const double v[3], double r[3][3])
{
    double th = sqrt(dot3(v, v));
    double q[4] = { 1.0, 0.5 * v[0], 0.5 * v[1], 0.5 * v[2] };
    if (th > 1e-12) { /* exact; the series branch avoids 0/0 */
        double s = sin(0.5 * th) / th;
        q[0] = cos(0.5 * th);
        q[1] = s * v[0], q[2] = s * v[1], q[3] = s * v[2];
    }
    mgi_quat_to_rot(q, r);
}

void mgi_rigid6_base_prepare(const mgi_six_base_motion *m, mgi_rigid6_base *b)
{
    memcpy(b->pos_m, m->pos_m, sizeof b->pos_m);
    memcpy(b->vel_m_s, m->vel_m_s, sizeof b->vel_m_s);
    memcpy(b->angvel_rad_s, m->angvel_rad_s, sizeof b->angvel_rad_s);
    mgi_rotvec_to_rot(m->rot_rad, b->rot);
}

static mgi_status invert_inertia(const double in[3][3], double out[3][3], mgi_error *err)
{
    double c[3][3];
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
            if (!isfinite(in[i][j]) || fabs(in[i][j] - in[j][i]) > 1e-12 * (1 + fabs(in[i][j])))
                return mgi_error_set(err, MGI_EINVAL, "inertia tensor must be finite and symmetric");
            int i1 = (i + 1) % 3, i2 = (i + 2) % 3, j1 = (j + 1) % 3, j2 = (j + 2) % 3;
            c[j][i] = in[i1][j1] * in[i2][j2] - in[i1][j2] * in[i2][j1];
        }
    double det = in[0][0] * c[0][0] + in[0][1] * c[1][0] + in[0][2] * c[2][0];
    double m1 = in[0][0] * in[1][1] - in[0][1] * in[1][0];
    if (!(in[0][0] > 0 && m1 > 0 && det > 0)) /* Sylvester: positive definite */
        return mgi_error_set(err, MGI_EINVAL, "inertia tensor must be positive definite");
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            out[i][j] = c[i][j] / det;
    return MGI_OK;
}

mgi_status mgi_rigid6_init(mgi_rigid6 *p, const mgi_six_layout *l, const double *umb_k,
                           const double *umb_c, mgi_error *err)
{
    memset(p, 0, sizeof *p);
    p->layout = l;
    mgi_status st = invert_inertia(l->inertia_kg_m2, p->inv_inertia, err);
    if (st)
        return st;
    for (int i = 0; i < 36; i++) {
        double k = umb_k ? umb_k[i] : 0.0, c = umb_c ? umb_c[i] : 0.0;
        if (!isfinite(k) || !isfinite(c))
            return mgi_error_set(err, MGI_EINVAL, "umbilical matrix entry %d is not finite", i);
        p->umb_k[i / 6][i % 6] = k;
        p->umb_c[i / 6][i % 6] = c;
        p->has_umbilical |= (k != 0.0 || c != 0.0);
    }
    p->min_gap_m = 1e-5;
    return MGI_OK;
}

void mgi_rigid6_state_nominal(const mgi_rigid6_base *b, mgi_rigid6_state *s)
{
    memcpy(s->r, b->pos_m, sizeof s->r);
    /* q from the base rotation matrix (Shepperd, trace branch suffices for
     * the small base angles met here; other branches for safety). */
    const double (*m)[3] = b->rot;
    double tr = m[0][0] + m[1][1] + m[2][2];
    if (tr > 0) {
        double w = 0.5 * sqrt(1.0 + tr);
        s->q[0] = w;
        s->q[1] = (m[2][1] - m[1][2]) / (4 * w);
        s->q[2] = (m[0][2] - m[2][0]) / (4 * w);
        s->q[3] = (m[1][0] - m[0][1]) / (4 * w);
    } else {
        s->q[0] = 1, s->q[1] = s->q[2] = s->q[3] = 0;
    }
    memcpy(s->v, b->vel_m_s, sizeof s->v);
    double wb[3];
    mattvec(m, b->angvel_rad_s, wb); /* world to body (same as base here) */
    memcpy(s->w, wb, sizeof s->w);
}

/* Everything a force needs about the current payload pose. */
typedef struct {
    double rot[3][3];
    double w_world[3];
} pose_cache;

static void apply(const double f[3], const double arm[3], double force[3], double torque[3])
{
    double t[3];
    cross3(arm, f, t);
    for (int k = 0; k < 3; k++)
        force[k] += f[k], torque[k] += t[k];
}

static void magnet_forces(const mgi_rigid6 *p, const mgi_rigid6_state *s,
                          const mgi_rigid6_base *b, const pose_cache *c, const double *cur,
                          double force[3], double torque[3])
{
    const mgi_six_layout *l = p->layout;
    for (size_t j = 0; j < l->n_magnets; j++) {
        const mgi_six_magnet *m = &l->mag[j];
        double arm[3], dir[3], pole0[3], pole[3];
        matvec(c->rot, m->pos_m, arm);
        matvec(b->rot, m->dir, dir);
        for (int k = 0; k < 3; k++)
            pole0[k] = m->pos_m[k] + m->gap_m * m->dir[k];
        matvec(b->rot, pole0, pole);
        double h = 0.0;
        for (int k = 0; k < 3; k++)
            h += dir[k] * (b->pos_m[k] + pole[k] - s->r[k] - arm[k]);
        h = fmax(h, p->min_gap_m);
        double fm = m->kappa_n_m2_per_a2 * cur[j] * cur[j] / (h * h), f[3];
        for (int k = 0; k < 3; k++)
            f[k] = fm * dir[k];
        apply(f, arm, force, torque);
    }
}

/* Penetration and its rate along one site axis; returns the push (>= 0). */
static double stop_push(const mgi_six_layout *l, double d, double dd)
{
    double lim = 0.5 * l->stroke_m, pen = fabs(d) - lim;
    if (pen <= 0.0)
        return 0.0;
    double sg = d > 0 ? 1.0 : -1.0;
    return fmax(0.0, l->stop_stiffness_n_m * pen + l->stop_damping_n_s_m * dd * sg);
}

static void stop_forces(const mgi_rigid6 *p, const mgi_rigid6_state *s, const mgi_rigid6_base *b,
                        const pose_cache *c, double force[3], double torque[3])
{
    const mgi_six_layout *l = p->layout;
    for (size_t si = 0; si < l->n_sites; si++) {
        const mgi_six_site *st = &l->site[si];
        double arm[3], barm[3], rel[3], vrel[3], t1[3], t2[3];
        matvec(c->rot, st->pos_m, arm);
        matvec(b->rot, st->pos_m, barm);
        cross3(c->w_world, arm, t1);
        cross3(b->angvel_rad_s, barm, t2);
        for (int k = 0; k < 3; k++) {
            rel[k] = s->r[k] + arm[k] - b->pos_m[k] - barm[k];
            vrel[k] = s->v[k] + t1[k] - b->vel_m_s[k] - t2[k];
        }
        for (int a = 0; a < 3; a++) {
            double e[3];
            matvec(b->rot, st->axis[a], e);
            double d = dot3(e, rel), push = stop_push(l, d, dot3(e, vrel));
            if (push == 0.0)
                continue;
            double sg = d > 0 ? -1.0 : 1.0, f[3] = { sg * push * e[0], sg * push * e[1],
                                                     sg * push * e[2] };
            apply(f, arm, force, torque);
        }
    }
}

/* Relative pose in base axes: [dr; dtheta] and its rate. */
static void relative_pose(const mgi_rigid6_state *s, const mgi_rigid6_base *b,
                          const pose_cache *c, double e[6], double de[6])
{
    double dr[3], dv[3], rel[3][3];
    for (int k = 0; k < 3; k++)
        dr[k] = s->r[k] - b->pos_m[k], dv[k] = s->v[k] - b->vel_m_s[k];
    mattvec(b->rot, dr, e);
    mattvec(b->rot, dv, de);
    for (int i = 0; i < 3; i++) /* rel = Rb^T R */
        for (int j = 0; j < 3; j++)
            rel[i][j] = b->rot[0][i] * c->rot[0][j] + b->rot[1][i] * c->rot[1][j] +
                        b->rot[2][i] * c->rot[2][j];
    e[3] = 0.5 * (rel[2][1] - rel[1][2]);
    e[4] = 0.5 * (rel[0][2] - rel[2][0]);
    e[5] = 0.5 * (rel[1][0] - rel[0][1]);
    double dw[3];
    for (int k = 0; k < 3; k++)
        dw[k] = c->w_world[k] - b->angvel_rad_s[k];
    mattvec(b->rot, dw, de + 3);
}

static void umbilical(const mgi_rigid6 *p, const mgi_rigid6_state *s, const mgi_rigid6_base *b,
                      const pose_cache *c, double force[3], double torque[3])
{
    double e[6], de[6], w[6];
    relative_pose(s, b, c, e, de);
    for (int i = 0; i < 6; i++) {
        w[i] = 0.0;
        for (int j = 0; j < 6; j++)
            w[i] -= p->umb_k[i][j] * e[j] + p->umb_c[i][j] * de[j];
    }
    double fw[3], tw[3];
    matvec(b->rot, w, fw);
    matvec(b->rot, w + 3, tw);
    for (int k = 0; k < 3; k++)
        force[k] += fw[k], torque[k] += tw[k];
}

void mgi_rigid6_deriv(const mgi_rigid6 *p, const mgi_rigid6_state *s, const mgi_rigid6_base *b,
                      const double *current_a, const double g[3], double *ds)
{
    const mgi_six_layout *l = p->layout;
    pose_cache c;
    mgi_quat_to_rot(s->q, c.rot);
    matvec(c.rot, s->w, c.w_world);
    double force[3] = { l->mass_kg * g[0], l->mass_kg * g[1], l->mass_kg * g[2] };
    double torque[3] = { 0, 0, 0 };
    magnet_forces(p, s, b, &c, current_a, force, torque);
    stop_forces(p, s, b, &c, force, torque);
    if (p->has_umbilical)
        umbilical(p, s, b, &c, force, torque);
    /* Euler's equations in the body frame. */
    double tb[3], iw[3], gyro[3];
    mattvec(c.rot, torque, tb);
    matvec(l->inertia_kg_m2, s->w, iw);
    cross3(s->w, iw, gyro);
    for (int k = 0; k < 3; k++)
        tb[k] -= gyro[k];
    const double *q = s->q, *w = s->w;
    memcpy(ds, s->v, 3 * sizeof(double));
    ds[3] = 0.5 * (-q[1] * w[0] - q[2] * w[1] - q[3] * w[2]);
    ds[4] = 0.5 * (q[0] * w[0] + q[2] * w[2] - q[3] * w[1]);
    ds[5] = 0.5 * (q[0] * w[1] + q[3] * w[0] - q[1] * w[2]);
    ds[6] = 0.5 * (q[0] * w[2] + q[1] * w[1] - q[2] * w[0]);
    for (int k = 0; k < 3; k++)
        ds[7 + k] = force[k] / l->mass_kg;
    matvec(p->inv_inertia, tb, ds + 10);
}

static void axpy(const mgi_rigid6_state *s, const double *k, double h, mgi_rigid6_state *o)
{
    const double *x = s->r; /* the struct is 13 contiguous doubles */
    double *y = o->r;
    for (int i = 0; i < 13; i++)
        y[i] = x[i] + h * k[i];
}

void mgi_rigid6_rk4(const mgi_rigid6 *p, mgi_rigid6_state *s, const mgi_rigid6_base *b0,
                    const mgi_rigid6_base *bh, const mgi_rigid6_base *b1,
                    const double *current_a, const double g[3], double dt)
{
    double k1[13], k2[13], k3[13], k4[13];
    mgi_rigid6_state t;
    mgi_rigid6_deriv(p, s, b0, current_a, g, k1);
    axpy(s, k1, 0.5 * dt, &t);
    mgi_rigid6_deriv(p, &t, bh, current_a, g, k2);
    axpy(s, k2, 0.5 * dt, &t);
    mgi_rigid6_deriv(p, &t, bh, current_a, g, k3);
    axpy(s, k3, dt, &t);
    mgi_rigid6_deriv(p, &t, b1, current_a, g, k4);
    double *y = s->r;
    for (int i = 0; i < 13; i++)
        y[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    double n = sqrt(s->q[0] * s->q[0] + s->q[1] * s->q[1] + s->q[2] * s->q[2] + s->q[3] * s->q[3]);
    for (int i = 0; i < 4; i++)
        s->q[i] /= n;
}

void mgi_rigid6_gaps(const mgi_rigid6 *p, const mgi_rigid6_state *s, const mgi_rigid6_base *b,
                     double *gap_m)
{
    const mgi_six_layout *l = p->layout;
    double rot[3][3];
    mgi_quat_to_rot(s->q, rot);
    for (size_t j = 0; j < l->n_magnets; j++) {
        const mgi_six_magnet *m = &l->mag[j];
        double arm[3], dir[3], pole0[3], pole[3];
        matvec(rot, m->pos_m, arm);
        matvec(b->rot, m->dir, dir);
        for (int k = 0; k < 3; k++)
            pole0[k] = m->pos_m[k] + m->gap_m * m->dir[k];
        matvec(b->rot, pole0, pole);
        double h = 0.0;
        for (int k = 0; k < 3; k++)
            h += dir[k] * (b->pos_m[k] + pole[k] - s->r[k] - arm[k]);
        gap_m[j] = h;
    }
}

void mgi_rigid6_site_disp(const mgi_rigid6 *p, const mgi_rigid6_state *s,
                          const mgi_rigid6_base *b, double *disp_m)
{
    const mgi_six_layout *l = p->layout;
    double rot[3][3];
    mgi_quat_to_rot(s->q, rot);
    for (size_t si = 0; si < l->n_sites; si++) {
        double arm[3], barm[3], rel[3];
        matvec(rot, l->site[si].pos_m, arm);
        matvec(b->rot, l->site[si].pos_m, barm);
        for (int k = 0; k < 3; k++)
            rel[k] = s->r[k] + arm[k] - b->pos_m[k] - barm[k];
        for (int a = 0; a < 3; a++) {
            double e[3];
            matvec(b->rot, l->site[si].axis[a], e);
            disp_m[3 * si + (size_t)a] = dot3(e, rel);
        }
    }
}

void mgi_rigid6_pose(const mgi_rigid6_state *s, double dof[6])
{
    memcpy(dof, s->r, 3 * sizeof(double));
    double vn = sqrt(s->q[1] * s->q[1] + s->q[2] * s->q[2] + s->q[3] * s->q[3]);
    double w = s->q[0] >= 0 ? s->q[0] : -s->q[0], sg = s->q[0] >= 0 ? 1.0 : -1.0;
    double ang = 2.0 * atan2(vn, w), k = vn > 1e-15 ? sg * ang / vn : 2.0 * sg;
    for (int i = 0; i < 3; i++)
        dof[3 + i] = k * s->q[1 + i];
}
