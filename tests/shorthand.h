/* Short names the unit tests build their vectors and shapes with. */
#ifndef RT_TEST_SHORTHAND_H
#define RT_TEST_SHORTHAND_H

#include <math.h>
#include "raytrace.h"

/* The next rt_real after x towards y. */
#ifdef RT_REAL_FLOAT
#define NEXTAFTER(x, y) nextafterf(x, y)
#else
#define NEXTAFTER(x, y) nextafter(x, y)
#endif

static inline rt_vec3 v3(rt_real x, rt_real y, rt_real z)
{
    return rt_vec3_make(x, y, z);
}

static inline rt_sphere sphere(rt_vec3 c, rt_real r, uint32_t m)
{
    return rt_sphere_make(c, r, m);
}

static inline rt_plane plane(rt_vec3 p, rt_vec3 n, uint32_t m)
{
    return rt_plane_make(p, n, m);
}

static inline rt_cylinder cylinder(rt_vec3 base, rt_vec3 axis, rt_real r, rt_real h, uint32_t m)
{
    return rt_cylinder_make(base, axis, r, h, m);
}

#endif
