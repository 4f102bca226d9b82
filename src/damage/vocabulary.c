/*
 * vocabulary.c — the names of the damage subsystem (vocabulary.h): event
 * types, failure modes, control surfaces, section types and sides.
 */
#include "damage/vocabulary.h"

#include "common/names.h"

#include <string.h>

static const char *const EVENT_NAMES[] = {"section_loss", "control_failure", "engine_failure",
                                          "structural_change"};
static const char *const MODE_NAMES[] = {"healthy", "jam", "efficiency_loss", "lost",
                                         "free_floating"};
static const char *const SURFACE_NAMES[] = {"stab_left", "stab_right", "aileron_left",
                                            "aileron_right", "rudder"};

F16D_API const char *f16d_event_type_name(f16d_event_type t)
{
    return (unsigned)t < 4u ? EVENT_NAMES[t] : "?";
}

int f16di_event_type_from_name(const char *s)
{
    int i;
    for (i = 0; s != NULL && i < 4; i++)
        if (strcmp(s, EVENT_NAMES[i]) == 0)
            return i;
    return -1;
}

F16D_API const char *f16d_failure_mode_name(f16d_failure_mode m)
{
    return (unsigned)m < 5u ? MODE_NAMES[m] : "?";
}

int f16di_failure_mode_from_name(const char *s)
{
    int i;
    for (i = 0; s != NULL && i < 5; i++)
        if (strcmp(s, MODE_NAMES[i]) == 0)
            return i;
    return -1;
}

F16D_API const char *f16d_surface_name(int surface)
{
    return surface >= 0 && surface < SURF_COUNT ? SURFACE_NAMES[surface] : "?";
}

int f16di_surface_from_name(const char *s)
{
    int i;
    for (i = 0; s != NULL && i < SURF_COUNT; i++)
        if (strcmp(s, SURFACE_NAMES[i]) == 0)
            return i;
    return SURF_NONE;
}

const char *f16di_surface_hint(const char *name, char *buf, size_t len)
{
    return f16di_names_hint(buf, len, "surfaces", name ? name : "", SURFACE_NAMES, SURF_COUNT);
}

static const char *const TYPE_NAMES[] = {"wing", "stab", "vtail", "control", "fuselage"};
static const char *const SIDE_NAMES[] = {"left", "right", "center"};

static int name_index(const char *const *names, size_t n, const char *s)
{
    size_t i;
    for (i = 0; s != NULL && i < n; i++)
        if (strcmp(names[i], s) == 0)
            return (int)i;
    return -1;
}

const char *f16di_section_type_name(f16d_sec_type t)
{
    return (unsigned)t < 5u ? TYPE_NAMES[t] : "?";
}

int f16di_section_type_from_name(const char *s)
{
    return name_index(TYPE_NAMES, 5, s);
}

const char *f16di_section_side_name(f16d_sec_side s)
{
    return (unsigned)s < 3u ? SIDE_NAMES[s] : "?";
}

int f16di_section_side_from_name(const char *s)
{
    return name_index(SIDE_NAMES, 3, s);
}
