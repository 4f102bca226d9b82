/*
 * bench_util.c — clock, the repeat-until-stable loop, the FMA yardstick,
 * the result table, and the reference flight condition and damage cases
 * shared by the sections. Uses the public API only.
 */
#define _GNU_SOURCE
#include <malloc.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "bench.h"
#include "f16damage.h"

double bench_now_ns(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return (double)ts.tv_sec * 1e9 + (double)ts.tv_nsec;
}

double bench_wall_ns(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec * 1e9 + (double)ts.tv_nsec;
}

/* ------------------------------------------------------------ statistics */
static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* Median and relative spread of v[0..n). */
static void window_stats(const double *v, int n, double *median, double *spread)
{
    double s[BENCH_MAX_RUNS];
    memcpy(s, v, (size_t)n * sizeof *s);
    qsort(s, (size_t)n, sizeof *s, cmp_double);
    *median = n % 2 ? s[n / 2] : 0.5 * (s[n / 2 - 1] + s[n / 2]);
    *spread = *median > 0.0 ? (s[n - 1] - s[0]) / *median : 0.0;
}

static double yard_probe(void); /* ns per FMA now (a short yardstick) */

int bench_measure(const bench_opts *o, bench_batch_fn fn, void *ctx, uint64_t min_iters,
                  double target_ms, bench_stat *out)
{
    uint64_t iters = min_iters ? min_iters : 1;
    double t;
    memset(out, 0, sizeof *out);
    if (o->smoke) {
        t = fn(ctx, iters);
        if (t < 0.0)
            return -1;
        out->median_ns = t / (double)iters;
        out->ratio = out->median_ns / yard_probe();
        out->runs = 1;
        return 0;
    }
    /* calibrate: grow the batch until it takes a tenth of the target */
    for (;;) {
        t = fn(ctx, iters);
        if (t < 0.0)
            return -1;
        if (t >= target_ms * 1e5 || iters > (UINT64_C(1) << 40))
            break;
        iters *= t < target_ms * 1e4 ? 10u : 2u;
    }
    double want = (double)iters * target_ms * 1e6 / (t > 1.0 ? t : 1.0);
    if (want > (double)iters)
        iters = (uint64_t)want;

    /* Each run is a batch and a short yardstick right after it: the ratio
     * of the two cancels the machine's drift; the loop stops when either
     * the times or the ratios of the last BENCH_WINDOW runs agree. */
    double v[BENCH_MAX_RUNS], r[BENCH_MAX_RUNS];
    int n = 0;
    for (;;) {
        t = fn(ctx, iters);
        if (t < 0.0)
            return -1;
        v[n] = t / (double)iters;
        r[n] = v[n] / yard_probe();
        n++;
        if (n >= BENCH_WINDOW) {
            double med, spr, rmed, rspr;
            window_stats(v + n - BENCH_WINDOW, BENCH_WINDOW, &med, &spr);
            window_stats(r + n - BENCH_WINDOW, BENCH_WINDOW, &rmed, &rspr);
            if (spr < BENCH_SPREAD_OK || rspr < BENCH_SPREAD_OK || n == BENCH_MAX_RUNS) {
                out->median_ns = med;
                out->spread = spr;
                out->ratio = rmed;
                out->ratio_spread = rspr;
                out->runs = n;
                out->stable = spr < BENCH_SPREAD_OK || rspr < BENCH_SPREAD_OK;
                return 0;
            }
        }
    }
}

/* ------------------------------------------------------------ yardstick */
static double g_fma_ns = 0.0;
static volatile double g_sink;

#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
#define HAVE_FMA_TARGET 1
__attribute__((target("fma"), noinline)) static double chain_fma(uint64_t n, double x, double a,
                                                                 double b)
{
    for (uint64_t i = 0; i < n; i++)
        x = __builtin_fma(x, a, b);
    return x;
}
#endif

