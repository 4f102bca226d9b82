/*
 * l_limits.c — the engine's limits (l_engine.h): which was hit and its
 * message, the hook that enforces them, and the CPU-time watchdog.
 *
 * Once a limit is hit (memory, CPU time, the opt-in instruction budget) or
 * an interrupt arrives, the hook is armed at every VM instruction of every
 * thread that can run (the main thread, the callback thread, the
 * coroutines being resumed or closed: l_sandbox.c tracks them) and raises
 * the limit's error until it reaches the engine's own lua_pcall, so a
 * script's pcall cannot swallow it. Without a limit hit there is no hook,
 * unless the instruction budget counts instructions.
 *
 * The watchdog: a POSIX timer on the CPU clock of the thread that made the
 * engine sends SIGXCPU to that thread every L_WD_TICK_S of its CPU time;
 * the handler counts the ticks of the running top-level call and, once they
 * pass
 *   cpu_limit_s + cpu_per_sim_s * (simulated seconds stepped in the call),
 * sets the engine's flag and arms the hook on every thread that can run (as
 * lua.c does for SIGINT): the script stops at its next VM instruction,
 * whichever coroutine runs it and whatever pcall it is in. If it cannot be
 * stopped there (a long C library call, a __gc loop, where no hook runs),
 * the host's hard stop is called after cpu_grace_s more CPU seconds, also
 * after an interrupt (f16d_lua_interrupt).
 *
 * Nothing costs per instruction or per step: a call that stays within its
 * limit only takes a tick signal every 50 ms of CPU. The handler is
 * async-signal-safe: it reads and writes the engine's sig_atomic_t flags,
 * calls lua_sethook (signal-safe by design) and the host's hard stop. It
 * finds the engine through a small table (the timer carries the index), so
 * a tick delivered after the engine is gone finds an empty entry.
 * Linux only (a per-thread CPU clock timer); elsewhere there is no watchdog.
 */
#define _GNU_SOURCE /* SIGEV_THREAD_ID, gettid */
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "l_engine.h"

/* ---------------------------------------------------------- the limits */
l_limit f16di_lua_limit_hit(const struct f16d_lua *e)
{
    if (e->interrupted)
        return L_LIMIT_INTERRUPT;
    if (e->mem_exceeded)
        return L_LIMIT_MEMORY;
    if (e->cpu_exceeded)
        return L_LIMIT_CPU;
    if (e->budget_exceeded)
        return L_LIMIT_INSTRUCTIONS;
    return L_LIMIT_NONE;
}

/* A message names only the limit that was hit, with its value. */
void f16di_lua_limit_message(const struct f16d_lua *e, l_limit which, char *buf, size_t n)
{
    switch (which) {
    case L_LIMIT_INTERRUPT:
        if (isfinite(e->t_reached))
            snprintf(buf, n, "interrupted at t = %.6g s", e->t_reached);
        else
            snprintf(buf, n, "interrupted");
        break;
    case L_LIMIT_MEMORY:
        snprintf(buf, n, "memory limit exceeded (%.6g MiB)",
                 (double)e->cfg.memory_limit_bytes / 1048576.0);
        break;
    case L_LIMIT_CPU:
        snprintf(buf, n,
                 "CPU time limit exceeded (%.6g s plus %.6g s per simulated second; %.6g s "
                 "simulated)",
                 e->cfg.cpu_limit_s, e->cfg.cpu_per_sim_s, e->sim_credit_s);
        break;
    case L_LIMIT_INSTRUCTIONS:
        snprintf(buf, n, "instruction budget exceeded (%llu instructions)",
                 (unsigned long long)e->cfg.instruction_limit);
        break;
    default:
        snprintf(buf, n, "no limit");
        break;
    }
}

static void hook(lua_State *L, lua_Debug *ar);

void f16di_lua_arm_all(struct f16d_lua *e)
{
    /* lua_sethook may be called asynchronously (lua.c does from SIGINT) */
    if (e->L)
        lua_sethook(e->L, hook, LUA_MASKCOUNT, 1);
    if (e->ctx && e->ctx->cb_L)
        lua_sethook(e->ctx->cb_L, hook, LUA_MASKCOUNT, 1);
    int n = e->n_running;
    for (int i = 0; i < n && i < L_MAX_RUNNING; i++)
        if (e->running[i])
            lua_sethook(e->running[i], hook, LUA_MASKCOUNT, 1);
}

static struct f16d_lua *engine_of(lua_State *L)
{
    void *ud;
    lua_getallocf(L, &ud);
    return (struct f16d_lua *)ud;
}

void f16di_lua_raise_limit(lua_State *L, struct f16d_lua *e)
{
    l_limit which = f16di_lua_limit_hit(e);
    if (which == L_LIMIT_NONE)
        return;
    char msg[200];
    f16di_lua_arm_all(e); /* every thread that can run re-raises it */
    f16di_lua_limit_message(e, which, msg, sizeof msg);
    luaL_error(L, "%s", msg);
}

static void hook(lua_State *L, lua_Debug *ar)
{
    struct f16d_lua *e = engine_of(L);
    (void)ar;
    f16di_lua_raise_limit(L, e);
    if (e->cfg.instruction_limit) {
        /* counting: back to (or on at) one check per L_HOOK_STEP instructions */
        lua_sethook(L, hook, LUA_MASKCOUNT, L_HOOK_STEP);
        e->instr_count += L_HOOK_STEP;
        if (e->instr_count > e->cfg.instruction_limit) {
            e->budget_exceeded = 1;
            f16di_lua_raise_limit(L, e);
        }
    } else {
        lua_sethook(L, NULL, 0, 0); /* armed for a limit no longer hit (a new call) */
    }
}

