/* Spawning secondary rays without self-intersection.
 *
 * Each shape moves its hit point back onto the surface and bounds the
 * remaining error of every coordinate by hit->error (the roundings that
 * computed it, see shape.c). The spawned origin is the point moved along the
 * normal by that bound projected on the normal, sum |n_i| error_i, the
 * farthest the surface can be along the normal, with each coordinate then
 * stepped one more ulp away from the surface so that rounding in the addition
 * cannot pull it back (pbrt-v4's OffsetRayOrigin). Because the bound scales
 * with the coordinates, it holds at any scene scale. */
#include <string.h>
#include "raytrace/ray.h"

#ifdef RT_REAL_FLOAT
typedef uint32_t rt_real_bits;
#else
typedef uint64_t rt_real_bits;
#endif

#define SIGN_BIT ((rt_real_bits)1 << (8 * sizeof(rt_real_bits) - 1))

/* The neighbour of v one ulp towards +infinity (up) or -infinity, by stepping
 * its bit pattern: IEEE values of one sign are ordered like their patterns,
 * so the pattern grows by one when the step leaves zero (its sign bit differs
 * from up) and shrinks by one otherwise. A zero is taken as +0 going up and
 * -0 going down, so it steps to the smallest subnormal of that sign.
 * Infinities and NaN stay as they are. */
static rt_real next_float(rt_real v, bool up)
{
    rt_real_bits b;
    bool negative;
    if (!rt_real_is_finite(v))
        return v;
    memcpy(&b, &v, sizeof b);
    if (v == 0)
        b = up ? 0 : SIGN_BIT;
    negative = (b & SIGN_BIT) != 0;
    b = negative != up ? b + 1 : b - 1;
    memcpy(&v, &b, sizeof v);
    return v;
}

static rt_real step_away(rt_real v, rt_real direction)
{
    return direction == 0 ? v : next_float(v, direction > 0);
}

rt_ray rt_ray_spawn(const rt_hit *hit, rt_vec3 dir)
{
    rt_vec3 n = hit->normal;
    rt_real d = rt_vec3_dot(rt_vec3_abs(n), hit->error);
    rt_vec3 off, o;
    if (rt_vec3_dot(dir, n) < 0)
        n = rt_vec3_neg(n);
    off = rt_vec3_scale(n, d);
    o = rt_vec3_add(hit->point, off);
    /* by the normal's signs, not the offset's: a point computed exactly has
     * a zero bound, and must still leave the surface */
    o.x = step_away(o.x, n.x);
    o.y = step_away(o.y, n.y);
    o.z = step_away(o.z, n.z);
    return rt_ray_make(o, dir);
}
