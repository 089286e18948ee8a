/* Building the bounding volume hierarchy: top-down binned SAH.
 *
 * Each node's primitives are sorted into RT_BVH_BINS bins by centroid along
 * the axis where the centroids spread most; the split between bins that
 * minimises the surface area heuristic, area(L) n(L) + area(R) n(R), wins if
 * it beats keeping the node as a leaf. Degenerate splits fall back to the
 * median, and below RT_BVH_MEDIAN_DEPTH every split is the median, so the
 * tree stays within RT_BVH_MAX_DEPTH for any input.
 *
 * The binary tree is then collapsed into the RT_BVH_WIDTH-wide hierarchy
 * traversal uses: each node takes a binary node's two children and keeps
 * opening the inner child of largest area until it has RT_BVH_WIDTH. */
#include <string.h>
#include "alloc_internal.h"
#include "bvh_internal.h"

#define RT_BVH_BINS 16
#define RT_BVH_LEAF_MIN 2  /* never split nodes this small */
#define RT_BVH_LEAF_MAX 8  /* never keep leaves larger */
#define RT_BVH_MEDIAN_DEPTH 32
/* cost of visiting a node relative to one primitive test */
#define RT_BVH_TRAVERSAL_COST ((rt_real)0.5)

/* A binary node, stored depth first: an inner node's left child follows it
 * and `index` names its right child; a leaf holds `count` > 0 primitives from
 * `index` on. The box is already rounded outwards to floats. */
typedef struct rt_bvh_bnode {
    float lo[3], hi[3];
    uint32_t index;
    uint32_t count;
} rt_bvh_bnode;

typedef struct rt_bvh_builder {
    rt_bvh *bvh;
    const rt_box *boxes;
    rt_vec3 *centroids;
    rt_bvh_bnode *nodes; /* the binary tree */
    size_t n_nodes;
    rt_cancel_fn cancel; /* asked once a node; may be NULL */
    void *cancel_ud;
    bool cancelled;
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

static void rt_bvh_leaf(rt_bvh_bnode *node, size_t begin, size_t end)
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
    rt_bvh_bnode *bn = &b->nodes[node];
    rt_box bounds = rt_box_empty();
    size_t i;
    for (i = begin; i < end; i++)
        bounds = rt_box_union(bounds, b->boxes[b->bvh->order[i]]);
    bn->lo[0] = rt_float_down(bounds.lo.x);
    bn->lo[1] = rt_float_down(bounds.lo.y);
    bn->lo[2] = rt_float_down(bounds.lo.z);
    bn->hi[0] = rt_float_up(bounds.hi.x);
    bn->hi[1] = rt_float_up(bounds.hi.y);
    bn->hi[2] = rt_float_up(bounds.hi.z);
    return bounds;
}

static void rt_bvh_build_node(rt_bvh_builder *b, size_t node, size_t begin, size_t end, int depth)
{
    rt_box bounds = rt_bvh_bound(b, node, begin, end);
    size_t split;
    /* a node costs O(end - begin): asking at every one keeps a cancel prompt */
    if (b->cancelled || (b->cancel && (b->cancelled = b->cancel(b->cancel_ud) != 0))) {
        rt_bvh_leaf(&b->nodes[node], begin, end);
        return;
    }
    split = rt_bvh_split(b, begin, end, bounds, depth);
    if (split == begin || split == end) {
        rt_bvh_leaf(&b->nodes[node], begin, end);
        return;
    }
    /* depth-first: the left child is the next node made */
    b->nodes[node].count = 0;
    b->n_nodes++;
    rt_bvh_build_node(b, node + 1, begin, split, depth + 1);
    b->nodes[node].index = (uint32_t)b->n_nodes;
    b->n_nodes++;
    rt_bvh_build_node(b, b->nodes[node].index, split, end, depth + 1);
}

static rt_real rt_bnode_area(const rt_bvh_bnode *n)
{
    rt_real x = (rt_real)n->hi[0] - (rt_real)n->lo[0], y = (rt_real)n->hi[1] - (rt_real)n->lo[1],
            z = (rt_real)n->hi[2] - (rt_real)n->lo[2];
    return x * y + y * z + z * x;
}

/* The binary nodes that become the children of the node made from binary
 * inner node `node`: its two children, then, while there is room, the inner
 * one of largest area (the first of equals) replaced by its two. Returns how
 * many (2 .. RT_BVH_WIDTH), in left-to-right order. */
static int rt_bvh_gather(const rt_bvh_builder *b, uint32_t node, uint32_t kids[RT_BVH_WIDTH])
{
    int n = 2, i, open;
    kids[0] = node + 1;
    kids[1] = b->nodes[node].index;
    while (n < RT_BVH_WIDTH) {
        rt_real best = -1;
        open = -1;
        for (i = 0; i < n; i++) {
            const rt_bvh_bnode *k = &b->nodes[kids[i]];
            rt_real area = k->count ? -1 : rt_bnode_area(k);
            if (area > best) {
                best = area;
                open = i;
            }
        }
        if (open < 0)
            break;
        for (i = n; i > open + 1; i--)
            kids[i] = kids[i - 1];
        kids[open + 1] = b->nodes[kids[open]].index;
        kids[open] = kids[open] + 1;
        n++;
    }
    return n;
}

