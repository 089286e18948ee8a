/* rt_ray and rt_hit: a half-line and what it struck.
 *
 * A ray is origin + t * direction; the direction need not be unit length
 * (t is then measured in units of it). Queries take an open interval
 * (t_min, t_max) and each closer hit shrinks t_max, so the nearest one wins.
 * rt_ray_spawn starts a secondary ray on a surface without hitting that
 * surface again, at any scene scale. */
#ifndef RAYTRACE_RAY_H
#define RAYTRACE_RAY_H

#include <stdint.h>
#include "api.h"
#include "shape_kinds.h"
#include "vec3.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct rt_ray {
    rt_vec3 origin;
    rt_vec3 direction;
} rt_ray;

typedef struct rt_hit {
    rt_real t;          /* ray parameter of the hit */
    rt_vec3 point;      /* the hit point, moved onto the surface */
    rt_vec3 normal;     /* unit outward geometric normal */
    rt_vec3 shading;    /* unit outward shading normal: on a smooth
                           triangle, the one interpolated from its vertex
                           normals; else the same as normal */
    rt_vec3 error;      /* per coordinate, a bound on the distance of point
                           from a point of the exact surface: the rounding
                           that computed it (see rt_ray_spawn) */
    uint32_t material;  /* material index, as given to the shape */
    uint32_t shape;     /* index of the shape within its kind, in a scene */
    rt_shape_kind kind; /* what was hit */
    bool outside;       /* the ray arrived from the outward side */
} rt_hit;

static inline rt_ray rt_ray_make(rt_vec3 origin, rt_vec3 direction)
{
    rt_ray r;
    r.origin = origin;
    r.direction = direction;
    return r;
}

/* origin + t * direction */
static inline rt_vec3 rt_ray_at(rt_ray r, rt_real t)
{
    return rt_vec3_add_scaled(r.origin, r.direction, t);
}

/* A ray leaving hit->point in direction dir. The origin is pushed off the
 * surface, to the side dir points to, by hit->error projected on the normal,
 * sum |n_i| error_i, and each moved coordinate is then rounded one more ulp
 * away from the surface, so a query with t_min = 0 cannot find the surface
 * it left. */
RT_API rt_ray rt_ray_spawn(const rt_hit *hit, rt_vec3 dir);

#ifdef __cplusplus
}
#endif

#endif
