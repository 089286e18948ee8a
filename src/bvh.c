/* Building the bounding volume hierarchy: top-down binned SAH.
 *
 * Each node's primitives are sorted into RT_BVH_BINS bins by centroid along
 * the axis where the centroids spread most; the split between bins that
 * minimises the surface area heuristic, area(L) n(L) + area(R) n(R), wins if
 * it beats keeping the node as a leaf. Degenerate splits fall back to the
 * median, and below RT_BVH_MEDIAN_DEPTH every split is the median, so the
 * tree stays within RT_BVH_MAX_DEPTH for any input. */
#include <string.h>
#include "alloc_internal.h"
#include "bvh_internal.h"

#define RT_BVH_BINS 16
#define RT_BVH_LEAF_MIN 2  /* never split nodes this small */
#define RT_BVH_LEAF_MAX 8  /* never keep leaves larger */
#define RT_BVH_MEDIAN_DEPTH 32
/* cost of visiting a node relative to one primitive test */
#define RT_BVH_TRAVERSAL_COST ((rt_real)0.5)

typedef struct rt_bvh_builder {
    rt_bvh *bvh;
    const rt_box *boxes;
    rt_vec3 *centroids;
} rt_bvh_builder;

static rt_box rt_box_empty(void)
{
    rt_box b;
    b.lo = rt_vec3_splat(RT_INFINITY);
    b.hi = rt_vec3_splat(-RT_INFINITY);
    return b;
}

static rt_box rt_box_union(rt_box a, rt_box b)
{
    a.lo = rt_vec3_min(a.lo, b.lo);
    a.hi = rt_vec3_max(a.hi, b.hi);
    return a;
}

static rt_real rt_box_area(rt_box b)
{
    rt_vec3 e = rt_vec3_sub(b.hi, b.lo);
    if (!(e.x >= 0))
        return 0;
    return e.x * e.y + e.y * e.z + e.z * e.x;
}

static rt_real rt_axis(rt_vec3 v, int axis)
{
    return axis == 0 ? v.x : axis == 1 ? v.y : v.z;
}

/* Moves the order[begin, end) entries with centroid below the k-th smallest
 * along axis in front of it (quickselect), so [begin, k) and [k, end) split
 * the range at its median. */
static void rt_bvh_select(rt_bvh_builder *b, size_t begin, size_t end, size_t k, int axis)
{
    uint32_t *o = b->bvh->order;
    while (end - begin > 1) {
        rt_real pivot = rt_axis(b->centroids[o[begin + (end - begin) / 2]], axis);
        size_t i = begin, j = end - 1;
        for (;;) {
            while (rt_axis(b->centroids[o[i]], axis) < pivot)
                i++;
            while (rt_axis(b->centroids[o[j]], axis) > pivot)
                j--;
            if (i >= j)
                break;
            {
                uint32_t t = o[i];
                o[i] = o[j];
                o[j] = t;
            }
            i++;
            j--;
        }
        if (i == j) { /* both scans stopped on one entry: it is in place */
            if (k == j)
                return;
            if (k < j)
                end = j;
            else
                begin = j + 1;
        } else if (k <= j) {
            end = j + 1;
        } else {
            begin = j + 1;
        }
    }
}

static void rt_bvh_leaf(rt_bvh_node *node, size_t begin, size_t end)
{
    node->index = (uint32_t)begin;
    node->count = (uint32_t)(end - begin);
}

/* Chooses where to split [begin, end): returns the split position, or begin
 * to make a leaf. */
