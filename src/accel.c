/* The per-kind structures a commit builds, and the queries through them.
 *
 * Each bounded kind is searched through its hierarchy (a small kind's is
 * one leaf behind its guard sphere), then each unbounded kind in a loop. A
 * kind's leaf function tests a run of its shapes in order, shrinking
 * q->t_max with every closer hit: one call per leaf, never one per shape. */
#include <stddef.h>
#include <string.h>
#include "accel_internal.h"
#include "alloc_internal.h"

/* 1 / d, or the largest finite value of d's sign where that overflows (so a
 * slab test never multiplies 0 by infinity). */
static rt_real inverse(rt_real d)
{
    rt_real v = 1 / d;
    return rt_real_is_finite(v) ? v : rt_real_copysign(RT_REAL_MAX, d);
}

void rti_query_init(rti_query *q, const rt_ray *r, rt_real t_min, rt_real t_max, bool any)
{
    q->o = r->origin;
    q->d = r->direction;
    q->a = rt_vec3_dot(r->direction, r->direction);
    q->inv_a = 1 / q->a;
    q->t_min = t_min;
    q->t_max = t_max;
    q->any = any;
    q->kind = RT_SHAPE_KIND_COUNT;
    q->index = 0;
    q->part = 0;
    q->has_inv = false;
}

/* Whether the float box test may serve the ray (slab_entry): t_min >= 0,
 * |o| <= 2^64 on every axis, and each inverse an overflow (d's component
 * 0, an infinity in float) or between 2^-60 and 2^60 in magnitude. */
static bool float_serves(const rti_query *q)
{
    int axis;
    if (!(q->t_min >= 0))
        return false;
    for (axis = 0; axis < 3; axis++) {
        rt_real o = rt_real_fabs(q->org[axis]), i = rt_real_fabs(q->inv[axis]);
        if (!(o <= RTI_BOX_FLOAT_RANGE) ||
            (i != RT_REAL_MAX && !(i >= 1 / RTI_INV_FLOAT_RANGE && i <= RTI_INV_FLOAT_RANGE)))
            return false;
    }
    return true;
}

/* The float box test's ray where it serves (box_float): o and inv as
 * floats (an overflowed inverse as an infinity), t_min rounded down
 * (traverse rounds t_max up itself, as it shrinks), and the pad, 4 (2^-24
 * max |o inv| + 2^-64) over the finite inverses: at least 3.99 times every
 * axis's P even rounded. */
static void query_init_float(rti_query *q)
{
    rt_real m = 0;
    int axis;
    q->box_float = float_serves(q);
    if (!q->box_float)
        return;
    for (axis = 0; axis < 3; axis++) {
        rt_real o = q->org[axis], inv = q->inv[axis], oi = rt_real_fabs(o * inv);
        bool flat = rt_real_fabs(inv) == RT_REAL_MAX;
        q->forg[axis] = (float)o;
        q->finv[axis] = flat ? (inv < 0 ? -HUGE_VALF : HUGE_VALF) : (float)inv;
        m = !flat && oi > m ? oi : m;
    }
    q->fpad = (float)(4 * ((rt_real)0x1p-24 * m + (rt_real)0x1p-64));
    q->ft_min = rti_float_down(q->t_min);
}

/* Fills q->org, q->inv, q->near and q->far for box tests. */
static void query_init_inv(rti_query *q)
{
    int axis;
    q->org[0] = q->o.x;
    q->org[1] = q->o.y;
    q->org[2] = q->o.z;
    q->inv[0] = inverse(q->d.x);
    q->inv[1] = inverse(q->d.y);
    q->inv[2] = inverse(q->d.z);
    for (axis = 0; axis < 3; axis++) {
        int neg = q->inv[axis] < 0;
        q->near[axis] = axis + 3 * neg;
        q->far[axis] = axis + 3 * !neg;
    }
    query_init_float(q);
    q->has_inv = true;
}

/* ---- building ---- */

/* The kind's n shapes packed in leaf order: shape order[i] at position i
 * (shape i where order is NULL). */
static rt_status pack_all(rti_kind_accel *k, const rti_shape_class *c, const rt_allocator *a, const char *shapes,
                          size_t n, const uint32_t *order)
{
    size_t i;
    k->packed = rti_mem_alloc(a, n * c->packed_size);
    if (!k->packed)
        return RT_ERR_NO_MEMORY;
    k->count = n;
    for (i = 0; i < n; i++)
        c->pack((char *)k->packed + i * c->packed_size, shapes + (order ? order[i] : i) * c->size);
    return RT_OK;
}

