/* Lights: directional (the seed's) and point, plus the scene's ambient term.
 *
 * A directional light sends radiance Le from the unit direction `direction`
 * (pointing from the surface towards the light) and is never farther than
 * infinity. A point light at `position` with intensity I delivers I / d^2 at
 * distance d. */
#ifndef RAYTRACE_LIGHT_H
#define RAYTRACE_LIGHT_H

#include "api.h"
#include "status.h"
#include "vec3.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum rt_light_kind {
    RT_LIGHT_DIRECTIONAL,
    RT_LIGHT_POINT
} rt_light_kind;

typedef struct rt_light {
    rt_light_kind kind;
    rt_vec3 direction; /* directional: unit, towards the light */
    rt_vec3 position;  /* point */
    rt_vec3 radiance;  /* directional: Le; point: intensity I */
} rt_light;

/* direction is normalised; it must be finite and non-zero (rt_light_check). */
RT_API rt_light rt_light_directional(rt_vec3 direction, rt_vec3 radiance);

RT_API rt_light rt_light_point(rt_vec3 position, rt_vec3 intensity);

/* What the light delivers at p: the unit direction towards it, its distance
 * (RT_INFINITY for a directional light) and the radiance arriving. For a
 * light that passes rt_light_check the radiance is finite: a point light's
 * I / d^2 saturates at RT_REAL_MAX where it would overflow, so a brighter or
 * nearer light never delivers less. Returns false when p is at a point
 * light's position. */
RT_API bool rt_light_sample(const rt_light *light, rt_vec3 p, rt_vec3 *to_light, rt_real *distance,
                     rt_vec3 *radiance);

/* RT_OK if finite, radiance >= 0 and a directional light's direction is unit
 * length; else RT_ERR_INVALID_ARGUMENT. */
RT_API rt_status rt_light_check(const rt_light *light);

#ifdef __cplusplus
}
#endif

#endif
