/*
 * sim_fixtures.h — the sims the C-API tests start from: the built-in F-16
 * trimmed for level flight at 3000 m, 150 m/s, or given an untrimmed
 * level-flight state (a new sim has none: it refuses to step until it is
 * trimmed or given a state).
 */
#ifndef F16D_SIM_FIXTURES_H
#define F16D_SIM_FIXTURES_H

#include "f16damage.h"
#include "test_util.h"

static inline f16d_sim *trimmed_sim(void)
{
    f16d_sim *sim = NULL;
    assert_int_equal(f16d_sim_new(&sim, NULL), F16D_OK);
    f16d_trim_request rq = {.altitude_m = 3000.0, .airspeed_mps = 150.0};
    f16d_trim_result res;
    assert_int_equal(f16d_sim_trim(sim, &rq, &res), F16D_OK);
    return sim;
}

/* Untrimmed level flight, written out: 150 m/s at 3000 m, alpha = theta =
 * 0.05 rad, power 20 %, throttle 0.3, the rest zero (the state a new sim
 * used to start from silently). With `ground`, the flight may go on below
 * altitude 0 (the tests of the envelope's altitude floor dive through it). */
static inline f16d_sim *untrimmed_level_sim(int fly_below_ground)
{
    f16d_sim *sim = NULL;
    assert_int_equal(f16d_sim_new(&sim, NULL), F16D_OK);
    f16d_state s = {.airspeed_mps = 150.0,
                    .alpha_rad = 0.05,
                    .theta_rad = 0.05,
                    .altitude_m = 3000.0,
                    .power_pct = 20.0};
    assert_int_equal(f16d_sim_set_state(sim, &s), F16D_OK);
    f16d_controls c = {.throttle = 0.3};
    assert_int_equal(f16d_sim_set_controls(sim, &c), F16D_OK);
    if (fly_below_ground)
        assert_int_equal(f16d_sim_set_ground_policy(sim, F16D_GROUND_CONTINUE), F16D_OK);
    return sim;
}

#endif
