/* Building the bounding volume hierarchy: top-down binned SAH.
 *
 * Each node's primitives are sorted into BINS bins by centroid along
 * the axis where the centroids spread most; the split between bins that
 * minimises the surface area heuristic, area(L) n(L) + area(R) n(R), wins if
 * it beats keeping the node as a leaf. Degenerate splits fall back to the
 * median, and below MEDIAN_DEPTH every split is the median, so the
 * tree stays within RTI_BVH_MAX_DEPTH for any input.
 *
 * The binary tree is then collapsed into the RTI_BVH_WIDTH-wide hierarchy
 * traversal uses: each node takes a binary node's two children and keeps
 * opening the inner child of largest area until it has RTI_BVH_WIDTH. */
#include <string.h>
#include "alloc_internal.h"
#include "accel_internal.h"

#define BINS 16
#define LEAF_MIN 2  /* never split nodes this small */
#define LEAF_MAX 8  /* never keep leaves larger */
#define MEDIAN_DEPTH 32
/* cost of visiting a node relative to one primitive test */
#define TRAVERSAL_COST ((rt_real)0.5)

/* A binary node, stored depth first: an inner node's left child follows it
 * and `index` names its right child; a leaf holds `count` > 0 primitives from
 * `index` on. The box is already rounded outwards to floats. */
typedef struct bnode {
    float lo[3], hi[3];
    uint32_t index;
    uint32_t count;
} bnode;

/* A primitive as the build reads it: its box, the box's centre and its
 * index. The builder moves these, not indices into other arrays, so every
 * pass over a node's range reads memory in order. */
typedef struct prim {
    rti_box box;
    rt_vec3 centroid;
    uint32_t id;
    uint32_t bin; /* in the last binning of its range (the struct's padding) */
} prim;

typedef struct builder {
    rti_bvh *bvh;
    prim *prims; /* in the hierarchy's order as it is built */
    bnode *nodes; /* the binary tree */
    size_t n_nodes;
    rt_cancel_fn cancel; /* asked once a node; may be NULL */
    void *cancel_ud;
    bool cancelled;
} builder;

static rti_box box_empty(void)
{
    rti_box b;
    b.lo = rt_vec3_splat(RT_INFINITY);
    b.hi = rt_vec3_splat(-RT_INFINITY);
    return b;
}

static rti_box box_union(rti_box a, rti_box b)
{
    a.lo = rt_vec3_min(a.lo, b.lo);
    a.hi = rt_vec3_max(a.hi, b.hi);
    return a;
}

static rt_real box_area(rti_box b)
{
    rt_vec3 e = rt_vec3_sub(b.hi, b.lo);
    if (!(e.x >= 0))
        return 0;
    return e.x * e.y + e.y * e.z + e.z * e.x;
}

static rt_real axis_of(rt_vec3 v, int axis)
{
    return axis == 0 ? v.x : axis == 1 ? v.y : v.z;
}

static void prim_swap(prim *p, size_t i, size_t j)
{
    prim t = p[i];
    p[i] = p[j];
    p[j] = t;
}

/* Moves the prims[begin, end) with centroid below the k-th smallest
 * along axis in front of it (quickselect), so [begin, k) and [k, end) split
 * the range at its median. */
