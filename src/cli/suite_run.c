/*
 * suite_run.c — runs the cases of a suite in forked workers (see
 * suite_run.h and the protocol note in suite.c) and reports them.
 */
#define _POSIX_C_SOURCE 200809L
#include "cli/suite_run.h"

#include <cjson/cJSON.h>
#include <errno.h>
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "cli/cli.h"
#include "cli/scenario_adapter.h"
#include "cli/suite.h"

#define OUTPUT_KEEP_BYTES 65536

typedef struct buf {
    char *data;
    size_t len, cap;
    int truncated;
} buf;

static void buf_add(buf *b, const char *p, size_t n, size_t limit)
{
    if (b->len + n > limit) {
        b->truncated = 1;
        n = b->len < limit ? limit - b->len : 0;
    }
    if (b->len + n + 1 > b->cap) {
        size_t cap = b->cap ? b->cap : 4096;
        while (cap < b->len + n + 1)
            cap *= 2;
        char *d = realloc(b->data, cap);
        if (!d)
            return;
        b->data = d;
        b->cap = cap;
    }
    memcpy(b->data + b->len, p, n);
    b->len += n;
    b->data[b->len] = '\0';
}

typedef struct worker {
    pid_t pid;
    size_t case_index;
    int res_fd, out_fd;
    buf res, out;
    double start_s;
    int timed_out;
} worker;

static char *dup_str(const char *s)
{
    size_t n = strlen(s ? s : "") + 1;
    char *p = malloc(n);
    if (p)
        memcpy(p, s ? s : "", n);
    return p;
}

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

static volatile sig_atomic_t runner_interrupted = 0;
static void on_runner_sigint(int sig)
{
    (void)sig;
    runner_interrupted = 1;
}

/* ----------------------------------------------------------- the child */
static void write_all(int fd, const char *p, size_t n)
{
    while (n > 0) {
        ssize_t w = write(fd, p, n);
        if (w < 0 && errno == EINTR)
            continue;
        if (w <= 0)
            _exit(4);
        p += w;
        n -= (size_t)w;
    }
}

static const suite_plan *g_plan; /* the plan being executed (budgets for the workers) */

static void child_main(const char *path, uint64_t seed, int res_fd)
{
    /* Fault injection for the runner's own tests (docs/cli.md). */
    const char *crash = getenv("F16DAMAGE_TEST_CRASH_ON");
    if (crash && *crash && strstr(path, crash))
        raise(SIGSEGV);
    scen_options opt;
    memset(&opt, 0, sizeof opt);
    opt.seed = seed;
    opt.seed_given = 1;
    opt.evaluate = 1;
    if (g_plan) {
        opt.instruction_limit = g_plan->instruction_limit;
        opt.instructions_given = g_plan->instructions_given;
        opt.memory_limit_bytes = g_plan->memory_limit_bytes;
        opt.memory_given = g_plan->memory_given;
        opt.envelope_policy = g_plan->envelope_policy;
    }
    scen_outcome out;
    scen_run_file(path, &opt, &out);
    cJSON *o = cJSON_CreateObject();
    cJSON_AddStringToObject(o, "kind", scen_kind_name(out.kind));
    char *clean = suite_clean_text(out.error);
    cJSON_AddStringToObject(o, "error", clean ? clean : "");
    free(clean);
    clean = suite_clean_text(out.name);
    cJSON_AddStringToObject(o, "name", clean ? clean : "");
    free(clean);
    cJSON *ex = cJSON_AddArrayToObject(o, "expectations");
    for (size_t i = 0; i < out.n_expects; i++) {
        cJSON *e = cJSON_CreateObject();
        clean = suite_clean_text(out.expects[i].name);
        cJSON_AddStringToObject(e, "name", clean ? clean : "");
        free(clean);
        cJSON_AddBoolToObject(e, "passed", out.expects[i].passed);
        clean = suite_clean_text(out.expects[i].message);
        cJSON_AddStringToObject(e, "message", clean ? clean : "");
        free(clean);
        cJSON_AddItemToArray(ex, e);
    }
    scen_outcome_free(&out);
    char *text = cJSON_PrintUnformatted(o);
    cJSON_Delete(o);
    if (!text)
        _exit(5);
    fflush(stdout);
    write_all(res_fd, text, strlen(text));
    close(res_fd);
    _exit(0);
}

