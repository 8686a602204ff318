#include "mgiso/plot.h"
mgi_status mgi_plot_lines(const char *path, const mgi_plot_axes *axes,
                          const mgi_plot_series *series, size_t n_series, mgi_error *err)
{
    (void)path; (void)axes; (void)series; (void)n_series;
    return mgi_error_set(err, MGI_EIO, "plotting not implemented yet");
}
