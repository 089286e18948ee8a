/* libFuzzer target: the PPM and PFM readers (rt_image_decode) on any bytes;
 * a tile read from a crop comment must lie inside its full image. */
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include "raytrace.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    rt_image img;
    if (rt_image_decode(data, size, &img, NULL) == RT_OK) {
        rt_image_diff d;
        const rt_image_place *p = &img.place;
        if (p->full_width != 0 && (p->x < 0 || p->y < 0 || p->x + img.width > p->full_width ||
                                   p->y + img.height > p->full_height || p->full_width > RT_IMAGE_MAX_SIDE ||
                                   p->full_height > RT_IMAGE_MAX_SIDE))
            abort();
        (void)rt_image_compare(&img, &img, RT_ENCODING_SRGB, &d);
        rt_image_free(&img);
    }
    return 0;
}
