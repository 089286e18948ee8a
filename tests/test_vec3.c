/* Tests of rt_vec3's inline math and rt_ray_at: exact small cases, the
 * mirror law and Snell's law. Tolerances are multiples of RT_REAL_EPSILON. */
#include "raytrace.h"
#include "check.h"
#include "shorthand.h"

#define EPS RT_REAL_EPSILON

/* |a x b| / (|a| |b|): the sine of the angle between a and b. */
static rt_real sine_between(rt_vec3 a, rt_vec3 b)
{
    return rt_vec3_length(rt_vec3_cross(a, b)) / (rt_vec3_length(a) * rt_vec3_length(b));
}

static void test_add_sub_scale_mul_are_componentwise(void)
{
    rt_vec3 a = v3(1, -2, 3), b = v3(0.5, 4, -8);
    rt_vec3 s = rt_vec3_add(a, b), d = rt_vec3_sub(a, b), k = rt_vec3_scale(a, -2);
    rt_vec3 m = rt_vec3_mul(a, b), as = rt_vec3_add_scaled(a, b, 2);
    /* every value here is a small dyadic rational, so all results are exact */
    CHECK(s.x == 1.5 && s.y == 2 && s.z == -5);
    CHECK(d.x == 0.5 && d.y == -6 && d.z == 11);
    CHECK(k.x == -2 && k.y == 4 && k.z == -6);
    CHECK(m.x == 0.5 && m.y == -8 && m.z == -24);
    CHECK(as.x == 2 && as.y == 6 && as.z == -13);
}

static void test_dot_of_3_4_12_with_itself_is_169_and_length_13(void)
{
    rt_vec3 v = v3(3, 4, 12);
    CHECK(rt_vec3_dot(v, v) == 169);
    CHECK(rt_vec3_length2(v) == 169);
    CHECK(rt_vec3_length(v) == 13); /* sqrt is correctly rounded */
}

static void test_cross_of_x_and_y_is_z_and_cross_is_orthogonal(void)
{
    rt_vec3 z = rt_vec3_cross(v3(1, 0, 0), v3(0, 1, 0));
    rt_vec3 a = v3(1, 2, 3), b = v3(-4, 0.5, 2);
    rt_vec3 c = rt_vec3_cross(a, b);
    CHECK(z.x == 0 && z.y == 0 && z.z == 1);
    /* a x b = (2*2 - 3*0.5, 3*(-4) - 1*2, 1*0.5 - 2*(-4)) = (2.5, -14, 8.5) */
    CHECK(c.x == 2.5 && c.y == -14 && c.z == 8.5);
    CHECK(rt_vec3_dot(c, a) == 0 && rt_vec3_dot(c, b) == 0);
}

static void test_normalize_gives_unit_length_in_the_same_direction(void)
{
    rt_vec3 v = v3(-0.3, 1e-3, 7.25), u = rt_vec3_normalize(v);
    CHECK_NEAR(rt_vec3_length(u), 1, 4 * EPS);
    CHECK_NEAR(sine_between(u, v), 0, 4 * EPS);
    CHECK(rt_vec3_dot(u, v) > 0);
}

static void test_normalize_of_zero_stays_zero_without_nan(void)
{
    rt_vec3 z = rt_vec3_normalize(v3(0, 0, 0));
    CHECK(z.x == 0 && z.y == 0 && z.z == 0);
    CHECK(rt_vec3_is_finite(z));
}

static void test_reflect_keeps_length_and_mirrors_the_angle(void)
{
    rt_vec3 n = v3((rt_real)1 / 3, (rt_real)2 / 3, (rt_real)2 / 3); /* unit: 1 + 4 + 4 = 9 */
    rt_vec3 d = v3(0.3, -0.5, 0.8);
    rt_vec3 r = rt_vec3_reflect(d, n);
    rt_real len = rt_vec3_length(d);
    CHECK_REL(rt_vec3_length(r), len, 8 * EPS);
    /* the normal component flips, the tangential one stays */
    CHECK_NEAR(rt_vec3_dot(r, n), -rt_vec3_dot(d, n), 8 * EPS * len);
    /* so the angle to the normal is the same: cos = |r.n| / |r| = |d.n| / |d| */
    CHECK_NEAR(rt_vec3_dot(r, n) / rt_vec3_length(r), -rt_vec3_dot(d, n) / len, 8 * EPS);
}

static void test_reflect_difference_is_along_the_normal(void)
{
    rt_vec3 n = rt_vec3_normalize(v3(1, -2, 0.5));
    rt_vec3 d = v3(0.3, -0.5, 0.8);
    rt_vec3 r = rt_vec3_reflect(d, n);
    /* r - d = -2 (d.n) n: parallel to n */
    CHECK_NEAR(sine_between(rt_vec3_sub(r, d), n), 0, 16 * EPS);
    /* r + d is tangential: perpendicular to n */
    CHECK_NEAR(rt_vec3_dot(rt_vec3_add(r, d), n), 0, 16 * EPS * rt_vec3_length(d));
}

