/*
 * bench_lua.c — section 3 and the Lua part of 6: the RK4 loop of 2a driven
 * from a script run by the embedded engine (include/f16damage_lua.h, default
 * sandbox and budgets, as the tool runs scenarios): no callbacks, an
 * on_step controller (6 reads, 4 commands), a `when` trigger that never
 * fires, a control_logic function; and the memory of the engine and of a
 * sim created from Lua.
 *
 * Timing: the C side times f16d_lua_load_string("RUN(n)"), a chunk that
 * steps the sim created by the set-up chunk (compiling it costs well under
 * 0.1 % of a batch). Built with -DBENCH_NO_LUA when the engine is absent;
 * at run time an engine that cannot start or run the script gives n/a.
 */
#include <stdio.h>
#include <string.h>

#include "bench.h"
#include "f16damage.h"

extern bench_stat g_c_rk4_healthy; /* bench_core.c: 2a */

#ifdef BENCH_NO_LUA
int bench_lua(const bench_opts *o)
{
    static const char *const ids[] = {"3a", "3b", "3c", "3d", "3e", "3f", "3g", "3h"};
    (void)o;
    for (int i = 0; i < 8; i++)
        bench_row_na(ids[i], "Lua-driven loop", "Lua engine not built", "");
    return 0;
}
#else

#include <lua.h>

#include "f16damage_lua.h"

#define TARGET_MS 100.0

/* The loop every case runs: n RK4 steps, back to the trim state every 200
 * steps like the C loop of 2a. NEW(case) makes a fresh sim. */
static const char SETUP[] = "local f = require 'f16damage'\n"
                            "F = f\n"
                            "local t = f.sim{dt = 0.01}\n"
                            "local tr = t:trim{altitude_m = 3000, airspeed_mps = 150}\n"
                            "TRIM, TRIMC = tr.state, tr.controls\n"
                            "t:close()\n"
                            "function NEW()\n"
                            "  if S then S:close() end\n"
                            "  S = f.sim{dt = 0.01}\n"
                            "  S:set_state(TRIM); S:set_controls(TRIMC)\n"
                            "  return S\n"
                            "end\n"
                            "function RUN(n)\n"
                            "  local s, st, done = S, TRIM, 0\n"
                            "  while done < n do\n"
                            "    local k = n - done\n"
                            "    if k > 200 then k = 200 end\n"
                            "    s:set_state(st)\n"
                            "    s:step(k)\n"
                            "    done = done + k\n"
                            "  end\n"
                            "end\n";

static const char CASE_NONE[] = "NEW()\n";

/* A small stabilising controller: 6 reads, 4 commands (a reused table). */
static const char CASE_ON_STEP[] =
    "local s = NEW()\n"
    "local c0, a0 = TRIMC, TRIM.alpha_rad\n"
    "local cmd = {}\n"
    "local min, max = math.min, math.max\n"
    "s:on_step(function(v)\n"
    "  local a, q, p, r, phi, vt = v.alpha_rad, v.q_rps, v.p_rps, v.r_rps, v.phi_rad,\n"
    "                              v.airspeed_mps\n"
    "  local e = c0.stab_left_rad - 0.5 * q - 0.1 * (a - a0)\n"
    "  cmd.throttle = max(0, min(1, c0.throttle + 0.001 * (150 - vt)))\n"
    "  cmd.stab_left_rad = e\n"
    "  cmd.stab_right_rad = e\n"
    "  cmd.aileron_rad = c0.aileron_rad - 0.2 * p - 0.1 * phi - 0.01 * r\n"
    "  return cmd\n"
    "end)\n";

/* The breakdown of 3b: the same controller reading a plain table (no
 * state-view reads), and an on_step that only returns nil (the call). */
static const char CASE_ON_STEP_PLAIN[] =
    "local s = NEW()\n"
    "local c0, a0 = TRIMC, TRIM.alpha_rad\n"
    "local cmd = {}\n"
    "local min, max = math.min, math.max\n"
    "local v = {alpha_rad = a0, q_rps = 0, p_rps = 0, r_rps = 0, phi_rad = 0, airspeed_mps = 150}\n"
    "s:on_step(function(_)\n"
    "  local a, q, p, r, phi, vt = v.alpha_rad, v.q_rps, v.p_rps, v.r_rps, v.phi_rad,\n"
    "                              v.airspeed_mps\n"
    "  local e = c0.stab_left_rad - 0.5 * q - 0.1 * (a - a0)\n"
    "  cmd.throttle = max(0, min(1, c0.throttle + 0.001 * (150 - vt)))\n"
    "  cmd.stab_left_rad = e\n"
    "  cmd.stab_right_rad = e\n"
    "  cmd.aileron_rad = c0.aileron_rad - 0.2 * p - 0.1 * phi - 0.01 * r\n"
    "  return cmd\n"
    "end)\n";

