/* Tests of sphere, plane and capped-cylinder intersection and of
 * rt_ray_spawn: hand-computed roots, hit points and normals, roots within a
 * few ulps of a long double evaluation for far, tiny and grazing cases, and a
 * fixed-seed random check that spawned rays never find the surface they leave,
 * at scales 1e-4 to 1e6. Tolerances are multiples of RT_REAL_EPSILON. */
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include "raytrace.h"
#include "check.h"
#include "shorthand.h"

#define EPS RT_REAL_EPSILON

static rt_ray ray(rt_vec3 o, rt_vec3 d)
{
    return rt_ray_make(o, d);
}

/* |x - ref| in units of the spacing of rt_real at ref. */
static double ulps(rt_real x, long double ref)
{
    rt_real a = (rt_real)fabsl(ref);
    rt_real ulp = NEXTAFTER(a, RT_INFINITY) - a;
    return (double)(fabsl((long double)x - ref) / ulp);
}

#define CHECK_VEC_NEAR(a, b, tol)                                                    \
    do {                                                                             \
        CHECK_NEAR((a).x, (b).x, tol);                                               \
        CHECK_NEAR((a).y, (b).y, tol);                                               \
        CHECK_NEAR((a).z, (b).z, tol);                                               \
    } while (0)

/* Roots of |o + t d - c|^2 = r^2 in long double from the same rt_real inputs:
 * t = (b -+ sqrt(a (r^2 - |l|^2))) / a with b = -(o - c).d, a = d.d and l the
 * point of the line nearest c (relative to c). For the far sphere below, l
 * comes from cancelling terms of 1e6, which leaves it good to 1e6 * 2^-64 =
 * 5e-14 in x86's 64-bit long double: the roots are then exact to a 2000th
 * of an ulp of 1e6 in double. (Where long double is double, the reference is
 * only as good as a careful double evaluation.) proj, if not NULL, is a unit
 * axis to project out first (the infinite cylinder). */
static int roots_reference(rt_vec3 c, rt_real r, rt_ray ry, const rt_vec3 *proj, long double t[2])
{
    long double f[3], d[3], l[3], a = 0, b = 0, ll = 0, disc, s;
    int i;
    f[0] = (long double)ry.origin.x - c.x;
    f[1] = (long double)ry.origin.y - c.y;
    f[2] = (long double)ry.origin.z - c.z;
    d[0] = ry.direction.x;
    d[1] = ry.direction.y;
    d[2] = ry.direction.z;
    if (proj) {
        long double k[3], fk = 0, dk = 0;
        k[0] = proj->x;
        k[1] = proj->y;
        k[2] = proj->z;
        for (i = 0; i < 3; i++) {
            fk += f[i] * k[i];
            dk += d[i] * k[i];
        }
        for (i = 0; i < 3; i++) {
            f[i] -= fk * k[i];
            d[i] -= dk * k[i];
        }
    }
    for (i = 0; i < 3; i++) {
        a += d[i] * d[i];
        b -= f[i] * d[i];
    }
    for (i = 0; i < 3; i++) {
        l[i] = f[i] + d[i] * (b / a);
        ll += l[i] * l[i];
    }
    disc = (long double)r * r - ll;
    if (disc < 0)
        return 0;
    s = sqrtl(a * disc);
    t[0] = (b - s) / a;
    t[1] = (b + s) / a;
    return 2;
}

/* ---- sphere ---- */

static void test_sphere_roots_from_outside_are_4_and_6(void)
{
    rt_sphere s = sphere(v3(0, 0, 0), 1, 0);
    rt_real t[2];
    rt_hit h;
    CHECK(rt_sphere_roots(&s, ray(v3(0, 0, -5), v3(0, 0, 1)), t) == 2);
    CHECK_NEAR(t[0], 4, 4 * 4 * EPS);
    CHECK_NEAR(t[1], 6, 4 * 6 * EPS);
    CHECK(rt_sphere_intersect(&s, ray(v3(0, 0, -5), v3(0, 0, 1)), 0, RT_INFINITY, &h));
    CHECK_NEAR(h.t, 4, 16 * EPS);
    CHECK_VEC_NEAR(h.point, v3(0, 0, -1), 4 * EPS);
    CHECK_VEC_NEAR(h.normal, v3(0, 0, -1), 4 * EPS);
    CHECK(h.outside);
    CHECK(h.kind == RT_SHAPE_SPHERE);
}

static void test_sphere_roots_scale_inversely_with_direction_length(void)
{
    rt_sphere s = sphere(v3(0, 0, 0), 1, 0);
    rt_real t[2];
    /* direction (0, 0, 2): the surface is 4 and 6 units away, t = 2 and 3 */
    CHECK(rt_sphere_roots(&s, ray(v3(0, 0, -5), v3(0, 0, 2)), t) == 2);
    CHECK_NEAR(t[0], 2, 8 * EPS);
    CHECK_NEAR(t[1], 3, 12 * EPS);
}

static void test_sphere_from_inside_has_one_positive_root_and_hit_is_inside(void)
{
    rt_sphere s = sphere(v3(1, 2, 3), 1, 5);
    rt_ray r = ray(v3(1.25, 2, 3), v3(0, 0, 1));
    rt_real t[2], expect = rt_real_sqrt(1 - (rt_real)0.0625);
    rt_hit h;
    CHECK(rt_sphere_roots(&s, r, t) == 2);
    CHECK_NEAR(t[0], -expect, 8 * EPS);
    CHECK_NEAR(t[1], expect, 8 * EPS);
    CHECK(rt_sphere_intersect(&s, r, 0, RT_INFINITY, &h));
    CHECK_NEAR(h.t, expect, 8 * EPS);
    CHECK(!h.outside);
    /* the normal is outward, along the ray here */
    CHECK_VEC_NEAR(h.normal, v3(0.25, 0, expect), 8 * EPS);
    CHECK(rt_vec3_dot(h.normal, r.direction) > 0);
    CHECK(h.material == 5);
}

static void test_sphere_tangent_ray_has_a_double_root_at_5(void)
{
    rt_sphere s = sphere(v3(0, 0, 0), 1, 0);
    rt_real t[2];
    CHECK(rt_sphere_roots(&s, ray(v3(1, 0, -5), v3(0, 0, 1)), t) == 2);
    CHECK(t[0] == t[1]);
    CHECK_NEAR(t[0], 5, 4 * 5 * EPS);
}

