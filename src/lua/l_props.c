/*
 * l_props.c — the property tree, JSBSim style: paths with units in their
 * names (aero/alpha-rad, velocities/p-rad_sec, fcs/aileron-cmd-rad,
 * damage/section/left_tip/loss ...). Each sim resolves every path once, at
 * creation, to a getter reference (group + struct offset or index) and a
 * Lua table path -> id; a read is then one table lookup and a load from a
 * per-step cache (state, commands, outputs, mass, geometry). Methods:
 * sim:get, sim:set, sim:property (a resolved handle for hot loops),
 * sim:properties (the listing with units). Also the state view passed to
 * callbacks: state.alpha_rad, state["aero/alpha-rad"], state.t (one view
 * per sim, with the sim's own metatable of closures).
 */
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "l_internal.h"

#define ST(f) offsetof(f16d_state, f)
#define CT(f) offsetof(f16d_controls, f)
#define OU(f) offsetof(f16d_outputs, f)
#define MA(f) offsetof(f16d_mass_properties, f)
#define GE(f) offsetof(f16d_geometry, f)
#define D1 sizeof(double)
#define ELEV_OFFSET ((size_t)-1) /* fcs/elevator-cmd-rad: both stab halves */

/* The static part of the tree; damage/section/<name>/loss and
 * damage/surface/<name>/mode are added per aircraft. */
