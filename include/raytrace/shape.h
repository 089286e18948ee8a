/* Shapes: the kinds of RT_SHAPE_KINDS (shape_kinds.h), each with its struct,
 * its tests and its scene calls.
 *
 * Every kind has rt_<kind>_intersect, the nearest hit in (t_min, t_max),
 * rt_<kind>_check, and rt_scene_add_<kind> / rt_scene_<kind>s to add shapes
 * to a scene and read them back; the quadrics also expose their roots so
 * they can be checked against closed forms. Roots come from the numerically
 * stable quadratic: the discriminant is taken from the distance between the
 * ray's line and the centre (or axis), which avoids cancellation for far or
 * grazing rays, and the small root is c / q with q = -(b + sign(b) sqrt(disc))
 * / 2 (see src/shape.c). Hit points are moved back onto the surface and carry
 * an error bound for rt_ray_spawn.
 *
 * rt_scene_add_<kind> copies the shape in, normalising its direction vectors
 * (plane normal, cylinder axis; they may have any non-zero finite length),
 * and returns RT_ERR_INVALID_ARGUMENT for a non-finite value, a radius
 * outside [RT_RADIUS_MIN, RT_RADIUS_MAX], a height <= 0, a zero-length
 * direction or an undefined material index, RT_ERR_NO_MEMORY if the scene
 * cannot grow; on error the scene is unchanged. rt_scene_<kind>s gives the
 * kind's shapes in the order added (*count their number). The shapes'
 * checks take the stored form: direction vectors unit length. */
#ifndef RAYTRACE_SHAPE_H
#define RAYTRACE_SHAPE_H

#include <stddef.h>
#include "api.h"
#include "ray.h"
#include "status.h"

