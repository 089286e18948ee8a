/* Tests of building, committing and querying scenes: what the add_* calls
 * reject (leaving the scene as it was), commit state, the nearest hit over
 * shapes of every kind, the any-hit query's interval, and that every byte the
 * scene allocates through a caller's allocator is given back. */
#include <stdlib.h>
#include <string.h>
#include "raytrace.h"
#include "check.h"
#include "shorthand.h"

#define EPS RT_REAL_EPSILON

static rt_real nan_value(void)
{
    volatile rt_real zero = 0;
    return zero / zero;
}

static rt_real inf_value(void)
{
    volatile rt_real zero = 0;
    return 1 / zero;
}

/* ---- a counting allocator that checks the sizes it is given back ---- */

#define COUNTER_SLOTS 256

typedef struct counter {
    void *ptr[COUNTER_SLOTS];
    size_t size[COUNTER_SLOTS];
    long live, allocations, bad_sizes, untracked;
    bool fail; /* refuse every request for memory */
} counter;

static int counter_find(counter *c, void *p)
{
    int i;
    for (i = 0; i < COUNTER_SLOTS; i++)
        if (c->ptr[i] == p)
            return i;
    return -1;
}

static void *counting_alloc(void *ud, void *ptr, size_t old_size, size_t new_size)
{
    counter *c = ud;
    int slot = ptr ? counter_find(c, ptr) : -1;
    void *p;
    if (ptr && (slot < 0 || c->size[slot] != old_size))
        c->bad_sizes++;
    if (new_size == 0) {
        if (ptr) {
            if (slot >= 0)
                c->ptr[slot] = NULL;
            c->live--;
            free(ptr);
        }
        return NULL;
    }
    if (c->fail)
        return NULL;
    p = realloc(ptr, new_size);
    if (!p)
        return NULL;
    c->allocations++;
    if (!ptr) {
        c->live++;
        slot = counter_find(c, NULL);
    }
    if (slot >= 0) {
        c->ptr[slot] = p;
        c->size[slot] = new_size;
    } else {
        c->untracked++;
    }
    return p;
}

static rt_allocator counting_allocator(counter *c)
{
    rt_allocator a;
    memset(c, 0, sizeof *c);
    a.fn = counting_alloc;
    a.ud = c;
    return a;
}

/* ---- scene snapshots ---- */

typedef struct shape_counts {
    size_t materials, spheres, planes, cylinders, lights;
    bool committed;
} shape_counts;

static shape_counts counts_of(const rt_scene *s)
{
    shape_counts c;
    (void)rt_scene_materials(s, &c.materials);
    (void)rt_scene_spheres(s, &c.spheres);
    (void)rt_scene_planes(s, &c.planes);
    (void)rt_scene_cylinders(s, &c.cylinders);
    (void)rt_scene_lights(s, &c.lights);
    c.committed = rt_scene_is_committed(s);
    return c;
}

static bool same_counts(shape_counts a, shape_counts b)
{
    return a.materials == b.materials && a.spheres == b.spheres && a.planes == b.planes &&
           a.cylinders == b.cylinders && a.lights == b.lights && a.committed == b.committed;
}

/* A committed scene with one rough material, one shape of each kind and a
 * light. */
static rt_scene *small_scene(const rt_allocator *alloc)
{
    rt_scene *s = NULL;
    rt_material m = rt_material_rough(v3(0.5, 0.5, 0.5), v3(0, 0, 0), 1);
    CHECK_STATUS(rt_scene_create(&s, alloc), RT_OK);
    if (!s)
        return NULL;
    CHECK_STATUS(rt_scene_add_material(s, &m, NULL), RT_OK);
    CHECK_STATUS(rt_scene_add_sphere(s, sphere(v3(0, 0, 0), 1, 0)), RT_OK);
    CHECK_STATUS(rt_scene_add_plane(s, plane(v3(0, -1, 0), v3(0, 1, 0), 0)), RT_OK);
    CHECK_STATUS(rt_scene_add_cylinder(s, cylinder(v3(2, -1, 0), v3(0, 1, 0), 0.5, 1, 0)), RT_OK);
    CHECK_STATUS(rt_scene_add_light(s, rt_light_directional(v3(1, 1, 1), v3(1, 1, 1))), RT_OK);
    CHECK_STATUS(rt_scene_commit(s), RT_OK);
    return s;
}