static const l_prop_def defs[] = {
    {"sim/time-sec", "s", "simulation time", LP_TIME, 0, 0},
    {"velocities/vt-mps", "m/s", "true airspeed", LP_STATE, ST(airspeed_mps), 1},
    {"aero/alpha-rad", "rad", "angle of attack", LP_STATE, ST(alpha_rad), 1},
    {"aero/beta-rad", "rad", "sideslip angle", LP_STATE, ST(beta_rad), 1},
    {"attitude/phi-rad", "rad", "bank angle", LP_STATE, ST(phi_rad), 1},
    {"attitude/theta-rad", "rad", "pitch angle", LP_STATE, ST(theta_rad), 1},
    {"attitude/psi-rad", "rad", "heading", LP_STATE, ST(psi_rad), 1},
    {"velocities/p-rad_sec", "rad/s", "body roll rate", LP_STATE, ST(p_rps), 1},
    {"velocities/q-rad_sec", "rad/s", "body pitch rate", LP_STATE, ST(q_rps), 1},
    {"velocities/r-rad_sec", "rad/s", "body yaw rate", LP_STATE, ST(r_rps), 1},
    {"position/north-m", "m", "north position", LP_STATE, ST(north_m), 1},
    {"position/east-m", "m", "east position", LP_STATE, ST(east_m), 1},
    {"position/h-m", "m", "altitude", LP_STATE, ST(altitude_m), 1},
    {"propulsion/power-pct", "%", "engine power level", LP_STATE, ST(power_pct), 1},
    {"fcs/stab-left-pos-rad", "rad", "left stabilator position", LP_STATE, ST(stab_left_rad), 1},
    {"fcs/stab-right-pos-rad", "rad", "right stabilator position", LP_STATE, ST(stab_right_rad), 1},
    {"fcs/aileron-pos-rad", "rad", "aileron position", LP_STATE, ST(aileron_rad), 1},
    {"fcs/rudder-pos-rad", "rad", "rudder position", LP_STATE, ST(rudder_rad), 1},
    {"fcs/throttle-cmd-norm", "1", "throttle command [0,1]", LP_CMD, CT(throttle), 1},
    {"fcs/elevator-cmd-rad", "rad", "both stab halves command (mean)", LP_CMD, ELEV_OFFSET, 1},
    {"fcs/stab-left-cmd-rad", "rad", "left stabilator command", LP_CMD, CT(stab_left_rad), 1},
    {"fcs/stab-right-cmd-rad", "rad", "right stabilator command", LP_CMD, CT(stab_right_rad), 1},
    {"fcs/aileron-cmd-rad", "rad", "aileron command", LP_CMD, CT(aileron_rad), 1},
    {"fcs/rudder-cmd-rad", "rad", "rudder command", LP_CMD, CT(rudder_rad), 1},
    {"fcs/throttle-eff-norm", "1", "effective throttle (last step)", LP_EFF, CT(throttle), 0},
    {"fcs/stab-left-eff-rad", "rad", "effective left stab command", LP_EFF, CT(stab_left_rad), 0},
    {"fcs/stab-right-eff-rad", "rad", "effective right stab command", LP_EFF, CT(stab_right_rad), 0},
    {"fcs/aileron-eff-rad", "rad", "effective aileron command", LP_EFF, CT(aileron_rad), 0},
    {"fcs/rudder-eff-rad", "rad", "effective rudder command", LP_EFF, CT(rudder_rad), 0},
    {"velocities/mach", "1", "Mach number", LP_OUT, OU(mach), 0},
    {"aero/qbar-Pa", "Pa", "dynamic pressure", LP_OUT, OU(qbar_Pa), 0},
    {"propulsion/thrust-N", "N", "effective thrust", LP_OUT, OU(thrust_N), 0},
    {"propulsion/thrust-base-N", "N", "undamaged engine thrust", LP_OUT, OU(thrust_base_N), 0},
    {"forces/fbx-N", "N", "body x force (aero + thrust)", LP_OUT, OU(force_body_N), 0},
    {"forces/fby-N", "N", "body y force", LP_OUT, OU(force_body_N) + D1, 0},
    {"forces/fbz-N", "N", "body z force", LP_OUT, OU(force_body_N) + 2 * D1, 0},
    {"moments/l-Nm", "N*m", "rolling moment about the CG", LP_OUT, OU(moment_body_Nm), 0},
    {"moments/m-Nm", "N*m", "pitching moment about the CG", LP_OUT, OU(moment_body_Nm) + D1, 0},
    {"moments/n-Nm", "N*m", "yawing moment about the CG", LP_OUT, OU(moment_body_Nm) + 2 * D1, 0},
    {"aero/coefficient/CX", "1", "body x force coefficient", LP_OUT, OU(CX), 0},
    {"aero/coefficient/CY", "1", "body y force coefficient", LP_OUT, OU(CY), 0},
    {"aero/coefficient/CZ", "1", "body z force coefficient", LP_OUT, OU(CZ), 0},
    {"aero/coefficient/Cl", "1", "rolling moment coefficient", LP_OUT, OU(Cl), 0},
    {"aero/coefficient/Cm", "1", "pitching moment coefficient", LP_OUT, OU(Cm), 0},
    {"aero/coefficient/Cn", "1", "yawing moment coefficient", LP_OUT, OU(Cn), 0},
    {"aero/delta/Cy", "1", "damage delta: normal force (up)", LP_OUT, OU(deltas.Cy), 0},
    {"aero/delta/Cx", "1", "damage delta: axial force (aft)", LP_OUT, OU(deltas.Cx), 0},
    {"aero/delta/Cz", "1", "damage delta: side force (right)", LP_OUT, OU(deltas.Cz), 0},
    {"aero/delta/Mx", "1", "damage delta: rolling moment", LP_OUT, OU(deltas.Mx), 0},
    {"aero/delta/My", "1", "damage delta: pitching moment", LP_OUT, OU(deltas.My), 0},
    {"aero/delta/Mz", "1", "damage delta: yawing moment", LP_OUT, OU(deltas.Mz), 0},
    {"accelerations/nz-g", "g", "normal load factor (up)", LP_OUT, OU(nz_g), 0},
    {"inertia/mass-kg", "kg", "mass", LP_MASS, MA(mass_kg), 0},
    {"inertia/cg-x-m", "m", "CG x from the healthy CG", LP_MASS, MA(cg_m), 0},
    {"inertia/cg-y-m", "m", "CG y from the healthy CG", LP_MASS, MA(cg_m) + D1, 0},
    {"inertia/cg-z-m", "m", "CG z from the healthy CG", LP_MASS, MA(cg_m) + 2 * D1, 0},
    {"inertia/ixx-kgm2", "kg*m^2", "Jxx about the CG", LP_MASS, MA(inertia_kgm2), 0},
    {"inertia/iyy-kgm2", "kg*m^2", "Jyy", LP_MASS, MA(inertia_kgm2) + D1, 0},
    {"inertia/izz-kgm2", "kg*m^2", "Jzz", LP_MASS, MA(inertia_kgm2) + 2 * D1, 0},
    {"inertia/ixy-kgm2", "kg*m^2", "Jxy (+integral xy dm)", LP_MASS, MA(inertia_kgm2) + 3 * D1, 0},
    {"inertia/ixz-kgm2", "kg*m^2", "Jxz", LP_MASS, MA(inertia_kgm2) + 4 * D1, 0},
    {"inertia/iyz-kgm2", "kg*m^2", "Jyz", LP_MASS, MA(inertia_kgm2) + 5 * D1, 0},
    {"metrics/Sw-m2", "m^2", "wing area used by the plant", LP_GEOM, GE(S_m2), 0},
    {"metrics/bw-m", "m", "span used by the plant", LP_GEOM, GE(b_m), 0},
    {"metrics/cbarw-m", "m", "MAC used by the plant", LP_GEOM, GE(cbar_m), 0},
    {"metrics/sections-Sw-m2", "m^2", "surviving section wing area", LP_GEOM, GE(sections_S_m2), 0},
    {"metrics/sections-bw-m", "m", "surviving section span", LP_GEOM, GE(sections_b_m), 0},
    {"metrics/sections-cbarw-m", "m", "surviving section MAC", LP_GEOM, GE(sections_cbar_m), 0},
    {"damage/engine/thrust-factor", "1", "engine thrust factor tau", LP_ENGINE, 0, 0},
    {"damage/engine/hard-failure", "1", "1 after a hard engine failure", LP_ENGINE, 1, 0},
};
#define N_DEFS (sizeof defs / sizeof defs[0])