__attribute__((noinline)) static double chain_muladd(uint64_t n, double x, double a, double b)
{
    for (uint64_t i = 0; i < n; i++)
        x = x * a + b;
    return x;
}

static int use_hw_fma(void)
{
#ifdef HAVE_FMA_TARGET
    __builtin_cpu_init();
    return __builtin_cpu_supports("fma");
#else
    return 0;
#endif
}

typedef struct {
    int hw;
} yard_ctx;

static double yard_batch(void *ctx, uint64_t iters)
{
    const yard_ctx *c = ctx;
    volatile double a = 0.999999999, b = 1e-9, x0 = 0.5;
    const uint64_t n = iters; /* iters = number of FMAs */
    double t0 = bench_now_ns(), x;
#ifdef HAVE_FMA_TARGET
    if (c->hw)
        x = chain_fma(n, x0, a, b);
    else
#endif
        x = chain_muladd(n, x0, a, b);
    double t1 = bench_now_ns();
    (void)c;
    g_sink = x;
    return t1 - t0;
}

static double yard_probe(void)
{
    static yard_ctx c = {-1};
    if (c.hw < 0)
        c.hw = use_hw_fma();
    const uint64_t n = UINT64_C(10000000); /* 1e7: about 12 ms */
    return yard_batch(&c, n) / (double)n;
}

void bench_yardstick(const bench_opts *o, bench_stat *out, const char **kind)
{
    yard_ctx c = {use_hw_fma()};
    *kind = c.hw ? "vfmadd (hardware FMA)" : "mul+add (no FMA unit)";
    /* the fixed loop: 1e8 dependent FMAs per run (1e6 in smoke mode) */
    const uint64_t n = o->smoke ? UINT64_C(1000000) : UINT64_C(100000000);
    double v[BENCH_MAX_RUNS];
    int runs = 0;
    memset(out, 0, sizeof *out);
    (void)yard_batch(&c, n / 10); /* warm up the clock */
    for (;;) {
        v[runs++] = yard_batch(&c, n) / (double)n;
        if (o->smoke)
            break;
        if (runs >= BENCH_WINDOW) {
            double med, spr;
            window_stats(v + runs - BENCH_WINDOW, BENCH_WINDOW, &med, &spr);
            out->median_ns = med;
            out->spread = spr;
            if (spr < BENCH_SPREAD_OK || runs == BENCH_MAX_RUNS) {
                out->stable = spr < BENCH_SPREAD_OK;
                break;
            }
        }
    }
    if (o->smoke)
        out->median_ns = v[0];
    out->runs = runs;
    g_fma_ns = out->median_ns;
}

double bench_fma_ns(void)
{
    return g_fma_ns;
}

void bench_set_fma_ns(double ns)
{
    g_fma_ns = ns;
}

/* ------------------------------------------------------------ table */
#define MAX_ROWS 64
#define MAX_NOTES 48

typedef struct row {
    char id[8], what[96], per_op[96], rate[32], spread[24], target[48];
    double ratio_ns; /* the time the ratio column divides by the mean yardstick; < 0: none */
    double ratio;    /* > 0: a ratio measured run by run (bench_measure) */
    bench_verdict v;
} row;

static row g_rows[MAX_ROWS];
static int g_nrows;
static char g_notes[MAX_NOTES][512];
static int g_nnotes;

static row *new_row(const char *id, const char *what, const char *target, bench_verdict v)
{
    if (g_nrows == MAX_ROWS)
        return NULL;
    row *r = &g_rows[g_nrows++];
    memset(r, 0, sizeof *r);
    snprintf(r->id, sizeof r->id, "%s", id);
    snprintf(r->what, sizeof r->what, "%s", what);
    snprintf(r->target, sizeof r->target, "%s", target ? target : "");
    r->ratio_ns = -1.0;
    r->v = v;
    return r;
}

