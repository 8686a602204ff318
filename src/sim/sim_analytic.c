/* The continuous model of a 1-DOF setup as one rational transfer function
 * (see sim_analytic.h for the equation). Each term is a numerator times a
 * set of the loop's first- and second-order denominators; multiplying the
 * equation by the product Q of all of them leaves polynomials only. */
#include "mgiso/sim_analytic.h"

#include <math.h>
#include <string.h>

#include "mgiso/units.h"

enum { D_DERIV, D_INTEG, D_LEAK, D_DCBLOCK, D_GAP, D_BACC, D_PACC, D_AMP, D_COUNT };

typedef struct {
    mgi_poly den[D_COUNT];
    unsigned present; /* mask of denominators in the loop */
} loop_dens;

typedef struct {
    mgi_poly n;
    unsigned mask; /* denominators this term already carries */
} term;

static mgi_poly poly2(double c0, double c1)
{
    const double c[2] = { c0, c1 };
    return mgi_poly_make(2, c);
}

static mgi_poly poly3(double c0, double c1, double c2)
{
    const double c[3] = { c0, c1, c2 };
    return mgi_poly_make(3, c);
}

static term make(mgi_poly n, unsigned mask)
{
    term t = { n, mask };
    return t;
}

static mgi_status mul(const term *a, const term *b, term *out)
{
    out->mask = a->mask | b->mask;
    return mgi_poly_mul(&a->n, &b->n, &out->n);
}

/* term * Q: the numerator times the denominators it does not carry. */
static mgi_status times_q(const loop_dens *L, const term *t, mgi_poly *out)
{
    *out = t->n;
    for (int k = 0; k < D_COUNT; k++) {
        if (!(L->present & (1u << k)) || (t->mask & (1u << k)))
            continue;
        mgi_status st = mgi_poly_mul(out, &L->den[k], out);
        if (st)
            return st;
    }
    return MGI_OK;
}

static mgi_status acc_q(const loop_dens *L, const term *t, mgi_poly *sum)
{
    mgi_poly p;
    mgi_status st = times_q(L, t, &p);
    return st ? st : mgi_poly_add(sum, &p, sum);
}

static double w_of(double hz)
{
    return MGI_TWO_PI * hz;
}

/* Accelerometer (1 + e) w0^2 / (s^2 + 2 zeta w0 s + w0^2), or 1 + e. */
static term accel_term(const mgi_accelerometer *a, loop_dens *L, int slot)
{
    const double k = 1.0 + a->scale_error;
    if (a->f0_hz <= 0.0) {
        const double c = k;
        return make(mgi_poly_make(1, &c), 0);
    }
    const double w0 = w_of(a->f0_hz), c = k * w0 * w0;
    L->den[slot] = poly3(w0 * w0, 2.0 * a->zeta * w0, 1.0);
    L->present |= 1u << slot;
    return make(mgi_poly_make(1, &c), 1u << slot);
}

typedef struct {
    term one, s2, amp, cg, leak, eb, ep;
    double m, p0, p1, kneg, wd;
} pieces;

/* Negative stiffness left in the loop by the linearized magnet mode. */
static double linear_kneg(const mgi_axis_setup *s)
{
    const mgi_actuator_params *a = &s->ctrl.act;
    if (a->kind == MGI_ACT_LORENTZ || a->mode != MGI_ACT_LINEAR)
        return 0.0;
    const double k = (double)a->kappa_n_m2_per_a2, ib = (double)a->bias_current_a;
    const double h = (double)a->gap0_m;
    return (a->kind == MGI_ACT_MAGNET_PAIR ? 4.0 : 2.0) * k * ib * ib / (h * h * h);
}

static void build(const mgi_axis_setup *s, loop_dens *L, pieces *P)
{
    const mgi_axis_law_params *law = &s->ctrl.law;
    const mgi_axis_gains *g = &law->gains;
    const mgi_plant_axis_params *pl = &s->plant;
    const double fs = s->sim.rate_hz, one = 1.0;
    memset(L, 0, sizeof *L);
    P->one = make(mgi_poly_make(1, &one), 0);
    P->s2 = make(poly3(0.0, 0.0, 1.0), 0);
    /* C(s) = K + c wd s/(s + wd) + Ki/s */
    const double wd = w_of(law->deriv_hz > 0 ? (double)law->deriv_hz : fs / 10.0);
    const double K = (double)g->k_n_per_m, c = (double)g->c_ns_per_m, ki = (double)g->ki_n_per_ms;
    L->den[D_DERIV] = poly2(wd, 1.0);
    P->wd = wd;
    L->den[D_INTEG] = poly2(0.0, 1.0);
    L->present |= (c != 0.0 ? 1u << D_DERIV : 0u) | (ki != 0.0 ? 1u << D_INTEG : 0u);
    /* Over the common denominator (s + wd) s of the two filtered terms. */
    mgi_poly cn = poly3(0.0, K * wd, K), dn = poly3(0.0, 0.0, c * wd), in = poly2(ki * wd, ki);
    if (c != 0.0 && ki != 0.0) {
        mgi_poly_add(&cn, &dn, &cn);
        mgi_poly_add(&cn, &in, &cn);
        P->cg = make(cn, (1u << D_DERIV) | (1u << D_INTEG));
    } else if (c != 0.0) {
        const mgi_poly cd = poly3(K * wd, K + c * wd, 0.0);
        P->cg = make(cd, 1u << D_DERIV);
    } else if (ki != 0.0) {
        P->cg = make(poly2(ki, K), 1u << D_INTEG);
    } else {
        P->cg = make(mgi_poly_make(1, &K), 0);
    }
    if (pl->gap.tau_s > 0.0) {
        L->den[D_GAP] = poly2(1.0, pl->gap.tau_s);
        L->present |= 1u << D_GAP;
        P->cg.mask |= 1u << D_GAP;
    }
    /* L(s) = 1/(s + wl), or s/((s + wl)(s + wdc)) */
    L->den[D_LEAK] = poly2(w_of((double)law->leak_hz), 1.0);
    P->leak = make(mgi_poly_make(1, &one), 1u << D_LEAK);
    if (law->dcblock_hz > 0) {
        L->den[D_DCBLOCK] = poly2(w_of((double)law->dcblock_hz), 1.0);
        P->leak = make(poly2(0.0, 1.0), (1u << D_LEAK) | (1u << D_DCBLOCK));
    }
    P->eb = accel_term(&pl->base_acc, L, D_BACC);
    P->ep = accel_term(&pl->payload_acc, L, D_PACC);
    P->amp = P->one;
    if (pl->act.bandwidth_hz > 0.0) {
        const double wa = w_of(pl->act.bandwidth_hz);
        L->den[D_AMP] = poly2(wa, 1.0);
        L->present |= 1u << D_AMP;
        P->amp = make(mgi_poly_make(1, &wa), 1u << D_AMP);
    }
    P->m = pl->mass_kg;
    P->kneg = linear_kneg(s);
    P->p0 = pl->spring_n_per_m + pl->umbilical_n_per_m - P->kneg;
    P->p1 = pl->damping_n_s_per_m + pl->umbilical_n_s_per_m;
}

