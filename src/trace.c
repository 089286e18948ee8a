/* The recursive trace (the shading model is documented in trace.h and
 * README.md), and the shading steps it shares with the stream tracer
 * (stream.c): a hit's shading is begun, its lights are added as their
 * shadow rays come back unblocked, and it is ended with the radiance of the
 * branches it asked for, so both tracers compute every value the same way. */
#include "scene_internal.h"
#include "shade_internal.h"
#include "trace_internal.h"

void rti_poll_init(rti_poll *p, const rt_render_options *o)
{
    p->fn = o->cancel;
    p->ud = o->cancel_ud;
    p->countdown = RT_CANCEL_POLL_RAYS;
    p->cancelled = false;
}

/* Asks for a reflected or refracted branch of the given weight at recursion
 * level depth. Beyond the depth limit, or below the weight cutoff (counted),
 * it is not traced and its radiance is La. */
static void branch_add(const rti_tracer *tr, rti_shade *s, rt_vec3 dir, int depth, rt_real weight,
                       bool refracted)
{
    rti_branch *b = &s->branch[s->n_branches++];
    rt_render_stats *stats = tr->stats;
    b->dir = dir;
    b->weight = weight;
    b->traced = false;
    if (depth > tr->opts->max_depth)
        return;
    if (weight < tr->opts->cutoff) {
        if (stats)
            stats->cutoff_branches++;
        return;
    }
    if (stats) {
        if (refracted)
            stats->refracted_rays++;
        else
            stats->reflected_rays++;
    }
    b->traced = true;
}

/* ---- shading, a begin_ and an end_ function per material kind ---- */

/* The seed's rough material: ka La, plus the lights that see the point
 * (rti_shade_light). Work that cannot change the result is skipped and
 * counted: every light for a material with kd = ks = 0 here, shadow rays
 * towards lights behind the surface or delivering nothing in
 * rti_shade_light, and the specular power when ks = 0. */
static void begin_rough(const rti_tracer *tr, rti_shade *s, int depth, rt_real weight)
{
    const rt_rough *m = &s->m->as.rough;
    (void)depth, (void)weight;
    s->c = rt_vec3_mul(m->ka, tr->scene->ambient);
    s->lights = !rti_vec3_is_zero(m->ks) || !rti_vec3_is_zero(m->kd);
    if (!s->lights && tr->stats)
        tr->stats->shadow_skipped_material += tr->scene->n_lights;
}

static rt_vec3 end_rough(const rti_shade *s, const rt_vec3 *branch)
{
    (void)branch;
    return rti_saturate(s->c);
}

static void begin_reflective(const rti_tracer *tr, rti_shade *s, int depth, rt_real weight)
{
    const rt_reflective *m = &s->m->as.reflective;
    rt_vec3 f = rti_reflective_f(m->n, m->kappa, m->f0, -rt_vec3_dot(s->d, s->n), tr->opts->fresnel == RT_FRESNEL_EXACT);
    s->f = f;
    branch_add(tr, s, rt_vec3_reflect(s->d, s->n), depth + 1, weight * rti_vec3_max_component(f), false);
}

static rt_vec3 end_reflective(const rti_shade *s, const rt_vec3 *branch)
{
    return rti_reflective_end(s->f, branch[0]);
}

static void begin_refractive(const rti_tracer *tr, rti_shade *s, int depth, rt_real weight)
{
    const rt_refractive *m = &s->m->as.refractive;
    rti_refraction r = rti_refractive_f(m->n, m->f0, s->d, s->n, s->outside, tr->opts->fresnel == RT_FRESNEL_EXACT);
    s->f.x = r.f;
    s->refracts = r.refracts;
    branch_add(tr, s, rt_vec3_reflect(s->d, s->n), depth + 1, weight * r.f, false);
    if (r.refracts)
        branch_add(tr, s, r.t, depth + 1, weight * (1 - r.f), true);
}

static rt_vec3 end_refractive(const rti_shade *s, const rt_vec3 *branch)
{
    return rti_refractive_end(s->f.x, s->refracts, branch[0], branch[1]);
}