static void test_refraction_obeys_snells_law(void)
{
    rt_vec3 n = rt_vec3_normalize(v3(0.2, 1, -0.1));
    rt_real etas[3] = {1 / (rt_real)1.5, (rt_real)1.3, (rt_real)0.7};
    int i, k;
    for (k = 0; k < 3; k++)
        for (i = 1; i < 10; i++) {
            /* a unit direction at angle i * 8 degrees from -n, in a plane containing n */
            rt_real th = (rt_real)i * 8 * RT_PI / 180;
            rt_vec3 tang = rt_vec3_normalize(rt_vec3_cross(n, v3(1, 0, 0)));
            rt_vec3 d = rt_vec3_add(rt_vec3_scale(n, -rt_real_cos(th)), rt_vec3_scale(tang, rt_real_sin(th)));
            rt_real sin_i = sine_between(d, n), sin_t;
            rt_vec3 t;
            bool ok = rt_vec3_refract(d, n, etas[k], &t);
            if (etas[k] * sin_i >= 1) {
                CHECK(!ok);
                continue;
            }
            CHECK(ok);
            if (!ok)
                continue;
            sin_t = sine_between(t, n);
            CHECK_NEAR(sin_t, etas[k] * sin_i, 16 * EPS);
            CHECK_NEAR(rt_vec3_length(t), 1, 16 * EPS);
            CHECK(rt_vec3_dot(t, n) < 0); /* through the surface */
            /* incident, normal and transmitted directions are coplanar */
            CHECK_NEAR(rt_vec3_dot(rt_vec3_cross(d, n), t), 0, 16 * EPS);
            /* and t stays on the same side of n as d along the surface */
            CHECK(rt_vec3_dot(t, tang) > 0);
        }
}

static void test_refraction_at_normal_incidence_goes_straight_through(void)
{
    rt_vec3 n = v3(0, 0, 1), t;
    CHECK(rt_vec3_refract(v3(0, 0, -1), n, 1 / (rt_real)1.5, &t));
    CHECK(t.x == 0 && t.y == 0);
    CHECK_NEAR(t.z, -1, 4 * EPS);
}

static void test_refract_returns_false_under_total_internal_reflection(void)
{
    rt_vec3 n = v3(0, 0, 1), t = v3(7, 7, 7);
    rt_real eta = 1.5; /* leaving glass: critical sine 1/1.5 = 0.667 */
    rt_vec3 beyond = v3(0.8, 0, -0.6), below = v3(0.6, 0, -0.8);
    CHECK(!rt_vec3_refract(beyond, n, eta, &t)); /* sin 0.8: 1.5 * 0.8 = 1.2 > 1 */
    CHECK(t.x == 7 && t.y == 7 && t.z == 7);      /* *out untouched */
    CHECK(rt_vec3_refract(below, n, eta, &t));    /* sin 0.6: 0.9 < 1 */
    CHECK_NEAR(t.x, 0.9, 8 * EPS);
}

static void test_max_abs_min_max_and_abs(void)
{
    rt_vec3 a = v3(-5, 2, 3), b = v3(1, -7, 3);
    rt_vec3 mn = rt_vec3_min(a, b), mx = rt_vec3_max(a, b), ab = rt_vec3_abs(a);
    CHECK(rt_vec3_max_abs(a) == 5 && rt_vec3_max_abs(b) == 7);
    CHECK(mn.x == -5 && mn.y == -7 && mn.z == 3);
    CHECK(mx.x == 1 && mx.y == 2 && mx.z == 3);
    CHECK(ab.x == 5 && ab.y == 2 && ab.z == 3);
}

static void test_is_finite_rejects_nan_and_infinity(void)
{
    volatile rt_real zero = 0;
    rt_real nan = zero / zero, inf = 1 / zero;
    CHECK(rt_vec3_is_finite(v3(RT_REAL_MAX, -RT_REAL_MAX, 0)));
    CHECK(!rt_vec3_is_finite(v3(nan, 0, 0)));
    CHECK(!rt_vec3_is_finite(v3(0, inf, 0)));
    CHECK(!rt_vec3_is_finite(v3(0, 0, -inf)));
    CHECK(!rt_real_is_finite(nan) && !rt_real_is_finite(inf) && rt_real_is_finite(1));
}

static void test_ray_at_is_origin_plus_t_direction(void)
{
    rt_ray r = rt_ray_make(v3(1, 2, 3), v3(0.5, -1, 2));
    rt_vec3 p = rt_ray_at(r, 4);
    CHECK(p.x == 3 && p.y == -2 && p.z == 11);
}

int main(void)
{
    RUN(test_add_sub_scale_mul_are_componentwise);
    RUN(test_dot_of_3_4_12_with_itself_is_169_and_length_13);
    RUN(test_cross_of_x_and_y_is_z_and_cross_is_orthogonal);
    RUN(test_normalize_gives_unit_length_in_the_same_direction);
    RUN(test_normalize_of_zero_stays_zero_without_nan);
    RUN(test_reflect_keeps_length_and_mirrors_the_angle);
    RUN(test_reflect_difference_is_along_the_normal);
    RUN(test_refraction_obeys_snells_law);
    RUN(test_refraction_at_normal_incidence_goes_straight_through);
    RUN(test_refract_returns_false_under_total_internal_reflection);
    RUN(test_max_abs_min_max_and_abs);
    RUN(test_is_finite_rejects_nan_and_infinity);
    RUN(test_ray_at_is_origin_plus_t_direction);
    return check_summary("test_vec3");
}