static void test_sphere_missed_by_a_ray_passing_outside(void)
{
    rt_sphere s = sphere(v3(0, 0, 0), 1, 0);
    rt_real t[2];
    rt_hit h;
    rt_real just_outside = NEXTAFTER((rt_real)1, (rt_real)2) * (1 + 4 * EPS);
    CHECK(rt_sphere_roots(&s, ray(v3(1.5, 0, -5), v3(0, 0, 1)), t) == 0);
    CHECK(!rt_sphere_intersect(&s, ray(v3(1.5, 0, -5), v3(0, 0, 1)), 0, RT_INFINITY, &h));
    CHECK(rt_sphere_roots(&s, ray(v3(just_outside, 0, -5), v3(0, 0, 1)), t) == 0);
}

static void test_sphere_behind_the_ray_is_not_hit(void)
{
    rt_sphere s = sphere(v3(0, 0, 0), 1, 0);
    rt_real t[2];
    rt_hit h;
    CHECK(rt_sphere_roots(&s, ray(v3(0, 0, 5), v3(0, 0, 1)), t) == 2);
    CHECK_NEAR(t[0], -6, 24 * EPS);
    CHECK_NEAR(t[1], -4, 16 * EPS);
    CHECK(!rt_sphere_intersect(&s, ray(v3(0, 0, 5), v3(0, 0, 1)), 0, RT_INFINITY, &h));
}

static void test_sphere_hit_respects_t_min_and_t_max(void)
{
    rt_sphere s = sphere(v3(0, 0, 0), 1, 0);
    rt_ray r = ray(v3(0, 0, -5), v3(0, 0, 1));
    rt_hit h;
    CHECK(!rt_sphere_intersect(&s, r, 0, 3.5, &h));
    CHECK(rt_sphere_intersect(&s, r, 4.5, RT_INFINITY, &h)); /* the far side */
    CHECK_NEAR(h.t, 6, 24 * EPS);
    CHECK(!h.outside);
    CHECK_VEC_NEAR(h.normal, v3(0, 0, 1), 4 * EPS);
    CHECK(!rt_sphere_intersect(&s, r, 6.5, RT_INFINITY, &h));
}

static void test_sphere_zero_direction_has_no_roots(void)
{
    rt_sphere s = sphere(v3(0, 0, 0), 1, 0);
    rt_real t[2];
    CHECK(rt_sphere_roots(&s, ray(v3(0, 0, -5), v3(0, 0, 0)), t) == 0);
    CHECK(rt_sphere_roots(&s, ray(v3(0, 0, 0), v3(0, 0, 0)), t) == 0);
}

/* Rays from near the origin to a unit sphere about 1e6 away, passing the
 * centre at distances 0 .. 0.96: both roots within 4 ulps of the long double
 * closed form (a b^2 - a c discriminant would lose all of it: b^2 ~ 1e12). */
static void test_sphere_1e6_away_roots_within_4_ulps_of_long_double(void)
{
    rt_vec3 c = v3(3e5, -4e5, 8.5e5), side = rt_vec3_normalize(v3(0.3, 0.2, -0.1));
    rt_vec3 o = v3(1.5, -2.25, 0.75); /* o - c is exact in float and double */
    int k;
    for (k = 0; k <= 8; k++) {
        rt_sphere s = sphere(c, 1, 0);
        rt_vec3 aim = rt_vec3_add_scaled(c, side, (rt_real)k * (rt_real)0.12);
        rt_ray r = ray(o, rt_vec3_normalize(rt_vec3_sub(aim, o)));
        rt_real t[2];
        long double ref[2];
        if (roots_reference(c, 1, r, NULL, ref) != 2) {
            CHECK(!"the reference misses");
            continue;
        }
        CHECK(rt_sphere_roots(&s, r, t) == 2);
        CHECK(ulps(t[0], ref[0]) <= 4);
        CHECK(ulps(t[1], ref[1]) <= 4);
    }
}

static void test_sphere_of_radius_1e_6_roots_within_4_ulps_of_long_double(void)
{
    rt_vec3 c = v3(0.1, 0.2, 0.3), side = rt_vec3_normalize(v3(-0.5, 0.1, 0.2));
    int k;
    for (k = 0; k <= 8; k++) {
        rt_sphere s = sphere(c, 1e-6, 0);
        rt_vec3 aim = rt_vec3_add_scaled(c, side, (rt_real)k * (rt_real)0.12e-6);
        rt_ray r = ray(v3(0, 0, 0), rt_vec3_normalize(aim));
        rt_real t[2];
        long double ref[2];
        if (roots_reference(c, (rt_real)1e-6, r, NULL, ref) != 2) {
            CHECK(!"the reference misses");
            continue;
        }
        CHECK(rt_sphere_roots(&s, r, t) == 2);
        CHECK(ulps(t[0], ref[0]) <= 4);
        CHECK(ulps(t[1], ref[1]) <= 4);
    }
}

/* A ray from 1000 away along z, 1e-6 inside the silhouette: roots
 * 1000 -+ sqrt(1 - x^2). The line's closest point (x, 0, 0) is exact here, so
 * only the discriminant's own rounding counts: r^2 - x^2 is off by an eps,
 * which moves the roots by eps / (2 sqrt(2e-6)), well under an ulp of 1000,
 * while b^2 - a c would be off by an ulp of 1e6 (about 1e5 ulps of t). */
static void test_sphere_grazing_roots_within_4_ulps_of_long_double(void)
{
    rt_real x = (rt_real)0.999999;
    long double d = sqrtl((1 - (long double)x) * (1 + (long double)x));
    rt_sphere s = sphere(v3(0, 0, 0), 1, 0);
    rt_real t[2];
    CHECK(rt_sphere_roots(&s, ray(v3(x, 0, -1000), v3(0, 0, 1)), t) == 2);
    CHECK(ulps(t[0], 1000 - d) <= 4);
    CHECK(ulps(t[1], 1000 + d) <= 4);
}

/* ---- plane ---- */

