/*
 * l_run.h — stepping and runs in Lua (l_run.c): sim:step, sim:run, and the
 * step loop they share.
 */
#ifndef F16D_L_RUN_H
#define F16D_L_RUN_H

#include "l_kernel.h"

/* sim:step, sim:run */
extern const luaL_Reg f16di_lua_run_methods[];
/* The metatable of a run's to-be-closed writer (module.c registers it). */
void f16di_lua_run_register(lua_State *L);

/* n steps of the sim at sim_idx, the Lua callbacks before (on_step,
 * triggers) and after (on_event) each step when there are any (else whole
 * blocks of C steps, checking the interrupt flag between blocks). Raises
 * on a failed step; returns 1 when a step reached the ground (ground
 * policy "stop": the steps end there), else 0. */
int f16di_lua_advance(lua_State *L, int sim_idx, l_sim *s, uint64_t n_steps);

#endif
