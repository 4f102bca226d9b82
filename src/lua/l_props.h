/*
 * l_props.h — properties in Lua (l_props.c): the core's property tree by
 * path (sim:get, sim:set, sim:property, sim:properties) and the state view
 * the callbacks receive.
 */
#ifndef F16D_L_PROPS_H
#define F16D_L_PROPS_H

#include "l_kernel.h"

/* sim:get, sim:set, sim:property, sim:properties */
extern const luaL_Reg f16di_lua_props_methods[];
/* The metatable of property handles (module.c registers it). */
void f16di_lua_props_register(lua_State *L);

/* The id of the path (a string) at key_idx for the sim at sim_idx, or -1;
 * a state view's short names (alpha_rad, t ...) are found too. */
int f16di_lua_prop_lookup(lua_State *L, int sim_idx, int key_idx);
/* Pushes (and returns) the property path or state key nearest to the
 * misspelt `name`, or pushes nil and returns NULL. */
const char *f16di_lua_prop_nearest(lua_State *L, l_sim *s, const char *name);
/* internal.property(sim, name) -> the canonical path of a path or a state
 * key (phi_rad -> attitude/phi-rad), or nil and the nearest name (or nil). */
int f16di_lua_prop_canonical(lua_State *L);
/* Pushes the table of the state keys: alias -> property path. */
void f16di_lua_push_aliases(lua_State *L);
/* A property's value (raises for a plant property of a host handle). */
double f16di_lua_prop_get(lua_State *L, l_sim *s, int id);
/* Sets it (raises with the library's message when refused). */
void f16di_lua_prop_set(lua_State *L, l_sim *s, int id, double v);
/* Pushes the sim's state view (at sim_idx), its values current. */
void f16di_lua_view_push(lua_State *L, int sim_idx);

#endif
