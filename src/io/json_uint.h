/*
 * json_uint.h — exact unsigned integers (seeds, counts) in JSON.
 *
 * cJSON keeps every number as a double, so an integer above 2^53 read
 * through it comes back rounded, and its printer writes 5545475690134569 as
 * 5.54547569013457e+15. These helpers write an integer as a plain JSON
 * integer token with every digit, and read one back exactly from its digits
 * in the source text (up to 2^64 - 1); a decimal string ("123") is read as
 * well, for consumers that keep big integers as strings (proto3's JSON
 * mapping does).
 *
 * Reading needs the text the tree was parsed from: f16di_json_ints_index
 * pairs every number node with its token once (O(size of the text)), then
 * each lookup is O(log n).
 */
#ifndef F16D_JSON_UINT_H
#define F16D_JSON_UINT_H

#include <stddef.h>
#include <stdint.h>

#include <cjson/cJSON.h>

#include "f16damage.h"

/* Adds v to obj as an integer token with every digit (NULL on allocation
 * failure). */
cJSON *f16di_json_add_uint(cJSON *obj, const char *name, uint64_t v);

typedef struct f16d_json_token {
    const cJSON *node;
    size_t offset, length; /* of the token in the text */
} f16d_json_token;

typedef struct f16d_json_ints {
    const char *text;
    f16d_json_token *tokens; /* sorted by node address */
    size_t n;
} f16d_json_ints;

/* Indexes the number tokens of text, which root was parsed from (the whole
 * text, by cJSON). F16D_E_NOMEM, or F16D_E_PARSE when the tree and the text
 * disagree. The text must outlive the index. */
f16d_status f16di_json_ints_index(f16d_json_ints *ix, const char *text, size_t len,
                                  const cJSON *root, char *err, size_t err_len);
void f16di_json_ints_free(f16d_json_ints *ix);

/* Reads obj.field, required, as an integer in [min, max]: an integer token
 * (no fraction, no exponent) or a string of decimal digits. ctx prefixes
 * messages ("r.json: cases[3]"); a message quotes the value as written.
 * F16D_E_PARSE on failure, *out untouched. */
f16d_status f16di_json_get_uint(const f16d_json_ints *ix, const cJSON *obj, const char *field,
                                uint64_t min, uint64_t max, const char *ctx, uint64_t *out,
                                char *err, size_t err_len);

/* Parses a whole string of decimal digits (no sign, no blanks) into *out;
 * 0 on success, -1 when it is not one or exceeds 2^64 - 1. */
int f16di_parse_uint64(const char *s, size_t len, uint64_t *out);

#endif
