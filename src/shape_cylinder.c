/* The capped cylinder kind: a solid circular cylinder from base to
 * base + axis height, closed by two flat caps. */
#include <stddef.h>
#include "scene_internal.h"

/* Which part of a cylinder was hit. */
enum { SIDE = 0, BASE_CAP = 1, TOP_CAP = 2 };


/* Roots of the side, in the plane across the axis: f and d are the origin
 * (relative to the base) and the direction with their axial parts removed,
 * d_len2 the squared length of the whole direction. A direction within
 * rounding of the axis (its across part no larger than the few ulps that
 * removing the axial part leaves) is parallel: the side has no roots. */
static int side_roots(rt_vec3 f, rt_vec3 d, rt_real d_len2, rt_real r2, rt_real t[2])
{
    const rt_real tol = 16 * RT_REAL_EPSILON;
    if (!(rt_vec3_dot(d, d) > tol * tol * d_len2))
        return 0;
    return rti_quadric_roots_any(f, d, r2, t);
}

/* v with its component along the unit axis a removed. */
static rt_vec3 across(rt_vec3 v, rt_vec3 a)
{
    return rt_vec3_add_scaled(v, a, -rt_vec3_dot(v, a));
}

int rt_cylinder_roots(const rt_cylinder *c, rt_ray r, rt_real t[2])
{
    rt_vec3 f = across(rt_vec3_sub(r.origin, c->base), c->axis);
    rt_vec3 d = across(r.direction, c->axis);
    return side_roots(f, d, rt_vec3_dot(r.direction, r.direction), c->radius * c->radius, t);
}

/* The nearest hit of o + t d in (t_min, t_max) on the side or a cap, as
 * the ray-by-ray leaf and the loop over lanes both find it: with no branch
 * (every test is made, and the first that holds in the order side, base,
 * top is kept as the scalar order would). */
typedef struct cylinder_hit {
    rt_real t;
    int part;
    bool found;
} cylinder_hit;

/* The cap at height h along the axis (part BASE_CAP or TOP_CAP) against
 * the ray, given its offset f from the base, f.a = fa, d.a = da and both
 * across the axis (fp, dp): it replaces hit if nearer. */
RTI_INLINE void cap_test(cylinder_hit *hit, int part, rt_real h, rt_vec3 f, rt_real fa, rt_real da, rt_vec3 fp,
                         rt_vec3 dp, rt_real radius, rt_real r2, rt_real t_min)
{
    rt_real tc = (h - fa) / da;
    rt_vec3 v = rt_vec3_add_scaled(fp, dp, tc);
    rt_real tol = 8 * RT_REAL_EPSILON * (r2 + radius * (rt_vec3_max_abs(f) + rt_real_fabs(tc) * rt_vec3_max_abs(dp)));
    bool in = (da != 0) & (tc > t_min) & (tc < hit->t) & (rt_vec3_dot(v, v) <= r2 + tol);
    hit->t = in ? tc : hit->t;
    hit->part = in ? part : hit->part;
    hit->found |= in;
}

RTI_INLINE cylinder_hit nearest_hit(rt_vec3 base, rt_vec3 axis, rt_real radius, rt_real height, rt_vec3 o, rt_vec3 d,
                                    rt_real t_min, rt_real t_max)
{
    const rt_real tol = 16 * RT_REAL_EPSILON;
    cylinder_hit hit;
    rt_vec3 f = rt_vec3_sub(o, base);
    rt_real fa = rt_vec3_dot(f, axis), da = rt_vec3_dot(d, axis);
    rt_vec3 fp = rt_vec3_add_scaled(f, axis, -fa);
    rt_vec3 dp = rt_vec3_add_scaled(d, axis, -da);
    rt_real r2 = radius * radius, a = rt_vec3_dot(dp, dp);
    /* Rounding slack at the rims, so a ray through an edge hits one side of it. */
    rt_real slack = 8 * RT_REAL_EPSILON * (height + rt_real_fabs(fa));
    /* the side's roots, unless the direction is within rounding of the axis
     * (its across part no larger than the few ulps that removing the axial
     * part leaves): rti_quadric_roots_any's */
    rti_quadric qd = rti_quadric_setup(fp, dp, a, 1 / a, r2);
    rti_roots r = rti_quadric_solve(&qd);
    bool real = rti_quadric_real(&qd), side = (a > tol * tol * rt_vec3_dot(d, d)) & real;
    rt_real h0 = fa + r.lo * da, h1 = fa + r.hi * da;
    /* only an entering ray needs it; it covers the rounding of h */
    rt_real s0 = slack + 8 * RT_REAL_EPSILON * rt_real_fabs(r.lo * da);
    bool in0 = side & (r.lo > t_min) & (r.lo < t_max) & (h0 >= -s0) & (h0 <= height + s0);
    bool in1 = side & !in0 & (r.hi > t_min) & (r.hi < t_max) & (h1 >= 0) & (h1 <= height);
    hit.t = in0 ? r.lo : in1 ? r.hi : t_max;
    hit.found = in0 | in1;
    hit.part = SIDE;
    /* the caps, base then top (written out: a loop inside the loop over
     * lanes would keep it from being vectorised) */
    cap_test(&hit, BASE_CAP, 0, f, fa, da, fp, dp, radius, r2, t_min);
    cap_test(&hit, TOP_CAP, height, f, fa, da, fp, dp, radius, r2, t_min);
    return hit;
}

