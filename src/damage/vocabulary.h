/*
 * vocabulary.h — the damage subsystem's names, in one place: event types,
 * failure modes, control surfaces, section types and sides. Profiles,
 * events, geometry files, logs and messages all spell them through these
 * functions (vocabulary.c); the sections of an aircraft, by their names,
 * are the geometry's (f16di_section_index_of, geometry.c).
 */
#ifndef F16D_DAMAGE_VOCABULARY_H
#define F16D_DAMAGE_VOCABULARY_H

#include <stddef.h>

#include "f16damage.h"

/* Section types and sides of the geometry table. */
typedef enum { SEC_WING, SEC_STAB, SEC_VTAIL, SEC_CONTROL, SEC_FUSELAGE } f16d_sec_type;
typedef enum { SIDE_LEFT, SIDE_RIGHT, SIDE_CENTER } f16d_sec_side;

/* The five control surfaces an event or a section may name. */
typedef enum {
    SURF_STAB_LEFT = 0,
    SURF_STAB_RIGHT = 1,
    SURF_AILERON_LEFT = 2,
    SURF_AILERON_RIGHT = 3,
    SURF_RUDDER = 4,
    SURF_COUNT = 5,
    SURF_NONE = -1
} f16d_surface;

/* The value of a name (-1, or SURF_NONE for surfaces, when unknown), and
 * the name of a value ("?" out of range). The names of event types,
 * failure modes and surfaces are public (f16damage.h). */
int f16di_event_type_from_name(const char *s);
int f16di_failure_mode_from_name(const char *s);
int f16di_surface_from_name(const char *s);
/* "(surfaces: stab_left, ...; did you mean 'x'?)" for the unknown surface
 * `name`, into buf; returns buf. */
const char *f16di_surface_hint(const char *name, char *buf, size_t len);
const char *f16di_section_type_name(f16d_sec_type t);
int f16di_section_type_from_name(const char *s);
const char *f16di_section_side_name(f16d_sec_side s);
int f16di_section_side_from_name(const char *s);

#endif
