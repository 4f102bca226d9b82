/*
 * memory.c — f16d_free: releases memory the library returned (JSON texts
 * from the snapshot and profile writers), so callers never mix allocators.
 */
#include <stdlib.h>

#include "f16damage.h"

F16D_API void f16d_free(void *p)
{
    free(p);
}
