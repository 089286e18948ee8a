/* The default allocator and the growable arrays built on any allocator. */
#include <stdint.h>
#include <stdlib.h>
#include "alloc_internal.h"

static void *default_alloc(void *ud, void *ptr, size_t old_size, size_t new_size)
{
    (void)ud;
    (void)old_size;
    if (new_size == 0) {
        free(ptr);
        return NULL;
    }
    return realloc(ptr, new_size);
}

rt_allocator rt_allocator_default(void)
{
    rt_allocator a;
    a.fn = default_alloc;
    a.ud = NULL;
    return a;
}

rt_allocator rti_allocator_resolve(const rt_allocator *alloc)
{
    return alloc && alloc->fn ? *alloc : rt_allocator_default();
}

void *rti_mem_alloc(const rt_allocator *a, size_t size)
{
    return size ? a->fn(a->ud, NULL, 0, size) : NULL;
}

void rti_mem_free(const rt_allocator *a, void *ptr, size_t size)
{
    if (ptr)
        a->fn(a->ud, ptr, size, 0);
}

rt_status rti_array_reserve_one(const rt_allocator *a, void **data, size_t count, size_t *cap,
                               size_t elem)
{
    size_t new_cap;
    void *p;
    if (count < *cap)
        return RT_OK;
    new_cap = *cap ? *cap * 2 : 8;
    if (new_cap > SIZE_MAX / elem)
        return RT_ERR_NO_MEMORY;
    p = a->fn(a->ud, *data, *cap * elem, new_cap * elem);
    if (!p)
        return RT_ERR_NO_MEMORY;
    *data = p;
    *cap = new_cap;
    return RT_OK;
}
