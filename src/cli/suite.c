/*
 * suite.c — `f16damage test PATH...`: discovers scenario files (sorted,
 * directories recursively), selects this shard's cases, runs each case in
 * its own forked worker process (--jobs at a time) so a crash, a hang past
 * --timeout or a blown budget is one error while the others go on, and
 * reports TAP 14 on stdout (a progress line on a terminal), JUnit XML and
 * JSON. Output order never depends on --jobs: test points are printed in
 * case order as soon as all earlier cases have finished.
 *
 * Worker protocol: the child runs the scenario through scenario_adapter.c
 * and writes one JSON object to its result pipe; what the scenario prints
 * goes to a second pipe and is kept (truncated) as the case's output. A
 * child that dies without a complete result is a crash.
 */
#define _POSIX_C_SOURCE 200809L
#include <dirent.h>
#include <errno.h>
#include <fnmatch.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "cli/cli.h"
#include "cli/options.h"
#include "cli/scenario_adapter.h"
#include "cli/suite_run.h"

#define SEED_MASK ((UINT64_C(1) << 53) - 1) /* exact in JSON and Lua numbers */

/* ------------------------------------------------------------ discovery */
typedef struct path_list {
    char **items;
    size_t n, cap;
} path_list;

static int push_path(path_list *l, const char *p)
{
    if (l->n == l->cap) {
        size_t cap = l->cap ? l->cap * 2 : 64;
        char **items = realloc(l->items, cap * sizeof *items);
        if (!items)
            return -1;
        l->items = items;
        l->cap = cap;
    }
    size_t n = strlen(p) + 1;
    l->items[l->n] = malloc(n);
    if (!l->items[l->n])
        return -1;
    memcpy(l->items[l->n++], p, n);
    return 0;
}

static int walk(path_list *l, const char *dir, int depth)
{
    if (depth > 64)
        return 0; /* symlink loops */
    DIR *d = opendir(dir);
    if (!d) {
        cli_error("test", "%s: cannot read directory: %s", dir, strerror(errno));
        return -1;
    }
    struct dirent *e;
    int rc = 0;
    while (rc == 0 && (e = readdir(d)) != NULL) {
        if (e->d_name[0] == '.')
            continue; /* ., .., hidden files and dirs (editor temporaries) */
        size_t len = strlen(dir) + strlen(e->d_name) + 2;
        char *p = malloc(len);
        if (!p) {
            rc = -1;
            break;
        }
        snprintf(p, len, "%s%s%s", dir, dir[strlen(dir) - 1] == '/' ? "" : "/", e->d_name);
        struct stat sb;
        if (stat(p, &sb) == 0) {
            size_t n = strlen(e->d_name);
            if (S_ISDIR(sb.st_mode))
                rc = walk(l, p, depth + 1);
            else if (S_ISREG(sb.st_mode) && n > 4 && strcmp(e->d_name + n - 4, ".lua") == 0)
                rc = push_path(l, p);
        }
        free(p);
    }
    closedir(d);
    return rc;
}

static int cmp_str(const void *a, const void *b)
{
    return strcmp(*(char *const *)a, *(char *const *)b);
}

static int filter_match(const char *pattern, const char *path)
{
    if (!pattern)
        return 1;
    if (strpbrk(pattern, "*?["))
        return fnmatch(pattern, path, 0) == 0;
    return strstr(path, pattern) != NULL;
}

/* --------------------------------------------------------------- seeds */
static uint64_t splitmix64(uint64_t x)
{
    x += UINT64_C(0x9E3779B97F4A7C15);
    x = (x ^ (x >> 30)) * UINT64_C(0xBF58476D1CE4E5B9);
    x = (x ^ (x >> 27)) * UINT64_C(0x94D049BB133111EB);
    return x ^ (x >> 31);
}

uint64_t suite_case_seed(uint64_t base, unsigned repeat)
{
    if (repeat == 0)
        return base;
    return splitmix64(base ^ splitmix64((uint64_t)repeat)) & SEED_MASK;
}

/* --------------------------------------------------------------- command */
static long default_jobs(void)
{
    long n = sysconf(_SC_NPROCESSORS_ONLN);
    return n > 0 ? n : 1;
}

