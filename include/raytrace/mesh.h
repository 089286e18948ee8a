/* Meshes: flat faces over shared vertices, as model files hold them.
 *
 * The library reads Wavefront OBJ and PLY files (rt_mesh_parse_obj,
 * rt_mesh_parse_ply, rt_mesh_load;
 * see README, "Meshes") into an rt_mesh, splitting every polygon into
 * faces of three vertices; rt_scene_add_mesh (shape.h) then adds a mesh to
 * a scene, placed by an rt_transform. A mesh owns its arrays, allocated
 * through the allocator it was read with: free it with rt_mesh_free. */
#ifndef RAYTRACE_MESH_H
#define RAYTRACE_MESH_H

#include <stddef.h>
#include <stdint.h>
#include "alloc.h"
#include "load_options.h"
#include "status.h"
#include "vec3.h"

typedef struct rt_mesh {
    rt_vec3 *vertices;
    size_t n_vertices;
    /* three vertex indices a face, counter-clockwise seen from the outward
     * side (the order the file gives them in) */
    uint32_t *faces;
    size_t n_faces;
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
    size_t cap_vertices, cap_faces, cap_face_group, size_names, cap_names;
    uint32_t *scratch;
    size_t cap_scratch;
    rt_allocator alloc;
} rt_mesh;

/* Parses size bytes of OBJ text (which may hold anything); name is used in
 * error messages. On success *out holds the mesh; on failure *out is empty
 * (safe to free) and *err (may be NULL) says FILE:LINE:COLUMN and what.
 * RT_ERR_PARSE: the text is wrong; RT_ERR_NO_MEMORY; RT_ERR_TOO_LARGE: more
 * than 2^32 - 2 vertices or faces. */
rt_status rt_mesh_parse_obj(const char *data, size_t size, const char *name, const rt_allocator *alloc,
                            rt_mesh *out, rt_error *err);

/* The same for PLY (ASCII, binary little- or big-endian): the vertex
 * element's x, y, z and the face element's vertex_indices (or
 * vertex_index) list; every other element and property is read past.
 * Errors in a binary body name the byte offset. */
rt_status rt_mesh_parse_ply(const char *data, size_t size, const char *name, const rt_allocator *alloc,
                            rt_mesh *out, rt_error *err);

/* Reads the model file at path by its extension (.obj or .ply, any case), with
 * opts' allocator, size limit and cancel callback (opts may be NULL):
 * RT_ERR_IO if it cannot be read or its format is not known, as
 * rt_scene_load_with otherwise. */
rt_status rt_mesh_load(const char *path, const rt_load_options *opts, rt_mesh *out, rt_error *err);

/* Frees the mesh's arrays and empties it; an empty (zeroed) mesh is fine. */
void rt_mesh_free(rt_mesh *mesh);

/* The name of group g (g < n_groups). */
const char *rt_mesh_group_name(const rt_mesh *mesh, size_t g);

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
rt_transform rt_transform_identity(void);

/* RT_OK if every value is finite, no scale is zero and the axis is not
 * zero-length; else RT_ERR_INVALID_ARGUMENT. */
rt_status rt_transform_check(const rt_transform *t);

/* The transformed point. */
rt_vec3 rt_transform_point(const rt_transform *t, rt_vec3 p);

#endif
