/* The stream tracer: many primary rays at once, level by level.
 *
 * rti_stream_trace takes a batch of primary rays and traces them depth level
 * by depth level: every ray of a level is intersected, its hit shaded and
 * its shadow rays (one batch) and reflected and refracted rays (the next
 * level) queued, with the weights for the cutoff. Once the deepest level is
 * done, the radiance of each ray is made from its branches', deepest level
 * first, with the same shading steps (trace.c) as the recursive tracer, so
 * the result equals rti_trace_ray's bit for bit. A level that is full, or a
 * branch deeper than the stream keeps, is traced recursively at once.
 * Buffers are sized once, when the stream is made. */
#ifndef RTI_STREAM_INTERNAL_H
#define RTI_STREAM_INTERNAL_H

#include "raytrace/alloc.h"
#include "shape_internal.h"
#include "trace_internal.h"
#include "hidden_internal.h"

RTI_HIDDEN_BEGIN

/* Depth levels a stream keeps at most; deeper branches are recursive. */
#define RTI_STREAM_LEVELS 16

typedef struct rti_stream_node rti_stream_node;
typedef struct rti_stream_shadow rti_stream_shadow;

typedef struct rti_stream {
    const rt_allocator *alloc;
    size_t batch;        /* primary rays a call takes at most */
    int levels;          /* depth levels kept: 0 .. levels - 1 */
    size_t cap;          /* nodes a level holds (the first: batch) */
    size_t cap_shadows;  /* shadow rays queued before they are traced */
    rti_stream_node *nodes[RTI_STREAM_LEVELS];
    size_t count[RTI_STREAM_LEVELS];
    rti_stream_shadow *shadows;
    size_t n_shadows;
    rti_batch rays;      /* a level's rays, or the shadow rays, as queries */
    void *batch_block;   /* the arrays of rays */
    size_t batch_bytes;
} rti_stream;

/* Buffers for batches of up to `batch` primary rays traced to max_depth. */
rt_status rti_stream_init(rti_stream *st, const rt_allocator *a, size_t batch, int max_depth);
void rti_stream_free(rti_stream *st);

/* The radiance along each of the n <= st->batch primary rays (unit
 * directions, depth 0, weight 1) into out; false if the tracer's cancel
 * asked to stop (out is then undefined). */
bool rti_stream_trace(rti_stream *st, const rti_tracer *tr, const rt_ray *rays, size_t n, rt_vec3 *out);

RTI_HIDDEN_END

#endif