static int shard_from_env(unsigned *k, unsigned *n)
{
    const char *id = getenv("SLURM_ARRAY_TASK_ID");
    const char *count = getenv("SLURM_ARRAY_TASK_COUNT");
    if (!id || !count)
        return 0;
    const char *min = getenv("SLURM_ARRAY_TASK_MIN");
    char *e1 = NULL, *e2 = NULL, *e3 = NULL;
    long i = strtol(id, &e1, 10), c = strtol(count, &e2, 10);
    long m = min ? strtol(min, &e3, 10) : 0;
    if (*e1 || *e2 || (min && *e3) || c < 1 || i - m < 0 || i - m >= c) {
        cli_error("test", "SLURM_ARRAY_TASK_ID=%s, SLURM_ARRAY_TASK_COUNT=%s, "
                  "SLURM_ARRAY_TASK_MIN=%s do not give a shard", id, count, min ? min : "");
        return -1;
    }
    *k = (unsigned)(i - m + 1);
    *n = (unsigned)c;
    return 1;
}

int cli_test(int argc, char **argv)
{
    uint64_t jobs = 0, seed = 1, repeat = 1;
    double timeout = 300.0;
    const char *junit = NULL, *json = NULL, *shard = NULL, *filter = NULL;
    int tap = 0, jobs_seen = 0, list_only = 0, instr_seen = 0, mem_seen = 0;
    double instructions = 0, memory_mb = 0;
    const char *envelope = NULL;
    const cli_opt opts[] = {
        {"--jobs", CLI_OPT_UINT, "N", "worker processes (default: number of cores)", &jobs,
         &jobs_seen},
        {"--timeout", CLI_OPT_NUMBER, "S", "seconds per scenario before it is killed (300)",
         &timeout, NULL},
        {"--junit", CLI_OPT_STRING, "FILE", "write a JUnit XML report", &junit, NULL},
        {"--json", CLI_OPT_STRING, "FILE", "write a JSON report (for 'report merge')", &json,
         NULL},
        {"--tap", CLI_OPT_FLAG, NULL, "TAP 14 on stdout even on a terminal", &tap, NULL},
        {"--shard", CLI_OPT_STRING, "K/N",
         "run the K-th of N deterministic parts (1 <= K <= N)", &shard, NULL},
        {"--seed", CLI_OPT_UINT, "S", "base seed of random profiles (default 1)", &seed, NULL},
        {"--repeat", CLI_OPT_UINT, "K", "run each file K times with derived seeds (1)",
         &repeat, NULL},
        {"--filter", CLI_OPT_STRING, "PATTERN",
         "only paths matching a glob, or containing the text", &filter, NULL},
        {"--list", CLI_OPT_FLAG, NULL, "print this shard's cases and exit", &list_only, NULL},
        {"--envelope", CLI_OPT_STRING, "POLICY",
         "validity envelope of every scenario: warn, stop or ignore", &envelope, NULL},
        {"--instructions", CLI_OPT_NUMBER, "N",
         "Lua instruction budget per scenario (default 2e10; 0 = unlimited)", &instructions,
         &instr_seen},
        {"--memory-mb", CLI_OPT_NUMBER, "N",
         "Lua memory limit per scenario in MiB (default 256; 0 = unlimited)", &memory_mb,
         &mem_seen},
        {NULL, 0, NULL, NULL, NULL, NULL}};
    const cli_command cmd = {
        "test", "PATH... [options]",
        "Runs every scenario file under PATH (directories recursively, *.lua, sorted)\n"
        "in parallel worker processes and reports each expectation.",
        "Sharding: with no --shard, SLURM_ARRAY_TASK_ID/SLURM_ARRAY_TASK_COUNT (minus\n"
        "SLURM_ARRAY_TASK_MIN) choose the shard. Cases (file x repeat, sorted by path)\n"
        "are dealt round-robin, so the shards of one suite never overlap and together\n"
        "are the whole. Repeat k > 0 uses a seed derived from S and k; every report\n"
        "records each case's seed ('f16damage run FILE --seed SEED' reproduces it).\n"
        "Exit status: 0 all passed; 1 an expectation failed or a scenario crashed,\n"
        "timed out or exceeded its budget; 2 a file cannot be loaded or bad usage;\n"
        "3 interrupted or internal fault.\n",
        opts, 1, (size_t)-1};
    char **pos = NULL;
    size_t npos = 0;
    int rc = cli_parse(&cmd, argc, argv, &pos, &npos);
    if (rc != CLI_PARSE_OK)
        return rc == CLI_PARSE_HELP ? CLI_OK : rc;

    suite_plan plan;
    memset(&plan, 0, sizeof plan);
    plan.jobs = jobs_seen ? (unsigned)jobs : (unsigned)default_jobs();
    plan.timeout_s = timeout;
    plan.seed = seed;
    plan.repeat = (unsigned)repeat;
    plan.shard_k = plan.shard_n = 1;
    scen_options lim;
    memset(&lim, 0, sizeof lim);
    if (scen_limits_from_args("test", instructions, instr_seen, memory_mb, mem_seen, envelope,
                              &lim) != 0) {
        free(pos);
        return CLI_USAGE;
    }
    plan.instruction_limit = lim.instruction_limit;
    plan.instructions_given = lim.instructions_given;
    plan.memory_limit_bytes = lim.memory_limit_bytes;
    plan.memory_given = lim.memory_given;
    plan.envelope_policy = lim.envelope_policy;
    if (jobs_seen && (jobs < 1 || jobs > 1024)) {
        cli_error("test", "--jobs %llu: expected 1..1024", (unsigned long long)jobs);
        free(pos);
        return CLI_USAGE;
    }
    if (!(timeout > 0)) {
        cli_error("test", "--timeout %g: expected a positive number of seconds", timeout);
        free(pos);
        return CLI_USAGE;
    }
    if (repeat < 1 || repeat > 1000000 || seed > SEED_MASK) {
        cli_error("test", repeat < 1 || repeat > 1000000 ? "--repeat: expected 1..1000000"
                                                         : "--seed: expected below 2^53");
        free(pos);
        return CLI_USAGE;
    }
    if (shard) {
        if (cli_parse_shard(shard, &plan.shard_k, &plan.shard_n) != 0) {
            cli_error("test", "--shard '%s': expected K/N with 1 <= K <= N", shard);
            free(pos);
            return CLI_USAGE;
        }
    } else if (shard_from_env(&plan.shard_k, &plan.shard_n) < 0) {
        free(pos);
        return CLI_USAGE;
    }

    path_list files = {0};
    rc = CLI_OK;
    for (size_t i = 0; i < npos && rc == CLI_OK; i++) {
        struct stat sb;
        if (stat(pos[i], &sb) != 0) {
            cli_error("test", "%s: %s", pos[i], strerror(errno));
            rc = CLI_USAGE;
        } else if (S_ISDIR(sb.st_mode)) {
            if (walk(&files, pos[i], 0) != 0)
                rc = CLI_USAGE;
        } else if (push_path(&files, pos[i]) != 0) {
            rc = CLI_FAULT;
        }
    }
    if (rc == CLI_OK && files.n == 0) { /* a CI typo must not pass as "1..0" */
        cli_error("test", "no scenario file (*.lua) in %s%s", pos[0], npos > 1 ? " ..." : "");
        rc = CLI_USAGE;
    }
    free(pos);
    if (rc == CLI_OK) {
        qsort(files.items, files.n, sizeof *files.items, cmp_str);
        size_t w = 0; /* drop duplicates (a file named twice) and filtered paths */
        for (size_t i = 0; i < files.n; i++) {
            if ((w > 0 && strcmp(files.items[w - 1], files.items[i]) == 0) ||
                !filter_match(filter, files.items[i])) {
                free(files.items[i]);
                continue;
            }
            files.items[w++] = files.items[i];
        }
        files.n = w;
        if (files.n == 0) {
            cli_error("test", "no scenario matches --filter '%s'", filter ? filter : "");
            rc = CLI_USAGE;
        }
    }
    if (rc == CLI_OK) {
        plan.files = (const char *const *)files.items;
        plan.n_files = files.n;
        plan.junit_path = junit;
        plan.json_path = json;
        plan.tap = tap;
        plan.list_only = list_only;
        rc = suite_execute(&plan);
    }
    for (size_t i = 0; i < files.n; i++)
        free(files.items[i]);
    free(files.items);
    return rc;
}
