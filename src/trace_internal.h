/* The tracer, shared by rt_trace (trace.c) and the image loop (render.c). */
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

/* Radiance along r, which has a unit direction, at recursion level depth
 * for a ray of the given weight (1 for a primary ray). */
rt_vec3 rti_trace_ray(const rti_tracer *tr, const rt_ray *r, int depth, rt_real weight);

RTI_HIDDEN_END

#endif
