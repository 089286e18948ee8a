/* rt_vec3: a point, direction or RGB radiance, with its math inline.
 *
 * Small and passed by value. Operations never allocate; rt_vec3_normalize of a
 * zero vector returns it unchanged rather than NaN, and rt_vec3_refract says in
 * its return value when there is no refracted direction. */
#ifndef RAYTRACE_VEC3_H
#define RAYTRACE_VEC3_H

#include <stdbool.h>
#include "real.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct rt_vec3 {
    rt_real x, y, z;
} rt_vec3;

static inline rt_vec3 rt_vec3_make(rt_real x, rt_real y, rt_real z)
{
    rt_vec3 r;
    r.x = x;
    r.y = y;
    r.z = z;
    return r;
}

static inline rt_vec3 rt_vec3_splat(rt_real s)
{
    return rt_vec3_make(s, s, s);
}

static inline rt_vec3 rt_vec3_add(rt_vec3 a, rt_vec3 b)
{
    return rt_vec3_make(a.x + b.x, a.y + b.y, a.z + b.z);
}

static inline rt_vec3 rt_vec3_sub(rt_vec3 a, rt_vec3 b)
{
    return rt_vec3_make(a.x - b.x, a.y - b.y, a.z - b.z);
}

static inline rt_vec3 rt_vec3_neg(rt_vec3 a)
{
    return rt_vec3_make(-a.x, -a.y, -a.z);
}

static inline rt_vec3 rt_vec3_scale(rt_vec3 v, rt_real s)
{
    return rt_vec3_make(v.x * s, v.y * s, v.z * s);
}

/* Componentwise product (radiance times reflectance). */
static inline rt_vec3 rt_vec3_mul(rt_vec3 a, rt_vec3 b)
{
    return rt_vec3_make(a.x * b.x, a.y * b.y, a.z * b.z);
}

/* a + b * s, evaluated as two rounded operations (no fused multiply-add). */
static inline rt_vec3 rt_vec3_add_scaled(rt_vec3 a, rt_vec3 b, rt_real s)
{
    return rt_vec3_make(a.x + b.x * s, a.y + b.y * s, a.z + b.z * s);
}

static inline rt_real rt_vec3_dot(rt_vec3 a, rt_vec3 b)
{
    return a.x * b.x + a.y * b.y + a.z * b.z;
}

static inline rt_vec3 rt_vec3_cross(rt_vec3 a, rt_vec3 b)
{
    return rt_vec3_make(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
}

static inline rt_real rt_vec3_length2(rt_vec3 v)
{
    return rt_vec3_dot(v, v);
}

static inline rt_real rt_vec3_length(rt_vec3 v)
{
    return rt_real_sqrt(rt_vec3_dot(v, v));
}

/* v / |v|; a zero vector is returned unchanged. */
static inline rt_vec3 rt_vec3_normalize(rt_vec3 v)
{
    rt_real len = rt_vec3_length(v);
    return len > 0 ? rt_vec3_scale(v, 1 / len) : v;
}

static inline rt_vec3 rt_vec3_abs(rt_vec3 v)
{
    return rt_vec3_make(rt_real_fabs(v.x), rt_real_fabs(v.y), rt_real_fabs(v.z));
}

static inline rt_vec3 rt_vec3_min(rt_vec3 a, rt_vec3 b)
{
    return rt_vec3_make(a.x < b.x ? a.x : b.x, a.y < b.y ? a.y : b.y, a.z < b.z ? a.z : b.z);
}

static inline rt_vec3 rt_vec3_max(rt_vec3 a, rt_vec3 b)
{
    return rt_vec3_make(a.x > b.x ? a.x : b.x, a.y > b.y ? a.y : b.y, a.z > b.z ? a.z : b.z);
}

/* The largest of |x|, |y|, |z|. */
static inline rt_real rt_vec3_max_abs(rt_vec3 v)
{
    rt_vec3 a = rt_vec3_abs(v);
    rt_real m = a.x > a.y ? a.x : a.y;
    return m > a.z ? m : a.z;
}

static inline bool rt_vec3_is_finite(rt_vec3 v)
{
    return rt_real_is_finite(v.x) && rt_real_is_finite(v.y) && rt_real_is_finite(v.z);
}

/* Mirror direction of d about the unit normal n: d - 2 (d.n) n. */
static inline rt_vec3 rt_vec3_reflect(rt_vec3 d, rt_vec3 n)
{
    return rt_vec3_add_scaled(d, n, -2 * rt_vec3_dot(d, n));
}

/* Refracts the unit direction d through a surface with unit normal n facing
 * against d (d.n <= 0), where eta = n_incident / n_transmitted (Snell's law
 * sin_t = eta sin_i). Writes the unit transmitted direction to *out and
 * returns true, or returns false under total internal reflection. */
static inline bool rt_vec3_refract(rt_vec3 d, rt_vec3 n, rt_real eta, rt_vec3 *out)
{
    rt_real cos_i = -rt_vec3_dot(d, n);
    rt_real k = 1 - eta * eta * (1 - cos_i * cos_i);
    if (k < 0)
        return false;
    *out = rt_vec3_add(rt_vec3_scale(d, eta), rt_vec3_scale(n, eta * cos_i - rt_real_sqrt(k)));
    return true;
}

#ifdef __cplusplus
}
#endif

#endif