/* The hierarchy (or single leaf) of one bounded kind over its boxes. */
static rt_status build_bounded(rti_kind_accel *k, const rti_shape_class *c, const rt_allocator *a,
                               const char *shapes, size_t n, const rti_accel_request *req)
{
    rti_box *boxes = rti_mem_alloc(a, n * sizeof *boxes);
    rt_status st;
    size_t i;
    if (!boxes)
        return RT_ERR_NO_MEMORY;
    for (i = 0; i < n; i++)
        boxes[i] = c->box(shapes + i * c->size);
    st = rti_bvh_build(&k->bvh, a, boxes, n, n < req->bvh_min, req->cancel, req->cancel_ud);
    rti_mem_free(a, boxes, n * sizeof *boxes);
    return st != RT_OK ? st : pack_all(k, c, a, shapes, n, k->bvh.order);
}

rt_status rti_accel_build(rti_accel *acc, const rt_allocator *a, const void *const shapes[RT_SHAPE_KIND_COUNT],
                          const size_t count[RT_SHAPE_KIND_COUNT], const rti_accel_request *req)
{
    rt_status st = RT_OK;
    int pass, k;
    memset(acc, 0, sizeof *acc);
    for (pass = 0; pass < 2; pass++) /* the bounded kinds, then the unbounded */
        for (k = 0; k < RT_SHAPE_KIND_COUNT && st == RT_OK; k++) {
            const rti_shape_class *c = rti_shape_classes[k];
            if (count[k] == 0 || c->bounded != (pass == 0))
                continue;
            acc->kinds[k].cls = c;
            acc->kinds[k].kind = (rt_shape_kind)k;
            st = c->bounded ? build_bounded(&acc->kinds[k], c, a, shapes[k], count[k], req)
                            : pack_all(&acc->kinds[k], c, a, shapes[k], count[k], NULL);
            acc->order[acc->n_order++] = (unsigned char)k;
        }
    if (st != RT_OK)
        rti_accel_free(acc, a);
    return st;
}

void rti_accel_free(rti_accel *acc, const rt_allocator *a)
{
    int k;
    for (k = 0; k < RT_SHAPE_KIND_COUNT; k++) {
        rti_mem_free(a, acc->kinds[k].packed, acc->kinds[k].count * rti_shape_classes[k]->packed_size);
        rti_bvh_free(&acc->kinds[k].bvh, a);
    }
    memset(acc, 0, sizeof *acc);
}

/* ---- box tests ---- */

/* Tests the ray against the node's child boxes within (t_min, t_max):
 * entry[i] is where it enters child i's box, or RT_INFINITY if it misses it
 * (a box entered only at infinity holds no hit either). Slab by slab, x then
 * y then z, t_near grows to each slab's near plane and t_far shrinks to its
 * far one, widened by a few ulps so rounding cannot cut a shape off (so an
 * inverted box gives t_near > t_far). An inverted box is always missed;
 * with finite inverses no slab gives NaN, and a ray lying in a slab's plane
 * counts as inside it. One child a lane: the loop is one vector of four. */
RTI_INLINE void node_hit(const rti_bvh_node *n, const rti_query *q, rt_real entry[RTI_BVH_WIDTH])
{
    static const rt_real widen = 1 + 4 * RT_REAL_EPSILON;
    const float *nx = n->box[q->near[0]], *ny = n->box[q->near[1]], *nz = n->box[q->near[2]];
    const float *fx = n->box[q->far[0]], *fy = n->box[q->far[1]], *fz = n->box[q->far[2]];
    rt_real ox = q->org[0], oy = q->org[1], oz = q->org[2], ix = q->inv[0], iy = q->inv[1], iz = q->inv[2];
    rt_real t_min = q->t_min, t_max = q->t_max;
    int i;
    RTI_SIMD
    for (i = 0; i < RTI_BVH_WIDTH; i++) {
        rt_real t_near = t_min, t_far = t_max, t0, t1;
        t0 = ((rt_real)nx[i] - ox) * ix, t1 = ((rt_real)fx[i] - ox) * ix * widen;
        t_near = t0 > t_near ? t0 : t_near;
        t_far = t1 < t_far ? t1 : t_far;
        t0 = ((rt_real)ny[i] - oy) * iy, t1 = ((rt_real)fy[i] - oy) * iy * widen;
        t_near = t0 > t_near ? t0 : t_near;
        t_far = t1 < t_far ? t1 : t_far;
        t0 = ((rt_real)nz[i] - oz) * iz, t1 = ((rt_real)fz[i] - oz) * iz * widen;
        t_near = t0 > t_near ? t0 : t_near;
        t_far = t1 < t_far ? t1 : t_far;
        entry[i] = t_near <= t_far ? t_near : RT_INFINITY;
    }
}

/* A ray as the float box test reads it. */
typedef struct float_ray {
    float ox, oy, oz, ix, iy, iz, t_min, t_max, pad;
} float_ray;

/* The ray as node_hit_float reads it: a copy in traverse's own variables,
 * which leaf calls cannot change, so it stays in registers. */