static void fmt_time(char *buf, size_t n, double ns)
{
    if (ns < 1e3)
        snprintf(buf, n, "%.1f ns", ns);
    else if (ns < 1e6)
        snprintf(buf, n, "%.3f µs", ns / 1e3);
    else if (ns < 1e9)
        snprintf(buf, n, "%.2f ms", ns / 1e6);
    else
        snprintf(buf, n, "%.3f s", ns / 1e9);
}

static void fmt_si(char *buf, size_t n, double v, const char *unit)
{
    if (v >= 1e9)
        snprintf(buf, n, "%.2f G%s", v / 1e9, unit);
    else if (v >= 1e6)
        snprintf(buf, n, "%.2f M%s", v / 1e6, unit);
    else if (v >= 1e3)
        snprintf(buf, n, "%.1f k%s", v / 1e3, unit);
    else
        snprintf(buf, n, "%.1f %s", v, unit);
}

static void fmt_ratio(char *buf, size_t n, double ns)
{
    if (g_fma_ns > 0.0 && ns >= 0.0)
        fmt_si(buf, n, ns / g_fma_ns, "");
    else
        snprintf(buf, n, "-");
}

void bench_row_time(const char *id, const char *what, const bench_stat *s, const char *target,
                    bench_verdict v)
{
    row *r = new_row(id, what, target, v);
    if (!r)
        return;
    fmt_time(r->per_op, sizeof r->per_op, s->median_ns);
    fmt_si(r->rate, sizeof r->rate, s->median_ns > 0.0 ? 1e9 / s->median_ns : 0.0, "/s");
    snprintf(r->spread, sizeof r->spread, "%.1f %% / %d%s", 100.0 * s->spread, s->runs,
             s->runs > 1 && !s->stable ? " !" : "");
    r->ratio = s->ratio;
}

void bench_row_value(const char *id, const char *what, const char *value, const char *target,
                     bench_verdict v)
{
    row *r = new_row(id, what, target, v);
    if (!r)
        return;
    snprintf(r->per_op, sizeof r->per_op, "%s", value);
    snprintf(r->rate, sizeof r->rate, "-");
    snprintf(r->spread, sizeof r->spread, "-");
}

void bench_row_wall(const char *id, const char *what, double wall_s, double spread, int runs,
                    const char *target, bench_verdict v)
{
    row *r = new_row(id, what, target, v);
    if (!r)
        return;
    fmt_time(r->per_op, sizeof r->per_op, wall_s * 1e9);
    snprintf(r->rate, sizeof r->rate, "(wall)");
    /* "!" as for the in-process figures: whole-process wall times on a
     * shared machine often do not settle within the run cap */
    snprintf(r->spread, sizeof r->spread, "%.1f %% / %d%s", 100.0 * spread, runs,
             spread >= BENCH_SPREAD_OK ? " !" : "");
    r->ratio_ns = wall_s * 1e9;
}

void bench_row_na(const char *id, const char *what, const char *why, const char *target)
{
    row *r = new_row(id, what, target, BV_NA);
    if (!r)
        return;
    snprintf(r->per_op, sizeof r->per_op, "n/a");
    snprintf(r->rate, sizeof r->rate, "-");
    snprintf(r->spread, sizeof r->spread, "-");
    bench_note("%s %s: n/a (%s)", id, what, why);
}

void bench_note(const char *fmt, ...)
{
    if (g_nnotes == MAX_NOTES)
        return;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(g_notes[g_nnotes++], sizeof g_notes[0], fmt, ap);
    va_end(ap);
}

static const char *verdict_name(bench_verdict v)
{
    switch (v) {
    case BV_PASS:
        return "PASS";
    case BV_MISS:
        return "MISS";
    case BV_NA:
        return "n/a";
    case BV_NONE:
        break;
    }
    return "";
}