static size_t rt_bvh_split(rt_bvh_builder *b, size_t begin, size_t end, rt_box bounds, int depth)
{
    uint32_t *o = b->bvh->order;
    size_t n = end - begin, i, count[RT_BVH_BINS], left_n, mid;
    rt_box cbox = rt_box_empty(), bin[RT_BVH_BINS], right[RT_BVH_BINS], acc;
    rt_real lo, extent, best_cost, scale;
    int axis = 0, best = -1, k;
    rt_vec3 e;
    if (n <= RT_BVH_LEAF_MIN)
        return begin;
    for (i = begin; i < end; i++) {
        rt_box c;
        c.lo = c.hi = b->centroids[o[i]];
        cbox = rt_box_union(cbox, c);
    }
    e = rt_vec3_sub(cbox.hi, cbox.lo);
    axis = e.x >= e.y && e.x >= e.z ? 0 : e.y >= e.z ? 1 : 2;
    lo = rt_axis(cbox.lo, axis);
    extent = rt_axis(e, axis);
    if (!(extent > 0))
        return n <= RT_BVH_LEAF_MAX ? begin : begin + n / 2; /* all centroids coincide */
    mid = begin + n / 2;
    if (depth >= RT_BVH_MEDIAN_DEPTH) {
        rt_bvh_select(b, begin, end, mid, axis);
        return mid;
    }
    scale = (rt_real)RT_BVH_BINS / extent;
    for (k = 0; k < RT_BVH_BINS; k++) {
        count[k] = 0;
        bin[k] = rt_box_empty();
    }
    for (i = begin; i < end; i++) {
        rt_real c = (rt_axis(b->centroids[o[i]], axis) - lo) * scale;
        k = c >= RT_BVH_BINS ? RT_BVH_BINS - 1 : c > 0 ? (int)c : 0;
        count[k]++;
        bin[k] = rt_box_union(bin[k], b->boxes[o[i]]);
    }
    acc = rt_box_empty();
    for (k = RT_BVH_BINS - 1; k > 0; k--) {
        acc = rt_box_union(acc, bin[k]);
        right[k] = acc;
    }
    best_cost = (rt_real)n * rt_box_area(bounds); /* a leaf, in units of one test */
    acc = rt_box_empty();
    left_n = 0;
    for (k = 0; k < RT_BVH_BINS - 1; k++) {
        size_t right_n;
        rt_real cost;
        acc = rt_box_union(acc, bin[k]);
        left_n += count[k];
        right_n = n - left_n;
        if (left_n == 0 || right_n == 0)
            continue;
        cost = RT_BVH_TRAVERSAL_COST * rt_box_area(bounds) + (rt_real)left_n * rt_box_area(acc) +
               (rt_real)right_n * rt_box_area(right[k + 1]);
        if (cost < best_cost) {
            best_cost = cost;
            best = k;
        }
    }
    if (best < 0) {
        if (n <= RT_BVH_LEAF_MAX)
            return begin;
        rt_bvh_select(b, begin, end, mid, axis);
        return mid;
    }
    {
        size_t l = begin, r = end;
        while (l < r) {
            rt_real c = (rt_axis(b->centroids[o[l]], axis) - lo) * scale;
            k = c >= RT_BVH_BINS ? RT_BVH_BINS - 1 : c > 0 ? (int)c : 0;
            if (k <= best) {
                l++;
            } else {
                uint32_t t = o[l];
                o[l] = o[--r];
                o[r] = t;
            }
        }
        return l;
    }
}

/* v as a float no larger (rt_float_down) or no smaller (rt_float_up) than v;
 * beyond float's range, the infinity on that side. */
static float rt_float_down(rt_real v)
{
    float f;
    if (!(v > -FLT_MAX))
        return -HUGE_VALF;
    if (v > FLT_MAX)
        return FLT_MAX;
    f = (float)v;
    return (rt_real)f > v ? nextafterf(f, -HUGE_VALF) : f;
}

static float rt_float_up(rt_real v)
{
    return -rt_float_down(-v);
}

/* Sets the node's box to the bounds of order[begin, end) and returns them. */
static rt_box rt_bvh_bound(rt_bvh_builder *b, size_t node, size_t begin, size_t end)
{
    rt_bvh *bvh = b->bvh;
    rt_box bounds = rt_box_empty();
    size_t i;
    for (i = begin; i < end; i++)
        bounds = rt_box_union(bounds, b->boxes[bvh->order[i]]);
    bvh->nodes[node].lo[0] = rt_float_down(bounds.lo.x);
    bvh->nodes[node].lo[1] = rt_float_down(bounds.lo.y);
    bvh->nodes[node].lo[2] = rt_float_down(bounds.lo.z);
    bvh->nodes[node].hi[0] = rt_float_up(bounds.hi.x);
    bvh->nodes[node].hi[1] = rt_float_up(bounds.hi.y);
    bvh->nodes[node].hi[2] = rt_float_up(bounds.hi.z);
    return bounds;
}

static void rt_bvh_build_leaf(rt_bvh_builder *b, size_t node, size_t begin, size_t end)
{
    (void)rt_bvh_bound(b, node, begin, end);
    rt_bvh_leaf(&b->bvh->nodes[node], begin, end);
}

