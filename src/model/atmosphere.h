/*
 * atmosphere.h — the book's air-data computer (subroutine ADC): Mach number
 * and dynamic pressure from true airspeed and altitude, in the model's
 * English units (ft/s, ft, lbf/ft^2).
 */
#ifndef F16D_ATMOSPHERE_H
#define F16D_ATMOSPHERE_H

typedef struct f16d_air_data {
    double mach;
    double qbar_psf; /* dynamic pressure, lbf/ft^2 */
    double rho_slugft3;
} f16d_air_data;

void f16di_atmosphere(double vt_fps, double alt_ft, f16d_air_data *out);

#endif
