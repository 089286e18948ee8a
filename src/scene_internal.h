/* The scene's layout, shared by scene.c and trace.c. */
#ifndef RT_SCENE_INTERNAL_H
#define RT_SCENE_INTERNAL_H

#include "raytrace/scene.h"
#include "raytrace/trace.h"
#include "bvh_internal.h"

/* A sphere as the hot loop reads it. */
typedef struct rt_sphere_packed {
    rt_real cx, cy, cz, r2;
} rt_sphere_packed;

struct rt_scene {
    rt_allocator alloc;
    rt_material *materials;
    size_t n_materials, cap_materials;
    rt_sphere *spheres;
    size_t n_spheres, cap_spheres;
    rt_plane *planes;
    size_t n_planes, cap_planes;
    rt_cylinder *cylinders;
    size_t n_cylinders, cap_cylinders;
    rt_light *lights;
    size_t n_lights, cap_lights;
    rt_camera camera;
    rt_vec3 ambient, background;
    bool background_set;
    rt_render_options options;
    rt_accel accel;
    bool committed;
    /* built by rt_scene_commit: per bounded kind, a hierarchy (or a single
     * leaf) and the shapes in its leaf order */
    rt_bvh sphere_bvh, cylinder_bvh;
    rt_sphere_packed *sphere_data;
    rt_cylinder *cylinder_data;
};

/* rt_scene_intersect / rt_scene_occluded adding their work to *stats
 * (which may be NULL). */
bool rt_scene_intersect_counted(const rt_scene *scene, rt_ray r, rt_real t_min, rt_real t_max,
                                rt_hit *hit, rt_render_stats *stats);
bool rt_scene_occluded_counted(const rt_scene *scene, rt_ray r, rt_real t_min, rt_real t_max,
                               rt_render_stats *stats);

#endif
