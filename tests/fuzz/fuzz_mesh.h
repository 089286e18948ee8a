/* What the model-file fuzz targets (fuzz_obj.c, fuzz_ply.c) do with a mesh
 * their reader takes: add it to a scene, placed by a mirroring and turning
 * transform, and commit it; then free it. */
#ifndef FUZZ_MESH_H
#define FUZZ_MESH_H

#include <stddef.h>
#include <stdint.h>
#include "raytrace.h"

typedef rt_status (*mesh_parse_fn)(const char *data, size_t size, const char *name, const rt_allocator *alloc,
                                   rt_mesh *out, rt_error *err);

static int fuzz_mesh(mesh_parse_fn parse, const uint8_t *data, size_t size)
{
    rt_mesh m;
    rt_scene *s = NULL;
    rt_material mat = rt_material_rough(rt_vec3_splat(0.5), rt_vec3_splat(0), 1);
    rt_transform xf = rt_transform_identity();
    size_t dropped;
    xf.scale = rt_vec3_make(-2, 1, 1);
    xf.angle_deg = 30;
    if (parse((const char *)data, size, "fuzz", NULL, &m, NULL) == RT_OK) {
        if (rt_scene_create(&s, NULL) == RT_OK && rt_scene_add_material(s, &mat, NULL) == RT_OK &&
            rt_scene_add_mesh(s, &m, &xf, 0, NULL, RT_MESH_SHADING_SMOOTH, &dropped) == RT_OK)
            (void)rt_scene_commit(s);
        rt_scene_destroy(s);
    }
    rt_mesh_free(&m);
    return 0;
}

#endif
