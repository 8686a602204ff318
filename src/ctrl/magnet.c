/* Attractive-magnet force law, its exact inversion and the push-pull pair. */
#include "mgiso/ctrl_magnet.h"
#include "mgiso/ctrl_math.h"

mgi_real mgi_ctrl_magnet_force_n(mgi_real kappa, mgi_real i, mgi_real h)
{
    return kappa * i * i / (h * h);
}

mgi_real mgi_ctrl_magnet_current_a(mgi_real kappa, mgi_real f, mgi_real h)
{
    return f > MGI_R(0.0) ? h * mgi_sqrt(f / kappa) : MGI_R(0.0);
}

mgi_real mgi_ctrl_pair_force_n(const mgi_ctrl_pair *p, mgi_real i_pos, mgi_real i_neg,
                               mgi_real x)
{
    mgi_real k = p->kappa_n_m2_per_a2, h0 = p->gap0_m;
    return mgi_ctrl_magnet_force_n(k, i_pos, h0 - x) - mgi_ctrl_magnet_force_n(k, i_neg, h0 + x);
}

mgi_real mgi_ctrl_pair_current_gain(const mgi_ctrl_pair *p)
{
    mgi_real h0 = p->gap0_m;
    return MGI_R(4.0) * p->kappa_n_m2_per_a2 * p->bias_current_a / (h0 * h0);
}

mgi_real mgi_ctrl_pair_neg_stiffness(const mgi_ctrl_pair *p)
{
    mgi_real h0 = p->gap0_m, ib = p->bias_current_a;
    return MGI_R(4.0) * p->kappa_n_m2_per_a2 * ib * ib / (h0 * h0 * h0);
}

/* With a = 1/h+^2, b = 1/h-^2, f = F/kappa the pair law is
 *   g(i_c) = a (i_b + i_c)^2 - b (i_b - i_c)^2 = f,
 * increasing on [-i_b, i_b] from -4 b i_b^2 to 4 a i_b^2. Inside that range
 * the quadratic (a-b) i_c^2 + 2 i_b (a+b) i_c + (a-b) i_b^2 - f = 0 has its
 * vertex outside [-i_b, i_b], so the wanted root is the one nearer 0,
 * taken in the cancellation-free form -2C / (B + sqrt(B^2 - 4AC)). */
void mgi_ctrl_pair_currents(const mgi_ctrl_pair *p, mgi_real force_n, mgi_real x_m,
                            mgi_real *i_pos, mgi_real *i_neg)
{
    mgi_real hp = p->gap0_m - x_m, hn = p->gap0_m + x_m, ib = p->bias_current_a;
    mgi_real a = MGI_R(1.0) / (hp * hp), b = MGI_R(1.0) / (hn * hn);
    mgi_real f = force_n / p->kappa_n_m2_per_a2;
    if (f >= MGI_R(4.0) * a * ib * ib) {
        *i_pos = hp * mgi_sqrt(f);
        *i_neg = MGI_R(0.0);
        return;
    }
    if (f <= MGI_R(-4.0) * b * ib * ib) {
        *i_pos = MGI_R(0.0);
        *i_neg = hn * mgi_sqrt(-f);
        return;
    }
    mgi_real qa = a - b, qb = MGI_R(2.0) * ib * (a + b), qc = qa * ib * ib - f;
    /* disc = 16 i_b^2 a b + 4 (a - b) f >= 0 inside the range. */
    mgi_real disc = MGI_R(16.0) * ib * ib * a * b + MGI_R(4.0) * qa * f;
    mgi_real ic = MGI_R(-2.0) * qc / (qb + mgi_sqrt(disc > MGI_R(0.0) ? disc : MGI_R(0.0)));
    ic = mgi_clamp(ic, -ib, ib);
    *i_pos = ib + ic;
    *i_neg = ib - ic;
}
