/*
 * state_convert.c — conversions between the SI structs of the API and the
 * plant's internal state (ft, ft/s, rad, percent).
 */
#include "sim/state_convert.h"

#include <math.h>

#include "model/units.h"

static const char *const KEYS[F16D_STATE_COUNT] = {
    "airspeed_mps", "alpha_rad",     "beta_rad",       "phi_rad",     "theta_rad", "psi_rad",
    "p_rps",        "q_rps",         "r_rps",          "north_m",     "east_m",    "altitude_m",
    "power_pct",    "stab_left_rad", "stab_right_rad", "aileron_rad", "rudder_rad"};

const char *f16di_state_key(int i)
{
    return (i >= 0 && i < F16D_STATE_COUNT) ? KEYS[i] : "?";
}

/* lengths and speeds are in feet inside the plant; the rest is shared */
void f16di_state_to_internal(const f16d_state *s, double *x)
{
    const double m = F16D_M_PER_FT; /* divide, as the API always has */
    x[X_VT] = s->airspeed_mps / m;
    x[X_ALPHA] = s->alpha_rad;
    x[X_BETA] = s->beta_rad;
    x[X_PHI] = s->phi_rad;
    x[X_THETA] = s->theta_rad;
    x[X_PSI] = s->psi_rad;
    x[X_P] = s->p_rps;
    x[X_Q] = s->q_rps;
    x[X_R] = s->r_rps;
    x[X_NORTH] = s->north_m / m;
    x[X_EAST] = s->east_m / m;
    x[X_ALT] = s->altitude_m / m;
    x[X_POW] = s->power_pct;
    x[X_STAB_L] = s->stab_left_rad;
    x[X_STAB_R] = s->stab_right_rad;
    x[X_AIL] = s->aileron_rad;
    x[X_RUD] = s->rudder_rad;
}

void f16di_state_from_internal(const double *x, f16d_state *s)
{
    const double m = F16D_M_PER_FT;
    s->airspeed_mps = x[X_VT] * m;
    s->alpha_rad = x[X_ALPHA];
    s->beta_rad = x[X_BETA];
    s->phi_rad = x[X_PHI];
    s->theta_rad = x[X_THETA];
    s->psi_rad = x[X_PSI];
    s->p_rps = x[X_P];
    s->q_rps = x[X_Q];
    s->r_rps = x[X_R];
    s->north_m = x[X_NORTH] * m;
    s->east_m = x[X_EAST] * m;
    s->altitude_m = x[X_ALT] * m;
    s->power_pct = x[X_POW];
    s->stab_left_rad = x[X_STAB_L];
    s->stab_right_rad = x[X_STAB_R];
    s->aileron_rad = x[X_AIL];
    s->rudder_rad = x[X_RUD];
}

void f16di_state_to_array(const f16d_state *s, double v[F16D_STATE_COUNT])
{
    const double m[F16D_STATE_COUNT] = {
        s->airspeed_mps, s->alpha_rad,  s->beta_rad,  s->phi_rad,       s->theta_rad,
        s->psi_rad,      s->p_rps,      s->q_rps,     s->r_rps,         s->north_m,
        s->east_m,       s->altitude_m, s->power_pct, s->stab_left_rad, s->stab_right_rad,
        s->aileron_rad,  s->rudder_rad};
    for (int i = 0; i < F16D_STATE_COUNT; i++)
        v[i] = m[i];
}

void f16di_state_rate_from_internal(const double *xd, f16d_state *s)
{
    f16di_state_from_internal(xd, s);
}

void f16di_controls_to_internal(const f16d_controls *c, double *u)
{
    u[U_THROTTLE] = c->throttle;
    u[U_STAB_L] = c->stab_left_rad;
    u[U_STAB_R] = c->stab_right_rad;
    u[U_AIL] = c->aileron_rad;
    u[U_RUD] = c->rudder_rad;
}

void f16di_controls_from_internal(const double *u, f16d_controls *c)
{
    c->throttle = u[U_THROTTLE];
    c->stab_left_rad = u[U_STAB_L];
    c->stab_right_rad = u[U_STAB_R];
    c->aileron_rad = u[U_AIL];
    c->rudder_rad = u[U_RUD];
}

int f16di_state_internal_finite(const double *x, int *bad)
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