typedef struct box_ray {
    size_t near[3], far[3]; /* byte offsets of rows of rti_bvh_node.box */
    float_ray f;
} box_ray;

/* Row `offset` bytes into node n. */
RTI_INLINE const float *box_row(const rti_bvh_node *n, size_t offset)
{
    return (const float *)(const void *)((const char *)n + offset);
}

/* Where the ray enters the box with entry planes nx, ny, nz and exit
 * planes fx, fy, fz, or +inf if it misses it: the slab test in float,
 * whatever rt_real is, for rays with t_min >= 0. For a slab plane b (a
 * float) the exact distance is T = (b - o) inv; the test computes t =
 * fl(fl(b - o') inv') from o' and inv', o and inv rounded to float. With u = 2^-24, o' = o (1 +
 * a) + z and inv' = inv (1 + e) (|a|, |e| <= u, |z| <= 2^-126, a flush to
 * zero included), and the subtraction and product rounding by (1 + d) each
 * and flushing at most 2^-126 more:
 *   t = T (1 + h) + E',  |h| <= g3 = 3u / (1 - 3u),
 *   |E'| <= E = u |o inv| (1 + g3) + 2^-64    (as |inv| <= 2^60),
 * so T lies in [L(t), U(t)] with L(t) = t - c |t| - P, U(t) = t + c |t| + P,
 * c = g3 / (1 - g3) < 3.01u, P = E / (1 - g3). L and U grow with t, so they
 * bound the largest entry and smallest exit over the axes as well as each
 * one: the pad is applied once, to those, with p >= 3.99 max(P over the
 * axes). The entry starts from t_min >= 0, so it is >= 0 and L is fl(fl(t
 * (1 - 8u)) - p): its two roundings and flushes cost at most 2.01u |t| + u p
 * + 2^-124, within the margins 8u - c and p - P. The exit is fl(fl(t (1 +
 * 8u)) + p), which bounds U(t) the same way for t >= 0; for t < 0 a box the
 * exact test meets has exact exit >= 0, so |t| <= P / (1 - c), and the
 * result is still >= 2.9 P, above the exact exit. t_min rounds down and
 * t_max up to floats. So every box the exact test meets is met, and every
 * entry is at most the exact one; the margin of about 5u |t| exceeds the
 * rt_real test's own rounding (4 RT_REAL_EPSILON), so it also meets every
 * box that test meets. A component of d that is 0 has an infinite inverse:
 * (b - o') is 0 (o rounded onto the plane: NaN, which the max and min below
 * pass over, so the ray counts as inside that slab) or has the sign of (b -
 * o) (rounding is monotonic), giving the infinity of the exact limit. No
 * product overflows: |b - o'| <= 2^65, |inv'| <= 2^60. An inverted box gives
 * entry +inf, exit -inf, and is missed. */
RTI_INLINE float slab_entry(float nx, float ny, float nz, float fx, float fy, float fz, const float_ray *r)
{
    const float below = 1 - 0x1p-21f, above = 1 + 0x1p-21f;
    float t_near = r->t_min, t_far = r->t_max, t0, t1;
    t0 = (nx - r->ox) * r->ix, t1 = (fx - r->ox) * r->ix;
    t_near = t0 > t_near ? t0 : t_near;
    t_far = t1 < t_far ? t1 : t_far;
    t0 = (ny - r->oy) * r->iy, t1 = (fy - r->oy) * r->iy;
    t_near = t0 > t_near ? t0 : t_near;
    t_far = t1 < t_far ? t1 : t_far;
    t0 = (nz - r->oz) * r->iz, t1 = (fz - r->oz) * r->iz;
    t_near = t0 > t_near ? t0 : t_near;
    t_far = t1 < t_far ? t1 : t_far;
    t_near = t_near * below - r->pad;
    t_far = t_far * above + r->pad;
    return t_near <= t_far ? t_near : HUGE_VALF;
}

/* The float test of the ray against the node's children: entry[i] for child
 * i as slab_entry gives it, one child a lane. */
RTI_INLINE void node_hit_float(const rti_bvh_node *n, const box_ray *r, float entry[RTI_BVH_WIDTH])
{
    const float *nx = box_row(n, r->near[0]), *ny = box_row(n, r->near[1]), *nz = box_row(n, r->near[2]);
    const float *fx = box_row(n, r->far[0]), *fy = box_row(n, r->far[1]), *fz = box_row(n, r->far[2]);
    float_ray f = r->f;
    int i;
    RTI_SIMD
    for (i = 0; i < RTI_BVH_WIDTH; i++)
        entry[i] = slab_entry(nx[i], ny[i], nz[i], fx[i], fy[i], fz[i], &f);
}

/* The guard test, in steps that one ray and the lanes share: o + t d (a =
 * d.d, inv_a = 1 / a) may meet the guard sphere (centre, r2) of a single
 * leaf within (t_min, t_max) only if its line meets the sphere; then, for
 * t_min >= 0, unless it starts outside moving away (no root needed), else
 * if a root lies in the interval. */
