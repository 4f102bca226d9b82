/*
 * suite.h — the results of a scenario suite (`f16damage test`) and their
 * reports: TAP 14 on a stream, JUnit XML and the JSON report (files,
 * written atomically), and reading a JSON report back for `report merge`.
 *
 * One case is one run of one scenario file (with one seed: --repeat runs a
 * file several times); a case holds one result per expectation.
 */
#ifndef F16D_CLI_SUITE_H
#define F16D_CLI_SUITE_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

typedef enum case_status {
    CASE_PASS = 0,   /* every expectation held */
    CASE_FAIL,       /* an expectation failed */
    CASE_ERROR,      /* crash, timeout, budget, runtime error */
    CASE_LOAD_ERROR, /* the file cannot be loaded (syntax, unreadable) */
    CASE_SKIP        /* the file returns no scenario */
} case_status;

typedef struct suite_expect {
    char *name;
    int passed;
    char *message;
} suite_expect;

typedef struct suite_case {
    char *path;
    unsigned repeat;     /* 0-based repeat index */
    uint64_t seed;
    case_status status;
    char *error_kind;    /* "" or crash, timeout, budget, runtime_error, ... */
    char *error;         /* "" or the message */
    char *name;          /* the scenario's own name, or "" */
    char *output;        /* what the worker printed (truncated), or "" */
    double time_s;
    suite_expect *expects;
    size_t n_expects;
} suite_case;

typedef struct suite_report {
    uint64_t seed;
    unsigned repeat;
    unsigned shard_k, shard_n; /* 1/1 when not sharded */
    double time_s;
    char timestamp[32];        /* ISO 8601 UTC start time */
    suite_case *cases;
    size_t n_cases;
} suite_report;

typedef struct suite_totals {
    size_t cases, passed, failed, errors, load_errors, skipped;
    size_t expectations, expectations_failed;
} suite_totals;

const char *suite_status_name(case_status s);
void suite_totals_of(const suite_report *r, suite_totals *t);
/* 2 if a file could not be loaded, else 1 if anything failed or errored,
 * else 0 (docs/cli.md). */
int suite_exit_code(const suite_report *r);

/* A copy of s with invalid UTF-8 replaced by '?' and control characters
 * other than tab and newline dropped (XML and JSON safe). */
char *suite_clean_text(const char *s);

void suite_tap_plan(FILE *fp, size_t n);
/* Test point `number` (1-based) for case c, with its expectations as a
 * TAP 14 subtest. */
void suite_tap_case(FILE *fp, const suite_case *c, size_t number);

int suite_write_junit(const char *path, const suite_report *r, char *err, size_t err_len);
int suite_write_json(const char *path, const suite_report *r, char *err, size_t err_len);
/* Reads a JSON report; returns 0, or -1 with err naming the file/field. */
int suite_read_json(const char *path, suite_report *out, char *err, size_t err_len);

void suite_case_free(suite_case *c);
void suite_report_free(suite_report *r);

#endif
