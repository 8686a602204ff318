/* Defaults of the `sim` group. */
#include "mgiso/sim_settings.h"

void mgi_sim_settings_default(mgi_sim_settings *s)
{
    s->rate_hz = 5000.0;
    s->substeps = 1;
    s->delay = false;
    s->duration_s = 10.0;
    s->settle_s = 0.0;
    s->seed = 1;
}