static const l_prop_def section_def = {"damage/section/%s/loss", "1",
                                       "loss fraction of a section (set: apply a loss now)",
                                       LP_SECTION, 0, 1};
static const l_prop_def surface_def = {"damage/surface/%s/mode", "1",
                                       "failure mode (0 healthy 1 jam 2 eff 3 lost 4 free)",
                                       LP_SURFACE, 0, 0};
static const char *const surfaces[] = {"stab_left", "stab_right", "aileron_left",
                                       "aileron_right", "rudder"};
#define N_SURFACES 5

/* Short names of the state view (state.alpha_rad) -> the static def index. */
static const struct { const char *alias; const char *path; } aliases[] = {
    {"t", "sim/time-sec"},          {"airspeed_mps", "velocities/vt-mps"},
    {"alpha_rad", "aero/alpha-rad"}, {"beta_rad", "aero/beta-rad"},
    {"phi_rad", "attitude/phi-rad"}, {"theta_rad", "attitude/theta-rad"},
    {"psi_rad", "attitude/psi-rad"}, {"p_rps", "velocities/p-rad_sec"},
    {"q_rps", "velocities/q-rad_sec"}, {"r_rps", "velocities/r-rad_sec"},
    {"north_m", "position/north-m"}, {"east_m", "position/east-m"},
    {"altitude_m", "position/h-m"},  {"power_pct", "propulsion/power-pct"},
    {"stab_left_rad", "fcs/stab-left-pos-rad"}, {"stab_right_rad", "fcs/stab-right-pos-rad"},
    {"aileron_rad", "fcs/aileron-pos-rad"}, {"rudder_rad", "fcs/rudder-pos-rad"},
};

void l_prop_name(const l_prop_ref *ref, const f16d_damage *d, char *buf, size_t n)
{
    if (ref->def->group == LP_SECTION) {
        f16d_section_info si;
        if (f16d_aircraft_section(f16d_damage_aircraft(d), ref->index, &si) != F16D_OK)
            si.name[0] = 0;
        snprintf(buf, n, "damage/section/%s/loss", si.name);
    } else if (ref->def->group == LP_SURFACE) {
        snprintf(buf, n, "damage/surface/%s/mode", surfaces[ref->index]);
    } else {
        snprintf(buf, n, "%s", ref->def->path);
    }
}

