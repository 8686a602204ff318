/* Finite-sample test shared by every input check of the core. */
#include "mgiso/ctrl_types.h"

#include <math.h>

bool mgi_ctrl_finite(mgi_real x)
{
    return isfinite(x);
}
