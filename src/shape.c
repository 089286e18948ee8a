/* What the shape kinds share: the kind table, hit filling, boxes, and the
 * numerical method every kind follows.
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

/* Every public shape struct fits rti_any_shape (a negative array size
 * otherwise stops the build). */
#define FITS(KIND, name) typedef char fits_##name[sizeof(rt_##name) <= RTI_SHAPE_MAX_BYTES ? 1 : -1];
RT_SHAPE_KINDS(FITS)
#undef FITS

#define CLASS_ENTRY(KIND, name) &rti_shape_##name,
const rti_shape_class *const rti_shape_classes[RT_SHAPE_KIND_COUNT] = {RT_SHAPE_KINDS(CLASS_ENTRY)};
#undef CLASS_ENTRY

const char *rt_shape_kind_name(rt_shape_kind kind)
{
    return (unsigned)kind < RT_SHAPE_KIND_COUNT ? rti_shape_classes[kind]->name : "unknown";
}

rti_box rti_box_around(rt_vec3 lo, rt_vec3 hi)
{
    rti_box b;
    rt_real pad = 4 * RT_REAL_EPSILON * (rt_vec3_max_abs(lo) > rt_vec3_max_abs(hi) ? rt_vec3_max_abs(lo)
                                                                                    : rt_vec3_max_abs(hi));
    b.lo = rt_vec3_sub(lo, rt_vec3_splat(pad));
    b.hi = rt_vec3_add(hi, rt_vec3_splat(pad));
    return b;
}

bool rti_check_radius(rt_real r, const char *field, rti_refusal *why)
{
    return rti_check_positive(r, field, why) && rti_check_range(r, RT_RADIUS_MIN, RT_RADIUS_MAX, field, why);
}
