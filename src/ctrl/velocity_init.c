/* Velocity estimator: design of its two first-order sections. */
#include "mgiso/ctrl_velocity.h"

mgi_ctrl_status mgi_velocity_est_init(mgi_velocity_est *s, mgi_real leak_hz,
                                      mgi_real dcblock_hz, mgi_real fs_hz)
{
    mgi_biquad_coeffs leak, dc = { MGI_R(1.0), MGI_R(0.0), MGI_R(0.0), MGI_R(0.0), MGI_R(0.0) };
    mgi_ctrl_status st = mgi_biquad_leaky_integrator(leak_hz, fs_hz, &leak);
    if (st != MGI_CTRL_OK)
        return st;
    if (!mgi_ctrl_finite(dcblock_hz))
        return MGI_CTRL_NANINF;
    s->use_dcblock = dcblock_hz != MGI_R(0.0);
    if (s->use_dcblock && (st = mgi_biquad_highpass1(dcblock_hz, fs_hz, &dc)) != MGI_CTRL_OK)
        return st;
    mgi_biquad_init(&s->leak, &leak);
    mgi_biquad_init(&s->dcblock, &dc);
    s->fault = false;
    return MGI_CTRL_OK;
}
