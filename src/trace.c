/* The recursive trace and the render loop (the shading model is documented in
 * trace.h and README.md). */
#include <string.h>
#include "alloc_internal.h"
#include "scene_internal.h"

/* The cancel callback and how many rays remain until it is asked again. */
typedef struct rt_poll {
    rt_cancel_fn fn;
    void *ud;
    unsigned countdown;
    bool cancelled;
} rt_poll;

typedef struct rt_tracer {
    const rt_scene *scene;
    const rt_render_options *opts;
    rt_render_stats *stats;
    rt_poll *poll; /* NULL without a cancel callback */
} rt_tracer;

static void rt_poll_init(rt_poll *p, const rt_render_options *o)
{
    p->fn = o->cancel;
    p->ud = o->cancel_ud;
    p->countdown = RT_CANCEL_POLL_RAYS;
    p->cancelled = false;
}

/* Counts one ray; true once the callback has asked to stop. Every ray after
 * that returns at once, so even a tree of 2^64 branches unwinds quickly. */
static bool rt_poll_stop(rt_poll *p)
{
    if (!p)
        return false;
    if (!p->cancelled && --p->countdown == 0) {
        p->countdown = RT_CANCEL_POLL_RAYS;
        p->cancelled = p->fn(p->ud) != 0;
    }
    return p->cancelled;
}

void rt_render_options_default(rt_render_options *o)
{
    memset(o, 0, sizeof *o);
    o->width = 640;
    o->height = 480;
    o->spp = 1;
    o->max_depth = 5;
    o->fresnel = RT_FRESNEL_SCHLICK;
    o->encoding = RT_ENCODING_SRGB;
    o->seed = 0;
    o->cutoff = RT_DEFAULT_CUTOFF;
    o->aa = RT_AA_STRATIFIED;
    o->aa_threshold = (rt_real)0.1;
    o->aa_depth = 2;
    o->camera = NULL;
    o->progress = NULL;
    o->progress_ud = NULL;
    o->cancel = NULL;
    o->cancel_ud = NULL;
}

rt_status rt_render_options_check(const rt_render_options *o)
{
    if (o->width < 1 || o->height < 1 || o->spp < 1 || o->spp > RT_MAX_SPP || o->max_depth < 0 ||
        o->max_depth > RT_MAX_DEPTH_LIMIT ||
        (o->fresnel != RT_FRESNEL_SCHLICK && o->fresnel != RT_FRESNEL_EXACT) ||
        (o->encoding != RT_ENCODING_SRGB && o->encoding != RT_ENCODING_LINEAR) ||
        !rt_real_is_finite(o->cutoff) || o->cutoff < 0 || o->cutoff > 1 ||
        (o->aa != RT_AA_STRATIFIED && o->aa != RT_AA_ADAPTIVE) || !rt_real_is_finite(o->aa_threshold) ||
        o->aa_threshold < 0 || o->aa_depth < 0 || o->aa_depth > RT_MAX_AA_DEPTH)
        return RT_ERR_INVALID_ARGUMENT;
    if (o->width > RT_IMAGE_MAX_SIDE || o->height > RT_IMAGE_MAX_SIDE ||
        o->width > RT_IMAGE_MAX_PIXELS / o->height)
        return RT_ERR_TOO_LARGE;
    return RT_OK;
}

static rt_vec3 rt_trace_ray(const rt_tracer *tr, rt_ray r, int depth, rt_real weight);

static bool rt_vec3_is_zero(rt_vec3 v)
{
    return v.x == 0 && v.y == 0 && v.z == 0;
}

/* Radiance is a sum of non-negative terms, so overflow only ever gives +inf:
 * clamping it keeps every result finite and brighter never darker (a NaN
 * would need inf * 0, which clamping the factors first rules out). The
 * clamp changes nothing below RT_REAL_MAX. */
static rt_vec3 rt_saturate(rt_vec3 v)
{
    return rt_vec3_min(v, rt_vec3_splat(RT_REAL_MAX));
}

/* ka La + the lights that see the point: the seed's rough material. Work
 * that cannot change the result is skipped and counted: shadow rays towards
 * lights behind the surface or delivering nothing, every light for a
 * material with kd = ks = 0, and the specular power when ks = 0. */