RTI_INLINE rti_quadric guard_setup(const rti_bvh *bvh, rt_vec3 o, rt_vec3 d, rt_real a, rt_real inv_a)
{
    return rti_quadric_setup(rt_vec3_sub(o, bvh->guard_center), d, a, inv_a, bvh->guard_r2);
}

/* For a line that meets the sphere and t_min >= 0: it is ahead, or the ray
 * starts inside. */
RTI_INLINE bool guard_ahead(const rti_bvh *bvh, const rti_quadric *qd)
{
    return (qd->b > 0) | (qd->ff <= bvh->guard_r2);
}

RTI_INLINE bool guard_within(const rti_quadric *qd, rt_real t_min, rt_real t_max)
{
    rti_roots r = rti_quadric_solve(qd);
    return r.ok & (r.hi >= t_min) & (r.lo <= t_max);
}

/* The guard test of a single ray, taking the roots only when it must. */
static bool guard_hit(const rti_bvh *bvh, const rti_query *q)
{
    rti_quadric qd = guard_setup(bvh, q->o, q->d, q->a, q->inv_a);
    if (!(qd.disc >= 0))
        return false;
    return q->t_min >= 0 ? guard_ahead(bvh, &qd) : guard_within(&qd, q->t_min, q->t_max);
}

/* ---- queries ---- */

/* The children of node that the ray meets, as entry distances (+inf for
 * a miss), by the float test where it serves, else the rt_real one with
 * its entries rounded down to floats (one beyond float's range to
 * FLT_MAX, still a hit). */
RTI_INLINE void children_hit(const rti_bvh_node *node, const rti_query *q, const box_ray *r, bool fast,
                             float entry[RTI_BVH_WIDTH])
{
    int i;
    if (fast) {
        node_hit_float(node, r, entry);
    } else {
        rt_real dist[RTI_BVH_WIDTH];
        node_hit(node, q, dist);
        for (i = 0; i < RTI_BVH_WIDTH; i++)
            entry[i] = dist[i] < RT_INFINITY ? rti_float_down(dist[i]) : HUGE_VALF;
    }
}

/* Ordered traversal: of a node's children hit, the nearest is visited next
 * and the others stay on the stack with their entry distances, to be skipped
 * if a hit found meanwhile is closer. */
RTI_LANES static void traverse(const rti_kind_accel *k, rti_query *q)
{
    typedef struct entry {
        uint32_t child, count; /* as in rti_bvh_node */
        float entry, unused; /* 16 bytes: entries never straddle a cache line */
    } entry;
    entry stack[(RTI_BVH_WIDTH - 1) * RTI_BVH_MAX_DEPTH + 1], cur;
    const rti_bvh_node *node0 = k->bvh.nodes;
    uint64_t boxes = 0, tests = 0;
    box_ray r;
    int sp = 0, axis;
    bool fast;
    if (!q->has_inv)
        query_init_inv(q);
    fast = q->box_float & k->bvh.float_boxes;
    for (axis = 0; axis < 3; axis++) {
        r.near[axis] = offsetof(rti_bvh_node, box) + (size_t)q->near[axis] * sizeof node0->box[0];
        r.far[axis] = offsetof(rti_bvh_node, box) + (size_t)q->far[axis] * sizeof node0->box[0];
    }
    r.f.ox = q->forg[0], r.f.oy = q->forg[1], r.f.oz = q->forg[2];
    r.f.ix = q->finv[0], r.f.iy = q->finv[1], r.f.iz = q->finv[2];
    r.f.pad = q->fpad;
    r.f.t_min = q->ft_min;
    r.f.t_max = rti_float_up(q->t_max); /* an earlier kind may have shrunk it */
    cur.child = 0;
    cur.count = 0;
    for (;;) {
        if (cur.count) {
            int hits = k->cls->leaf(k->packed, q, cur.child, cur.count);
            tests += cur.count;
            q->hits += hits;
            if (hits && q->any)
                break;
            if (hits)
                r.f.t_max = rti_float_up(q->t_max);
        } else {
            const rti_bvh_node *node = &node0[cur.child];
            float dist[RTI_BVH_WIDTH];
            int base = sp, i, j;
            children_hit(node, q, &r, fast, dist);
            boxes += RTI_BVH_WIDTH;
            /* push the children hit, kept sorted nearest on top (equal
             * entries in child order), and take the top one */
            for (i = 0; i < RTI_BVH_WIDTH; i++) {
                if (!(dist[i] < HUGE_VALF))
                    continue;
                /* stack[0 .. sp) is always written; cppcheck cannot follow sp */
                /* cppcheck-suppress uninitvar */
                for (j = sp; j > base && stack[j - 1].entry <= dist[i]; j--)
                    stack[j] = stack[j - 1];
                stack[j].child = node->child[i];
                stack[j].count = node->count[i];
                stack[j].entry = dist[i];
                sp++;
            }
            if (sp > base) {
                cur = stack[--sp];
                continue;
            }
        }
        while (sp > 0 && stack[sp - 1].entry > q->t_max)
            sp--;
        if (sp == 0)
            break;
        cur = stack[--sp];
    }
    q->boxes += boxes;
    q->tests += tests;
}

