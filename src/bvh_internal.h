/* A bounding volume hierarchy over the boxes of one kind of shape, and the
 * per-ray data its traversal needs. Built by rt_scene_commit (bvh.c). */
#ifndef RT_BVH_INTERNAL_H
#define RT_BVH_INTERNAL_H

#include "raytrace/alloc.h"
#include "raytrace/ray.h"
#include "raytrace/status.h"

/* Nodes are stored depth first: an inner node's left child follows it and
 * `index` names its right child; a leaf holds `count` > 0 primitives from
 * `index` on in the hierarchy's primitive order. Boxes are floats rounded
 * outwards, whatever rt_real is: 32 bytes a node, two to a cache line. */
typedef struct rt_bvh_node {
    float lo[3], hi[3];
    uint32_t index;
    uint32_t count;
} rt_bvh_node;

typedef struct rt_bvh {
    rt_bvh_node *nodes;
    size_t n_nodes, cap_nodes;
    uint32_t *order; /* primitive at each leaf position */
    size_t n_prims;
    int depth;       /* of the deepest leaf */
    /* a sphere around the root box (centre, squared radius): a tree that is a
     * single leaf is guarded by it, which needs no division to test */
    rt_vec3 guard_center;
    rt_real guard_r2;
} rt_bvh;

typedef struct rt_box {
    rt_vec3 lo, hi;
} rt_box;

/* Deepest tree the builder makes: traversal stacks hold this many nodes. */
#define RT_BVH_MAX_DEPTH 64

/* Builds the hierarchy over n boxes (n >= 1) with binned SAH, or, with
 * single_leaf, one leaf holding them all in their given order. */
rt_status rt_bvh_build(rt_bvh *bvh, const rt_allocator *a, const rt_box *boxes, size_t n,
                       bool single_leaf);
void rt_bvh_free(rt_bvh *bvh, const rt_allocator *a);

/* A ray prepared for shape and box tests. */
typedef struct rt_ray_query {
    rt_vec3 o, d;
    rt_real a, inv_a;   /* d.d and its inverse */
    bool has_inv;       /* inv is computed on the first box test */
    rt_real inv[3];     /* 1 / d per axis; +-RT_REAL_MAX where that overflows */
} rt_ray_query;

void rt_ray_query_init(rt_ray_query *q, rt_ray r);

/* Fills q->inv. */
void rt_ray_query_init_inv(rt_ray_query *q);

/* Entry distance of the ray into the node's box if it meets the box within
 * (t_min, t_max). The far distances are widened by a few ulps so rounding
 * cannot cut a shape off; with finite inverses no slab gives NaN, and a ray
 * lying in a slab's plane counts as inside it. */
static inline bool rt_bvh_node_hit(const rt_bvh_node *n, const rt_ray_query *q, rt_real t_min,
                                   rt_real t_max, rt_real *t_entry)
{
    static const rt_real widen = 1 + 4 * RT_REAL_EPSILON;
    rt_real x0 = ((rt_real)n->lo[0] - q->o.x) * q->inv[0], x1 = ((rt_real)n->hi[0] - q->o.x) * q->inv[0];
    rt_real y0 = ((rt_real)n->lo[1] - q->o.y) * q->inv[1], y1 = ((rt_real)n->hi[1] - q->o.y) * q->inv[1];
    rt_real z0 = ((rt_real)n->lo[2] - q->o.z) * q->inv[2], z1 = ((rt_real)n->hi[2] - q->o.z) * q->inv[2];
    rt_real t_near = x0 < x1 ? x0 : x1, t_far = x0 < x1 ? x1 : x0, a, b;
    a = y0 < y1 ? y0 : y1;
    b = y0 < y1 ? y1 : y0;
    t_near = a > t_near ? a : t_near;
    t_far = b < t_far ? b : t_far;
    a = z0 < z1 ? z0 : z1;
    b = z0 < z1 ? z1 : z0;
    t_near = a > t_near ? a : t_near;
    t_far = b < t_far ? b : t_far;
    t_near = t_min > t_near ? t_min : t_near;
    t_far = t_far * widen;
    t_far = t_max < t_far ? t_max : t_far;
    *t_entry = t_near;
    return t_near <= t_far;
}

#endif
