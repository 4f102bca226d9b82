/*
 * test_engine_c.c — engine behaviour only a C caller can check:
 *   - an interrupt (f16d_lua_interrupt, what the CLI's SIGINT handler
 *     calls) stops a logged run with "interrupted at t = <sim time> s" and
 *     leaves the outputs as *.incomplete;
 *   - freeing the engine (or closing the bound object) detaches its Lua
 *     control logic and event callback from a host damage handle that
 *     lives on, so mapping controls afterwards calls no dangling pointer
 *     (the ASan build turns a use-after-free into a failure).
 * Runs in the Lua test work directory (writes int1.csv*).
 * Exit status: 0 pass, 1 fail.
 */
#include <lauxlib.h>
#include <lua.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "f16damage_lua.h"

static int failures;

#define CHECK(cond, what)                                                                          \
    do {                                                                                           \
        if (!(cond)) {                                                                             \
            fprintf(stderr, "FAIL %s:%d: %s\n", __FILE__, __LINE__, (what));                       \
            failures++;                                                                            \
        }                                                                                          \
    } while (0)

static f16d_lua *g_eng;

/* interrupt_now(): what a SIGINT handler does, called from the script. */
static int l_interrupt_now(lua_State *L)
{
    (void)L;
    f16d_lua_interrupt(g_eng);
    return 0;
}

static int install(lua_State *L)
{
    lua_pushcfunction(L, l_interrupt_now);
    lua_setglobal(L, "interrupt_now");
    return 0;
}

static void interrupt_reports_the_time(void)
{
    f16d_lua *eng;
    CHECK(f16d_lua_new(&eng, NULL) == F16D_OK, "engine");
    g_eng = eng;
    lua_State *L = f16d_lua_state(eng);
    lua_pushcfunction(L, install);
    CHECK(lua_pcall(L, 0, 0, 0) == LUA_OK, "install interrupt_now");
    unlink("int1.csv");
    unlink("int1.csv.incomplete");
    unlink("int1.json.incomplete");
    f16d_status st =
        f16d_lua_load_string(eng,
                             "local f16 = require 'f16damage'\n"
                             "local s = f16.sim{dt = 0.01}\n"
                             "s:trim{altitude_m = 3000, airspeed_mps = 150}\n"
                             "s:on_step(function(v) if v.t >= 1.234 then interrupt_now() end end)\n"
                             "s:run{until_s = 5, log = 'int1.csv'}\n",
                             "=interrupt_test");
    const char *msg = f16d_lua_errmsg(eng);
    CHECK(st == F16D_E_CALLBACK, "interrupted run fails with F16D_E_CALLBACK");
    CHECK(strstr(msg, "interrupted at t = 1.24 s") != NULL, msg);
    CHECK(access("int1.csv", F_OK) != 0, "no complete-looking CSV");
    CHECK(access("int1.csv.incomplete", F_OK) == 0, "int1.csv.incomplete kept");
    CHECK(access("int1.json.incomplete", F_OK) == 0, "int1.json.incomplete kept");
    /* the next call starts clean: no stale interrupt, no stale time */
    CHECK(f16d_lua_load_string(eng, "x = 1", "=after") == F16D_OK, "engine usable after");
    f16d_lua_free(eng);
    g_eng = NULL;
}

static f16d_status host_state(void *user, double t_s, f16d_state *out)
{
    (void)user;
    (void)t_s;
    memset(out, 0, sizeof *out);
    out->airspeed_mps = 150.0;
    out->altitude_m = 3000.0;
    return F16D_OK;
}

static size_t custom_count(const f16d_damage *d)
{
    size_t n = 0;
    for (size_t i = 0; i < f16d_damage_control_failure_count(d); i++) {
        f16d_control_failure_info ci;
        if (f16d_damage_control_failure(d, i, &ci) == F16D_OK && ci.is_custom)
            n++;
    }
    return n;
}

static void host_handle_outlives_the_engine(int close_first)
{
    f16d_aircraft *ac;
    f16d_damage *dmg;
    f16d_lua *eng;
    const double u_cmd[4] = {0.01, 0.01, 0.1, 0.0};
    double u_eff[4];
    CHECK(f16d_aircraft_new_default(&ac) == F16D_OK, "aircraft");
    CHECK(f16d_damage_new(&dmg, ac) == F16D_OK, "damage");
    f16d_aircraft_free(ac);
    CHECK(f16d_lua_new(&eng, NULL) == F16D_OK, "engine");
    CHECK(f16d_lua_bind_damage(eng, "damage", dmg, host_state, NULL) == F16D_OK, "bind");
    CHECK(f16d_lua_load_string(eng,
                               "local f16 = require 'f16damage'\n"
                               "damage:control_logic('aileron_left', function(t, u) return 0 end)\n"
                               "damage:control_logic('rudder', function(t, u) return u end)\n"
                               "damage:on_event(function() end)\n"
                               "damage:inject(f16.engine_failure{thrust_factor = 0.5})\n",
                               "=host_script") == F16D_OK,
          f16d_lua_errmsg(eng));
    CHECK(custom_count(dmg) == 2, "two Lua logic entries attached");
    CHECK(f16d_damage_map_controls(dmg, 0.0, u_cmd, 4, u_eff) == F16D_OK, "map with Lua logic");
    CHECK(u_eff[2] != u_cmd[2], "the Lua logic ran (aileron_left returns 0)");
    if (close_first)
        CHECK(f16d_lua_load_string(eng, "damage:close()", "=close") == F16D_OK,
              f16d_lua_errmsg(eng));
    f16d_lua_free(eng);
    /* The handle lives on: no Lua logic left, mapping is the identity, and
     * the pending event fires without the freed on_event callback. */
    CHECK(custom_count(dmg) == 0, "logic detached when the engine went away");
    CHECK(f16d_damage_map_controls(dmg, 0.01, u_cmd, 4, u_eff) == F16D_OK, "map after free");
    CHECK(u_eff[2] == u_cmd[2] && u_eff[3] == u_cmd[3], "identity mapping after free");
    int fired = 0;
    CHECK(f16d_damage_update(dmg, 0.0, 0.01, &fired) == F16D_OK && fired == 1,
          "update after free (no callback)");
    f16d_damage_free(dmg);
}

int main(void)
{
    interrupt_reports_the_time();
    host_handle_outlives_the_engine(0);
    host_handle_outlives_the_engine(1);
    if (failures) {
        fprintf(stderr, "test_engine_c: %d failure(s)\n", failures);
        return 1;
    }
    printf("test_engine_c ok\n");
    return 0;
}
