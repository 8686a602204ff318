/* Biquad section: wiring of the caller-owned instance. */
#include "mgiso/ctrl_biquad.h"

void mgi_biquad_init(mgi_biquad *f, const mgi_biquad_coeffs *c)
{
    f->c = *c;
    mgi_biquad_reset(f);
}
