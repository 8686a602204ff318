/* Hard stops at +-stroke as a stiff, damped contact (Kelvin-Voigt, one-
 * sided): with penetration d = |x| - stroke > 0 the stop pushes back with
 * k d + c d' (never pulls: clipped at 0). A contact event is an entry
 * into contact; events are counted on the plant's steps.
 * Bound: a payload of mass m reaching the stop at speed v while a force
 * F pushes it on penetrates at most v sqrt(m/k) + 2 F / k (energy, with the
 * damping only taking energy out); see docs/theory-sim.md. */
#ifndef MGISO_PLANT_STOP_H
#define MGISO_PLANT_STOP_H

#include <stdbool.h>
#include <stdint.h>

#include "mgiso/status.h"

typedef struct {
    double stroke_m;          /* > 0, INFINITY = no stops */
    double stiffness_n_per_m; /* > 0 */
    double damping_n_s_per_m; /* >= 0 */
} mgi_stop;

typedef struct {
    bool in_contact;
    uint64_t events;
    double max_penetration_m;
} mgi_stop_state;

void mgi_stop_default(mgi_stop *s);
mgi_status mgi_stop_validate(const mgi_stop *s, mgi_error *err);
/* Contact force along +axis at displacement x, velocity xd (inline: the
 * plant's derivative calls it four times a step). */
static inline double mgi_stop_force_n(const mgi_stop *s, double x_m, double xd_m_s)
{
    const double d = (x_m < 0.0 ? -x_m : x_m) - s->stroke_m;
    if (!(d > 0.0))
        return 0.0;
    const double dir = x_m > 0.0 ? 1.0 : -1.0;
    const double push = s->stiffness_n_per_m * d + s->damping_n_s_per_m * dir * xd_m_s;
    return push > 0.0 ? -dir * push : 0.0;
}
/* Update events and penetration after a plant step. */
static inline void mgi_stop_observe(const mgi_stop *s, mgi_stop_state *st, double x_m)
{
    const double d = (x_m < 0.0 ? -x_m : x_m) - s->stroke_m;
    const bool in = d > 0.0;
    if (in && !st->in_contact)
        st->events++;
    st->in_contact = in;
    if (in && d > st->max_penetration_m)
        st->max_penetration_m = d;
}

#endif
