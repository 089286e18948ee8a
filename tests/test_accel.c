/* The acceleration structures built by rt_scene_commit: a hierarchy and the
 * flat loop must find exactly the same hits, for any distribution of shapes. */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include "check.h"
#include "raytrace.h"

static uint32_t rng_state;

static double rng01(void) /* xorshift32, [0, 1) */
{
    rng_state ^= rng_state << 13;
    rng_state ^= rng_state >> 17;
    rng_state ^= rng_state << 5;
    return (double)(rng_state >> 8) / 16777216.0;
}

static rt_vec3 rng_vec(double lo, double hi)
{
    double x = lo + (hi - lo) * rng01(), y = lo + (hi - lo) * rng01(), z = lo + (hi - lo) * rng01();
    return rt_vec3_make((rt_real)x, (rt_real)y, (rt_real)z);
}

/* layout 0: a uniform cloud; 1: all on one line; 2: all at one centre;
 * 3: clustered at two far-apart spots */
static rt_scene *make_scene(uint32_t seed, int n_spheres, int n_cylinders, int layout, rt_accel accel)
{
    rt_scene *s;
    rt_material m = rt_material_rough(rt_vec3_splat((rt_real)0.5), rt_vec3_splat(0), 1);
    uint32_t id;
    int i;
    rng_state = seed;
    if (rt_scene_create(&s, NULL) != RT_OK)
        return NULL;
    rt_scene_add_material(s, &m, &id);
    for (i = 0; i < n_spheres; i++) {
        rt_sphere sp;
        sp.center = layout == 0 ? rng_vec(-10, 10)
                  : layout == 1 ? rt_vec3_make((rt_real)(i * 0.5), 0, 0)
                  : layout == 2 ? rt_vec3_splat(1)
                  : layout == 3 ? rt_vec3_add(rng_vec(-1, 1), rt_vec3_splat((rt_real)(i % 2 ? 1000 : -1000)))
                                : rt_vec3_make((rt_real)pow(2, i), 0, 0);
        sp.radius = (rt_real)(layout == 4 ? 0.4 * pow(2, i) : 0.05 + 0.5 * rng01());
        sp.material = id;
        CHECK_STATUS(rt_scene_add_sphere(s, sp), RT_OK);
    }
    for (i = 0; i < n_cylinders; i++) {
        rt_cylinder c;
        c.base = rng_vec(-10, 10);
        c.axis = rng_vec(-1, 1);
        if (rt_vec3_length(c.axis) < (rt_real)0.1)
            c.axis = rt_vec3_make(0, 1, 0);
        c.radius = (rt_real)(0.05 + 0.3 * rng01());
        c.height = (rt_real)(0.1 + 2 * rng01());
        c.material = id;
        CHECK_STATUS(rt_scene_add_cylinder(s, c), RT_OK);
    }
    rt_scene_set_accel(s, accel);
    CHECK_STATUS(rt_scene_commit(s), RT_OK);
    return s;
}

/* A point near a random shape of the scene (or in the cloud's box). */
static rt_vec3 random_target(const rt_scene *s)
{
    size_t ns, nc;
    const rt_sphere *sp = rt_scene_spheres(s, &ns);
    const rt_cylinder *cy = rt_scene_cylinders(s, &nc);
    size_t k = (size_t)(rng01() * (double)(ns + nc));
    if (k < ns)
        return rt_vec3_add(sp[k].center, rng_vec(-sp[k].radius, sp[k].radius));
    if (k < ns + nc)
        return rt_vec3_add(cy[k - ns].base, rng_vec(-cy[k - ns].height, cy[k - ns].height));
    return rng_vec(-10, 10);
}

/* Fires rays from random origins around the cloud at points near its shapes;
 * every fourth ray runs along a coordinate axis instead (slabs it never
 * crosses, inverses clamped to the largest value). */