/* The velocity terms use the leak: mark it present only if they exist. */
static void leak_presence(const mgi_axis_setup *s, loop_dens *L)
{
    const mgi_axis_gains *g = &s->ctrl.law.gains;
    const bool ff = g->ff_gain != 0 && g->c_ns_per_m != 0, pv = g->gv_ns_per_m != 0;
    if (ff || pv) {
        L->present |= 1u << D_LEAK;
        if (s->ctrl.law.dcblock_hz > 0)
            L->present |= 1u << D_DCBLOCK;
    }
    if (!ff)
        L->present &= ~(1u << D_BACC);
    if (!pv && g->ga_ns2_per_m == 0)
        L->present &= ~(1u << D_PACC);
}

mgi_status mgi_axis_analytic_tf(const mgi_axis_setup *s, mgi_axis_input in, mgi_tf *out,
                                mgi_error *err)
{
    loop_dens L;
    pieces P;
    build(s, &L, &P);
    leak_presence(s, &L);
    const mgi_axis_gains *g = &s->ctrl.law.gains;
    const double zero = 0.0;
    term t, u, v;
    mgi_poly den = mgi_poly_make(1, &zero), num = mgi_poly_make(1, &zero);
    mgi_status st = MGI_OK;
    /* Den: m s^2 + P + A (C G + (G_v L + G_a) s^2 E_p) */
    const term ms2 = make(poly3(P.p0, P.p1, P.m), 0);
    st = st ? st : acc_q(&L, &ms2, &den);
    st = st ? st : mul(&P.amp, &P.cg, &t);
    st = st ? st : acc_q(&L, &t, &den);
    const double gv = (double)g->gv_ns_per_m, ga = (double)g->ga_ns2_per_m;
    if (gv != 0.0 || ga != 0.0) {
        /* (G_v L + G_a) s^2 = (G_v Ln + G_a Ld) s^2 / Ld, Ld the leak's denominators */
        mgi_poly ld = L.den[D_LEAK];
        if (P.leak.mask & (1u << D_DCBLOCK))
            mgi_poly_mul(&ld, &L.den[D_DCBLOCK], &ld);
        mgi_poly a = mgi_poly_scale(&P.leak.n, gv), b = mgi_poly_scale(&ld, ga), c2 = P.s2.n;
        mgi_poly_add(&a, &b, &a);
        st = st ? st : mgi_poly_mul(&a, &c2, &a);
        u = make(a, P.leak.mask);
        st = st ? st : mul(&u, &P.ep, &v);
        st = st ? st : mul(&P.amp, &v, &t);
        st = st ? st : acc_q(&L, &t, &den);
    }
    if (in == MGI_AXIS_INPUT_FORCE) {
        st = st ? st : times_q(&L, &P.one, &num);
    } else {
        /* N_u: P + A (C G - c ff E_b L s^2) */
        const term pp = make(poly2(P.p0, P.p1), 0);
        st = st ? st : acc_q(&L, &pp, &num);
        st = st ? st : mul(&P.amp, &P.cg, &t);
        st = st ? st : acc_q(&L, &t, &num);
        const double cff = (double)g->c_ns_per_m * (double)g->ff_gain;
        if (cff != 0.0) {
            /* v_b goes through the derivative's low-pass wd/(s + wd) too */
            mgi_poly a = mgi_poly_scale(&P.leak.n, -cff * P.wd);
            st = st ? st : mgi_poly_mul(&a, &P.s2.n, &a);
            u = make(a, P.leak.mask | (1u << D_DERIV));
            st = st ? st : mul(&u, &P.eb, &v);
            st = st ? st : mul(&P.amp, &v, &t);
            st = st ? st : acc_q(&L, &t, &num);
        }
    }
    if (st)
        return mgi_error_set(err, MGI_EINVAL, "analytic model: more than degree %d (too many "
                             "filters in the loop at once)", MGI_TF_MAX_DEG);
    *out = mgi_tf_make(&num, &den);
    return MGI_OK;
}
