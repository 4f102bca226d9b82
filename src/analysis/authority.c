/*
 * authority.c — the control power a trimmed aircraft has left, per axis and
 * direction (f16d_authority in the public header).
 *
 * For each axis the surface that commands it (aileron: roll; both stab
 * halves together: pitch; rudder: yaw) is commanded to each of its stops;
 * the command goes through the damage's failure mapping (a jammed or lost
 * surface cannot follow), and the change of the body moment about the CG
 * from the trim is evaluated with the plant (f16d_sim_derivatives, outputs)
 * at the trim state. It is divided by the moment the healthy aircraft's
 * same surface produces going from 0 to the same stop, at the same state:
 * 1.0 means the damaged aircraft still has all of a healthy aircraft's
 * control power in that direction, 0 none, a negative value that even the
 * full deflection cannot return the moment to the trim's. The direction of
 * a stop is the sign of the healthy moment it produces (e.g. a positive
 * aileron rolls left in the book's convention).
 */
#include <math.h>
#include <string.h>

#include "analysis/analysis_internal.h"

/* Moment (N m, body axis `axis`) of `sim` at `state`, the surfaces at pos. */
static f16d_status moment(f16d_sim *sim, const f16d_state *state, double throttle,
                          const double pos[F16D_U_COUNT], int axis, double *out)
{
    const f16d_controls c = {throttle, pos[0], pos[1], pos[2], pos[3]};
    f16d_state xd;
    f16d_outputs o;
    f16d_status st = f16d_sim_derivatives(sim, state, &c, 1, &xd, &o);
    if (st == F16D_OK)
        *out = o.moment_body_Nm[axis];
    return st;
}

f16d_status f16di_analysis_authority(f16d_sim *sim, f16d_sim *healthy, const f16d_trim_result *trim,
                                     f16d_authority *out)
{
    /* axis 0 roll (aileron), 1 pitch (both stab halves), 2 yaw (rudder) */
    static const int first[3] = {F16D_U_AILERON, F16D_U_STAB_LEFT, F16D_U_RUDDER};
    static const int count[3] = {1, 2, 1};
    const f16d_state *s = &trim->state;
    const double thr = trim->controls.throttle;
    const double eff[F16D_U_COUNT] = {s->stab_left_rad, s->stab_right_rad, s->aileron_rad,
                                      s->rudder_rad};
    const double cmd[F16D_U_COUNT] = {trim->controls.stab_left_rad, trim->controls.stab_right_rad,
                                      trim->controls.aileron_rad, trim->controls.rudder_rad};
    double pos_dir[3][2] = {{(double)NAN, (double)NAN},
                            {(double)NAN, (double)NAN},
                            {(double)NAN, (double)NAN}}; /* [axis][+, -] direction */
    f16d_status st;
    for (int axis = 0; axis < 3; axis++) {
        double m_trim, m_healthy0;
        if ((st = moment(sim, s, thr, eff, axis, &m_trim)) != F16D_OK)
            return st;
        double zero[F16D_U_COUNT];
        memcpy(zero, eff, sizeof zero);
        for (int k = 0; k < count[axis]; k++)
            zero[first[axis] + k] = 0.0;
        if ((st = moment(healthy, s, thr, zero, axis, &m_healthy0)) != F16D_OK)
            return st;
        for (int end = 0; end < 2; end++) {
            const double sign = end == 0 ? 1.0 : -1.0;
            double c[F16D_U_COUNT], e[F16D_U_COUNT], h[F16D_U_COUNT];
            memcpy(c, cmd, sizeof c);
            memcpy(h, eff, sizeof h);
            for (int k = 0; k < count[axis]; k++) {
                const int i = first[axis] + k;
                c[i] = h[i] = sign * f16di_analysis_surface_limit(i);
            }
            st = f16d_damage_map_controls(f16d_sim_damage(sim), f16d_sim_time(sim), c, F16D_U_COUNT,
                                          e);
            if (st != F16D_OK)
                return st;
            double m_dmg, m_h;
            if ((st = moment(sim, s, thr, e, axis, &m_dmg)) != F16D_OK ||
                (st = moment(healthy, s, thr, h, axis, &m_h)) != F16D_OK)
                return st;
            const double dh = m_h - m_healthy0;
            const double frac = dh != 0.0 ? (m_dmg - m_trim) / dh : 0.0;
            pos_dir[axis][dh >= 0.0 ? 0 : 1] = frac;
        }
    }
    out->roll_right = pos_dir[0][0];
    out->roll_left = pos_dir[0][1];
    out->pitch_up = pos_dir[1][0];
    out->pitch_down = pos_dir[1][1];
    out->yaw_right = pos_dir[2][0];
    out->yaw_left = pos_dir[2][1];
    return F16D_OK;
}
