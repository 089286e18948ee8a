/* The tracer, shared by rt_trace (trace.c), the stream tracer (stream.c)
 * and the image loop (render.c). */
#ifndef RTI_TRACE_INTERNAL_H
#define RTI_TRACE_INTERNAL_H

#include "raytrace/trace.h"
#include "hidden_internal.h"

RTI_HIDDEN_BEGIN

/* The cancel callback and how many rays remain until it is asked again. */
typedef struct rti_poll {
    rt_cancel_fn fn;
    void *ud;
    unsigned countdown;
    bool cancelled;
} rti_poll;

typedef struct rti_tracer {
    const rt_scene *scene;
    const rt_render_options *opts;
    rt_render_stats *stats;
    rti_poll *poll; /* NULL without a cancel callback */
} rti_tracer;

/* Starts polling o->cancel (not NULL). */
void rti_poll_init(rti_poll *p, const rt_render_options *o);

/* Counts n rays traced (p may be NULL: never stops), asking the callback
 * each time the count passes a multiple of RT_CANCEL_POLL_RAYS, as counting
 * them one by one would; true once it has asked to stop, and from then on. */
static inline bool rti_poll_stop_n(rti_poll *p, size_t n)
{
    if (!p)
        return false;
    while (!p->cancelled && n >= p->countdown) {
        n -= p->countdown;
        p->countdown = RT_CANCEL_POLL_RAYS;
        p->cancelled = p->fn(p->ud) != 0;
    }
    if (!p->cancelled)
        p->countdown -= (unsigned)n;
    return p->cancelled;
}

/* Counts one ray traced. */
static inline bool rti_poll_stop(rti_poll *p)
{
    return rti_poll_stop_n(p, 1);
}

/* A reflected or refracted ray a hit asks for: traced, or (beyond the depth
 * limit or below the cutoff) counted as La. */
typedef struct rti_branch {
    rt_vec3 dir;
    rt_real weight;
    bool traced;
} rti_branch;

#define RTI_MAX_BRANCHES 2

/* A hit's shading between its begin and its end: what the material needs
 * of the hit, the lights' sum so far (rough), the Fresnel factor
 * (reflective: per channel; refractive: f.x) and the branches asked for. */
typedef struct rti_shade {
    const rt_material *m;
    rt_vec3 n, d;   /* the normal turned against d; the ray's unit direction */
    rt_vec3 c;      /* rough: ka La plus each light that sees the point */
    rt_vec3 f;
    bool outside;   /* the ray arrived from the outward side */
    bool refracts;  /* refractive: not totally reflected */
    bool lights;    /* rough: the lights can add something */
    int n_branches;
    rti_branch branch[RTI_MAX_BRANCHES];
} rti_shade;

/* Begins the shading of the hit of a ray with unit direction d, at
 * recursion level depth and of the given weight; branch decisions and
 * skipped work are counted. */
void rti_shade_begin(const rti_tracer *tr, const rt_hit *hit, rt_vec3 d, int depth, rt_real weight, rti_shade *s);

/* For a shading with s->lights, light i: false if it cannot add anything
 * (counted); else the shadow ray, the light's distance, and the term that
 * rti_shade_lit adds if nothing lies in between. */
bool rti_shade_light(const rti_tracer *tr, const rti_shade *s, const rt_hit *hit, size_t i, rt_ray *shadow,
                     rt_real *dist, rt_vec3 *term);
void rti_shade_lit(rti_shade *s, rt_vec3 term);

/* The radiance the hit sends back along -d, given that of each branch (La
 * for one not traced); lights must be added in their order first. */
rt_vec3 rti_shade_end(const rti_shade *s, const rt_vec3 *branch);

/* Radiance along r, which has a unit direction, at recursion level depth
 * for a ray of the given weight (1 for a primary ray). */
rt_vec3 rti_trace_ray(const rti_tracer *tr, const rt_ray *r, int depth, rt_real weight);

RTI_HIDDEN_END

#endif
