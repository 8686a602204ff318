/* Line plots with PLplot's cairo driver (pngcairo / svgcairo). */
#include "mgiso/plot.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <plplot.h>

/* A palette that stays readable on white and in grey print. */
static const int palette[][3] = {
    { 0, 0, 0 },      /* 0 background is set separately; index 0 unused */
    { 0, 0, 0 },      /* 1 axes and text */
    { 0, 90, 181 },   /* 2 blue */
    { 220, 50, 32 },  /* 3 red */
    { 0, 140, 70 },   /* 4 green */
    { 230, 140, 0 },  /* 5 orange */
    { 120, 50, 160 }, /* 6 purple */
    { 0, 160, 170 },  /* 7 teal */
    { 160, 100, 40 }, /* 8 brown */
    { 200, 60, 140 }, /* 9 magenta */
    { 110, 110, 110 } /* 10 grey */
};
#define N_PALETTE ((int)(sizeof palette / sizeof palette[0]))

static int series_colour(size_t i)
{
    return 2 + (int)(i % (size_t)(N_PALETTE - 2));
}

static const char *device_for(const char *path)
{
    size_t n = strlen(path);
    if (n >= 4 && !strcmp(path + n - 4, ".svg"))
        return "svgcairo";
    if (n >= 4 && !strcmp(path + n - 4, ".png"))
        return "pngcairo";
    return NULL;
}

static double axis_value(double v, bool log_axis)
{
    if (!isfinite(v))
        return NAN;
    if (!log_axis)
        return v;
    return v > 0.0 ? log10(v) : NAN;
}

/* Data limits over every series, in axis units. */
static void data_limits(const mgi_plot_series *s, size_t ns, bool logx, bool logy, double *x0,
                        double *x1, double *y0, double *y1)
{
    *x0 = *y0 = INFINITY;
    *x1 = *y1 = -INFINITY;
    for (size_t k = 0; k < ns; k++)
        for (size_t i = 0; i < s[k].n; i++) {
            double x = axis_value(s[k].x[i], logx), y = axis_value(s[k].y[i], logy);
            if (isnan(x) || isnan(y))
                continue;
            *x0 = fmin(*x0, x);
            *x1 = fmax(*x1, x);
            *y0 = fmin(*y0, y);
            *y1 = fmax(*y1, y);
        }
    if (!(*x1 > *x0)) {
        *x0 = isfinite(*x0) ? *x0 - 1.0 : 0.0;
        *x1 = *x0 + 2.0;
    }
    if (!(*y1 > *y0)) {
        *y0 = isfinite(*y0) ? *y0 - 1.0 : 0.0;
        *y1 = *y0 + 2.0;
    }
    /* A margin so that a curve on the extreme is not drawn on the frame. */
    const double pad = 0.05 * (*y1 - *y0);
    *y0 -= pad;
    *y1 += pad;
}

/* Draw one series as runs of valid points (gaps where a value is invalid). */
static void draw_series(const mgi_plot_series *s, bool logx, bool logy, double *bx, double *by)
{
    PLINT n = 0;
    for (size_t i = 0; i <= s->n; i++) {
        double x = i < s->n ? axis_value(s->x[i], logx) : NAN;
        double y = i < s->n ? axis_value(s->y[i], logy) : NAN;
        if (!isnan(x) && !isnan(y)) {
            if (s->style == 3 && n > 0) { /* step: hold the previous level */
                bx[n] = x;
                by[n] = by[n - 1];
                n++;
            }
            bx[n] = x;
            by[n] = y;
            n++;
            continue;
        }
        if (n > 0) {
            if (s->style == 2)
                plpoin(n, bx, by, 17);
            else
                plline(n, bx, by);
        }
        n = 0;
    }
}

