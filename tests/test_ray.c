/* rt_ray_spawn: secondary rays leave the surface by about the rounding error
 * of the hit point, not by a multiple of the coordinates' size. The bounds
 * are stated in eps |x| (eps |x| >= ulp(x)); references in long double. */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "raytrace.h"
#include "check.h"
#include "shorthand.h"

#define EPS RT_REAL_EPSILON

typedef long double ld;

static ld sphere_distance(rt_vec3 x, const rt_sphere *s)
{
    ld dx = (ld)x.x - s->center.x, dy = (ld)x.y - s->center.y, dz = (ld)x.z - s->center.z;
    return sqrtl(dx * dx + dy * dy + dz * dz) - s->radius;
}

/* The seed's floor and a sphere of radius 0.3 floating 0.15 above it, both
 * moved by 1e5 along every axis. */
#define SHIFT ((rt_real)1e5)
#define FLOOR_Y (SHIFT - (rt_real)0.5)

static rt_plane shifted_floor(void)
{
    return plane(v3(SHIFT, FLOOR_Y, SHIFT), v3(0, 1, 0), 0);
}

static rt_sphere floating_sphere(void)
{
    return sphere(v3(SHIFT, FLOOR_Y + (rt_real)0.45, SHIFT), (rt_real)0.3, 0);
}

/* The floor point (x, FLOOR_Y, z) relative to the shift, as the library
 * computes it for a ray from 2 above it at a slant. */
static bool floor_hit(const rt_plane *p, rt_real x, rt_real z, rt_hit *h)
{
    rt_ray r = rt_ray_make(v3(SHIFT + x - 1, FLOOR_Y + 2, SHIFT + z - 1), v3(1, -2, 1));
    return rt_plane_intersect(p, r, 0, RT_INFINITY, h);
}

/* A floor at y = 1e5 - 0.5: coordinates carry an ulp of 2^-7 = 0.0078 in
 * float; the point's own error is half that, and the shadow ray starts at
 * most 4 eps y above the floor (0.048; the spacing of 16 eps (|q| + |p|)
 * used before put it 0.38 above). */
static void test_a_floor_at_1e5_spawns_shadow_rays_within_4_eps_y_above_it(void)
{
    rt_plane p = shifted_floor();
    rt_hit h;
    int i;
    for (i = 0; i < 16; i++) {
        rt_real x = (rt_real)(0.37 * i - 3), z = (rt_real)(0.21 * i - 1.7);
        rt_ray s;
        ld above;
        CHECK(floor_hit(&p, x, z, &h));
        s = rt_ray_spawn(&h, rt_vec3_normalize(v3(1, 1, 1)));
        above = (ld)s.origin.y - (ld)FLOOR_Y;
        CHECK(above > 0);
        CHECK(above <= 4 * (ld)EPS * FLOOR_Y);
        CHECK(!rt_plane_intersect(&p, s, 0, RT_INFINITY, &h));
        if (!(above > 0 && above <= 4 * (ld)EPS * FLOOR_Y))
            printf("  floor at 1e5: shadow ray starts %.3Lg above it (eps y = %.3Lg)\n", above,
                   (ld)EPS * FLOOR_Y);
    }
}

/* Floor points under and around the floating sphere, shadow rays towards
 * the seed's light (1, 1, 1) and straight up. Every spawned origin lies
 * outside the sphere (the old offset put those under it 0.38 up, inside),
 * and the library's shadow test agrees with the exact one wherever the exact
 * line passes the sphere more than 0.05 from its silhouette (float's
 * resolution here is 0.008). */
static void test_shadow_rays_under_a_sphere_floating_0_15_above_a_floor_at_1e5_start_outside_it(void)
{
    rt_plane p = shifted_floor();
    rt_sphere sp = floating_sphere();
    rt_scene *s;
    rt_hit h;
    int i, j, k, judged = 0, inside = 0, wrong = 0;
    rt_vec3 dirs[2];
    rt_material m = rt_material_rough(rt_vec3_splat((rt_real)0.5), rt_vec3_splat(0), 1);
    dirs[0] = rt_vec3_normalize(v3(1, 1, 1));
    dirs[1] = v3(0, 1, 0);
    CHECK_STATUS(rt_scene_create(&s, NULL), RT_OK);
    CHECK_STATUS(rt_scene_add_material(s, &m, NULL), RT_OK);
    CHECK_STATUS(rt_scene_add_sphere(s, sp), RT_OK);
    CHECK_STATUS(rt_scene_commit(s), RT_OK);
    for (i = 0; i < 25; i++)
        for (j = 0; j < 25; j++)
            for (k = 0; k < 2; k++) {
                rt_real x = (rt_real)(-1.2 + 0.05 * i), z = (rt_real)(-1.2 + 0.05 * j);
                rt_ray r;
                ld o[3], d[3], b, miss;
                if (!floor_hit(&p, x, z, &h))
                    continue;
                r = rt_ray_spawn(&h, dirs[k]);
                if (!(sphere_distance(r.origin, &sp) > 0))
                    inside++;
                /* the exact shadow line from the exact floor point */
                o[0] = (ld)SHIFT + x - sp.center.x, o[1] = (ld)FLOOR_Y - sp.center.y, o[2] = (ld)SHIFT + z - sp.center.z;
                d[0] = dirs[k].x, d[1] = dirs[k].y, d[2] = dirs[k].z;
                b = o[0] * d[0] + o[1] * d[1] + o[2] * d[2];
                miss = sqrtl(fmaxl(0, o[0] * o[0] + o[1] * o[1] + o[2] * o[2] - b * b)) - sp.radius;
                if (fabsl(miss) < 0.05L || b > 0)
                    continue;
                judged++;
                if (rt_scene_occluded(s, r, 0, RT_INFINITY) != (miss < 0))
                    wrong++;
            }
    CHECK(inside == 0);
    CHECK(wrong == 0);
    CHECK(judged > 300);
    if (inside || wrong)
        printf("  %d origins inside the sphere, %d of %d shadow tests wrong\n", inside, wrong, judged);
    rt_scene_destroy(s);
}

