/* 6-DOF controller step: estimation, the eq (19) law per DOF or per axis,
 * allocation to attractive magnets and the exact current inversion. */
#include "mgiso/ctrl_six.h"

#include <math.h>

static mgi_real r_sqrt(mgi_real x)
{
#if defined(MGI_CTRL_FLOAT) && MGI_CTRL_FLOAT
    return sqrtf(x);
#else
    return sqrt(x);
#endif
}

static mgi_real r_max(mgi_real a, mgi_real b)
{
    return a > b ? a : b;
}

static mgi_real r_min(mgi_real a, mgi_real b)
{
    return a < b ? a : b;
}

/* isfinite inline: the shared mgi_ctrl_finite is a call per sample. */
static inline bool finite_sample(mgi_real x)
{
    return isfinite(x);
}

/* Reject non-finite samples: hold the last good value, raise the flag. */
static uint32_t accept(mgi_ctrl_six *s, const mgi_real *gap, const mgi_real *acc,
                       const mgi_real *pacc)
{
    uint32_t flags = 0;
    for (size_t c = 0; pacc && c < s->p.n_ch; c++) {
        if (finite_sample(pacc[c]))
            s->pacc_good[c] = pacc[c];
        else
            flags |= MGI_CTRL_SIX_FAULT_INPUT;
    }
    for (size_t c = 0; c < s->p.n_ch; c++) {
        if (finite_sample(gap[c]))
            s->y_good[c] = gap[c];
        else
            flags |= MGI_CTRL_SIX_FAULT_INPUT;
        if (finite_sample(acc[c]))
            s->acc_good[c] = acc[c];
        else
            flags |= MGI_CTRL_SIX_FAULT_INPUT;
    }
    if (flags)
        s->fault_count++;
    return flags;
}

/* One axis (a DOF or a sensor axis) of eq (19): q its coordinate, f the
 * measured specific force along it, g_known the known gravity along it.
 * Returns the commanded acceleration including gravity support. */
static mgi_real axis_law(mgi_ctrl_six *s, size_t i, mgi_real q, mgi_real f, mgi_real g_known,
                         uint32_t *flags)
{
    const mgi_ctrl_six_params *p = &s->p;
    bool est = p->gravity_estimate_hz > 0;
    if (!s->primed) { /* start in the steady state of the first sample */
        s->q_prev[i] = q;
        s->g_est[i] = est ? -f : g_known;
        s->f_prev[i] = f;
        s->a_prev[i] = f + s->g_est[i];
    }
    if (est)
        s->g_est[i] = s->g_a * s->g_est[i] - s->g_b * (f + s->f_prev[i]);
    mgi_real g = s->g_est[i], a = f + g;
    s->qd[i] = s->d_a * s->qd[i] + s->d_b * (q - s->q_prev[i]);
    if (p->base_feedforward) {
        /* The base velocity goes through the same low-pass as the
         * derivative of q = x - u, so that kd (dq/dt + du/dt) = kd dx/dt
         * cancels exactly at every frequency (eq 19). */
        s->vb_prev[i] = s->vb[i];
        s->vb[i] = s->v_a * s->vb[i] + s->v_b * (a + s->a_prev[i]);
        s->vb_lp[i] = s->d_a * s->vb_lp[i] + s->lp_b * (s->vb[i] + s->vb_prev[i]);
    }
    mgi_real lim = p->integral_limit_m_s;
    s->integ[i] += s->ki[i] * s->half_t * (q + s->q_prev[i]);
    if (s->integ[i] > lim || s->integ[i] < -lim) {
        s->integ[i] = s->integ[i] > 0 ? lim : -lim;
        *flags |= MGI_CTRL_SIX_INT_CLAMP;
    }
    s->q_prev[i] = q;
    s->a_prev[i] = a;
    s->f_prev[i] = f;
    return -(s->kp[i] * q + s->kd[i] * (s->qd[i] + s->vb_lp[i]) + s->integ[i]) - g;
}

/* Null-space preload of opposed pairs, clip of lone magnets. */
static void preload(const mgi_ctrl_six *s, mgi_real *f, uint32_t *flags)
{
    mgi_real bias = s->p.bias_force_n, floor_n = MGI_R(0.05) * bias;
    for (size_t j = 0; j < s->p.n_mag; j++) {
        int k = s->pair[j];
        if (k < 0) {
            if (f[j] < 0) {
                f[j] = 0;
                *flags |= MGI_CTRL_SIX_FORCE_CLIP;
            }
        } else if ((size_t)k > j) {
            mgi_real add = r_max(bias, floor_n - r_min(f[j], f[k]));
            f[j] += add;
            f[k] += add;
        }
    }
}

/* i = h sqrt(F / kappa), limited. */
static void invert(const mgi_ctrl_six *s, mgi_ctrl_six_out *out)
{
    const mgi_ctrl_six_params *p = &s->p;
    for (size_t j = 0; j < p->n_mag; j++) {
        mgi_real h = r_max(out->gap_est_m[j], MGI_R(0.05) * p->mag_gap_m[j]);
        out->gap_est_m[j] = h;
        mgi_real i = h * r_sqrt(r_max(out->force_n[j], 0) / p->mag_kappa[j]);
        if (i > p->mag_imax_a[j]) {
            i = p->mag_imax_a[j];
            out->flags |= MGI_CTRL_SIX_CURRENT_SAT;
        }
        out->current_a[j] = i;
    }
}

