/* What a shape kind gives the rest of the library: one record of functions
 * and facts (rti_shape_class), defined in the kind's own file
 * src/shape_<name>.c and listed, from RT_SHAPE_KINDS, in rti_shape_classes.
 *
 * Intersection is split in two, as the acceleration structure needs it: a
 * kind's leaf finds the nearest t in (t_min, t_max) over a run of shapes
 * and nothing else; finish fills the hit for the winner only (once per
 * query). Models: Embree's user geometry (bounds, intersect and occluded
 * callbacks), pbrt-v4's Shape (BasicIntersect, then the interaction). */
#ifndef RTI_SHAPE_INTERNAL_H
#define RTI_SHAPE_INTERNAL_H

#include "raytrace/shape.h"
#include "check_internal.h"
#include "statement_internal.h"
#include "hidden_internal.h"

RTI_HIDDEN_BEGIN

typedef struct rti_box {
    rt_vec3 lo, hi;
} rti_box;

/* One query of a ray against the shapes: the ray, prepared; the interval,
 * shrunk by every closer hit; where the nearest hit so far is; and what the
 * search of the current kind tested. */
typedef struct rti_query {
    rt_vec3 o, d;
    rt_real a, inv_a;     /* d.d and its inverse */
    rt_real t_min, t_max;
    bool any;             /* stop at the first hit (shadow rays) */
    rt_shape_kind kind;   /* of the nearest hit so far */
    uint32_t index;       /* its leaf position */
    int part;             /* which part of that shape was hit (the kind's own numbering) */
    uint64_t boxes, tests; /* boxes and shapes tested in the current kind */
    int hits;             /* hits found in it */
    /* set for box tests on first use (accel.c) */
    bool has_inv;
    rt_real org[3];       /* o per axis */
    rt_real inv[3];       /* 1 / d per axis; +-RT_REAL_MAX where that overflows */
    int near[3], far[3];  /* box rows where the ray enters and leaves each slab */
    /* the float box test's ray, when it may serve (box_float): o and inv
     * rounded to float, its pad, and t_min rounded down */
    bool box_float;
    float forg[3], finv[3], fpad, ft_min;
} rti_query;

/* Rays a group: a batch is a whole number of groups. */
#define RTI_BATCH_LANES 4

/* Many queries at once, as arrays (structure of arrays), for the leaves of
 * the stream tracer: ray i is o + t d with o = (ox[i], oy[i], oz[i]), d
 * likewise, a[i] = d.d and inv_a[i] its inverse, searched over (t_min[i],
 * t_max[i]). Only rays with active[i] take part; each closer hit sets
 * t_max[i], index[i] and part[i] and counts in hits[i], and with any a ray's
 * first hit makes it inactive. found[] and kind[] say, after a query, which
 * rays hit and the kind of the nearest hit. */
typedef struct rti_batch {
    size_t n;
    /* n rounded up to groups of RTI_BATCH_LANES rays: a leaf's loop runs
     * over all of them (a count the compiler sees as a multiple of the
     * vector width, so it needs no scalar tail); rays past n are set so
     * that nothing can hit them (rti_accel_query_batch) */
    size_t groups;
    bool any;
    /* neighbouring rays are alike (a row's primary rays, their shadow
     * rays): hierarchies are searched by packets of rays */
    bool coherent;
    rt_real *ox, *oy, *oz, *dx, *dy, *dz, *a, *inv_a, *t_min, *t_max;
    uint32_t *index, *hits;
    /* as wide as index: a loop over mixed widths is not vectorised */
    uint32_t *active, *found, *kind;
    int *part;
} rti_batch;

/* What a batch leaf does with lane i's test of shape k: a hit (inside the
 * interval, on an active lane) shrinks t_max, records k and counts; with
 * stop (any-hit) it also ends the lane's search. No branch. */
RTI_INLINE void rti_lane_hit(bool hit, rt_real t, uint32_t k, uint32_t stop, rt_real *t_max, uint32_t *index,
                             uint32_t *hits, uint32_t *active)
{
    hit &= *active != 0;
    *t_max = hit ? t : *t_max;
    *index = hit ? k : *index;
    *hits += hit;
    *active &= ~(hit * stop);
}

/* Where a batch's hits are finished to, in an order of the caller's: at j,
 * the index of the shape within its kind and its material index, then the
 * point, the unit outward normal, the unit outward shading normal, the
 * error bound, whether the ray arrived from the outward side (1) and the
 * ray's direction. */
typedef struct rti_surface_lanes {
    uint32_t *shape, *material;
    rt_real *px, *py, *pz, *nx, *ny, *nz, *sx, *sy, *sz, *ex, *ey, *ez;
    uint32_t *outside;
    rt_real *dx, *dy, *dz;
} rti_surface_lanes;

