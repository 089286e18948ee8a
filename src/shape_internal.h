/* The shapes' intersection split in two, for the scene's loops: *_nearest
 * finds the nearest t in (t_min, t_max) and nothing else, *_finish fills the
 * hit for that t (called once per query, for the winner only). */
#ifndef RT_SHAPE_INTERNAL_H
#define RT_SHAPE_INTERNAL_H

#include "raytrace/shape.h"

/* Each coordinate of a finished hit point is within RT_HIT_ERROR_ULPS
 * machine epsilons of the magnitudes it was computed from (see shape.c). */
#define RT_HIT_ERROR_ULPS 16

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
