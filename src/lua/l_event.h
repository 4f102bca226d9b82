/*
 * l_event.h — damage events in Lua (l_event.c): the event constructors
 * and presets() of the module, event tables <-> f16d_event, and the profile
 * methods of a sim or host damage handle.
 */
#ifndef F16D_L_EVENT_H
#define F16D_L_EVENT_H

#include "l_kernel.h"

/* f16damage.section_loss{}, control_failure{}, engine_failure{},
 * structural_change{}, presets() */
extern const luaL_Reg f16di_lua_event_functions[];
/* sim:schedule, inject, preset, random_profile, load_profile,
 * save_profile, clear_profile, profile, events_fired */
extern const luaL_Reg f16di_lua_event_methods[];

/* Reads the event table at idx (raises naming the bad field). */
void f16di_lua_event_check(lua_State *L, int idx, f16d_event *out);
/* Pushes an event as a table {type=, t=, label=, ...}. */
void f16di_lua_event_push(lua_State *L, const f16d_event *ev);
/* Pushes a fired event, the one shape of sim:events_fired(), a run
 * summary's events and on_event's argument (and of the JSON summary's
 * events): {t_s = the logged time (the end of the step window it fired
 * in), type =, label =, change =, event = {the event, its t the time it
 * was scheduled for}}. */
void f16di_lua_fired_push(lua_State *L, const f16d_event_log_entry *e);

#endif
