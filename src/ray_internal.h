/* The spawned origin of rt_ray_spawn (ray.c) as an inline function of
 * values, so the stream tracer (stream.c) spawns a level's rays in a loop
 * the compiler vectorises, with the same bits.
 *
 * Each shape moves its hit point back onto the surface and bounds the
 * remaining error of every coordinate by hit->error (the roundings that
 * computed it, see shape.c). The spawned origin is the point moved along the
 * normal by that bound projected on the normal, sum |n_i| error_i, the
 * farthest the surface can be along the normal, with each coordinate then
 * stepped one more ulp away from the surface so that rounding in the addition
 * cannot pull it back (pbrt-v4's OffsetRayOrigin). Because the bound scales
 * with the coordinates, it holds at any scene scale. */
#ifndef RTI_RAY_INTERNAL_H
#define RTI_RAY_INTERNAL_H

#include <string.h>
#include "raytrace/ray.h"
#include "hidden_internal.h"

RTI_HIDDEN_BEGIN

#ifdef RT_REAL_FLOAT
typedef uint32_t rti_real_bits;
#else
typedef uint64_t rti_real_bits;
#endif

#define RTI_SIGN_BIT ((rti_real_bits)1 << (8 * sizeof(rti_real_bits) - 1))

/* The neighbour of v one ulp towards +infinity (up) or -infinity, by stepping
 * its bit pattern: IEEE values of one sign are ordered like their patterns,
 * so the pattern grows by one when the step leaves zero (its sign bit differs
 * from up) and shrinks by one otherwise. A zero is taken as +0 going up and
 * -0 going down, so it steps to the smallest subnormal of that sign.
 * Infinities and NaN stay as they are. Without a branch, so that a loop
 * over lanes vectorises. */
RTI_INLINE rt_real rti_next_float(rt_real v, bool up)
{
    rti_real_bits b, s;
    rt_real r;
    memcpy(&b, &v, sizeof b);
    b = v == 0 ? (up ? 0 : RTI_SIGN_BIT) : b;
    s = (b & RTI_SIGN_BIT) != 0;
    b = s != (rti_real_bits)up ? b + 1 : b - 1;
    memcpy(&r, &b, sizeof r);
    return rt_real_is_finite(v) ? r : v;
}

/* v stepped one ulp the way direction points; v itself where it is 0. */
RTI_INLINE rt_real rti_step_away(rt_real v, rt_real direction)
{
    return direction == 0 ? v : rti_next_float(v, direction > 0);
}

/* The origin of a ray leaving point (of outward normal n and error bound
 * error) in direction dir. */
RTI_INLINE rt_vec3 rti_spawn_origin(rt_vec3 point, rt_vec3 n, rt_vec3 error, rt_vec3 dir)
{
    rt_real d = rt_vec3_dot(rt_vec3_abs(n), error);
    rt_vec3 o;
    if (rt_vec3_dot(dir, n) < 0)
        n = rt_vec3_neg(n);
    o = rt_vec3_add(point, rt_vec3_scale(n, d));
    /* by the normal's signs, not the offset's: a point computed exactly has
     * a zero bound, and must still leave the surface */
    return rt_vec3_make(rti_step_away(o.x, n.x), rti_step_away(o.y, n.y), rti_step_away(o.z, n.z));
}

RTI_HIDDEN_END

#endif
