/* Physical constants. SI inside mgiso; g appears only at the edges. */
#ifndef MGISO_UNITS_H
#define MGISO_UNITS_H

#define MGI_PI 3.14159265358979323846
#define MGI_TWO_PI (2.0 * MGI_PI)
/* Standard gravity (CGPM 1901), used to convert g <-> m/s^2 at the edges.
 * The paper rounds it to 9.81. */
#define MGI_G0_M_S2 9.80665
/* Permeability of free space, H/m (TP-2984 appendix A). */
#define MGI_MU0_H_M (4.0e-7 * MGI_PI)

#endif