static void test_plane_hit_is_n_dot_p0_minus_n_dot_o_over_n_dot_d(void)
{
    /* N = (2, 1, 2) / 3, P0 = (1, 2, 3), o = (5, -1, 7), d = (-1, 0.5, -2):
     * N.P0 = 10/3, N.o = 23/3, N.d = -5.5/3, t = (10 - 23) / -5.5 = 26/11 */
    rt_vec3 n = v3((rt_real)2 / 3, (rt_real)1 / 3, (rt_real)2 / 3);
    rt_plane p = plane(v3(1, 2, 3), n, 3);
    rt_ray r = ray(v3(5, -1, 7), v3(-1, 0.5, -2));
    rt_hit h;
    CHECK(rt_plane_intersect(&p, r, 0, RT_INFINITY, &h));
    CHECK_REL(h.t, 26.0L / 11, 16 * EPS);
    CHECK_NEAR(rt_vec3_dot(n, rt_vec3_sub(h.point, p.point)), 0, 16 * EPS * 10);
    CHECK(h.normal.x == n.x && h.normal.y == n.y && h.normal.z == n.z);
    CHECK(h.outside);
    CHECK(h.material == 3 && h.kind == RT_SHAPE_PLANE);
}

static void test_plane_hit_from_behind_is_not_outside_and_keeps_the_normal(void)
{
    rt_plane p = plane(v3(0, 0, 1), v3(0, 0, 1), 0);
    rt_hit h;
    CHECK(rt_plane_intersect(&p, ray(v3(0.5, 0.5, -2), v3(0, 0, 2)), 0, RT_INFINITY, &h));
    CHECK_NEAR(h.t, 1.5, 4 * EPS);
    CHECK(!h.outside);
    CHECK(h.normal.z == 1);
}

static void test_plane_parallel_ray_misses(void)
{
    rt_vec3 n = v3((rt_real)2 / 3, (rt_real)1 / 3, (rt_real)2 / 3);
    rt_plane p = plane(v3(1, 2, 3), n, 0);
    rt_hit h;
    /* N.d = 2/3 - 2/3 = 0 exactly */
    CHECK(!rt_plane_intersect(&p, ray(v3(0, 0, 0), v3(1, 0, -1)), 0, RT_INFINITY, &h));
    CHECK(!rt_plane_intersect(&p, ray(v3(1, 2, 3), v3(1, 0, -1)), -1, RT_INFINITY, &h));
}

static void test_plane_behind_the_ray_misses(void)
{
    rt_plane p = plane(v3(0, 0, 0), v3(0, 0, 1), 0);
    rt_hit h;
    CHECK(!rt_plane_intersect(&p, ray(v3(0, 0, 1), v3(0.3, 0, 1)), 0, RT_INFINITY, &h));
    CHECK(!rt_plane_intersect(&p, ray(v3(0, 0, -1), v3(0, 0, -1)), 0, RT_INFINITY, &h));
    /* and a t_max short of it misses too */
    CHECK(!rt_plane_intersect(&p, ray(v3(0, 0, 1), v3(0, 0, -1)), 0, 0.5, &h));
    CHECK(rt_plane_intersect(&p, ray(v3(0, 0, 1), v3(0, 0, -1)), 0, 1.5, &h));
}

/* ---- cylinder: base (0,0,0), axis (0,1,0), radius 1, height 2 ---- */

static rt_cylinder unit_cylinder(void)
{
    return cylinder(v3(0, 0, 0), v3(0, 1, 0), 1, 2, 4);
}

static void test_cylinder_side_hit_from_outside(void)
{
    rt_cylinder c = unit_cylinder();
    rt_hit h;
    CHECK(rt_cylinder_intersect(&c, ray(v3(-5, 1, 0), v3(1, 0, 0)), 0, RT_INFINITY, &h));
    CHECK_NEAR(h.t, 4, 16 * EPS);
    CHECK_VEC_NEAR(h.point, v3(-1, 1, 0), 8 * EPS);
    CHECK_VEC_NEAR(h.normal, v3(-1, 0, 0), 4 * EPS);
    CHECK(h.outside && h.material == 4 && h.kind == RT_SHAPE_CYLINDER);
}

static void test_cylinder_side_normal_is_radial_and_unit(void)
{
    rt_cylinder c = unit_cylinder();
    rt_hit h;
    /* aimed at (0.6, 0.5, 0.8) on the side from outside along its normal */
    CHECK(rt_cylinder_intersect(&c, ray(v3(3.6, 0.5, 4.8), v3(-0.6, 0, -0.8)), 0, RT_INFINITY, &h));
    CHECK_NEAR(h.t, 5, 32 * EPS);
    CHECK_VEC_NEAR(h.normal, v3(0.6, 0, 0.8), 8 * EPS);
    CHECK_VEC_NEAR(h.point, v3(0.6, 0.5, 0.8), 16 * EPS);
}

static void test_cylinder_cap_hits_have_axis_normals(void)
{
    rt_cylinder c = unit_cylinder();
    rt_hit h;
    CHECK(rt_cylinder_intersect(&c, ray(v3(0.5, 5, 0), v3(0, -1, 0)), 0, RT_INFINITY, &h));
    CHECK_NEAR(h.t, 3, 16 * EPS);
    CHECK_VEC_NEAR(h.point, v3(0.5, 2, 0), 8 * EPS);
    CHECK_VEC_NEAR(h.normal, v3(0, 1, 0), 0);
    CHECK(h.outside);
    CHECK(rt_cylinder_intersect(&c, ray(v3(0.5, -3, 0.2), v3(0, 1, 0)), 0, RT_INFINITY, &h));
    CHECK_NEAR(h.t, 3, 16 * EPS);
    CHECK_VEC_NEAR(h.point, v3(0.5, 0, 0.2), 8 * EPS);
    CHECK_VEC_NEAR(h.normal, v3(0, -1, 0), 0);
    CHECK(h.outside);
}

static void test_cylinder_ray_along_the_axis_hits_top_at_3_then_base_at_5(void)
{
    rt_cylinder c = unit_cylinder();
    rt_ray r = ray(v3(0, 5, 0), v3(0, -1, 0));
    rt_real t[2];
    rt_hit h;
    CHECK(rt_cylinder_roots(&c, r, t) == 0); /* parallel to the side */
    CHECK(rt_cylinder_intersect(&c, r, 0, RT_INFINITY, &h));
    CHECK_NEAR(h.t, 3, 16 * EPS);
    CHECK_VEC_NEAR(h.normal, v3(0, 1, 0), 0);
    CHECK(h.outside);
    CHECK(rt_cylinder_intersect(&c, r, h.t, RT_INFINITY, &h));
    CHECK_NEAR(h.t, 5, 16 * EPS);
    CHECK_VEC_NEAR(h.normal, v3(0, -1, 0), 0);
    CHECK(!h.outside);
    CHECK(!rt_cylinder_intersect(&c, r, h.t, RT_INFINITY, &h));
}

