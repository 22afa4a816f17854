/* Shared helpers for the cmocka tests. */
#ifndef TESTS_TESTUTIL_H
#define TESTS_TESTUTIL_H

#include <math.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <stdio.h>
#include <cmocka.h>

#define PI 3.14159265358979323846
#define DEG (PI / 180.0)
#define WE 7.2921150e-5

/* |got − want| <= tol, with both values printed on failure */
#define CHECK_CLOSE(got, want, tol)                                                     \
    do {                                                                                \
        double g_ = (got), w_ = (want), t_ = (tol);                                     \
        if (!(fabs(g_ - w_) <= t_)) {                                                   \
            print_error("%s = %.17g, want %.17g +- %.3g (diff %.3g)\\n", #got, g_, w_, t_, \
                        g_ - w_);                                                       \
            fail();                                                                     \
        }                                                                               \
    } while (0)

/* x <= limit */
#define CHECK_LE(x, limit)                                                              \
    do {                                                                                \
        double x_ = (x), l_ = (limit);                                                  \
        if (!(x_ <= l_)) {                                                              \
            print_error("%s = %.9g exceeds %s = %.9g\\n", #x, x_, #limit, l_);          \
            fail();                                                                     \
        }                                                                               \
    } while (0)

/* angle difference wrapped to (−π, π] */
static inline double angle_diff(double a, double b) { return remainder(a - b, 2.0 * PI); }

#endif
