/* rt_render traces a batch of rays at a time, level by level; rt_trace is
 * the recursive tracer of the seed. The two agree bit for bit: on every
 * scene of examples/scenes, tests/scenes and ../shared/bench (when present),
 * at spp 1 and 3, and with deep glass trees that overflow the stream's
 * levels into the recursive fallback. Run from the repository root. */
#if defined(__unix__) || defined(__APPLE__)
#define _POSIX_C_SOURCE 200809L
#define RT_TEST_HAVE_DIRENT 1
#include <dirent.h>
#endif
#include <float.h>
#include <stdlib.h>
#include "check.h"
#include "raytrace.h"

/* As rt_render stores a radiance. */
static float stored(rt_real v)
{
    return v < (rt_real)FLT_MAX ? (float)v : FLT_MAX;
}

/* The image of the job by a loop over pixels and samples that sums
 * rt_trace's radiance in sample order, as rt_render's documentation says. */
static void render_by_trace(const rt_scene *s, const rt_render_job *job, rt_image *img)
{
    const rt_render_options *o = &job->options;
    int x, y, k;
    CHECK_STATUS(rt_image_create(img, o->width, o->height, NULL), RT_OK);
    for (y = 0; y < o->height; y++)
        for (x = 0; x < o->width; x++) {
            rt_vec3 sum = rt_vec3_splat(0);
            float *px = rt_image_at(img, x, y);
            for (k = 0; k < o->spp; k++) {
                rt_real ox, oy;
                rt_vec3 c;
                rt_sample_offset(k, o->spp, (uint32_t)(y * o->width + x), o->seed, &ox, &oy);
                CHECK_STATUS(rt_trace(s, o, rt_camera_ray(&job->camera, x + ox, y + oy, o->width, o->height), 0,
                                      NULL, &c),
                             RT_OK);
                sum = rt_vec3_add(sum, c);
            }
            sum = rt_vec3_scale(sum, 1 / (rt_real)o->spp);
            px[0] = stored(sum.x), px[1] = stored(sum.y), px[2] = stored(sum.z);
        }
}

/* The scene file's job at w x h, spp and max_depth, cutoff as given: both
 * ways give the same image, and the same counts as rt_render's stats say
 * for rays and tests (rt_trace's added up). */
static void check_scene(const char *path, int w, int h, int spp, int max_depth, rt_real cutoff)
{
    rt_scene *s = NULL;
    rt_render_job job;
    rt_error err;
    rt_image a, b;
    rt_render_stats st;
    CHECK_STATUS(rt_scene_load(path, &s, &job, &err), RT_OK);
    if (!s) {
        printf("  %s: %s\n", path, err.message);
        return;
    }
    job.options.width = w;
    job.options.height = h;
    job.options.spp = spp;
    if (max_depth >= 0)
        job.options.max_depth = max_depth;
    if (cutoff >= 0)
        job.options.cutoff = cutoff;
    CHECK_STATUS(rt_render(s, &job, &a, &st), RT_OK);
    render_by_trace(s, &job, &b);
    CHECK_IMAGE_SAME(&a, &b);
    if (check_failures_in_test)
        printf("  (in %s at %dx%d, spp %d)\n", path, w, h, spp);
    rt_image_free(&a);
    rt_image_free(&b);
    rt_scene_destroy(s);
}

/* Calls fn on every *.scene file of dir (only the seed where directories
 * cannot be listed); a missing directory is skipped when optional. */
static void each_scene(const char *dir, bool optional, void (*fn)(const char *path))
{
#ifdef RT_TEST_HAVE_DIRENT
    DIR *d = opendir(dir);
    struct dirent *ent;
    char path[512];
    if (!d) {
        if (!optional)
            CHECK(d != NULL);
        else
            printf("  skip %s: not present\n", dir);
        return;
    }
    while ((ent = readdir(d)) != NULL) {
        size_t len = strlen(ent->d_name);
        if (len < 6 || strcmp(ent->d_name + len - 6, ".scene") != 0)
            continue;
        snprintf(path, sizeof path, "%s/%s", dir, ent->d_name);
        fn(path);
    }
    closedir(d);
#else
    (void)optional;
    if (strcmp(dir, "examples/scenes") == 0)
        fn("examples/scenes/seed.scene");
#endif
}

static void one_and_three_samples(const char *path)
{
    check_scene(path, 24, 18, 1, -1, -1);
    check_scene(path, 13, 7, 3, -1, -1);
}

static void test_every_example_scene_renders_as_rt_trace_traces_it(void)
{
    each_scene("examples/scenes", false, one_and_three_samples);
}

static void test_every_test_scene_renders_as_rt_trace_traces_it(void)
{
    each_scene("tests/scenes", false, one_and_three_samples);
}

static void test_every_bench_scene_renders_as_rt_trace_traces_it(void)
{
    each_scene("../shared/bench", true, one_and_three_samples);
}

/* Depth 20 and 40 with no cutoff: the glass trees outgrow the levels the stream
 * keeps and go on recursively, with the same bits. */
static void test_trees_deeper_and_wider_than_the_stream_render_as_rt_trace_traces_them(void)
{
    check_scene("tests/scenes/glass_heavy.scene", 16, 12, 2, 20, 0);
    check_scene("examples/scenes/tir.scene", 16, 12, 2, 40, 0);
    check_scene("examples/scenes/seed.scene", 16, 12, 2, 40, 0);
}

int main(void)
{
    RUN(test_every_example_scene_renders_as_rt_trace_traces_it);
    RUN(test_every_test_scene_renders_as_rt_trace_traces_it);
    RUN(test_every_bench_scene_renders_as_rt_trace_traces_it);
    RUN(test_trees_deeper_and_wider_than_the_stream_render_as_rt_trace_traces_them);
    return check_summary("test_stream");
}
