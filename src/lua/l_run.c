/*
 * l_run.c — stepping and runs: the step loop shared by sim:step and
 * sim:run (per-step Lua work only when callbacks are registered, otherwise
 * whole blocks of C steps), and sim:run{until_s=, log=path|table, every=n,
 * properties={...}, csv=path, summary=path, on_row=fn, on_finish=fn} on the
 * library's recorder (f16d_recorder_*: the CSV time history, the JSON
 * summary, the extremes, the atomic commit and the ".incomplete" protocol).
 * The binding adds what is Lua's: the output paths the sandbox allows, a
 * log table (one array per property: grows with the run), on_row(row) (one
 * reused table keyed by property path: flat memory), the summary as a
 * table, and on_finish(summary) before the outputs are committed. A
 * to-be-closed writer abandons the recorder on any error, so a failed run
 * leaves "<path>.incomplete" and nothing complete-looking.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "l_run.h"

#include "l_callbacks.h"
#include "l_event.h"
#include "l_props.h"

#define BLOCK_STEPS 4096u /* C steps between interrupt checks when no Lua runs */

/* ---------------------------------------------------------- step loop */
/* k steps of the engine. The handle is in use meanwhile: an engine-side
 * callback (on_event, control logic) can neither close nor step it; no Lua
 * error crosses the call (those callbacks run protected). Then the C
 * memory the steps added (the event log) is charged, and the simulated
 * time credited to the CPU watchdog. */
static void step_engine(lua_State *L, l_sim *s, uint64_t k)
{
    const double t0 = f16d_sim_time(s->sim);
    s->busy++;
    f16d_status st = f16d_sim_step(s->sim, k);
    s->busy--;
    if (st != F16D_OK || s->cb_err_set)
        f16di_lua_raise(L, s, st == F16D_OK ? F16D_E_CALLBACK : st, "step", 0);
    f16di_lua_sim_raise_refused(L, s); /* a refusal a pcall or a finalizer swallowed */
    f16di_lua_sim_account(L, s);
    const double t1 = f16d_sim_time(s->sim);
    if (s->ctx->progress_t)
        *s->ctx->progress_t = t1;
    if (s->ctx->sim_credit_s)
        *s->ctx->sim_credit_s += t1 - t0;
}

void f16di_lua_advance(lua_State *L, int sim_idx, l_sim *s, uint64_t n_steps)
{
    if (!s->sim)
        luaL_error(L, "not available on a host damage handle (no plant)");
    if (!f16di_lua_callbacks_active(s)) {
        while (n_steps > 0) {
            uint64_t k = n_steps < BLOCK_STEPS ? n_steps : BLOCK_STEPS;
            step_engine(L, s, k);
            n_steps -= k;
            if (n_steps && f16di_lua_interrupted(L))
                luaL_error(L, "interrupted at t = %f s", f16d_sim_time(s->sim));
        }
    } else {
        int keys = f16di_lua_callbacks_push_keys(L, s);
        for (uint64_t i = 0; i < n_steps; i++) {
            f16di_lua_callbacks_before_step(L, sim_idx, s, keys);
            f16di_lua_sim_raise_refused(L, s);
            step_engine(L, s, 1);
        }
        if (keys)
            lua_pop(L, F16DI_LUA_CMD_KEYS);
    }
    f16di_lua_sim_refresh(L, s); /* a view kept by the script reads the new state */
}

/* sim:step([n]) -> time after the steps. With Lua callbacks the sim is
 * held in use for the whole call (they may not close or step it). */
static int m_step(lua_State *L)
{
    l_sim *s = f16di_lua_sim_check_plant(L, 1);
    lua_Integer n = luaL_optinteger(L, 2, 1);
    luaL_argcheck(L, n >= 0, 2, "step count must be >= 0");
    f16di_lua_sim_check_idle(L, s, "sim:step");
    if (f16di_lua_callbacks_active(s))
        f16di_lua_sim_hold(L, 1, s);
    f16di_lua_advance(L, 1, s, (uint64_t)n);
    lua_pushnumber(L, f16d_sim_time(s->sim));
    return 1;
}

