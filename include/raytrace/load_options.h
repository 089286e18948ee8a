/* How the library reads a file (a scene, scene_file.h; a model, mesh.h):
 * the allocator, a size limit and a cancel callback. */
#ifndef RAYTRACE_LOAD_OPTIONS_H
#define RAYTRACE_LOAD_OPTIONS_H

#include <stddef.h>
#include "alloc.h"
#include "status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The largest scene file read by default: 1 GiB, some 15 million spheres of
 * the bench scenes' 70-byte lines, far beyond any hand-made or generated
 * scene this format serves; raise it with rt_load_options.max_bytes. */
#define RT_SCENE_MAX_BYTES ((size_t)1 << 30)

/* How rt_scene_load_with and rt_mesh_load read a file (for a scene, also
 * the model files it names). Zero it for the defaults. */
typedef struct rt_load_options {
    const rt_allocator *alloc; /* NULL: the default allocator */
    size_t max_bytes;          /* 0: RT_SCENE_MAX_BYTES; reading stops with
                                  RT_ERR_INPUT_TOO_LARGE as soon as the file is
                                  longer (so /dev/zero is refused at once) */
    rt_cancel_fn cancel;       /* asked while reading, every few thousand
                                  lines parsed, and while committing; may be
                                  NULL */
    void *cancel_ud;
} rt_load_options;

#ifdef __cplusplus
}
#endif

#endif
