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

static bool nearest(const rt_cylinder *c, const rt_ray *ray, rt_real t_min, rt_real t_max, rt_real *t,
                    int *part)
{
    rt_ray r = *ray;
    rt_vec3 f = rt_vec3_sub(r.origin, c->base);
    rt_real fa = rt_vec3_dot(f, c->axis), da = rt_vec3_dot(r.direction, c->axis);
    rt_vec3 fp = rt_vec3_add_scaled(f, c->axis, -fa);
    rt_vec3 dp = rt_vec3_add_scaled(r.direction, c->axis, -da);
    rt_real r2 = c->radius * c->radius;
    /* Rounding slack at the rims, so a ray through an edge hits one side of it. */
    rt_real slack = 8 * RT_REAL_EPSILON * (c->height + rt_real_fabs(fa));
    rt_real root[2], best = t_max;
    int i, found = 0;
    if (side_roots(fp, dp, rt_vec3_dot(r.direction, r.direction), r2, root)) {
        for (i = 0; i < 2; i++) {
            rt_real h = fa + root[i] * da;
            /* only an entering ray needs it; it covers the rounding of h */
            rt_real s = i == 0 ? slack + 8 * RT_REAL_EPSILON * rt_real_fabs(root[i] * da) : 0;
            if (root[i] > t_min && root[i] < best && h >= -s && h <= c->height + s) {
                best = root[i];
                *part = SIDE;
                found = 1;
                break;
            }
        }
    }
    if (da != 0) {
        for (i = 0; i < 2; i++) {
            rt_real tc = ((i ? c->height : 0) - fa) / da;
            if (tc > t_min && tc < best) {
                rt_vec3 v = rt_vec3_add_scaled(fp, dp, tc);
                rt_real tol = 8 * RT_REAL_EPSILON *
                              (r2 + c->radius * (rt_vec3_max_abs(f) + rt_real_fabs(tc) * rt_vec3_max_abs(dp)));
                if (rt_vec3_dot(v, v) <= r2 + tol) {
                    best = tc;
                    *part = i ? TOP_CAP : BASE_CAP;
                    found = 1;
                }
            }
        }
    }
    if (found)
        *t = best;
    return found;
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
    at.normal = n;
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
    prepare, box, pack, leaf, NULL, finish, NULL, keys, sizeof keys / sizeof keys[0], from_values,
};

/* rt_scene_add_cylinder, rt_scene_cylinders */
RTI_SHAPE_SCENE_CALLS(CYLINDER, cylinder)