static void test_cylinder_ray_starting_inside_exits_through_side_or_cap(void)
{
    rt_cylinder c = unit_cylinder();
    rt_hit h;
    CHECK(rt_cylinder_intersect(&c, ray(v3(0.2, 1, 0.1), v3(1, 0, 0)), 0, RT_INFINITY, &h));
    CHECK_NEAR(h.t, rt_real_sqrt((rt_real)0.99) - (rt_real)0.2, 16 * EPS);
    CHECK(!h.outside);
    CHECK_VEC_NEAR(h.normal, v3(rt_real_sqrt((rt_real)0.99), 0, 0.1), 8 * EPS);
    CHECK(rt_cylinder_intersect(&c, ray(v3(0.1, 1, 0.1), v3(0, 1, 0)), 0, RT_INFINITY, &h));
    CHECK_NEAR(h.t, 1, 8 * EPS);
    CHECK(!h.outside);
    CHECK_VEC_NEAR(h.normal, v3(0, 1, 0), 0);
}

static void test_cylinder_oblique_ray_enters_top_cap_and_leaves_side(void)
{
    rt_cylinder c = unit_cylinder();
    /* from (0, 3, 0) along (0.6, -0.8, 0): y = 2 at t = 1.25 (x = 0.75, inside
     * the cap); x = 1 at t = 5/3 (y = 5/3, on the side) */
    rt_ray r = ray(v3(0, 3, 0), v3(0.6, -0.8, 0));
    rt_hit h;
    CHECK(rt_cylinder_intersect(&c, r, 0, RT_INFINITY, &h));
    CHECK_NEAR(h.t, 1.25, 16 * EPS);
    CHECK_VEC_NEAR(h.normal, v3(0, 1, 0), 0);
    CHECK(rt_cylinder_intersect(&c, r, h.t, RT_INFINITY, &h));
    CHECK_NEAR(h.t, 5.0 / 3, 16 * EPS);
    CHECK_VEC_NEAR(h.normal, v3(1, 0, 0), 8 * EPS);
    CHECK(!h.outside);
}

static void test_cylinder_ray_through_the_rim_edge_hits_at_the_edge(void)
{
    rt_cylinder c = unit_cylinder();
    rt_hit h;
    /* (-2, 3, 0) + t (1, -1, 0) touches the rim point (-1, 2, 0) at t = 1; the
     * finished point is kept a few error bounds inside the other face */
    CHECK(rt_cylinder_intersect(&c, ray(v3(-2, 3, 0), v3(1, -1, 0)), 0, RT_INFINITY, &h));
    CHECK_NEAR(h.t, 1, 16 * EPS);
    CHECK_VEC_NEAR(h.point, v3(-1, 2, 0), 4 * rt_vec3_max_abs(h.error));
}

/* As for the sphere: across the axis the ray from (-1000, 1, z) along x
 * passes the axis at distance z exactly, so the roots 1000 -+ sqrt(1 - z^2)
 * come out within a few ulps; 16 eps outside the radius it misses. */
static void test_cylinder_grazing_ray_just_inside_hits_and_just_outside_misses(void)
{
    rt_cylinder c = unit_cylinder();
    rt_real in = (rt_real)0.999999, out = 1 + 16 * EPS;
    long double d = sqrtl((1 - (long double)in) * (1 + (long double)in));
    rt_real t[2];
    rt_hit h;
    CHECK(rt_cylinder_roots(&c, ray(v3(-1000, 1, in), v3(1, 0, 0)), t) == 2);
    CHECK(ulps(t[0], 1000 - d) <= 4);
    CHECK(ulps(t[1], 1000 + d) <= 4);
    CHECK(rt_cylinder_intersect(&c, ray(v3(-1000, 1, in), v3(1, 0, 0)), 0, RT_INFINITY, &h));
    CHECK(h.outside && h.normal.x < 0);
    CHECK(rt_cylinder_roots(&c, ray(v3(-1000, 1, out), v3(1, 0, 0)), t) == 0);
    CHECK(!rt_cylinder_intersect(&c, ray(v3(-1000, 1, out), v3(1, 0, 0)), 0, RT_INFINITY, &h));
}

static void test_cylinder_misses_above_beside_and_behind(void)
{
    rt_cylinder c = unit_cylinder();
    rt_hit h;
    CHECK(!rt_cylinder_intersect(&c, ray(v3(-5, 2.5, 0), v3(1, 0, 0)), 0, RT_INFINITY, &h));
    CHECK(!rt_cylinder_intersect(&c, ray(v3(-5, -0.5, 0), v3(1, 0, 0)), 0, RT_INFINITY, &h));
    CHECK(!rt_cylinder_intersect(&c, ray(v3(-5, 1, 1.5), v3(1, 0, 0)), 0, RT_INFINITY, &h));
    CHECK(!rt_cylinder_intersect(&c, ray(v3(5, 1, 0), v3(1, 0, 0)), 0, RT_INFINITY, &h));
    /* the infinite side is hit at y = 3, above the top cap */
    CHECK(!rt_cylinder_intersect(&c, ray(v3(-5, 3, 0), v3(1, 0, 0)), 0, RT_INFINITY, &h));
    /* along the axis line but outside the radius */
    CHECK(!rt_cylinder_intersect(&c, ray(v3(1.5, 5, 0), v3(0, -1, 0)), 0, RT_INFINITY, &h));
}

/* The infinite cylinder's roots: across the axis (0,1,0), the ray from
 * (-3, 0.3, 0.5) along (1, 0.7, 0) is x = -3 + t at z = 0.5, so
 * t = 3 -+ sqrt(1 - 0.25) whatever its axial component. */
static void test_cylinder_roots_are_3_minus_and_plus_sqrt_0_75(void)
{
    rt_cylinder c = unit_cylinder();
    rt_real t[2];
    long double s = sqrtl(0.75L);
    CHECK(rt_cylinder_roots(&c, ray(v3(-3, 0.3, 0.5), v3(1, 0.7, 0)), t) == 2);
    CHECK(ulps(t[0], 3 - s) <= 4);
    CHECK(ulps(t[1], 3 + s) <= 4);
}

