/* Plots with PLplot's cairo driver: FILE.png (pngcairo) or FILE.svg
 * (svgcairo), chosen by the extension. */
#ifndef MGISO_PLOT_H
#define MGISO_PLOT_H

#include <stdbool.h>
#include <stddef.h>

#include "mgiso/status.h"

typedef struct {
    const double *x;
    const double *y;
    size_t n;
    const char *label; /* legend text; NULL for none */
    int style;         /* 0 solid line, 1 dashed, 2 points, 3 step line */
} mgi_plot_series;

typedef enum {
    MGI_LEGEND_TOP_RIGHT = 0,
    MGI_LEGEND_TOP_LEFT,
    MGI_LEGEND_BOTTOM_LEFT,
    MGI_LEGEND_BOTTOM_RIGHT,
    MGI_LEGEND_OUTSIDE_RIGHT, /* beside the plot: never covers a curve */
    MGI_LEGEND_NONE
} mgi_plot_legend;

typedef struct {
    const char *title;
    const char *xlabel;
    const char *ylabel;
    bool logx, logy;
    /* Axis limits; when lo >= hi they are taken from the data. */
    double xmin, xmax, ymin, ymax;
    int width_px, height_px; /* 0 = 1000 x 700 */
    mgi_plot_legend legend;  /* where the legend goes; 0 = top right */
} mgi_plot_axes;

/* One panel of line series. Non-positive values on a log axis are
 * skipped. */
mgi_status mgi_plot_lines(const char *path, const mgi_plot_axes *axes,
                          const mgi_plot_series *series, size_t n_series, mgi_error *err);

#endif
