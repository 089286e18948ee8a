/* rt_image_create without the clearing, for a caller that writes every
 * pixel (rt_render): a large image's memset is a sizeable share of a fast
 * render. */
#ifndef RTI_IMAGE_INTERNAL_H
#define RTI_IMAGE_INTERNAL_H

#include "raytrace/image.h"
#include "hidden_internal.h"

RTI_HIDDEN_BEGIN

/* As rt_image_create, but the pixels hold whatever the allocator gave. */
rt_status rti_image_alloc(rt_image *img, int width, int height, const rt_allocator *alloc);

RTI_HIDDEN_END

#endif
