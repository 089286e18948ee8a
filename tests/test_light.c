/* Tests of directional and point lights: what rt_light_sample delivers (unit
 * direction, distance, inverse-square radiance) and what rt_light_check
 * rejects. Tolerances are multiples of RT_REAL_EPSILON. */
#include "raytrace.h"
#include "check.h"
#include "shorthand.h"

#define EPS RT_REAL_EPSILON

static void test_point_light_radiance_is_intensity_over_distance_squared(void)
{
    /* light at (1, 2, 3); the point (1, 2, 1) is 2 away straight below it */
    rt_light l = rt_light_point(v3(1, 2, 3), v3(4, 8, 12));
    rt_vec3 dir, le;
    rt_real dist;
    CHECK(l.kind == RT_LIGHT_POINT);
    CHECK(rt_light_sample(&l, v3(1, 2, 1), &dir, &dist, &le));
    CHECK_NEAR(dist, 2, 2 * EPS);
    CHECK_NEAR(dir.x, 0, 0);
    CHECK_NEAR(dir.z, 1, 2 * EPS);
    CHECK_REL(le.x, 1, 4 * EPS);
    CHECK_REL(le.y, 2, 4 * EPS);
    CHECK_REL(le.z, 3, 4 * EPS);
}

static void test_point_light_at_distance_13_delivers_one_169th(void)
{
    /* (3, 4, 12) has length 13 */
    rt_light l = rt_light_point(v3(3, 4, 12), v3(169, 338, 0));
    rt_vec3 dir, le;
    rt_real dist;
    CHECK(rt_light_sample(&l, v3(0, 0, 0), &dir, &dist, &le));
    CHECK_NEAR(dist, 13, 13 * 2 * EPS);
    CHECK_NEAR(dir.x, 3.0 / 13, 4 * EPS);
    CHECK_NEAR(dir.y, 4.0 / 13, 4 * EPS);
    CHECK_NEAR(dir.z, 12.0 / 13, 4 * EPS);
    CHECK_REL(le.x, 1, 4 * EPS);
    CHECK_REL(le.y, 2, 4 * EPS);
    CHECK(le.z == 0);
}

static void test_point_light_radiance_quarters_when_distance_doubles(void)
{
    rt_light l = rt_light_point(v3(0, 0, 0), v3(1, 1, 1));
    rt_vec3 dir, le1, le2;
    rt_real d1, d2;
    CHECK(rt_light_sample(&l, v3(0.3, -1.1, 0.7), &dir, &d1, &le1));
    CHECK(rt_light_sample(&l, v3(0.6, -2.2, 1.4), &dir, &d2, &le2));
    CHECK_REL(d2, 2 * d1, 4 * EPS);
    CHECK_REL(le2.y, le1.y / 4, 8 * EPS);
}

static void test_point_light_sample_at_its_own_position_fails(void)
{
    rt_light l = rt_light_point(v3(1, 2, 3), v3(1, 1, 1));
    rt_vec3 dir, le;
    rt_real dist;
    CHECK(!rt_light_sample(&l, v3(1, 2, 3), &dir, &dist, &le));
}

static void test_directional_light_is_infinitely_far_with_constant_radiance(void)
{
    rt_light l = rt_light_directional(v3(1, 1, 1), v3(2, 2, 2));
    rt_vec3 dir, le;
    rt_real dist;
    CHECK(l.kind == RT_LIGHT_DIRECTIONAL);
    CHECK(rt_light_sample(&l, v3(1e6, -3, 0.5), &dir, &dist, &le));
    CHECK(dist == RT_INFINITY);
    CHECK(le.x == 2 && le.y == 2 && le.z == 2);
    /* the direction is normalised: (1, 1, 1) / sqrt 3 */
    CHECK_NEAR(dir.x, 0.57735026918962576, 2 * EPS);
    CHECK_NEAR(dir.y, 0.57735026918962576, 2 * EPS);
    CHECK_NEAR(dir.z, 0.57735026918962576, 2 * EPS);
    CHECK(rt_light_sample(&l, v3(0, 0, 0), &dir, &dist, &le) && dist == RT_INFINITY);
}

static void test_light_check_accepts_valid_lights_and_rejects_bad_ones(void)
{
    volatile rt_real zero = 0;
    rt_real nan = zero / zero;
    rt_light l = rt_light_directional(v3(0, 3, 4), v3(1, 1, 1));
    CHECK_STATUS(rt_light_check(&l), RT_OK);
    CHECK_NEAR(l.direction.y, 0.6, 2 * EPS);
    l = rt_light_point(v3(0, 0, 0), v3(1, 0, 1));
    CHECK_STATUS(rt_light_check(&l), RT_OK);
    l = rt_light_directional(v3(0, 0, 0), v3(1, 1, 1)); /* zero direction */
    CHECK_STATUS(rt_light_check(&l), RT_ERR_INVALID_ARGUMENT);
    l = rt_light_directional(v3(0, 1, 0), v3(1, -1, 1)); /* negative radiance */
    CHECK_STATUS(rt_light_check(&l), RT_ERR_INVALID_ARGUMENT);
    l = rt_light_point(v3(nan, 0, 0), v3(1, 1, 1));
    CHECK_STATUS(rt_light_check(&l), RT_ERR_INVALID_ARGUMENT);
    l = rt_light_point(v3(0, 0, 0), v3(1, nan, 1));
    CHECK_STATUS(rt_light_check(&l), RT_ERR_INVALID_ARGUMENT);
    l = rt_light_directional(v3(0, 1, 0), v3(1, 1, 1));
    l.direction = v3(0, 2, 0); /* not unit: the constructor was bypassed */
    CHECK_STATUS(rt_light_check(&l), RT_ERR_INVALID_ARGUMENT);
}