/* Builds s->props and the lookup table (uservalue 1 of the sim on top). */
void l_props_init(lua_State *L, l_sim *s)
{
    const f16d_aircraft *ac = f16d_damage_aircraft(s->damage);
    size_t n_sec = ac ? f16d_aircraft_section_count(ac) : 0;
    size_t n = N_DEFS + n_sec + N_SURFACES, k = 0;
    s->props = (l_prop_ref *)calloc(n, sizeof *s->props);
    if (!s->props)
        luaL_error(L, "not enough memory");
    lua_createtable(L, 0, (int)(n + sizeof aliases / sizeof aliases[0]));
    for (size_t i = 0; i < N_DEFS; i++, k++)
        s->props[k].def = &defs[i];
    /* The section names, resolved once: the loss getter runs every sample. */
    s->sec_names = n_sec ? (char (*)[F16D_NAME_MAX])calloc(n_sec, F16D_NAME_MAX) : NULL;
    if (n_sec && !s->sec_names)
        luaL_error(L, "not enough memory");
    s->n_sec = n_sec;
    for (size_t i = 0; i < n_sec; i++, k++) {
        f16d_section_info si;
        if (f16d_aircraft_section(ac, i, &si) == F16D_OK)
            memcpy(s->sec_names[i], si.name, sizeof si.name);
        s->props[k].def = &section_def;
        s->props[k].index = i;
    }
    for (size_t i = 0; i < N_SURFACES; i++, k++) {
        s->props[k].def = &surface_def;
        s->props[k].index = i;
    }
    s->n_props = k;
    for (size_t i = 0; i < k; i++) {
        char name[128];
        l_prop_name(&s->props[i], s->damage, name, sizeof name);
        lua_pushinteger(L, (lua_Integer)i);
        lua_setfield(L, -2, name);
    }
    for (size_t i = 0; i < sizeof aliases / sizeof aliases[0]; i++) {
        lua_getfield(L, -1, aliases[i].path);
        lua_setfield(L, -2, aliases[i].alias);
    }
    lua_setiuservalue(L, -2, 1);
}

int l_props_lookup(lua_State *L, int sim_idx, int key_idx)
{
    int id = -1;
    key_idx = lua_absindex(L, key_idx);
    lua_getiuservalue(L, sim_idx, 1);
    lua_pushvalue(L, key_idx);
    if (lua_rawget(L, -2) == LUA_TNUMBER)
        id = (int)lua_tointeger(L, -1);
    lua_pop(L, 2);
    return id;
}

static int resolve(lua_State *L, int sim_idx, int key_idx)
{
    int id = l_props_lookup(L, sim_idx, key_idx);
    if (id < 0)
        luaL_error(L, "unknown property '%s' (sim:properties() lists them)",
                   lua_tostring(L, key_idx) ? lua_tostring(L, key_idx) : luaL_typename(L, key_idx));
    return id;
}

/* ---------------------------------------------------------- get / set */
static double load(const void *base, size_t off)
{
    double v;
    memcpy(&v, (const char *)base + off, sizeof v);
    return v;
}

static void need_plant(lua_State *L, l_sim *s, const l_prop_ref *ref)
{
    if (!s->sim) {
        luaL_error(L, "property '%s' not available on a host damage handle", ref->def->path);
    }
}

