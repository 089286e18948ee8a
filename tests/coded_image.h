/* coded_image.h: the image writers' test picture, 3 x 2 pixels whose 18
 * channel values are code / 255 for 18 distinct 8-bit codes, so that a
 * writer's bytes can be predicted exactly (needs check.h first). */
#ifndef RT_TEST_CODED_IMAGE_H
#define RT_TEST_CODED_IMAGE_H

#include <stdbool.h>
#include "raytrace.h"

/* The 8-bit code of channel c of pixel (x, y). */
static inline int code_at(int x, int y, int c)
{
    return 10 + 40 * (3 * y + x) + 13 * c;
}

/* Creates a 3 x 2 picture (default allocator) of channel values
 * value(x, y, c); false if that failed. */
static inline bool make_test_image(rt_image *img, float (*value)(int x, int y, int c))
{
    int x, y, c;
    CHECK_STATUS(rt_image_create(img, 3, 2, NULL), RT_OK);
    if (!img->pixels)
        return false;
    for (y = 0; y < 2; y++)
        for (x = 0; x < 3; x++)
            for (c = 0; c < 3; c++)
                rt_image_at(img, x, y)[c] = value(x, y, c);
    return true;
}

static inline float coded_value(int x, int y, int c)
{
    return (float)(code_at(x, y, c) / 255.0);
}

/* The picture of code_at's codes. */
static inline bool make_coded_image(rt_image *img)
{
    return make_test_image(img, coded_value);
}

#endif