/* Axis a = unit(1, 1, 0), base (1, 2, 3), radius 0.5, height 4, with e1 =
 * (0, 0, 1) and e2 = (1, -1, 0)/sqrt 2 across it: hits built from these. */
static void test_cylinder_with_oblique_axis_hits_where_the_frame_says(void)
{
    rt_vec3 a = rt_vec3_normalize(v3(1, 1, 0)), e1 = v3(0, 0, 1), e2 = rt_vec3_normalize(v3(1, -1, 0));
    rt_cylinder c = cylinder(v3(1, 2, 3), a, 0.5, 4, 0);
    rt_vec3 p;
    rt_hit h;
    /* the side at height 1.5 towards e1, from 3 away along e1 */
    p = rt_vec3_add(rt_vec3_add_scaled(c.base, a, 1.5), rt_vec3_scale(e1, 0.5));
    CHECK(rt_cylinder_intersect(&c, ray(rt_vec3_add_scaled(p, e1, 3), rt_vec3_neg(e1)), 0, RT_INFINITY, &h));
    CHECK_NEAR(h.t, 3, 64 * EPS);
    CHECK_VEC_NEAR(h.point, p, 64 * EPS);
    CHECK_VEC_NEAR(h.normal, e1, 16 * EPS);
    /* the side at height 2 towards e2, from 5 away along e2 */
    p = rt_vec3_add(rt_vec3_add_scaled(c.base, a, 2), rt_vec3_scale(e2, 0.5));
    CHECK(rt_cylinder_intersect(&c, ray(rt_vec3_add_scaled(p, e2, 4.5), rt_vec3_neg(e2)), 0, RT_INFINITY, &h));
    CHECK_NEAR(h.t, 4.5, 64 * EPS);
    CHECK_VEC_NEAR(h.point, p, 64 * EPS);
    CHECK_VEC_NEAR(h.normal, e2, 16 * EPS);
    /* the top cap, 0.2 off the axis towards e1, from 3 beyond it along -a */
    p = rt_vec3_add(rt_vec3_add_scaled(c.base, a, 4), rt_vec3_scale(e1, 0.2));
    CHECK(rt_cylinder_intersect(&c, ray(rt_vec3_add_scaled(p, a, 3), rt_vec3_neg(a)), 0, RT_INFINITY, &h));
    CHECK_NEAR(h.t, 3, 64 * EPS);
    CHECK_VEC_NEAR(h.point, p, 64 * EPS);
    CHECK_VEC_NEAR(h.normal, a, 4 * EPS);
    /* the base cap from below, and the base normal is -a */
    p = rt_vec3_add_scaled(c.base, e2, -0.3);
    CHECK(rt_cylinder_intersect(&c, ray(rt_vec3_add_scaled(p, a, -2), a), 0, RT_INFINITY, &h));
    CHECK_NEAR(h.t, 2, 64 * EPS);
    CHECK_VEC_NEAR(h.normal, rt_vec3_neg(a), 4 * EPS);
    /* a ray parallel to the axis at distance 0.6 misses */
    CHECK(!rt_cylinder_intersect(&c, ray(rt_vec3_add_scaled(rt_vec3_add_scaled(c.base, e1, 0.6), a, -2), a), 0,
                                 RT_INFINITY, &h));
}

static void test_cylinder_roots_with_oblique_axis_match_long_double(void)
{
    rt_vec3 a = rt_vec3_normalize(v3(1, 1, 0.5));
    rt_cylinder c = cylinder(v3(1, 2, 3), a, 0.5, 4, 0);
    int k;
    for (k = 0; k < 6; k++) {
        rt_ray r = ray(v3(-4, 1 + (rt_real)k * (rt_real)0.15, 2.5), v3(1, (rt_real)0.3 * (rt_real)k, 0.2));
        rt_real t[2];
        long double ref[2];
        int n = roots_reference(c.base, c.radius, r, &a, ref);
        CHECK(rt_cylinder_roots(&c, r, t) == n);
        if (n == 2 && n == rt_cylinder_roots(&c, r, t)) {
            CHECK(ulps(t[0], ref[0]) <= 4);
            CHECK(ulps(t[1], ref[1]) <= 4);
        }
    }
}

static void test_shape_checks_reject_degenerate_shapes(void)
{
    volatile rt_real zero = 0;
    rt_real nan = zero / zero;
    rt_sphere s = sphere(v3(0, 0, 0), 1, 0);
    rt_plane p = plane(v3(0, 0, 0), v3(0, 0, 1), 0);
    rt_cylinder c = unit_cylinder();
    CHECK_STATUS(rt_sphere_check(&s), RT_OK);
    CHECK_STATUS(rt_plane_check(&p), RT_OK);
    CHECK_STATUS(rt_cylinder_check(&c), RT_OK);
    s.radius = 0;
    CHECK_STATUS(rt_sphere_check(&s), RT_ERR_INVALID_ARGUMENT);
    s.radius = -1;
    CHECK_STATUS(rt_sphere_check(&s), RT_ERR_INVALID_ARGUMENT);
    s.radius = nan;
    CHECK_STATUS(rt_sphere_check(&s), RT_ERR_INVALID_ARGUMENT);
    s = sphere(v3(nan, 0, 0), 1, 0);
    CHECK_STATUS(rt_sphere_check(&s), RT_ERR_INVALID_ARGUMENT);
    p.normal = v3(0, 0, 2); /* the shape functions need unit directions */
    CHECK_STATUS(rt_plane_check(&p), RT_ERR_INVALID_ARGUMENT);
    p.normal = v3(0, 0, 0);
    CHECK_STATUS(rt_plane_check(&p), RT_ERR_INVALID_ARGUMENT);
    c.axis = v3(0, 0.5, 0);
    CHECK_STATUS(rt_cylinder_check(&c), RT_ERR_INVALID_ARGUMENT);
    c = unit_cylinder();
    c.height = 0;
    CHECK_STATUS(rt_cylinder_check(&c), RT_ERR_INVALID_ARGUMENT);
    c = unit_cylinder();
    c.radius = -0.5;
    CHECK_STATUS(rt_cylinder_check(&c), RT_ERR_INVALID_ARGUMENT);
}

/* ---- rt_ray_spawn: random hits at many scales ---- */

#define SPAWN_SEED 0x5eed2024u
#define SPAWN_TRIALS 1500

