/* check.h: the test harness. Each tests/test_*.c is its own program: it calls
 * RUN(test_fn) for each test and returns check_summary(), which prints
 * "N passed, M failed" (counting test functions; the line tools/summary.sh
 * prints and reads) and gives the exit status.
 * A check that fails prints file:line, the expression and the values:
 * CHECK_STATUS names both statuses, CHECK_IMAGE_SAME and CHECK_PIXEL say
 * which pixel and channel differ and by how much. */
#ifndef CHECK_H
#define CHECK_H

#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <string.h>

#include "raytrace/image.h"
#include "raytrace/status.h"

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

/* expr == expected, both rt_status, each evaluated once; on failure prints
 * both statuses by number and by rt_status_string. */
#define CHECK_STATUS(expr, expected)                                                 \
    do {                                                                             \
        rt_status check_got_ = (expr), check_want_ = (expected);                     \
        if (check_got_ != check_want_) {                                             \
            check_failures_in_test++;                                                \
            printf("  %s:%d: %s: %s is %d (%s), expected %s = %d (%s)\n",            \
                   __FILE__, __LINE__, check_current, #expr, (int)check_got_,        \
                   rt_status_string(check_got_), #expected, (int)check_want_,        \
                   rt_status_string(check_want_));                                   \
        }                                                                            \
    } while (0)

/* The images *a and *b have the same size and the same bits in every value
 * (as memcmp compares them: -0 differs from 0, a NaN matches only its own
 * bits). On failure prints the first value that differs, as x, y and channel,
 * both values and their difference, and how many values differ in all. */
#define CHECK_IMAGE_SAME(a, b) check_image_same((a), (b), #a, #b, __FILE__, __LINE__)

/* Channel c (0 red, 1 green, 2 blue) of pixel (x, y) of *img is within tol
 * of want (tol 0: equal); on failure prints where, both values and their
 * difference. */
#define CHECK_PIXEL(img, x, y, c, want, tol)                                         \
    check_pixel((img), (x), (y), (c), (want), (tol), #img, __FILE__, __LINE__)

static inline void check_image_same(const rt_image *a, const rt_image *b, const char *ea,
                                    const char *eb, const char *file, int line)
{
    size_t i, n, differ = 0, first = 0;
    if (!a->pixels || !b->pixels || a->width != b->width || a->height != b->height) {
        check_failures_in_test++;
        printf("  %s:%d: %s: images %s (%dx%d%s) and %s (%dx%d%s) differ in size\n", file, line,
               check_current, ea, a->width, a->height, a->pixels ? "" : ", no pixels", eb,
               b->width, b->height, b->pixels ? "" : ", no pixels");
        return;
    }
    n = (size_t)a->width * (size_t)a->height * 3;
    for (i = 0; i < n; i++)
        if (memcmp(&a->pixels[i], &b->pixels[i], sizeof(float)) != 0 && differ++ == 0)
            first = i;
    if (differ) {
        size_t px = first / 3;
        double va = a->pixels[first], vb = b->pixels[first];
        check_failures_in_test++;
        printf("  %s:%d: %s: images %s and %s differ at x = %d, y = %d, channel %d: "
               "%.9g against %.9g, difference %.3g; %lu of %lu values differ\n", file, line,
               check_current, ea, eb, (int)(px % (size_t)a->width),
               (int)(px / (size_t)a->width), (int)(first % 3), va, vb, va - vb,
               (unsigned long)differ, (unsigned long)n);
    }
}

static inline void check_pixel(const rt_image *img, int x, int y, int c, double want, double tol,
                               const char *eimg, const char *file, int line)
{
    double got;
    if (!img->pixels || x < 0 || y < 0 || x >= img->width || y >= img->height || c < 0 || c > 2) {
        check_failures_in_test++;
        printf("  %s:%d: %s: image %s (%dx%d%s) has no channel %d of pixel (%d, %d)\n", file,
               line, check_current, eimg, img->width, img->height,
               img->pixels ? "" : ", no pixels", c, x, y);
        return;
    }
    got = rt_image_at(img, x, y)[c];
    if (!(fabs(got - want) <= tol)) {
        check_failures_in_test++;
        printf("  %s:%d: %s: image %s at x = %d, y = %d, channel %d: %.9g, expected %.9g, "
               "difference %.3g > %.3g\n", file, line, check_current, eimg, x, y, c, got, want,
               got - want, tol);
    }
}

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