void bench_print_table(void)
{
    printf("| id | figure | per op / value | rate | spread / runs | ratio (FMA-eq) | target | "
           "verdict |\n");
    printf("|---|---|---:|---:|---:|---:|---|---|\n");
    for (int i = 0; i < g_nrows; i++) {
        const row *r = &g_rows[i];
        char ratio[32];
        if (r->ratio > 0.0)
            fmt_si(ratio, sizeof ratio, r->ratio, "");
        else
            fmt_ratio(ratio, sizeof ratio, r->ratio_ns);
        printf("| %s | %s | %s | %s | %s | %s | %s | %s |\n", r->id, r->what, r->per_op, r->rate,
               r->spread, ratio, r->target, verdict_name(r->v));
    }
}

void bench_print_notes(void)
{
    for (int i = 0; i < g_nnotes; i++)
        printf("- %s\n", g_notes[i]);
}

void bench_verdict_counts(int *pass, int *miss, int *na)
{
    *pass = *miss = *na = 0;
    for (int i = 0; i < g_nrows; i++) {
        *pass += g_rows[i].v == BV_PASS;
        *miss += g_rows[i].v == BV_MISS;
        *na += g_rows[i].v == BV_NA;
    }
}

/* ------------------------------------------------------------ memory */
size_t bench_heap_bytes(void)
{
    struct mallinfo2 mi = mallinfo2();
    return mi.uordblks + mi.hblkhd;
}

size_t bench_rss_bytes(void)
{
    FILE *f = fopen("/proc/self/statm", "r");
    unsigned long size = 0, resident = 0;
    if (!f)
        return 0;
    if (fscanf(f, "%lu %lu", &size, &resident) != 2)
        resident = 0;
    fclose(f);
    return (size_t)resident * (size_t)sysconf(_SC_PAGESIZE);
}

/* ------------------------------------------------------------ conditions */
int bench_trim_condition(struct f16d_state *state, struct f16d_controls *controls)
{
    f16d_sim *sim = NULL;
    if (f16d_sim_new(&sim, NULL) != F16D_OK)
        return -1;
    f16d_trim_request rq;
    memset(&rq, 0, sizeof rq);
    rq.altitude_m = 3000.0;
    rq.airspeed_mps = 150.0;
    f16d_trim_result res;
    f16d_status st = f16d_sim_trim(sim, &rq, &res);
    if (st != F16D_OK || res.status != F16D_OK) {
        fprintf(stderr, "bench: trim failed: %s\n", f16d_sim_errmsg(sim));
        f16d_sim_free(sim);
        return -1;
    }
    *state = res.state;
    *controls = res.controls;
    f16d_sim_free(sim);
    return 0;
}

static const char *const SEC6[6] = {"left_tip",  "left_mid",     "right_tip",
                                    "stab_left", "aileron_left", "rudder"};

int bench_apply_case(struct f16d_damage *damage, int n_sections)
{
    const f16d_aircraft *ac = f16d_damage_aircraft(damage);
    size_t n_all = f16d_aircraft_section_count(ac);
    for (int i = 0; i < n_sections; i++) {
        f16d_event ev;
        memset(&ev, 0, sizeof ev);
        ev.type = F16D_EVENT_SECTION_LOSS;
        if (n_sections == 6) {
            snprintf(ev.section_loss.section, sizeof ev.section_loss.section, "%s", SEC6[i]);
            ev.section_loss.loss_fraction = 1.0; /* lost */
        } else {
            /* 1 and all: the same partial loss, so only the count differs */
            f16d_section_info si;
            if (n_sections == 1) {
                snprintf(si.name, sizeof si.name, "left_tip");
            } else if ((size_t)i >= n_all || f16d_aircraft_section(ac, (size_t)i, &si) != F16D_OK) {
                return -1;
            }
            snprintf(ev.section_loss.section, sizeof ev.section_loss.section, "%s", si.name);
            ev.section_loss.loss_fraction = 0.3;
        }
        if (f16d_damage_apply(damage, &ev, 0.0) != F16D_OK) {
            fprintf(stderr, "bench: damage case %d: %s\n", n_sections, f16d_damage_errmsg(damage));
            return -1;
        }
    }
    return 0;
}
