/* The recursive trace (the shading model is documented in trace.h and
 * README.md). */
#include "scene_internal.h"
#include "trace_internal.h"

void rti_poll_init(rti_poll *p, const rt_render_options *o)
{
    p->fn = o->cancel;
    p->ud = o->cancel_ud;
    p->countdown = RT_CANCEL_POLL_RAYS;
    p->cancelled = false;
}

/* Counts one ray; true once the callback has asked to stop. Every ray after
 * that returns at once, so even a tree of 2^64 branches unwinds quickly. */
static bool poll_stop(rti_poll *p)
{
    if (!p)
        return false;
    if (!p->cancelled && --p->countdown == 0) {
        p->countdown = RT_CANCEL_POLL_RAYS;
        p->cancelled = p->fn(p->ud) != 0;
    }
    return p->cancelled;
}

static bool vec3_is_zero(rt_vec3 v)
{
    return v.x == 0 && v.y == 0 && v.z == 0;
}

/* Radiance is a sum of non-negative terms, so overflow only ever gives +inf:
 * clamping it keeps every result finite and brighter never darker (a NaN
 * would need inf * 0, which clamping the factors first rules out). The
 * clamp changes nothing below RT_REAL_MAX. */
static rt_vec3 saturate(rt_vec3 v)
{
    return rt_vec3_min(v, rt_vec3_splat(RT_REAL_MAX));
}

/* ka La + the lights that see the point: the seed's rough material. Work
 * that cannot change the result is skipped and counted: shadow rays towards
 * lights behind the surface or delivering nothing, every light for a
 * material with kd = ks = 0, and the specular power when ks = 0. */