static bool nearest(const rt_cylinder *c, const rt_ray *ray, rt_real t_min, rt_real t_max, rt_real *t,
                    int *part)
{
    cylinder_hit hit = nearest_hit(c->base, c->axis, c->radius, c->height, ray->origin, ray->direction, t_min, t_max);
    if (hit.found)
        *t = hit.t, *part = hit.part;
    return hit.found;
}

/* What rounding can do to a point b + a h + e of the cylinder, h in
 * [0, height] and |e| <= radius, coordinate by coordinate, before the
 * point is known: the margin at the rims is made of it. */
static rt_vec3 error_apriori(const rt_cylinder *c)
{
    rt_vec3 e = rti_error_sum3(rti_gamma(3), c->base, 0, c->base, 0, c->base);
    return rt_vec3_add(e, rt_vec3_splat(rti_gamma(9) * (c->height + c->radius)));
}

/* A side point at height h (kept margin inside the caps) with its normal
 * and error bound; f is the unprojected point less the base, v its part
 * across the axis, h_raw = f.a. */
static rt_vec3 side_point(const rt_cylinder *c, rt_vec3 f, rt_vec3 v, rt_real h_raw, rt_real margin,
                                   rt_vec3 *n, rt_vec3 *p, rt_real *h)
{
    rt_vec3 a = c->axis, radial;
    rt_real len = rt_vec3_length(v), lo = margin < c->height / 2 ? margin : c->height / 2, tilt;
    *h = h_raw < lo ? lo : h_raw > c->height - lo ? c->height - lo : h_raw;
    *n = len > 0 ? rt_vec3_scale(v, 1 / len) : rt_vec3_normalize(across(rt_vec3_make(1, 0, 0), a));
    radial = rt_vec3_scale(*n, c->radius);
    *p = rt_vec3_add(rt_vec3_add_scaled(c->base, a, *h), radial);
    /* v is perpendicular to the axis only to rounding, sin = tilt, which
     * leaves base + a h + radius v/|v| short of the surface by up to
     * radius tilt^2 (second order, but not for a needle) */
    tilt = len > 0 ? rti_gamma(34) *
                         (rt_vec3_dot(rt_vec3_abs(a), rt_vec3_add(rt_vec3_abs(f), rt_vec3_abs(v))) + rt_real_fabs(h_raw)) /
                         len
                   : 0;
    /* radius n as for the sphere, the query's |f_across|^2 - r^2 included;
     * and the caps' test takes points up to 4 eps (r + |f|_max) beyond the
     * rim (nearest, above), which a ray leaving near it must clear:
     * twice that */
    return rt_vec3_add_scaled(rti_error_sum3(rti_gamma(11), radial, 0, *n, 0, *n), rt_vec3_abs(*n),
                              c->radius * tilt * tilt + rti_gamma(17) * (c->radius + rt_vec3_max_abs(f)));
}

