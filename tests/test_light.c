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
    CHECK(rt_light_check(&l) == RT_OK);
    CHECK_NEAR(l.direction.y, 0.6, 2 * EPS);
    l = rt_light_point(v3(0, 0, 0), v3(1, 0, 1));
    CHECK(rt_light_check(&l) == RT_OK);
    l = rt_light_directional(v3(0, 0, 0), v3(1, 1, 1)); /* zero direction */
    CHECK(rt_light_check(&l) == RT_ERR_INVALID_ARGUMENT);
    l = rt_light_directional(v3(0, 1, 0), v3(1, -1, 1)); /* negative radiance */
    CHECK(rt_light_check(&l) == RT_ERR_INVALID_ARGUMENT);
    l = rt_light_point(v3(nan, 0, 0), v3(1, 1, 1));
    CHECK(rt_light_check(&l) == RT_ERR_INVALID_ARGUMENT);
    l = rt_light_point(v3(0, 0, 0), v3(1, nan, 1));
    CHECK(rt_light_check(&l) == RT_ERR_INVALID_ARGUMENT);
    l = rt_light_directional(v3(0, 1, 0), v3(1, 1, 1));
    l.direction = v3(0, 2, 0); /* not unit: the constructor was bypassed */
    CHECK(rt_light_check(&l) == RT_ERR_INVALID_ARGUMENT);
}

int main(void)
{
    RUN(test_point_light_radiance_is_intensity_over_distance_squared);
    RUN(test_point_light_at_distance_13_delivers_one_169th);
    RUN(test_point_light_radiance_quarters_when_distance_doubles);
    RUN(test_point_light_sample_at_its_own_position_fails);
    RUN(test_directional_light_is_infinitely_far_with_constant_radiance);
    RUN(test_light_check_accepts_valid_lights_and_rejects_bad_ones);
    return check_summary("test_light");
}
