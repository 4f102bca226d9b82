/*
 * scenario_adapter.h — the one place the commands call the Lua engine
 * (include/f16damage_lua.h) to run a scenario file: engine settings from the
 * command line (seed, dt, until, --set, output paths), load, run,
 * collect the expectation outcomes, classify failures. Keeping it small
 * means an engine API change touches this file only.
 */
#ifndef F16D_CLI_SCENARIO_ADAPTER_H
#define F16D_CLI_SCENARIO_ADAPTER_H

#include <stddef.h>
#include <stdint.h>

#include "cli/options.h"
#include "f16damage_lua.h"

typedef struct scen_options {
    uint64_t seed;
    int seed_given;          /* else the engine's default seed */
    double dt_s, until_s;    /* 0 = the scenario's own */
    const cli_list *sets;    /* "name=value" items, may be NULL */
    const char *csv_path;    /* NULL = no CSV log */
    const char *json_path;   /* NULL = no JSON summary */
    int evaluate;            /* evaluate the expectations */
    /* budgets: the engine's defaults unless given (0 = unlimited) */
    uint64_t instruction_limit;
    int instructions_given;
    size_t memory_limit_bytes;
    int memory_given;
    const char *envelope_policy;  /* "warn"/"stop"/"ignore" over the scenario's, or NULL */
    const char *physics;          /* "seed"/"consistent" over the scenario's sims, or NULL */
    const char *ground_policy;    /* "stop"/"continue" over the scenario's sims, or NULL */
    f16d_warning_callback warn;   /* envelope warnings, one line each, or NULL */
    void *warn_user;
    const char *source_text;      /* run this text (named `path`) instead of reading the file */
} scen_options;

/* --instructions N and --memory-mb N (as parsed, seen flags) into opt;
 * --envelope POLICY checked. Returns 0, or prints the error for cmdname
 * and returns -1. */
int scen_limits_from_args(const char *cmdname, double instructions, int instr_seen,
                          double memory_mb, int mem_seen, const char *envelope,
                          scen_options *opt);

/* --ground POLICY checked into opt. Returns 0, or prints the error for
 * cmdname and returns -1. */
int scen_ground_from_arg(const char *cmdname, const char *ground, scen_options *opt);

typedef enum scen_kind {
    SCEN_OK = 0,        /* ran to the end (expectations may have failed) */
    SCEN_BAD_OPTION,    /* a --set item is malformed */
    SCEN_LOAD_ERROR,    /* unreadable file or syntax error */
    SCEN_NOT_SCENARIO,  /* the file returned no scenario table */
    SCEN_RUNTIME_ERROR, /* a Lua error while loading or running */
    SCEN_BUDGET,        /* instruction budget or memory limit exceeded */
    SCEN_INTERRUPTED,   /* Ctrl-C */
    SCEN_FAULT          /* the engine could not be created */
} scen_kind;

typedef struct scen_expect {
    char *name;
    int passed;
    char *message;
} scen_expect;

typedef struct scen_outcome {
    scen_kind kind;
    char *error;         /* message (with traceback) when kind != SCEN_OK */
    char *name;          /* the scenario's name, or "" */
    scen_expect *expects;
    size_t n_expects, n_failed;
    char **unused_params; /* --set names the scenario never read (after a complete run) */
    size_t n_unused_params;
} scen_outcome;

/* The engine of the scenario being run (for a SIGINT handler), or NULL. */
extern f16d_lua *volatile scen_current_engine;

/* Runs `path` with `opt`; fills `out` (free with scen_outcome_free). */
void scen_run_file(const char *path, const scen_options *opt, scen_outcome *out);
void scen_outcome_free(scen_outcome *out);

/* A short name of the kind ("ok", "load_error", "budget", ...). */
const char *scen_kind_name(scen_kind k);

/* Applies "name=value" items to an engine; prints nothing. Returns 0, or
 * -1 with *bad pointing at the malformed item. */
int scen_apply_sets(f16d_lua *eng, const cli_list *sets, const char **bad);

/* Installs a SIGINT handler that interrupts scen_current_engine (the first
 * Ctrl-C) and restores the default action (so a second one kills). */
void scen_install_sigint(void);
/* Nonzero once SIGINT was received. */
int scen_interrupted(void);

#endif
