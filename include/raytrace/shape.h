/* Shapes: sphere, plane and finite capped cylinder.
 *
 * Each has rt_<shape>_intersect, the nearest hit in (t_min, t_max), and the
 * quadrics expose their roots so they can be checked against closed forms.
 * Roots come from the numerically stable quadratic: the discriminant is taken
 * from the distance between the ray's line and the centre (or axis), which
 * avoids cancellation for far or grazing rays, and the small root is c / q
 * with q = -(b + sign(b) sqrt(disc)) / 2 (see shape.c). Hit points are moved
 * back onto the surface and carry an error bound for rt_ray_spawn.
 *
 * The shapes' own direction vectors (plane normal, cylinder axis) must be unit
 * length; rt_scene_add_* checks and normalises them. */
#ifndef RAYTRACE_SHAPE_H
#define RAYTRACE_SHAPE_H

#include "ray.h"
#include "status.h"

typedef struct rt_sphere {
    rt_vec3 center;
    rt_real radius;    /* > 0 */
    uint32_t material; /* index into the scene's materials */
} rt_sphere;

/* The points p with normal . (p - point) = 0. */
typedef struct rt_plane {
    rt_vec3 point;
    rt_vec3 normal; /* unit; the outward side */
    uint32_t material;
} rt_plane;

/* A solid circular cylinder from base to base + axis * height, closed by two
 * flat caps. */
typedef struct rt_cylinder {
    rt_vec3 base;
    rt_vec3 axis;   /* unit */
    rt_real radius; /* > 0 */
    rt_real height; /* > 0 */
    uint32_t material;
} rt_cylinder;

static inline rt_sphere rt_sphere_make(rt_vec3 center, rt_real radius, uint32_t material)
{
    rt_sphere s;
    s.center = center;
    s.radius = radius;
    s.material = material;
    return s;
}

static inline rt_plane rt_plane_make(rt_vec3 point, rt_vec3 normal, uint32_t material)
{
    rt_plane p;
    p.point = point;
    p.normal = normal;
    p.material = material;
    return p;
}

static inline rt_cylinder rt_cylinder_make(rt_vec3 base, rt_vec3 axis, rt_real radius, rt_real height,
                                           uint32_t material)
{
    rt_cylinder c;
    c.base = base;
    c.axis = axis;
    c.radius = radius;
    c.height = height;
    c.material = material;
    return c;
}

/* Roots t of |origin + t dir - center| = radius, ascending, in t[0], t[1].
 * Returns 2 (a tangent ray gives a double root t[0] == t[1]) or 0 on a miss,
 * a zero direction, or one whose squared length is not a normal number
 * (|dir| outside about 1e-154 .. 1e154 in double, 1e-19 .. 1e19 in float;
 * rt_trace normalises its rays, so renders never meet this). */
int rt_sphere_roots(const rt_sphere *s, rt_ray r, rt_real t[2]);

/* Nearest hit with t_min < t < t_max: returns true and fills *hit. */
bool rt_sphere_intersect(const rt_sphere *s, rt_ray r, rt_real t_min, rt_real t_max, rt_hit *hit);

/* t = (N.P0 - N.o) / (N.d); returns false if the ray is parallel to the plane
 * or t is outside (t_min, t_max). */
bool rt_plane_intersect(const rt_plane *p, rt_ray r, rt_real t_min, rt_real t_max, rt_hit *hit);

/* Roots of the infinite cylinder's side (distance to the axis = radius),
 * ascending; 2 or 0 as for the sphere. A ray parallel to the axis has none. */
int rt_cylinder_roots(const rt_cylinder *c, rt_ray r, rt_real t[2]);

/* Nearest hit on the side (between the caps) or on either cap. */
bool rt_cylinder_intersect(const rt_cylinder *c, rt_ray r, rt_real t_min, rt_real t_max, rt_hit *hit);

/* The radius range of spheres and cylinders: round limits inside those
 * where radius^2, which the roots need, is still a positive finite rt_real
 * (radius^2 from 1e-322 to 1e308 in double, 1e-44 to 1e38 in float). */
#ifdef RT_REAL_FLOAT
#define RT_RADIUS_MIN ((rt_real)1e-22)
#define RT_RADIUS_MAX ((rt_real)1e19)
#else
#define RT_RADIUS_MIN ((rt_real)1e-161)
#define RT_RADIUS_MAX ((rt_real)1e154)
#endif

/* RT_OK if the shape is finite, its radius in [RT_RADIUS_MIN, RT_RADIUS_MAX],
 * its height > 0 and its direction unit length to within rounding; else
 * RT_ERR_INVALID_ARGUMENT. */
rt_status rt_sphere_check(const rt_sphere *s);
rt_status rt_plane_check(const rt_plane *p);
rt_status rt_cylinder_check(const rt_cylinder *c);

#endif