/* One bounded kind: a single leaf behind its guard sphere, or the hierarchy. */
static void search_bounded(const rti_kind_accel *k, rti_query *q)
{
    if (k->bvh.n_nodes == 0) {
        q->boxes = 1;
        if (guard_hit(&k->bvh, q)) {
            q->tests = k->count;
            q->hits = k->cls->leaf(k->packed, q, 0, (uint32_t)k->count);
        }
    } else {
        traverse(k, q);
    }
}

/* One unbounded kind: all its shapes in one run (an any-hit search counts
 * those up to the hit). */
static void search_unbounded(const rti_kind_accel *k, rti_query *q)
{
    q->hits = k->cls->leaf(k->packed, q, 0, (uint32_t)k->count);
    q->tests = q->any && q->hits ? (uint64_t)q->index + 1 : k->count;
}

bool rti_accel_query(const rti_accel *acc, rti_query *q, rt_render_stats *stats)
{
    bool found = false;
    int i;
    for (i = 0; i < acc->n_order; i++) {
        const rti_kind_accel *k = &acc->kinds[acc->order[i]];
        q->boxes = q->tests = 0;
        q->hits = 0;
        if (k->cls->bounded)
            search_bounded(k, q);
        else
            search_unbounded(k, q);
        if (stats) {
            stats->nodes_visited += q->boxes;
            stats->tests[k->kind] += q->tests;
            stats->hits[k->kind] += (uint64_t)q->hits;
        }
        if (q->hits == 0)
            continue;
        q->kind = k->kind;
        found = true;
        if (q->any)
            return true;
    }
    return found;
}

/* ---- batches ---- */

/* Sets b->groups from b->n and the rays past n to an empty interval. */
static void batch_pad(rti_batch *b)
{
    size_t i;
    b->groups = (b->n + RTI_BATCH_LANES - 1) / RTI_BATCH_LANES;
    for (i = b->n; i < RTI_BATCH_LANES * b->groups; i++) {
        b->ox[i] = b->oy[i] = b->oz[i] = b->dy[i] = b->dz[i] = 0;
        b->dx[i] = b->a[i] = b->inv_a[i] = 1;
        b->t_min[i] = b->t_max[i] = 0; /* an empty interval */
        b->index[i] = b->hits[i] = 0;
        b->part[i] = 0;
        b->active[i] = b->found[i] = b->kind[i] = 0;
    }
}

static rt_vec3 batch_origin(const rti_batch *b, size_t i)
{
    return rt_vec3_make(b->ox[i], b->oy[i], b->oz[i]);
}

static rt_vec3 batch_direction(const rti_batch *b, size_t i)
{
    return rt_vec3_make(b->dx[i], b->dy[i], b->dz[i]);
}

/* Ray i of the batch as a single query, its nearest hit so far included. */
static void batch_query(const rti_batch *b, size_t i, rti_query *q)
{
    rt_ray r = rt_ray_make(batch_origin(b, i), batch_direction(b, i));
    rti_query_init(q, &r, b->t_min[i], b->t_max[i], b->any);
    q->index = b->index[i];
    q->part = b->part[i];
}

/* What a single query found, back into ray i of the batch. */
static void batch_update(rti_batch *b, size_t i, const rti_query *q)
{
    b->t_max[i] = q->t_max;
    b->index[i] = q->index;
    b->part[i] = q->part;
    b->hits[i] = (uint32_t)q->hits;
}

/* The guard test for every lane (the arrays of rti_batch as restrict
 * parameters, so the loop can be vectorised): lanes that miss it become
 * inactive; the number still active. */
RTI_LANES static uint32_t guard_lanes(const rti_bvh *bvh, size_t lanes, const rt_real *restrict ox,
                                  const rt_real *restrict oy, const rt_real *restrict oz, const rt_real *restrict dx,
                                  const rt_real *restrict dy, const rt_real *restrict dz, const rt_real *restrict a,
                                  const rt_real *restrict inv_a, const rt_real *restrict t_min,
                                  const rt_real *restrict t_max, uint32_t *restrict active)
{
    uint32_t m = 0;
    size_t i;
    RTI_SIMD_SUM_M
    for (i = 0; i < lanes; i++) {
        rti_quadric qd = guard_setup(bvh, rt_vec3_make(ox[i], oy[i], oz[i]), rt_vec3_make(dx[i], dy[i], dz[i]), a[i],
                                     inv_a[i]);
        bool forward = t_min[i] >= 0, ahead = guard_ahead(bvh, &qd), within = guard_within(&qd, t_min[i], t_max[i]);
        bool pass = (qd.disc >= 0) & ((forward & ahead) | (!forward & within));
        active[i] = pass & (active[i] != 0);
        m += active[i];
    }
    return m;
}

