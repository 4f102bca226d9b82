/*
 * options.c — option parsing and help text from the tables in options.h.
 * Errors name the command, the option and the offending value, and point
 * at `--help`; they always mean exit code 2.
 */
#include "cli/options.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cli/cli.h"

static const cli_opt *find_opt(const cli_command *cmd, const char *name, size_t len)
{
    for (const cli_opt *o = cmd->opts; o && o->name; o++)
        if (strlen(o->name) == len && strncmp(o->name, name, len) == 0)
            return o;
    return NULL;
}

static int usage_error(const cli_command *cmd)
{
    fprintf(stderr, "Try 'f16damage %s --help'.\n", cmd->name);
    return CLI_USAGE;
}

static int store(const cli_command *cmd, const cli_opt *o, const char *val)
{
    char *end = NULL;
    switch (o->kind) {
    case CLI_OPT_FLAG:
        *(int *)o->dest = 1;
        break;
    case CLI_OPT_STRING:
        *(const char **)o->dest = val;
        break;
    case CLI_OPT_NUMBER: {
        errno = 0;
        double v = strtod(val, &end);
        if (end == val || *end != '\0' || isnan(v) || (isinf(v) && errno != ERANGE)) {
            cli_error(cmd->name, "%s: expected a finite number, got '%s'", o->name, val);
            return usage_error(cmd);
        }
        /* ERANGE: beyond a double (inf), or below the smallest one (0);
         * a denormal (1e-310) is a finite number and is taken */
        if (errno == ERANGE && (isinf(v) || v == 0.0)) {
            cli_error(cmd->name, "%s: '%s' is out of the range of a double (it would be %s)",
                      o->name, val, isinf(v) ? "infinite" : "0");
            return usage_error(cmd);
        }
        *(double *)o->dest = v;
        break;
    }
    case CLI_OPT_UINT: {
        errno = 0;
        unsigned long long v = strtoull(val, &end, 10);
        if (end == val || *end != '\0' || errno == ERANGE || val[0] == '-' || val[0] == '+') {
            cli_error(cmd->name, "%s: expected a non-negative integer, got '%s'", o->name, val);
            return usage_error(cmd);
        }
        *(uint64_t *)o->dest = (uint64_t)v;
        break;
    }
    case CLI_OPT_LIST: {
        cli_list *l = o->dest;
        const char **items = realloc(l->items, (l->n + 1) * sizeof *items);
        if (!items) {
            cli_error(cmd->name, "out of memory");
            return CLI_FAULT;
        }
        items[l->n++] = val;
        l->items = items;
        break;
    }
    }
    if (o->seen)
        *o->seen = 1;
    return CLI_PARSE_OK;
}

int cli_parse(const cli_command *cmd, int argc, char **argv, char ***pos, size_t *n_pos)
{
    char **p = calloc((size_t)(argc > 0 ? argc : 1), sizeof *p);
    size_t np = 0;
    int only_pos = 0;
    if (!p) {
        cli_error(cmd->name, "out of memory");
        return CLI_FAULT;
    }
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        if (only_pos || a[0] != '-' || a[1] == '\0') {
            p[np++] = argv[i];
            continue;
        }
        if (strcmp(a, "--") == 0) {
            only_pos = 1;
            continue;
        }
        if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
            cli_print_help(cmd, stdout);
            free(p);
            return CLI_PARSE_HELP;
        }
        const char *eq = strchr(a, '=');
        size_t len = eq ? (size_t)(eq - a) : strlen(a);
        const cli_opt *o = find_opt(cmd, a, len);
        if (!o) {
            cli_error(cmd->name, "unknown option '%.*s'", (int)len, a);
            free(p);
            return usage_error(cmd);
        }
        const char *val = NULL;
        if (o->kind == CLI_OPT_FLAG) {
            if (eq) {
                cli_error(cmd->name, "%s takes no value (got '%s')", o->name, eq + 1);
                free(p);
                return usage_error(cmd);
            }
        } else if (eq) {
            val = eq + 1;
        } else if (i + 1 < argc) {
            val = argv[++i];
        } else {
            cli_error(cmd->name, "%s needs a value (%s)", o->name, o->metavar ? o->metavar : "");
            free(p);
            return usage_error(cmd);
        }
        int rc = store(cmd, o, val);
        if (rc != CLI_PARSE_OK) {
            free(p);
            return rc;
        }
    }
    if (np < cmd->min_pos || np > cmd->max_pos) {
        if (np < cmd->min_pos)
            cli_error(cmd->name, "missing argument (usage: f16damage %s %s)", cmd->name,
                      cmd->usage);
        else
            cli_error(cmd->name, "unexpected argument '%s'", p[cmd->max_pos]);
        free(p);
        return usage_error(cmd);
    }
    *pos = p;
    *n_pos = np;
    return CLI_PARSE_OK;
}

void cli_print_help(const cli_command *cmd, FILE *fp)
{
    fprintf(fp, "Usage: f16damage %s %s\n\n%s\n", cmd->name, cmd->usage, cmd->summary);
    if (cmd->opts && cmd->opts->name) {
        fputs("\nOptions:\n", fp);
        for (const cli_opt *o = cmd->opts; o->name; o++) {
            char left[64];
            if (o->metavar)
                snprintf(left, sizeof left, "%s %s", o->name, o->metavar);
            else
                snprintf(left, sizeof left, "%s", o->name);
            fprintf(fp, "  %-24s %s\n", left, o->help);
        }
    }
    fprintf(fp, "  %-24s %s\n", "--help", "show this help and exit");
    if (cmd->details)
        fprintf(fp, "\n%s", cmd->details);
}

void cli_list_free(cli_list *l)
{
    if (l) {
        free(l->items);
        l->items = NULL;
        l->n = 0;
    }
}

int cli_parse_shard(const char *s, unsigned *k, unsigned *n)
{
    char *end = NULL;
    errno = 0;
    unsigned long a = strtoul(s, &end, 10);
    if (end == s || *end != '/' || s[0] == '-' || errno)
        return -1;
    const char *t = end + 1;
    unsigned long b = strtoul(t, &end, 10);
    if (end == t || *end != '\0' || t[0] == '-' || errno)
        return -1;
    if (b < 1 || a < 1 || a > b || b > CLI_MAX_SHARDS)
        return -1;
    *k = (unsigned)a;
    *n = (unsigned)b;
    return 0;
}
