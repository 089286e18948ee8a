/* rt_allocator: the one place the library gets memory from.
 *
 * Modelled on Lua's lua_Alloc: a single function resizes a block. The library
 * calls fn(ud, ptr, old_size, new_size):
 *   new_size > 0: return a block of new_size bytes holding the first
 *                 min(old_size, new_size) bytes of ptr (ptr may be NULL, then
 *                 old_size is 0), or NULL on failure, leaving ptr untouched;
 *   new_size == 0: free ptr (which may be NULL) and return NULL.
 * Every allocation of a scene and of the images it renders goes through the
 * allocator given to rt_scene_create (or rt_image_create). There is no global
 * state: pass NULL for the default, which uses realloc and free. */
#ifndef RAYTRACE_ALLOC_H
#define RAYTRACE_ALLOC_H

#include <stddef.h>
#include "api.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef void *(*rt_alloc_fn)(void *ud, void *ptr, size_t old_size, size_t new_size);

typedef struct rt_allocator {
    rt_alloc_fn fn;
    void *ud;
} rt_allocator;

/* The default allocator (realloc/free). */
RT_API rt_allocator rt_allocator_default(void);

#ifdef __cplusplus
}
#endif

#endif
