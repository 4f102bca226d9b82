/*
 * fuzz_common.h — what the libFuzzer targets of fuzz/ share: a copy of the
 * input with a NUL after it (the loaders take a length, but a terminator
 * catches reads past it under ASan only if it is not there, so we keep
 * both forms: `buf` is exactly `len` bytes in its own allocation), and an
 * invariant check that aborts with a message libFuzzer records as a crash.
 */
#ifndef F16D_FUZZ_COMMON_H
#define F16D_FUZZ_COMMON_H

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* A finding: print what broke and abort, so libFuzzer saves the input. */
#define FUZZ_CHECK(cond, ...)                                                                      \
    do {                                                                                           \
        if (!(cond)) {                                                                             \
            fprintf(stderr, "fuzz invariant failed at %s:%d: %s: ", __FILE__, __LINE__, #cond);    \
            fprintf(stderr, __VA_ARGS__);                                                          \
            fputc('\n', stderr);                                                                   \
            abort();                                                                               \
        }                                                                                          \
    } while (0)

/* An exact-size heap copy (no terminator: reading past len is caught). */
static inline char *fuzz_copy(const unsigned char *data, size_t len)
{
    char *p = (char *)malloc(len ? len : 1);
    if (p && len)
        memcpy(p, data, len);
    return p;
}

/* A message must be a non-empty line naming the source. */
static inline void fuzz_check_message(const char *msg, const char *source)
{
    FUZZ_CHECK(msg != NULL, "no message");
    FUZZ_CHECK(msg[0] != '\0', "empty message");
    FUZZ_CHECK(strstr(msg, source) != NULL, "message does not name '%s': %s", source, msg);
}

#endif