/* A ground sphere of radius 1e4 with its top at y = -0.5, beside unit-sized
 * objects at the origin: the hit point carries the rounding of radius n
 * (eps r, about 1e-3 in float), and the shadow ray starts at most 8 eps r
 * above the exact surface (the old 16 eps (|c| + r) put it 32 eps r up). */
static void test_a_radius_1e4_ground_spawns_within_8_eps_r_of_its_surface(void)
{
    rt_sphere ground = sphere(v3(0, (rt_real)-10000.5, 0), 10000, 0);
    int i;
    for (i = 0; i < 16; i++) {
        rt_real x = (rt_real)(0.31 * i - 2.5), z = (rt_real)(0.17 * i - 1.2);
        rt_ray r = rt_ray_make(v3(x, 1, z + 1), v3(0, -1, -1)), s;
        rt_hit h;
        ld above;
        CHECK(rt_sphere_intersect(&ground, r, 0, RT_INFINITY, &h));
        s = rt_ray_spawn(&h, rt_vec3_normalize(v3(1, 1, 1)));
        above = sphere_distance(s.origin, &ground);
        CHECK(above > 0);
        CHECK(above <= 8 * (ld)EPS * ground.radius);
        CHECK(!rt_sphere_intersect(&ground, s, 0, RT_INFINITY, &h));
        if (!(above > 0 && above <= 8 * (ld)EPS * ground.radius))
            printf("  radius-1e4 ground: shadow ray starts %.3Lg above it (eps r = %.3Lg)\n", above,
                   (ld)EPS * ground.radius);
    }
}

/* A plane through the origin hit at y = 0 exactly has a zero error bound
 * along its normal; the spawned ray still starts off it, on the side it
 * leaves to, and does not find it again. */
static void test_an_exactly_computed_point_still_spawns_off_its_surface(void)
{
    rt_plane p = plane(v3(0, 0, 0), v3(0, 1, 0), 0);
    rt_hit h, again;
    rt_ray s;
    CHECK(rt_plane_intersect(&p, rt_ray_make(v3(0, 1, 0), v3(0, -1, 0)), 0, RT_INFINITY, &h));
    CHECK(h.point.x == 0 && h.point.y == 0 && h.point.z == 0);
    CHECK(h.error.y == 0);
    s = rt_ray_spawn(&h, v3(1, 1, 0));
    CHECK(s.origin.y > 0);
    CHECK(!rt_plane_intersect(&p, s, 0, RT_INFINITY, &again));
    s = rt_ray_spawn(&h, v3(1, -1, 0));
    CHECK(s.origin.y < 0);
    CHECK(!rt_plane_intersect(&p, s, 0, RT_INFINITY, &again));
}

/* With a zero error bound each coordinate moves exactly one ulp the way the
 * normal points (libm's nextafter is the reference): from +0 and -0 alike
 * to the smallest subnormal of that sign, across subnormals and huge values,
 * and not at all along an axis the normal does not lean on. */
static void test_a_zero_error_spawn_steps_each_coordinate_one_ulp_along_the_normal(void)
{
    const rt_real zero = 0;
    const rt_real values[] = {0, -zero, 1, -1, (rt_real)0.1, -(rt_real)1e-3, RT_REAL_MIN, -RT_REAL_MIN,
                              RT_REAL_MIN / 1024, RT_REAL_MAX / 2, -RT_REAL_MAX / 2, (rt_real)1e5};
    const rt_real signs[] = {1, -1};
    size_t i, j;
    int bad = 0;
    for (i = 0; i < sizeof values / sizeof values[0]; i++)
        for (j = 0; j < 2; j++) {
            rt_hit h;
            rt_ray r;
            rt_real want;
            memset(&h, 0, sizeof h);
            h.point = v3(values[i], values[i], 3);
            h.normal = v3(signs[j], 0, 0); /* y and z must not move */
            r = rt_ray_spawn(&h, h.normal);
#ifdef RT_REAL_FLOAT
            want = nextafterf(values[i], signs[j] * RT_INFINITY);
#else
            want = nextafter(values[i], signs[j] * RT_INFINITY);
#endif
            if (memcmp(&r.origin.x, &want, sizeof want) != 0 || r.origin.y != values[i] ||
                r.origin.z != 3) {
                printf("  value %.17g normal x %g: origin x %.17g, y %.17g; want x %.17g\n", (double)values[i],
                       (double)signs[j], (double)r.origin.x, (double)r.origin.y, (double)want);
                bad++;
            }
        }
    CHECK(bad == 0);
}

int main(void)
{
    RUN(test_a_floor_at_1e5_spawns_shadow_rays_within_4_eps_y_above_it);
    RUN(test_shadow_rays_under_a_sphere_floating_0_15_above_a_floor_at_1e5_start_outside_it);
    RUN(test_a_radius_1e4_ground_spawns_within_8_eps_r_of_its_surface);
    RUN(test_an_exactly_computed_point_still_spawns_off_its_surface);
    RUN(test_a_zero_error_spawn_steps_each_coordinate_one_ulp_along_the_normal);
    return check_summary("test_ray");
}
