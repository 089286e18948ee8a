/* Stopping long calls and bounding their inputs: the cancel callback of
 * rt_render, rt_trace, rt_scene_commit_with and rt_scene_load_with, how
 * often it is asked, the depth, option and argument checks of rt_trace, and
 * the size limit of scene files. Temporary files go to $BUILD or ".". */
#include <stdlib.h>
#include <string.h>
#include "check.h"
#include "raytrace.h"
#include "shorthand.h"
#define TEMP_FILE_PREFIX "test_cancel"
#include "temp_files.h"

/* A cancel callback that counts its calls and asks to stop at call
 * `stop_at` (0: never). */
typedef struct counter {
    long calls, stop_at;
} counter;

static int count_calls(void *ud)
{
    counter *c = ud;
    c->calls++;
    return c->stop_at > 0 && c->calls >= c->stop_at;
}

/* n concentric glass spheres of radii 1 .. n around the origin: with
 * cutoff 0 every hit splits in two, so one pixel at depth 64 has 2^64
 * branches. */
static rt_scene *nested_glass(int n)
{
    rt_scene *s = NULL;
    rt_material glass = rt_material_refractive((rt_real)1.5);
    uint32_t id;
    int i;
    CHECK_STATUS(rt_scene_create(&s, NULL), RT_OK);
    CHECK_STATUS(rt_scene_add_material(s, &glass, &id), RT_OK);
    for (i = 1; i <= n; i++)
        CHECK_STATUS(rt_scene_add_sphere(s, sphere(v3(0, 0, 0), (rt_real)i, id)), RT_OK);
    CHECK_STATUS(rt_scene_commit(s), RT_OK);
    return s;
}

/* One pixel seen from (0, 0, 100), every branch to the depth limit, with
 * cancel counting into *c. */
static rt_render_job deep_job(counter *c)
{
    rt_render_job job;
    rt_render_job_default(&job);
    CHECK_STATUS(rt_camera_set(&job.camera, v3(0, 0, 100), v3(0, 0, 0), v3(0, 1, 0), 1), RT_OK);
    job.options.width = job.options.height = 1;
    job.options.cutoff = 0;
    job.options.max_depth = RT_MAX_DEPTH_LIMIT;
    job.options.cancel = count_calls;
    job.options.cancel_ud = c;
    return job;
}

static void test_cancel_stops_a_pixel_of_2_to_the_64_branches(void)
{
    rt_scene *s = nested_glass(40);
    counter c = { 0, 4 };
    rt_render_job job = deep_job(&c);
    rt_image img;
    rt_render_stats st;
    CHECK_STATUS(rt_render(s, &job, &img, &st), RT_ERR_CANCELLED);
    CHECK(img.pixels == NULL);
    /* asked until it said stop, never again; the rays traced are those of
     * the four polls and the unwinding is free */
    CHECK(c.calls == 4);
    CHECK(st.primary_rays + st.reflected_rays + st.refracted_rays + st.shadow_rays <
          5 * (uint64_t)RT_CANCEL_POLL_RAYS);
    rt_scene_destroy(s);
}

/* The seed scene, and its file's job at w x h with cancel counting into *c. */
static rt_scene *seed(int w, int h, counter *c, rt_render_job *job)
{
    rt_scene *s = NULL;
    rt_error err;
    CHECK_STATUS(rt_scene_load("examples/scenes/seed.scene", &s, job, &err), RT_OK);
    if (!s)
        return NULL;
    job->options.width = w;
    job->options.height = h;
    job->options.cancel = count_calls;
    job->options.cancel_ud = c;
    return s;
}

