/* What the image writers share: rt_image_create without the clearing, for
 * a caller that writes every pixel (rt_render: a large image's memset is a
 * sizeable share of a fast render); the 8-bit codes row by row; the check
 * of a tile's place; and the path writers' temporary and rename. */
#ifndef RTI_IMAGE_INTERNAL_H
#define RTI_IMAGE_INTERNAL_H

#include <stdbool.h>
#include <stdio.h>
#include "raytrace/image.h"
#include "hidden_internal.h"

RTI_HIDDEN_BEGIN

/* As rt_image_create, but the pixels hold whatever the allocator gave. */
rt_status rti_image_alloc(rt_image *img, int width, int height, const rt_allocator *alloc);

/* Receives the next n codes (a multiple of 3, part of one row). */
typedef rt_status (*rti_image_codes_fn)(void *ud, const unsigned char *codes, size_t n);

/* Calls fn with the 8-bit codes of every value, as rt_image_write_ppm
 * writes them, from the top row down, each row in pieces of at most 1024
 * pixels; stops at fn's first status other than RT_OK and returns it. */
rt_status rti_image_codes(const rt_image *img, rt_encoding enc, rti_image_codes_fn fn, void *ud);

/* The place can be written: all zero (not a tile), or one the image fits. */
bool rti_image_place_valid(const rt_image *img);

/* Writes img to an open binary stream; `how` is the format's setting. */
typedef rt_status (*rti_image_writer)(const rt_image *img, FILE *f, const void *how);

/* Writes img to path through rt_output with write (see rt_image_write_ppm
 * for the rules and statuses). */
rt_status rti_image_write_file(const rt_image *img, const char *path, rti_image_writer write, const void *how);

RTI_HIDDEN_END

#endif