double l_prop_get(lua_State *L, l_sim *s, const l_prop_ref *ref)
{
    const l_prop_def *d = ref->def;
    switch (d->group) {
    case LP_TIME:
        return l_sim_time(s);
    case LP_STATE:
        l_sim_refresh_state(s);
        return load(&s->state, d->offset);
    case LP_CMD:
        need_plant(L, s, ref);
        l_sim_refresh_controls(s, 0);
        if (d->offset == ELEV_OFFSET)
            return 0.5 * (s->cmd.stab_left_rad + s->cmd.stab_right_rad);
        return load(&s->cmd, d->offset);
    case LP_EFF:
        need_plant(L, s, ref);
        l_sim_refresh_controls(s, 1);
        return load(&s->eff, d->offset);
    case LP_OUT: {
        need_plant(L, s, ref);
        uint64_t n = f16d_sim_step_count(s->sim);
        if (!s->out_ok || s->out_stamp != n) {
            if (f16d_sim_outputs(s->sim, &s->out) != F16D_OK)
                return (double)NAN;
            s->out_ok = 1;
            s->out_stamp = n;
        }
        return load(&s->out, d->offset);
    }
    case LP_MASS:
    case LP_GEOM: {
        uint64_t v = f16d_damage_recompute_count(s->damage);
        if (!s->mass_ok || s->mass_stamp != v) {
            f16d_sim_config cfg;
            f16d_reference_geometry mode = F16D_REFGEOM_EFFECTIVE;
            if (s->sim && f16d_sim_config_get(s->sim, &cfg) == F16D_OK)
                mode = cfg.reference_geometry;
            f16d_damage_mass_properties(s->damage, &s->mass);
            f16d_damage_geometry(s->damage, mode, &s->geom);
            s->mass_ok = 1;
            s->mass_stamp = v;
        }
        return d->group == LP_MASS ? load(&s->mass, d->offset) : load(&s->geom, d->offset);
    }
    case LP_ENGINE: {
        f16d_engine_state e = {1.0, 0};
        f16d_damage_engine(s->damage, &e);
        return d->offset ? (double)e.hard_failure : e.thrust_factor;
    }
    case LP_SECTION: {
        double f = (double)NAN;
        if (ref->index < s->n_sec)
            f16d_damage_section_loss(s->damage, s->sec_names[ref->index], &f);
        return f;
    }
    case LP_SURFACE: {
        size_t n = f16d_damage_control_failure_count(s->damage);
        for (size_t i = 0; i < n; i++) {
            f16d_control_failure_info ci;
            if (f16d_damage_control_failure(s->damage, i, &ci) == F16D_OK &&
                strcmp(ci.surface, surfaces[ref->index]) == 0)
                return (double)ci.mode;
        }
        return 0.0;
    }
    }
    return (double)NAN;
}

static void store(void *base, size_t off, double v)
{
    memcpy((char *)base + off, &v, sizeof v);
}

void l_prop_set(lua_State *L, l_sim *s, const l_prop_ref *ref, double v)
{
    const l_prop_def *d = ref->def;
    f16d_status st = F16D_OK;
    if (!d->writable)
        luaL_error(L, "property '%s' is read-only", d->path);
    if (!isfinite(v))
        luaL_error(L, "property '%s': finite value expected", d->path);
    if (d->group == LP_SECTION) {
        f16d_event ev;
        memset(&ev, 0, sizeof ev);
        ev.type = F16D_EVENT_SECTION_LOSS;
        l_prop_name(ref, s->damage, ev.label, sizeof ev.label);
        if (ref->index < s->n_sec)
            memcpy(ev.section_loss.section, s->sec_names[ref->index], F16D_NAME_MAX);
        ev.section_loss.loss_fraction = v;
        ev.trigger_time_s = l_sim_time(s);
        if (l_sim_healthy_run(L))
            return;
        l_damage_raise(L, s, f16d_damage_apply(s->damage, &ev, ev.trigger_time_s), "set");
        s->mass_ok = s->out_ok = 0;
        l_view_sync(L, s);
        return;
    }
    need_plant(L, s, ref);
    l_sim_refresh_state(s);
    l_sim_refresh_controls(s, 0);
    if (d->group == LP_STATE) {
        f16d_state x = s->state;
        store(&x, d->offset, v);
        st = f16d_sim_set_state(s->sim, &x);
        if (st == F16D_OK)
            s->state = x;
    } else {
        f16d_controls c = s->cmd;
        if (d->offset == ELEV_OFFSET)
            c.stab_left_rad = c.stab_right_rad = v;
        else
            store(&c, d->offset, v);
        st = f16d_sim_set_controls(s->sim, &c);
        if (st == F16D_OK)
            s->cmd = c;
    }
    s->out_ok = 0;
    l_sim_raise(L, s, st, "set");
    l_view_sync(L, s);
}