static void test_cancel_is_asked_once_every_RT_CANCEL_POLL_RAYS_rays(void)
{
    counter c = { 0, 0 };
    rt_render_job job;
    rt_scene *s = seed(96, 72, &c, &job);
    rt_image img;
    rt_render_stats st;
    uint64_t rays;
    if (!s)
        return;
    job.options.spp = 4;
    CHECK_STATUS(rt_render(s, &job, &img, &st), RT_OK);
    rays = st.primary_rays + st.reflected_rays + st.refracted_rays + st.shadow_rays;
    CHECK(rays > 10 * (uint64_t)RT_CANCEL_POLL_RAYS);
    CHECK((uint64_t)c.calls == rays / RT_CANCEL_POLL_RAYS);
    rt_image_free(&img);
    rt_scene_destroy(s);
}

static void test_a_render_with_a_cancel_that_never_stops_is_bit_identical(void)
{
    counter c = { 0, 0 };
    rt_render_job job;
    rt_scene *s = seed(64, 48, &c, &job);
    rt_image a, b;
    if (!s)
        return;
    CHECK_STATUS(rt_render(s, &job, &b, NULL), RT_OK);
    job.options.cancel = NULL;
    CHECK_STATUS(rt_render(s, &job, &a, NULL), RT_OK);
    job.options.cancel = count_calls;
    CHECK_IMAGE_SAME(&a, &b);
    job.options.aa = RT_AA_ADAPTIVE;
    c.stop_at = 3;
    c.calls = 0;
    rt_image_free(&b);
    CHECK_STATUS(rt_render(s, &job, &b, NULL), RT_ERR_CANCELLED);
    CHECK(b.pixels == NULL && c.calls == 3);
    rt_image_free(&a);
    rt_scene_destroy(s);
}

static void test_trace_cancels_and_returns_black(void)
{
    rt_scene *s = nested_glass(40);
    counter c = { 0, 2 };
    rt_render_job job = deep_job(&c);
    rt_vec3 out = v3(1, 1, 1);
    CHECK_STATUS(rt_trace(s, &job.options, rt_ray_make(v3(0, 0, 100), v3(0, 0, -1)), 0, NULL, &out),
                 RT_ERR_CANCELLED);
    CHECK(out.x == 0 && out.y == 0 && out.z == 0 && c.calls == 2);
    rt_scene_destroy(s);
}

/* Two facing mirrors: a ray between them reflects until the depth limit. */
static rt_scene *two_mirrors(void)
{
    rt_scene *s = NULL;
    rt_material m = rt_material_reflective(v3(0.2, 0.2, 0.2), v3(3, 3, 3));
    uint32_t id;
    CHECK_STATUS(rt_scene_create(&s, NULL), RT_OK);
    CHECK_STATUS(rt_scene_add_material(s, &m, &id), RT_OK);
    CHECK_STATUS(rt_scene_add_plane(s, plane(v3(0, 0, -1), v3(0, 0, 1), id)), RT_OK);
    CHECK_STATUS(rt_scene_add_plane(s, plane(v3(0, 0, 1), v3(0, 0, -1), id)), RT_OK);
    CHECK_STATUS(rt_scene_set_ambient(s, v3(0.5, 0.5, 0.5)), RT_OK);
    CHECK_STATUS(rt_scene_commit(s), RT_OK);
    return s;
}

static bool is_black(rt_vec3 c)
{
    return c.x == 0 && c.y == 0 && c.z == 0;
}