typedef struct rti_shape_class {
    const char *name;    /* the scene-file keyword; names the kind in messages */
    size_t size;         /* of the public struct (rt_sphere, ...) */
    size_t packed_size;  /* of one shape in the layout the leaf reads */
    size_t material_offset; /* of the uint32_t material index in the public struct */
    bool bounded;        /* has a box, so the acceleration structure holds it */
    /* Normalises the directions of a shape given to the scene and checks it:
     * false, and why, if a value breaks a rule (the scene's only check). */
    bool (*prepare)(void *shape, rti_refusal *why);
    rti_box (*box)(const void *shape); /* bounded kinds */
    void (*pack)(void *packed, const void *shape);
    /* Tests packed shapes first .. first + count - 1 against q in order:
     * each closer hit sets q->t_max, q->index and q->part; returns the
     * number of hits (stopping at the first if q->any). */
    int (*leaf)(const void *packed, rti_query *q, uint32_t first, uint32_t count);
    /* The same for every active ray of a batch, shape by shape, as a loop
     * over the rays with no branch; NULL: the leaf above, ray by ray. */
    void (*leaf_batch)(const void *packed, rti_batch *b, uint32_t first, uint32_t count);
    /* The batch leaf costs about what the guard sphere's test does, so a
     * kind held as a single leaf runs it over every lane, with no guard;
     * else (a test several times the guard's) the guard goes first, and the
     * batch leaf runs only where it lets many rays through (accel.c). */
    bool leaf_batch_unguarded;
    /* The hit at t on part `part` of the shape (as given, not packed). */
    void (*finish)(const void *shape, const rt_ray *r, rt_real t, int part, rt_hit *hit);
    /* The same for hits j = from .. to - 1 of out, all on shapes of the
     * kind: hit j is the batch's ray lane[j] on shape out->shape[j] (the
     * shapes as given); a loop over them with no branch. NULL: finish, hit
     * by hit. */
    void (*finish_batch)(const void *shapes, const rti_batch *b, const uint32_t *lane, size_t from, size_t to,
                         const rti_surface_lanes *out);
    /* The scene-file statement: its keys, and the shape they make (a
     * material name's value holds the material index in id). */
    const rti_key *keys;
    size_t n_keys;
    void (*from_values)(void *shape, const rti_value *values);
} rti_shape_class;

/* rt_scene_add_<name> and rt_scene_<name>s of a kind (shape.h), which only
 * pass the kind on; a kind's file says RTI_SHAPE_SCENE_CALLS(KIND, name). */