static rt_vec3 shade_rough(const rti_tracer *tr, const rt_material *mat, const rt_hit *hit, rt_vec3 n, rt_vec3 d,
                           int depth, rt_real weight)
{
    const rt_rough *m = &mat->as.rough;
    const rt_scene *s = tr->scene;
    rt_render_stats *stats = tr->stats;
    rt_vec3 c = rt_vec3_mul(m->ka, s->ambient);
    bool specular = !vec3_is_zero(m->ks);
    size_t i;
    (void)depth, (void)weight;
    if (!specular && vec3_is_zero(m->kd)) {
        if (stats)
            stats->shadow_skipped_material += s->n_lights;
        return saturate(c);
    }
    for (i = 0; i < s->n_lights; i++) {
        rt_vec3 l, le, h, spec;
        rt_real dist, ndl, nh;
        rt_ray shadow;
        if (!rt_light_sample(&s->lights[i], hit->point, &l, &dist, &le) || vec3_is_zero(le)) {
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
        if (poll_stop(tr->poll))
            return c;
        shadow = rt_ray_spawn(hit, l);
        if (rti_scene_occluded(s, &shadow, 0, dist, stats))
            continue;
        spec = rt_vec3_splat(0);
        if (specular) {
            h = rt_vec3_normalize(rt_vec3_sub(l, d));
            nh = rt_vec3_dot(n, h);
            if (nh > 0)
                spec = rt_vec3_scale(m->ks, rt_real_pow(nh, m->shininess));
        }
        c = rt_vec3_add(c, rt_vec3_mul(le, saturate(rt_vec3_add(rt_vec3_scale(m->kd, ndl), spec))));
    }
    return saturate(c);
}

static rt_real vec3_max_component(rt_vec3 v)
{
    rt_real m = v.x > v.y ? v.x : v.y;
    return m > v.z ? m : v.z;
}

/* The radiance arriving at the hit from direction dir, a reflected or
 * refracted ray of the given weight at recursion level depth. Beyond the
 * depth limit, or below the weight cutoff, no ray is spawned or traced and
 * the branch is La (the second case counted as cut off). */
static rt_vec3 trace_branch(const rti_tracer *tr, const rt_hit *hit, rt_vec3 dir, int depth,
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
    {
        rt_ray r = rt_ray_spawn(hit, dir);
        return rti_trace_ray(tr, &r, depth, weight);
    }
}

static rt_vec3 shade_reflective(const rti_tracer *tr, const rt_material *mat, const rt_hit *hit, rt_vec3 n,
                                rt_vec3 d, int depth, rt_real weight)
{
    const rt_reflective *m = &mat->as.reflective;
    rt_real cos_i = -rt_vec3_dot(d, n);
    rt_vec3 f = tr->opts->fresnel == RT_FRESNEL_EXACT ? rt_fresnel_conductor_rgb(cos_i, m->n, m->kappa)
                                                      : rt_fresnel_schlick_rgb(m->f0, cos_i);
    return saturate(rt_vec3_mul(f, trace_branch(tr, hit, rt_vec3_reflect(d, n), depth + 1,
                                                      weight * vec3_max_component(f), false)));
}

static rt_vec3 shade_refractive(const rti_tracer *tr, const rt_material *mat, const rt_hit *hit, rt_vec3 n,
                                rt_vec3 d, int depth, rt_real weight)
{
    const rt_refractive *m = &mat->as.refractive;
    rt_real ior = m->n;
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
        f = rt_fresnel_schlick(m->f0, hit->outside ? cos_i : -rt_vec3_dot(t, n));
    c = rt_vec3_scale(trace_branch(tr, hit, rt_vec3_reflect(d, n), depth + 1, weight * f, false), f);
    if (refracts)
        c = saturate(rt_vec3_add_scaled(c, trace_branch(tr, hit, t, depth + 1, weight * (1 - f), true), 1 - f));
    return c;
}

rt_vec3 rti_trace_ray(const rti_tracer *tr, const rt_ray *r, int depth, rt_real weight)
{
    const rt_scene *s = tr->scene;
    const rt_material *m;
    rt_hit hit;
    rt_vec3 n;
    if (depth > tr->opts->max_depth || poll_stop(tr->poll))
        return s->ambient;
    if (tr->stats && depth > tr->stats->deepest)
        tr->stats->deepest = depth;
    if (!rti_scene_intersect(s, r, 0, RT_INFINITY, &hit, tr->stats))
        return s->background;
    n = hit.outside ? hit.normal : rt_vec3_neg(hit.normal);
    m = &s->materials[hit.material];
    /* shade_<kind>: the radiance the material sends back along -d, with n
     * the normal turned against d (a switch, so each call can be inlined) */
    switch (m->kind) {
#define SHADE_CASE(KIND, name) \
    case RT_MATERIAL_##KIND:   \
        return shade_##name(tr, m, &hit, n, r->direction, depth, weight);
        RT_MATERIAL_KINDS(SHADE_CASE)
#undef SHADE_CASE
    case RT_MATERIAL_KIND_COUNT:
        break;
    }
    return s->background;
}

rt_status rt_trace(const rt_scene *scene, const rt_render_options *opts, rt_ray r, int depth,
                   rt_render_stats *stats, rt_vec3 *out)
{
    rti_tracer tr;
    rti_poll poll;
    rt_real len = rt_vec3_length(r.direction);
    if (!out)
        return RT_ERR_INVALID_ARGUMENT;
    *out = rt_vec3_splat(0);
    if (!scene || !opts)
        return RT_ERR_INVALID_ARGUMENT;
    tr.scene = scene;
    tr.opts = opts;
    tr.stats = stats;
    tr.poll = NULL;
    if (rt_render_options_check(opts) != RT_OK || depth < 0 || depth > RT_MAX_DEPTH_LIMIT)
        return RT_ERR_INVALID_ARGUMENT;
    if (!scene->committed)
        return RT_ERR_NOT_COMMITTED;
    if (opts->cancel) {
        rti_poll_init(&poll, opts);
        tr.poll = &poll;
    }
    if (!rt_vec3_is_finite(r.origin) || !rt_real_is_finite(len) || !(len > 0)) {
        *out = scene->background;
        return RT_OK;
    }
    r.direction = rt_vec3_scale(r.direction, 1 / len);
    if (stats && depth == 0)
        stats->primary_rays++;
    *out = rti_trace_ray(&tr, &r, depth, 1);
    if (tr.poll && poll.cancelled) {
        *out = rt_vec3_splat(0);
        return RT_ERR_CANCELLED;
    }
    return RT_OK;
}