static void test_trace_checks_depth_options_and_arguments(void)
{
    rt_scene *s = two_mirrors();
    rt_ray r = rt_ray_make(v3(0, 0, 0), v3(0, 0.01, 1));
    rt_render_options o;
    rt_render_stats st;
    rt_vec3 c = v3(1, 1, 1);
    rt_render_options_default(&o);
    /* the depth is checked: no recursion ten million levels deep */
    CHECK_STATUS(rt_trace(s, &o, r, -10000000, NULL, &c), RT_ERR_INVALID_ARGUMENT);
    CHECK(is_black(c));
    CHECK_STATUS(rt_trace(s, &o, r, -1, NULL, &c), RT_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(rt_trace(s, &o, r, RT_MAX_DEPTH_LIMIT + 1, NULL, &c), RT_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(rt_trace(NULL, &o, r, 0, NULL, &c), RT_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(rt_trace(s, &o, r, 0, NULL, NULL), RT_ERR_INVALID_ARGUMENT);
    /* the options are required: there are none to fall back on */
    c = v3(1, 1, 1);
    CHECK_STATUS(rt_trace(s, NULL, r, 0, NULL, &c), RT_ERR_INVALID_ARGUMENT);
    CHECK(is_black(c));
    /* and checked: a max_depth of 1e8 is refused, not followed */
    o.max_depth = 100000000;
    CHECK_STATUS(rt_trace(s, &o, r, 0, NULL, &c), RT_ERR_INVALID_ARGUMENT);
    o.max_depth = RT_MAX_DEPTH_LIMIT;
    o.spp = 0;
    CHECK_STATUS(rt_trace(s, &o, r, 0, NULL, &c), RT_ERR_INVALID_ARGUMENT);
    /* at the limit the ray reflects RT_MAX_DEPTH_LIMIT times between the
     * mirrors, the stack depth bounded by the limit, and then counts as La */
    o.spp = 1;
    o.cutoff = 0;
    memset(&st, 0, sizeof st);
    CHECK_STATUS(rt_trace(s, &o, r, 0, &st, &c), RT_OK);
    CHECK(st.deepest == RT_MAX_DEPTH_LIMIT && st.reflected_rays == RT_MAX_DEPTH_LIMIT);
    CHECK(rt_vec3_is_finite(c) && c.x >= 0);
    /* an uncommitted scene is refused */
    CHECK_STATUS(rt_scene_add_plane(s, plane(v3(0, -5, 0), v3(0, 1, 0), 0)), RT_OK);
    CHECK_STATUS(rt_trace(s, &o, r, 0, NULL, &c), RT_ERR_NOT_COMMITTED);
    rt_scene_destroy(s);
}

/* n spheres on a grid, uncommitted. */
static rt_scene *grid(int n)
{
    rt_scene *s = NULL;
    rt_material m = rt_material_rough(v3(0.5, 0.5, 0.5), v3(0, 0, 0), 1);
    uint32_t id;
    int i;
    CHECK_STATUS(rt_scene_create(&s, NULL), RT_OK);
    CHECK_STATUS(rt_scene_add_material(s, &m, &id), RT_OK);
    for (i = 0; i < n; i++)
        CHECK_STATUS(rt_scene_add_sphere(s, sphere(v3(i % 50, (i / 50) % 50, i / 2500), (rt_real)0.4, id)), RT_OK);
    return s;
}

static void test_commit_with_cancel_stops_and_leaves_the_scene_intact(void)
{
    rt_scene *s = grid(20000);
    counter c = { 0, 10 };
    rt_image a, b;
    rt_render_job job;
    rt_render_job_default(&job);
    job.options.width = 32;
    job.options.height = 24;
    CHECK_STATUS(rt_scene_commit_with(s, count_calls, &c), RT_ERR_CANCELLED);
    CHECK(c.calls == 10 && !rt_scene_is_committed(s));
    CHECK_STATUS(rt_render(s, &job, &a, NULL), RT_ERR_NOT_COMMITTED);
    /* asked once a node: thousands of times for 20000 spheres */
    c.calls = 0;
    c.stop_at = 0;
    CHECK_STATUS(rt_scene_commit_with(s, count_calls, &c), RT_OK);
    CHECK(rt_scene_is_committed(s));
    CHECK(c.calls > 20000 / 8);
    CHECK_STATUS(rt_render(s, &job, &a, NULL), RT_OK);
    CHECK_STATUS(rt_scene_commit(s), RT_OK);
    CHECK_STATUS(rt_render(s, &job, &b, NULL), RT_OK);
    CHECK_IMAGE_SAME(&a, &b);
    rt_image_free(&a);
    rt_image_free(&b);
    rt_scene_destroy(s);
}

static void test_a_scene_file_beyond_the_size_limit_is_refused_as_soon_as_it_is_passed(void)
{
    static const char text[] = "camera eye 0 0 5 lookat 0 0 0 up 0 1 0 fov 40\n"
                               "material m rough kd 1 1 1 ks 0 0 0 shininess 1\n"
                               "sphere center 0 0 0 radius 1 material m\n";
    const char *path = temp_path("limit.scene");
    rt_load_options lo;
    rt_scene *s = NULL;
    rt_error e;
    FILE *f = fopen(path, "wb");
    size_t n = sizeof text - 1;
    CHECK(f != NULL);
    if (!f)
        return;
    fputs(text, f);
    fclose(f);
    memset(&lo, 0, sizeof lo);
    lo.max_bytes = n; /* exactly the file: accepted */
    CHECK_STATUS(rt_scene_load_with(path, &lo, &s, NULL, &e), RT_OK);
    CHECK(s != NULL);
    rt_scene_destroy(s);
    lo.max_bytes = n - 1; /* one byte short: refused, with a message */
    CHECK_STATUS(rt_scene_load_with(path, &lo, &s, NULL, &e), RT_ERR_INPUT_TOO_LARGE);
    CHECK(s == NULL);
    CHECK(strstr(e.message, "limit") != NULL && strcmp(e.file, path) == 0);
    remove(path);
    /* an endless input stops at the limit, not when memory runs out */
    f = fopen("/dev/zero", "rb");
    if (f) {
        fclose(f);
        lo.max_bytes = 1 << 20;
        CHECK_STATUS(rt_scene_load_with("/dev/zero", &lo, &s, NULL, &e), RT_ERR_INPUT_TOO_LARGE);
        CHECK(s == NULL);
    }
}

static void test_loading_asks_cancel_while_reading_parsing_and_committing(void)
{
    const char *path = temp_path("many.scene");
    rt_load_options lo;
    rt_scene *s = NULL;
    rt_error e;
    counter c = { 0, 0 };
    long stop, total;
    int i;
    FILE *f = fopen(path, "wb");
    CHECK(f != NULL);
    if (!f)
        return;
    fputs("camera eye 0 0 -5 lookat 0 0 0 up 0 1 0 fov 60\nmaterial m rough kd 1 1 1 ks 0 0 0 shininess 1\n", f);
    for (i = 0; i < 30000; i++)
        fprintf(f, "sphere center %d %d %d radius 0.4 material m\n", i % 30, (i / 30) % 30, i / 900);
    fclose(f);
    memset(&lo, 0, sizeof lo);
    lo.cancel = count_calls;
    lo.cancel_ud = &c;
    CHECK_STATUS(rt_scene_load_with(path, &lo, &s, NULL, &e), RT_OK);
    CHECK(s != NULL);
    rt_scene_destroy(s);
    total = c.calls;
    CHECK(total > 30000 / 4096 + 30000 / 8); /* parsing, then the hierarchy */
    /* stopping at any of the first calls, and at the last, is clean */
    for (stop = 1; stop <= total; stop += stop < 20 ? 1 : total / 7) {
        c.calls = 0;
        c.stop_at = stop;
        s = (rt_scene *)&s;
        CHECK_STATUS(rt_scene_load_with(path, &lo, &s, NULL, &e), RT_ERR_CANCELLED);
        CHECK(s == NULL && c.calls == stop);
    }
    remove(path);
}

int main(void)
{
    RUN(test_cancel_stops_a_pixel_of_2_to_the_64_branches);
    RUN(test_cancel_is_asked_once_every_RT_CANCEL_POLL_RAYS_rays);
    RUN(test_a_render_with_a_cancel_that_never_stops_is_bit_identical);
    RUN(test_trace_cancels_and_returns_black);
    RUN(test_trace_checks_depth_options_and_arguments);
    RUN(test_commit_with_cancel_stops_and_leaves_the_scene_intact);
    RUN(test_a_scene_file_beyond_the_size_limit_is_refused_as_soon_as_it_is_passed);
    RUN(test_loading_asks_cancel_while_reading_parsing_and_committing);
    return check_summary("test_cancel");
}
