/*
 * test_lua_c_agree.c — the Lua and C paths agree: the same scenario (trim
 * at 3000 m / 150 m/s, WING_STRIKE_LEFT_TIP, 20 s) driven from C with
 * f16d_sim_step and scripted in Lua through the embedded engine gives
 * bit-identical trajectories (every state variable compared with ==), with
 * no callbacks and with a Lua on_step that returns the same commands a C
 * loop sets.
 */
#include <string.h>

#include "f16damage_lua.h"
#include "test_util.h"

#include <lauxlib.h>
#include <lua.h>

#define N_STEPS 2000
#define EVERY 10
#define N_ROWS (N_STEPS / EVERY + 1)

static double c_traj[N_ROWS][F16D_STATE_COUNT];

static void c_run(int with_controller)
{
    f16d_sim_config cfg;
    f16d_sim *sim;
    f16d_trim_request rq;
    f16d_trim_result res;
    f16d_sim_config_default(&cfg);
    assert_int_equal(f16d_sim_new(&sim, &cfg), F16D_OK);
    memset(&rq, 0, sizeof rq);
    rq.altitude_m = 3000.0;
    rq.airspeed_mps = 150.0;
    assert_int_equal(f16d_sim_trim(sim, &rq, &res), F16D_OK);
    assert_int_equal(f16d_damage_load_preset(f16d_sim_damage(sim), "WING_STRIKE_LEFT_TIP"),
                     F16D_OK);
    for (int k = 0; k <= N_STEPS; k++) {
        if (k % EVERY == 0) {
            f16d_state st;
            f16d_sim_get_state(sim, &st);
            memcpy(c_traj[k / EVERY], &st, sizeof st);
        }
        if (k == N_STEPS)
            break;
        if (with_controller) {
            f16d_state st;
            f16d_controls c;
            f16d_sim_get_state(sim, &st);
            f16d_sim_get_controls(sim, &c);
            c.aileron_rad = res.controls.aileron_rad + 0.6 * st.p_rps + 1.2 * st.phi_rad;
            assert_int_equal(f16d_sim_set_controls(sim, &c), F16D_OK);
        }
        assert_int_equal(f16d_sim_step(sim, 1), F16D_OK);
    }
    f16d_sim_free(sim);
}

static const char *lua_script =
    "local f16 = require 'f16damage'\n"
    "local sim = f16.sim {}\n"
    "local tr = sim:trim { altitude_m = 3000, airspeed_mps = 150 }\n"
    "sim:preset 'WING_STRIKE_LEFT_TIP'\n"
    "if WITH_CONTROLLER then\n"
    "  local a0 = tr.controls.aileron_rad\n"
    "  sim:on_step(function(s) return { aileron_rad = a0 + 0.6 * s.p_rps + 1.2 * s.phi_rad } end)\n"
    "end\n"
    "local names = {'airspeed_mps','alpha_rad','beta_rad','phi_rad','theta_rad','psi_rad',\n"
    "  'p_rps','q_rps','r_rps','north_m','east_m','altitude_m','power_pct',\n"
    "  'stab_left_rad','stab_right_rad','aileron_rad','rudder_rad'}\n"
    "local rows = {}\n"
    "for k = 0, 2000, 10 do\n"
    "  local st = sim.state\n"
    "  local r = {}\n"
    "  for i, n in ipairs(names) do r[i] = st[n] end\n"
    "  rows[#rows + 1] = r\n"
    "  if k < 2000 then sim:step(10) end\n"
    "end\n"
    "return rows\n";

/* Runs the script on the engine's own (sandboxed) state, protected, and
 * compares the returned rows with the C trajectory bit for bit. */
static void compare_direct(int with_controller)
{
    f16d_lua *eng;
    c_run(with_controller);
    assert_int_equal(f16d_lua_new(&eng, NULL), F16D_OK);
    lua_State *L = f16d_lua_state(eng);
    lua_pushboolean(L, with_controller);
    lua_setglobal(L, "WITH_CONTROLLER");
    assert_int_equal(luaL_loadstring(L, lua_script), LUA_OK);
    if (lua_pcall(L, 0, 1, 0) != LUA_OK)
        fail_msg("%s", lua_tostring(L, -1));
    assert_int_equal((int)lua_rawlen(L, -1), N_ROWS);
    for (int r = 0; r < N_ROWS; r++) {
        lua_rawgeti(L, -1, r + 1);
        for (int i = 0; i < F16D_STATE_COUNT; i++) {
            lua_rawgeti(L, -1, i + 1);
            double v = lua_tonumber(L, -1);
            lua_pop(L, 1);
            if (memcmp(&v, &c_traj[r][i], sizeof v) != 0)
                fail_msg("row %d (t = %g s) state %d: Lua %.17g vs C %.17g", r, r * EVERY * 0.01, i,
                         v, c_traj[r][i]);
        }
        lua_pop(L, 1);
    }
    f16d_lua_free(eng);
}

static void lua_and_c_should_agree_bit_for_bit_without_callbacks(void **state)
{
    (void)state;
    compare_direct(0);
}

static void lua_and_c_should_agree_bit_for_bit_with_a_lua_controller(void **state)
{
    (void)state;
    compare_direct(1);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(lua_and_c_should_agree_bit_for_bit_without_callbacks),
        cmocka_unit_test(lua_and_c_should_agree_bit_for_bit_with_a_lua_controller),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