static uint64_t active_count(const rti_batch *b)
{
    uint64_t n = 0;
    size_t i;
    for (i = 0; i < b->n; i++)
        n += b->active[i] != 0;
    return n;
}

/* ---- packets ---- */

/* Rays a packet traverses the hierarchy with: two groups of
 * RTI_BATCH_LANES (lane_bit has one entry a lane). */
#define PACKET 8

/* A packet's rays as the float box test reads them, lane by lane, as
 * query_init_float makes them for one ray. */
typedef struct packet {
    float ox[PACKET], oy[PACKET], oz[PACKET], ix[PACKET], iy[PACKET], iz[PACKET];
    float pad[PACKET], t_min[PACKET], t_max[PACKET];
    int near[3], far[3]; /* the box rows every lane enters and leaves by */
    bool signs;          /* near and far are set */
} packet;

/* The lowest bit set in a 4-bit mask. */
static const unsigned char lowest_bit[16] = {0, 0, 1, 0, 2, 0, 1, 0, 3, 0, 1, 0, 2, 0, 1, 0};

/* The first lane of a mask that is not 0. */
static int first_lane(uint32_t mask)
{
    return mask & 15 ? lowest_bit[mask & 15] : 4 + lowest_bit[mask >> 4 & 15];
}

/* The lanes of mask (bits of PACKET lanes), counted. */
static int bit_count(uint32_t mask)
{
    int n = 0;
    for (; mask; mask &= mask - 1)
        n++;
    return n;
}

/* The bit of each lane in a packet's masks. */
static const uint32_t lane_bit[PACKET] = {1, 2, 4, 8, 16, 32, 64, 128};

/* All ones where b holds, else 0: arithmetic, not a branch, so that gcc
 * vectorises the loops below for SSE2 too. */
RTI_INLINE uint32_t lane_mask(int b)
{
    return 0u - (uint32_t)(b != 0);
}

/* The node's children against the lanes of the packet in mask: entry[c][i]
 * where lane i enters child c's box, +inf where it misses or is not in mask;
 * per lane, slab_entry's test (the lanes share their directions' signs,
 * so the near and far planes are the packet's). met[c] is the mask of the
 * lanes that meet child c. */
RTI_LANES static void packet_node(const rti_bvh_node *restrict node, const packet *restrict p, uint32_t mask,
                                  float (*restrict entry)[PACKET], uint32_t *restrict met)
{
    int c, i;
    for (c = 0; c < RTI_BVH_WIDTH; c++) {
        float nx = node->box[p->near[0]][c], ny = node->box[p->near[1]][c], nz = node->box[p->near[2]][c];
        float fx = node->box[p->far[0]][c], fy = node->box[p->far[1]][c], fz = node->box[p->far[2]][c];
        uint32_t m = 0;
        RTI_SIMD_OR_M
        for (i = 0; i < PACKET; i++) {
            float_ray r;
            float e;
            uint32_t in;
            r.ox = p->ox[i], r.oy = p->oy[i], r.oz = p->oz[i];
            r.ix = p->ix[i], r.iy = p->iy[i], r.iz = p->iz[i];
            r.t_min = p->t_min[i], r.t_max = p->t_max[i], r.pad = p->pad[i];
            e = slab_entry(nx, ny, nz, fx, fy, fz, &r);
            in = lane_mask(e < HUGE_VALF) & mask & lane_bit[i];
            entry[c][i] = in ? e : HUGE_VALF;
            m |= in;
        }
        met[c] = m;
    }
}

/* The lanes whose t_max reaches their entry. */
RTI_LANES static uint32_t packet_reach(const packet *restrict p, const float *restrict entry)
{
    uint32_t m = 0;
    int i;
    RTI_SIMD_OR_M
    for (i = 0; i < PACKET; i++)
        m |= lane_mask(p->t_max[i] >= entry[i]) & lane_bit[i];
    return m;
}

/* Sets up lane i of the packet from q, ray j of the batch prepared for box
 * tests; false (and the lane empty) if the float box test cannot serve it
 * or its direction's signs are not the packet's (the first lane's). */