/* A cap point (kept margin inside the rim) with its normal and error bound. */
static rt_vec3 cap_point(const rt_cylinder *c, int part, rt_vec3 v, rt_real h_raw, rt_real margin,
                                  rt_vec3 *n, rt_vec3 *p, rt_real *h)
{
    rt_vec3 a = c->axis, radial;
    rt_real len = rt_vec3_length(v), rmax = c->radius > margin ? c->radius - margin : 0, spread;
    if (len > rmax)
        v = rt_vec3_scale(v, rmax / len);
    *h = part == TOP_CAP ? c->height : 0;
    *n = part == TOP_CAP ? a : rt_vec3_neg(a);
    radial = across(v, a);
    *p = rt_vec3_add(rt_vec3_add_scaled(c->base, a, *h), radial);
    /* against base + a h + radial less its part along the axis, which is on
     * the cap's plane: that part is at most gamma(37) of the sums; and the
     * side's test takes points up to 8 eps (height + |h|) beyond the rim,
     * which a ray leaving near it must clear */
    spread = rt_vec3_dot(rt_vec3_abs(a), rt_vec3_add(rt_vec3_abs(v), rt_vec3_abs(radial)));
    return rt_vec3_scale(rt_vec3_abs(a), rti_gamma(37) * spread + rti_gamma(17) * (c->height + rt_real_fabs(h_raw)));
}

static void finish(const void *shape, const rt_ray *r, rt_real t, int part, rt_hit *hit)
{
    const rt_cylinder *c = shape;
    rti_surface at;
    rt_vec3 a = c->axis, f = rt_vec3_sub(rt_ray_at(*r, t), c->base);
    rt_real h_raw = rt_vec3_dot(f, a), h;
    rt_vec3 v = across(f, a);
    /* A point at a rim is kept this far inside the other face, so that a ray
     * spawned off one face cannot start, after rounding, beyond the other:
     * twice what rounding can move a point in any direction. */
    rt_vec3 apriori = error_apriori(c), n, p, e;
    rt_real margin = 2 * (apriori.x + apriori.y + apriori.z);
    e = part == SIDE ? side_point(c, f, v, h_raw, margin, &n, &p, &h)
                                 : cap_point(c, part, v, h_raw, margin, &n, &p, &h);
    /* base + a h rounds twice, the final sum once more; and the query sees
     * an origin here through its offset from the base, f, and f.a, to within
     * gamma(2) |f| and gamma(6) |a| (|f|.|a|) */
    e = rt_vec3_add(e, rti_error_sum3(rti_gamma(1), c->base, rti_gamma(2) * h, a, rti_gamma(1), p));
    e = rt_vec3_add(e, rti_error_sum3(rti_gamma(2), f, rti_gamma(6) * rt_vec3_dot(rt_vec3_abs(f), rt_vec3_abs(a)), a,
                                  0, a));
    at.point = p;
    at.normal = at.shading = n;
    at.error = e;
    rti_hit_set(hit, t, &at, c->material, RT_SHAPE_CYLINDER, r->direction);
}

bool rt_cylinder_intersect(const rt_cylinder *c, rt_ray r, rt_real t_min, rt_real t_max, rt_hit *hit)
{
    rt_real t;
    int part = SIDE;
    if (!nearest(c, &r, t_min, t_max, &t, &part))
        return false;
    finish(c, &r, t, part, hit);
    return true;
}

static int leaf(const void *data, rti_query *q, uint32_t first, uint32_t count)
{
    const rt_cylinder *cylinders = data;
    rt_ray r = rt_ray_make(q->o, q->d);
    uint32_t i;
    int hits = 0, part;
    rt_real t;
    for (i = first; i < first + count; i++)
        if (nearest(&cylinders[i], &r, q->t_min, q->t_max, &t, &part)) {
            q->t_max = t;
            q->index = i;
            q->part = part;
            hits++;
            if (q->any)
                break;
        }
    return hits;
}

/* Shape k against every lane of a batch (the arrays of rti_batch, passed
 * as restrict parameters so the compiler knows they do not overlap). */
