/* Ray intersection with spheres, planes and capped cylinders.
 *
 * Quadrics use the stable form of the quadratic a t^2 - 2 b t + c = 0 with
 * b = -f.d (f = origin - centre):
 *   disc = a (r^2 - |f + (b/a) d|^2)   the squared distance of the line from
 *                                       the centre, not b^2 - a c, so a far
 *                                       or grazing ray loses no digits
 *                                       (Ray Tracing Gems, ch. 7);
 *   q = b + sign(b) sqrt(disc),  t0 = c / q,  t1 = q / a
 *                                       so neither root is a difference of
 *                                       nearly equal numbers.
 * The cylinder solves the same problem in the plane across its axis.
 *
 * A finished hit point is moved back onto the surface (radially for the
 * quadrics, along the normal for planes and caps), which leaves each
 * coordinate within a few ulps of the magnitudes involved; hit->error bounds
 * that with RT_HIT_ERROR_ULPS epsilons, for rt_ray_spawn. */
#include "shape_internal.h"

/* Roots for a direction d of any length. */
static int rt_quadric_roots_any(rt_vec3 f, rt_vec3 d, rt_real r2, rt_real t[2])
{
    rt_real a = rt_vec3_dot(d, d);
    return rt_quadric_roots(f, d, a, 1 / a, r2, t);
}

static rt_real rt_hit_error(rt_real magnitude)
{
    return RT_HIT_ERROR_ULPS * RT_REAL_EPSILON * magnitude;
}

static void rt_hit_set(rt_hit *hit, rt_real t, rt_vec3 point, rt_vec3 normal, rt_real error,
                       uint32_t material, rt_shape_kind kind, rt_vec3 dir)
{
    hit->t = t;
    hit->point = point;
    hit->normal = normal;
    hit->error = error;
    hit->material = material;
    hit->shape = 0;
    hit->kind = kind;
    hit->outside = rt_vec3_dot(dir, normal) < 0;
}

/* ---- sphere ---- */

int rt_sphere_roots(const rt_sphere *s, rt_ray r, rt_real t[2])
{
    return rt_quadric_roots_any(rt_vec3_sub(r.origin, s->center), r.direction, s->radius * s->radius, t);
}

bool rt_sphere_nearest(const rt_sphere *s, rt_ray r, rt_real t_min, rt_real t_max, rt_real *t)
{
    rt_real root[2];
    return rt_roots_nearest(rt_sphere_roots(s, r, root), root, t_min, t_max, t);
}

void rt_sphere_finish(const rt_sphere *s, rt_ray r, rt_real t, rt_hit *hit)
{
    rt_vec3 v = rt_vec3_sub(rt_ray_at(r, t), s->center);
    rt_real len = rt_vec3_length(v);
    rt_vec3 n = len > 0 ? rt_vec3_scale(v, 1 / len) : rt_vec3_make(0, 0, 1);
    rt_vec3 p = rt_vec3_add_scaled(s->center, n, s->radius);
    rt_hit_set(hit, t, p, n, rt_hit_error(rt_vec3_max_abs(s->center) + s->radius), s->material,
               RT_SHAPE_SPHERE, r.direction);
}

bool rt_sphere_intersect(const rt_sphere *s, rt_ray r, rt_real t_min, rt_real t_max, rt_hit *hit)
{
    rt_real t;
    if (!rt_sphere_nearest(s, r, t_min, t_max, &t))
        return false;
    rt_sphere_finish(s, r, t, hit);
    return true;
}

/* ---- plane ---- */

bool rt_plane_nearest(const rt_plane *p, rt_ray r, rt_real t_min, rt_real t_max, rt_real *t)
{
    rt_real denom = rt_vec3_dot(p->normal, r.direction);
    rt_real tt;
    if (denom == 0)
        return false;
    tt = rt_vec3_dot(p->normal, rt_vec3_sub(p->point, r.origin)) / denom;
    if (!(tt > t_min && tt < t_max))
        return false;
    *t = tt;
    return true;
}