static const rt_real spawn_scales[6] = {1e-4, 1e-2, 1, 1e2, 1e4, 1e6};

/* splitmix64 */
static uint64_t rng_next(uint64_t *s)
{
    uint64_t z = (*s += 0x9e3779b97f4a7c15u);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9u;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebu;
    return z ^ (z >> 31);
}

/* uniform in [0, 1) */
static rt_real rng_uniform(uint64_t *s)
{
    return (rt_real)((double)(rng_next(s) >> 11) * (1.0 / 9007199254740992.0));
}

static rt_real rng_range(uint64_t *s, rt_real lo, rt_real hi)
{
    return lo + (hi - lo) * rng_uniform(s);
}

static rt_vec3 rng_unit(uint64_t *s)
{
    for (;;) {
        rt_vec3 v = v3(rng_range(s, -1, 1), rng_range(s, -1, 1), rng_range(s, -1, 1));
        rt_real l2 = rt_vec3_length2(v);
        if (l2 > (rt_real)0.01 && l2 <= 1)
            return rt_vec3_normalize(v);
    }
}

/* A unit vector making a cosine of at least 0.2 with the unit n. */
static rt_vec3 rng_towards(uint64_t *s, rt_vec3 n)
{
    for (;;) {
        rt_vec3 v = rng_unit(s);
        if (rt_vec3_dot(v, n) > (rt_real)0.2)
            return v;
    }
}

static void frame(rt_vec3 a, rt_vec3 *e1, rt_vec3 *e2)
{
    rt_vec3 h = rt_real_fabs(a.x) < (rt_real)0.9 ? v3(1, 0, 0) : v3(0, 1, 0);
    *e1 = rt_vec3_normalize(rt_vec3_cross(a, h));
    *e2 = rt_vec3_cross(a, *e1);
}

static int spawn_failures;
static unsigned spawn_seed; /* of the test running */

/* Like CHECK, but prints only the first few failures, with the seed. */
#define SPAWN_CHECK(cond, what, scale, trial)                                        \
    do {                                                                             \
        if (!(cond)) {                                                               \
            check_failures_in_test++;                                                \
            if (spawn_failures++ < 5)                                                \
                printf("  %s:%d: %s: seed %#x, scale %g, trial %d: %s\n", __FILE__,  \
                       __LINE__, check_current, spawn_seed, (double)(scale), trial, what); \
        }                                                                            \
    } while (0)

static void spawn_report(void)
{
    if (spawn_failures > 5)
        printf("  ... %d failures in all\n", spawn_failures);
}

/* The distance a unit direction t that enters the solid at surface point p
 * travels before leaving the convex cylinder: the smaller of its exits from
 * the slab between the caps and from the infinite cylinder (stable roots). */
static rt_real cylinder_exit(const rt_cylinder *c, rt_vec3 p, rt_vec3 t)
{
    rt_vec3 f = rt_vec3_sub(p, c->base);
    rt_real h = rt_vec3_dot(f, c->axis), ta = rt_vec3_dot(t, c->axis);
    rt_real slab = ta > 0 ? (c->height - h) / ta : ta < 0 ? -h / ta : RT_INFINITY;
    rt_vec3 fp = rt_vec3_add_scaled(f, c->axis, -h), dp = rt_vec3_add_scaled(t, c->axis, -ta);
    rt_real a = rt_vec3_dot(dp, dp), b = -rt_vec3_dot(fp, dp);
    rt_real cc = rt_vec3_dot(fp, fp) - c->radius * c->radius, disc = b * b - a * cc, side;
    disc = disc > 0 ? rt_real_sqrt(disc) : 0;
    if (!(a > 0))
        side = RT_INFINITY;
    else
        side = b >= 0 ? (b + disc) / a : cc / (b - disc);
    return side < slab ? side : slab;
}

/* For hit h of a ray along unit dir: the spawned reflected ray (back to the
 * side the ray came from) and refracted ray (through the surface) must not
 * find the surface near their origin. `hit_again` intersects the same shape;
 * `exit` gives the distance to the far side through the solid (negative for
 * a plane, which has none). */
typedef bool (*intersect_fn)(const void *shape, rt_ray r, rt_hit *hit);
typedef rt_real (*exit_fn)(const void *shape, rt_vec3 p, rt_vec3 t);

static void check_spawn(const void *shape, intersect_fn hit_again, exit_fn exit, const rt_hit *h,
                        rt_vec3 dir, rt_real scale, int trial)
{
    rt_vec3 n = h->outside ? h->normal : rt_vec3_neg(h->normal); /* against dir */
    rt_vec3 refl = rt_vec3_reflect(dir, n), refr;
    rt_real eta = h->outside ? 1 / (rt_real)1.5 : (rt_real)1.5;
    bool refracts = rt_vec3_refract(dir, n, eta, &refr);
    rt_hit h2;
    /* back to the ray's side: outside a convex solid or a plane, nothing */
    if (h->outside || !exit) {
        SPAWN_CHECK(!hit_again(shape, rt_ray_spawn(h, refl), &h2), "reflected ray hit its surface", scale, trial);
    } else {
        rt_real far = exit(shape, h->point, refl);
        SPAWN_CHECK(hit_again(shape, rt_ray_spawn(h, refl), &h2) && h2.t > far / 2,
                    "internally reflected ray hit near its origin", scale, trial);
    }
    if (!refracts)
        return;
    if (!h->outside || !exit) {
        SPAWN_CHECK(!hit_again(shape, rt_ray_spawn(h, refr), &h2), "refracted ray hit its surface", scale, trial);
    } else {
        rt_real far = exit(shape, h->point, refr);
        bool found = hit_again(shape, rt_ray_spawn(h, refr), &h2);
        SPAWN_CHECK(found && h2.t > far / 2 && !h2.outside, "refracted ray hit near its origin", scale, trial);
        /* and from the far side, inside, the same holds */
        if (found && h2.t > far / 2)
            check_spawn(shape, hit_again, exit, &h2, refr, scale, trial);
    }
}

static bool sphere_hit_again(const void *s, rt_ray r, rt_hit *h)
{
    return rt_sphere_intersect(s, r, 0, RT_INFINITY, h);
}

static rt_real sphere_exit(const void *s, rt_vec3 p, rt_vec3 t)
{
    const rt_sphere *sp = s;
    rt_vec3 n = rt_vec3_scale(rt_vec3_sub(p, sp->center), 1 / sp->radius);
    return -2 * sp->radius * rt_vec3_dot(n, t); /* the chord */
}

