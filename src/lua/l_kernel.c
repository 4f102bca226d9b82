/*
 * l_kernel.c — the bottom of the Lua binding (l_kernel.h): the engine
 * context, the sim handle and its parts, errors, argument checks.
 */
#define _POSIX_C_SOURCE 200809L /* stat */
#include "l_kernel.h"

#include "common/names.h"

#include <stdarg.h>
#include <sys/stat.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---------------------------------------------------------- the engine context */
/* The registry key of the context: this object's address. */
static const char ctx_key = 'c';

static int ctx_gc(lua_State *L)
{
    l_ctx *c = (l_ctx *)lua_touserdata(L, 1);
    free(c->csv_path);
    free(c->json_path);
    free(c->outdir);
    free(c->script_path);
    c->csv_path = c->json_path = c->outdir = c->script_path = NULL;
    return 0;
}

l_ctx *f16di_lua_ctx(lua_State *L)
{
    if (lua_rawgetp(L, LUA_REGISTRYINDEX, &ctx_key) == LUA_TUSERDATA) {
        l_ctx *c = (l_ctx *)lua_touserdata(L, -1);
        lua_pop(L, 1);
        return c;
    }
    lua_pop(L, 1);
    l_ctx *c = (l_ctx *)lua_newuserdatauv(L, sizeof *c, L_CTX_N_VALUES);
    memset(c, 0, sizeof *c);
    c->seed = 1;
    c->envelope_policy = -1;
    c->physics_override = -1;
    c->ground_override = -1;
    lua_createtable(L, 0, 1);
    lua_pushcfunction(L, ctx_gc);
    lua_setfield(L, -2, "__gc");
    lua_setmetatable(L, -2);
    lua_newtable(L); /* the sims, weak so a sim is collected as usual */
    lua_createtable(L, 0, 1);
    lua_pushliteral(L, "v");
    lua_setfield(L, -2, "__mode");
    lua_setmetatable(L, -2);
    lua_setiuservalue(L, -2, L_CTX_SIMS);
    lua_rawsetp(L, LUA_REGISTRYINDEX, &ctx_key);
    return c;
}

int f16di_lua_ctx_push(lua_State *L, int slot)
{
    lua_rawgetp(L, LUA_REGISTRYINDEX, &ctx_key);
    int ty = lua_getiuservalue(L, -1, slot);
    lua_replace(L, -2); /* a copy, not lua_remove's rotation: engine callbacks come here */
    return ty;
}

void f16di_lua_ctx_set(lua_State *L, int slot)
{
    lua_rawgetp(L, LUA_REGISTRYINDEX, &ctx_key);
    lua_insert(L, -2);
    lua_setiuservalue(L, -2, slot);
    lua_pop(L, 1);
}

int f16di_lua_ctx_table(lua_State *L, int slot)
{
    if (f16di_lua_ctx_push(L, slot) == LUA_TTABLE)
        return 0;
    lua_pop(L, 1);
    lua_newtable(L);
    lua_pushvalue(L, -1);
    f16di_lua_ctx_set(L, slot);
    return 1;
}

int f16di_lua_ctx_string(char **field, const char *value)
{
    char *copy = NULL;
    if (value) {
        size_t n = strlen(value) + 1;
        if (!(copy = (char *)malloc(n)))
            return -1;
        memcpy(copy, value, n);
    }
    free(*field);
    *field = copy;
    return 0;
}

int f16di_lua_returns_scenario(lua_State *L, int idx)
{
    static const char *const fields[] = {"setup", "name", "expect", "until_s"};
    idx = lua_absindex(L, idx);
    if (!lua_istable(L, idx))
        return 0;
    int found = 0;
    for (int i = 0; i < 4 && !found; i++) { /* raw: no metamethod runs unprotected */
        lua_pushstring(L, fields[i]);
        found = lua_rawget(L, idx) != LUA_TNIL;
        lua_pop(L, 1);
    }
    return found;
}