static const char CASE_ON_STEP_NIL[] = "local s = NEW()\n"
                                       "s:on_step(function(v) return nil end)\n";

static const char CASE_WHEN[] = "local s = NEW()\n"
                                "s:when(function(v) return v.alpha_rad > 1.2 end,\n"
                                "       F.section_loss{section = 'left_tip', fraction = 1})\n";

static const char CASE_LOGIC[] =
    "local s = NEW()\n"
    "s:control_logic('aileron_left', function(t, u, v) return 0.8 * u end)\n";

typedef struct lua_ctx {
    f16d_lua *eng;
    int failed;
} lua_ctx;

static int run_chunk(f16d_lua *eng, const char *code, const char *name)
{
    if (f16d_lua_load_string(eng, code, name) != F16D_OK) {
        fprintf(stderr, "bench: lua %s: %s\n", name, f16d_lua_errmsg(eng));
        return -1;
    }
    return 0;
}

static double lua_batch(void *ctx, uint64_t iters)
{
    lua_ctx *c = ctx;
    char code[64];
    snprintf(code, sizeof code, "RUN(%llu)", (unsigned long long)iters);
    double t0 = bench_now_ns();
    if (run_chunk(c->eng, code, "=bench_run") != 0) {
        c->failed = 1;
        return -1.0;
    }
    return bench_now_ns() - t0;
}

static void all_na(const char *why)
{
    static const char *const ids[] = {"3a", "3b", "3c", "3d", "3e", "3f", "3g", "3h"};
    for (int i = 0; i < 8; i++)
        bench_row_na(ids[i], "Lua-driven loop", why, "");
}

static double lua_heap_kib(f16d_lua *eng)
{
    lua_State *L = f16d_lua_state(eng);
    return (double)lua_gc(L, LUA_GCCOUNT, 0) + (double)lua_gc(L, LUA_GCCOUNTB, 0) / 1024.0;
}

static int lua_memory(void)
{
    f16d_lua_config cfg;
    f16d_lua *eng = NULL;
    f16d_lua_config_default(&cfg);
    size_t h0 = bench_heap_bytes();
    if (f16d_lua_new(&eng, &cfg) != F16D_OK)
        return -1;
    int rc = -1;
    if (run_chunk(eng, SETUP, "=bench_setup") != 0)
        goto done;
    size_t h1 = bench_heap_bytes();
    double l1 = lua_heap_kib(eng);
    char buf[96];
    snprintf(buf, sizeof buf, "%.0f KiB heap, of which Lua %.0f KiB", (double)(h1 - h0) / 1024.0,
             l1);
    bench_row_value("6b", "Lua engine + module + trim (no sim left)", buf, "", BV_NONE);
    if (run_chunk(eng, "NEW(); S:schedule(F.section_loss{t = 1, section = 'left_tip'}); RUN(3000)",
                  "=bench_mem") != 0)
        goto done;
    size_t h2 = bench_heap_bytes();
    double l2 = lua_heap_kib(eng);
    double beyond = (double)(h2 - h1) - (l2 - l1) * 1024.0;
    snprintf(buf, sizeof buf, "%.1f KiB beyond the Lua heap (Lua +%.0f KiB)", beyond / 1024.0,
             l2 - l1);
    bench_row_value("6c", "one sim created from Lua, 30 s run", buf, "<= 2 MB",
                    beyond <= 2.0 * 1024 * 1024 ? BV_PASS : BV_MISS);
    rc = 0;
done:
    f16d_lua_free(eng);
    return rc;
}

/* 3i: the same on_step controller in an engine with the instruction budget
 * off (instruction_limit = 0). Lua 5.4's count hook traps every VM
 * instruction, which roughly doubles the cost of interpreted code; scripts
 * a user trusts can run without it (f16damage run --instructions 0). */
static void budget_off_rows(const bench_opts *o, const bench_stat *st_none)
{
    f16d_lua_config cfg;
    lua_ctx c = {NULL, 0};
    bench_stat st;
    f16d_lua_config_default(&cfg);
    cfg.instruction_limit = 0;
    if (!st_none || f16d_lua_new(&c.eng, &cfg) != F16D_OK ||
        run_chunk(c.eng, SETUP, "=bench_setup") != 0 ||
        run_chunk(c.eng, CASE_ON_STEP, "=bench_case") != 0 ||
        bench_measure(o, lua_batch, &c, o->smoke ? 2000u : 1000u, TARGET_MS, &st) != 0) {
        bench_row_na("3i", "on_step extra per step, instruction budget off", "not measured", "");
        f16d_lua_free(c.eng);
        return;
    }
    f16d_lua_free(c.eng);
    char buf[96];
    double extra = (st.ratio - st_none->ratio) * bench_fma_ns();
    snprintf(buf, sizeof buf, "%.3f µs (times: %.3f µs)", extra / 1e3,
             (st.median_ns - st_none->median_ns) / 1e3);
    bench_row_value("3i", "on_step extra per step, instruction budget off (3b' - 3a)", buf,
                    "<= 0.5 µs", o->smoke ? BV_NONE : (extra <= 500.0 ? BV_PASS : BV_MISS));
}