static bool packet_lane(packet *p, int i, const rti_query *q)
{
    bool served = q->box_float;
    int axis;
    if (served) {
        if (!p->signs)
            for (axis = 0; axis < 3; axis++) {
                p->near[axis] = q->near[axis];
                p->far[axis] = q->far[axis];
            }
        p->signs = true;
        for (axis = 0; axis < 3; axis++)
            served &= q->near[axis] == p->near[axis];
    }
    p->ox[i] = q->forg[0], p->oy[i] = q->forg[1], p->oz[i] = q->forg[2];
    p->ix[i] = q->finv[0], p->iy[i] = q->finv[1], p->iz[i] = q->finv[2];
    p->pad[i] = q->fpad;
    p->t_min[i] = q->ft_min;
    p->t_max[i] = served ? rti_float_up(q->t_max) : -HUGE_VALF;
    return served;
}

/* Rays first .. first + n - 1 of the batch (n a whole number of groups, at
 * most PACKET) through kind k's hierarchy together: a node's children are
 * tested for every lane, a child is visited with the lanes that meet it
 * (nearest child first, by its nearest lane), and a leaf is the kind's
 * batch leaf over those lanes. A ray the float box test cannot serve is
 * searched alone. The result is each ray's own search's; with stats the
 * boxes and shapes tested are added to *boxes and *tests (a lane each). */
static void packet_search(const rti_kind_accel *k, rti_batch *b, size_t first, size_t n, bool stats,
                          uint64_t *boxes, uint64_t *tests)
{
    /* a child to visit with its lanes and their entries; the stack is kept
     * sorted by the entry of each one's first lane */
    typedef struct entry {
        uint32_t child, count, mask;
        float entry[PACKET];
    } entry;
    entry stack[(RTI_BVH_WIDTH - 1) * RTI_BVH_MAX_DEPTH + 1], cur;
    const rti_bvh_node *nodes = k->bvh.nodes;
    uint32_t act[PACKET], before[PACKET], alive = 0;
    rti_batch view = *b;
    packet p;
    int sp = 0, i, c;
    p.signs = false;
    for (i = 0; i < PACKET; i++) {
        size_t j = first + (size_t)i;
        if ((size_t)i >= n || !b->active[j]) {
            p.ox[i] = p.oy[i] = p.oz[i] = p.pad[i] = p.t_min[i] = 0;
            p.ix[i] = p.iy[i] = p.iz[i] = 1;
            p.t_max[i] = -HUGE_VALF;
        } else {
            rti_query q;
            batch_query(b, j, &q);
            query_init_inv(&q);
            if (packet_lane(&p, i, &q)) {
                alive |= lane_bit[i];
                continue;
            }
            q.boxes = q.tests = 0;
            q.hits = 0;
            traverse(k, &q);
            batch_update(b, j, &q);
            *boxes += q.boxes;
            *tests += q.tests;
        }
    }
    view.ox += first, view.oy += first, view.oz += first;
    view.dx += first, view.dy += first, view.dz += first;
    view.a += first, view.inv_a += first, view.t_min += first, view.t_max += first;
    view.index += first, view.hits += first, view.part += first;
    view.active = act;
    view.n = n;
    view.groups = n / RTI_BATCH_LANES;
    cur.child = cur.count = 0;
    cur.mask = alive;
    while (alive) {
        if (cur.count) {
            for (i = 0; i < (int)n; i++) {
                act[i] = (cur.mask & lane_bit[i]) != 0;
                before[i] = view.hits[i];
            }
            k->cls->leaf_batch(k->packed, &view, cur.child, cur.count);
            if (stats)
                *tests += (uint64_t)cur.count * (uint64_t)bit_count(cur.mask);
            for (i = 0; i < (int)n; i++)
                if (view.hits[i] != before[i]) {
                    p.t_max[i] = rti_float_up(view.t_max[i]);
                    alive &= b->any ? ~lane_bit[i] : ~0u;
                }
        } else {
            const rti_bvh_node *node = &nodes[cur.child];
            float dist[RTI_BVH_WIDTH][PACKET];
            uint32_t met[RTI_BVH_WIDTH];
            int base = sp, j;
            if (stats)
                *boxes += (uint64_t)RTI_BVH_WIDTH * (uint64_t)bit_count(cur.mask);
            packet_node(node, &p, cur.mask, dist, met);
            for (c = 0; c < RTI_BVH_WIDTH; c++) {
                entry *e = &stack[sp];
                uint32_t m = met[c];
                float key;
                if (!m)
                    continue;
                e->child = node->child[c];
                e->count = node->count[c];
                e->mask = m;
                memcpy(e->entry, dist[c], sizeof e->entry);
                key = e->entry[first_lane(m)];
                /* nearest on top, equal keys in child order */
                /* cppcheck-suppress uninitvar */
                for (j = sp; j > base && stack[j - 1].entry[first_lane(stack[j - 1].mask)] <= key; j--) {
                    entry t = stack[j];
                    stack[j] = stack[j - 1];
                    stack[j - 1] = t;
                }
                sp++;
            }
        }
        /* the next entry with a lane that is still searching and may have
         * a hit in it */
        for (;;) {
            if (sp == 0)
                return;
            cur = stack[--sp];
            cur.mask &= packet_reach(&p, cur.entry) & alive;
            if (cur.mask)
                break;
        }
    }
}