/* Payload DOF acceleration from the payload accelerometers (specific
 * force plus the gravity the axis law uses), times beta. */
static mgi_real payload_feedback(const mgi_ctrl_six *s, int k, bool have)
{
    mgi_real beta = s->p.accel_fb_beta[k];
    if (!have || beta == 0)
        return 0;
    mgi_real fp = 0;
    for (size_t c = 0; c < s->p.n_ch; c++)
        fp += s->cpinv[k][c] * s->pacc_good[c];
    return beta * (fp + s->g_est[k]);
}

static void step_coupled(mgi_ctrl_six *s, bool have_pa, mgi_ctrl_six_out *out)
{
    const mgi_ctrl_six_params *p = &s->p;
    /* q = C+ y, f = C+ a, channel by channel with the twelve sums in
     * registers (each sum still runs over the channels in order). */
    mgi_real q[6] = { 0, 0, 0, 0, 0, 0 }, f[6] = { 0, 0, 0, 0, 0, 0 }, acc[6];
    for (size_t c = 0; c < p->n_ch; c++) {
        mgi_real y = s->y_good[c], a = s->acc_good[c];
#pragma GCC unroll 6
        for (int k = 0; k < 6; k++) {
            q[k] += s->cpinv[k][c] * y;
            f[k] += s->cpinv[k][c] * a;
        }
    }
    for (int k = 0; k < 6; k++) {
        mgi_real g = k < 3 ? p->gravity_m_s2[k] : 0;
        acc[k] = axis_law(s, (size_t)k, q[k], f[k], g, &out->flags);
        acc[k] -= payload_feedback(s, k, have_pa);
        out->pose_est[k] = q[k];
    }
    /* The 6-long loops are unrolled and the wrench kept in a local: -O2
     * does neither, and out may alias s for all it knows. */
    mgi_real wr[6];
    for (int i = 0; i < 6; i++) {
        mgi_real w = 0;
#pragma GCC unroll 6
        for (int k = 0; k < 6; k++)
            w += s->mass6[i][k] * acc[k];
        wr[i] = w;
        out->wrench[i] = w;
    }
    /* Gaps for the inversion at the middle of the hold interval: the
     * current is held for a period while the gap moves, and the magnets'
     * negative stiffness would turn that lag into negative damping. */
    mgi_real qm[6];
    for (int k = 0; k < 6; k++)
        qm[k] = q[k] + s->half_t * s->qd[k];
    for (size_t j = 0; j < p->n_mag; j++) {
        mgi_real fj = 0, dh = 0;
#pragma GCC unroll 6
        for (int k = 0; k < 6; k++) {
            fj += s->bpinv[j][k] * wr[k];
            dh += s->bcol[j][k] * qm[k];
        }
        out->force_n[j] = fj;
        out->gap_est_m[j] = p->mag_gap_m[j] - dh;
    }
}

static void step_independent(mgi_ctrl_six *s, bool have_pa, mgi_ctrl_six_out *out)
{
    const mgi_ctrl_six_params *p = &s->p;
    mgi_real fa[MGI_CTRL_SIX_MAX_CH], beta = have_pa ? p->accel_fb_beta[0] : 0;
    for (size_t c = 0; c < p->n_ch; c++) {
        const mgi_real *d = p->ch_dir[c];
        mgi_real g = d[0] * p->gravity_m_s2[0] + d[1] * p->gravity_m_s2[1] +
                     d[2] * p->gravity_m_s2[2];
        mgi_real a = axis_law(s, c, s->y_good[c], s->acc_good[c], g, &out->flags);
        a -= beta * (s->pacc_good[c] + s->g_est[c]);
        fa[c] = s->axis_mass[c] * a;
    }
    for (int k = 0; k < 6; k++)
        out->pose_est[k] = out->wrench[k] = 0;
    for (size_t j = 0; j < p->n_mag; j++) {
        size_t c = (size_t)s->axis_of_mag[j];
        mgi_real share = s->pair[j] >= 0 ? MGI_R(0.5) : 1;
        out->force_n[j] = s->axis_sign[j] * share * fa[c];
        mgi_real ym = s->y_good[c] + s->half_t * s->qd[c]; /* mid-interval, as coupled */
        out->gap_est_m[j] = p->mag_gap_m[j] - s->axis_sign[j] * ym;
    }
}

void mgi_ctrl_six_step(mgi_ctrl_six *s, const mgi_real *gap_m, const mgi_real *accel_m_s2,
                       mgi_ctrl_six_out *out)
{
    mgi_ctrl_six_step_pa(s, gap_m, accel_m_s2, NULL, out);
}

void mgi_ctrl_six_step_pa(mgi_ctrl_six *s, const mgi_real *gap_m, const mgi_real *accel_m_s2,
                          const mgi_real *payload_accel_m_s2, mgi_ctrl_six_out *out)
{
    out->flags = accept(s, gap_m, accel_m_s2, payload_accel_m_s2);
    bool have_pa = payload_accel_m_s2 != NULL;
    if (s->p.mode == MGI_CTRL_SIX_COUPLED)
        step_coupled(s, have_pa, out);
    else
        step_independent(s, have_pa, out);
    s->primed = true;
    preload(s, out->force_n, &out->flags);
    invert(s, out);
}
