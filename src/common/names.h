/*
 * names.h — "did you mean": the nearest of a list of valid names to a
 * misspelt one (names.c; the public f16d_nearest_name), and the hint the
 * library's messages append to an unknown name: the valid names and the
 * nearest.
 */
#ifndef F16D_COMMON_NAMES_H
#define F16D_COMMON_NAMES_H

#include <stddef.h>

/* Writes "(valid: a, b, c; did you mean 'b'?)" into buf, the noun before
 * the colon ("sections", "presets", ...); the suggestion only when one is
 * near. Always NUL-terminated; returns buf. */
char *f16di_names_hint(char *buf, size_t len, const char *noun, const char *name,
                       const char *const *names, size_t n);

#endif
