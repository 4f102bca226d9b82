/*
 * l_callbacks.h — Lua code run at step boundaries (l_callbacks.c): the
 * methods when, on_step, on_event, control_logic, and the per-step work
 * the step loop (l_run.c) calls.
 */
#ifndef F16D_L_CALLBACKS_H
#define F16D_L_CALLBACKS_H

#include "l_kernel.h"

/* sim:when, sim:on_step, sim:on_event, sim:control_logic */
extern const luaL_Reg f16di_lua_callbacks_methods[];

/* Nonzero when per-step Lua work is registered (triggers, on_step or
 * on_event). */
int f16di_lua_callbacks_active(const l_sim *s);
/* Before a step: the triggers, then on_step (its commands applied). */
void f16di_lua_callbacks_before_step(lua_State *L, int sim_idx, l_sim *s);
/* After a step: on_event for the events it fired (the state view at the
 * step's end). */
void f16di_lua_callbacks_after_step(lua_State *L, l_sim *s);
/* sim:reset: every trigger armed again. */
void f16di_lua_callbacks_rearm(l_sim *s);

#endif