static void compare_paths(uint32_t seed, int n_spheres, int n_cylinders, int layout, int rays)
{
    rt_scene *flat = make_scene(seed, n_spheres, n_cylinders, layout, RT_ACCEL_FLAT);
    rt_scene *bvh = make_scene(seed, n_spheres, n_cylinders, layout, RT_ACCEL_BVH);
    int i, mismatches = 0, hits = 0;
    if (!flat || !bvh)
        return;
    rng_state = seed * 7 + 1;
    for (i = 0; i < rays; i++) {
        rt_vec3 target = random_target(flat), o = rt_vec3_add(target, rng_vec(-30, 30));
        rt_ray r = rt_ray_make(o, rt_vec3_normalize(rt_vec3_sub(target, o)));
        if (i % 4 == 3) {
            int axis = (int)(rng01() * 3);
            rt_real sign = rng01() < 0.5 ? -1 : 1, *e = axis == 0 ? &r.direction.x : axis == 1 ? &r.direction.y : &r.direction.z;
            r.origin = target;
            r.direction = rt_vec3_splat(0);
            *e = sign;
            if (axis == 0)
                r.origin.x -= 30 * sign;
            else if (axis == 1)
                r.origin.y -= 30 * sign;
            else
                r.origin.z -= 30 * sign;
        }
        rt_hit a, b;
        bool ha = rt_scene_intersect(flat, r, 0, RT_INFINITY, &a);
        bool hb = rt_scene_intersect(bvh, r, 0, RT_INFINITY, &b);
        rt_real limit = (rt_real)(20 * rng01());
        if (ha != hb || (ha && (a.t != b.t || a.kind != b.kind || a.shape != b.shape)))
            mismatches++;
        if (rt_scene_occluded(flat, r, 0, limit) != rt_scene_occluded(bvh, r, 0, limit))
            mismatches++;
        hits += ha;
    }
    if (mismatches)
        printf("  seed %u layout %d: %d mismatches in %d rays\n", (unsigned)seed, layout, mismatches, rays);
    CHECK(mismatches == 0);
    CHECK(hits > 0);
    rt_scene_destroy(flat);
    rt_scene_destroy(bvh);
}

static void test_bvh_and_flat_loop_find_identical_hits_in_a_cloud(void)
{
    compare_paths(12345, 500, 0, 0, 20000);
    compare_paths(777, 0, 300, 0, 20000);
    compare_paths(4242, 200, 200, 0, 20000);
}

static void test_bvh_and_flat_loop_agree_on_degenerate_layouts(void)
{
    compare_paths(1, 2000, 0, 1, 5000); /* a line: deep splits */
    compare_paths(2, 300, 0, 2, 5000);  /* one centre: no split possible */
    compare_paths(3, 400, 0, 3, 5000);  /* two far clusters */
#ifndef RT_REAL_FLOAT /* float cannot square these radii */
    compare_paths(5, 100, 0, 4, 5000);  /* x = 2^i, r = 0.4 x: a chain of lopsided SAH
                                          * splits, median splits below depth 32 */
#endif
    compare_paths(4, 1, 1, 0, 5000);    /* a single shape of each kind */
}

/* Every small size: nodes with two, three and four children, empty child
 * slots, leaves beside inner nodes. */
static void test_bvh_and_flat_loop_agree_on_every_small_scene(void)
{
    int n;
    for (n = 2; n <= 48; n++)
        compare_paths((uint32_t)(100 + n), n, n % 3, 0, 400);
}

/* Found by fuzzing: a sphere near the largest coordinate made the median
 * split loop for ever (and box centroids overflow there). */