static int spawn(worker *w, const char *path, uint64_t seed)
{
    int rp[2], op[2];
    if (pipe(rp) != 0)
        return -1;
    if (pipe(op) != 0) {
        close(rp[0]);
        close(rp[1]);
        return -1;
    }
    fflush(stdout);
    fflush(stderr);
    pid_t pid = fork();
    if (pid < 0) {
        close(rp[0]);
        close(rp[1]);
        close(op[0]);
        close(op[1]);
        return -1;
    }
    if (pid == 0) {
        signal(SIGINT, SIG_DFL);
        close(rp[0]);
        close(op[0]);
        int devnull = open("/dev/null", O_RDONLY);
        if (devnull >= 0) {
            dup2(devnull, 0);
            close(devnull);
        }
        dup2(op[1], 1);
        dup2(op[1], 2);
        close(op[1]);
        child_main(path, seed, rp[1]);
    }
    close(rp[1]);
    close(op[1]);
    memset(w, 0, sizeof *w);
    w->pid = pid;
    w->res_fd = rp[0];
    w->out_fd = op[0];
    w->start_s = now_s();
    return 0;
}

/* -------------------------------------------------------- finishing */
static void set_error(suite_case *c, case_status st, const char *kind, const char *msg)
{
    c->status = st;
    free(c->error_kind);
    free(c->error);
    c->error_kind = dup_str(kind);
    c->error = dup_str(msg);
}

static void finish(worker *w, suite_case *c, int wstatus, double timeout_s)
{
    c->time_s = now_s() - w->start_s;
    if (w->out.truncated)
        buf_add(&w->out, "\n[output truncated]\n", 20, OUTPUT_KEEP_BYTES + 64);
    c->output = dup_str(w->out.data ? w->out.data : "");
    char msg[256];
    if (w->timed_out) {
        snprintf(msg, sizeof msg, "timed out after %g s (killed)", timeout_s);
        set_error(c, CASE_ERROR, "timeout", msg);
        return;
    }
    if (WIFSIGNALED(wstatus)) {
        snprintf(msg, sizeof msg, "worker crashed: killed by signal %d (%s)", WTERMSIG(wstatus),
                 strsignal(WTERMSIG(wstatus)));
        set_error(c, CASE_ERROR, "crash", msg);
        return;
    }
    cJSON *o = w->res.data ? cJSON_Parse(w->res.data) : NULL;
    const cJSON *kind = cJSON_GetObjectItemCaseSensitive(o, "kind");
    if (!o || !cJSON_IsString(kind) || (WIFEXITED(wstatus) && WEXITSTATUS(wstatus) != 0)) {
        snprintf(msg, sizeof msg, "worker crashed: exited with status %d without a result",
                 WIFEXITED(wstatus) ? WEXITSTATUS(wstatus) : -1);
        set_error(c, CASE_ERROR, "crash", msg);
        cJSON_Delete(o);
        return;
    }
    const char *k = kind->valuestring;
    const char *err = cJSON_GetStringValue(cJSON_GetObjectItemCaseSensitive(o, "error"));
    free(c->name);
    c->name = dup_str(cJSON_GetStringValue(cJSON_GetObjectItemCaseSensitive(o, "name")));
    const cJSON *ex = cJSON_GetObjectItemCaseSensitive(o, "expectations");
    size_t n = (size_t)cJSON_GetArraySize(ex);
    c->expects = n ? calloc(n, sizeof *c->expects) : NULL;
    const cJSON *e;
    size_t failed = 0;
    cJSON_ArrayForEach(e, ex) {
        if (!c->expects)
            break;
        suite_expect *x = &c->expects[c->n_expects++];
        x->name = dup_str(cJSON_GetStringValue(cJSON_GetObjectItemCaseSensitive(e, "name")));
        x->passed = cJSON_IsTrue(cJSON_GetObjectItemCaseSensitive(e, "passed"));
        x->message = dup_str(cJSON_GetStringValue(cJSON_GetObjectItemCaseSensitive(e, "message")));
        failed += !x->passed;
    }
    if (strcmp(k, "ok") == 0)
        c->status = failed ? CASE_FAIL : CASE_PASS;
    else if (strcmp(k, "load_error") == 0)
        set_error(c, CASE_LOAD_ERROR, k, err);
    else if (strcmp(k, "not_a_scenario") == 0)
        set_error(c, CASE_SKIP, k, err);
    else
        set_error(c, CASE_ERROR, k, err);
    cJSON_Delete(o);
}

/* -------------------------------------------------------- progress */
static void progress(const suite_report *r, size_t done, const suite_totals *t, const char *last)
{
    (void)r;
    printf("\r\033[K[%zu/%zu] %zu passed, %zu failed, %zu errors  %s", done, r->n_cases,
           t->passed, t->failed, t->errors + t->load_errors, last ? last : "");
    fflush(stdout);
}

