/* Private allocation helpers shared by the library's sources. */
#ifndef RT_ALLOC_INTERNAL_H
#define RT_ALLOC_INTERNAL_H

#include "raytrace/alloc.h"
#include "raytrace/status.h"
#include "hidden_internal.h"

RTI_HIDDEN_BEGIN

/* The allocator to use for a caller's possibly-NULL choice. */
rt_allocator rti_allocator_resolve(const rt_allocator *alloc);

/* new_size bytes from the allocator (NULL on failure or overflow). */
void *rti_mem_alloc(const rt_allocator *a, size_t size);
void rti_mem_free(const rt_allocator *a, void *ptr, size_t size);

/* A growable array of elem-byte items: makes room for one more item at
 * (*data)[*count], doubling the capacity when full. The array is unchanged
 * on RT_ERR_NO_MEMORY. */
rt_status rti_array_reserve_one(const rt_allocator *a, void **data, size_t count, size_t *cap,
                               size_t elem);

RTI_HIDDEN_END

#endif
