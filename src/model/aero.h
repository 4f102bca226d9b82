/*
 * aero.h — the aerodynamic build-up of the plant: table coefficients at the
 * surface positions, the damping terms, and the cached damage deltas mapped
 * from the specification's names to body axes.
 */
#ifndef F16D_AERO_H
#define F16D_AERO_H

#include "model/plant.h"

typedef struct f16d_aero_coeffs {
    double CX, CY, CZ, Cl, Cm, Cn;       /* body-axis totals about the reference point */
    double dCy, dCx, dCz, dMx, dMy, dMz; /* the damage deltas in use (specification names) */
} f16d_aero_coeffs;

/* Coefficients at the internal state x (angles, rates, surface positions). */
void f16di_aero_build(const f16d_plant *p, const double *x, f16d_aero_coeffs *c);

#endif