static bool plane_hit_again(const void *p, rt_ray r, rt_hit *h)
{
    return rt_plane_intersect(p, r, 0, RT_INFINITY, h);
}

static bool cylinder_hit_again(const void *c, rt_ray r, rt_hit *h)
{
    return rt_cylinder_intersect(c, r, 0, RT_INFINITY, h);
}

static rt_real cylinder_exit_fn(const void *c, rt_vec3 p, rt_vec3 t)
{
    return cylinder_exit(c, p, t);
}

static void test_spawned_ray_does_not_hit_its_own_sphere(void)
{
    uint64_t rng = spawn_seed = SPAWN_SEED;
    int k, i;
    spawn_failures = 0;
    for (k = 0; k < 6; k++)
        for (i = 0; i < SPAWN_TRIALS; i++) {
            rt_real sc = spawn_scales[k];
            rt_sphere s = sphere(rt_vec3_scale(rng_unit(&rng), sc * rng_range(&rng, 0, 10)),
                                 sc * rng_range(&rng, 0.05, 1), 0);
            rt_vec3 u = rng_unit(&rng), v = rng_towards(&rng, u);
            rt_vec3 target = rt_vec3_add_scaled(s.center, u, s.radius);
            rt_vec3 o = rt_vec3_add_scaled(target, v, s.radius * rng_range(&rng, 0.5, 3));
            rt_vec3 dir = rt_vec3_neg(v);
            rt_hit h;
            bool found = rt_sphere_intersect(&s, ray(o, dir), 0, RT_INFINITY, &h);
            SPAWN_CHECK(found && h.outside, "primary ray missed", sc, i);
            if (found)
                check_spawn(&s, sphere_hit_again, sphere_exit, &h, dir, sc, i);
        }
    spawn_report();
}

static void test_spawned_ray_does_not_hit_its_own_plane(void)
{
    uint64_t rng = spawn_seed = SPAWN_SEED + 1;
    int k, i;
    spawn_failures = 0;
    for (k = 0; k < 6; k++)
        for (i = 0; i < SPAWN_TRIALS; i++) {
            rt_real sc = spawn_scales[k];
            rt_vec3 n = rng_unit(&rng), e1, e2;
            rt_plane p = plane(rt_vec3_scale(rng_unit(&rng), sc * rng_range(&rng, 0, 10)), n, 0);
            rt_vec3 target, v, o, dir;
            rt_hit h;
            bool found;
            frame(n, &e1, &e2);
            target = rt_vec3_add(p.point, rt_vec3_add(rt_vec3_scale(e1, sc * rng_range(&rng, -10, 10)),
                                                      rt_vec3_scale(e2, sc * rng_range(&rng, -10, 10))));
            v = rng_towards(&rng, i % 2 ? n : rt_vec3_neg(n)); /* from either side */
            o = rt_vec3_add_scaled(target, v, sc * rng_range(&rng, 0.5, 3));
            dir = rt_vec3_neg(v);
            found = rt_plane_intersect(&p, ray(o, dir), 0, RT_INFINITY, &h);
            SPAWN_CHECK(found && h.outside == (i % 2 != 0), "primary ray missed", sc, i);
            if (found)
                check_spawn(&p, plane_hit_again, NULL, &h, dir, sc, i);
        }
    spawn_report();
}

static void test_spawned_ray_does_not_hit_its_own_cylinder(void)
{
    uint64_t rng = spawn_seed = SPAWN_SEED + 2;
    int k, i;
    spawn_failures = 0;
    for (k = 0; k < 6; k++)
        for (i = 0; i < SPAWN_TRIALS; i++) {
            rt_real sc = spawn_scales[k];
            rt_vec3 axis = rng_unit(&rng), e1, e2, radial, target, n, v, o, dir;
            rt_cylinder c = cylinder(rt_vec3_scale(rng_unit(&rng), sc * rng_range(&rng, 0, 10)), axis,
                                     sc * rng_range(&rng, 0.05, 1), sc * rng_range(&rng, 0.1, 2), 0);
            rt_real phi = rng_range(&rng, 0, 2 * RT_PI);
            rt_hit h;
            bool found;
            frame(axis, &e1, &e2);
            radial = rt_vec3_add(rt_vec3_scale(e1, rt_real_cos(phi)), rt_vec3_scale(e2, rt_real_sin(phi)));
            if (i % 3) { /* the side, away from the rims */
                target = rt_vec3_add(rt_vec3_add_scaled(c.base, axis, c.height * rng_range(&rng, 0.05, 0.95)),
                                     rt_vec3_scale(radial, c.radius));
                n = radial;
            } else { /* a cap */
                bool top = (i / 3) % 2 != 0;
                target = rt_vec3_add(rt_vec3_add_scaled(c.base, axis, top ? c.height : 0),
                                     rt_vec3_scale(radial, c.radius * (rt_real)0.95 * rt_real_sqrt(rng_uniform(&rng))));
                n = top ? axis : rt_vec3_neg(axis);
            }
            v = rng_towards(&rng, n);
            o = rt_vec3_add_scaled(target, v, c.radius * rng_range(&rng, 0.5, 3));
            dir = rt_vec3_neg(v);
            found = rt_cylinder_intersect(&c, ray(o, dir), 0, RT_INFINITY, &h);
            SPAWN_CHECK(found && h.outside, "primary ray missed", sc, i);
            if (found)
                check_spawn(&c, cylinder_hit_again, cylinder_exit_fn, &h, dir, sc, i);
        }
    spawn_report();
}

static void test_spawned_origin_is_on_the_side_the_direction_points_to(void)
{
    rt_sphere s = sphere(v3(0, 0, 0), 1, 0);
    rt_hit h;
    rt_ray out, in;
    CHECK(rt_sphere_intersect(&s, ray(v3(0, 0, -5), v3(0, 0, 1)), 0, RT_INFINITY, &h));
    out = rt_ray_spawn(&h, v3(0, 0, -1));
    in = rt_ray_spawn(&h, v3(0, 0, 1));
    CHECK(rt_vec3_length(out.origin) > 1 && rt_vec3_length(in.origin) < 1);
    /* by a tiny amount: a few ulps of the magnitudes */
    CHECK_NEAR(rt_vec3_length(out.origin), 1, 256 * EPS);
    CHECK_NEAR(rt_vec3_length(in.origin), 1, 256 * EPS);
    CHECK(out.direction.z == -1 && in.direction.z == 1);
}

