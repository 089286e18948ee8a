/* The image loop: samples, pixels and rows of a render job. */
#include <string.h>
#include "alloc_internal.h"
#include "camera_internal.h"
#include "image_internal.h"
#include "raytrace/render.h"
#include "scene_internal.h"
#include "stream_internal.h"
#include "trace_internal.h"

/* A radiance as a stored float; values beyond float's range saturate. */
static float to_float(rt_real v)
{
    return v < (rt_real)FLT_MAX ? (float)v : FLT_MAX;
}

/* What one render needs besides the tracer: the camera, the full image's
 * size and the region of it rendered (out's pixel (i, j) is its pixel
 * (reg.x + i, reg.y + j)). */
typedef struct renderer {
    rti_tracer tr;
    const rt_camera *cam;
    int width, height;
    rt_region reg;
} renderer;

/* True once the cancel callback has asked to stop. */
static bool renderer_cancelled(const renderer *rr)
{
    return rr->tr.poll && rr->tr.poll->cancelled;
}

/* Radiance of the primary ray through image position (px, py). */
static rt_vec3 render_sample(const renderer *rr, rt_real px, rt_real py)
{
    if (rr->tr.stats)
        rr->tr.stats->primary_rays++;
    rt_ray r = rt_camera_ray(rr->cam, px, py, rr->width, rr->height);
    return rti_trace_ray(&rr->tr, &r, 0, 1);
}

static void pixel_store(float *px, rt_vec3 c)
{
    px[0] = to_float(c.x);
    px[1] = to_float(c.y);
    px[2] = to_float(c.z);
}

/* True if two corner colours differ by more than the threshold in a channel. */
static bool corners_differ(rt_vec3 a, rt_vec3 b, rt_real threshold)
{
    return rt_real_fabs(a.x - b.x) > threshold || rt_real_fabs(a.y - b.y) > threshold ||
           rt_real_fabs(a.z - b.z) > threshold;
}

/* The average over the square [x, x+size] x [y, y+size] with corner colours
 * c[0..3] (top-left, top-right, bottom-left, bottom-right): the mean of the
 * corners if they agree or `levels` is exhausted, else the mean of its four
 * quarters, which share the five new samples between them. */
static rt_vec3 adaptive_square(const renderer *rr, rt_real x, rt_real y, rt_real size,
                                  const rt_vec3 c[4], int levels)
{
    rt_real t = rr->tr.opts->aa_threshold, h = size / 2;
    rt_vec3 top, left, mid, right, bottom, q[4], sum;
    int i;
    bool differ = false;
    for (i = 1; i < 4; i++)
        differ = differ || corners_differ(c[0], c[i], t);
    differ = differ || corners_differ(c[1], c[2], t) || corners_differ(c[1], c[3], t) ||
             corners_differ(c[2], c[3], t);
    if (!differ || levels == 0)
        return rt_vec3_scale(rt_vec3_add(rt_vec3_add(c[0], c[1]), rt_vec3_add(c[2], c[3])), (rt_real)0.25);
    top = render_sample(rr, x + h, y);
    left = render_sample(rr, x, y + h);
    mid = render_sample(rr, x + h, y + h);
    right = render_sample(rr, x + size, y + h);
    bottom = render_sample(rr, x + h, y + size);
    q[0] = c[0], q[1] = top, q[2] = left, q[3] = mid;
    sum = adaptive_square(rr, x, y, h, q, levels - 1);
    q[0] = top, q[1] = c[1], q[2] = mid, q[3] = right;
    sum = rt_vec3_add(sum, adaptive_square(rr, x + h, y, h, q, levels - 1));
    q[0] = left, q[1] = mid, q[2] = c[2], q[3] = bottom;
    sum = rt_vec3_add(sum, adaptive_square(rr, x, y + h, h, q, levels - 1));
    q[0] = mid, q[1] = right, q[2] = bottom, q[3] = c[3];
    sum = rt_vec3_add(sum, adaptive_square(rr, x + h, y + h, h, q, levels - 1));
    return rt_vec3_scale(sum, (rt_real)0.25);
}