static rt_vec3 rt_shade_rough(const rt_tracer *tr, const rt_material *m, const rt_hit *hit,
                              rt_vec3 n, rt_vec3 d)
{
    const rt_scene *s = tr->scene;
    rt_render_stats *stats = tr->stats;
    rt_vec3 c = rt_vec3_mul(m->ka, s->ambient);
    bool specular = !rt_vec3_is_zero(m->ks);
    size_t i;
    if (!specular && rt_vec3_is_zero(m->kd)) {
        if (stats)
            stats->shadow_skipped_material += s->n_lights;
        return rt_saturate(c);
    }
    for (i = 0; i < s->n_lights; i++) {
        rt_vec3 l, le, h, spec;
        rt_real dist, ndl, nh;
        rt_ray shadow;
        if (!rt_light_sample(&s->lights[i], hit->point, &l, &dist, &le) || rt_vec3_is_zero(le)) {
            if (stats)
                stats->shadow_skipped_dark++;
            continue;
        }
        ndl = rt_vec3_dot(n, l);
        if (!(ndl > 0)) {
            if (stats)
                stats->shadow_skipped_facing++;
            continue;
        }
        if (stats)
            stats->shadow_rays++;
        if (rt_poll_stop(tr->poll))
            return c;
        shadow = rt_ray_spawn(hit, l);
        if (rti_scene_occluded(s, &shadow, 0, dist, stats))
            continue;
        spec = rt_vec3_splat(0);
        if (specular) {
            h = rt_vec3_normalize(rt_vec3_sub(l, d));
            nh = rt_vec3_dot(n, h);
            if (nh > 0)
                spec = rt_vec3_scale(m->ks, rt_rpow(nh, m->shininess));
        }
        c = rt_vec3_add(c, rt_vec3_mul(le, rt_saturate(rt_vec3_add(rt_vec3_scale(m->kd, ndl), spec))));
    }
    return rt_saturate(c);
}

static rt_real rt_vec3_max_component(rt_vec3 v)
{
    rt_real m = v.x > v.y ? v.x : v.y;
    return m > v.z ? m : v.z;
}

/* The radiance arriving at the hit from direction dir, a reflected or
 * refracted ray of the given weight at recursion level depth. Beyond the
 * depth limit, or below the weight cutoff, no ray is spawned or traced and
 * the branch is La (the second case counted as cut off). */
static rt_vec3 rt_trace_branch(const rt_tracer *tr, const rt_hit *hit, rt_vec3 dir, int depth,
                               rt_real weight, bool refracted)
{
    rt_render_stats *stats = tr->stats;
    if (depth > tr->opts->max_depth)
        return tr->scene->ambient;
    if (weight < tr->opts->cutoff) {
        if (stats)
            stats->cutoff_branches++;
        return tr->scene->ambient;
    }
    if (stats) {
        if (refracted)
            stats->refracted_rays++;
        else
            stats->reflected_rays++;
    }
    return rt_trace_ray(tr, rt_ray_spawn(hit, dir), depth, weight);
}

static rt_vec3 rt_shade_reflective(const rt_tracer *tr, const rt_material *m, const rt_hit *hit,
                                   rt_vec3 n, rt_vec3 d, int depth, rt_real weight)
{
    rt_real cos_i = -rt_vec3_dot(d, n);
    rt_vec3 f = tr->opts->fresnel == RT_FRESNEL_EXACT ? rt_fresnel_conductor_rgb(cos_i, m->n, m->kappa)
                                                      : rt_fresnel_schlick_rgb(m->f0, cos_i);
    return rt_saturate(rt_vec3_mul(f, rt_trace_branch(tr, hit, rt_vec3_reflect(d, n), depth + 1,
                                                      weight * rt_vec3_max_component(f), false)));
}