static void print_problem_summary(const suite_report *r)
{
    for (size_t i = 0; i < r->n_cases; i++) {
        const suite_case *c = &r->cases[i];
        if (c->status == CASE_PASS || c->status == CASE_SKIP)
            continue;
        printf("%s %s [seed %llu]\n", c->status == CASE_FAIL ? "FAIL " : "ERROR", c->path,
               (unsigned long long)c->seed);
        if (c->status != CASE_FAIL)
            printf("    %s: %s\n", c->error_kind, c->error);
        for (size_t k = 0; k < c->n_expects; k++)
            if (!c->expects[k].passed)
                printf("    not ok: %s: %s\n", c->expects[k].name, c->expects[k].message);
    }
}

/* -------------------------------------------------------- scheduler */
int suite_execute(const suite_plan *plan)
{
    g_plan = plan;
    suite_report rep;
    memset(&rep, 0, sizeof rep);
    rep.seed = plan->seed;
    rep.repeat = plan->repeat;
    rep.shard_k = plan->shard_k;
    rep.shard_n = plan->shard_n;
    time_t wall = time(NULL);
    struct tm tmv;
    gmtime_r(&wall, &tmv);
    strftime(rep.timestamp, sizeof rep.timestamp, "%Y-%m-%dT%H:%M:%SZ", &tmv);

    size_t total = plan->n_files * plan->repeat;
    rep.cases = total ? calloc(total, sizeof *rep.cases) : NULL;
    if (total && !rep.cases) {
        cli_error("test", "out of memory");
        return CLI_FAULT;
    }
    /* Round-robin over the sorted (path, repeat) list: deterministic,
     * balanced, and every case lands in exactly one shard. */
    for (size_t i = 0; i < total; i++) {
        if (i % plan->shard_n != plan->shard_k - 1)
            continue;
        suite_case *c = &rep.cases[rep.n_cases++];
        c->path = dup_str(plan->files[i / plan->repeat]);
        c->repeat = (unsigned)(i % plan->repeat);
        c->seed = suite_case_seed(plan->seed, c->repeat);
        c->error_kind = dup_str("");
        c->error = dup_str("");
        c->name = dup_str("");
    }
    if (plan->list_only) {
        for (size_t i = 0; i < rep.n_cases; i++)
            printf("%s\t%u\t%llu\n", rep.cases[i].path, rep.cases[i].repeat,
                   (unsigned long long)rep.cases[i].seed);
        suite_report_free(&rep);
        return CLI_OK;
    }
    if (rep.n_cases == 0)
        fprintf(stderr, "f16damage test: no scenario files in this shard (%u/%u)\n",
                plan->shard_k, plan->shard_n);

    int progress_mode = !plan->tap && isatty(STDOUT_FILENO);
    if (!progress_mode)
        suite_tap_plan(stdout, rep.n_cases);
    struct sigaction sa, old_sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_runner_sigint;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, &old_sa);

    unsigned jobs = plan->jobs ? plan->jobs : 1;
    worker *ws = calloc(jobs, sizeof *ws);
    struct pollfd *pfd = calloc(2 * (size_t)jobs, sizeof *pfd);
    char *done = rep.n_cases ? calloc(rep.n_cases, 1) : NULL;
    size_t next = 0, printed = 0, finished = 0, running = 0;
    int fault = 0;
    double t0 = now_s();
    suite_totals tot;
    memset(&tot, 0, sizeof tot);
    if (!ws || !pfd || (rep.n_cases && !done))
        fault = 1;

    while (!fault && !runner_interrupted && (next < rep.n_cases || running > 0)) {
        for (unsigned j = 0; j < jobs && next < rep.n_cases; j++) {
            if (ws[j].pid)
                continue;
            if (spawn(&ws[j], rep.cases[next].path, rep.cases[next].seed) != 0) {
                cli_error("test", "cannot start a worker: %s", strerror(errno));
                fault = 1;
                break;
            }
            ws[j].case_index = next++;
            running++;
        }
        size_t np = 0;
        double now = now_s(), wait_s = 0.25;
        for (unsigned j = 0; j < jobs; j++) {
            if (!ws[j].pid)
                continue;
            double left = ws[j].start_s + plan->timeout_s - now;
            if (left < wait_s)
                wait_s = left > 0 ? left : 0;
            if (ws[j].res_fd >= 0)
                pfd[np++] = (struct pollfd){ws[j].res_fd, POLLIN, 0};
            if (ws[j].out_fd >= 0)
                pfd[np++] = (struct pollfd){ws[j].out_fd, POLLIN, 0};
        }
        if (np > 0 && poll(pfd, (nfds_t)np, (int)(wait_s * 1000) + 1) < 0 && errno != EINTR) {
            fault = 1;
            break;
        }
        char chunk[8192];
        for (unsigned j = 0; j < jobs; j++) {
            worker *w = &ws[j];
            if (!w->pid)
                continue;
            int *fds[2] = {&w->res_fd, &w->out_fd};
            buf *bufs[2] = {&w->res, &w->out};
            for (int k = 0; k < 2; k++) {
                if (*fds[k] < 0)
                    continue;
                struct pollfd one = {*fds[k], POLLIN, 0};
                if (poll(&one, 1, 0) <= 0)
                    continue;
                ssize_t n = read(*fds[k], chunk, sizeof chunk);
                if (n > 0)
                    buf_add(bufs[k], chunk, (size_t)n, k == 0 ? (size_t)1 << 30 : OUTPUT_KEEP_BYTES);
                else if (n == 0 || (errno != EINTR && errno != EAGAIN)) {
                    close(*fds[k]);
                    *fds[k] = -1;
                }
            }
            int status = 0;
            pid_t got = 0;
            if (w->res_fd < 0 && w->out_fd < 0) {
                got = waitpid(w->pid, &status, 0);
            } else if (now_s() - w->start_s > plan->timeout_s) {
                kill(w->pid, SIGKILL);
                w->timed_out = 1;
                got = waitpid(w->pid, &status, 0);
            }
            if (got == w->pid) {
                if (w->res_fd >= 0)
                    close(w->res_fd);
                if (w->out_fd >= 0)
                    close(w->out_fd);
                suite_case *c = &rep.cases[w->case_index];
                finish(w, c, status, plan->timeout_s);
                free(w->res.data);
                free(w->out.data);
                done[w->case_index] = 1;
                memset(w, 0, sizeof *w);
                running--;
                finished++;
                suite_totals_of(&(suite_report){.cases = rep.cases, .n_cases = rep.n_cases}, &tot);
                /* Totals over unfinished cases count them as passed; fix up. */
                tot.passed -= rep.n_cases - finished;
                if (progress_mode) {
                    progress(&rep, finished, &tot, c->path);
                } else {
                    while (printed < rep.n_cases && done[printed]) {
                        suite_tap_case(stdout, &rep.cases[printed], printed + 1);
                        printed++;
                    }
                    fflush(stdout);
                }
            }
        }
    }
    if (runner_interrupted || fault) {
        for (unsigned j = 0; ws && j < jobs; j++)
            if (ws[j].pid) {
                kill(ws[j].pid, SIGKILL);
                waitpid(ws[j].pid, NULL, 0);
                if (ws[j].res_fd >= 0)
                    close(ws[j].res_fd);
                if (ws[j].out_fd >= 0)
                    close(ws[j].out_fd);
                free(ws[j].res.data);
                free(ws[j].out.data);
            }
    }
    sigaction(SIGINT, &old_sa, NULL);
    rep.time_s = now_s() - t0;
    free(ws);
    free(pfd);
    free(done);
    int rc;
    if (runner_interrupted || fault) {
        if (progress_mode)
            putchar('\n');
        cli_error("test", "%s after %zu of %zu cases; no reports written",
                  runner_interrupted ? "interrupted" : "internal fault", finished, rep.n_cases);
        suite_report_free(&rep);
        return CLI_FAULT;
    }
    suite_totals_of(&rep, &tot);
    if (progress_mode) {
        putchar('\n');
        print_problem_summary(&rep);
    }
    printf("# %zu cases: %zu passed, %zu failed, %zu errors, %zu load errors, %zu skipped; "
           "%zu/%zu expectations failed; %.2f s\n",
           tot.cases, tot.passed, tot.failed, tot.errors, tot.load_errors, tot.skipped,
           tot.expectations_failed, tot.expectations, rep.time_s);
    rc = suite_exit_code(&rep);
    char err[512];
    if (plan->junit_path && suite_write_junit(plan->junit_path, &rep, err, sizeof err) != 0) {
        cli_error("test", "--junit: %s", err);
        rc = CLI_FAULT;
    }
    if (plan->json_path && suite_write_json(plan->json_path, &rep, err, sizeof err) != 0) {
        cli_error("test", "--json: %s", err);
        rc = CLI_FAULT;
    }
    suite_report_free(&rep);
    return rc;
}
