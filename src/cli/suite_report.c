/*
 * suite_report.c — TAP 14, JUnit XML and JSON reports of a suite run, and
 * the JSON reader used by `report merge`. JUnit layout: one <testsuite>
 * per case (a file and its seed), one <testcase> per expectation; a case
 * that could not run has a single testcase "(run)" carrying an <error>.
 * Expectations do not time themselves, so each testcase gets an equal
 * share of its case's wall time.
 */
#define _POSIX_C_SOURCE 200809L
#include "cli/suite.h"

#include <cjson/cJSON.h>
#include <stdlib.h>
#include <string.h>

#include "cli/cli.h"
#include "io/atomic_file.h"
#include "io/svg.h"

const char *suite_status_name(case_status s)
{
    switch (s) {
    case CASE_PASS: return "pass";
    case CASE_FAIL: return "fail";
    case CASE_ERROR: return "error";
    case CASE_LOAD_ERROR: return "load_error";
    case CASE_SKIP: return "skip";
    }
    return "error";
}

static int status_from_name(const char *s, case_status *out)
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
        case CASE_PASS: t->passed++; break;
        case CASE_FAIL: t->failed++; break;
        case CASE_ERROR: t->errors++; break;
        case CASE_LOAD_ERROR: t->load_errors++; break;
        case CASE_SKIP: t->skipped++; break;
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

char *suite_clean_text(const char *s)
{
    if (!s)
        s = "";
    size_t n = strlen(s);
    char *out = malloc(n + 1);
    if (!out)
        return NULL;
    size_t o = 0;
    const unsigned char *p = (const unsigned char *)s;
    for (size_t i = 0; i < n;) {
        unsigned char c = p[i];
        size_t len = c < 0x80 ? 1 : (c >> 5) == 6 ? 2 : (c >> 4) == 14 ? 3 : (c >> 3) == 30 ? 4 : 0;
        int ok = len > 0 && i + len <= n;
        for (size_t k = 1; ok && k < len; k++)
            ok = (p[i + k] & 0xC0) == 0x80;
        if (!ok) {
            out[o++] = '?';
            i++;
            continue;
        }
        if (len == 1 && c < 0x20 && c != '\n' && c != '\t') {
            i++;
            continue;
        }
        memcpy(out + o, p + i, len);
        o += len;
        i += len;
    }
    out[o] = '\0';
    return out;
}

/* ------------------------------------------------------------------ TAP */
void suite_tap_plan(FILE *fp, size_t n)
{
    fprintf(fp, "TAP version 14\n1..%zu\n", n);
}

/* YAML block scalar lines, indented. */
static void tap_yaml_text(FILE *fp, const char *indent, const char *key, const char *text)
{
    char *clean = suite_clean_text(text);
    fprintf(fp, "%s%s: |-\n", indent, key);
    const char *line = clean ? clean : "";
    for (;;) {
        const char *nl = strchr(line, '\n');
        int len = nl ? (int)(nl - line) : (int)strlen(line);
        fprintf(fp, "%s  %.*s\n", indent, len, line);
        if (!nl)
            break;
        line = nl + 1;
    }
    free(clean);
}

void suite_tap_case(FILE *fp, const suite_case *c, size_t number)
{
    if (c->status == CASE_SKIP) {
        fprintf(fp, "ok %zu - %s # SKIP %s\n", number, c->path, c->error);
        return;
    }
    /* A case that never reached its expectations has no subtest. */
    if (c->n_expects > 0 || c->status == CASE_PASS) {
        fprintf(fp, "# Subtest: %s\n", c->path);
        fprintf(fp, "    1..%zu\n", c->n_expects);
    }
    for (size_t k = 0; k < c->n_expects; k++) {
        const suite_expect *e = &c->expects[k];
        char *name = suite_clean_text(e->name);
        /* '#' would start a directive in the description. */
        for (char *q = name; q && *q; q++)
            if (*q == '#' || *q == '\n')
                *q = ' ';
        fprintf(fp, "    %s %zu - %s\n", e->passed ? "ok" : "not ok", k + 1, name ? name : "");
        free(name);
        if (!e->passed && e->message && *e->message) {
            fputs("      ---\n", fp);
            tap_yaml_text(fp, "      ", "message", e->message);
            fputs("      ...\n", fp);
        }
    }
    int ok = c->status == CASE_PASS;
    fprintf(fp, "%s %zu - %s [seed %llu]\n", ok ? "ok" : "not ok", number, c->path,
            (unsigned long long)c->seed);
    if (c->status == CASE_ERROR || c->status == CASE_LOAD_ERROR) {
        fputs("  ---\n", fp);
        fprintf(fp, "  kind: %s\n  seed: %llu\n", c->error_kind, (unsigned long long)c->seed);
        tap_yaml_text(fp, "  ", "message", c->error);
        fputs("  ...\n", fp);
    }
}

