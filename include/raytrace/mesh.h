/* Meshes: faces over shared vertices, and the normals given at their
 * corners, as model files hold them.
 *
 * The library reads Wavefront OBJ and PLY files (rt_mesh_parse_obj,
 * rt_mesh_parse_ply, rt_mesh_load;
 * see README, "Meshes") into an rt_mesh, splitting every polygon into
 * faces of three vertices; rt_scene_add_mesh then adds a mesh to
 * a scene, placed by an rt_transform. A mesh owns its arrays, allocated
 * through the allocator it was read with: free it with rt_mesh_free. */
#ifndef RAYTRACE_MESH_H
#define RAYTRACE_MESH_H

#include <stddef.h>
#include <stdint.h>
#include "alloc.h"
#include "api.h"
#include "load_options.h"
#include "status.h"
#include "vec3.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct rt_mesh {
    rt_vec3 *vertices;
    size_t n_vertices;
    /* three vertex indices a face, counter-clockwise seen from the outward
     * side (the order the file gives them in) */
    uint32_t *faces;
    size_t n_faces;
    /* normals as the file gives them (OBJ vn, PLY nx ny nz), of any
     * non-zero length; n_normals 0 if it gives none */
    rt_vec3 *normals;
    size_t n_normals;
    /* three normal indices a face, for its corners in the order of faces
     * (UINT32_MAX where the file gives a corner none: the readers give a
     * face all three or none; a face with any UINT32_MAX has no file
     * normals), or NULL if no face has any */
    uint32_t *face_normals;
    /* the material group of each face (an index into the groups' names), or
     * NULL if the file names no material (OBJ usemtl) */
    uint32_t *face_group;
    /* the groups' names, n_groups NUL-terminated strings one after another */
    char *group_names;
    size_t n_groups;
    /* the line of the file's first statement read and ignored on purpose
     * (OBJ mtllib: materials come from the scene, by usemtl name), 0 if none */
    int ignored_line;
    /* private: sizes of the allocations, and the readers' scratch */
    size_t cap_vertices, cap_normals, cap_faces, cap_face_normals, cap_face_group, size_names, cap_names;
    uint32_t *scratch;
    size_t cap_scratch;
    rt_allocator alloc;
} rt_mesh;

/* Parses size bytes of OBJ text (which may hold anything); name is used in
 * error messages. On success *out holds the mesh; on failure *out is empty
 * (safe to free) and *err (may be NULL) says FILE:LINE:COLUMN and what.
 * RT_ERR_PARSE: the text is wrong; RT_ERR_NO_MEMORY; RT_ERR_TOO_LARGE: more
 * than 2^32 - 2 vertices or faces. */
RT_API rt_status rt_mesh_parse_obj(const char *data, size_t size, const char *name, const rt_allocator *alloc,
                            rt_mesh *out, rt_error *err);

/* The same for PLY (ASCII, binary little- or big-endian): the vertex
 * element's x, y, z (and nx, ny, nz, as its normals) and the face
 * element's vertex_indices (or vertex_index) list; every other element and property is read past.
 * Errors in a binary body name the byte offset. */
RT_API rt_status rt_mesh_parse_ply(const char *data, size_t size, const char *name, const rt_allocator *alloc,
                            rt_mesh *out, rt_error *err);

/* Reads the model file at path by its extension (.obj or .ply, any case), with
 * opts' allocator, size limit and cancel callback (opts may be NULL):
 * RT_ERR_IO if it cannot be read or its format is not known, as
 * rt_scene_load_with otherwise. */
RT_API rt_status rt_mesh_load(const char *path, const rt_load_options *opts, rt_mesh *out, rt_error *err);

/* Frees the mesh's arrays and empties it; an empty (zeroed) mesh is fine. */
RT_API void rt_mesh_free(rt_mesh *mesh);

/* The name of group g (g < n_groups). */
RT_API const char *rt_mesh_group_name(const rt_mesh *mesh, size_t g);

/* Where a mesh goes: each vertex p becomes R (scale * p) + translate, the
 * product per coordinate first, then the rotation R by angle_deg about axis
 * (through the origin, counter-clockwise looking down the axis towards the
 * origin, the right-hand rule), then the translation. */
typedef struct rt_transform {
    rt_vec3 scale;     /* each non-zero; a negative one mirrors */
    rt_vec3 axis;      /* any non-zero length */
    rt_real angle_deg;
    rt_vec3 translate;
} rt_transform;

/* Scale 1, no rotation (axis +z, angle 0), no translation. */
RT_API rt_transform rt_transform_identity(void);

/* RT_OK if every value is finite, no scale is zero and the axis is not
 * zero-length; else RT_ERR_INVALID_ARGUMENT. */
RT_API rt_status rt_transform_check(const rt_transform *t);

/* The transformed point. */
RT_API rt_vec3 rt_transform_point(const rt_transform *t, rt_vec3 p);

/* The transformed normal direction: R (n / scale), the inverse transpose,
 * so that it stays perpendicular to the transformed surface; not unit
 * length. */
RT_API rt_vec3 rt_transform_normal(const rt_transform *t, rt_vec3 n);

/* How rt_scene_add_mesh shades a mesh's faces. */
typedef enum rt_mesh_shading {
    /* smooth where the file gives a face normals at its corners, flat where
     * it does not */
    RT_MESH_SHADING_FILE,
    /* smooth everywhere: where the file gives none, the normal at a vertex
     * is the mean of its faces' normals weighted by their angles there */
    RT_MESH_SHADING_SMOOTH,
    /* flat everywhere: the file's normals unused */
    RT_MESH_SHADING_FLAT
} rt_mesh_shading;

struct rt_scene;

/* Adds every face of the mesh as a triangle (shape.h), in the mesh's order,
 * each vertex placed by xf (NULL: as it is; a transform that mirrors, with
 * an odd number of negative scales, reverses each face's winding, so the
 * outward side stays outward) and shaded as `shading` says; normals are
 * placed by rt_transform_normal. A face whose file normals point, summed,
 * against its winding's normal is wound the other way: the file's normals
 * say which side is outward. A face with a normal
 * of no direction (zero-length, not finite) at a corner is flat. A face's material is group_material[g] for a face of group g
 * when group_material (n_groups entries) is not NULL and that entry is not
 * UINT32_MAX, else material. Faces with no area once placed
 * (rt_triangle_check) are dropped and counted in *dropped (may be NULL).
 * The scene keeps copies: the mesh may be freed after. RT_ERR_INVALID_ARGUMENT
 * for a transform rt_transform_check refuses, a vertex or normal index out
 * of range, a coordinate beyond RT_TRIANGLE_MAX once placed, an undefined
 * material or an unknown shading; RT_ERR_NO_MEMORY; on error the scene is
 * unchanged. */
RT_API rt_status rt_scene_add_mesh(struct rt_scene *scene, const rt_mesh *mesh, const rt_transform *xf,
                            uint32_t material, const uint32_t *group_material, rt_mesh_shading shading,
                            size_t *dropped);

/* The faces rt_scene_add_mesh has dropped from the scene (no area once
 * placed), over every mesh added: for a scene file, what its mesh
 * statements dropped. */
RT_API size_t rt_scene_dropped_faces(const struct rt_scene *scene);

#ifdef __cplusplus
}
#endif

#endif