/* Makes the hierarchy node `wide` from binary inner node `node` and,
 * depth first after it, the nodes of its inner children; with no nodes
 * array, only counts them. */
static void rt_bvh_collapse(rt_bvh_builder *b, uint32_t node, size_t wide)
{
    rt_bvh *bvh = b->bvh;
    rt_bvh_node *w = bvh->nodes ? &bvh->nodes[wide] : NULL;
    uint32_t kids[RT_BVH_WIDTH];
    int n = rt_bvh_gather(b, node, kids), i, axis;
    for (i = 0; i < RT_BVH_WIDTH; i++) {
        const rt_bvh_bnode *k = i < n ? &b->nodes[kids[i]] : NULL;
        uint32_t child = 0;
        if (k && !k->count) {
            child = (uint32_t)bvh->n_nodes++;
            rt_bvh_collapse(b, kids[i], child);
        } else if (k) {
            child = k->index;
        }
        if (!w)
            continue;
        for (axis = 0; axis < 3; axis++) {
            w->box[axis][i] = k ? k->lo[axis] : HUGE_VALF;
            w->box[3 + axis][i] = k ? k->hi[axis] : -HUGE_VALF;
        }
        w->child[i] = child;
        w->count[i] = k ? k->count : 0;
    }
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
                       bool single_leaf, rt_cancel_fn cancel, void *cancel_ud)
{
    rt_bvh_builder b;
    size_t i, cap = 2 * n - 1;
    rt_status st = RT_OK;
    memset(bvh, 0, sizeof *bvh);
    if (n == 0 || n > UINT32_MAX / 2)
        return RT_ERR_INVALID_ARGUMENT;
    bvh->n_prims = n;
    bvh->order = rt_mem_alloc(a, n * sizeof *bvh->order);
    if (!bvh->order) {
        rt_bvh_free(bvh, a);
        return RT_ERR_NO_MEMORY;
    }
    for (i = 0; i < n; i++)
        bvh->order[i] = (uint32_t)i;
    rt_bvh_set_guard(bvh, boxes, n);
    if (single_leaf)
        return RT_OK;
    b.bvh = bvh;
    b.boxes = boxes;
    b.cancel = cancel;
    b.cancel_ud = cancel_ud;
    b.cancelled = false;
    b.centroids = rt_mem_alloc(a, n * sizeof *b.centroids);
    b.nodes = rt_mem_alloc(a, cap * sizeof *b.nodes);
    if (b.centroids && b.nodes) {
        for (i = 0; i < n; i++)
            /* halves first: lo + hi overflows for boxes near the largest value */
            b.centroids[i] = rt_vec3_add(rt_vec3_scale(boxes[i].lo, (rt_real)0.5), rt_vec3_scale(boxes[i].hi, (rt_real)0.5));
        b.n_nodes = 1;
        rt_bvh_build_node(&b, 0, 0, n, 0);
        if (b.cancelled) {
            st = RT_ERR_CANCELLED;
        } else if (b.nodes[0].count) {
            bvh->n_nodes = 0; /* one leaf after all: the guard serves it */
        } else {
            /* count the nodes, then make them */
            bvh->n_nodes = 1;
            rt_bvh_collapse(&b, 0, 0);
            i = bvh->n_nodes;
            bvh->nodes = rt_mem_alloc(a, i * sizeof *bvh->nodes);
            bvh->n_nodes = 1;
            if (bvh->nodes)
                rt_bvh_collapse(&b, 0, 0);
            else
                st = RT_ERR_NO_MEMORY;
        }
    } else {
        st = RT_ERR_NO_MEMORY;
    }
    rt_mem_free(a, b.nodes, cap * sizeof *b.nodes);
    rt_mem_free(a, b.centroids, n * sizeof *b.centroids);
    if (st != RT_OK)
        rt_bvh_free(bvh, a);
    return st;
}

void rt_bvh_free(rt_bvh *bvh, const rt_allocator *a)
{
    rt_mem_free(a, bvh->nodes, bvh->n_nodes * sizeof *bvh->nodes);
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
    int axis;
    q->org[0] = q->o.x;
    q->org[1] = q->o.y;
    q->org[2] = q->o.z;
    q->inv[0] = rt_inverse(q->d.x);
    q->inv[1] = rt_inverse(q->d.y);
    q->inv[2] = rt_inverse(q->d.z);
    for (axis = 0; axis < 3; axis++) {
        bool neg = q->inv[axis] < 0;
        q->near[axis] = neg ? 3 + axis : axis;
        q->far[axis] = neg ? axis : 3 + axis;
    }
    q->has_inv = true;
}
