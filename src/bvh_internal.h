/* A bounding volume hierarchy over the boxes of one kind of shape, and the
 * per-ray data its traversal needs. Built by rt_scene_commit (bvh.c). */
#ifndef RT_BVH_INTERNAL_H
#define RT_BVH_INTERNAL_H

#include "raytrace/alloc.h"
#include "raytrace/ray.h"
#include "raytrace/status.h"

/* A node has RT_BVH_WIDTH children, their boxes stored axis by axis so one
 * loop tests all of them. Child i is a leaf of count[i] > 0 primitives from
 * child[i] on in the hierarchy's primitive order, an inner node (count[i] ==
 * 0, child[i] its index) or, when child[i] is 0 too (the root is nobody's
 * child), empty: its box is inverted (lo = +inf, hi = -inf) so no ray meets
 * it. Nodes are stored depth first. Boxes are floats rounded outwards,
 * whatever rt_real is: 128 bytes a node, two cache lines. */
#define RT_BVH_WIDTH 4

typedef struct rt_bvh_node {
    float box[6][RT_BVH_WIDTH]; /* rows: lo x, y, z, then hi x, y, z */
    uint32_t child[RT_BVH_WIDTH];
    uint32_t count[RT_BVH_WIDTH];
} rt_bvh_node;

/* A hierarchy, or (n_nodes == 0, n_prims > 0) a single leaf of all the
 * primitives, in their given order, behind the guard sphere. */
typedef struct rt_bvh {
    rt_bvh_node *nodes;
    size_t n_nodes;
    uint32_t *order; /* primitive at each leaf position */
    size_t n_prims;
    /* a sphere around all the boxes (centre, squared radius), which needs no
     * division to test */
    rt_vec3 guard_center;
    rt_real guard_r2;
} rt_bvh;

typedef struct rt_box {
    rt_vec3 lo, hi;
} rt_box;

/* Deepest binary tree the builder makes; the hierarchy has at most as many
 * levels, so traversal stacks hold (RT_BVH_WIDTH - 1) entries a level. */
#define RT_BVH_MAX_DEPTH 64

/* Builds the hierarchy over n boxes (n >= 1) with binned SAH, or, with
 * single_leaf, one leaf holding them all in their given order. cancel (may be
 * NULL) is asked once a node; if it asks to stop, the build returns
 * RT_ERR_CANCELLED and keeps nothing. */
rt_status rt_bvh_build(rt_bvh *bvh, const rt_allocator *a, const rt_box *boxes, size_t n,
                       bool single_leaf, rt_cancel_fn cancel, void *cancel_ud);
void rt_bvh_free(rt_bvh *bvh, const rt_allocator *a);

/* A ray prepared for shape and box tests. */
typedef struct rt_ray_query {
    rt_vec3 o, d;
    rt_real a, inv_a;   /* d.d and its inverse */
    bool has_inv;       /* org, inv, near and far are set on the first box test */
    rt_real org[3];     /* o per axis */
    rt_real inv[3];     /* 1 / d per axis; +-RT_REAL_MAX where that overflows */
    int near[3], far[3]; /* box rows where the ray enters and leaves each slab */
} rt_ray_query;

void rt_ray_query_init(rt_ray_query *q, rt_ray r);

/* Fills q->org, q->inv, q->near and q->far. */
void rt_ray_query_init_inv(rt_ray_query *q);

/* Narrows t_near and t_far of each child by one slab, the near planes first
 * (so an inverted box gives t_near > t_far); far distances are widened by a
 * few ulps so rounding cannot cut a shape off. */
static inline void rt_bvh_slab(const float *near, const float *far, rt_real o, rt_real inv,
                               rt_real t_near[RT_BVH_WIDTH], rt_real t_far[RT_BVH_WIDTH])
{
    static const rt_real widen = 1 + 4 * RT_REAL_EPSILON;
    int i;
    for (i = 0; i < RT_BVH_WIDTH; i++) {
        rt_real t0 = ((rt_real)near[i] - o) * inv, t1 = ((rt_real)far[i] - o) * inv * widen;
        t_near[i] = t0 > t_near[i] ? t0 : t_near[i];
        t_far[i] = t1 < t_far[i] ? t1 : t_far[i];
    }
}

/* Tests the ray against the node's child boxes within (t_min, t_max):
 * entry[i] is where it enters child i's box, or RT_INFINITY if it misses it
 * (a box entered only at infinity holds no hit either). An inverted box is
 * always missed; with finite inverses no slab gives NaN, and a ray lying in
 * a slab's plane counts as inside it. */
static inline void rt_bvh_node_hit(const rt_bvh_node *n, const rt_ray_query *q, rt_real t_min,
                                   rt_real t_max, rt_real entry[RT_BVH_WIDTH])
{
    rt_real t_near[RT_BVH_WIDTH], t_far[RT_BVH_WIDTH];
    int i;
    for (i = 0; i < RT_BVH_WIDTH; i++) {
        t_near[i] = t_min;
        t_far[i] = t_max;
    }
    rt_bvh_slab(n->box[q->near[0]], n->box[q->far[0]], q->org[0], q->inv[0], t_near, t_far);
    rt_bvh_slab(n->box[q->near[1]], n->box[q->far[1]], q->org[1], q->inv[1], t_near, t_far);
    rt_bvh_slab(n->box[q->near[2]], n->box[q->far[2]], q->org[2], q->inv[2], t_near, t_far);
    for (i = 0; i < RT_BVH_WIDTH; i++)
        entry[i] = t_near[i] <= t_far[i] ? t_near[i] : RT_INFINITY;
}

#endif