/* ---- the kind table ---- */

static void test_each_kind_has_its_name_and_out_of_range_is_unknown(void)
{
    CHECK(strcmp(rt_shape_kind_name(RT_SHAPE_SPHERE), "sphere") == 0);
    CHECK(strcmp(rt_shape_kind_name(RT_SHAPE_PLANE), "plane") == 0);
    CHECK(strcmp(rt_shape_kind_name(RT_SHAPE_CYLINDER), "cylinder") == 0);
    CHECK(strcmp(rt_shape_kind_name(RT_SHAPE_KIND_COUNT), "unknown") == 0);
    CHECK(strcmp(rt_shape_kind_name((rt_shape_kind)-1), "unknown") == 0);
}

/* The scene API normalises a direction of any finite non-zero length the
 * way a scene file does, so both give the same bits: one rule in one place. */
static void test_scene_api_and_scene_file_store_the_same_directions(void)
{
    /* a normal near the largest rt_real, an axis near the smallest normal one */
    const rt_vec3 normal = rt_vec3_scale(v3(3, -1, (rt_real)0.7), RT_REAL_MAX / 4);
    const rt_vec3 axis = rt_vec3_scale(v3(1, 3, -2), RT_REAL_MIN);
    rt_material m = rt_material_rough(v3(1, 1, 1), v3(0, 0, 0), 1);
    rt_scene *api = NULL, *file = NULL;
    char text[1024];
    rt_error e;
    size_t np, nc;
    snprintf(text, sizeof text,
             "material m rough kd 1 1 1 ks 0 0 0 shininess 1\n"
             "camera eye 0 0 5 lookat 0 0 0 up 0 1 0 fov 40\n"
             "plane point 0 0 0 normal %.17g %.17g %.17g material m\n"
             "cylinder base 0 0 0 axis %.17g %.17g %.17g radius 1 height 2 material m\n",
             (double)normal.x, (double)normal.y, (double)normal.z, (double)axis.x, (double)axis.y, (double)axis.z);
    CHECK_STATUS(rt_scene_parse(text, "dirs", &file, NULL, &e), RT_OK);
    CHECK_STATUS(rt_scene_create(&api, NULL), RT_OK);
    if (!api || !file) {
        rt_scene_destroy(api);
        rt_scene_destroy(file);
        return;
    }
    CHECK_STATUS(rt_scene_add_material(api, &m, NULL), RT_OK);
    CHECK_STATUS(rt_scene_add_plane(api, rt_plane_make(v3(0, 0, 0), normal, 0)), RT_OK);
    CHECK_STATUS(rt_scene_add_cylinder(api, rt_cylinder_make(v3(0, 0, 0), axis, 1, 2, 0)), RT_OK);
    {
        const rt_plane *pa = rt_scene_planes(api, &np), *pf = rt_scene_planes(file, &np);
        const rt_cylinder *ca = rt_scene_cylinders(api, &nc), *cf = rt_scene_cylinders(file, &nc);
        CHECK(np == 1 && nc == 1);
        CHECK(memcmp(&pa->normal, &pf->normal, sizeof pa->normal) == 0);
        CHECK(memcmp(&ca->axis, &cf->axis, sizeof ca->axis) == 0);
        CHECK_NEAR(rt_vec3_length(pa->normal), 1, 4 * EPS);
        CHECK_NEAR(rt_vec3_length(ca->axis), 1, 4 * EPS);
    }
    rt_scene_destroy(api);
    rt_scene_destroy(file);
}

int main(void)
{
    RUN(test_sphere_roots_from_outside_are_4_and_6);
    RUN(test_sphere_roots_scale_inversely_with_direction_length);
    RUN(test_sphere_from_inside_has_one_positive_root_and_hit_is_inside);
    RUN(test_sphere_tangent_ray_has_a_double_root_at_5);
    RUN(test_sphere_missed_by_a_ray_passing_outside);
    RUN(test_sphere_behind_the_ray_is_not_hit);
    RUN(test_sphere_hit_respects_t_min_and_t_max);
    RUN(test_sphere_zero_direction_has_no_roots);
    RUN(test_sphere_1e6_away_roots_within_4_ulps_of_long_double);
    RUN(test_sphere_of_radius_1e_6_roots_within_4_ulps_of_long_double);
    RUN(test_sphere_grazing_roots_within_4_ulps_of_long_double);
    RUN(test_plane_hit_is_n_dot_p0_minus_n_dot_o_over_n_dot_d);
    RUN(test_plane_hit_from_behind_is_not_outside_and_keeps_the_normal);
    RUN(test_plane_parallel_ray_misses);
    RUN(test_plane_behind_the_ray_misses);
    RUN(test_cylinder_side_hit_from_outside);
    RUN(test_cylinder_side_normal_is_radial_and_unit);
    RUN(test_cylinder_cap_hits_have_axis_normals);
    RUN(test_cylinder_ray_along_the_axis_hits_top_at_3_then_base_at_5);
    RUN(test_cylinder_ray_starting_inside_exits_through_side_or_cap);
    RUN(test_cylinder_oblique_ray_enters_top_cap_and_leaves_side);
    RUN(test_cylinder_ray_through_the_rim_edge_hits_at_the_edge);
    RUN(test_cylinder_grazing_ray_just_inside_hits_and_just_outside_misses);
    RUN(test_cylinder_misses_above_beside_and_behind);
    RUN(test_cylinder_roots_are_3_minus_and_plus_sqrt_0_75);
    RUN(test_cylinder_with_oblique_axis_hits_where_the_frame_says);
    RUN(test_cylinder_roots_with_oblique_axis_match_long_double);
    RUN(test_shape_checks_reject_degenerate_shapes);
    RUN(test_spawned_ray_does_not_hit_its_own_sphere);
    RUN(test_spawned_ray_does_not_hit_its_own_plane);
    RUN(test_spawned_ray_does_not_hit_its_own_cylinder);
    RUN(test_spawned_origin_is_on_the_side_the_direction_points_to);
    RUN(test_each_kind_has_its_name_and_out_of_range_is_unknown);
    RUN(test_scene_api_and_scene_file_store_the_same_directions);
    return check_summary("test_shape");
}