static void rt_bvh_build_node(rt_bvh_builder *b, size_t node, size_t begin, size_t end, int depth)
{
    rt_bvh *bvh = b->bvh;
    rt_box bounds = rt_bvh_bound(b, node, begin, end);
    size_t split;
    if (depth > bvh->depth)
        bvh->depth = depth;
    split = rt_bvh_split(b, begin, end, bounds, depth);
    if (split == begin || split == end) {
        rt_bvh_leaf(&bvh->nodes[node], begin, end);
        return;
    }
    /* depth-first: the left child is the next node made */
    bvh->nodes[node].count = 0;
    bvh->n_nodes++;
    rt_bvh_build_node(b, node + 1, begin, split, depth + 1);
    bvh->nodes[node].index = (uint32_t)bvh->n_nodes;
    bvh->n_nodes++;
    rt_bvh_build_node(b, bvh->nodes[node].index, split, end, depth + 1);
}

/* The guard sphere: centred on the union box, through its corners, widened
 * by a few ulps of its size and position. */
static void rt_bvh_set_guard(rt_bvh *bvh, const rt_box *boxes, size_t n)
{
    rt_box u = rt_box_empty();
    rt_real r;
    size_t i;
    for (i = 0; i < n; i++)
        u = rt_box_union(u, boxes[i]);
    bvh->guard_center = rt_vec3_scale(rt_vec3_add(u.lo, u.hi), (rt_real)0.5);
    r = rt_vec3_length(rt_vec3_sub(u.hi, u.lo)) / 2;
    r = r * (1 + 16 * RT_REAL_EPSILON) + 16 * RT_REAL_EPSILON * rt_vec3_max_abs(bvh->guard_center);
    bvh->guard_r2 = r * r;
}

rt_status rt_bvh_build(rt_bvh *bvh, const rt_allocator *a, const rt_box *boxes, size_t n,
                       bool single_leaf)
{
    rt_bvh_builder b;
    size_t i;
    memset(bvh, 0, sizeof *bvh);
    if (n == 0 || n > UINT32_MAX / 2)
        return RT_ERR_INVALID_ARGUMENT;
    bvh->cap_nodes = single_leaf ? 1 : 2 * n - 1;
    bvh->n_prims = n;
    bvh->nodes = rt_mem_alloc(a, bvh->cap_nodes * sizeof *bvh->nodes);
    bvh->order = rt_mem_alloc(a, n * sizeof *bvh->order);
    b.centroids = rt_mem_alloc(a, n * sizeof *b.centroids);
    if (!bvh->nodes || !bvh->order || !b.centroids) {
        rt_mem_free(a, b.centroids, n * sizeof *b.centroids);
        rt_bvh_free(bvh, a);
        return RT_ERR_NO_MEMORY;
    }
    b.bvh = bvh;
    b.boxes = boxes;
    for (i = 0; i < n; i++) {
        bvh->order[i] = (uint32_t)i;
        /* halves first: lo + hi overflows for boxes near the largest value */
        b.centroids[i] = rt_vec3_add(rt_vec3_scale(boxes[i].lo, (rt_real)0.5), rt_vec3_scale(boxes[i].hi, (rt_real)0.5));
    }
    bvh->n_nodes = 1;
    rt_bvh_set_guard(bvh, boxes, n);
    if (single_leaf)
        rt_bvh_build_leaf(&b, 0, 0, n);
    else
        rt_bvh_build_node(&b, 0, 0, n, 0);
    rt_mem_free(a, b.centroids, n * sizeof *b.centroids);
    return RT_OK;
}

void rt_bvh_free(rt_bvh *bvh, const rt_allocator *a)
{
    rt_mem_free(a, bvh->nodes, bvh->cap_nodes * sizeof *bvh->nodes);
    rt_mem_free(a, bvh->order, bvh->n_prims * sizeof *bvh->order);
    memset(bvh, 0, sizeof *bvh);
}

void rt_ray_query_init(rt_ray_query *q, rt_ray r)
{
    q->o = r.origin;
    q->d = r.direction;
    q->a = rt_vec3_dot(r.direction, r.direction);
    q->inv_a = 1 / q->a;
    q->has_inv = false;
}

/* 1 / d, or the largest finite value of d's sign where that overflows (so a
 * slab test never multiplies 0 by infinity). */
static rt_real rt_inverse(rt_real d)
{
    rt_real v = 1 / d;
    return rt_real_is_finite(v) ? v : rt_rcopysign(RT_REAL_MAX, d);
}

void rt_ray_query_init_inv(rt_ray_query *q)
{
    q->inv[0] = rt_inverse(q->d.x);
    q->inv[1] = rt_inverse(q->d.y);
    q->inv[2] = rt_inverse(q->d.z);
    q->has_inv = true;
}