mgi_status mgi_plot_lines(const char *path, const mgi_plot_axes *ax, const mgi_plot_series *s,
                          size_t ns, mgi_error *err)
{
    const char *dev = device_for(path);
    if (!dev)
        return mgi_error_set(err, MGI_EINVAL, "plot '%s': use a .png or .svg file", path);
    size_t nmax = 0;
    for (size_t k = 0; k < ns; k++)
        nmax = s[k].n > nmax ? s[k].n : nmax;
    double *bx = malloc((2 * nmax + 2) * sizeof *bx), *by = malloc((2 * nmax + 2) * sizeof *by);
    if (!bx || !by) {
        free(bx);
        free(by);
        return mgi_error_set(err, MGI_ENOMEM, "out of memory plotting %zu points", nmax);
    }
    double x0, x1, y0, y1;
    data_limits(s, ns, ax->logx, ax->logy, &x0, &x1, &y0, &y1);
    if (ax->xmax > ax->xmin) {
        x0 = axis_value(ax->xmin, ax->logx);
        x1 = axis_value(ax->xmax, ax->logx);
    }
    if (ax->ymax > ax->ymin) {
        y0 = axis_value(ax->ymin, ax->logy);
        y1 = axis_value(ax->ymax, ax->logy);
    }
    const int w = ax->width_px > 0 ? ax->width_px : 1000, h = ax->height_px > 0 ? ax->height_px : 700;

    plsdev(dev);
    plsfnam(path);
    plspage(0.0, 0.0, w, h, 0, 0);
    plscolbg(255, 255, 255);
    plscmap0n(N_PALETTE);
    for (int i = 1; i < N_PALETTE; i++)
        plscol0(i, palette[i][0], palette[i][1], palette[i][2]);
    plinit();
    plfont(2);
    plschr(0.0, 0.9);
    plcol0(1);
    plenv(x0, x1, y0, y1, 0, (ax->logx ? 10 : 0) + (ax->logy ? 20 : 0));
    plcol0(10);
    pllsty(2);
    plwidth(0.5);
    plbox(ax->logx ? "ghlg" : "g", 0.0, 0, ax->logy ? "ghlg" : "g", 0.0, 0);
    pllsty(1);
    plcol0(1);
    pllab(ax->xlabel ? ax->xlabel : "", ax->ylabel ? ax->ylabel : "", ax->title ? ax->title : "");

    for (size_t k = 0; k < ns; k++) {
        plcol0(series_colour(k));
        plwidth(2.0);
        pllsty(s[k].style == 1 ? 2 : 1);
        draw_series(&s[k], ax->logx, ax->logy, bx, by);
    }
    pllsty(1);
    plwidth(1.0);

    /* Legend of the labelled series. */
    PLINT nl = 0;
    PLINT opt[64], col[64], lsty[64], scol[64], snum[64];
    PLFLT lw[64], sscale[64];
    const char *text[64], *sym[64];
    for (size_t k = 0; k < ns && nl < 64; k++) {
        if (!s[k].label)
            continue;
        opt[nl] = s[k].style == 2 ? PL_LEGEND_SYMBOL : PL_LEGEND_LINE;
        col[nl] = scol[nl] = series_colour(k);
        lsty[nl] = s[k].style == 1 ? 2 : 1;
        lw[nl] = 2.0;
        sscale[nl] = 1.0;
        snum[nl] = 1;
        sym[nl] = "#(728)";
        text[nl] = s[k].label;
        nl++;
    }
    if (nl > 0) {
        PLFLT lwid, lhei;
        pllegend(&lwid, &lhei, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX,
                 PL_POSITION_TOP | PL_POSITION_RIGHT | PL_POSITION_INSIDE, 0.02, 0.02, 0.08, 0, 1,
                 1, 0, 0, nl, opt, 0.8, 0.8, 1.6, 0.0, col, text, NULL, NULL, NULL, NULL, col,
                 lsty, lw, scol, sscale, snum, sym);
    }
    plend();
    free(bx);
    free(by);
    return MGI_OK;
}