/* 1e308 / 100 = 1e306 in double; RT_REAL_MAX / 100 in either build. */
static void test_a_huge_intensity_at_distance_10_is_divided_by_100(void)
{
    rt_light l = rt_light_point(v3(0, 10, 0), v3(RT_REAL_MAX, RT_REAL_MAX / 2, 0));
    rt_vec3 dir, le;
    rt_real dist;
    CHECK(rt_light_sample(&l, v3(0, 0, 0), &dir, &dist, &le));
    CHECK_REL(dist, 10, 2 * EPS);
    CHECK_REL(le.x, RT_REAL_MAX / 100, 4 * EPS);
    CHECK_REL(le.y, RT_REAL_MAX / 200, 4 * EPS);
    CHECK(le.z == 0);
#ifndef RT_REAL_FLOAT
    l = rt_light_point(v3(0, 10, 0), v3(1e308, 1e308, 1e308));
    CHECK(rt_light_sample(&l, v3(0, 0, 0), &dir, &dist, &le));
    CHECK_REL(le.x, 1e306, 4 * EPS);
#endif
}

/* Closer than 1, I / d^2 exceeds the largest rt_real: it saturates there
 * instead of overflowing to infinity (which used to count as no light). */
static void test_radiance_that_would_overflow_saturates_at_the_largest_real(void)
{
    rt_light l = rt_light_point(v3(0, 0.5, 0), v3(RT_REAL_MAX / 2, RT_REAL_MAX / 8, 1));
    rt_vec3 dir, le;
    rt_real dist;
    CHECK(rt_light_sample(&l, v3(0, 0, 0), &dir, &dist, &le));
    CHECK(dist == (rt_real)0.5 && dir.y == 1);
    CHECK(le.x == RT_REAL_MAX);        /* 2 MAX */
    CHECK_REL(le.y, RT_REAL_MAX / 2, 4 * EPS); /* MAX / 2: still finite, unchanged */
    CHECK(le.z == 4);
}

/* d^2 underflows to 0 (or 1 / d^2 overflows) for a light 1e-170 away in
 * double (1e-25 in float): it is still found, in its direction, and its
 * radiance saturates; d^2 overflowing for a far light still gives I / d^2. */
static void test_lights_nearer_or_farther_than_d_squared_can_hold_are_still_sampled(void)
{
#ifdef RT_REAL_FLOAT
    const rt_real tiny = 1e-25f, far = 1e25f;
#else
    const rt_real tiny = 1e-170, far = 1e170;
#endif
    rt_light l = rt_light_point(v3(0, 0, tiny), v3(1, 0, 0));
    rt_vec3 dir, le;
    rt_real dist;
    CHECK(rt_light_sample(&l, v3(0, 0, 0), &dir, &dist, &le));
    CHECK(dir.x == 0 && dir.y == 0 && dir.z == 1);
    CHECK_REL(dist, tiny, 2 * EPS);
    CHECK(le.x == RT_REAL_MAX && le.y == 0 && le.z == 0);
    l = rt_light_point(v3(0, far, 0), v3(RT_REAL_MAX, 0, 0));
    CHECK(rt_light_sample(&l, v3(0, 0, 0), &dir, &dist, &le));
    CHECK(dir.y == 1);
    CHECK_REL(dist, far, 2 * EPS);
    CHECK_REL(le.x, RT_REAL_MAX / far / far, 8 * EPS);
}

/* Over distances from 1e-3 to 1e3, a light 10 times as intense never
 * delivers less in any channel, up to the largest intensities. */
static void test_a_brighter_point_light_never_delivers_less(void)
{
    rt_real i0 = RT_REAL_MAX / 16;
    int k, bad = 0;
    for (k = -30; k <= 30; k++) {
        rt_real d = rt_real_pow(10, (rt_real)k / 10);
        rt_light a = rt_light_point(v3(0, d, 0), v3(i0, i0 / 1e6f, 1));
        rt_light b = rt_light_point(v3(0, d, 0), v3(10 * i0, i0 / 1e5f, 10));
        rt_vec3 dir, la, lb;
        rt_real dist;
        if (!rt_light_sample(&a, v3(0, 0, 0), &dir, &dist, &la) ||
            !rt_light_sample(&b, v3(0, 0, 0), &dir, &dist, &lb) || !rt_vec3_is_finite(lb) ||
            lb.x < la.x || lb.y < la.y || lb.z < la.z) {
            bad++;
            printf("  d = %g: %g %g %g -> %g %g %g\n", (double)d, (double)la.x, (double)la.y,
                   (double)la.z, (double)lb.x, (double)lb.y, (double)lb.z);
        }
    }
    CHECK(bad == 0);
}

int main(void)
{
    RUN(test_point_light_radiance_is_intensity_over_distance_squared);
    RUN(test_point_light_at_distance_13_delivers_one_169th);
    RUN(test_point_light_radiance_quarters_when_distance_doubles);
    RUN(test_point_light_sample_at_its_own_position_fails);
    RUN(test_directional_light_is_infinitely_far_with_constant_radiance);
    RUN(test_light_check_accepts_valid_lights_and_rejects_bad_ones);
    RUN(test_a_huge_intensity_at_distance_10_is_divided_by_100);
    RUN(test_radiance_that_would_overflow_saturates_at_the_largest_real);
    RUN(test_lights_nearer_or_farther_than_d_squared_can_hold_are_still_sampled);
    RUN(test_a_brighter_point_light_never_delivers_less);
    return check_summary("test_light");
}
