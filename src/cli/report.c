/*
 * report.c — `f16damage report merge OUT IN...`: combines the JSON reports
 * of the shards of one suite (`f16damage test --shard K/N --json F`) into
 * one report, optionally also JUnit XML and TAP. Cases are sorted by
 * (path, repeat) as a single run would order them; a case present in two
 * inputs (overlapping shards) and a missing shard are errors, so a merged
 * report cannot silently hide part of the suite.
 */
#include <stdlib.h>
#include <string.h>

#include "cli/cli.h"
#include "cli/options.h"
#include "cli/suite.h"

static int cmp_case(const void *a, const void *b)
{
    const suite_case *x = a, *y = b;
    int c = strcmp(x->path, y->path);
    if (c)
        return c;
    return x->repeat < y->repeat ? -1 : x->repeat > y->repeat;
}

int cli_report(int argc, char **argv)
{
    const char *junit = NULL;
    int tap = 0, partial = 0;
    const cli_opt opts[] = {
        {"--junit", CLI_OPT_STRING, "FILE", "also write the merged JUnit XML", &junit, NULL},
        {"--tap", CLI_OPT_FLAG, NULL, "print the merged results as TAP 14", &tap, NULL},
        {"--allow-partial", CLI_OPT_FLAG, NULL, "do not require every shard 1..N", &partial,
         NULL},
        {NULL, 0, NULL, NULL, NULL, NULL}};
    const cli_command cmd = {
        "report", "merge OUT.json IN.json... [--junit FILE] [--tap] [--allow-partial]",
        "Merges shard JSON reports of one suite into OUT.json.",
        "Exit status: as 'f16damage test' over the merged cases (0 all passed, 1 failures\n"
        "or errors, 2 a file could not be loaded); 2 also for unreadable inputs, mixed\n"
        "seeds or shard counts, overlapping cases or a missing shard; 3 write failure.\n",
        opts, 3, (size_t)-1};
    char **pos = NULL;
    size_t npos = 0;
    int rc = cli_parse(&cmd, argc, argv, &pos, &npos);
    if (rc != CLI_PARSE_OK)
        return rc == CLI_PARSE_HELP ? CLI_OK : rc;
    if (strcmp(pos[0], "merge") != 0) {
        cli_error("report", "unknown subcommand '%s' (expected: merge)", pos[0]);
        free(pos);
        return CLI_USAGE;
    }
    const char *out = pos[1];
    size_t n_in = npos - 2;
    suite_report merged;
    memset(&merged, 0, sizeof merged);
    unsigned char *seen_shard = NULL;
    char err[600];
    rc = CLI_OK;
    for (size_t i = 0; i < n_in && rc == CLI_OK; i++) {
        suite_report r;
        const char *path = pos[2 + i];
        if (suite_read_json(path, &r, err, sizeof err) != 0) {
            cli_error("report", "%s", err);
            rc = CLI_USAGE;
            break;
        }
        if (i == 0) {
            merged.seed = r.seed;
            merged.repeat = r.repeat;
            merged.shard_n = r.shard_n;
            merged.shard_k = 1;
            memcpy(merged.timestamp, r.timestamp, sizeof merged.timestamp);
            seen_shard = calloc(r.shard_n ? r.shard_n + 1 : 2, 1);
        } else if (r.seed != merged.seed || r.repeat != merged.repeat ||
                   r.shard_n != merged.shard_n) {
            cli_error("report", "%s: seed %llu, repeat %u, %u shards differ from the first "
                      "input (seed %llu, repeat %u, %u shards): not the same suite run", path,
                      (unsigned long long)r.seed, r.repeat, r.shard_n,
                      (unsigned long long)merged.seed, merged.repeat, merged.shard_n);
            rc = CLI_USAGE;
        }
        if (rc == CLI_OK && seen_shard) {
            if (r.shard_k < 1 || r.shard_k > r.shard_n || seen_shard[r.shard_k]) {
                cli_error("report", "%s: shard %u/%u %s", path, r.shard_k, r.shard_n,
                          seen_shard[r.shard_k] ? "given twice" : "out of range");
                rc = CLI_USAGE;
            } else {
                seen_shard[r.shard_k] = 1;
            }
        }
        if (rc == CLI_OK) {
            suite_case *c = realloc(merged.cases, (merged.n_cases + r.n_cases + 1) * sizeof *c);
            if (!c) {
                rc = CLI_FAULT;
            } else {
                merged.cases = c;
                memcpy(merged.cases + merged.n_cases, r.cases, r.n_cases * sizeof *c);
                merged.n_cases += r.n_cases;
                free(r.cases); /* the cases' contents now belong to merged */
                r.cases = NULL;
                r.n_cases = 0;
                if (r.time_s > merged.time_s)
                    merged.time_s = r.time_s; /* shards run side by side */
            }
        }
        suite_report_free(&r);
    }
    if (rc == CLI_OK && !partial && seen_shard) {
        for (unsigned k = 1; k <= merged.shard_n; k++)
            if (!seen_shard[k]) {
                cli_error("report", "shard %u/%u is missing (--allow-partial to merge anyway)",
                          k, merged.shard_n);
                rc = CLI_USAGE;
                break;
            }
    }
    if (rc == CLI_OK) {
        qsort(merged.cases, merged.n_cases, sizeof *merged.cases, cmp_case);
        for (size_t i = 1; i < merged.n_cases; i++)
            if (cmp_case(&merged.cases[i - 1], &merged.cases[i]) == 0) {
                cli_error("report", "case %s (repeat %u) appears in two inputs: overlapping "
                          "shards", merged.cases[i].path, merged.cases[i].repeat);
                rc = CLI_USAGE;
                break;
            }
    }
    if (rc == CLI_OK) {
        merged.shard_k = 1;
        merged.shard_n = 1; /* the merged report is the whole suite */
        if (suite_write_json(out, &merged, err, sizeof err) != 0 ||
            (junit && suite_write_junit(junit, &merged, err, sizeof err) != 0)) {
            cli_error("report", "%s", err);
            rc = CLI_FAULT;
        }
    }
    if (rc == CLI_OK) {
        if (tap) {
            suite_tap_plan(stdout, merged.n_cases);
            for (size_t i = 0; i < merged.n_cases; i++)
                suite_tap_case(stdout, &merged.cases[i], i + 1);
        }
        suite_totals t;
        suite_totals_of(&merged, &t);
        printf("# merged %zu reports: %zu cases, %zu passed, %zu failed, %zu errors, "
               "%zu load errors, %zu skipped\n",
               n_in, t.cases, t.passed, t.failed, t.errors, t.load_errors, t.skipped);
        rc = suite_exit_code(&merged);
    }
    free(seen_shard);
    suite_report_free(&merged);
    free(pos);
    return rc;
}
