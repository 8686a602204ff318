/* The 1-DOF controller step: guard the samples, run the law, map to coils. */
#include "mgiso/ctrl_axis.h"

void mgi_axis_ctrl_reset(mgi_axis_ctrl *s)
{
    mgi_sensor_reset(&s->gap);
    mgi_sensor_reset(&s->base);
    mgi_sensor_reset(&s->payload);
    mgi_axis_law_reset(&s->law);
    mgi_actuator_reset(&s->act);
    s->sat_dir = 0;
    s->faults_sticky = 0;
    s->steps = 0;
}

/* Guarded sample of a used channel, its sensor flags mapped to fault bits. */
static mgi_real guard(mgi_sensor *g, bool used, mgi_real raw, uint32_t nan_bit,
                      uint32_t range_bit, uint32_t stuck_bit, uint32_t *faults)
{
    if (!used)
        return MGI_R(0.0);
    mgi_real x = mgi_sensor_step(g, raw);
    if (g->flags & MGI_SENSOR_NANINF)
        *faults |= nan_bit;
    if (g->flags & MGI_SENSOR_RANGE)
        *faults |= range_bit;
    if (g->flags & MGI_SENSOR_STUCK)
        *faults |= stuck_bit;
    return x;
}

void mgi_axis_ctrl_step(mgi_axis_ctrl *s, const mgi_axis_ctrl_in *in, mgi_axis_ctrl_out *out)
{
    uint32_t faults = 0;
    mgi_real gap = guard(&s->gap, s->uses & MGI_AXIS_USES_GAP, in->gap_m, MGI_FAULT_GAP_NANINF,
                         MGI_FAULT_GAP_RANGE, MGI_FAULT_GAP_STUCK, &faults);
    mgi_axis_law_in li;
    li.rel_m = (s->uses & MGI_AXIS_USES_GAP) ? s->p.gap_sign * (gap - s->p.gap_nominal_m)
                                             : MGI_R(0.0);
    /* Accelerometer range faults share the NaN bit: both mean "rejected". */
    li.base_accel_mps2 = guard(&s->base, s->uses & MGI_AXIS_USES_BASE, in->base_accel_mps2,
                               MGI_FAULT_BASE_NANINF, MGI_FAULT_BASE_NANINF,
                               MGI_FAULT_BASE_STUCK, &faults);
    li.payload_accel_mps2 =
        guard(&s->payload, s->uses & MGI_AXIS_USES_PAYLOAD, in->payload_accel_mps2,
              MGI_FAULT_PAYLOAD_NANINF, MGI_FAULT_PAYLOAD_NANINF, MGI_FAULT_PAYLOAD_STUCK,
              &faults);
    li.sat_dir = s->sat_dir;
    mgi_axis_law_out lo;
    mgi_axis_law_step(&s->law, &li, &lo);
    mgi_actuator_out ao;
    mgi_actuator_step(&s->act, lo.force_n, li.rel_m, &ao);
    s->sat_dir = ao.sat_dir;
    for (unsigned k = 0; k < MGI_ACT_MAX_COILS; k++)
        out->current_a[k] = ao.current_a[k];
    out->n_coils = ao.n_coils;
    out->force_cmd_n = lo.force_n;
    out->force_n = ao.force_n;
    out->rel_m = li.rel_m;
    out->base_vel_mps = lo.base_vel_mps;
    out->faults = faults | lo.flags | ao.flags;
    s->faults_sticky |= out->faults;
    s->steps++;
}
