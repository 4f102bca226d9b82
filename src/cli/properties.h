/*
 * properties.h — the property list (JSBSim-style paths with units) as the
 * Lua bindings publish it through sim:properties(), for describe and for
 * the REPL's tab completion.
 */
#ifndef F16D_CLI_PROPERTIES_H
#define F16D_CLI_PROPERTIES_H

struct cJSON;
struct lua_State;

/* [{path, unit, description, writable}] of a default sim; an empty array
 * if the engine cannot provide it. Never NULL unless out of memory. */
struct cJSON *cli_properties_json(void);

/* Pushes the list of property paths of a default sim as a Lua array onto
 * L's stack (call under lua_pcall; raises on failure). */
int cli_push_property_paths(struct lua_State *L);

#endif
