/* The scene's layout, shared by scene.c, the shape kinds and the tracer. */
#ifndef RTI_SCENE_INTERNAL_H
#define RTI_SCENE_INTERNAL_H

#include "raytrace/mesh.h"
#include "raytrace/scene.h"
#include "raytrace/stats.h"
#include "accel_internal.h"
#include "hidden_internal.h"

RTI_HIDDEN_BEGIN

/* A growable array of one kind's shapes, in the order they were added. */
typedef struct rti_shape_array {
    void *data;
    size_t count, cap;
} rti_shape_array;

struct rt_scene {
    rt_allocator alloc;
    rt_material *materials;
    size_t n_materials, cap_materials;
    rti_shape_array shapes[RT_SHAPE_KIND_COUNT];
    size_t dropped_faces; /* by rt_scene_add_mesh, in all */
    rt_light *lights;
    size_t n_lights, cap_lights;
    rt_vec3 ambient, background;
    bool background_set;
    rt_accel accel_mode;
    bool committed;
    rti_accel accel; /* built by rt_scene_commit */
};

/* rt_scene_add_material, saying why a material is refused. */
rt_status rti_scene_add_material(rt_scene *scene, const rt_material *m, uint32_t *id, rti_refusal *why);

/* rt_scene_add_light, rt_scene_set_ambient and rt_scene_set_background,
 * saying why a value is refused. */
rt_status rti_scene_add_light(rt_scene *scene, rt_light light, rti_refusal *why);
rt_status rti_scene_set_ambient(rt_scene *scene, rt_vec3 la, rti_refusal *why);
rt_status rti_scene_set_background(rt_scene *scene, rt_vec3 bg, rti_refusal *why);

/* Copies the shape of the given kind in, after its class's prepare (which
 * normalises and checks it) and a check of its material index; on a refusal
 * *why (may be NULL) says what, and the scene is unchanged. */
rt_status rti_scene_add_shape(rt_scene *scene, rt_shape_kind kind, const void *shape, rti_refusal *why);

/* rt_scene_add_mesh (mesh.h), saying which face (*face) is refused and why. */
rt_status rti_scene_add_mesh(rt_scene *scene, const rt_mesh *mesh, const rt_transform *xf, uint32_t material,
                             const uint32_t *group_material, rt_mesh_shading shading, size_t *dropped, size_t *face,
                             rti_refusal *why);

/* The shapes of one kind, in the order added; *count receives the number. */
const void *rti_scene_shapes(const rt_scene *scene, rt_shape_kind kind, size_t *count);

/* rt_scene_intersect / rt_scene_occluded adding their work to *stats
 * (which may be NULL). */
bool rti_scene_intersect(const rt_scene *scene, const rt_ray *r, rt_real t_min, rt_real t_max, rt_hit *hit,
                         rt_render_stats *stats);
bool rti_scene_occluded(const rt_scene *scene, const rt_ray *r, rt_real t_min, rt_real t_max,
                        rt_render_stats *stats);

/* The hits of a batch after rti_accel_query_batch, sorted by the material
 * kind of the shape hit (misses last): hit j is the batch's lane[j], and
 * out gets its shape, material and surface at j (a miss's are left as they
 * are); the hits of material kind m are seg[m] .. seg[m + 1] - 1, the
 * misses seg[RT_MATERIAL_KIND_COUNT] .. b->n - 1. Within a kind they are
 * sorted by shape kind, so each shape kind's finish_batch runs over a range.
 * scratch holds 3 b->n values. */
void rti_scene_hits_sorted(const rt_scene *scene, const rti_batch *b, uint32_t *scratch, uint32_t *lane,
                           const rti_surface_lanes *out, size_t *seg);

RTI_HIDDEN_END

#endif
