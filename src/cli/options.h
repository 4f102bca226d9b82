/*
 * options.h — the option tables of the commands and their parser, so that
 * parsing, validation and `--help` come from one description per option
 * (docs/cli.md mirrors the generated help).
 *
 * Accepted forms: `--name value`, `--name=value`, flags `--name`; `--` ends
 * the options; `-` alone is a positional argument (stdin). Numbers must be
 * finite and use the whole argument. Repeatable options collect a list.
 */
#ifndef F16D_CLI_OPTIONS_H
#define F16D_CLI_OPTIONS_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

typedef enum cli_opt_kind {
    CLI_OPT_FLAG,   /* int *: set to 1 */
    CLI_OPT_STRING, /* const char **: points into argv */
    CLI_OPT_NUMBER, /* double *: finite */
    CLI_OPT_UINT,   /* uint64_t *: decimal, no sign */
    CLI_OPT_LIST    /* cli_list *: repeatable string */
} cli_opt_kind;

typedef struct cli_list {
    const char **items; /* points into argv; array owned (cli_list_free) */
    size_t n;
} cli_list;

typedef struct cli_opt {
    const char *name; /* "--altitude-m" */
    cli_opt_kind kind;
    const char *metavar; /* "M" (NULL for flags) */
    const char *help;    /* one line */
    void *dest;
    int *seen; /* optional: set to 1 when given */
} cli_opt;

typedef struct cli_command {
    const char *name;        /* "trim" */
    const char *usage;       /* "--altitude-m A --airspeed-mps V [options]" */
    const char *summary;     /* one line */
    const char *details;     /* paragraphs after the options, or NULL */
    const cli_opt *opts;     /* terminated by {NULL} */
    size_t min_pos, max_pos; /* positional argument count range */
} cli_command;

enum { CLI_PARSE_OK = 0, CLI_PARSE_HELP = -1 };

/* Parses argv[1..argc-1] (argv[0] is the command name). Positional
 * arguments are gathered into *pos (array owned by the caller, free()).
 * Returns CLI_PARSE_OK, CLI_PARSE_HELP (help printed: exit 0), or the exit
 * code 2 after printing the error. */
int cli_parse(const cli_command *cmd, int argc, char **argv, char ***pos, size_t *n_pos);

void cli_print_help(const cli_command *cmd, FILE *fp);
void cli_list_free(cli_list *l);

/* Largest shard count N of --shard K/N (and of a report). */
#define CLI_MAX_SHARDS 1000000u
/* Parses "K/N" (1 <= K <= N <= CLI_MAX_SHARDS). Returns 0 on success. */
int cli_parse_shard(const char *s, unsigned *k, unsigned *n);

#endif
