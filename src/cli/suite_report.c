/*
 * suite_report.c — what every report of a suite run shares: status names,
 * totals and the exit code, the seed of each repeat, UTF-8 cleaning, and
 * freeing. The writers are suite_tap.c, suite_junit.c and suite_json.c.
 */
#define _POSIX_C_SOURCE 200809L
#include "cli/suite.h"

#include <stdlib.h>
#include <string.h>

#include "cli/cli.h"
#include "io/atomic_file.h"
#include "io/json_io.h"

const char *suite_status_name(case_status s)
{
    switch (s) {
    case CASE_PASS:
        return "pass";
    case CASE_FAIL:
        return "fail";
    case CASE_ERROR:
        return "error";
    case CASE_LOAD_ERROR:
        return "load_error";
    case CASE_SKIP:
        return "skip";
    }
    return "error";
}

int suite_status_from_name(const char *s, case_status *out)
{
    for (int i = CASE_PASS; i <= CASE_SKIP; i++)
        if (strcmp(s, suite_status_name((case_status)i)) == 0) {
            *out = (case_status)i;
            return 0;
        }
    return -1;
}

void suite_totals_of(const suite_report *r, suite_totals *t)
{
    memset(t, 0, sizeof *t);
    for (size_t i = 0; i < r->n_cases; i++) {
        const suite_case *c = &r->cases[i];
        t->cases++;
        switch (c->status) {
        case CASE_PASS:
            t->passed++;
            break;
        case CASE_FAIL:
            t->failed++;
            break;
        case CASE_ERROR:
            t->errors++;
            break;
        case CASE_LOAD_ERROR:
            t->load_errors++;
            break;
        case CASE_SKIP:
            t->skipped++;
            break;
        }
        t->expectations += c->n_expects;
        for (size_t k = 0; k < c->n_expects; k++)
            if (!c->expects[k].passed)
                t->expectations_failed++;
    }
}

int suite_exit_code(const suite_report *r)
{
    suite_totals t;
    suite_totals_of(r, &t);
    if (t.load_errors)
        return CLI_USAGE;
    if (t.failed || t.errors)
        return CLI_FAILED;
    return CLI_OK;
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
    return splitmix64(base ^ splitmix64((uint64_t)repeat)) & SUITE_DERIVED_SEED_MASK;
}

/* ---------------------------------------------------------------- text */
char *suite_clean_text(const char *s)
{
    if (!s)
        s = "";
    size_t n = strlen(s);
    char *out = malloc(n + 1);
    if (!out)
        return NULL;
    memcpy(out, s, n + 1);
    /* the library's UTF-8 rule (overlong forms and surrogates are invalid
     * too, as for every strict reader of the reports) */
    for (size_t i = f16di_json_first_invalid_byte(out, n); i < n;
         i += 1 + f16di_json_first_invalid_byte(out + i + 1, n - i - 1))
        out[i] = '?';
    return out;
}

int suite_make_parent(const char *path, char *err, size_t err_len)
{
    const char *slash = strrchr(path, '/');
    if (!slash || slash == path)
        return 0; /* the working directory or / */
    size_t n = (size_t)(slash - path);
    char *dir = malloc(n + 1);
    if (!dir) {
        snprintf(err, err_len, "%s: out of memory", path);
        return -1;
    }
    memcpy(dir, path, n);
    dir[n] = '\0';
    int rc = f16di_mkdir_p(dir, err, err_len) == F16D_OK ? 0 : -1;
    free(dir);
    return rc;
}

/* ---------------------------------------------------------------- memory */
int suite_set_items(suite_report *r, const char *const *items, size_t n)
{
    r->sets = n ? calloc(n, sizeof *r->sets) : NULL;
    if (n && !r->sets)
        return -1;
    for (r->n_sets = 0; r->n_sets < n; r->n_sets++) {
        size_t len = strlen(items[r->n_sets]) + 1;
        r->sets[r->n_sets] = malloc(len);
        if (!r->sets[r->n_sets])
            return -1;
        memcpy(r->sets[r->n_sets], items[r->n_sets], len);
    }
    return 0;
}

void suite_case_free(suite_case *c)
{
    if (!c)
        return;
    for (size_t k = 0; k < c->n_expects; k++) {
        free(c->expects[k].name);
        free(c->expects[k].message);
    }
    free(c->expects);
    free(c->path);
    free(c->error_kind);
    free(c->error);
    free(c->name);
    free(c->output);
    memset(c, 0, sizeof *c);
}

void suite_report_free(suite_report *r)
{
    if (!r)
        return;
    for (size_t i = 0; i < r->n_cases; i++)
        suite_case_free(&r->cases[i]);
    free(r->cases);
    r->cases = NULL;
    r->n_cases = 0;
    for (size_t i = 0; i < r->n_sets; i++)
        free(r->sets[i]);
    free(r->sets);
    r->sets = NULL;
    r->n_sets = 0;
}