void rt_plane_finish(const rt_plane *p, rt_ray r, rt_real t, rt_hit *hit)
{
    rt_vec3 q = rt_ray_at(r, t);
    q = rt_vec3_add_scaled(q, p->normal, -rt_vec3_dot(p->normal, rt_vec3_sub(q, p->point)));
    rt_hit_set(hit, t, q, p->normal, rt_hit_error(rt_vec3_max_abs(q) + rt_vec3_max_abs(p->point)),
               p->material, RT_SHAPE_PLANE, r.direction);
}

bool rt_plane_intersect(const rt_plane *p, rt_ray r, rt_real t_min, rt_real t_max, rt_hit *hit)
{
    rt_real t;
    if (!rt_plane_nearest(p, r, t_min, t_max, &t))
        return false;
    rt_plane_finish(p, r, t, hit);
    return true;
}

/* ---- cylinder ---- */

/* Roots of the side, in the plane across the axis: f and d are the origin
 * (relative to the base) and the direction with their axial parts removed,
 * d_len2 the squared length of the whole direction. A direction within
 * rounding of the axis (its across part no larger than the few ulps that
 * removing the axial part leaves) is parallel: the side has no roots. */
static int rt_cylinder_side_roots(rt_vec3 f, rt_vec3 d, rt_real d_len2, rt_real r2, rt_real t[2])
{
    const rt_real tol = 16 * RT_REAL_EPSILON;
    if (!(rt_vec3_dot(d, d) > tol * tol * d_len2))
        return 0;
    return rt_quadric_roots_any(f, d, r2, t);
}

/* v with its component along the unit axis a removed. */
static rt_vec3 rt_across(rt_vec3 v, rt_vec3 a)
{
    return rt_vec3_add_scaled(v, a, -rt_vec3_dot(v, a));
}

int rt_cylinder_roots(const rt_cylinder *c, rt_ray r, rt_real t[2])
{
    rt_vec3 f = rt_across(rt_vec3_sub(r.origin, c->base), c->axis);
    rt_vec3 d = rt_across(r.direction, c->axis);
    return rt_cylinder_side_roots(f, d, rt_vec3_dot(r.direction, r.direction), c->radius * c->radius, t);
}

bool rt_cylinder_nearest(const rt_cylinder *c, rt_ray r, rt_real t_min, rt_real t_max, rt_real *t,
                         int *part)
{
    rt_vec3 f = rt_vec3_sub(r.origin, c->base);
    rt_real fa = rt_vec3_dot(f, c->axis), da = rt_vec3_dot(r.direction, c->axis);
    rt_vec3 fp = rt_vec3_add_scaled(f, c->axis, -fa);
    rt_vec3 dp = rt_vec3_add_scaled(r.direction, c->axis, -da);
    rt_real r2 = c->radius * c->radius;
    /* Rounding slack at the rims, so a ray through an edge hits one side of it. */
    rt_real slack = 8 * RT_REAL_EPSILON * (c->height + rt_rfabs(fa));
    rt_real root[2], best = t_max;
    int i, found = 0;
    if (rt_cylinder_side_roots(fp, dp, rt_vec3_dot(r.direction, r.direction), r2, root)) {
        for (i = 0; i < 2; i++) {
            rt_real h = fa + root[i] * da;
            /* only an entering ray needs it; it covers the rounding of h */
            rt_real s = i == 0 ? slack + 8 * RT_REAL_EPSILON * rt_rfabs(root[i] * da) : 0;
            if (root[i] > t_min && root[i] < best && h >= -s && h <= c->height + s) {
                best = root[i];
                *part = RT_CYLINDER_SIDE;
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
                              (r2 + c->radius * (rt_vec3_max_abs(f) + rt_rfabs(tc) * rt_vec3_max_abs(dp)));
                if (rt_vec3_dot(v, v) <= r2 + tol) {
                    best = tc;
                    *part = i ? RT_CYLINDER_TOP_CAP : RT_CYLINDER_BASE_CAP;
                    found = 1;
                }
            }
        }
    }
    if (found)
        *t = best;
    return found;
}