/* ---------------------------------------------------------- methods */
static int m_get(lua_State *L)
{
    l_sim *s = l_sim_check(L, 1);
    luaL_checktype(L, 2, LUA_TSTRING);
    int id = resolve(L, 1, 2);
    lua_pushnumber(L, l_prop_get(L, s, &s->props[id]));
    return 1;
}

static int m_set(lua_State *L)
{
    l_sim *s = l_sim_check(L, 1);
    luaL_checktype(L, 2, LUA_TSTRING);
    lua_Number v = luaL_checknumber(L, 3);
    int id = resolve(L, 1, 2);
    l_prop_set(L, s, &s->props[id], v);
    return 0;
}

static int m_properties(lua_State *L)
{
    l_sim *s = l_sim_check(L, 1);
    lua_createtable(L, (int)s->n_props, 0);
    for (size_t i = 0; i < s->n_props; i++) {
        char name[128];
        l_prop_name(&s->props[i], s->damage, name, sizeof name);
        lua_createtable(L, 0, 4);
        lua_pushstring(L, name);
        lua_setfield(L, -2, "path");
        lua_pushstring(L, s->props[i].def->unit);
        lua_setfield(L, -2, "unit");
        lua_pushstring(L, s->props[i].def->desc);
        lua_setfield(L, -2, "desc");
        lua_pushboolean(L, s->props[i].def->writable);
        lua_setfield(L, -2, "writable");
        lua_rawseti(L, -2, (lua_Integer)i + 1);
    }
    return 1;
}

/* ---------------------------------------------------------- handles */
typedef struct l_prop_handle {
    l_sim *s;
    int id;
} l_prop_handle;

static l_prop_handle *check_handle(lua_State *L)
{
    l_prop_handle *h = (l_prop_handle *)luaL_checkudata(L, 1, L_PROP_MT);
    if (h->s->closed)
        luaL_error(L, "property handle: its sim is closed");
    return h;
}

/* sim:property(path) -> handle with h:get(), h:set(v), h() == h:get(). */
static int m_property(lua_State *L)
{
    l_sim *s = l_sim_check(L, 1);
    luaL_checktype(L, 2, LUA_TSTRING);
    int id = resolve(L, 1, 2);
    l_prop_handle *h = (l_prop_handle *)lua_newuserdatauv(L, sizeof *h, 1);
    h->s = s;
    h->id = id;
    lua_pushvalue(L, 1);
    lua_setiuservalue(L, -2, 1); /* keeps the sim alive */
    luaL_setmetatable(L, L_PROP_MT);
    return 1;
}

static int h_get(lua_State *L)
{
    l_prop_handle *h = check_handle(L);
    lua_pushnumber(L, l_prop_get(L, h->s, &h->s->props[h->id]));
    return 1;
}

static int h_set(lua_State *L)
{
    l_prop_handle *h = check_handle(L);
    lua_Number v = luaL_checknumber(L, 2);
    l_prop_set(L, h->s, &h->s->props[h->id], v);
    return 0;
}

static int h_tostring(lua_State *L)
{
    l_prop_handle *h = check_handle(L);
    char name[128];
    l_prop_name(&h->s->props[h->id], h->s->damage, name, sizeof name);
    lua_pushfstring(L, "f16damage.property %s [%s]", name, h->s->props[h->id].def->unit);
    return 1;
}

/* ---------------------------------------------------------- state view */
/* Each sim has one view, made on first use and kept as its uservalue 2: an
 * empty userdata whose protected metatable has
 *   __index    = the sim's value cache C (a table, so the VM itself looks a
 *                read up: no C call for a property read before),
 *   __newindex = a closure over the sim's path -> id table and the sim
 *                userdata (which it keeps alive).
 * C's own __index (a miss: a property not read yet) resolves the path,
 * computes the value, stores it in C and adds the path to the hot list.
 * The hot values are refreshed whenever the view is handed to a callback
 * after a step, an event or a change made from outside the callback
 * (l_stateview_push), and at once after a change made from Lua (set,
 * set_state, set_controls, trim, reset, view writes), so a read always
 * sees the current value. C lives in the registry (view_cache_ref) and
 * refers to the sim by a light pointer; release() empties it. */