/* One kind for every active ray of the batch. A single leaf whose batch
 * leaf is about as cheap as the guard (leaf_batch_unguarded) tests all of
 * them against all its shapes, with no guard (the loop does every lane
 * whatever the guard says); another is tested ray by ray, behind its guard;
 * a hierarchy is searched by packets where the batch is coherent and the
 * kind has a batch leaf, else ray by ray. With stats, counts go to *boxes
 * and *tests. */
static void batch_kind(const rti_kind_accel *k, rti_batch *b, bool stats, uint64_t *boxes, uint64_t *tests)
{
    const rti_shape_class *c = k->cls;
    bool tree = c->bounded && k->bvh.n_nodes > 0;
    size_t i;
    if (c->leaf_batch && tree && b->coherent && k->bvh.float_boxes) {
        for (i = 0; i < RTI_BATCH_LANES * b->groups; i += PACKET) {
            size_t n = RTI_BATCH_LANES * b->groups - i;
            packet_search(k, b, i, n < PACKET ? n : PACKET, stats, boxes, tests);
        }
        return;
    }
    if (c->leaf_batch && c->leaf_batch_unguarded && !tree) {
        if (stats)
            *tests += active_count(b) * k->count;
        c->leaf_batch(k->packed, b, 0, (uint32_t)k->count);
        return;
    }
    if (c->bounded && !tree) {
        uint32_t through;
        if (stats)
            *boxes += active_count(b);
        through = guard_lanes(&k->bvh, RTI_BATCH_LANES * b->groups, b->ox, b->oy, b->oz, b->dx, b->dy, b->dz, b->a,
                              b->inv_a, b->t_min, b->t_max, b->active);
        /* where the guard lets a third of the lanes or more through, the
         * batch leaf over all of them is the cheaper (the lanes it stopped
         * stay inactive, so the results are the same) */
        if (c->leaf_batch && 3 * (size_t)through >= RTI_BATCH_LANES * b->groups) {
            if (stats)
                *tests += (uint64_t)through * k->count;
            c->leaf_batch(k->packed, b, 0, (uint32_t)k->count);
            return;
        }
    }
    for (i = 0; i < b->n; i++) {
        rti_query q;
        if (!b->active[i])
            continue;
        batch_query(b, i, &q);
        q.boxes = q.tests = 0;
        if (tree) {
            q.hits = 0;
            traverse(k, &q);
        } else {
            q.hits = c->leaf(k->packed, &q, 0, (uint32_t)k->count);
            q.tests = q.any && q.hits ? (uint64_t)q.index + 1 : k->count;
        }
        batch_update(b, i, &q);
        *boxes += q.boxes;
        *tests += q.tests;
    }
}

/* Before a kind: which lanes take part (all, unless an any-hit search has
 * found something for them); no hits yet. Over every lane: the padding
 * ones cannot hit, so the count is whole groups. */
RTI_LANES static void kind_begin_lanes(size_t lanes, uint32_t all, const uint32_t *restrict found,
                                       uint32_t *restrict active, uint32_t *restrict hits)
{
    size_t i;
    RTI_SIMD
    for (i = 0; i < lanes; i++) {
        active[i] = all | (found[i] == 0);
        hits[i] = 0;
    }
}

/* After a kind: the lanes it hit found something, of that kind. */
RTI_LANES static void kind_end_lanes(size_t lanes, uint32_t kind, const uint32_t *restrict hits,
                                     uint32_t *restrict found, uint32_t *restrict kinds)
{
    size_t i;
    RTI_SIMD
    for (i = 0; i < lanes; i++) {
        kinds[i] = hits[i] ? kind : kinds[i];
        found[i] |= hits[i] != 0;
    }
}

void rti_accel_query_batch(const rti_accel *acc, rti_batch *b, rt_render_stats *stats)
{
    size_t i, lanes;
    int j;
    batch_pad(b);
    lanes = RTI_BATCH_LANES * b->groups;
    for (i = 0; i < lanes; i++)
        b->found[i] = 0;
    for (j = 0; j < acc->n_order; j++) {
        const rti_kind_accel *k = &acc->kinds[acc->order[j]];
        uint64_t boxes = 0, tests = 0, hits = 0;
        kind_begin_lanes(lanes, !b->any, b->found, b->active, b->hits);
        batch_kind(k, b, stats != NULL, &boxes, &tests);
        kind_end_lanes(lanes, (uint32_t)k->kind, b->hits, b->found, b->kind);
        if (stats) {
            for (i = 0; i < b->n; i++)
                hits += b->hits[i];
            stats->nodes_visited += boxes;
            stats->tests[k->kind] += tests;
            stats->hits[k->kind] += hits;
        }
    }
}