/* Samples the region's corner row at height y (width + 1 corners). */
static void corner_row(const renderer *rr, rt_vec3 *row, int y)
{
    int i;
    for (i = 0; i <= rr->reg.width; i++)
        row[i] = render_sample(rr, (rt_real)(rr->reg.x + i), (rt_real)y);
}

/* Adaptive sampling keeps two rows of pixel corners, so every corner is
 * traced once and shared by the (up to) four pixels that meet there. A
 * corner is sampled at its own position, whichever region holds it, and a
 * pixel's subdivision depends on its corners alone: a region's pixels are
 * those of the whole render. */
static rt_status render_adaptive(const renderer *rr, const rt_scene *scene, rt_image *out)
{
    const rt_render_options *o = rr->tr.opts;
    size_t row_bytes = (size_t)(rr->reg.width + 1) * sizeof(rt_vec3);
    rt_vec3 *rows = rti_mem_alloc(&scene->alloc, 2 * row_bytes), *above, *below, *swap;
    int i, j;
    if (!rows)
        return RT_ERR_NO_MEMORY;
    above = rows;
    below = rows + rr->reg.width + 1;
    corner_row(rr, above, rr->reg.y);
    for (j = 0; j < rr->reg.height; j++) {
        int y = rr->reg.y + j;
        corner_row(rr, below, y + 1);
        for (i = 0; i < rr->reg.width && !renderer_cancelled(rr); i++) {
            rt_vec3 c[4];
            c[0] = above[i], c[1] = above[i + 1], c[2] = below[i], c[3] = below[i + 1];
            pixel_store(rt_image_at(out, i, j),
                        adaptive_square(rr, (rt_real)(rr->reg.x + i), (rt_real)y, 1, c, o->aa_depth));
        }
        swap = above, above = below, below = swap;
        if (renderer_cancelled(rr) || (o->progress && o->progress(o->progress_ud, j + 1, rr->reg.height))) {
            rti_mem_free(&scene->alloc, rows, 2 * row_bytes);
            return RT_ERR_CANCELLED;
        }
    }
    rti_mem_free(&scene->alloc, rows, 2 * row_bytes);
    return RT_OK;
}

/* Primary rays a stream batch takes. */
#define BATCH 256

/* What the stratified loop holds besides the stream: a batch's image
 * positions, the pixel of each and their radiance, and the sums of a row's
 * pixels. */
typedef struct stratified {
    rti_stream stream;
    rt_real *px, *py;
    int *pixel;
    rt_vec3 *radiance, *sums;
} stratified;

/* Traces the samples of row j of the region, pixel by pixel and in sample
 * order, a batch at a time; false if cancelled. Each sample is placed and
 * jittered by its pixel's index in the full image, so a region's pixels
 * are those of the whole render. A row holds up to 2^32 samples
 * (RT_MAX_WIDTH times RT_MAX_SPP), so they are counted in 64 bits. */
static bool render_row_stream(const renderer *rr, stratified *sf, rt_image *out, int j)
{
    const rt_render_options *o = rr->tr.opts;
    uint64_t n = (uint64_t)rr->reg.width * (uint64_t)o->spp, s;
    int x, y = rr->reg.y + j, k = 0;
    size_t i, count;
    for (x = 0; x < rr->reg.width; x++)
        sf->sums[x] = rt_vec3_splat(0);
    x = rr->reg.x;
    for (s = 0; s < n; s += count) {
        rti_batch *b = rti_stream_primary(&sf->stream);
        count = n - s < BATCH ? (size_t)(n - s) : BATCH;
        for (i = 0; i < count; i++) {
            rt_real ox, oy;
            rt_sample_offset(k, o->spp, (uint32_t)y * (uint32_t)rr->width + (uint32_t)x, o->seed, &ox, &oy);
            sf->px[i] = (rt_real)x + ox;
            sf->py[i] = (rt_real)y + oy;
            sf->pixel[i] = x - rr->reg.x;
            if (++k == o->spp)
                k = 0, x++;
        }
        rti_camera_rays(rr->cam, rr->width, rr->height, count, sf->px, sf->py, b->ox, b->oy, b->oz, b->dx, b->dy,
                        b->dz);
        if (rr->tr.stats)
            rr->tr.stats->primary_rays += count;
        if (!rti_stream_trace(&sf->stream, &rr->tr, count, sf->radiance))
            return false;
        for (i = 0; i < count; i++)
            sf->sums[sf->pixel[i]] = rt_vec3_add(sf->sums[sf->pixel[i]], sf->radiance[i]);
    }
    for (x = 0; x < rr->reg.width; x++)
        pixel_store(rt_image_at(out, x, j), rt_vec3_scale(sf->sums[x], 1 / (rt_real)o->spp));
    return true;
}