static void test_bvh_builds_with_a_sphere_at_the_edge_of_the_range(void)
{
    rt_scene *bvh;
    rt_material m = rt_material_rough(rt_vec3_splat((rt_real)0.5), rt_vec3_splat(0), 1);
    rt_hit h;
    uint32_t id;
    int i;
    CHECK_STATUS(rt_scene_create(&bvh, NULL), RT_OK);
    rt_scene_add_material(bvh, &m, &id);
    for (i = 0; i < 40; i++) {
        rt_sphere sp;
        sp.center = rt_vec3_make((rt_real)(i % 8) - 4, (rt_real)(i / 8), 0);
        if (i == 17)
            sp.center.x = -RT_REAL_MAX / 2;
        sp.radius = (rt_real)0.25;
        sp.material = id;
        CHECK_STATUS(rt_scene_add_sphere(bvh, sp), RT_OK);
    }
    rt_scene_set_accel(bvh, RT_ACCEL_BVH);
    CHECK_STATUS(rt_scene_commit(bvh), RT_OK);
    CHECK(rt_scene_intersect(bvh, rt_ray_make(rt_vec3_make(-4, 0, 5), rt_vec3_make(0, 0, -1)), 0, RT_INFINITY, &h));
    CHECK_NEAR(h.t, 4.75, 64 * RT_REAL_EPSILON);
    rt_scene_destroy(bvh);
}

static void test_bvh_visits_fewer_boxes_than_shapes_per_ray(void)
{
    rt_scene *s = make_scene(99, 10000, 0, 0, RT_ACCEL_AUTO);
    rt_render_job job;
    rt_image img;
    rt_render_stats st;
    rt_render_job_default(&job);
    job.options.width = 32;
    job.options.height = 24;
    rt_camera_set(&job.camera, rt_vec3_make(0, 0, 30), rt_vec3_splat(0), rt_vec3_make(0, 1, 0), 40);
    CHECK_STATUS(rt_render(s, &job, &img, &st), RT_OK);
    /* a flat loop would test all 10000 spheres for every camera ray */
    CHECK(st.tests[RT_SHAPE_SPHERE] < st.primary_rays * 200);
    CHECK(st.nodes_visited > 0);
    rt_image_free(&img);
    rt_scene_destroy(s);
}

/* A scene of n spheres of radius about `scale` around `offset`, in a BVH
 * and in a flat loop. */
static void edge_scenes(uint32_t seed, int n, double scale, double offset, rt_scene *out[2])
{
    rt_material m = rt_material_rough(rt_vec3_splat((rt_real)0.5), rt_vec3_splat(0), 1);
    int k, i;
    for (k = 0; k < 2; k++) {
        uint32_t id;
        rng_state = seed;
        CHECK_STATUS(rt_scene_create(&out[k], NULL), RT_OK);
        rt_scene_add_material(out[k], &m, &id);
        for (i = 0; i < n; i++) {
            rt_sphere sp;
            rt_vec3 c = rng_vec(-10, 10);
            sp.center = rt_vec3_make((rt_real)(offset + scale * c.x), (rt_real)(offset + scale * c.y),
                                     (rt_real)(offset + scale * c.z));
            sp.radius = (rt_real)(scale * (0.2 + rng01()));
            sp.material = id;
            CHECK_STATUS(rt_scene_add_sphere(out[k], sp), RT_OK);
        }
        rt_scene_set_accel(out[k], k ? RT_ACCEL_FLAT : RT_ACCEL_BVH);
        CHECK_STATUS(rt_scene_commit(out[k]), RT_OK);
    }
}

/* Component `axis` of v. */
static rt_real *axis_of(rt_vec3 *v, int axis)
{
    return axis == 0 ? &v->x : axis == 1 ? &v->y : &v->z;
}

/* The box tests of the hierarchy (float, with a pad, wherever the values
 * allow) may meet more boxes than exist, never fewer: rays at their edges
 * find exactly the flat loop's hits. Each ray starts on a face plane of a
 * sphere's box (c + r on an axis), runs in that plane or with a direction
 * component of 0, 1e-30 or 1e-12 across it, along the plane past the
 * sphere's extreme point (a tangent), or from 1e6 radii away; some over a
 * negative t_min. Scenes: radius 1 at the origin, at 1e6 and at 1e12 (the
 * origin's float rounding dominates the pad), tiny (1e-15) and beyond the
 * float test's range (1e20, where the rt_real test serves). */