int f16di_lua_unreturned_scenario(lua_State *L, int returned_idx)
{
    returned_idx = lua_absindex(L, returned_idx);
    if (f16di_lua_ctx_push(L, L_CTX_BUILT) != LUA_TTABLE) {
        lua_pop(L, 1);
        return 0;
    }
    lua_pushnil(L);
    while (lua_next(L, -2)) {
        if (lua_type(L, -1) == LUA_TSTRING && !lua_rawequal(L, -2, returned_idx)) {
            lua_replace(L, -3); /* the where, in the table's place */
            lua_pop(L, 1);
            return 1;
        }
        lua_pop(L, 1);
    }
    lua_pop(L, 1);
    return 0;
}

int f16di_lua_interrupted(lua_State *L)
{
    const l_ctx *c = f16di_lua_ctx(L);
    return c->interrupted && *c->interrupted;
}

/* ---------------------------------------------------------- the sim handle */
l_sim *f16di_lua_sim_check(lua_State *L, int idx)
{
    l_sim *s = (l_sim *)luaL_checkudata(L, idx, L_SIM_MT);
    if (s->closed || !s->damage)
        luaL_error(L, "sim is closed");
    s->L = L; /* engine callbacks run on the thread that called into the engine */
    return s;
}

l_sim *f16di_lua_sim_check_plant(lua_State *L, int idx)
{
    l_sim *s = f16di_lua_sim_check(L, idx);
    if (!s->sim)
        luaL_error(L, "not available on a host damage handle (no plant)");
    return s;
}

l_sim *f16di_lua_sim_new(lua_State *L)
{
    l_ctx *ctx = f16di_lua_ctx(L);
    l_sim *s = (l_sim *)lua_newuserdatauv(L, sizeof(l_sim), 2);
    memset(s, 0, sizeof *s);
    s->closed = 1; /* until a resource is attached */
    s->L = L;
    s->ctx = ctx;
    luaL_setmetatable(L, L_SIM_MT);
    f16di_lua_ctx_push(L, L_CTX_SIMS);
    lua_pushvalue(L, -2);
    lua_rawsetp(L, -2, s);
    lua_pop(L, 1);
    return s;
}

void f16di_lua_sim_push(lua_State *L, l_sim *s)
{
    f16di_lua_ctx_push(L, L_CTX_SIMS);
    lua_rawgetp(L, -1, s);
    lua_replace(L, -2);
}

void f16di_lua_sim_close(lua_State *L, l_sim *s)
{
    if (s->closed)
        return;
    if (s->busy)
        luaL_error(L, "sim:close: not while the sim steps or runs (close it after)");
    s->closed = 1;
    for (int i = L_PART_COUNT - 1; i >= 0; i--) {
        if (s->part[i].ops)
            s->part[i].ops->release(L, s, s->part[i].data);
        s->part[i].data = NULL;
        s->part[i].ops = NULL;
    }
    if (s->sim)
        f16d_sim_free(s->sim); /* frees its damage handle; no callback can run after */
    s->sim = NULL;             /* a host's damage handle lives on, detached by the parts */
    s->damage = NULL;
}

double f16di_lua_sim_time(const l_sim *s)
{
    return s->sim ? f16d_sim_time(s->sim) : s->host_time_s;
}

const f16d_state *f16di_lua_host_state(l_sim *s)
{
    if (s->host_fn && !s->host_state_ok) {
        f16d_state st;
        if (s->host_fn(s->host_user, s->host_time_s, &st) == F16D_OK)
            s->host_state = st;
        s->host_state_ok = 1;
    }
    return &s->host_state;
}

void *f16di_lua_sim_part(const l_sim *s, l_part_id id)
{
    return s->part[id].data;
}

void f16di_lua_sim_set_part(l_sim *s, l_part_id id, void *data, const l_part_ops *ops)
{
    s->part[id].data = data;
    s->part[id].ops = ops;
}

void f16di_lua_sim_touch(l_sim *s)
{
    s->touched++;
}

void f16di_lua_sim_refresh(lua_State *L, l_sim *s)
{
    s->touched++;
    for (int i = 0; i < L_PART_COUNT; i++)
        if (s->part[i].ops && s->part[i].ops->refresh && !s->closed)
            s->part[i].ops->refresh(L, s, s->part[i].data);
}

/* ---------------------------------------------------------- errors */
/* The message of the handle that failed: each handle keeps its last
 * message, so the other handle's may be a stale one from an earlier call. */
