/* The shapes' intersection split in two, for the scene's loops: *_nearest
 * finds the nearest t in (t_min, t_max) and nothing else, *_finish fills the
 * hit for that t (called once per query, for the winner only). */
#ifndef RT_SHAPE_INTERNAL_H
#define RT_SHAPE_INTERNAL_H

#include "raytrace/shape.h"

/* Roots of |f + t d|^2 = r2, given a = d.d and inv_a = 1 / a: returns 2
 * (ascending in t[0], t[1]) or 0 (see shape.c for the formulation). Shared by
 * every sphere and cylinder test so all paths give the same bits. */
static inline int rt_quadric_roots(rt_vec3 f, rt_vec3 d, rt_real a, rt_real inv_a, rt_real r2,
                                   rt_real t[2])
{
    rt_real b = -rt_vec3_dot(f, d);
    rt_vec3 l = rt_vec3_add_scaled(f, d, b * inv_a);
    rt_real disc = r2 - rt_vec3_dot(l, l);
    rt_real c, q;
    if (!(disc >= 0) || !(a > 0))
        return 0;
    c = rt_vec3_dot(f, f) - r2;
    q = b + rt_rcopysign(rt_rsqrt(a * disc), b);
    if (q == 0) { /* b = 0 and disc = 0: touching at t = 0 */
        t[0] = t[1] = 0;
        return 2;
    }
    t[0] = c / q;
    t[1] = q * inv_a;
    if (t[0] > t[1]) {
        rt_real tmp = t[0];
        t[0] = t[1];
        t[1] = tmp;
    }
    return 2;
}

/* The nearest of the two roots inside (t_min, t_max). */
static inline bool rt_roots_nearest(int n, const rt_real root[2], rt_real t_min, rt_real t_max, rt_real *t)
{
    if (n && root[0] > t_min && root[0] < t_max) {
        *t = root[0];
        return true;
    }
    if (n && root[1] > t_min && root[1] < t_max) {
        *t = root[1];
        return true;
    }
    return false;
}

/* Which part of a cylinder was hit. */
enum { RT_CYLINDER_SIDE = 0, RT_CYLINDER_BASE_CAP = 1, RT_CYLINDER_TOP_CAP = 2 };

bool rt_sphere_nearest(const rt_sphere *s, rt_ray r, rt_real t_min, rt_real t_max, rt_real *t);
void rt_sphere_finish(const rt_sphere *s, rt_ray r, rt_real t, rt_hit *hit);

bool rt_plane_nearest(const rt_plane *p, rt_ray r, rt_real t_min, rt_real t_max, rt_real *t);
void rt_plane_finish(const rt_plane *p, rt_ray r, rt_real t, rt_hit *hit);

bool rt_cylinder_nearest(const rt_cylinder *c, rt_ray r, rt_real t_min, rt_real t_max, rt_real *t,
                         int *part);
void rt_cylinder_finish(const rt_cylinder *c, rt_ray r, rt_real t, int part, rt_hit *hit);

#endif