/* ---------------------------------------------------------- the writer */
typedef struct writer {
    f16d_recorder *rec; /* NULL until made, and once closed */
    size_t charged;     /* its bytes charged against the memory limit */
} writer;

/* __close and __gc: abandons the outputs unless they were committed (the
 * error object, if a string, says why), then frees the recorder. */
static int w_close(lua_State *L)
{
    writer *w = (writer *)luaL_checkudata(L, 1, L_WRITER_MT);
    if (w->rec) {
        f16d_recorder_abandon(w->rec, lua_tostring(L, 2));
        f16d_recorder_free(w->rec);
        w->rec = NULL;
    }
    if (w->charged) {
        const l_ctx *c = f16di_lua_ctx(L);
        if (c->charge)
            (void)c->charge(c->charge_user, -(long long)w->charged);
        w->charged = 0;
    }
    return 0;
}

/* ---------------------------------------------------------- the summary */
/* The summary as a table (what run returns): the recorder's extremes and
 * final block, the events fired, the warnings of the run. */
static void push_summary(lua_State *L, l_sim *s, f16d_recorder *rec, uint64_t steps, size_t warn0)
{
    lua_Integer seed = (lua_Integer)s->ctx->seed;
    lua_createtable(L, 0, 8);
    lua_pushinteger(L, seed);
    lua_setfield(L, -2, "seed");
    lua_pushnumber(L, f16d_sim_time(s->sim));
    lua_setfield(L, -2, "t_end_s");
    lua_pushinteger(L, (lua_Integer)steps);
    lua_setfield(L, -2, "steps");
    size_t n_ev = f16d_damage_log_count(s->damage);
    lua_createtable(L, (int)n_ev, 0);
    for (size_t i = 0; i < n_ev; i++) {
        f16d_event_log_entry e;
        if (f16d_damage_log_entry(s->damage, i, &e) != F16D_OK)
            break;
        f16di_lua_event_push(L, &e.event);
        lua_pushnumber(L, e.time_s);
        lua_setfield(L, -2, "fired_at");
        lua_pushstring(L, e.change);
        lua_setfield(L, -2, "change");
        lua_rawseti(L, -2, (lua_Integer)i + 1);
    }
    lua_setfield(L, -2, "events");
    lua_newtable(L);
    lua_newtable(L);
    for (size_t i = 0; i < f16d_recorder_column_count(rec); i++) {
        f16d_property_id id;
        f16d_property_info info;
        double mn, mx;
        f16d_recorder_column(rec, i, &id);
        f16d_sim_property_info(s->sim, id, &info);
        f16d_recorder_extremes(rec, i, &mn, &mx);
        lua_pushnumber(L, mn);
        lua_setfield(L, -3, info.path);
        lua_pushnumber(L, mx);
        lua_setfield(L, -2, info.path);
    }
    lua_setfield(L, -3, "max");
    lua_setfield(L, -2, "min");
    lua_newtable(L);
    for (size_t i = 0; i < f16d_recorder_final_count(rec); i++) {
        f16d_property_id id;
        f16d_property_info info;
        double v;
        f16d_recorder_final(rec, i, &id, &v);
        f16d_sim_property_info(s->sim, id, &info);
        lua_pushnumber(L, v);
        lua_setfield(L, -2, info.path);
    }
    lua_setfield(L, -2, "final");
    size_t n_warn = f16d_sim_warning_count(s->sim);
    lua_createtable(L, (int)(n_warn - warn0), 0);
    for (size_t i = warn0; i < n_warn; i++) {
        lua_pushstring(L, f16d_sim_warning(s->sim, i));
        lua_rawseti(L, -2, (lua_Integer)(i - warn0) + 1);
    }
    lua_setfield(L, -2, "warnings");
}

/* ---------------------------------------------------------- run */
/* What a sample feeds besides the recorder: the log table's column arrays
 * (cols_idx: the columns by index) and the on_row table (row_idx: filled
 * in place, keyed by the names at keys_idx; the function just below it). */
typedef struct sink {
    int cols_idx, row_idx, keys_idx;
} sink;