static rt_status render_stratified(const renderer *rr, const rt_scene *scene, rt_image *out)
{
    const rt_render_options *o = rr->tr.opts;
    const rt_allocator *a = &scene->alloc;
    size_t bytes =
        BATCH * (2 * sizeof(rt_real) + sizeof(int) + sizeof(rt_vec3)) + (size_t)rr->reg.width * sizeof(rt_vec3);
    stratified sf;
    char *block;
    rt_status st;
    int y;
    if ((st = rti_stream_init(&sf.stream, scene, BATCH, o->max_depth)) != RT_OK)
        return st;
    if (!(block = rti_mem_alloc(a, bytes))) {
        rti_stream_free(&sf.stream);
        return RT_ERR_NO_MEMORY;
    }
    /* the vectors first, then the reals, then the ints: each aligned */
    sf.radiance = (rt_vec3 *)(void *)block;
    sf.sums = sf.radiance + BATCH;
    sf.px = (rt_real *)(void *)(sf.sums + rr->reg.width);
    sf.py = sf.px + BATCH;
    sf.pixel = (int *)(void *)(sf.py + BATCH);
    for (y = 0; y < rr->reg.height && st == RT_OK; y++)
        if (!render_row_stream(rr, &sf, out, y) ||
            (o->progress && o->progress(o->progress_ud, y + 1, rr->reg.height)))
            st = RT_ERR_CANCELLED;
    rti_mem_free(a, block, bytes);
    rti_stream_free(&sf.stream);
    return st;
}

void rt_render_job_default(rt_render_job *job)
{
    memset(job, 0, sizeof *job);
    (void)rt_camera_set(&job->camera, rt_vec3_make(0, 0, 1), rt_vec3_splat(0), rt_vec3_make(0, 1, 0), 45);
    rt_render_options_default(&job->options);
    job->encoding = RT_ENCODING_SRGB;
}

rt_status rt_render(const rt_scene *scene, const rt_render_job *job, rt_image *out, rt_render_stats *stats)
{
    const rt_render_options *opts;
    renderer rr;
    rti_poll poll;
    rt_status st;
    if (!out)
        return RT_ERR_INVALID_ARGUMENT;
    memset(out, 0, sizeof *out);
    if (stats)
        memset(stats, 0, sizeof *stats);
    if (!scene || !job)
        return RT_ERR_INVALID_ARGUMENT;
    opts = &job->options;
    if ((st = rt_render_options_check(opts)) != RT_OK)
        return st;
    if (!scene->committed)
        return RT_ERR_NOT_COMMITTED;
    rr.width = opts->width;
    rr.height = opts->height;
    rr.reg = opts->region;
    if (rr.reg.width == 0) {
        rr.reg.width = rr.width;
        rr.reg.height = rr.height;
    }
    /* every pixel is written below; on failure the image is freed */
    if ((st = rti_image_alloc(out, rr.reg.width, rr.reg.height, &scene->alloc)) != RT_OK)
        return st;
    if (opts->region.width != 0) {
        out->place.x = rr.reg.x, out->place.y = rr.reg.y;
        out->place.full_width = rr.width, out->place.full_height = rr.height;
    }
    rr.tr.scene = scene;
    rr.tr.opts = opts;
    rr.tr.stats = stats;
    rr.tr.poll = NULL;
    if (opts->cancel) {
        rti_poll_init(&poll, opts);
        rr.tr.poll = &poll;
    }
    rr.cam = &job->camera;
    st = opts->aa == RT_AA_ADAPTIVE ? render_adaptive(&rr, scene, out) : render_stratified(&rr, scene, out);
    if (st != RT_OK)
        rt_image_free(out);
    return st;
}