static void test_new_scene_has_the_documented_defaults(void)
{
    rt_scene *s = NULL;
    rt_vec3 la, bg;
    size_t n;
    CHECK_STATUS(rt_scene_create(&s, NULL), RT_OK);
    CHECK(s);
    if (!s)
        return;
    la = rt_scene_ambient(s);
    bg = rt_scene_background(s);
    CHECK(la.x == 0 && la.y == 0 && la.z == 0 && bg.x == 0 && bg.y == 0 && bg.z == 0);
    rt_scene_materials(s, &n);
    CHECK(n == 0);
    rt_scene_lights(s, &n);
    CHECK(n == 0);
    rt_scene_spheres(s, &n);
    CHECK(n == 0);
    rt_scene_destroy(s);
    rt_scene_destroy(NULL); /* allowed */
}

static void test_background_follows_ambient_until_set(void)
{
    rt_scene *s = NULL;
    rt_vec3 bg;
    CHECK_STATUS(rt_scene_create(&s, NULL), RT_OK);
    CHECK(s);
    if (!s)
        return;
    CHECK_STATUS(rt_scene_set_ambient(s, v3(0.4, 0.4, 0.4)), RT_OK);
    bg = rt_scene_background(s);
    CHECK(bg.x == (rt_real)0.4 && bg.z == (rt_real)0.4);
    CHECK_STATUS(rt_scene_set_background(s, v3(0, 0.5, 1)), RT_OK);
    CHECK_STATUS(rt_scene_set_ambient(s, v3(0.1, 0.1, 0.1)), RT_OK);
    bg = rt_scene_background(s);
    CHECK(bg.x == 0 && bg.y == 0.5 && bg.z == 1);
    CHECK(rt_scene_ambient(s).x == (rt_real)0.1);
    CHECK_STATUS(rt_scene_set_ambient(s, v3(-0.1, 0, 0)), RT_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(rt_scene_set_background(s, v3(0, nan_value(), 0)), RT_ERR_INVALID_ARGUMENT);
    CHECK(rt_scene_ambient(s).x == (rt_real)0.1 && rt_scene_background(s).y == 0.5);
    rt_scene_destroy(s);
}

static void test_materials_get_consecutive_ids(void)
{
    rt_scene *s = NULL;
    rt_material a = rt_material_rough(v3(0.1, 0.2, 0.3), v3(0, 0, 0), 1), b = rt_material_refractive(1.5);
    uint32_t ia = 99, ib = 99;
    size_t n;
    const rt_material *ms;
    CHECK_STATUS(rt_scene_create(&s, NULL), RT_OK);
    CHECK(s);
    if (!s)
        return;
    CHECK_STATUS(rt_scene_add_material(s, &a, &ia), RT_OK);
    CHECK(ia == 0);
    CHECK_STATUS(rt_scene_add_material(s, &b, &ib), RT_OK);
    CHECK(ib == 1);
    ms = rt_scene_materials(s, &n);
    CHECK(n == 2 && ms[1].kind == RT_MATERIAL_REFRACTIVE && ms[0].as.rough.kd.y == (rt_real)0.2);
    rt_scene_destroy(s);
}

static void test_add_rejects_bad_shapes_and_leaves_the_scene_unchanged(void)
{
    rt_real nan = nan_value();
    rt_scene *s = small_scene(NULL);
    rt_material bad = rt_material_rough(v3(-1, 0, 0), v3(0, 0, 0), 1);
    shape_counts before;
    if (!s)
        return;
    before = counts_of(s);
    CHECK(before.committed && before.spheres == 1 && before.materials == 1);
    /* spheres: radius <= 0, NaN, infinite centre, undefined material */
    CHECK_STATUS(rt_scene_add_sphere(s, sphere(v3(0, 0, 0), 0, 0)), RT_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(rt_scene_add_sphere(s, sphere(v3(0, 0, 0), -1, 0)), RT_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(rt_scene_add_sphere(s, sphere(v3(0, 0, 0), nan, 0)), RT_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(rt_scene_add_sphere(s, sphere(v3(nan, 0, 0), 1, 0)), RT_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(rt_scene_add_sphere(s, sphere(v3(0, inf_value(), 0), 1, 0)), RT_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(rt_scene_add_sphere(s, sphere(v3(0, 0, 0), 1, 1)), RT_ERR_INVALID_ARGUMENT);
    /* planes: zero or NaN normal, NaN point, undefined material */
    CHECK_STATUS(rt_scene_add_plane(s, plane(v3(0, 0, 0), v3(0, 0, 0), 0)), RT_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(rt_scene_add_plane(s, plane(v3(0, 0, 0), v3(nan, 1, 0), 0)), RT_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(rt_scene_add_plane(s, plane(v3(0, nan, 0), v3(0, 1, 0), 0)), RT_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(rt_scene_add_plane(s, plane(v3(0, 0, 0), v3(0, 1, 0), 7)), RT_ERR_INVALID_ARGUMENT);
    /* cylinders: zero axis, radius or height <= 0, NaN, undefined material */
    CHECK_STATUS(rt_scene_add_cylinder(s, cylinder(v3(0, 0, 0), v3(0, 0, 0), 1, 1, 0)), RT_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(rt_scene_add_cylinder(s, cylinder(v3(0, 0, 0), v3(0, 1, 0), 0, 1, 0)), RT_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(rt_scene_add_cylinder(s, cylinder(v3(0, 0, 0), v3(0, 1, 0), -2, 1, 0)), RT_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(rt_scene_add_cylinder(s, cylinder(v3(0, 0, 0), v3(0, 1, 0), 1, 0, 0)), RT_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(rt_scene_add_cylinder(s, cylinder(v3(0, 0, 0), v3(0, 1, 0), 1, -1, 0)), RT_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(rt_scene_add_cylinder(s, cylinder(v3(0, 0, 0), v3(0, 1, 0), nan, 1, 0)), RT_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(rt_scene_add_cylinder(s, cylinder(v3(0, 0, 0), v3(0, 1, 0), 1, 1, 1)), RT_ERR_INVALID_ARGUMENT);
    /* materials and lights */
    CHECK_STATUS(rt_scene_add_material(s, &bad, NULL), RT_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(rt_scene_add_light(s, rt_light_directional(v3(0, 0, 0), v3(1, 1, 1))), RT_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(rt_scene_add_light(s, rt_light_point(v3(0, 0, 0), v3(-1, 1, 1))), RT_ERR_INVALID_ARGUMENT);
    CHECK(same_counts(counts_of(s), before));
    rt_scene_destroy(s);
}

static void test_add_normalises_normals_axes_and_light_directions(void)
{
    rt_scene *s = small_scene(NULL);
    const rt_plane *p;
    const rt_cylinder *c;
    const rt_light *l;
    size_t n;
    if (!s)
        return;
    CHECK_STATUS(rt_scene_add_plane(s, plane(v3(0, 0, 0), v3(0, 0, 5), 0)), RT_OK);
    CHECK_STATUS(rt_scene_add_cylinder(s, cylinder(v3(0, 0, 0), v3(3, 0, 4), 1, 1, 0)), RT_OK);
    CHECK_STATUS(rt_scene_add_light(s, rt_light_point(v3(0, 9, 0), v3(1, 1, 1))), RT_OK);
    p = rt_scene_planes(s, &n);
    CHECK(n == 2 && p[1].normal.z == 1);
    c = rt_scene_cylinders(s, &n);
    CHECK(n == 2);
    CHECK_NEAR(c[1].axis.x, 0.6, 2 * EPS);
    CHECK_NEAR(c[1].axis.z, 0.8, 2 * EPS);
    l = rt_scene_lights(s, &n);
    CHECK(n == 2 && l[1].kind == RT_LIGHT_POINT && l[1].position.y == 9);
    CHECK_NEAR(rt_vec3_length(l[0].direction), 1, 2 * EPS);
    rt_scene_destroy(s);
}

static void test_uncommitted_scene_hits_nothing_and_does_not_render(void)
{
    rt_scene *s = small_scene(NULL);
    rt_ray r = rt_ray_make(v3(0, 0, 5), v3(0, 0, -1));
    rt_hit h;
    rt_image img;
    rt_render_job job;
    if (!s)
        return;
    CHECK(rt_scene_is_committed(s));
    CHECK(rt_scene_intersect(s, r, 0, RT_INFINITY, &h));
    CHECK_STATUS(rt_scene_add_sphere(s, sphere(v3(0, 5, 0), 1, 0)), RT_OK);
    CHECK(!rt_scene_is_committed(s));
    CHECK(!rt_scene_intersect(s, r, 0, RT_INFINITY, &h));
    CHECK(!rt_scene_occluded(s, r, 0, RT_INFINITY));
    rt_render_job_default(&job);
    job.options.width = 4;
    job.options.height = 3;
    CHECK_STATUS(rt_render(s, &job, &img, NULL), RT_ERR_NOT_COMMITTED);
    CHECK(img.pixels == NULL);
    CHECK_STATUS(rt_scene_commit(s), RT_OK);
    CHECK(rt_scene_is_committed(s));
    CHECK(rt_scene_intersect(s, r, 0, RT_INFINITY, &h));
    CHECK_STATUS(rt_render(s, &job, &img, NULL), RT_OK);
    CHECK(img.pixels != NULL);
    rt_image_free(&img);
    rt_scene_destroy(s);
}

/* Along the ray from (0, 0, 10) towards -z the surfaces lie at
 *   t = 3    plane 1 (z = 7)          t = 5.5, 6.5  cylinder 1 (axis x, at z = 4)
 *   t = 7, 8 sphere 2 (z = 2.5, r .5) t = 11, 13    sphere 1 (z = -2, r 1)
 *   t = 15   plane 0 (z = -5)
 * with shape 0 of the first two kinds off the ray. Each shape has its own
 * material. Stepping t_min past each hit finds the next. */
static void test_scene_intersect_returns_the_nearest_hit_over_all_kinds(void)
{
    static const struct {
        rt_real t;
        rt_shape_kind kind;
        uint32_t shape, material;
        bool outside;
    } want[8] = {{3, RT_SHAPE_PLANE, 1, 6, true},      {5.5, RT_SHAPE_CYLINDER, 1, 4, true},
                 {6.5, RT_SHAPE_CYLINDER, 1, 4, false}, {7, RT_SHAPE_SPHERE, 2, 2, true},
                 {8, RT_SHAPE_SPHERE, 2, 2, false},     {11, RT_SHAPE_SPHERE, 1, 1, true},
                 {13, RT_SHAPE_SPHERE, 1, 1, false},    {15, RT_SHAPE_PLANE, 0, 5, true}};
    rt_scene *s = NULL;
    rt_material m = rt_material_rough(v3(0.5, 0.5, 0.5), v3(0, 0, 0), 1);
    rt_ray r = rt_ray_make(v3(0, 0, 10), v3(0, 0, -1));
    rt_real t_min = 0;
    rt_hit h;
    int i;
    CHECK_STATUS(rt_scene_create(&s, NULL), RT_OK);
    CHECK(s);
    if (!s)
        return;
    for (i = 0; i < 7; i++)
        CHECK_STATUS(rt_scene_add_material(s, &m, NULL), RT_OK);
    CHECK_STATUS(rt_scene_add_sphere(s, sphere(v3(5, 5, 0), 1, 0)), RT_OK);
    CHECK_STATUS(rt_scene_add_sphere(s, sphere(v3(0, 0, -2), 1, 1)), RT_OK);
    CHECK_STATUS(rt_scene_add_sphere(s, sphere(v3(0, 0, 2.5), 0.5, 2)), RT_OK);
    CHECK_STATUS(rt_scene_add_cylinder(s, cylinder(v3(-5, -5, 0), v3(0, 1, 0), 1, 1, 3)), RT_OK);
    CHECK_STATUS(rt_scene_add_cylinder(s, cylinder(v3(-1, 0, 4), v3(1, 0, 0), 0.5, 2, 4)), RT_OK);
    CHECK_STATUS(rt_scene_add_plane(s, plane(v3(0, 0, -5), v3(0, 0, 1), 5)), RT_OK);
    CHECK_STATUS(rt_scene_add_plane(s, plane(v3(0, 0, 7), v3(0, 0, 1), 6)), RT_OK);
    CHECK_STATUS(rt_scene_commit(s), RT_OK);
    for (i = 0; i < 8; i++) {
        bool found = rt_scene_intersect(s, r, t_min, RT_INFINITY, &h);
        CHECK(found);
        if (!found)
            break;
        CHECK_NEAR(h.t, want[i].t, 64 * EPS);
        CHECK(h.kind == want[i].kind);
        CHECK(h.shape == want[i].shape);
        CHECK(h.material == want[i].material);
        CHECK(h.outside == want[i].outside);
        t_min = h.t + (rt_real)0.25;
    }
    CHECK(!rt_scene_intersect(s, r, t_min, RT_INFINITY, &h));
    /* a t_max short of the first surface finds nothing */
    CHECK(!rt_scene_intersect(s, r, 0, 2.5, &h));
    rt_scene_destroy(s);
}

static void test_scene_occluded_counts_only_blockers_inside_the_interval(void)
{
    rt_scene *s = NULL;
    rt_material m = rt_material_rough(v3(0.5, 0.5, 0.5), v3(0, 0, 0), 1);
    rt_ray r = rt_ray_make(v3(0, 0, 0), v3(0, 0, 1));
    CHECK_STATUS(rt_scene_create(&s, NULL), RT_OK);
    CHECK(s);
    if (!s)
        return;
    CHECK_STATUS(rt_scene_add_material(s, &m, NULL), RT_OK);
    /* a sphere over t in [4.5, 5.5], a cylinder over [20, 21], a plane at 30 */
    CHECK_STATUS(rt_scene_add_sphere(s, sphere(v3(0, 0, 5), 0.5, 0)), RT_OK);
    CHECK_STATUS(rt_scene_add_cylinder(s, cylinder(v3(0, -1, 20.5), v3(0, 1, 0), 0.5, 2, 0)), RT_OK);
    CHECK_STATUS(rt_scene_add_plane(s, plane(v3(0, 0, 30), v3(0, 0, -1), 0)), RT_OK);
    CHECK_STATUS(rt_scene_commit(s), RT_OK);
    CHECK(!rt_scene_occluded(s, r, 0, 4));
    CHECK(rt_scene_occluded(s, r, 0, 5));
    CHECK(rt_scene_occluded(s, r, 0, RT_INFINITY));
    CHECK(!rt_scene_occluded(s, r, 6, 19.5));
    CHECK(rt_scene_occluded(s, r, 6, 20.5));
    CHECK(!rt_scene_occluded(s, r, 22, 29));
    CHECK(rt_scene_occluded(s, r, 22, 31));
    CHECK(!rt_scene_occluded(s, r, 31, RT_INFINITY));
    CHECK(!rt_scene_occluded(s, rt_ray_make(v3(0, 0, 0), v3(0, 0, -1)), 0, RT_INFINITY));
    rt_scene_destroy(s);
}

static void test_counting_allocator_sees_every_allocation_freed_after_destroy(void)
{
    counter c;
    rt_allocator a = counting_allocator(&c);
    rt_scene *s = small_scene(&a);
    rt_render_job job;
    rt_image img;
    int i;
    if (!s)
        return;
    /* enough shapes to make every array grow a few times */
    for (i = 0; i < 40; i++) {
        CHECK_STATUS(rt_scene_add_sphere(s, sphere(v3((rt_real)i, 3, -4), 0.4, 0)), RT_OK);
        CHECK_STATUS(rt_scene_add_cylinder(s, cylinder(v3((rt_real)i, -1, -6), v3(0, 1, 0), 0.3, 1, 0)), RT_OK);
    }
    for (i = 0; i < 10; i++)
        CHECK_STATUS(rt_scene_add_plane(s, plane(v3(0, -2 - (rt_real)i, 0), v3(0, 1, 0), 0)), RT_OK);
    CHECK_STATUS(rt_scene_commit(s), RT_OK);
    rt_render_job_default(&job);
    job.options.width = 8;
    job.options.height = 6;
    CHECK_STATUS(rt_render(s, &job, &img, NULL), RT_OK);
    CHECK(c.live > 0 && c.allocations > 0);
    rt_image_free(&img);
    CHECK_STATUS(rt_scene_commit(s), RT_OK); /* recommitting may rebuild */
    rt_scene_destroy(s);
    CHECK(c.live == 0);
    CHECK(c.bad_sizes == 0);
    CHECK(c.untracked == 0);
}

static void test_failed_allocation_leaves_the_scene_unchanged(void)
{
    counter c;
    rt_allocator a = counting_allocator(&c);
    rt_scene *s = NULL;
    rt_material m = rt_material_rough(v3(0.5, 0.5, 0.5), v3(0, 0, 0), 1);
    shape_counts before;
    const rt_sphere *sp;
    size_t n;
    rt_status st = RT_OK;
    int i;
    c.fail = true;
    CHECK_STATUS(rt_scene_create(&s, &a), RT_ERR_NO_MEMORY);
    CHECK(s == NULL);
    c.fail = false;
    CHECK_STATUS(rt_scene_create(&s, &a), RT_OK);
    CHECK(s);
    if (!s)
        return;
    CHECK_STATUS(rt_scene_add_material(s, &m, NULL), RT_OK);
    /* one sphere with memory, then more until the array must grow while
     * memory is refused */
    CHECK_STATUS(rt_scene_add_sphere(s, sphere(v3(0, 0, 0), 0.25, 0)), RT_OK);
    c.fail = true;
    for (i = 1; i < 100; i++) {
        before = counts_of(s);
        st = rt_scene_add_sphere(s, sphere(v3((rt_real)i, 0, 0), 0.25, 0));
        if (st != RT_OK)
            break;
    }
    CHECK_STATUS(st, RT_ERR_NO_MEMORY);
    CHECK(same_counts(counts_of(s), before));
    sp = rt_scene_spheres(s, &n);
    CHECK(n == (size_t)i && sp[i - 1].center.x == (rt_real)(i - 1));
    /* a commit that runs out of memory leaves the scene uncommitted */
    st = rt_scene_commit(s);
    CHECK(st == RT_OK || st == RT_ERR_NO_MEMORY);
    CHECK(rt_scene_is_committed(s) == (st == RT_OK));
    c.fail = false;
    CHECK_STATUS(rt_scene_add_sphere(s, sphere(v3(-1, 0, 0), 0.25, 0)), RT_OK);
    CHECK_STATUS(rt_scene_commit(s), RT_OK);
    rt_scene_destroy(s);
    CHECK(c.live == 0 && c.bad_sizes == 0);
}

int main(void)
{
    RUN(test_new_scene_has_the_documented_defaults);
    RUN(test_background_follows_ambient_until_set);
    RUN(test_materials_get_consecutive_ids);
    RUN(test_add_rejects_bad_shapes_and_leaves_the_scene_unchanged);
    RUN(test_add_normalises_normals_axes_and_light_directions);
    RUN(test_uncommitted_scene_hits_nothing_and_does_not_render);
    RUN(test_scene_intersect_returns_the_nearest_hit_over_all_kinds);
    RUN(test_scene_occluded_counts_only_blockers_inside_the_interval);
    RUN(test_counting_allocator_sees_every_allocation_freed_after_destroy);
    RUN(test_failed_allocation_leaves_the_scene_unchanged);
    return check_summary("test_scene");
}