void rti_shade_begin(const rti_tracer *tr, const rt_hit *hit, rt_vec3 d, int depth, rt_real weight, rti_shade *s)
{
    s->m = &tr->scene->materials[hit->material];
    s->d = d;
    s->n = hit->outside ? hit->normal : rt_vec3_neg(hit->normal);
    if (!rti_vec3_same(hit->shading, hit->normal))
        s->n = rti_shading_normal(d, s->n, hit->outside ? hit->shading : rt_vec3_neg(hit->shading));
    s->outside = hit->outside;
    s->lights = false;
    s->n_branches = 0;
    /* a switch, so each call can be inlined */
    switch (s->m->kind) {
#define BEGIN_CASE(KIND, name)      \
    case RT_MATERIAL_##KIND:        \
        begin_##name(tr, s, depth, weight); \
        break;
        RT_MATERIAL_KINDS(BEGIN_CASE)
#undef BEGIN_CASE
    case RT_MATERIAL_KIND_COUNT:
        break;
    }
}

bool rti_shade_light(const rti_tracer *tr, const rti_shade *s, const rt_hit *hit, size_t i, rt_ray *shadow,
                     rt_real *dist, rt_vec3 *term)
{
    const rt_rough *m = &s->m->as.rough;
    rt_render_stats *stats = tr->stats;
    rt_vec3 l, le, spec = rt_vec3_splat(0);
    rt_real ndl;
    if (!rt_light_sample(&tr->scene->lights[i], hit->point, &l, dist, &le) || rti_vec3_is_zero(le)) {
        if (stats)
            stats->shadow_skipped_dark++;
        return false;
    }
    ndl = rt_vec3_dot(s->n, l);
    if (!(ndl > 0)) {
        if (stats)
            stats->shadow_skipped_facing++;
        return false;
    }
    if (stats)
        stats->shadow_rays++;
    if (!rti_vec3_is_zero(m->ks)) {
        rt_real nh = rti_rough_half(s->n, s->d, l);
        if (nh > 0)
            spec = rt_vec3_scale(m->ks, rt_real_pow(nh, m->shininess));
    }
    *term = rti_rough_term(m->kd, le, ndl, spec);
    *shadow = rt_ray_spawn(hit, l);
    return true;
}

void rti_shade_lit(rti_shade *s, rt_vec3 term)
{
    s->c = rt_vec3_add(s->c, term);
}

rt_vec3 rti_shade_end(const rti_shade *s, const rt_vec3 *branch)
{
    switch (s->m->kind) {
#define END_CASE(KIND, name) \
    case RT_MATERIAL_##KIND: \
        return end_##name(s, branch);
        RT_MATERIAL_KINDS(END_CASE)
#undef END_CASE
    case RT_MATERIAL_KIND_COUNT:
        break;
    }
    return rt_vec3_splat(0);
}

/* ---- the recursive trace ---- */

rt_vec3 rti_trace_ray(const rti_tracer *tr, const rt_ray *r, int depth, rt_real weight)
{
    const rt_scene *s = tr->scene;
    rti_shade sh;
    rt_vec3 branch[RTI_MAX_BRANCHES];
    rt_hit hit;
    size_t i;
    int b;
    if (depth > tr->opts->max_depth || rti_poll_stop(tr->poll))
        return s->ambient;
    if (tr->stats && depth > tr->stats->deepest)
        tr->stats->deepest = depth;
    if (!rti_scene_intersect(s, r, 0, RT_INFINITY, &hit, tr->stats))
        return s->background;
    rti_shade_begin(tr, &hit, r->direction, depth, weight, &sh);
    for (i = 0; sh.lights && i < s->n_lights; i++) {
        rt_ray shadow;
        rt_real dist;
        rt_vec3 term;
        if (!rti_shade_light(tr, &sh, &hit, i, &shadow, &dist, &term))
            continue;
        if (rti_poll_stop(tr->poll))
            return s->ambient;
        if (!rti_scene_occluded(s, &shadow, 0, dist, tr->stats))
            rti_shade_lit(&sh, term);
    }
    for (b = 0; b < sh.n_branches; b++) {
        rt_ray child;
        if (!sh.branch[b].traced) {
            branch[b] = s->ambient;
            continue;
        }
        child = rt_ray_spawn(&hit, sh.branch[b].dir);
        branch[b] = rti_trace_ray(tr, &child, depth + 1, sh.branch[b].weight);
    }
    return rti_shade_end(&sh, branch);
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
    /* a direction unit to rounding (a camera ray's) is used as it is, so
     * rt_trace gives the bits of rt_render's own trace */
    if (!(rt_real_fabs(len - 1) <= 4 * RT_REAL_EPSILON))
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
