/* Building an rt_mesh, for the model-file readers (mesh_obj.c): vertices,
 * faces, polygons split into faces, and material groups. Every call leaves
 * the mesh as it was on failure (RT_ERR_NO_MEMORY, RT_ERR_TOO_LARGE). */
#ifndef RTI_MESH_INTERNAL_H
#define RTI_MESH_INTERNAL_H

#include "raytrace/mesh.h"
#include "hidden_internal.h"

RTI_HIDDEN_BEGIN

/* An empty mesh allocating through alloc (NULL: the default). */
void rti_mesh_init(rt_mesh *m, const rt_allocator *alloc);

rt_status rti_mesh_add_vertex(rt_mesh *m, rt_vec3 v);
rt_status rti_mesh_add_normal(rt_mesh *m, rt_vec3 n);

/* The polygon of vertex indices v[0..n) (n >= 3, each < n_vertices), with
 * the normal indices nrm[0..n) at its corners (each < n_normals; nrm NULL:
 * none), in the group given (UINT32_MAX: none), as faces: a fan from v[0]
 * where the polygon is convex in the plane that fits it best, else by
 * cutting ears off it one at a time, so a concave polygon is covered
 * exactly. */
rt_status rti_mesh_add_polygon(rt_mesh *m, const uint32_t *v, const uint32_t *nrm, size_t n, uint32_t group);

/* The index of the group called name[0..len), added if new. */
rt_status rti_mesh_group(rt_mesh *m, const char *name, size_t len, uint32_t *group);

/* Room for n polygon corners in the mesh's scratch (kept until the read
 * ends; the block may move as it grows), or NULL if there is no memory. */
uint32_t *rti_mesh_corners(rt_mesh *m, size_t n);

/* What a model-file reader does with size bytes: fills m, begun empty, or
 * says why not in err. */
typedef rt_status (*rti_mesh_body)(const char *data, size_t size, rt_mesh *m, rt_error *err);

/* A reader's public call around its body: err named and out begun empty
 * (RT_ERR_INVALID_ARGUMENT for a NULL out, or NULL data of non-zero
 * size); after the body, the scratch freed and, on failure, the mesh
 * emptied. */
rt_status rti_mesh_read(const char *data, size_t size, const char *name, const rt_allocator *alloc, rt_mesh *out,
                        rt_error *err, rti_mesh_body body);

RTI_HIDDEN_END

#endif
