/*
 * batch_profile.c — the batch's damage profiles: compact events in a pool
 * shared by the aircraft (each has a region with room for ev_cap events,
 * or its own array once it outgrows it), labels in one text buffer, and
 * the random profiles, drawn by the damage subsystem's generator with one
 * seed per aircraft and episode.
 *
 * Reading and checking events (JSON, presets, one event) goes through one
 * scratch f16d_damage handle, so the messages and rules are exactly
 * f16d_damage's; so does writing a profile back as JSON.
 *
 * Per-aircraft seeds (f16d_batch_aircraft_seed), with mix the finaliser of
 * splitmix64 and phi = 0x9E3779B97F4A7C15:
 *   seed(i, e) = mix(mix(mix(seed) ^ (i + 1) phi) ^ (e + 1) phi)
 * (unsigned 64-bit arithmetic), the same on every machine; the profile of
 * aircraft i in episode e is f16d_damage_random_profile's with that seed.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "batch/batch_internal.h"

#define RANDOM_ROOM_MAX 16 /* pool room per aircraft for random profiles */

static uint64_t mix64(uint64_t z)
{
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

F16D_API uint64_t f16d_batch_aircraft_seed(uint64_t seed, size_t i, uint64_t episode)
{
    const uint64_t phi = 0x9E3779B97F4A7C15ull;
    uint64_t h = mix64(seed);
    h = mix64(h ^ (((uint64_t)i + 1u) * phi));
    return mix64(h ^ ((episode + 1u) * phi));
}

/* ------------------------------------------------------------ compact events */
static f16d_status add_label(f16d_batch *b, const char *label, uint32_t *out)
{
    *out = 0;
    if (label[0] == '\0')
        return F16D_OK;
    const size_t len = strlen(label) + 1;
    if (b->labels_len + len > UINT32_MAX - 1)
        return f16di_batch_fail(b, F16D_E_NOMEM, "profile labels: too much text");
    if (b->labels_len + len > b->labels_cap) {
        size_t cap = b->labels_cap ? b->labels_cap : 1024;
        while (cap < b->labels_len + len)
            cap *= 2;
        char *p = realloc(b->labels, cap);
        if (p == NULL)
            return f16di_batch_fail(b, F16D_E_NOMEM, "profile labels: out of memory");
        b->labels = p;
        b->labels_cap = cap;
    }
    memcpy(b->labels + b->labels_len, label, len);
    *out = (uint32_t)b->labels_len + 1u;
    b->labels_len += len;
    return F16D_OK;
}

/* ev: checked against the aircraft */
static void compact(const f16d_batch *b, const f16d_event *ev, uint32_t label, batch_event *out)
{
    memset(out, 0, sizeof *out);
    out->t_s = ev->trigger_time_s;
    out->type = (uint8_t)ev->type;
    out->label = label;
    out->target = (int16_t)f16di_event_target(b->ac, ev);
    switch (ev->type) {
    case F16D_EVENT_SECTION_LOSS:
        out->v[0] = ev->section_loss.loss_fraction;
        break;
    case F16D_EVENT_CONTROL_FAILURE:
        out->mode = (uint8_t)ev->control_failure.mode;
        out->v[0] = ev->control_failure.jam_position_rad;
        out->v[1] = ev->control_failure.efficiency;
        break;
    case F16D_EVENT_ENGINE_FAILURE:
        out->v[0] = ev->engine_failure.thrust_factor;
        out->mode = ev->engine_failure.hard_failure != 0;
        break;
    case F16D_EVENT_STRUCTURAL_CHANGE:
        out->v[0] = ev->structural_change.mass_delta_kg;
        memcpy(&out->v[1], ev->structural_change.cg_shift_m, 3 * sizeof(double));
        memcpy(&out->v[4], ev->structural_change.inertia_delta_kgm2, 6 * sizeof(double));
        break;
    }
}

void f16di_batch_expand(const batch_event *be, f16d_event *ev)
{
    memset(ev, 0, sizeof *ev);
    ev->type = (f16d_event_type)be->type;
    ev->trigger_time_s = be->t_s;
    switch (ev->type) {
    case F16D_EVENT_SECTION_LOSS:
        ev->section_loss.loss_fraction = be->v[0];
        break;
    case F16D_EVENT_CONTROL_FAILURE:
        ev->control_failure.mode = (f16d_failure_mode)be->mode;
        ev->control_failure.jam_position_rad = be->v[0];
        ev->control_failure.efficiency = be->v[1];
        break;
    case F16D_EVENT_ENGINE_FAILURE:
        ev->engine_failure.thrust_factor = be->v[0];
        ev->engine_failure.hard_failure = be->mode;
        break;
    case F16D_EVENT_STRUCTURAL_CHANGE:
        ev->structural_change.mass_delta_kg = be->v[0];
        memcpy(ev->structural_change.cg_shift_m, &be->v[1], 3 * sizeof(double));
        memcpy(ev->structural_change.inertia_delta_kgm2, &be->v[4], 6 * sizeof(double));
        break;
    }
}

/* The full event of aircraft i's k-th profile entry: names and label too. */
static void full_event(const f16d_batch *b, size_t i, size_t k, f16d_event *ev)
{
    const batch_aircraft *a = &b->air[i];
    const batch_event *be = &a->ev[k];
    f16di_batch_expand(be, ev);
    if (ev->type == F16D_EVENT_SECTION_LOSS)
        snprintf(ev->section_loss.section, sizeof ev->section_loss.section, "%s",
                 b->ac->sec[be->target].name);
    else if (ev->type == F16D_EVENT_CONTROL_FAILURE)
        snprintf(ev->control_failure.surface, sizeof ev->control_failure.surface, "%s",
                 f16d_surface_name(be->target));
    if (a->random) /* the generator's labels, by position after its sort */
        f16di_random_label(ev->label, sizeof ev->label, k, ev->type);
    else if (be->label != 0)
        snprintf(ev->label, sizeof ev->label, "%s", b->labels + be->label - 1);
}

void f16di_batch_note_next_due(batch_aircraft *a, double t_prev_s)
{
    double next = HUGE_VAL;
    for (uint32_t k = 0; k < a->ev_n; k++) {
        const batch_event *e = &a->ev[k];
        if (!e->fired && e->t_s > t_prev_s && e->t_s < next)
            next = e->t_s;
    }
    a->scan_from_s = t_prev_s;
    a->next_due_s = next;
}

/* ------------------------------------------------------------ rooms */
/* Room for n events at aircraft a (its pool region, or an own array). */
static int ensure_room(batch_aircraft *a, uint32_t n)
{
    if (n <= a->ev_cap)
        return 0;
    batch_event *p = malloc((size_t)n * sizeof *p);
    if (p == NULL)
        return -1;
    if (a->ev_n > 0)
        memcpy(p, a->ev, (size_t)a->ev_n * sizeof *p);
    if (a->ev_own)
        free(a->ev);
    a->ev = p;
    a->ev_cap = n;
    a->ev_own = 1;
    return 0;
}

static void drop_own(batch_aircraft *a)
{
    if (a->ev_own)
        free(a->ev);
    a->ev = NULL;
    a->ev_n = a->ev_cap = 0;
    a->ev_own = 0;
}

/* Every aircraft moves into a new pool (room events each, calloc'ed by
 * the caller, may be NULL for room 0) with an empty profile; the label
 * text is replaced by `labels` (may be NULL). */
static void install_pool(f16d_batch *b, batch_event *pool, uint32_t room, char *labels,
                         size_t labels_len)
{
    for (size_t i = 0; i < b->n; i++) {
        batch_aircraft *a = &b->air[i];
        drop_own(a);
        a->ev = pool != NULL ? pool + i * room : NULL;
        a->ev_cap = room;
        a->random = 0;
    }
    free(b->pool);
    b->pool = pool;
    b->pool_len = b->n * (size_t)room;
    free(b->labels);
    b->labels = labels;
    b->labels_len = b->labels_cap = labels_len;
}

static batch_event *alloc_pool(const f16d_batch *b, uint32_t room, int *fail)
{
    batch_event *pool = room > 0 ? calloc(b->n * (size_t)room, sizeof *pool) : NULL;
    *fail = room > 0 && pool == NULL;
    return pool;
}

void f16di_batch_profiles_free(f16d_batch *b)
{
    for (size_t i = 0; b->air != NULL && i < b->n; i++)
        drop_own(&b->air[i]);
    free(b->pool);
    b->pool = NULL;
    free(b->labels);
    b->labels = NULL;
    free(b->plan);
    b->plan = NULL;
    if (b->draw != NULL)
        for (unsigned w = 0; w < b->cfg.threads; w++)
            free(b->draw[w]);
    free(b->draw);
    b->draw = NULL;
}

/* After a profile change: the window rule's shortcut from the aircraft's
 * current time (events at or before it never fire, as in f16d_damage). */
static void rearm_next_due(f16d_batch *b, size_t i)
{
    batch_aircraft *a = &b->air[i];
    f16di_batch_note_next_due(a, (double)a->steps * b->cfg.sim.dt_s);
}

/* Replaces the profile of aircraft i (or all) by ev[0..n), checked. */
static f16d_status set_profile(f16d_batch *b, size_t i, const f16d_event *ev, size_t n,
                               const char *what)
{
    f16d_status st = f16di_batch_index_ok(b, i, what);
    if (st != F16D_OK)
        return st;
    if (n > UINT32_MAX / 2)
        return f16di_batch_fail(b, F16D_E_INVALID_ARG, "%s: %zu events", what, n);
    for (size_t k = 0; k < n; k++) {
        if ((st = f16d_damage_validate_event(b->scratch, &ev[k])) != F16D_OK)
            return f16di_batch_fail(b, st, "%s: %s", what, f16d_damage_errmsg(b->scratch));
    }
    uint32_t *labels = calloc(n > 0 ? n : 1, sizeof *labels);
    if (labels == NULL)
        return f16di_batch_fail(b, F16D_E_NOMEM, "%s: out of memory", what);
    if (i == F16D_BATCH_ALL) {
        /* a new pool and label text for all, installed once both exist */
        int fail = 0;
        batch_event *pool = alloc_pool(b, (uint32_t)n, &fail);
        size_t len = 0;
        for (size_t k = 0; k < n; k++)
            len += ev[k].label[0] != '\0' ? strlen(ev[k].label) + 1 : 0;
        char *text = len > 0 ? malloc(len) : NULL;
        if (fail || (len > 0 && text == NULL)) {
            free(pool);
            free(text);
            free(labels);
            return f16di_batch_fail(b, F16D_E_NOMEM, "%s: out of memory (%zu aircraft)", what,
                                    b->n);
        }
        size_t at = 0;
        for (size_t k = 0; k < n; k++) {
            if (ev[k].label[0] == '\0')
                continue;
            const size_t l = strlen(ev[k].label) + 1;
            memcpy(text + at, ev[k].label, l);
            labels[k] = (uint32_t)at + 1u;
            at += l;
        }
        install_pool(b, pool, (uint32_t)n, text, len);
    } else {
        /* room and labels first: a failure leaves the profile as it was */
        if (ensure_room(&b->air[i], (uint32_t)n) != 0)
            st = f16di_batch_fail(b, F16D_E_NOMEM, "%s: out of memory", what);
        for (size_t k = 0; k < n && st == F16D_OK; k++)
            st = add_label(b, ev[k].label, &labels[k]);
        if (st != F16D_OK) {
            free(labels);
            return st;
        }
    }
    const size_t first = i == F16D_BATCH_ALL ? 0 : i, last = i == F16D_BATCH_ALL ? b->n : i + 1;
    for (size_t j = first; j < last; j++) {
        batch_aircraft *a = &b->air[j];
        for (size_t k = 0; k < n; k++)
            compact(b, &ev[k], labels[k], &a->ev[k]);
        a->ev_n = (uint32_t)n;
        a->random = 0;
        rearm_next_due(b, j);
    }
    free(labels);
    return F16D_OK;
}

/* The profile the scratch handle holds, as an array (caller frees). */
static f16d_status scratch_events(f16d_batch *b, f16d_event **out, size_t *n)
{
    *n = f16d_damage_profile_count(b->scratch);
    *out = calloc(*n > 0 ? *n : 1, sizeof **out);
    if (*out == NULL)
        return f16di_batch_fail(b, F16D_E_NOMEM, "profile: out of memory");
    for (size_t k = 0; k < *n; k++)
        (void)f16d_damage_profile_event(b->scratch, k, &(*out)[k]);
    return F16D_OK;
}

/* ------------------------------------------------------------ public: explicit profiles */
F16D_API f16d_status f16d_batch_clear_profile(f16d_batch *batch, size_t i)
{
    if (batch == NULL)
        return F16D_E_INVALID_ARG;
    return set_profile(batch, i, NULL, 0, "clear_profile");
}

F16D_API f16d_status f16d_batch_schedule(f16d_batch *batch, size_t i, const f16d_event *event)
{
    if (batch == NULL)
        return F16D_E_INVALID_ARG;
    f16d_status st = f16di_batch_index_ok(batch, i, "schedule");
    if (st != F16D_OK)
        return st;
    if (event == NULL)
        return f16di_batch_fail(batch, F16D_E_INVALID_ARG, "schedule: event is NULL");
    if ((st = f16d_damage_validate_event(batch->scratch, event)) != F16D_OK)
        return f16di_batch_fail(batch, st, "schedule: %s", f16d_damage_errmsg(batch->scratch));
    const size_t first = i == F16D_BATCH_ALL ? 0 : i;
    const size_t last = i == F16D_BATCH_ALL ? batch->n : i + 1;
    for (size_t j = first; j < last; j++) /* room first: nothing changes on failure */
        if (ensure_room(&batch->air[j], batch->air[j].ev_n + 1u) != 0)
            return f16di_batch_fail(batch, F16D_E_NOMEM, "schedule: out of memory");
    uint32_t label = 0;
    if ((st = add_label(batch, event->label, &label)) != F16D_OK)
        return st;
    for (size_t j = first; j < last; j++) {
        batch_aircraft *a = &batch->air[j];
        if (a->random) { /* the random draw becomes an explicit profile: keep its labels */
            for (uint32_t k = 0; k < a->ev_n; k++) {
                f16d_event ev;
                full_event(batch, j, k, &ev);
                (void)add_label(batch, ev.label, &a->ev[k].label);
            }
            a->random = 0;
        }
        compact(batch, event, label, &a->ev[a->ev_n++]);
        rearm_next_due(batch, j);
    }
    return F16D_OK;
}

F16D_API f16d_status f16d_batch_parse_profile(f16d_batch *batch, size_t i, const char *json,
                                              size_t len, const char *source_name)
{
    if (batch == NULL)
        return F16D_E_INVALID_ARG;
    f16d_status st = f16di_batch_index_ok(batch, i, "parse_profile");
    if (st != F16D_OK)
        return st;
    if (json == NULL)
        return f16di_batch_fail(batch, F16D_E_INVALID_ARG, "parse_profile: text is NULL");
    if ((st = f16d_damage_parse_profile(batch->scratch, json, len, source_name)) != F16D_OK)
        return f16di_batch_fail(batch, st, "%s", f16d_damage_errmsg(batch->scratch));
    f16d_event *ev;
    size_t n;
    if ((st = scratch_events(batch, &ev, &n)) != F16D_OK)
        return st;
    st = set_profile(batch, i, ev, n, "parse_profile");
    free(ev);
    return st;
}

F16D_API f16d_status f16d_batch_load_preset(f16d_batch *batch, size_t i, const char *preset)
{
    if (batch == NULL)
        return F16D_E_INVALID_ARG;
    f16d_status st = f16di_batch_index_ok(batch, i, "load_preset");
    if (st != F16D_OK)
        return st;
    if ((st = f16d_damage_load_preset(batch->scratch, preset)) != F16D_OK)
        return f16di_batch_fail(batch, st, "%s", f16d_damage_errmsg(batch->scratch));
    f16d_event *ev;
    size_t n;
    if ((st = scratch_events(batch, &ev, &n)) != F16D_OK)
        return st;
    st = set_profile(batch, i, ev, n, "load_preset");
    free(ev);
    return st;
}

/* ------------------------------------------------------------ random profiles */
int f16di_batch_draw_random(f16d_batch *b, size_t i, unsigned worker)
{
    batch_aircraft *a = &b->air[i];
    f16di_rng r;
    f16di_random_seed(&r, f16d_batch_aircraft_seed(b->seed, i, a->episode));
    const size_t n = f16di_random_event_count(b->plan, &r);
    a->ev_n = 0;
    if (ensure_room(a, (uint32_t)n) != 0)
        return -1;
    f16d_event *ev = b->draw[worker];
    f16di_random_events_draw(b->ac, b->plan, &r, ev, n);
    for (size_t k = 0; k < n; k++)
        compact(b, &ev[k], 0, &a->ev[k]);
    a->ev_n = (uint32_t)n;
    a->random = 1;
    return 0;
}

F16D_API f16d_status f16d_batch_random_profiles(f16d_batch *batch, const f16d_random_spec *spec,
                                                uint64_t seed)
{
    if (batch == NULL)
        return F16D_E_INVALID_ARG;
    f16d_random_spec def;
    if (spec == NULL) {
        f16d_random_spec_default(&def);
        spec = &def;
    }
    f16di_random_plan *plan = malloc(sizeof *plan);
    if (plan == NULL)
        return f16di_batch_fail(batch, F16D_E_NOMEM, "random profiles: out of memory");
    char err[F16D_ERRMSG_MAX];
    f16d_status st = f16di_random_plan_make(batch->ac, spec, plan, err, sizeof err);
    if (st != F16D_OK) {
        free(plan);
        return f16di_batch_fail(batch, st, "%s", err);
    }
    const unsigned threads = batch->cfg.threads;
    f16d_event **draw = calloc(threads, sizeof *draw);
    int ok = draw != NULL;
    for (unsigned w = 0; ok && w < threads; w++) {
        draw[w] = calloc(plan->events_max > 0 ? plan->events_max : 1, sizeof **draw);
        ok = draw[w] != NULL;
    }
    const uint32_t room = plan->events_max < RANDOM_ROOM_MAX ? plan->events_max : RANDOM_ROOM_MAX;
    int fail = 0;
    batch_event *pool = ok ? alloc_pool(batch, room, &fail) : NULL;
    if (!ok || fail) {
        for (unsigned w = 0; draw != NULL && w < threads; w++)
            free(draw[w]);
        free(draw);
        free(plan);
        return f16di_batch_fail(batch, F16D_E_NOMEM, "random profiles: out of memory");
    }
    install_pool(batch, pool, room, NULL, 0);
    if (batch->draw != NULL)
        for (unsigned w = 0; w < threads; w++)
            free(batch->draw[w]);
    free(batch->draw);
    free(batch->plan);
    batch->draw = draw;
    batch->plan = plan;
    batch->seed = seed;
    for (size_t i = 0; i < batch->n; i++) {
        batch->air[i].episode = 0;
        if (f16di_batch_draw_random(batch, i, 0) != 0)
            return f16di_batch_fail(batch, F16D_E_NOMEM,
                                    "random profiles: out of memory at aircraft %zu", i);
        rearm_next_due(batch, i);
    }
    return F16D_OK;
}

/* ------------------------------------------------------------ reading */
F16D_API size_t f16d_batch_profile_count(const f16d_batch *batch, size_t i)
{
    return batch != NULL && i < batch->n ? batch->air[i].ev_n : 0;
}

F16D_API f16d_status f16d_batch_profile_event(const f16d_batch *batch, size_t i, size_t k,
                                              f16d_event *out)
{
    if (batch == NULL || out == NULL || i >= batch->n || k >= batch->air[i].ev_n)
        return F16D_E_INVALID_ARG;
    full_event(batch, i, k, out);
    return F16D_OK;
}

F16D_API f16d_status f16d_batch_profile_json(f16d_batch *batch, size_t i, char **json_out)
{
    if (batch == NULL)
        return F16D_E_INVALID_ARG;
    if (json_out == NULL || i >= batch->n)
        return f16di_batch_fail(batch, F16D_E_INVALID_ARG,
                                "profile_json: aircraft %zu of a batch of %zu%s", i, batch->n,
                                json_out == NULL ? " (no output pointer)" : "");
    f16d_damage_clear_profile(batch->scratch);
    for (uint32_t k = 0; k < batch->air[i].ev_n; k++) {
        f16d_event ev;
        full_event(batch, i, k, &ev);
        f16d_status st = f16d_damage_schedule(batch->scratch, &ev);
        if (st != F16D_OK)
            return f16di_batch_fail(batch, st, "profile_json: %s",
                                    f16d_damage_errmsg(batch->scratch));
    }
    f16d_status st = f16d_damage_profile_json(batch->scratch, json_out);
    if (st != F16D_OK)
        return f16di_batch_fail(batch, st, "profile_json: %s", f16d_damage_errmsg(batch->scratch));
    return F16D_OK;
}
