/* rt_scene: the world to render: shapes, materials, lights, ambient and
 * background radiance. How to look at it (camera, options) is a render job
 * (render.h).
 *
 * Build a scene with the rt_scene_add_* calls (each copies its argument),
 * then rt_scene_commit() it: commit checks the scene and prepares it for
 * tracing. Every change after that needs another commit before tracing
 * (rt_render says RT_ERR_NOT_COMMITTED; the queries below hit nothing).
 * Shapes are kept per kind, so a query only visits the kinds a scene has.
 * A committed scene is never modified by tracing: several renders may read it. */
#ifndef RAYTRACE_SCENE_H
#define RAYTRACE_SCENE_H

#include <stddef.h>
#include "alloc.h"
#include "api.h"
#include "light.h"
#include "material.h"
#include "shape.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct rt_scene rt_scene;

/* How rt_scene_commit organises the shapes of each bounded kind (spheres,
 * cylinders): a bounding volume hierarchy, or a plain loop behind one
 * bounding sphere. AUTO uses the hierarchy for a kind with at least
 * RT_ACCEL_BVH_MIN shapes: `make bench` (its breakeven section) measures the
 * two break even at about 17 spheres, the hierarchy at least 13% faster from
 * 24. Unbounded kinds (planes) are always a loop. */
typedef enum rt_accel {
    RT_ACCEL_AUTO,
    RT_ACCEL_FLAT,
    RT_ACCEL_BVH
} rt_accel;

#define RT_ACCEL_BVH_MIN 16

/* Creates an empty scene, ambient and background black. alloc may be NULL
 * (realloc/free); the scene keeps a copy and uses it for all its memory. */
RT_API rt_status rt_scene_create(rt_scene **out, const rt_allocator *alloc);

/* Frees the scene and everything it owns; NULL is allowed. */
RT_API void rt_scene_destroy(rt_scene *scene);

/* Copies the material in; its index (0, 1, 2, ... in order) goes to *id if id
 * is not NULL. RT_ERR_INVALID_ARGUMENT if rt_material_check fails,
 * RT_ERR_TOO_LARGE beyond 2^32 - 2 materials. */
RT_API rt_status rt_scene_add_material(rt_scene *scene, const rt_material *m, uint32_t *id);

/* Shapes are added, and read back, by the calls of their kinds in shape.h
 * (rt_scene_add_<kind>, rt_scene_<kind>s). */

/* Copies the light in (a directional light's direction is normalised). */
RT_API rt_status rt_scene_add_light(rt_scene *scene, rt_light light);

/* Ambient radiance La (>= 0, finite). */
RT_API rt_status rt_scene_set_ambient(rt_scene *scene, rt_vec3 la);

/* Radiance of rays that hit nothing (>= 0, finite). Until set, it follows
 * the ambient radiance, as in the seed program. */
RT_API rt_status rt_scene_set_background(rt_scene *scene, rt_vec3 bg);

RT_API rt_vec3 rt_scene_ambient(const rt_scene *scene);
RT_API rt_vec3 rt_scene_background(const rt_scene *scene);

/* Read access to what the scene holds; *count receives the number. */
RT_API const rt_material *rt_scene_materials(const rt_scene *scene, size_t *count);
RT_API const rt_light *rt_scene_lights(const rt_scene *scene, size_t *count);

/* Chooses the organisation the next commit builds (default RT_ACCEL_AUTO). */
RT_API void rt_scene_set_accel(rt_scene *scene, rt_accel accel);

/* Prepares the scene for tracing: builds the per-kind structures. RT_ERR_NO_MEMORY leaves it uncommitted
 * and otherwise intact. */
RT_API rt_status rt_scene_commit(rt_scene *scene);

/* The same, asking cancel(ud) (may be NULL) at every node of the hierarchies
 * it builds, so a commit of 10^6 shapes stops within milliseconds:
 * RT_ERR_CANCELLED, and the scene is left uncommitted and otherwise intact. */
RT_API rt_status rt_scene_commit_with(rt_scene *scene, rt_cancel_fn cancel, void *ud);

/* True if the scene is committed and unchanged since. */
RT_API bool rt_scene_is_committed(const rt_scene *scene);

/* Nearest hit with t_min < t < t_max over every shape of a committed scene;
 * fills *hit (with the shape's kind and index) and returns true. */
RT_API bool rt_scene_intersect(const rt_scene *scene, rt_ray r, rt_real t_min, rt_real t_max, rt_hit *hit);

/* True if any shape lies on the ray with t_min < t < t_max (shadow rays);
 * stops at the first one found. */
RT_API bool rt_scene_occluded(const rt_scene *scene, rt_ray r, rt_real t_min, rt_real t_max);

#ifdef __cplusplus
}
#endif

#endif