static void sample(lua_State *L, f16d_recorder *rec, const sink *k, lua_Integer row)
{
    if (f16d_recorder_sample(rec) != F16D_OK)
        luaL_error(L, "run: cannot write the log: %s", f16d_recorder_errmsg(rec));
    const double *v = f16d_recorder_row(rec);
    const size_t n = f16d_recorder_column_count(rec);
    for (size_t i = 0; i < n; i++) {
        if (k->cols_idx) {
            lua_rawgeti(L, k->cols_idx, (lua_Integer)i + 1); /* the column array */
            lua_pushnumber(L, v[i]);
            lua_rawseti(L, -2, row);
            lua_pop(L, 1);
        }
        if (k->row_idx) {
            lua_rawgeti(L, k->keys_idx, (lua_Integer)i + 1);
            lua_pushnumber(L, v[i]);
            lua_rawset(L, k->row_idx);
        }
    }
    if (k->row_idx) {
        /* on_row(row): the same table every call, so a run of any length
         * keeps nothing but what the callback keeps */
        lua_pushvalue(L, k->row_idx - 1);
        lua_pushvalue(L, k->row_idx);
        lua_call(L, 1, 0);
    }
}

/* The properties option: the paths (alive in the table at idx) checked
 * against the sim's, or NULL for the default list; *n gets the count. */
static const char **property_paths(lua_State *L, int idx, size_t *n)
{
    *n = 0;
    if (lua_isnil(L, idx))
        return NULL;
    if (!lua_istable(L, idx))
        luaL_error(L, "run: 'properties' must be a list of property paths");
    size_t k = (size_t)lua_rawlen(L, idx);
    const char **paths = (const char **)lua_newuserdatauv(L, (k ? k : 1) * sizeof *paths, 0);
    for (size_t i = 0; i < k; i++) {
        lua_rawgeti(L, idx, (lua_Integer)i + 1);
        paths[i] = lua_tostring(L, -1); /* a number converts in place */
        if (f16di_lua_prop_lookup(L, 1, -1) < 0)
            luaL_error(L, "run: unknown property '%s'", paths[i] ? paths[i] : "?");
        lua_pop(L, 1);
    }
    *n = k;
    return paths;
}

/* The stack of a run: the slots m_run fills, in order. */
enum {
    R_SIM = 1,
    R_OPTS,
    R_HOLD,   /* the in-use guard (to be closed) */
    R_PROPS,  /* the properties option */
    R_PATHS,  /* their paths (a userdata), or nil */
    R_WRITER, /* the recorder's writer (to be closed) */
    R_LOG,
    R_CSV,
    R_SUMMARY,
    R_COLS,   /* the log columns by index, or nil */
    R_ON_ROW,
    R_ROW,    /* the on_row table */
    R_KEYS    /* the property names by index */
};

