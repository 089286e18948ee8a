/* libFuzzer target: the PPM and PFM readers (rt_image_decode) on any bytes. */
#include <stddef.h>
#include <stdint.h>
#include "raytrace.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    rt_image img;
    if (rt_image_decode(data, size, &img, NULL) == RT_OK) {
        rt_image_diff d;
        (void)rt_image_compare(&img, &img, RT_ENCODING_SRGB, &d);
        rt_image_free(&img);
    }
    return 0;
}
