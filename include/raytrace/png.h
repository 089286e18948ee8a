/* PNG files of an rt_image, written by the library alone (its own deflate
 * compressor), streamed: a row at a time, in bounded memory (about 0.5 MiB
 * beside three rows, from the image's allocator), whatever the image's
 * size.
 *
 * The file is RGB without alpha, not interlaced. Each row is filtered with
 * the PNG filter (None, Sub, Up, Average or Paeth) whose output has the
 * smallest sum of absolute values, taken as signed bytes (libpng's
 * heuristic), and the rows are compressed as one zlib stream, cut into
 * IDAT chunks of 64 KiB. Chunks: IHDR; sRGB (intent perceptual) for sRGB
 * codes, or gAMA 100000 (gamma 1) for linear ones; a tile (a place with a
 * full width) has a tEXt chunk, keyword "raytrace", text "crop X Y of
 * FULLW FULLH", the PPM header comment's words; the IDATs; IEND. */
#ifndef RAYTRACE_PNG_H
#define RAYTRACE_PNG_H

#include <stdio.h>
#include "api.h"
#include "image.h"
#include "status.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum rt_png_depth {
    RT_PNG_8BIT, /* 8 bits a channel: rt_encode_8bit's codes under the
                    encoding, the bytes of rt_image_write_ppm's raster */
    RT_PNG_16BIT /* 16 bits a channel, big-endian, linear only:
                    round(65535 v) of v clamped to [0, 1], NaN 0 */
} rt_png_depth;

/* Writes img to path as PNG through rt_output (see output.h), with the
 * rules and statuses of rt_image_write_ppm: nothing is left behind on
 * failure. enc is RT_ENCODING_SRGB or RT_ENCODING_LINEAR for RT_PNG_8BIT,
 * and must be RT_ENCODING_LINEAR for RT_PNG_16BIT (16-bit codes of the sRGB
 * curve are not offered: RT_ERR_INVALID_ARGUMENT, as for a depth or an
 * encoding that is neither, a NULL image or one without pixels, and a place
 * the image does not fit). RT_ERR_NO_MEMORY if the compressor's memory
 * cannot be had from img->alloc. */
RT_API rt_status rt_image_write_png(const rt_image *img, const char *path, rt_encoding enc, rt_png_depth depth);

/* The same to an open binary stream (NULL: RT_ERR_INVALID_ARGUMENT);
 * RT_ERR_IO if a write fails. */
RT_API rt_status rt_image_write_png_stream(const rt_image *img, FILE *f, rt_encoding enc, rt_png_depth depth);

#ifdef __cplusplus
}
#endif

#endif
