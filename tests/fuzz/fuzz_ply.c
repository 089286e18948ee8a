/* libFuzzer target: the PLY reader (rt_mesh_parse_ply) on any bytes; a mesh it
 * reads is added to a scene, placed by a mirroring transform, and
 * committed. */
#include <stddef.h>
#include <stdint.h>
#include "raytrace.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    rt_mesh m;
    rt_scene *s = NULL;
    rt_material mat = rt_material_rough(rt_vec3_splat(0.5), rt_vec3_splat(0), 1);
    rt_transform xf = rt_transform_identity();
    size_t dropped;
    xf.scale = rt_vec3_make(-2, 1, 1);
    xf.angle_deg = 30;
    if (rt_mesh_parse_ply((const char *)data, size, "fuzz.ply", NULL, &m, NULL) == RT_OK) {
        if (rt_scene_create(&s, NULL) == RT_OK && rt_scene_add_material(s, &mat, NULL) == RT_OK &&
            rt_scene_add_mesh(s, &m, &xf, 0, NULL, &dropped) == RT_OK)
            (void)rt_scene_commit(s);
        rt_scene_destroy(s);
    }
    rt_mesh_free(&m);
    return 0;
}
