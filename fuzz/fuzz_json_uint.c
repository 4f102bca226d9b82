/*
 * fuzz_json_uint.c — libFuzzer target for the exact-integer reader of JSON
 * reports (src/io/json_uint.h): the pairing of number tokens with cJSON's
 * nodes, and f16di_json_get_uint on every member.
 *
 * Invariants, for every text cJSON accepts whole (nothing but blanks after
 * the value, as the report reader requires):
 *  - the index always pairs tokens and nodes (the text parsed);
 *  - an integer the reader accepts below 2^53 equals cJSON's double (both
 *    are exact there), and one written as plain digits below 2^53 is
 *    accepted;
 *  - a refusal comes with a message naming the field.
 */
#include <stdint.h>

#include "fuzz_common.h"
#include "io/json_uint.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static const f16d_json_token *token_of(const f16d_json_ints *ix, const cJSON *node)
{
    for (size_t i = 0; i < ix->n; i++)
        if (ix->tokens[i].node == node)
            return &ix->tokens[i];
    return NULL;
}

static void check_members(const f16d_json_ints *ix, const cJSON *node)
{
    for (; node != NULL; node = node->next) {
        if (node->child != NULL)
            check_members(ix, node->child);
        if (!cJSON_IsObject(node))
            continue;
        for (const cJSON *m = node->child; m != NULL; m = m->next) {
            if (m->string == NULL || cJSON_GetObjectItemCaseSensitive(node, m->string) != m)
                continue; /* a repeated key: the reader sees the first */
            uint64_t v = 0;
            char err[512] = "";
            f16d_status st = f16di_json_get_uint(ix, node, m->string, 0, UINT64_MAX, "fuzz", &v,
                                                 err, sizeof err);
            FUZZ_CHECK(st == F16D_OK || strstr(err, "fuzz: field '") == err, "message: %s", err);
            if (!cJSON_IsNumber(m))
                continue;
            const f16d_json_token *t = token_of(ix, m);
            FUZZ_CHECK(t != NULL, "number '%s' not indexed", m->string);
            const char *tok = ix->text + t->offset;
            int plain = t->length > 0 && t->length <= 15; /* below 10^15 < 2^53 */
            for (size_t i = 0; plain && i < t->length; i++)
                plain = tok[i] >= '0' && tok[i] <= '9';
            if (plain)
                FUZZ_CHECK(st == F16D_OK, "plain digits %.*s refused: %s", (int)t->length, tok,
                           err);
            if (st == F16D_OK && v < (UINT64_C(1) << 53))
                FUZZ_CHECK((double)v == m->valuedouble, "%llu read, cJSON has %.17g",
                           (unsigned long long)v, m->valuedouble);
        }
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char *text = fuzz_copy(data, size);
    if (text == NULL)
        return 0;
    const char *end = NULL;
    cJSON *root = cJSON_ParseWithLengthOpts(text, size, &end, 0);
    while (root && end && end < text + size &&
           (*end == ' ' || *end == '\t' || *end == '\n' || *end == '\r'))
        end++;
    if (root != NULL && end == text + size) {
        f16d_json_ints ix;
        char err[512] = "";
        f16d_status st = f16di_json_ints_index(&ix, text, size, root, err, sizeof err);
        FUZZ_CHECK(st == F16D_OK || st == F16D_E_NOMEM, "index failed on parsed text: %s", err);
        if (st == F16D_OK)
            check_members(&ix, root);
        f16di_json_ints_free(&ix);
    }
    cJSON_Delete(root);
    free(text);
    return 0;
}