static void test_bvh_misses_no_hit_at_box_edges(void)
{
    static const double cases[][2] = {{1, 0},     {1, 1e6},  {1e-3, 1e3}, {1, 1e12},
                                      {1e-15, 0}, {1, 1e20}, {1e10, 0}};
    size_t c;
    for (c = 0; c < sizeof cases / sizeof cases[0]; c++) {
        rt_scene *s[2];
        const rt_sphere *sp;
        size_t n;
        int i, mismatches = 0, hits = 0;
        double scale = cases[c][0], offset = cases[c][1];
#ifdef RT_REAL_FLOAT /* float cannot place radius 1 at 1e12 or square 1e-15 */
        if (offset / scale > 1e5 || scale < 1e-10 || scale > 1e8)
            continue;
#endif
        edge_scenes((uint32_t)(31 + c), 300, scale, offset, s);
        sp = rt_scene_spheres(s[1], &n);
        rng_state = (uint32_t)(977 + c);
        for (i = 0; i < 20000; i++) {
            const rt_sphere *k = &sp[(size_t)(rng01() * (double)n)];
            int face = (int)(rng01() * 3), along = (face + 1 + (int)(rng01() * 2)) % 3, kind = i % 6;
            rt_real side = rng01() < 0.5 ? -1 : 1, r = k->radius, t_min = i % 7 == 0 ? -1e3 * r : 0;
            rt_vec3 o = rt_vec3_add(k->center, rng_vec(-r, r)), d = rt_vec3_splat(0);
            rt_hit a, b;
            bool ha, hb;
            rt_vec3 centre = k->center;
            *axis_of(&o, face) = *axis_of(&centre, face) + side * r; /* on the face plane */
            *axis_of(&d, along) = rng01() < 0.5 ? -1 : 1;
            if (kind == 1 || kind == 2) /* across the plane, barely */
                *axis_of(&d, face) = (rt_real)(kind == 1 ? 1e-30 : 1e-12) * (rng01() < 0.5 ? -1 : 1);
            if (kind == 3) { /* past the extreme point: a tangent in the plane */
                o = k->center;
                *axis_of(&o, face) += side * r;
                *axis_of(&o, along) -= 3 * r * *axis_of(&d, along);
            }
            if (kind == 4) /* from far away, at a point of the face */
                o = rt_vec3_sub(o, rt_vec3_scale(rt_vec3_normalize(rt_vec3_add(d, rng_vec(-1, 1))), 1e6 * r));
            if (kind == 5) /* any direction from the face */
                d = rng_vec(-1, 1);
            ha = rt_scene_intersect(s[1], rt_ray_make(o, d), t_min, RT_INFINITY, &a);
            hb = rt_scene_intersect(s[0], rt_ray_make(o, d), t_min, RT_INFINITY, &b);
            if (ha != hb || (ha && (a.t != b.t || a.shape != b.shape)))
                mismatches++;
            if (rt_scene_occluded(s[1], rt_ray_make(o, d), t_min, 4 * r) !=
                rt_scene_occluded(s[0], rt_ray_make(o, d), t_min, 4 * r))
                mismatches++;
            hits += ha;
        }
        if (mismatches)
            printf("  scale %g offset %g: %d mismatches in 20000 rays\n", scale, offset, mismatches);
        CHECK(mismatches == 0);
        CHECK(hits > 1000);
        rt_scene_destroy(s[0]);
        rt_scene_destroy(s[1]);
    }
}

int main(void)
{
    RUN(test_bvh_and_flat_loop_find_identical_hits_in_a_cloud);
    RUN(test_bvh_and_flat_loop_agree_on_degenerate_layouts);
    RUN(test_bvh_and_flat_loop_agree_on_every_small_scene);
    RUN(test_bvh_builds_with_a_sphere_at_the_edge_of_the_range);
    RUN(test_bvh_visits_fewer_boxes_than_shapes_per_ray);
    RUN(test_bvh_misses_no_hit_at_box_edges);
    return check_summary("test_accel");
}