void rt_cylinder_finish(const rt_cylinder *c, rt_ray r, rt_real t, int part, rt_hit *hit)
{
    rt_vec3 f = rt_vec3_sub(rt_ray_at(r, t), c->base);
    rt_real h = rt_vec3_dot(f, c->axis);
    rt_vec3 v = rt_across(f, c->axis);
    rt_real error = rt_hit_error(rt_vec3_max_abs(c->base) + c->height + c->radius);
    /* A point at a rim is kept this far inside the other face, so that a ray
     * spawned off one face cannot start, after rounding, beyond the other. */
    rt_real margin = 2 * error * (rt_rfabs(c->axis.x) + rt_rfabs(c->axis.y) + rt_rfabs(c->axis.z));
    rt_vec3 n, p;
    if (part == RT_CYLINDER_SIDE) {
        rt_real len = rt_vec3_length(v), lo = margin < c->height / 2 ? margin : c->height / 2;
        h = h < lo ? lo : h > c->height - lo ? c->height - lo : h;
        n = len > 0 ? rt_vec3_scale(v, 1 / len) : rt_vec3_normalize(rt_across(rt_vec3_make(1, 0, 0), c->axis));
        p = rt_vec3_add(rt_vec3_add_scaled(c->base, c->axis, h), rt_vec3_scale(n, c->radius));
    } else {
        rt_real len = rt_vec3_length(v), rmax = c->radius > margin ? c->radius - margin : 0;
        if (len > rmax)
            v = rt_vec3_scale(v, rmax / len);
        h = part == RT_CYLINDER_TOP_CAP ? c->height : 0;
        n = part == RT_CYLINDER_TOP_CAP ? c->axis : rt_vec3_neg(c->axis);
        p = rt_vec3_add(rt_vec3_add_scaled(c->base, c->axis, h), rt_across(v, c->axis));
    }
    rt_hit_set(hit, t, p, n, error, c->material, RT_SHAPE_CYLINDER, r.direction);
}

bool rt_cylinder_intersect(const rt_cylinder *c, rt_ray r, rt_real t_min, rt_real t_max, rt_hit *hit)
{
    rt_real t;
    int part = RT_CYLINDER_SIDE;
    if (!rt_cylinder_nearest(c, r, t_min, t_max, &t, &part))
        return false;
    rt_cylinder_finish(c, r, t, part, hit);
    return true;
}

/* ---- checks ---- */

static bool rt_is_unit(rt_vec3 v)
{
    return rt_vec3_is_finite(v) && rt_rfabs(rt_vec3_length(v) - 1) <= 8 * RT_REAL_EPSILON;
}

/* In range, and so not NaN: radius^2 is then positive and finite. */
static bool rt_radius_ok(rt_real r)
{
    return r >= RT_RADIUS_MIN && r <= RT_RADIUS_MAX;
}

rt_status rt_sphere_check(const rt_sphere *s)
{
    return rt_vec3_is_finite(s->center) && rt_radius_ok(s->radius) ? RT_OK : RT_ERR_INVALID_ARGUMENT;
}

rt_status rt_plane_check(const rt_plane *p)
{
    return rt_vec3_is_finite(p->point) && rt_is_unit(p->normal) ? RT_OK : RT_ERR_INVALID_ARGUMENT;
}

rt_status rt_cylinder_check(const rt_cylinder *c)
{
    bool ok = rt_vec3_is_finite(c->base) && rt_is_unit(c->axis) && rt_radius_ok(c->radius) &&
              rt_real_is_finite(c->height) && c->height > 0;
    return ok ? RT_OK : RT_ERR_INVALID_ARGUMENT;
}