/* ---------------------------------------------------------------- JUnit */
static void xml_attr(FILE *fp, const char *name, const char *value)
{
    char *clean = suite_clean_text(value);
    fprintf(fp, " %s=\"", name);
    f16d_xml_escape(fp, clean ? clean : "");
    fputc('"', fp);
    free(clean);
}

static void xml_text(FILE *fp, const char *value)
{
    char *clean = suite_clean_text(value);
    f16d_xml_escape(fp, clean ? clean : "");
    free(clean);
}

/* First line of a message, for the failure's message attribute. */
static void first_line(char *buf, size_t n, const char *s)
{
    const char *nl = strchr(s ? s : "", '\n');
    size_t len = nl ? (size_t)(nl - s) : strlen(s ? s : "");
    if (len >= n)
        len = n - 1;
    memcpy(buf, s ? s : "", len);
    buf[len] = '\0';
}

int suite_write_junit(const char *path, const suite_report *r, char *err, size_t err_len)
{
    f16d_atomic_file af;
    if (f16d_atomic_open(&af, path, err, err_len) != F16D_OK)
        return -1;
    FILE *fp = af.fp;
    suite_totals t;
    suite_totals_of(r, &t);
    size_t tests = 0, failures = 0, errors = 0, skipped = 0;
    for (size_t i = 0; i < r->n_cases; i++) {
        const suite_case *c = &r->cases[i];
        if (c->status == CASE_ERROR || c->status == CASE_LOAD_ERROR) {
            tests += c->n_expects + 1;
            errors++;
        } else if (c->status == CASE_SKIP) {
            tests++;
            skipped++;
        } else {
            tests += c->n_expects ? c->n_expects : 1;
        }
        for (size_t k = 0; k < c->n_expects; k++)
            failures += !c->expects[k].passed;
    }
    fprintf(fp, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    fprintf(fp, "<testsuites name=\"f16damage\" tests=\"%zu\" failures=\"%zu\" errors=\"%zu\" "
                "skipped=\"%zu\" time=\"%.3f\" timestamp=\"%s\">\n",
            tests, failures, errors, skipped, r->time_s, r->timestamp);
    char line[512], num[32];
    for (size_t i = 0; i < r->n_cases; i++) {
        const suite_case *c = &r->cases[i];
        size_t ct = c->n_expects, cf = 0, ce = 0, cs = 0;
        for (size_t k = 0; k < c->n_expects; k++)
            cf += !c->expects[k].passed;
        if (c->status == CASE_ERROR || c->status == CASE_LOAD_ERROR) {
            ct++;
            ce = 1;
        } else if (c->status == CASE_SKIP) {
            ct = 1;
            cs = 1;
        } else if (ct == 0) {
            ct = 1;
        }
        char sname[600];
        if (r->repeat > 1)
            snprintf(sname, sizeof sname, "%s#%u", c->path, c->repeat);
        else
            snprintf(sname, sizeof sname, "%s", c->path);
        fputs("  <testsuite", fp);
        xml_attr(fp, "name", sname);
        fprintf(fp, " tests=\"%zu\" failures=\"%zu\" errors=\"%zu\" skipped=\"%zu\" "
                    "time=\"%.3f\" timestamp=\"%s\">\n",
                ct, cf, ce, cs, c->time_s, r->timestamp);
        fputs("    <properties>\n", fp);
        snprintf(num, sizeof num, "%llu", (unsigned long long)c->seed);
        fputs("      <property name=\"seed\"", fp);
        xml_attr(fp, "value", num);
        fputs("/>\n      <property name=\"repeat\"", fp);
        snprintf(num, sizeof num, "%u", c->repeat);
        xml_attr(fp, "value", num);
        fputs("/>\n      <property name=\"scenario\"", fp);
        xml_attr(fp, "value", c->name);
        fputs("/>\n    </properties>\n", fp);
        double share = c->n_expects ? c->time_s / (double)c->n_expects : c->time_s;
        for (size_t k = 0; k < c->n_expects; k++) {
            const suite_expect *e = &c->expects[k];
            fputs("    <testcase", fp);
            xml_attr(fp, "classname", sname);
            xml_attr(fp, "name", e->name);
            fprintf(fp, " time=\"%.3f\"", share);
            if (e->passed) {
                fputs("/>\n", fp);
                continue;
            }
            first_line(line, sizeof line, e->message);
            fputs(">\n      <failure", fp);
            xml_attr(fp, "message", line);
            fputs(" type=\"expectation\">", fp);
            xml_text(fp, e->message);
            fputs("</failure>\n    </testcase>\n", fp);
        }
        if (ce || cs || c->n_expects == 0) {
            fputs("    <testcase", fp);
            xml_attr(fp, "classname", sname);
            xml_attr(fp, "name", cs ? "(scenario)" : "(run)");
            fprintf(fp, " time=\"%.3f\"", ce || c->n_expects == 0 ? c->time_s : 0.0);
            if (ce) {
                first_line(line, sizeof line, c->error);
                fputs(">\n      <error", fp);
                xml_attr(fp, "message", line);
                xml_attr(fp, "type", c->error_kind);
                fputc('>', fp);
                xml_text(fp, c->error);
                fputs("</error>\n    </testcase>\n", fp);
            } else if (cs) {
                fputs(">\n      <skipped", fp);
                xml_attr(fp, "message", c->error);
                fputs("/>\n    </testcase>\n", fp);
            } else {
                fputs("/>\n", fp);
            }
        }
        if (c->output && *c->output) {
            fputs("    <system-out>", fp);
            xml_text(fp, c->output);
            fputs("</system-out>\n", fp);
        }
        fputs("  </testsuite>\n", fp);
    }
    fputs("</testsuites>\n", fp);
    return f16d_atomic_commit(&af, err, err_len) == F16D_OK ? 0 : -1;
}

/* ----------------------------------------------------------------- JSON */
static void add_clean(cJSON *o, const char *k, const char *v)
{
    char *c = suite_clean_text(v);
    cJSON_AddStringToObject(o, k, c ? c : "");
    free(c);
}

int suite_write_json(const char *path, const suite_report *r, char *err, size_t err_len)
{
    suite_totals t;
    suite_totals_of(r, &t);
    cJSON *root = cJSON_CreateObject();
    cJSON_AddStringToObject(root, "format", "f16damage-test-report");
    cJSON_AddNumberToObject(root, "format_version", 1);
    cJSON_AddStringToObject(root, "f16damage_version", f16d_version());
    cJSON_AddStringToObject(root, "timestamp", r->timestamp);
    cJSON_AddNumberToObject(root, "seed", (double)r->seed);
    cJSON_AddNumberToObject(root, "repeat", r->repeat);
    cJSON *sh = cJSON_AddObjectToObject(root, "shard");
    cJSON_AddNumberToObject(sh, "index", r->shard_k);
    cJSON_AddNumberToObject(sh, "count", r->shard_n);
    cJSON_AddNumberToObject(root, "time_s", r->time_s);
    cJSON *tot = cJSON_AddObjectToObject(root, "totals");
    cJSON_AddNumberToObject(tot, "cases", (double)t.cases);
    cJSON_AddNumberToObject(tot, "passed", (double)t.passed);
    cJSON_AddNumberToObject(tot, "failed", (double)t.failed);
    cJSON_AddNumberToObject(tot, "errors", (double)t.errors);
    cJSON_AddNumberToObject(tot, "load_errors", (double)t.load_errors);
    cJSON_AddNumberToObject(tot, "skipped", (double)t.skipped);
    cJSON_AddNumberToObject(tot, "expectations", (double)t.expectations);
    cJSON_AddNumberToObject(tot, "expectations_failed", (double)t.expectations_failed);
    cJSON *cases = cJSON_AddArrayToObject(root, "cases");
    for (size_t i = 0; i < r->n_cases; i++) {
        const suite_case *c = &r->cases[i];
        cJSON *o = cJSON_CreateObject();
        add_clean(o, "path", c->path);
        cJSON_AddNumberToObject(o, "repeat", c->repeat);
        cJSON_AddNumberToObject(o, "seed", (double)c->seed);
        add_clean(o, "name", c->name);
        cJSON_AddStringToObject(o, "status", suite_status_name(c->status));
        add_clean(o, "error_kind", c->error_kind);
        add_clean(o, "error", c->error);
        cJSON_AddNumberToObject(o, "time_s", c->time_s);
        add_clean(o, "output", c->output);
        cJSON *ex = cJSON_AddArrayToObject(o, "expectations");
        for (size_t k = 0; k < c->n_expects; k++) {
            cJSON *e = cJSON_CreateObject();
            add_clean(e, "name", c->expects[k].name);
            cJSON_AddBoolToObject(e, "passed", c->expects[k].passed);
            add_clean(e, "message", c->expects[k].message);
            cJSON_AddItemToArray(ex, e);
        }
        cJSON_AddItemToArray(cases, o);
    }
    char *text = cJSON_Print(root);
    cJSON_Delete(root);
    if (!text) {
        snprintf(err, err_len, "%s: out of memory", path);
        return -1;
    }
    f16d_atomic_file af;
    int rc = -1;
    if (f16d_atomic_open(&af, path, err, err_len) == F16D_OK) {
        fputs(text, af.fp);
        fputc('\n', af.fp);
        rc = f16d_atomic_commit(&af, err, err_len) == F16D_OK ? 0 : -1;
    }
    cJSON_free(text);
    return rc;
}

static char *dup_json_string(const cJSON *o, const char *k, int *bad)
{
    const cJSON *v = cJSON_GetObjectItemCaseSensitive(o, k);
    if (!cJSON_IsString(v)) {
        *bad = 1;
        return NULL;
    }
    size_t n = strlen(v->valuestring) + 1;
    char *p = malloc(n);
    if (p)
        memcpy(p, v->valuestring, n);
    return p;
}

static double json_number(const cJSON *o, const char *k, int *bad)
{
    const cJSON *v = cJSON_GetObjectItemCaseSensitive(o, k);
    if (!cJSON_IsNumber(v)) {
        *bad = 1;
        return 0;
    }
    return v->valuedouble;
}

int suite_read_json(const char *path, suite_report *out, char *err, size_t err_len)
{
    memset(out, 0, sizeof *out);
    char rerr[512] = "";
    size_t len = 0;
    char *text = cli_read_file(path, &len, rerr, sizeof rerr);
    if (!text) {
        snprintf(err, err_len, "%s", rerr);
        return -1;
    }
    cJSON *root = cJSON_ParseWithLength(text, len);
    free(text);
    const cJSON *fmt = cJSON_GetObjectItemCaseSensitive(root, "format");
    if (!root || !cJSON_IsString(fmt) || strcmp(fmt->valuestring, "f16damage-test-report") != 0) {
        snprintf(err, err_len, "%s: not an f16damage test report (JSON with "
                               "\"format\": \"f16damage-test-report\")", path);
        cJSON_Delete(root);
        return -1;
    }
    int bad = 0;
    out->seed = (uint64_t)json_number(root, "seed", &bad);
    out->repeat = (unsigned)json_number(root, "repeat", &bad);
    out->time_s = json_number(root, "time_s", &bad);
    const cJSON *sh = cJSON_GetObjectItemCaseSensitive(root, "shard");
    out->shard_k = (unsigned)json_number(sh, "index", &bad);
    out->shard_n = (unsigned)json_number(sh, "count", &bad);
    const cJSON *ts = cJSON_GetObjectItemCaseSensitive(root, "timestamp");
    if (cJSON_IsString(ts))
        snprintf(out->timestamp, sizeof out->timestamp, "%s", ts->valuestring);
    const cJSON *cases = cJSON_GetObjectItemCaseSensitive(root, "cases");
    if (bad || !cJSON_IsArray(cases)) {
        snprintf(err, err_len, "%s: missing or malformed seed/repeat/time_s/shard/cases", path);
        cJSON_Delete(root);
        return -1;
    }
    size_t n = (size_t)cJSON_GetArraySize(cases);
    out->cases = n ? calloc(n, sizeof *out->cases) : NULL;
    size_t i = 0;
    const cJSON *co;
    cJSON_ArrayForEach(co, cases) {
        suite_case *c = &out->cases[i];
        out->n_cases = ++i;
        c->path = dup_json_string(co, "path", &bad);
        c->repeat = (unsigned)json_number(co, "repeat", &bad);
        c->seed = (uint64_t)json_number(co, "seed", &bad);
        c->name = dup_json_string(co, "name", &bad);
        c->error_kind = dup_json_string(co, "error_kind", &bad);
        c->error = dup_json_string(co, "error", &bad);
        c->output = dup_json_string(co, "output", &bad);
        c->time_s = json_number(co, "time_s", &bad);
        const cJSON *st = cJSON_GetObjectItemCaseSensitive(co, "status");
        if (!cJSON_IsString(st) || status_from_name(st->valuestring, &c->status) != 0)
            bad = 1;
        const cJSON *ex = cJSON_GetObjectItemCaseSensitive(co, "expectations");
        if (!cJSON_IsArray(ex))
            bad = 1;
        size_t ne = (size_t)cJSON_GetArraySize(ex);
        c->expects = ne ? calloc(ne, sizeof *c->expects) : NULL;
        const cJSON *eo;
        cJSON_ArrayForEach(eo, ex) {
            suite_expect *e = &c->expects[c->n_expects++];
            e->name = dup_json_string(eo, "name", &bad);
            e->message = dup_json_string(eo, "message", &bad);
            const cJSON *p = cJSON_GetObjectItemCaseSensitive(eo, "passed");
            if (!cJSON_IsBool(p))
                bad = 1;
            e->passed = cJSON_IsTrue(p);
        }
        if (bad) {
            snprintf(err, err_len, "%s: cases[%zu]: missing or malformed field", path, i - 1);
            cJSON_Delete(root);
            suite_report_free(out);
            return -1;
        }
    }
    cJSON_Delete(root);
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
}