static int m_run(lua_State *L)
{
    l_sim *s = f16di_lua_sim_check(L, 1);
    if (!s->sim)
        return luaL_error(L, "run: not available on a host damage handle (no plant)");
    luaL_checktype(L, 2, LUA_TTABLE);
    f16di_lua_sim_check_idle(L, s, "sim:run");
    lua_settop(L, 2);
    /* in use from here: nothing the options' metamethods, the callbacks or
     * a finalizer run can close or step it under the run */
    f16di_lua_sim_hold(L, R_SIM, s);
    static const char *const keys[] = {"until_s", "every",  "properties", "log", "csv",
                                       "summary", "on_row", "on_finish",  NULL};
    f16di_lua_check_keys(L, R_OPTS, "run", "option", keys);
    double t0 = f16d_sim_time(s->sim);
    lua_getfield(L, R_OPTS, "until_s");
    if (!lua_isnumber(L, -1))
        return luaL_error(L, "run: 'until_s' (number of seconds) required");
    double until_s = lua_tonumber(L, -1);
    lua_getfield(L, R_OPTS, "every");
    lua_Integer every = lua_isnil(L, -1) ? 1 : lua_tointeger(L, -1);
    lua_pop(L, 2);
    if (!isfinite(until_s))
        return luaL_error(L, "run: 'until_s' must be finite");
    if (every < 1)
        return luaL_error(L, "run: 'every' must be an integer >= 1");
    int ty_on_row = lua_getfield(L, R_OPTS, "on_row");
    lua_pop(L, 1);
    if (ty_on_row != LUA_TNIL && ty_on_row != LUA_TFUNCTION)
        return luaL_error(L, "run: 'on_row' must be a function(row)");
    /* the step count, range-checked before any file is touched */
    uint64_t n_steps = 0;
    if (until_s > t0 && f16d_sim_steps_until(s->sim, until_s, &n_steps) != F16D_OK)
        return luaL_error(L, "run: %s", f16d_sim_errmsg(s->sim));

    /* the properties: checked before any step or file */
    f16d_recorder_config rc;
    f16d_recorder_config_default(&rc);
    lua_getfield(L, R_OPTS, "properties");
    rc.properties = property_paths(L, R_PROPS, &rc.n_properties);
    if (!rc.properties)
        lua_pushnil(L);

    writer *w = (writer *)lua_newuserdatauv(L, sizeof *w, 0);
    w->rec = NULL;
    w->charged = 0;
    luaL_setmetatable(L, L_WRITER_MT);
    lua_toclose(L, R_WRITER);
    lua_getfield(L, R_OPTS, "log");
    lua_getfield(L, R_OPTS, "csv"); /* a CSV path in addition to a log table */
    lua_getfield(L, R_OPTS, "summary");
    const char *roots[3] = {NULL, NULL, NULL};
    for (int i = R_LOG; i <= R_SUMMARY; i++) /* the sandbox's rule for output paths */
        if (lua_type(L, i) == LUA_TSTRING) {
            f16di_lua_output_path(L, f16di_lua_check_path(L, i, "run"), "run", &roots[i - R_LOG]);
            lua_replace(L, i);
        }
    const char *sum_path = lua_tostring(L, R_SUMMARY);
    int csv_slot = lua_type(L, R_LOG) == LUA_TSTRING ? R_LOG : R_CSV;
    const char *csv_path = lua_tostring(L, csv_slot);
    if (!lua_isnil(L, R_CSV) && !lua_isstring(L, R_CSV))
        return luaL_error(L, "run: 'csv' must be a file path");
    int log_idx = 0;
    if (lua_istable(L, R_LOG))
        log_idx = R_LOG;
    else if (!lua_isnil(L, R_LOG) && lua_type(L, R_LOG) != LUA_TSTRING)
        return luaL_error(L, "run: 'log' must be a file path or a table");
    const char *root = csv_path ? roots[csv_slot - R_LOG] : roots[R_SUMMARY - R_LOG];
    if (csv_path && sum_path && roots[csv_slot - R_LOG] != roots[R_SUMMARY - R_LOG])
        return luaL_error(L, "run: the log and the summary must both be the engine's outputs "
                             "or both the script's");
    if (csv_path && !sum_path) { /* the summary beside the log: x.csv -> x.json */
        size_t k = strlen(csv_path);
        if (k > 4 && strcmp(csv_path + k - 4, ".csv") == 0)
            lua_pushfstring(L, "%s.json", lua_pushlstring(L, csv_path, k - 4));
        else
            lua_pushfstring(L, "%s.json", csv_path);
        lua_replace(L, R_SUMMARY);
        lua_settop(L, R_SUMMARY);
        sum_path = lua_tostring(L, R_SUMMARY);
    }
    rc.csv_path = csv_path;
    rc.summary_path = sum_path;
    rc.output_root = root; /* the output folder: no link below it is followed */
    rc.every = (unsigned)(every > 0xffffffff ? 0xffffffff : every);
    rc.seed = s->ctx->seed;
    rc.version_key = "lua_version";
    rc.version_value = LUA_RELEASE;
    /* refused here: the log and the summary naming one file (no file touched) */
    if (f16d_recorder_new(&w->rec, s->sim, &rc) != F16D_OK)
        return luaL_error(L, "run: %s", f16d_sim_errmsg(s->sim));
    w->charged = f16d_recorder_memory_bytes(w->rec);
    f16di_lua_charge(L, (long long)w->charged);
    size_t warn0 = f16d_sim_warning_count(s->sim);
    if (f16d_recorder_start(w->rec) != F16D_OK) /* from here an error marks the outputs */
        return luaL_error(L, "run: cannot write the log: %s", f16d_recorder_errmsg(w->rec));

    const size_t n_ids = f16d_recorder_column_count(w->rec);
    sink sk = {0, 0, 0};
    lua_settop(L, R_SUMMARY);
    if (log_idx) {
        lua_createtable(L, (int)n_ids, 0);
        sk.cols_idx = R_COLS;
    } else {
        lua_pushnil(L);
    }
    int ty_row = lua_getfield(L, R_OPTS, "on_row"); /* checked before any file was opened */
    lua_createtable(L, 0, (int)n_ids);
    lua_createtable(L, (int)n_ids, 0);
    if (ty_row == LUA_TFUNCTION) {
        sk.row_idx = R_ROW;
        sk.keys_idx = R_KEYS;
    }
    for (size_t i = 0; i < n_ids; i++) {
        f16d_property_id id;
        f16d_property_info info;
        f16d_recorder_column(w->rec, i, &id);
        f16d_sim_property_info(s->sim, id, &info);
        if (log_idx) {
            lua_newtable(L);
            lua_pushvalue(L, -1);
            lua_setfield(L, log_idx, info.path);
            lua_rawseti(L, R_COLS, (lua_Integer)i + 1);
        }
        if (sk.row_idx) {
            lua_pushstring(L, info.path);
            lua_rawseti(L, R_KEYS, (lua_Integer)i + 1);
        }
    }

    lua_Integer row = 1;
    sample(L, w->rec, &sk, row++);
    for (uint64_t done = 0; done < n_steps;) {
        uint64_t k = n_steps - done < (uint64_t)every ? n_steps - done : (uint64_t)every;
        f16di_lua_advance(L, R_SIM, s, k);
        done += k;
        sample(L, w->rec, &sk, row++);
        f16di_lua_sim_raise_refused(L, s); /* one that on_row swallowed */
        /* l_sim_advance checks the interrupt flag between its own blocks
         * only; a run of short advances (every = 1) checks it here */
        if ((row & 255) == 0 && done < n_steps && f16di_lua_interrupted(L))
            luaL_error(L, "interrupted at t = %f s", f16d_sim_time(s->sim));
    }
    if (log_idx) {
        lua_pushinteger(L, row - 1);
        lua_setfield(L, log_idx, "n");
    }
    if (f16d_recorder_finish(w->rec) != F16D_OK)
        return luaL_error(L, "run: %s", f16d_recorder_errmsg(w->rec));
    push_summary(L, s, w->rec, n_steps, warn0);
    if (lua_getfield(L, R_OPTS, "on_finish") != LUA_TNIL) {
        /* on_finish(summary): still inside the run, so an error in it
         * (a failing check of the scenario runner) leaves the outputs
         * incomplete like any fault of the run */
        luaL_checktype(L, -1, LUA_TFUNCTION);
        lua_pushvalue(L, -2);
        lua_call(L, 1, 0);
    } else {
        lua_pop(L, 1);
    }
    f16di_lua_sim_raise_refused(L, s);
    if (f16d_recorder_commit(w->rec) != F16D_OK)
        return luaL_error(L, "run: cannot write the outputs: %s", f16d_recorder_errmsg(w->rec));
    return 1;
}

const luaL_Reg f16di_lua_run_methods[] = {{"step", m_step}, {"run", m_run}, {NULL, NULL}};

void f16di_lua_run_register(lua_State *L)
{
    if (luaL_newmetatable(L, L_WRITER_MT)) {
        lua_pushcfunction(L, w_close);
        lua_setfield(L, -2, "__close");
        lua_pushcfunction(L, w_close);
        lua_setfield(L, -2, "__gc");
    }
    lua_pop(L, 1);
}