#define RTI_SHAPE_SCENE_CALLS(KIND, name)                                                    \
    rt_status rt_scene_add_##name(rt_scene *scene, rt_##name shape)                          \
    {                                                                                        \
        return rti_scene_add_shape(scene, RT_SHAPE_##KIND, &shape, NULL);                    \
    }                                                                                        \
    const rt_##name *rt_scene_##name##s(const rt_scene *scene, size_t *count)                \
    {                                                                                        \
        return rti_scene_shapes(scene, RT_SHAPE_##KIND, count);                              \
    }

#define RTI_SHAPE_CLASS_DECLARE_(KIND, name) extern const rti_shape_class rti_shape_##name;
RT_SHAPE_KINDS(RTI_SHAPE_CLASS_DECLARE_)
#undef RTI_SHAPE_CLASS_DECLARE_

/* Every kind's record, indexed by rt_shape_kind. */
extern const rti_shape_class *const rti_shape_classes[RT_SHAPE_KIND_COUNT];

/* The largest public shape struct, for callers that hold one of any kind. */
#define RTI_SHAPE_MAX_BYTES 128

/* Storage for one shape of any kind, aligned for any of them. */
typedef union rti_any_shape {
    rt_real align_real;
    uint64_t align_u64;
    void *align_ptr;
    unsigned char bytes[RTI_SHAPE_MAX_BYTES];
} rti_any_shape;

/* The roots of a quadric: ok if there are any, then lo <= hi. */
typedef struct rti_roots {
    rt_real lo, hi;
    bool ok;
} rti_roots;

/* |f + t d|^2 = r2 (a = d.d, inv_a = 1 / a) set up for its roots (see
 * shape.c for the formulation): b = -f.d, the discriminant disc = r2 -
 * |f + (b/a) d|^2 (roots exist iff disc >= 0 and a > 0), ff = f.f and
 * c = ff - r2. */
typedef struct rti_quadric {
    rt_real a, inv_a, b, disc, ff, c;
} rti_quadric;

RTI_INLINE rti_quadric rti_quadric_setup(rt_vec3 f, rt_vec3 d, rt_real a, rt_real inv_a, rt_real r2)
{
    rti_quadric qd;
    rt_vec3 l;
    qd.a = a;
    qd.inv_a = inv_a;
    qd.b = -rt_vec3_dot(f, d);
    l = rt_vec3_add_scaled(f, d, qd.b * inv_a);
    qd.disc = r2 - rt_vec3_dot(l, l);
    qd.ff = rt_vec3_dot(f, f);
    qd.c = qd.ff - r2;
    return qd;
}

/* True if the quadric has roots. */
RTI_INLINE bool rti_quadric_real(const rti_quadric *qd)
{
    return (qd->disc >= 0) & (qd->a > 0);
}

/* Its roots, without a branch (so a loop over many rays can be
 * vectorised): ok as rti_quadric_real says, then lo <= hi. Shared by every
 * quadric and by the guard sphere, so all paths give the same bits. */
RTI_INLINE rti_roots rti_quadric_solve(const rti_quadric *qd)
{
    bool ok = rti_quadric_real(qd);
    rt_real ad = qd->a * qd->disc, b = qd->b;
    rt_real q = b + rt_real_copysign(rt_real_sqrt(ok ? ad : 0), b);
    bool touch = q == 0; /* b = 0 and disc = 0: touching at t = 0 */
    rt_real t0 = qd->c / (touch ? 1 : q), t1 = q * qd->inv_a;
    rti_roots r;
    t0 = touch ? 0 : t0;
    t1 = touch ? 0 : t1;
    r.lo = t0 > t1 ? t1 : t0;
    r.hi = t0 > t1 ? t0 : t1;
    r.ok = ok;
    return r;
}

/* The roots as a count, 2 or 0, into t[0] <= t[1]; a single ray's path, so
 * no root is taken where there is none. */
static inline int rti_quadric_roots(rt_vec3 f, rt_vec3 d, rt_real a, rt_real inv_a, rt_real r2, rt_real t[2])
{
    rti_quadric qd = rti_quadric_setup(f, d, a, inv_a, r2);
    rti_roots r;
    if (!rti_quadric_real(&qd))
        return 0;
    r = rti_quadric_solve(&qd);
    t[0] = r.lo;
    t[1] = r.hi;
    return 2;
}

/* Roots for a direction d of any length. */
static inline int rti_quadric_roots_any(rt_vec3 f, rt_vec3 d, rt_real r2, rt_real t[2])
{
    rt_real a = rt_vec3_dot(d, d);
    return rti_quadric_roots(f, d, a, 1 / a, r2, t);
}

/* The nearest of the roots inside (t_min, t_max), into *t (written either
 * way), without a branch. */
RTI_INLINE bool rti_roots_nearest(rti_roots r, rt_real t_min, rt_real t_max, rt_real *t)
{
    bool h0 = r.ok & (r.lo > t_min) & (r.lo < t_max);
    bool h1 = r.ok & (r.hi > t_min) & (r.hi < t_max);
    *t = h0 ? r.lo : r.hi;
    return h0 | h1;
}

/* The same for roots counted, n = 0 or 2, in root[0] <= root[1] (unread
 * when there are none). */
static inline bool rti_roots_nearest_of(int n, const rt_real root[2], rt_real t_min, rt_real t_max, rt_real *t)
{
    rti_roots r;
    if (n == 0)
        return false;
    r.lo = root[0];
    r.hi = root[1];
    r.ok = n > 0;
    return rti_roots_nearest(r, t_min, t_max, t);
}

/* The bound on n successive roundings, relative: gamma(n) in Higham's and
 * pbrt's notation. */
static inline rt_real rti_gamma(int n)
{
    rt_real nu = (rt_real)n * (RT_REAL_EPSILON / 2);
    return nu / (1 - nu);
}

/* a |x| + b |y| + c |z|, coordinate by coordinate: an error bound made of
 * terms proportional to the magnitudes that were rounded. */
static inline rt_vec3 rti_error_sum3(rt_real a, rt_vec3 x, rt_real b, rt_vec3 y, rt_real c, rt_vec3 z)
{
    x = rt_vec3_abs(x), y = rt_vec3_abs(y), z = rt_vec3_abs(z);
    return rt_vec3_make(a * x.x + b * y.x + c * z.x, a * x.y + b * y.y + c * z.y, a * x.z + b * y.z + c * z.z);
}

/* The hit at t on a surface point with its outward unit normal, its unit
 * shading normal (the normal itself but on a smooth surface) and error
 * bound; the shape's index is left 0 (the scene sets it). */
typedef struct rti_surface {
    rt_vec3 point, normal, shading, error;
} rti_surface;

/* True if a ray of direction dir meets a surface of outward normal n from
 * the outward side. */
RTI_INLINE bool rti_arrives_outside(rt_vec3 dir, rt_vec3 n)
{
    return rt_vec3_dot(dir, n) < 0;
}

/* Fills the hit from what a kind's finish found. */
static inline void rti_hit_set(rt_hit *hit, rt_real t, const rti_surface *at, uint32_t material, rt_shape_kind kind,
                               rt_vec3 dir)
{
    hit->t = t;
    hit->point = at->point;
    hit->normal = at->normal;
    hit->shading = at->shading;
    hit->error = at->error;
    hit->material = material;
    hit->shape = 0;
    hit->kind = kind;
    hit->outside = rti_arrives_outside(dir, at->normal);
}

/* Hit j of a kind's finish_batch: its ray (lane[j] of the batch) and t, in
 * locals; then its surface into out, as rti_hit_set fills a hit. */
typedef struct rti_finish_ray {
    rt_vec3 o, d;
    rt_real t;
} rti_finish_ray;

RTI_INLINE rti_finish_ray rti_finish_ray_of(const rt_real *restrict ox, const rt_real *restrict oy,
                                            const rt_real *restrict oz, const rt_real *restrict dx,
                                            const rt_real *restrict dy, const rt_real *restrict dz,
                                            const rt_real *restrict t, uint32_t i)
{
    rti_finish_ray r;
    r.o = rt_vec3_make(ox[i], oy[i], oz[i]);
    r.d = rt_vec3_make(dx[i], dy[i], dz[i]);
    r.t = t[i];
    return r;
}

RTI_INLINE void rti_surface_put(rti_surface_lanes out, size_t j, rti_surface at, rt_vec3 dir)
{
    out.px[j] = at.point.x, out.py[j] = at.point.y, out.pz[j] = at.point.z;
    out.nx[j] = at.normal.x, out.ny[j] = at.normal.y, out.nz[j] = at.normal.z;
    out.sx[j] = at.shading.x, out.sy[j] = at.shading.y, out.sz[j] = at.shading.z;
    out.ex[j] = at.error.x, out.ey[j] = at.error.y, out.ez[j] = at.error.z;
    out.outside[j] = rti_arrives_outside(dir, at.normal);
    out.dx[j] = dir.x, out.dy[j] = dir.y, out.dz[j] = dir.z;
}

/* The loop of a kind's finish_batch over hits from .. to - 1: declares the
 * locals it reads and, for each hit j, r (its ray) and k (its shape), then
 * runs BODY, which puts at (an rti_surface) for hit j. */
#define RTI_FINISH_LANES(b, lane, from, to, out, BODY)                                                        \
    do {                                                                                                      \
        const rt_real *restrict ox_ = (b)->ox, *restrict oy_ = (b)->oy, *restrict oz_ = (b)->oz;              \
        const rt_real *restrict dx_ = (b)->dx, *restrict dy_ = (b)->dy, *restrict dz_ = (b)->dz;              \
        const rt_real *restrict t_ = (b)->t_max;                                                              \
        const uint32_t *restrict lane_ = (lane), *restrict shape_ = (out)->shape;                             \
        rti_surface_lanes out_ = *(out);                                                                      \
        size_t j;                                                                                             \
        RTI_SIMD                                                                                              \
        for (j = (from); j < (to); j++) {                                                                     \
            rti_finish_ray r = rti_finish_ray_of(ox_, oy_, oz_, dx_, dy_, dz_, t_, lane_[j]);                 \
            uint32_t k = shape_[j];                                                                           \
            rti_surface at;                                                                                   \
            BODY                                                                                              \
            rti_surface_put(out_, j, at, r.d);                                                                \
        }                                                                                                     \
    } while (0)

/* The rt_real member `offset` of shape k of an array of public shape structs
 * of `size` bytes. Where the struct's size is a whole number of rt_reals
 * (on every 64-bit target), the array is indexed as one of rt_reals: a
 * gather, which a loop over lanes vectorises (an index into an array of
 * structs it does not); elsewhere (i686 aligns a double in a struct to 4
 * bytes) the member is addressed in bytes. Both read the same value. */
RTI_INLINE rt_real rti_shape_real(const void *shapes, size_t size, size_t offset, uint32_t k)
{
    if (size % sizeof(rt_real) == 0 && offset % sizeof(rt_real) == 0)
        return ((const rt_real *)shapes)[(size_t)k * (size / sizeof(rt_real)) + offset / sizeof(rt_real)];
    return *(const rt_real *)(const void *)((const char *)shapes + (size_t)k * size + offset);
}

/* A radius in [RT_RADIUS_MIN, RT_RADIUS_MAX] (> 0 checked first). */
bool rti_check_radius(rt_real r, const char *field, rti_refusal *why);

/* The box from lo to hi, widened by a few ulps so rounding in its
 * computation cannot cut the shape off. */
rti_box rti_box_around(rt_vec3 lo, rt_vec3 hi);

RTI_HIDDEN_END

#endif
