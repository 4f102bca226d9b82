/*
 * state_convert.c — conversions between the SI structs of the API and the
 * plant's internal state (ft, ft/s, rad, percent).
 */
#include "sim/state_convert.h"

#include <math.h>

#include "model/units.h"

static const char *const KEYS[F16D_STATE_COUNT] = {
    "airspeed_mps", "alpha_rad",  "beta_rad",       "phi_rad",        "theta_rad",  "psi_rad",
    "p_rps",        "q_rps",      "r_rps",          "north_m",        "east_m",     "altitude_m",
    "power_pct",    "stab_left_rad", "stab_right_rad", "aileron_rad", "rudder_rad"};

const char *f16d_state_key(int i)
{
    return (i >= 0 && i < F16D_STATE_COUNT) ? KEYS[i] : "?";
}

/* members of f16d_state in internal order, with their SI->internal factor */
static double *member(f16d_state *s, int i)
{
    double *m[F16D_STATE_COUNT] = {&s->airspeed_mps, &s->alpha_rad, &s->beta_rad, &s->phi_rad,
                                   &s->theta_rad,    &s->psi_rad,   &s->p_rps,    &s->q_rps,
                                   &s->r_rps,        &s->north_m,   &s->east_m,   &s->altitude_m,
                                   &s->power_pct,    &s->stab_left_rad, &s->stab_right_rad,
                                   &s->aileron_rad,  &s->rudder_rad};
    return m[i];
}

/* lengths and speeds are in feet inside the plant */
static int is_length(int i)
{
    return i == X_VT || i == X_NORTH || i == X_EAST || i == X_ALT;
}

void f16d_state_to_internal(const f16d_state *s, double *x)
{
    f16d_state c = *s;
    for (int i = 0; i < X_COUNT; i++) {
        double v = *member(&c, i);
        x[i] = is_length(i) ? v / F16D_M_PER_FT : v;
    }
}

void f16d_state_from_internal(const double *x, f16d_state *s)
{
    for (int i = 0; i < X_COUNT; i++)
        *member(s, i) = is_length(i) ? x[i] * F16D_M_PER_FT : x[i];
}

void f16d_state_rate_from_internal(const double *xd, f16d_state *s)
{
    f16d_state_from_internal(xd, s);
}

void f16d_controls_to_internal(const f16d_controls *c, double *u)
{
    u[U_THROTTLE] = c->throttle;
    u[U_STAB_L] = c->stab_left_rad;
    u[U_STAB_R] = c->stab_right_rad;
    u[U_AIL] = c->aileron_rad;
    u[U_RUD] = c->rudder_rad;
}

void f16d_controls_from_internal(const double *u, f16d_controls *c)
{
    c->throttle = u[U_THROTTLE];
    c->stab_left_rad = u[U_STAB_L];
    c->stab_right_rad = u[U_STAB_R];
    c->aileron_rad = u[U_AIL];
    c->rudder_rad = u[U_RUD];
}

int f16d_state_internal_finite(const double *x, int *bad)
{
    for (int i = 0; i < X_COUNT; i++) {
        if (!isfinite(x[i])) {
            if (bad)
                *bad = i;
            return 0;
        }
    }
    return 1;
}