static int raise_msg(lua_State *L, l_sim *s, f16d_status st, const char *what, int where,
                     const char *msg, int input)
{
    if (s->cb_err_set) {
        s->cb_err_set = 0;
        lua_pushstring(L, s->cb_err);
        return lua_error(L);
    }
    if (where)
        luaL_where(L, 1);
    else
        lua_pushliteral(L, "");
    lua_pushfstring(L, "%s: %s%s%s", what, f16d_strerror(st), msg && *msg ? ": " : "",
                    msg ? msg : "");
    lua_concat(L, 2);
    if (input && f16di_lua_is_input_status(st))
        return f16di_lua_raise_input(L);
    return lua_error(L);
}

int f16di_lua_raise(lua_State *L, l_sim *s, f16d_status st, const char *what, int where)
{
    if (st == F16D_OK)
        return 0;
    const char *msg = s->sim ? f16d_sim_errmsg(s->sim) : f16d_damage_errmsg(s->damage);
    if ((!msg || !*msg) && s->sim) /* a step's failure may be the damage model's */
        msg = f16d_damage_errmsg(s->damage);
    return raise_msg(L, s, st, what, where, msg, 0);
}

int f16di_lua_raise_damage(lua_State *L, l_sim *s, f16d_status st, const char *what, int input)
{
    if (st == F16D_OK)
        return 0;
    return raise_msg(L, s, st, what, 1, f16d_damage_errmsg(s->damage), input);
}

int f16di_lua_is_input_status(f16d_status st)
{
    return st == F16D_E_PARSE || st == F16D_E_IO || st == F16D_E_UNKNOWN_NAME;
}

int f16di_lua_raise_input(lua_State *L)
{
    lua_pushvalue(L, -1);
    f16di_lua_ctx_set(L, L_CTX_INPUT_ERROR);
    return lua_error(L);
}

void f16di_lua_push_where(lua_State *L, int idx)
{
    lua_Debug ar;
    lua_pushvalue(L, idx);
    if (lua_isfunction(L, -1) && lua_getinfo(L, ">S", &ar) && ar.linedefined > 0)
        lua_pushfstring(L, "%s:%d", ar.short_src, ar.linedefined);
    else {
        lua_pop(L, 1);
        lua_pushliteral(L, "?");
    }
}

int f16di_lua_callback_error(lua_State *L, int fn_ref, const char *fmt, ...)
{
    va_list ap;
    luaL_checkstack(L, 4, "callback error");
    lua_rawgeti(L, LUA_REGISTRYINDEX, fn_ref);
    f16di_lua_push_where(L, -1);
    lua_remove(L, -2);
    va_start(ap, fmt);
    lua_pushvfstring(L, fmt, ap);
    va_end(ap);
    lua_pushliteral(L, ": ");
    lua_insert(L, -2);
    lua_concat(L, 3);
    return lua_error(L);
}

int f16di_lua_msgh(lua_State *L)
{
    const char *msg = lua_tostring(L, 1);
    if (!msg) {
        if (luaL_callmeta(L, 1, "__tostring") && lua_type(L, -1) == LUA_TSTRING)
            return 1;
        msg = lua_pushfstring(L, "(error object is a %s value)", luaL_typename(L, 1));
    }
    luaL_traceback(L, L, msg, 1);
    return 1;
}

/* ---------------------------------------------------------- argument checks */
const char *f16di_lua_push_hint(lua_State *L, const char *noun, const char *name,
                                const char *const *names, size_t n)
{
    size_t len = 64;
    for (size_t i = 0; i < n; i++)
        len += strlen(names[i]) + 2;
    len += strlen(noun) + (name ? strlen(name) : 0);
    char *buf = (char *)lua_newuserdatauv(L, len, 0);
    lua_pushstring(L, f16di_names_hint(buf, len, noun, name ? name : "", names, n));
    lua_remove(L, -2);
    return lua_tostring(L, -1);
}