static l_sim *closure_sim(lua_State *L)
{
    l_sim *s = (l_sim *)lua_touserdata(L, lua_upvalueindex(2));
    if (!s || s->closed || !s->damage)
        luaL_error(L, "sim is closed");
    s->L = L;
    return s;
}

static int closure_id(lua_State *L)
{
    lua_pushvalue(L, 2);
    if (lua_rawget(L, lua_upvalueindex(1)) != LUA_TNUMBER)
        luaL_error(L, "unknown property '%s' (sim:properties() lists them)",
                   lua_type(L, 2) == LUA_TSTRING ? lua_tostring(L, 2) : luaL_typename(L, 2));
    int id = (int)lua_tointeger(L, -1);
    lua_pop(L, 1);
    return id;
}

static uint64_t view_step(const l_sim *s)
{
    return s->sim ? f16d_sim_step_count(s->sim) : 0;
}

void l_view_sync(lua_State *L, l_sim *s)
{
    if (s->view_cache_ref == LUA_NOREF || s->closed)
        return;
    s->view_stamp = view_step(s);
    s->view_dmg_stamp = f16d_damage_recompute_count(s->damage);
    s->view_dirty = 0;
    if (s->n_hot == 0)
        return;
    luaL_checkstack(L, 6, "state view");
    lua_rawgeti(L, LUA_REGISTRYINDEX, s->view_cache_ref);
    lua_rawgeti(L, LUA_REGISTRYINDEX, s->view_keys_ref);
    for (size_t i = 0; i < s->n_hot; i++) {
        lua_rawgeti(L, -1, (lua_Integer)i + 1);
        lua_pushnumber(L, l_prop_get(L, s, &s->props[s->hot_ids[i]]));
        lua_rawset(L, -4);
    }
    lua_pop(L, 2);
}

void l_view_release(lua_State *L, l_sim *s)
{
    if (s->view_cache_ref != LUA_NOREF && s->n_hot) {
        /* empty the cache: a view kept past close then misses and raises */
        lua_rawgeti(L, LUA_REGISTRYINDEX, s->view_cache_ref);
        lua_rawgeti(L, LUA_REGISTRYINDEX, s->view_keys_ref);
        for (size_t i = 0; i < s->n_hot; i++) {
            lua_rawgeti(L, -1, (lua_Integer)i + 1);
            lua_pushnil(L);
            lua_rawset(L, -4);
        }
        lua_pop(L, 2);
    }
    luaL_unref(L, LUA_REGISTRYINDEX, s->view_cache_ref);
    luaL_unref(L, LUA_REGISTRYINDEX, s->view_keys_ref);
    s->view_cache_ref = s->view_keys_ref = LUA_NOREF;
    free(s->hot_ids);
    free(s->hot_flag);
    s->hot_ids = NULL;
    s->hot_flag = NULL;
    s->n_hot = s->cap_hot = 0;
}

/* C.__index(C, key): a property read for the first time. */
static int c_miss(lua_State *L)
{
    l_sim *s = closure_sim(L);
    int id = closure_id(L);
    double v = l_prop_get(L, s, &s->props[id]);
    if (!s->hot_flag[id]) {
        if (s->n_hot == s->cap_hot) {
            size_t cap = s->cap_hot ? 2 * s->cap_hot : 16;
            int *p = (int *)realloc(s->hot_ids, cap * sizeof *p);
            if (!p)
                return luaL_error(L, "state view: not enough memory");
            s->hot_ids = p;
            s->cap_hot = cap;
        }
        lua_rawgeti(L, LUA_REGISTRYINDEX, s->view_keys_ref);
        lua_pushvalue(L, 2);
        lua_rawseti(L, -2, (lua_Integer)s->n_hot + 1);
        lua_pop(L, 1);
        s->hot_ids[s->n_hot++] = id;
        s->hot_flag[id] = 1;
    }
    lua_pushvalue(L, 2);
    lua_pushnumber(L, v);
    lua_rawset(L, 1);
    lua_pushnumber(L, v);
    return 1;
}