static void select_median(builder *b, size_t begin, size_t end, size_t k, int axis)
{
    prim *p = b->prims;
    while (end - begin > 1) {
        rt_real pivot = axis_of(p[begin + (end - begin) / 2].centroid, axis);
        size_t i = begin, j = end - 1;
        for (;;) {
            while (axis_of(p[i].centroid, axis) < pivot)
                i++;
            while (axis_of(p[j].centroid, axis) > pivot)
                j--;
            if (i >= j)
                break;
            prim_swap(p, i, j);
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

static void make_leaf(bnode *node, size_t begin, size_t end)
{
    node->index = (uint32_t)begin;
    node->count = (uint32_t)(end - begin);
}

/* Chooses where to split [begin, end), whose boxes are bounded by bounds and
 * centres by cbox: returns the split position, or begin to make a leaf. */
static size_t sah_split(builder *b, size_t begin, size_t end, rti_box bounds, rti_box cbox, int depth)
{
    prim *p = b->prims;
    size_t n = end - begin, i, count[BINS], left_n, mid;
    rti_box bin[BINS], right[BINS], acc;
    rt_real lo, extent, best_cost, scale;
    int axis = 0, best = -1, k;
    rt_vec3 e;
    if (n <= LEAF_MIN)
        return begin;
    e = rt_vec3_sub(cbox.hi, cbox.lo);
    axis = e.x >= e.y && e.x >= e.z ? 0 : e.y >= e.z ? 1 : 2;
    lo = axis_of(cbox.lo, axis);
    extent = axis_of(e, axis);
    if (!(extent > 0))
        return n <= LEAF_MAX ? begin : begin + n / 2; /* all centroids coincide */
    mid = begin + n / 2;
    if (depth >= MEDIAN_DEPTH) {
        select_median(b, begin, end, mid, axis);
        return mid;
    }
    scale = (rt_real)BINS / extent;
    for (k = 0; k < BINS; k++) {
        count[k] = 0;
        bin[k] = box_empty();
    }
    for (i = begin; i < end; i++) {
        rt_real c = (axis_of(p[i].centroid, axis) - lo) * scale;
        k = c >= BINS ? BINS - 1 : c > 0 ? (int)c : 0;
        p[i].bin = (uint32_t)k;
        count[k]++;
        bin[k] = box_union(bin[k], p[i].box);
    }
    acc = box_empty();
    for (k = BINS - 1; k > 0; k--) {
        acc = box_union(acc, bin[k]);
        right[k] = acc;
    }
    best_cost = (rt_real)n * box_area(bounds); /* a leaf, in units of one test */
    acc = box_empty();
    left_n = 0;
    for (k = 0; k < BINS - 1; k++) {
        size_t right_n;
        rt_real cost;
        acc = box_union(acc, bin[k]);
        left_n += count[k];
        right_n = n - left_n;
        if (left_n == 0 || right_n == 0)
            continue;
        cost = TRAVERSAL_COST * box_area(bounds) + (rt_real)left_n * box_area(acc) +
               (rt_real)right_n * box_area(right[k + 1]);
        if (cost < best_cost) {
            best_cost = cost;
            best = k;
        }
    }
    if (best < 0) {
        if (n <= LEAF_MAX)
            return begin;
        select_median(b, begin, end, mid, axis);
        return mid;
    }
    {
        size_t l = begin, r = end;
        while (l < r) {
            if (p[l].bin <= (uint32_t)best)
                l++;
            else
                prim_swap(p, l, --r);
        }
        return l;
    }
}

/* Sets the node's box to the bounds of prims[begin, end) and returns them;
 * the bounds of their centres go to *cbox. */
static rti_box bound(builder *b, size_t node, size_t begin, size_t end, rti_box *cbox)
{
    bnode *bn = &b->nodes[node];
    rti_box bounds = box_empty(), c = box_empty();
    size_t i;
    for (i = begin; i < end; i++) {
        bounds = box_union(bounds, b->prims[i].box);
        c.lo = rt_vec3_min(c.lo, b->prims[i].centroid);
        c.hi = rt_vec3_max(c.hi, b->prims[i].centroid);
    }
    *cbox = c;
    bn->lo[0] = rti_float_down(bounds.lo.x);
    bn->lo[1] = rti_float_down(bounds.lo.y);
    bn->lo[2] = rti_float_down(bounds.lo.z);
    bn->hi[0] = rti_float_up(bounds.hi.x);
    bn->hi[1] = rti_float_up(bounds.hi.y);
    bn->hi[2] = rti_float_up(bounds.hi.z);
    return bounds;
}

static void build_node(builder *b, size_t node, size_t begin, size_t end, int depth)
{
    rti_box cbox, bounds = bound(b, node, begin, end, &cbox);
    size_t split;
    /* a node costs O(end - begin): asking at every one keeps a cancel prompt */
    if (b->cancelled || (b->cancel && (b->cancelled = b->cancel(b->cancel_ud) != 0))) {
        make_leaf(&b->nodes[node], begin, end);
        return;
    }
    split = sah_split(b, begin, end, bounds, cbox, depth);
    if (split == begin || split == end) {
        make_leaf(&b->nodes[node], begin, end);
        return;
    }
    /* depth-first: the left child is the next node made */
    b->nodes[node].count = 0;
    b->n_nodes++;
    build_node(b, node + 1, begin, split, depth + 1);
    b->nodes[node].index = (uint32_t)b->n_nodes;
    b->n_nodes++;
    build_node(b, b->nodes[node].index, split, end, depth + 1);
}

static rt_real bnode_area(const bnode *n)
{
    rt_real x = (rt_real)n->hi[0] - (rt_real)n->lo[0], y = (rt_real)n->hi[1] - (rt_real)n->lo[1],
            z = (rt_real)n->hi[2] - (rt_real)n->lo[2];
    return x * y + y * z + z * x;
}

/* The binary nodes that become the children of the node made from binary
 * inner node `node`: its two children, then, while there is room, the inner
 * one of largest area (the first of equals) replaced by its two. Returns how
 * many (2 .. RTI_BVH_WIDTH), in left-to-right order. */
static int gather(const builder *b, uint32_t node, uint32_t kids[RTI_BVH_WIDTH])
{
    int n = 2, i, open;
    kids[0] = node + 1;
    kids[1] = b->nodes[node].index;
    while (n < RTI_BVH_WIDTH) {
        rt_real best = -1;
        open = -1;
        for (i = 0; i < n; i++) {
            const bnode *k = &b->nodes[kids[i]];
            rt_real area = k->count ? -1 : bnode_area(k);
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
static void collapse(builder *b, uint32_t node, size_t wide)
{
    rti_bvh *bvh = b->bvh;
    rti_bvh_node *w = bvh->nodes ? &bvh->nodes[wide] : NULL;
    uint32_t kids[RTI_BVH_WIDTH];
    int n = gather(b, node, kids), i, axis;
    for (i = 0; i < RTI_BVH_WIDTH; i++) {
        const bnode *k = i < n ? &b->nodes[kids[i]] : NULL;
        uint32_t child = 0;
        if (k && !k->count) {
            child = (uint32_t)bvh->n_nodes++;
            collapse(b, kids[i], child);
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
static void set_guard(rti_bvh *bvh, const rti_box *boxes, size_t n)
{
    rti_box u = box_empty();
    rt_real r;
    size_t i;
    for (i = 0; i < n; i++)
        u = box_union(u, boxes[i]);
    bvh->guard_center = rt_vec3_scale(rt_vec3_add(u.lo, u.hi), (rt_real)0.5);
    r = rt_vec3_length(rt_vec3_sub(u.hi, u.lo)) / 2;
    r = r * (1 + 16 * RT_REAL_EPSILON) + 16 * RT_REAL_EPSILON * rt_vec3_max_abs(bvh->guard_center);
    bvh->guard_r2 = r * r;
    bvh->float_boxes = rt_vec3_max_abs(u.lo) <= RTI_BOX_FLOAT_RANGE && rt_vec3_max_abs(u.hi) <= RTI_BOX_FLOAT_RANGE;
}

rt_status rti_bvh_build(rti_bvh *bvh, const rt_allocator *a, const rti_box *boxes, size_t n,
                       bool single_leaf, rt_cancel_fn cancel, void *cancel_ud)
{
    builder b;
    size_t i, cap = 2 * n - 1;
    rt_status st = RT_OK;
    memset(bvh, 0, sizeof *bvh);
    if (n == 0 || n > UINT32_MAX / 2)
        return RT_ERR_INVALID_ARGUMENT;
    bvh->n_prims = n;
    bvh->order = rti_mem_alloc(a, n * sizeof *bvh->order);
    if (!bvh->order) {
        rti_bvh_free(bvh, a);
        return RT_ERR_NO_MEMORY;
    }
    for (i = 0; i < n; i++)
        bvh->order[i] = (uint32_t)i;
    set_guard(bvh, boxes, n);
    if (single_leaf)
        return RT_OK;
    b.bvh = bvh;
    b.cancel = cancel;
    b.cancel_ud = cancel_ud;
    b.cancelled = false;
    b.prims = rti_mem_alloc(a, n * sizeof *b.prims);
    b.nodes = rti_mem_alloc(a, cap * sizeof *b.nodes);
    if (b.prims && b.nodes) {
        for (i = 0; i < n; i++) {
            b.prims[i].box = boxes[i];
            /* halves first: lo + hi overflows for boxes near the largest value */
            b.prims[i].centroid =
                rt_vec3_add(rt_vec3_scale(boxes[i].lo, (rt_real)0.5), rt_vec3_scale(boxes[i].hi, (rt_real)0.5));
            b.prims[i].id = (uint32_t)i;
        }
        b.n_nodes = 1;
        build_node(&b, 0, 0, n, 0);
        for (i = 0; i < n; i++)
            bvh->order[i] = b.prims[i].id;
        if (b.cancelled) {
            st = RT_ERR_CANCELLED;
        } else if (b.nodes[0].count) {
            bvh->n_nodes = 0; /* one leaf after all: the guard serves it */
        } else {
            /* count the nodes, then make them */
            bvh->n_nodes = 1;
            collapse(&b, 0, 0);
            i = bvh->n_nodes;
            bvh->nodes = rti_mem_alloc(a, i * sizeof *bvh->nodes);
            bvh->n_nodes = 1;
            if (bvh->nodes)
                collapse(&b, 0, 0);
            else
                st = RT_ERR_NO_MEMORY;
        }
    } else {
        st = RT_ERR_NO_MEMORY;
    }
    rti_mem_free(a, b.nodes, cap * sizeof *b.nodes);
    rti_mem_free(a, b.prims, n * sizeof *b.prims);
    if (st != RT_OK)
        rti_bvh_free(bvh, a);
    return st;
}

void rti_bvh_free(rti_bvh *bvh, const rt_allocator *a)
{
    rti_mem_free(a, bvh->nodes, bvh->n_nodes * sizeof *bvh->nodes);
    rti_mem_free(a, bvh->order, bvh->n_prims * sizeof *bvh->order);
    memset(bvh, 0, sizeof *bvh);
}