int f16di_lua_input_error(lua_State *L, int level, const char *fmt, ...)
{
    va_list ap;
    luaL_checkstack(L, 4, "input error");
    if (level > 0)
        luaL_where(L, level);
    else
        lua_pushliteral(L, "");
    va_start(ap, fmt);
    lua_pushvfstring(L, fmt, ap);
    va_end(ap);
    lua_concat(L, 2);
    return f16di_lua_raise_input(L);
}

void f16di_lua_check_keys(lua_State *L, int t, const char *what, const char *noun,
                          const char *const *allowed)
{
    f16di_lua_check_keys_at(L, t, what, noun, allowed, 1);
}

void f16di_lua_check_keys_at(lua_State *L, int t, const char *what, const char *noun,
                             const char *const *allowed, int level)
{
    t = lua_absindex(L, t);
    lua_pushnil(L);
    while (lua_next(L, t)) {
        int known = 0;
        const char *k = lua_type(L, -2) == LUA_TSTRING ? lua_tostring(L, -2) : NULL;
        for (int i = 0; k && allowed[i] && !known; i++)
            known = strcmp(k, allowed[i]) == 0;
        if (!known) {
            size_t n = 0;
            while (allowed[n])
                n++;
            const char *hint = f16di_lua_push_hint(L, "accepted", k, allowed, n);
            if (k)
                f16di_lua_input_error(L, level, "%s: unknown %s '%s' %s", what, noun, k, hint);
            else
                f16di_lua_input_error(L, level, "%s: %ss must be named (got a %s key) %s", what, noun,
                                      luaL_typename(L, -3), hint);
        }
        lua_pop(L, 1);
    }
}

static int has_dotdot(const char *p)
{
    for (const char *s = p; *s;) {
        size_t n = strcspn(s, "/\\");
        if (n == 2 && s[0] == '.' && s[1] == '.')
            return 1;
        s += n;
        s += strspn(s, "/\\");
    }
    return 0;
}

const char *f16di_lua_check_path(lua_State *L, int idx, const char *what)
{
    size_t len = 0;
    const char *p = luaL_checklstring(L, idx, &len);
    if (strlen(p) != len)
        luaL_error(L,
                   "%s: file name '%s' is followed by a NUL byte: refused (the name would "
                   "be cut there)",
                   what, p);
    return p;
}

const char *f16di_lua_output_path(lua_State *L, const char *path, const char *what)
{
    const l_ctx *c = f16di_lua_ctx(L);
    int engine_output = (c->csv_path && strcmp(c->csv_path, path) == 0) ||
                        (c->json_path && strcmp(c->json_path, path) == 0);
    if (!c->sandbox || engine_output) {
        lua_pushstring(L, path);
        return lua_tostring(L, -1);
    }
    if (!*path)
        luaL_error(L, "%s: empty output path", what);
    if (path[0] == '/' || path[0] == '\\' || (path[0] && path[1] == ':'))
        luaL_error(L,
                   "%s: output path '%s' is absolute; in the sandbox outputs go under the "
                   "output directory (give a relative path)",
                   what, path);
    if (has_dotdot(path))
        luaL_error(L,
                   "%s: output path '%s' contains '..'; in the sandbox outputs stay under "
                   "the output directory",
                   what, path);
    if (c->outdir)
        lua_pushfstring(L, "%s/%s", c->outdir, path);
    else
        lua_pushstring(L, path);
    return lua_tostring(L, -1);
}

const char *f16di_lua_input_path(lua_State *L, const char *path, const char *what)
{
    const l_ctx *c = f16di_lua_ctx(L);
    struct stat sb;
    int relative = path[0] && path[0] != '/' && path[0] != '\\' && path[1] != ':';
    if (!c->sandbox || !c->outdir || !relative) {
        lua_pushstring(L, path);
        return lua_tostring(L, -1);
    }
    const char *in_out = lua_pushfstring(L, "%s/%s", c->outdir, path);
    if (stat(in_out, &sb) == 0)
        return in_out; /* what save_profile wrote there */
    lua_pop(L, 1);
    if (stat(path, &sb) != 0)
        f16di_lua_input_error(L, 1,
                              "%s: '%s' is neither in the output folder (%s/%s) nor in the "
                              "working directory",
                              what, path, c->outdir, path);
    lua_pushstring(L, path);
    return lua_tostring(L, -1);
}