static int v_newindex(lua_State *L)
{
    l_sim *s = closure_sim(L);
    lua_Number v = luaL_checknumber(L, 3);
    int id = closure_id(L);
    l_prop_set(L, s, &s->props[id], v);
    return 0;
}

static int v_tostring(lua_State *L)
{
    l_sim *s = closure_sim(L);
    lua_pushfstring(L, "f16damage.state t=%f", l_sim_time(s));
    return 1;
}

static void make_view(lua_State *L, int sim_idx, l_sim *s)
{
    s->hot_flag = (unsigned char *)calloc(s->n_props ? s->n_props : 1, 1);
    if (!s->hot_flag)
        luaL_error(L, "state view: not enough memory");
    lua_newtable(L); /* the hot keys, in hot_ids order */
    s->view_keys_ref = luaL_ref(L, LUA_REGISTRYINDEX);
    lua_newtable(L); /* C */
    lua_createtable(L, 0, 1);
    lua_getiuservalue(L, sim_idx, 1); /* path -> id */
    lua_pushlightuserdata(L, s);
    lua_pushcclosure(L, c_miss, 2);
    lua_setfield(L, -2, "__index");
    lua_setmetatable(L, -2);
    lua_pushvalue(L, -1);
    s->view_cache_ref = luaL_ref(L, LUA_REGISTRYINDEX);
    /* C on top; the view */
    lua_newuserdatauv(L, 1, 0);
    lua_createtable(L, 0, 5);
    lua_pushvalue(L, -3);
    lua_setfield(L, -2, "__index");
    lua_getiuservalue(L, sim_idx, 1);
    lua_pushvalue(L, sim_idx);
    lua_pushcclosure(L, v_newindex, 2);
    lua_setfield(L, -2, "__newindex");
    lua_getiuservalue(L, sim_idx, 1);
    lua_pushvalue(L, sim_idx);
    lua_pushcclosure(L, v_tostring, 2);
    lua_setfield(L, -2, "__tostring");
    lua_pushboolean(L, 0);
    lua_setfield(L, -2, "__metatable");
    lua_pushliteral(L, L_STATEVIEW_MT);
    lua_setfield(L, -2, "__name");
    lua_setmetatable(L, -2);
    lua_remove(L, -2); /* C */
    lua_pushvalue(L, -1);
    lua_setiuservalue(L, sim_idx, 2);
    l_view_sync(L, s);
}

int l_stateview_push(lua_State *L, int sim_idx)
{
    sim_idx = lua_absindex(L, sim_idx);
    l_sim *s = (l_sim *)lua_touserdata(L, sim_idx);
    if (lua_getiuservalue(L, sim_idx, 2) != LUA_TUSERDATA) {
        lua_pop(L, 1);
        make_view(L, sim_idx, s);
        return 1;
    }
    if (s->view_dirty || s->view_stamp != view_step(s) ||
        s->view_dmg_stamp != f16d_damage_recompute_count(s->damage))
        l_view_sync(L, s);
    return 1;
}

void l_props_methods(lua_State *L)
{
    static const luaL_Reg m[] = {{"get", m_get},
                                 {"set", m_set},
                                 {"property", m_property},
                                 {"properties", m_properties},
                                 {NULL, NULL}};
    luaL_setfuncs(L, m, 0);
}

void l_props_register(lua_State *L)
{
    static const luaL_Reg hm[] = {{"get", h_get}, {"set", h_set}, {NULL, NULL}};
    luaL_newmetatable(L, L_PROP_MT);
    lua_newtable(L);
    luaL_setfuncs(L, hm, 0);
    lua_setfield(L, -2, "__index");
    lua_pushcfunction(L, h_get);
    lua_setfield(L, -2, "__call");
    lua_pushcfunction(L, h_tostring);
    lua_setfield(L, -2, "__tostring");
    lua_pop(L, 1);
}
