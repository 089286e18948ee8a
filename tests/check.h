/* check.h: the test harness. Each tests/test_*.c is its own program: it calls
 * RUN(test_fn) for each test and returns check_summary(), which prints
 * "N passed, M failed" (counting test functions) and gives the exit status.
 * A check that fails prints file:line, the expression and the values. */
#ifndef CHECK_H
#define CHECK_H

#include <math.h>
#include <stdio.h>
#include <string.h>

static int check_tests_passed, check_tests_failed, check_failures_in_test;
static const char *check_current = "";

#define CHECK(cond)                                                                  \
    do {                                                                             \
        if (!(cond)) {                                                               \
            check_failures_in_test++;                                                \
            printf("  %s:%d: %s: CHECK(%s) failed\n", __FILE__, __LINE__,           \
                   check_current, #cond);                                            \
        }                                                                            \
    } while (0)

/* |a - b| <= tol, printing both values on failure. */
#define CHECK_NEAR(a, b, tol)                                                        \
    do {                                                                             \
        double check_a_ = (double)(a), check_b_ = (double)(b), check_t_ = (double)(tol); \
        if (!(fabs(check_a_ - check_b_) <= check_t_)) {                              \
            check_failures_in_test++;                                                \
            printf("  %s:%d: %s: %s = %.17g, %s = %.17g, differ by %.3g > %.3g\n",   \
                   __FILE__, __LINE__, check_current, #a, check_a_, #b, check_b_,    \
                   fabs(check_a_ - check_b_), check_t_);                             \
        }                                                                            \
    } while (0)

/* |a - b| <= tol * max(|a|, |b|) */
#define CHECK_REL(a, b, tol)                                                         \
    do {                                                                             \
        double check_ra_ = (double)(a), check_rb_ = (double)(b);                     \
        double check_m_ = fabs(check_ra_) > fabs(check_rb_) ? fabs(check_ra_) : fabs(check_rb_); \
        CHECK_NEAR(check_ra_, check_rb_, (double)(tol) * check_m_);                  \
    } while (0)

#define RUN(fn)                                                                      \
    do {                                                                             \
        check_current = #fn;                                                         \
        check_failures_in_test = 0;                                                  \
        fn();                                                                        \
        if (check_failures_in_test == 0) {                                           \
            check_tests_passed++;                                                    \
        } else {                                                                     \
            check_tests_failed++;                                                    \
            printf("FAIL %s\n", #fn);                                                \
        }                                                                            \
    } while (0)

static int check_summary(const char *program)
{
    printf("%s: %d passed, %d failed\n", program, check_tests_passed, check_tests_failed);
    printf("%d passed, %d failed\n", check_tests_passed, check_tests_failed);
    return check_tests_failed == 0 ? 0 : 1;
}

#endif
