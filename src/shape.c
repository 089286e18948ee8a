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
 * quadrics, along the normal for planes and caps). hit->error then bounds,
 * coordinate by coordinate, two things added together (pbrt-v4's
 * per-coordinate error bounds, gamma(n) = n u / (1 - n u) for a chain of n
 * roundings, u = RT_REAL_EPSILON / 2, each of x costing u |x|):
 *   - how far the point may be from a point of the exact surface, following
 *     the roundings of the very operations that computed it;
 *   - how far off this shape's own query sees a ray origin near the point
 *     (it rounds o - centre, |f|^2 - r^2, n.(p - o), ...), so that an origin
 *     moved off the surface by the sum is also off it for the query.
 * rt_ray_spawn moves the origin by the sum projected on the normal. */
#include "shape_internal.h"

/* Roots for a direction d of any length. */
static int rt_quadric_roots_any(rt_vec3 f, rt_vec3 d, rt_real r2, rt_real t[2])
{
    rt_real a = rt_vec3_dot(d, d);
    return rt_quadric_roots(f, d, a, 1 / a, r2, t);
}

/* The bound on n successive roundings, relative: gamma(n) in Higham's and
 * pbrt's notation. */
static rt_real gamma_bound(int n)
{
    rt_real nu = (rt_real)n * (RT_REAL_EPSILON / 2);
    return nu / (1 - nu);
}

/* a |x| + b |y| + c |z|, coordinate by coordinate: an error bound made of
 * terms proportional to the magnitudes that were rounded. */
static rt_vec3 error_sum3(rt_real a, rt_vec3 x, rt_real b, rt_vec3 y, rt_real c, rt_vec3 z)
{
    x = rt_vec3_abs(x), y = rt_vec3_abs(y), z = rt_vec3_abs(z);
    return rt_vec3_make(a * x.x + b * y.x + c * z.x, a * x.y + b * y.y + c * z.y, a * x.z + b * y.z + c * z.z);
}