static rt_vec3 rt_shade_refractive(const rt_tracer *tr, const rt_material *m, const rt_hit *hit,
                                   rt_vec3 n, rt_vec3 d, int depth, rt_real weight)
{
    rt_real ior = m->n.x;
    rt_real eta = hit->outside ? 1 / ior : ior;
    rt_real cos_i = -rt_vec3_dot(d, n);
    rt_vec3 t, c;
    rt_real f;
    bool refracts = rt_vec3_refract(d, n, eta, &t);
    if (!refracts)
        f = 1;
    else if (tr->opts->fresnel == RT_FRESNEL_EXACT)
        f = rt_fresnel_dielectric(cos_i, eta);
    else /* Schlick's cosine is the one on the less dense (outer) side */
        f = rt_fresnel_schlick(m->f0.x, hit->outside ? cos_i : -rt_vec3_dot(t, n));
    c = rt_vec3_scale(rt_trace_branch(tr, hit, rt_vec3_reflect(d, n), depth + 1, weight * f, false), f);
    if (refracts)
        c = rt_saturate(rt_vec3_add_scaled(c, rt_trace_branch(tr, hit, t, depth + 1, weight * (1 - f), true), 1 - f));
    return c;
}

/* r has a unit direction. */
static rt_vec3 rt_trace_ray(const rt_tracer *tr, rt_ray r, int depth, rt_real weight)
{
    const rt_scene *s = tr->scene;
    const rt_material *m;
    rt_hit hit;
    rt_vec3 n;
    if (depth > tr->opts->max_depth || rt_poll_stop(tr->poll))
        return s->ambient;
    if (tr->stats && depth > tr->stats->deepest)
        tr->stats->deepest = depth;
    if (!rti_scene_intersect(s, &r, 0, RT_INFINITY, &hit, tr->stats))
        return s->background;
    n = hit.outside ? hit.normal : rt_vec3_neg(hit.normal);
    m = &s->materials[hit.material];
    switch (m->kind) {
    case RT_MATERIAL_ROUGH:
        return rt_shade_rough(tr, m, &hit, n, r.direction);
    case RT_MATERIAL_REFLECTIVE:
        return rt_shade_reflective(tr, m, &hit, n, r.direction, depth, weight);
    case RT_MATERIAL_REFRACTIVE:
        return rt_shade_refractive(tr, m, &hit, n, r.direction, depth, weight);
    }
    return s->background;
}

rt_status rt_trace_with(const rt_scene *scene, const rt_render_options *opts, rt_ray r, int depth,
                        rt_render_stats *stats, rt_vec3 *out)
{
    rt_tracer tr;
    rt_poll poll;
    rt_real len = rt_vec3_length(r.direction);
    if (!out)
        return RT_ERR_INVALID_ARGUMENT;
    *out = rt_vec3_splat(0);
    if (!scene)
        return RT_ERR_INVALID_ARGUMENT;
    tr.scene = scene;
    tr.opts = opts ? opts : &scene->options;
    tr.stats = stats;
    tr.poll = NULL;
    if (rt_render_options_check(tr.opts) != RT_OK || depth < 0 || depth > RT_MAX_DEPTH_LIMIT)
        return RT_ERR_INVALID_ARGUMENT;
    if (!scene->committed)
        return RT_ERR_NOT_COMMITTED;
    if (tr.opts->cancel) {
        rt_poll_init(&poll, tr.opts);
        tr.poll = &poll;
    }
    if (!rt_vec3_is_finite(r.origin) || !rt_real_is_finite(len) || !(len > 0)) {
        *out = scene->background;
        return RT_OK;
    }
    r.direction = rt_vec3_scale(r.direction, 1 / len);
    if (stats && depth == 0)
        stats->primary_rays++;
    *out = rt_trace_ray(&tr, r, depth, 1);
    if (tr.poll && poll.cancelled) {
        *out = rt_vec3_splat(0);
        return RT_ERR_CANCELLED;
    }
    return RT_OK;
}

rt_vec3 rt_trace(const rt_scene *scene, rt_ray r, int depth)
{
    rt_vec3 c;
    (void)rt_trace_with(scene, NULL, r, depth, NULL, &c);
    return c;
}

/* A radiance as a stored float; values beyond float's range saturate. */
static float rt_to_float(rt_real v)
{
    return v < (rt_real)FLT_MAX ? (float)v : FLT_MAX;
}