RTI_LANES static void cylinder_lanes(const rt_cylinder *c, uint32_t k, size_t lanes, uint32_t stop,
                                     const rt_real *restrict ox, const rt_real *restrict oy,
                                     const rt_real *restrict oz, const rt_real *restrict dx,
                                     const rt_real *restrict dy, const rt_real *restrict dz,
                                     const rt_real *restrict t_min, rt_real *restrict t_max,
                                     uint32_t *restrict index, uint32_t *restrict hits, uint32_t *restrict active,
                                     int *restrict part)
{
    rt_vec3 base = c->base, axis = c->axis;
    rt_real radius = c->radius, height = c->height;
    size_t i;
    RTI_SIMD
    for (i = 0; i < lanes; i++) {
        cylinder_hit h = nearest_hit(base, axis, radius, height, rt_vec3_make(ox[i], oy[i], oz[i]),
                                     rt_vec3_make(dx[i], dy[i], dz[i]), t_min[i], t_max[i]);
        part[i] = (h.found & (active[i] != 0)) ? h.part : part[i];
        rti_lane_hit(h.found, h.t, k, stop, &t_max[i], &index[i], &hits[i], &active[i]);
    }
}

static void leaf_batch(const void *data, rti_batch *b, uint32_t first, uint32_t count)
{
    const rt_cylinder *cylinders = data;
    uint32_t k;
    for (k = first; k < first + count; k++)
        cylinder_lanes(&cylinders[k], k, RTI_BATCH_LANES * b->groups, b->any, b->ox, b->oy, b->oz, b->dx, b->dy,
                       b->dz, b->t_min, b->t_max, b->index, b->hits, b->active, b->part);
}

static void pack(void *to, const void *shape)
{
    *(rt_cylinder *)to = *(const rt_cylinder *)shape;
}

/* The end discs of radius r across unit axis a reach r sqrt(1 - a_i^2)
 * along each coordinate i. */
static rti_box box(const void *shape)
{
    const rt_cylinder *c = shape;
    rt_vec3 top = rt_vec3_add_scaled(c->base, c->axis, c->height);
    rt_vec3 a2 = rt_vec3_mul(c->axis, c->axis);
    rt_vec3 e = rt_vec3_make(c->radius * rt_real_sqrt(a2.x < 1 ? 1 - a2.x : 0),
                             c->radius * rt_real_sqrt(a2.y < 1 ? 1 - a2.y : 0),
                             c->radius * rt_real_sqrt(a2.z < 1 ? 1 - a2.z : 0));
    return rti_box_around(rt_vec3_sub(rt_vec3_min(c->base, top), e), rt_vec3_add(rt_vec3_max(c->base, top), e));
}

/* Everything but the axis, which prepare and the check treat apart. */
static bool valid_but_axis(const rt_cylinder *c, rti_refusal *why)
{
    return rti_check_finite(c->base, "base", why) && rti_check_radius(c->radius, "radius", why) &&
           rti_check_positive(c->height, "height", why);
}

static bool prepare(void *shape, rti_refusal *why)
{
    rt_cylinder *c = shape;
    if (!rti_check_direction(c->axis, "axis", why) || !valid_but_axis(c, why))
        return false;
    c->axis = rti_direction(c->axis);
    return true;
}

rt_status rt_cylinder_check(const rt_cylinder *c)
{
    return rti_is_unit(c->axis) && valid_but_axis(c, NULL) ? RT_OK : RT_ERR_INVALID_ARGUMENT;
}


enum { BASE, AXIS, RADIUS, HEIGHT, MATERIAL };
static const rti_key keys[] = {{"base", RTI_VALUE_VEC3, true, NULL},   {"axis", RTI_VALUE_VEC3, true, NULL},
                               {"radius", RTI_VALUE_REAL, true, NULL}, {"height", RTI_VALUE_REAL, true, NULL},
                               {"material", RTI_VALUE_NAME, true, NULL}};

static void from_values(void *shape, const rti_value *v)
{
    *(rt_cylinder *)shape = rt_cylinder_make(v[BASE].v, v[AXIS].v, v[RADIUS].v.x, v[HEIGHT].v.x, v[MATERIAL].id);
}

const rti_shape_class rti_shape_cylinder = {
    "cylinder", sizeof(rt_cylinder), sizeof(rt_cylinder), offsetof(rt_cylinder, material), true,
    prepare, box, pack, leaf, leaf_batch, false, finish, NULL, keys, sizeof keys / sizeof keys[0], from_values,
};

/* rt_scene_add_cylinder, rt_scene_cylinders */
RTI_SHAPE_SCENE_CALLS(CYLINDER, cylinder)
