/* The acceleration module: for each bounded kind a 4-wide bounding volume
 * hierarchy, or a single leaf behind a guard sphere, built at commit
 * (accel_build.c); the queries that search every kind through it
 * (accel.c). Unbounded kinds are a plain loop. Models: Embree's
 * kernels/bvh (builders apart from the node intersectors), pbrt-v4's
 * BVHAggregate. */
#ifndef RTI_ACCEL_INTERNAL_H
#define RTI_ACCEL_INTERNAL_H

#include <float.h>
#include <math.h>
#include "raytrace/alloc.h"
#include "raytrace/ray.h"
#include "raytrace/stats.h"
#include "raytrace/status.h"
#include "shape_internal.h"
#include "hidden_internal.h"

RTI_HIDDEN_BEGIN

/* A node has RTI_BVH_WIDTH children, their boxes stored axis by axis so one
 * loop tests all of them. Child i is a leaf of count[i] > 0 primitives from
 * child[i] on in the hierarchy's primitive order, an inner node (count[i] ==
 * 0, child[i] its index) or, when child[i] is 0 too (the root is nobody's
 * child), empty: its box is inverted (lo = +inf, hi = -inf) so no ray meets
 * it. Nodes are stored depth first. Boxes are floats rounded outwards,
 * whatever rt_real is: 128 bytes a node, two cache lines. */
#define RTI_BVH_WIDTH 4

typedef struct rti_bvh_node {
    float box[6][RTI_BVH_WIDTH]; /* rows: lo x, y, z, then hi x, y, z */
    uint32_t child[RTI_BVH_WIDTH];
    uint32_t count[RTI_BVH_WIDTH];
} rti_bvh_node;

/* A hierarchy, or (n_nodes == 0, n_prims > 0) a single leaf of all the
 * primitives, in their given order, behind the guard sphere. */
typedef struct rti_bvh {
    rti_bvh_node *nodes;
    size_t n_nodes;
    uint32_t *order; /* primitive at each leaf position */
    size_t n_prims;
    /* a sphere around all the boxes (centre, squared radius), which needs no
     * division to test */
    rt_vec3 guard_center;
    rt_real guard_r2;
    /* every box lies within RTI_BOX_FLOAT_RANGE of the origin, so the float
     * box test may serve (accel.c) */
    bool float_boxes;
} rti_bvh;

/* Bounds of the float box test (accel.c): boxes and ray origins within
 * 2^64 of the origin, inverse directions between 2^-60 and 2^60 in
 * magnitude, so no product overflows float. */
#define RTI_BOX_FLOAT_RANGE 0x1p64
#define RTI_INV_FLOAT_RANGE 0x1p60

/* v as a float no larger (rti_float_down) or no smaller (rti_float_up)
 * than v; beyond float's range, the infinity on that side (NaN gives -inf
 * and +inf). */
RTI_INLINE float rti_float_down(rt_real v)
{
    float f;
    if (!(v > -FLT_MAX))
        return -HUGE_VALF;
    if (v > FLT_MAX)
        return FLT_MAX;
    f = (float)v;
    return (rt_real)f > v ? nextafterf(f, -HUGE_VALF) : f;
}

RTI_INLINE float rti_float_up(rt_real v)
{
    return -rti_float_down(-v);
}

/* Deepest binary tree the builder makes; the hierarchy has at most as many
 * levels, so traversal stacks hold (RTI_BVH_WIDTH - 1) entries a level. */
#define RTI_BVH_MAX_DEPTH 64

/* Builds the hierarchy over n boxes (n >= 1) with binned SAH, or, with
 * single_leaf, one leaf holding them all in their given order. cancel (may be
 * NULL) is asked once a node; if it asks to stop, the build returns
 * RT_ERR_CANCELLED and keeps nothing. */
rt_status rti_bvh_build(rti_bvh *bvh, const rt_allocator *a, const rti_box *boxes, size_t n, bool single_leaf,
                        rt_cancel_fn cancel, void *cancel_ud);
void rti_bvh_free(rti_bvh *bvh, const rt_allocator *a);

/* How the shapes of one kind are searched: a bounded kind through its
 * hierarchy (or single leaf); an unbounded one in a loop. packed holds the
 * shapes in leaf order, in the kind's packed layout; order maps a leaf
 * position back to the shape's index. */
typedef struct rti_kind_accel {
    const rti_shape_class *cls;
    rt_shape_kind kind;
    rti_bvh bvh;
    void *packed;
    size_t count;
} rti_kind_accel;

/* Every kind's structure, and the kinds that have shapes in query order:
 * the bounded ones, then the unbounded, each in list order. */
typedef struct rti_accel {
    rti_kind_accel kinds[RT_SHAPE_KIND_COUNT];
    unsigned char order[RT_SHAPE_KIND_COUNT];
    int n_order;
} rti_accel;

/* What rt_scene_commit asks for: a kind of at least bvh_min shapes gets a
 * hierarchy, a smaller one a single leaf. */
typedef struct rti_accel_request {
    size_t bvh_min;
    rt_cancel_fn cancel; /* may be NULL */
    void *cancel_ud;
} rti_accel_request;

/* Builds acc->kinds[k] over the count[k] shapes at shapes[k] of every kind;
 * on failure nothing is kept. */
rt_status rti_accel_build(rti_accel *acc, const rt_allocator *a,
                          const void *const shapes[RT_SHAPE_KIND_COUNT], const size_t count[RT_SHAPE_KIND_COUNT],
                          const rti_accel_request *req);
void rti_accel_free(rti_accel *acc, const rt_allocator *a);

/* The nearest hit with q->t_min < t < q->t_max (any hit if q->any): its
 * kind, leaf position and part go to q->kind, q->index and q->part, its t
 * to q->t_max. Counts are added to *stats (may be NULL). */
bool rti_accel_query(const rti_accel *acc, rti_query *q, rt_render_stats *stats);

/* rti_accel_query for each ray of the batch, with the same results and
 * counts; found[i] says if ray i hit, kind[i], index[i], part[i] and
 * t_max[i] where (active[] and hits[] are its scratch). */
void rti_accel_query_batch(const rti_accel *acc, rti_batch *b, rt_render_stats *stats);

/* Prepares q for the ray over (t_min, t_max). */
void rti_query_init(rti_query *q, const rt_ray *r, rt_real t_min, rt_real t_max, bool any);

RTI_HIDDEN_END

#endif