#ifdef __cplusplus
extern "C" {
#endif

struct rt_scene;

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

/* ---- sphere: |p - center| = radius (src/shape_sphere.c) ---- */

typedef struct rt_sphere {
    rt_vec3 center;
    rt_real radius;    /* in [RT_RADIUS_MIN, RT_RADIUS_MAX] */
    uint32_t material; /* index into the scene's materials */
} rt_sphere;

static inline rt_sphere rt_sphere_make(rt_vec3 center, rt_real radius, uint32_t material)
{
    rt_sphere s;
    s.center = center;
    s.radius = radius;
    s.material = material;
    return s;
}

/* Roots t of |origin + t dir - center| = radius, ascending, in t[0], t[1].
 * Returns 2 (a tangent ray gives a double root t[0] == t[1]) or 0 on a miss,
 * a zero direction, or one whose squared length is not a normal number
 * (|dir| outside about 1e-154 .. 1e154 in double, 1e-19 .. 1e19 in float;
 * rt_trace normalises its rays, so renders never meet this). */
RT_API int rt_sphere_roots(const rt_sphere *s, rt_ray r, rt_real t[2]);

/* Nearest hit with t_min < t < t_max: returns true and fills *hit. */
RT_API bool rt_sphere_intersect(const rt_sphere *s, rt_ray r, rt_real t_min, rt_real t_max, rt_hit *hit);

/* RT_OK if the centre is finite and the radius in range. */
RT_API rt_status rt_sphere_check(const rt_sphere *s);

RT_API rt_status rt_scene_add_sphere(struct rt_scene *scene, rt_sphere sphere);
RT_API const rt_sphere *rt_scene_spheres(const struct rt_scene *scene, size_t *count);

/* ---- plane: normal . (p - point) = 0, unbounded (src/shape_plane.c) ---- */

typedef struct rt_plane {
    rt_vec3 point;
    rt_vec3 normal; /* the outward side; unit once in a scene */
    uint32_t material;
} rt_plane;

static inline rt_plane rt_plane_make(rt_vec3 point, rt_vec3 normal, uint32_t material)
{
    rt_plane p;
    p.point = point;
    p.normal = normal;
    p.material = material;
    return p;
}

/* t = (N.P0 - N.o) / (N.d); returns false if the ray is parallel to the plane
 * or t is outside (t_min, t_max). */
RT_API bool rt_plane_intersect(const rt_plane *p, rt_ray r, rt_real t_min, rt_real t_max, rt_hit *hit);

/* RT_OK if the point is finite and the normal unit length to within rounding. */
RT_API rt_status rt_plane_check(const rt_plane *p);

RT_API rt_status rt_scene_add_plane(struct rt_scene *scene, rt_plane plane);
RT_API const rt_plane *rt_scene_planes(const struct rt_scene *scene, size_t *count);

/* ---- cylinder: solid, from base to base + axis height, closed by two flat
 * caps (src/shape_cylinder.c) ---- */

typedef struct rt_cylinder {
    rt_vec3 base;
    rt_vec3 axis;   /* unit once in a scene */
    rt_real radius; /* in [RT_RADIUS_MIN, RT_RADIUS_MAX] */
    rt_real height; /* > 0 */
    uint32_t material;
} rt_cylinder;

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

/* Roots of the infinite cylinder's side (distance to the axis = radius),
 * ascending; 2 or 0 as for the sphere. A ray parallel to the axis has none. */
RT_API int rt_cylinder_roots(const rt_cylinder *c, rt_ray r, rt_real t[2]);

/* Nearest hit on the side (between the caps) or on either cap. */
RT_API bool rt_cylinder_intersect(const rt_cylinder *c, rt_ray r, rt_real t_min, rt_real t_max, rt_hit *hit);

/* RT_OK if the base is finite, the axis unit length to within rounding, the
 * radius in range and the height finite and > 0. */
RT_API rt_status rt_cylinder_check(const rt_cylinder *c);

RT_API rt_status rt_scene_add_cylinder(struct rt_scene *scene, rt_cylinder cylinder);
RT_API const rt_cylinder *rt_scene_cylinders(const struct rt_scene *scene, size_t *count);

/* ---- triangle: flat, one-sided in its normal only: its outward side is
 * the one from which a, b, c run counter-clockwise, normal (b - a) x (c - a)
 * (src/shape_triangle.c); shaded flat, or smooth with normals given at its
 * vertices ---- */

/* The largest coordinate of a triangle's vertex, so that the products of
 * three coordinates the intersection takes stay finite (with room for ray
 * origins far beyond the triangle). */
#ifdef RT_REAL_FLOAT
#define RT_TRIANGLE_MAX ((rt_real)1e12)
#else
#define RT_TRIANGLE_MAX ((rt_real)1e30)
#endif

typedef struct rt_triangle {
    rt_vec3 a, b, c;
    uint32_t material;
    /* 1: shaded smooth, with the normal interpolated across the triangle
     * from n[0], n[1], n[2], unit normals at a, b and c on the outward side
     * (kept in float, in either build: they only shade); 0: flat, n unused */
    uint32_t smooth;
    float n[3][3];
} rt_triangle;

/* A flat triangle. */
RT_API rt_triangle rt_triangle_make(rt_vec3 a, rt_vec3 b, rt_vec3 c, uint32_t material);

/* A smooth one, of normals na, nb, nc at a, b, c (any non-zero length: made
 * unit here). */
RT_API rt_triangle rt_triangle_make_smooth(rt_vec3 a, rt_vec3 b, rt_vec3 c, rt_vec3 na, rt_vec3 nb, rt_vec3 nc,
                                    uint32_t material);

/* Nearest hit with t_min < t < t_max, by the watertight test (Woop, Benthin
 * and Wald 2013): a ray through an edge or a vertex shared by two triangles
 * hits at least one of them, at any scale. A hit whose |t| is within the
 * test's own rounding bound (a ray starting on the triangle) is refused. */
RT_API bool rt_triangle_intersect(const rt_triangle *tri, rt_ray r, rt_real t_min, rt_real t_max, rt_hit *hit);

/* The same test for 0 < t: true on a hit, with its t and the barycentric
 * coordinates of the hit point (the weights of a, b, c, each in [0, 1],
 * summing to 1 within rounding). */
RT_API bool rt_triangle_barycentrics(const rt_triangle *tri, rt_ray r, rt_real *t, rt_real b[3]);

/* RT_OK if every coordinate is in [-RT_TRIANGLE_MAX, RT_TRIANGLE_MAX] and
 * the triangle has an area: (b - a) x (c - a) is not zero in rt_real
 * (three vertices on one line, or two equal, are refused); if smooth is
 * set, it is 1 and each normal is finite and not zero-length. */
RT_API rt_status rt_triangle_check(const rt_triangle *tri);

RT_API rt_status rt_scene_add_triangle(struct rt_scene *scene, rt_triangle triangle);
RT_API const rt_triangle *rt_scene_triangles(const struct rt_scene *scene, size_t *count);

#ifdef __cplusplus
}
#endif

#endif