static void rt_hit_set(rt_hit *hit, rt_real t, rt_vec3 point, rt_vec3 normal, rt_vec3 error,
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
    /* The point, against centre + radius v/|v| (on the sphere): |v| and 1/|v|
     * round n by gamma(5), the product by the radius adds one, the sum with
     * the centre one on |p|. The query rounds o - centre and |f|^2 - r^2 by
     * gamma(6) r^2, gamma(3) r as a distance: gamma(10) on radius n in all. */
    rt_vec3 e = error_sum3(gamma_bound(10), rt_vec3_scale(n, s->radius), gamma_bound(1), p, 0, p);
    rt_hit_set(hit, t, p, n, e, s->material, RT_SHAPE_SPHERE, r.direction);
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
    rt_vec3 q = rt_ray_at(r, t), n = p->normal, d = rt_vec3_sub(q, p->point), e;
    rt_real s = rt_vec3_dot(n, d), spread;
    q = rt_vec3_add_scaled(q, n, -s);
    /* The point, against the exact projection of the first q onto the
     * plane: s is off by gamma(4) sum |n_j d_j| (and a normal 8 eps from unit
     * length scales it by up to gamma(33)), n s rounds once, the final sum
     * once on |q|. The query's n.(point - o) is off by gamma(4) of the same
     * spread: gamma(9) on it in all. */
    spread = rt_vec3_dot(rt_vec3_abs(n), rt_vec3_abs(d));
    e = error_sum3(gamma_bound(1), q, gamma_bound(9) * spread + gamma_bound(34) * rt_rfabs(s), n, 0, n);
    rt_hit_set(hit, t, q, n, e, p->material, RT_SHAPE_PLANE, r.direction);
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

/* What rounding can do to a point b + a h + e of the cylinder, h in
 * [0, height] and |e| <= radius, coordinate by coordinate, before the
 * point is known: the margin at the rims is made of it. */
static rt_vec3 cylinder_error_apriori(const rt_cylinder *c)
{
    rt_vec3 e = error_sum3(gamma_bound(3), c->base, 0, c->base, 0, c->base);
    return rt_vec3_add(e, rt_vec3_splat(gamma_bound(9) * (c->height + c->radius)));
}

/* A side point at height h (kept margin inside the caps) with its normal
 * and error bound; f is the unprojected point less the base, v its part
 * across the axis, h_raw = f.a. */
static rt_vec3 cylinder_side_point(const rt_cylinder *c, rt_vec3 f, rt_vec3 v, rt_real h_raw, rt_real margin,
                                   rt_vec3 *n, rt_vec3 *p, rt_real *h)
{
    rt_vec3 a = c->axis, radial;
    rt_real len = rt_vec3_length(v), lo = margin < c->height / 2 ? margin : c->height / 2, tilt;
    *h = h_raw < lo ? lo : h_raw > c->height - lo ? c->height - lo : h_raw;
    *n = len > 0 ? rt_vec3_scale(v, 1 / len) : rt_vec3_normalize(rt_across(rt_vec3_make(1, 0, 0), a));
    radial = rt_vec3_scale(*n, c->radius);
    *p = rt_vec3_add(rt_vec3_add_scaled(c->base, a, *h), radial);
    /* v is perpendicular to the axis only to rounding, sin = tilt, which
     * leaves base + a h + radius v/|v| short of the surface by up to
     * radius tilt^2 (second order, but not for a needle) */
    tilt = len > 0 ? gamma_bound(34) *
                         (rt_vec3_dot(rt_vec3_abs(a), rt_vec3_add(rt_vec3_abs(f), rt_vec3_abs(v))) + rt_rfabs(h_raw)) /
                         len
                   : 0;
    /* radius n as for the sphere, the query's |f_across|^2 - r^2 included;
     * and the caps' test takes points up to 4 eps (r + |f|_max) beyond the
     * rim (rt_cylinder_nearest), which a ray leaving near it must clear:
     * twice that */
    return rt_vec3_add_scaled(error_sum3(gamma_bound(11), radial, 0, *n, 0, *n), rt_vec3_abs(*n),
                              c->radius * tilt * tilt + gamma_bound(17) * (c->radius + rt_vec3_max_abs(f)));
}

/* A cap point (kept margin inside the rim) with its normal and error bound. */
static rt_vec3 cylinder_cap_point(const rt_cylinder *c, int part, rt_vec3 v, rt_real h_raw, rt_real margin,
                                  rt_vec3 *n, rt_vec3 *p, rt_real *h)
{
    rt_vec3 a = c->axis, radial;
    rt_real len = rt_vec3_length(v), rmax = c->radius > margin ? c->radius - margin : 0, spread;
    if (len > rmax)
        v = rt_vec3_scale(v, rmax / len);
    *h = part == RT_CYLINDER_TOP_CAP ? c->height : 0;
    *n = part == RT_CYLINDER_TOP_CAP ? a : rt_vec3_neg(a);
    radial = rt_across(v, a);
    *p = rt_vec3_add(rt_vec3_add_scaled(c->base, a, *h), radial);
    /* against base + a h + radial less its part along the axis, which is on
     * the cap's plane: that part is at most gamma(37) of the sums; and the
     * side's test takes points up to 8 eps (height + |h|) beyond the rim,
     * which a ray leaving near it must clear */
    spread = rt_vec3_dot(rt_vec3_abs(a), rt_vec3_add(rt_vec3_abs(v), rt_vec3_abs(radial)));
    return rt_vec3_scale(rt_vec3_abs(a), gamma_bound(37) * spread + gamma_bound(17) * (c->height + rt_rfabs(h_raw)));
}

void rt_cylinder_finish(const rt_cylinder *c, rt_ray r, rt_real t, int part, rt_hit *hit)
{
    rt_vec3 a = c->axis, f = rt_vec3_sub(rt_ray_at(r, t), c->base);
    rt_real h_raw = rt_vec3_dot(f, a), h;
    rt_vec3 v = rt_across(f, a);
    /* A point at a rim is kept this far inside the other face, so that a ray
     * spawned off one face cannot start, after rounding, beyond the other:
     * twice what rounding can move a point in any direction. */
    rt_vec3 apriori = cylinder_error_apriori(c), n, p, e;
    rt_real margin = 2 * (apriori.x + apriori.y + apriori.z);
    e = part == RT_CYLINDER_SIDE ? cylinder_side_point(c, f, v, h_raw, margin, &n, &p, &h)
                                 : cylinder_cap_point(c, part, v, h_raw, margin, &n, &p, &h);
    /* base + a h rounds twice, the final sum once more; and the query sees
     * an origin here through its offset from the base, f, and f.a, to within
     * gamma(2) |f| and gamma(6) |a| (|f|.|a|) */
    e = rt_vec3_add(e, error_sum3(gamma_bound(1), c->base, gamma_bound(2) * h, a, gamma_bound(1), p));
    e = rt_vec3_add(e, error_sum3(gamma_bound(2), f, gamma_bound(6) * rt_vec3_dot(rt_vec3_abs(f), rt_vec3_abs(a)), a,
                                  0, a));
    rt_hit_set(hit, t, p, n, e, c->material, RT_SHAPE_CYLINDER, r.direction);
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
