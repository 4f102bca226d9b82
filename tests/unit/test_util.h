/*
 * test_util.h — helpers shared by the cmocka tests. Debian's cmocka 1.1.5
 * has no float assertions, so doubles are compared here with a relative
 * tolerance (and an absolute floor for values near zero).
 */
#ifndef F16D_TEST_UTIL_H
#define F16D_TEST_UTIL_H

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>

/* cmocka.h needs the four headers above first (its own documented order). */
#include <cmocka.h>

/* |actual - expected| <= rel * |expected| + abs_floor, with a message. */
static inline void f16d_assert_close_impl(double actual, double expected, double rel,
                                          double abs_floor, const char *what, const char *file,
                                          int line)
{
    double tol = rel * fabs(expected) + abs_floor;
    if (!(fabs(actual - expected) <= tol)) {
        print_error("%s: got %.12g, expected %.12g (tolerance %.3g, rel err %.3g)\n", what, actual,
                    expected, tol,
                    expected != 0.0 ? fabs(actual - expected) / fabs(expected) : fabs(actual));
        _fail(file, line);
    }
}
#define assert_close(actual, expected, rel)                                                        \
    f16d_assert_close_impl((actual), (expected), (rel), 0.0, #actual, __FILE__, __LINE__)
#define assert_close_abs(actual, expected, rel, abs_floor)                                         \
    f16d_assert_close_impl((actual), (expected), (rel), (abs_floor), #actual, __FILE__, __LINE__)

#endif