static void set_base_hook(struct f16d_lua *e, lua_State *T)
{
    if (e->cfg.instruction_limit)
        lua_sethook(T, hook, LUA_MASKCOUNT, L_HOOK_STEP);
    else
        lua_sethook(T, NULL, 0, 0);
}

void f16di_lua_budget_reset(struct f16d_lua *e, int begin)
{
    e->instr_count = 0;
    e->budget_exceeded = 0;
    e->mem_exceeded = 0;
    e->cpu_exceeded = 0;
    e->interrupted = 0;
    e->t_reached = (double)NAN;
    e->n_running = 0;
    if (begin)
        e->sim_credit_s = 0.0;
    char probe;
#if defined(__GNUC__)
    e->stack_base = begin ? (char *)__builtin_frame_address(0) : NULL;
    (void)probe;
#else
    e->stack_base = begin ? &probe : NULL;
#endif
    set_base_hook(e, e->L);
    if (e->ctx && e->ctx->cb_L)
        set_base_hook(e, e->ctx->cb_L);
    f16di_lua_watchdog_call(e, begin);
}

#if defined(__linux__) && defined(SIGEV_THREAD_ID)
#define WD_SIGNAL SIGXCPU
#define WD_SLOTS 64

static struct f16d_lua *volatile wd_engine[WD_SLOTS];
static timer_t wd_timer[WD_SLOTS];

static void on_tick(int sig, siginfo_t *si, void *uc)
{
    (void)sig;
    (void)uc;
    if (si->si_code != SI_TIMER)
        return; /* a SIGXCPU the kernel or another process sent: not ours */
    int slot = si->si_value.sival_int;
    if (slot < 0 || slot >= WD_SLOTS)
        return;
    struct f16d_lua *e = wd_engine[slot];
    if (!e || !e->wd.active)
        return;
    l_watchdog *w = &e->wd;
    w->ticks = w->ticks + 1;
    if (!w->tripped) {
        const double used = w->ticks * L_WD_TICK_S;
        const double allowed = e->cfg.cpu_limit_s + e->cfg.cpu_per_sim_s * e->sim_credit_s;
        if (e->cfg.cpu_limit_s > 0.0 && used > allowed) {
            e->cpu_exceeded = 1;
            w->tripped = 1;
            w->grace = 0;
            f16di_lua_arm_all(e);
        } else if (e->interrupted) { /* an interrupt: the grace period runs too */
            w->tripped = 1;
            w->grace = 0;
        }
        return;
    }
    w->grace = w->grace + 1;
    f16di_lua_arm_all(e); /* again: a coroutine may have started since */
    if (w->grace * L_WD_TICK_S >= e->cfg.cpu_grace_s && e->cfg.hard_stop)
        e->cfg.hard_stop(e->cfg.hard_stop_user);
}

static int install_handler(void)
{
    static int installed;
    if (installed)
        return 0;
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_sigaction = on_tick;
    sa.sa_flags = SA_SIGINFO | SA_RESTART;
    sigemptyset(&sa.sa_mask);
    if (sigaction(WD_SIGNAL, &sa, NULL) != 0)
        return -1;
    installed = 1;
    return 0;
}

void f16di_lua_watchdog_start(struct f16d_lua *e)
{
    e->wd.slot = -1;
    if (!(e->cfg.cpu_limit_s > 0.0) && !e->cfg.hard_stop)
        return; /* no limit and no hard stop: nothing to watch */
    int slot = -1;
    for (int i = 0; i < WD_SLOTS && slot < 0; i++)
        if (!wd_engine[i])
            slot = i;
    if (slot < 0 || install_handler() != 0)
        return; /* more engines than slots: this one runs unwatched */
    struct sigevent sev;
    memset(&sev, 0, sizeof sev);
    sev.sigev_notify = SIGEV_THREAD_ID;
    sev.sigev_signo = WD_SIGNAL;
    sev.sigev_value.sival_int = slot;
    sev._sigev_un._tid = gettid(); /* sigev_notify_thread_id */
    if (timer_create(CLOCK_THREAD_CPUTIME_ID, &sev, &wd_timer[slot]) != 0)
        return;
    wd_engine[slot] = e;
    e->wd.slot = slot;
    struct itimerspec its;
    memset(&its, 0, sizeof its);
    its.it_interval.tv_nsec = (long)(L_WD_TICK_S * 1e9);
    its.it_value = its.it_interval;
    if (timer_settime(wd_timer[slot], 0, &its, NULL) != 0) {
        f16di_lua_watchdog_stop(e);
        return;
    }
}

void f16di_lua_watchdog_stop(struct f16d_lua *e)
{
    if (e->wd.slot < 0)
        return;
    wd_engine[e->wd.slot] = NULL; /* first: a late tick then finds no engine */
    timer_delete(wd_timer[e->wd.slot]);
    e->wd.slot = -1;
}

#else /* no per-thread CPU clock timer: no watchdog */

void f16di_lua_watchdog_start(struct f16d_lua *e)
{
    e->wd.slot = -1;
}

void f16di_lua_watchdog_stop(struct f16d_lua *e)
{
    (void)e;
}

#endif

void f16di_lua_watchdog_call(struct f16d_lua *e, int begin)
{
    l_watchdog *w = &e->wd;
    w->active = 0; /* the handler leaves the counts alone meanwhile */
    w->ticks = 0;
    w->tripped = 0;
    w->grace = 0;
    w->active = begin;
}