int bench_lua(const bench_opts *o)
{
    f16d_lua_config cfg;
    lua_ctx c = {NULL, 0};
    f16d_lua_config_default(&cfg);
    if (f16d_lua_new(&c.eng, &cfg) != F16D_OK) {
        all_na("the Lua engine does not start");
        return 0;
    }
    if (run_chunk(c.eng, SETUP, "=bench_setup") != 0) {
        all_na("the Lua engine cannot run the set-up script (see stderr)");
        f16d_lua_free(c.eng);
        return 0;
    }
    enum { NCASE = 6 };
    static const char *const code[NCASE] = {CASE_NONE,  CASE_ON_STEP,       CASE_WHEN,
                                            CASE_LOGIC, CASE_ON_STEP_PLAIN, CASE_ON_STEP_NIL};
    static const char *const what[NCASE] = {
        "Lua loop RK4, no callbacks (sim:step)",
        "Lua loop + on_step (6 reads, 4 commands)",
        "Lua loop + when trigger (never fires)",
        "Lua loop + control_logic on one surface",
        "  3b's controller reading a plain table (4 commands, no view reads)",
        "  on_step returning nil (the call alone)"};
    static const char *const ids[NCASE] = {"3a", "3b", "3c", "3d", "3g", "3h"};
    bench_stat st[NCASE];
    int have[NCASE] = {0};
    for (int i = 0; i < NCASE; i++) {
        if (run_chunk(c.eng, code[i], "=bench_case") != 0 ||
            bench_measure(o, lua_batch, &c, o->smoke ? 2000u : 1000u, TARGET_MS, &st[i]) != 0) {
            bench_row_na(ids[i], what[i], "the script failed (see stderr)", "");
            continue;
        }
        have[i] = 1;
        bench_row_time(ids[i], what[i], &st[i], "", BV_NONE);
    }
    f16d_lua_free(c.eng);

    char buf[96];
    if (have[0] && g_c_rk4_healthy.ratio > 0.0) {
        double r = st[0].ratio / g_c_rk4_healthy.ratio - 1.0;
        snprintf(buf, sizeof buf, "%+.1f %% (times: %+.1f %%)", 100.0 * r,
                 100.0 * (st[0].median_ns / g_c_rk4_healthy.median_ns - 1.0));
        bench_row_value("3e", "Lua no-callback vs C loop (3a/2a - 1)", buf, "<= +5 %",
                        o->smoke ? BV_NONE : (r <= 0.05 ? BV_PASS : BV_MISS));
    } else {
        bench_row_na("3e", "Lua no-callback vs C loop", "3a or 2a not measured", "<= +5 %");
    }
    if (have[0] && have[1]) {
        double extra = (st[1].ratio - st[0].ratio) * bench_fma_ns();
        snprintf(buf, sizeof buf, "%.3f µs (times: %.3f µs)", extra / 1e3,
                 (st[1].median_ns - st[0].median_ns) / 1e3);
        bench_row_value("3f", "on_step extra per step (3b - 3a)", buf, "<= 0.5 µs",
                        o->smoke ? BV_NONE : (extra <= 500.0 ? BV_PASS : BV_MISS));
    } else {
        bench_row_na("3f", "on_step extra per step", "3a or 3b not measured", "<= 0.5 µs");
    }
    if (have[0] && have[1] && have[4] && have[5]) {
        const double f = bench_fma_ns();
        bench_note("3f split (from 3h, 3g, 3b): the on_step call %.0f ns, the controller and its "
                   "4 commands %.0f ns, the 6 state-view reads %.0f ns per step",
                   (st[5].ratio - st[0].ratio) * f, (st[4].ratio - st[5].ratio) * f,
                   (st[1].ratio - st[4].ratio) * f);
    }
    budget_off_rows(o, have[0] ? &st[0] : NULL);
    if (lua_memory() != 0)
        bench_row_na("6b", "Lua engine memory", "the script failed", "");
    return 0; /* a script that fails is n/a, not a harness failure */
}
#endif