/* What one render needs besides the tracer. */
typedef struct rt_renderer {
    rt_tracer tr;
    const rt_camera *cam;
    int width, height;
} rt_renderer;

/* True once the cancel callback has asked to stop. */
static bool rt_renderer_cancelled(const rt_renderer *rr)
{
    return rr->tr.poll && rr->tr.poll->cancelled;
}

/* Radiance of the primary ray through image position (px, py). */
static rt_vec3 rt_render_sample(const rt_renderer *rr, rt_real px, rt_real py)
{
    if (rr->tr.stats)
        rr->tr.stats->primary_rays++;
    return rt_trace_ray(&rr->tr, rt_camera_ray(rr->cam, px, py, rr->width, rr->height), 0, 1);
}

static void rt_pixel_store(float *px, rt_vec3 c)
{
    px[0] = rt_to_float(c.x);
    px[1] = rt_to_float(c.y);
    px[2] = rt_to_float(c.z);
}

/* Renders row y; false if cancelled on the way. */
static bool rt_render_row_stratified(const rt_renderer *rr, rt_image *out, int y)
{
    const rt_render_options *o = rr->tr.opts;
    int x, k;
    for (x = 0; x < rr->width; x++) {
        uint32_t pixel = (uint32_t)y * (uint32_t)rr->width + (uint32_t)x;
        rt_vec3 sum = rt_vec3_splat(0);
        for (k = 0; k < o->spp; k++) {
            rt_real ox, oy;
            rt_sample_offset(k, o->spp, pixel, o->seed, &ox, &oy);
            sum = rt_vec3_add(sum, rt_render_sample(rr, (rt_real)x + ox, (rt_real)y + oy));
        }
        if (rt_renderer_cancelled(rr))
            return false;
        rt_pixel_store(rt_image_at(out, x, y), rt_vec3_scale(sum, 1 / (rt_real)o->spp));
    }
    return true;
}

/* True if two corner colours differ by more than the threshold in a channel. */
static bool rt_corners_differ(rt_vec3 a, rt_vec3 b, rt_real threshold)
{
    return rt_rfabs(a.x - b.x) > threshold || rt_rfabs(a.y - b.y) > threshold ||
           rt_rfabs(a.z - b.z) > threshold;
}

/* The average over the square [x, x+size] x [y, y+size] with corner colours
 * c[0..3] (top-left, top-right, bottom-left, bottom-right): the mean of the
 * corners if they agree or `levels` is exhausted, else the mean of its four
 * quarters, which share the five new samples between them. */
static rt_vec3 rt_adaptive_square(const rt_renderer *rr, rt_real x, rt_real y, rt_real size,
                                  const rt_vec3 c[4], int levels)
{
    rt_real t = rr->tr.opts->aa_threshold, h = size / 2;
    rt_vec3 top, left, mid, right, bottom, q[4], sum;
    int i;
    bool differ = false;
    for (i = 1; i < 4; i++)
        differ = differ || rt_corners_differ(c[0], c[i], t);
    differ = differ || rt_corners_differ(c[1], c[2], t) || rt_corners_differ(c[1], c[3], t) ||
             rt_corners_differ(c[2], c[3], t);
    if (!differ || levels == 0)
        return rt_vec3_scale(rt_vec3_add(rt_vec3_add(c[0], c[1]), rt_vec3_add(c[2], c[3])), (rt_real)0.25);
    top = rt_render_sample(rr, x + h, y);
    left = rt_render_sample(rr, x, y + h);
    mid = rt_render_sample(rr, x + h, y + h);
    right = rt_render_sample(rr, x + size, y + h);
    bottom = rt_render_sample(rr, x + h, y + size);
    q[0] = c[0], q[1] = top, q[2] = left, q[3] = mid;
    sum = rt_adaptive_square(rr, x, y, h, q, levels - 1);
    q[0] = top, q[1] = c[1], q[2] = mid, q[3] = right;
    sum = rt_vec3_add(sum, rt_adaptive_square(rr, x + h, y, h, q, levels - 1));
    q[0] = left, q[1] = mid, q[2] = c[2], q[3] = bottom;
    sum = rt_vec3_add(sum, rt_adaptive_square(rr, x, y + h, h, q, levels - 1));
    q[0] = mid, q[1] = right, q[2] = bottom, q[3] = c[3];
    sum = rt_vec3_add(sum, rt_adaptive_square(rr, x + h, y + h, h, q, levels - 1));
    return rt_vec3_scale(sum, (rt_real)0.25);
}

/* Samples the corner row at height y (width + 1 corners). */
static void rt_corner_row(const rt_renderer *rr, rt_vec3 *row, int y)
{
    int x;
    for (x = 0; x <= rr->width; x++)
        row[x] = rt_render_sample(rr, (rt_real)x, (rt_real)y);
}

/* Adaptive sampling keeps two rows of pixel corners, so every corner is
 * traced once and shared by the (up to) four pixels that meet there. */
static rt_status rt_render_adaptive(const rt_renderer *rr, const rt_scene *scene, rt_image *out)
{
    const rt_render_options *o = rr->tr.opts;
    size_t row_bytes = (size_t)(rr->width + 1) * sizeof(rt_vec3);
    rt_vec3 *rows = rt_mem_alloc(&scene->alloc, 2 * row_bytes), *above, *below, *swap;
    int x, y;
    if (!rows)
        return RT_ERR_NO_MEMORY;
    above = rows;
    below = rows + rr->width + 1;
    rt_corner_row(rr, above, 0);
    for (y = 0; y < rr->height; y++) {
        rt_corner_row(rr, below, y + 1);
        for (x = 0; x < rr->width && !rt_renderer_cancelled(rr); x++) {
            rt_vec3 c[4];
            c[0] = above[x], c[1] = above[x + 1], c[2] = below[x], c[3] = below[x + 1];
            rt_pixel_store(rt_image_at(out, x, y),
                           rt_adaptive_square(rr, (rt_real)x, (rt_real)y, 1, c, o->aa_depth));
        }
        swap = above, above = below, below = swap;
        if (rt_renderer_cancelled(rr) || (o->progress && o->progress(o->progress_ud, y + 1, rr->height))) {
            rt_mem_free(&scene->alloc, rows, 2 * row_bytes);
            return RT_ERR_CANCELLED;
        }
    }
    rt_mem_free(&scene->alloc, rows, 2 * row_bytes);
    return RT_OK;
}

static rt_status rt_render_stratified(const rt_renderer *rr, rt_image *out)
{
    const rt_render_options *o = rr->tr.opts;
    int y;
    for (y = 0; y < rr->height; y++) {
        if (!rt_render_row_stratified(rr, out, y) ||
            (o->progress && o->progress(o->progress_ud, y + 1, rr->height)))
            return RT_ERR_CANCELLED;
    }
    return RT_OK;
}

rt_status rt_render(const rt_scene *scene, const rt_render_options *opts, rt_image *out,
                    rt_render_stats *stats)
{
    rt_renderer rr;
    rt_poll poll;
    rt_status st;
    memset(out, 0, sizeof *out);
    if (!opts)
        opts = &scene->options;
    if (stats)
        memset(stats, 0, sizeof *stats);
    if ((st = rt_render_options_check(opts)) != RT_OK)
        return st;
    if (!scene->committed)
        return RT_ERR_NOT_COMMITTED;
    if ((st = rt_image_create(out, opts->width, opts->height, &scene->alloc)) != RT_OK)
        return st;
    rr.tr.scene = scene;
    rr.tr.opts = opts;
    rr.tr.stats = stats;
    rr.tr.poll = NULL;
    if (opts->cancel) {
        rt_poll_init(&poll, opts);
        rr.tr.poll = &poll;
    }
    rr.cam = opts->camera ? opts->camera : &scene->camera;
    rr.width = opts->width;
    rr.height = opts->height;
    st = opts->aa == RT_AA_ADAPTIVE ? rt_render_adaptive(&rr, scene, out) : rt_render_stratified(&rr, out);
    if (st != RT_OK)
        rt_image_free(out);
    return st;
}
