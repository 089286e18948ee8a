/* rt_image: a linear-RGB float picture, and PPM/PFM files (PNG: png.h).
 *
 * Pixels are stored row-major from the top row, three floats (R, G, B) each.
 * PPM output is binary P6, 8 bits per channel, clamped to [0, 1] and encoded
 * as sRGB or linear; PFM output ("PF", little-endian, scale -1) keeps the
 * linear floats bit for bit. The readers take P6 and P3 with any maxval up to
 * 65535 (values become code / maxval) and PFM of either byte order.
 *
 * Path writers go through rt_output (output.h): a uniquely named temporary
 * beside the target, renamed into place once complete, so a failed write
 * never leaves a partial image and never harms an existing file; a FIFO or
 * character device is written directly. */
#ifndef RAYTRACE_IMAGE_H
#define RAYTRACE_IMAGE_H

#include <stdint.h>
#include <stdio.h>
#include "alloc.h"
#include "api.h"
#include "status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Limits: each side at most RT_IMAGE_MAX_SIDE, the area at most
 * RT_IMAGE_MAX_PIXELS (about 1.5 GiB of floats). */
#define RT_IMAGE_MAX_SIDE 65536
#define RT_IMAGE_MAX_PIXELS (1L << 27)

typedef enum rt_encoding {
    RT_ENCODING_SRGB,  /* the sRGB transfer curve */
    RT_ENCODING_LINEAR /* code = round(255 v) */
} rt_encoding;

/* Where an image lies in a larger one: a tile of a render split by region
 * (rt_render_options.region), which the writers record in the file's
 * header and the readers read back (see rt_image_write_ppm). */
typedef struct rt_image_place {
    int x, y;                    /* its top-left pixel in the full image */
    int full_width, full_height; /* the full image's size; 0: not a tile */
} rt_image_place;

typedef struct rt_image {
    int width, height;
    float *pixels; /* width * height * 3 */
    rt_allocator alloc;
    rt_image_place place; /* all zero but for a tile */
} rt_image;

/* Allocates a black width x height image. Returns RT_ERR_INVALID_ARGUMENT for
 * a size below 1, RT_ERR_TOO_LARGE beyond the limits, RT_ERR_NO_MEMORY; on
 * failure img->pixels is NULL. alloc may be NULL (the default). */
RT_API rt_status rt_image_create(rt_image *img, int width, int height, const rt_allocator *alloc);

/* Frees the pixels (safe on a zeroed or already freed image). */
RT_API void rt_image_free(rt_image *img);

/* Pointer to the RGB triple of pixel (x, y), row 0 at the top. */
static inline float *rt_image_at(const rt_image *img, int x, int y)
{
    return img->pixels + 3 * ((size_t)y * (size_t)img->width + (size_t)x);
}

/* The 8-bit code of linear value v: clamped to [0, 1], encoded, rounded to
 * nearest. NaN maps to 0. */
RT_API unsigned char rt_encode_8bit(float v, rt_encoding enc);

/* The linear value of 8-bit code c (the inverse of rt_encode_8bit at codes). */
RT_API float rt_decode_8bit(unsigned char c, rt_encoding enc);

/* Writes img to path (see output.h for the rules); a PPM's bytes are
 * rt_encode_8bit's of each value (for sRGB found through a table of its 255
 * code thresholds, built once per image: no pow per value). A tile (a
 * place with a full width) has the header comment "# raytrace crop X Y of
 * FULLW FULLH" as the line after the magic number; PPM readers skip it,
 * as ImageMagick does in a PFM (netpbm's pfmtopam refuses comments in PFM:
 * stitch the tiles first, `raytrace-cli stitch`). Other images have no
 * comment. A place the image does not fit (negative, or beyond its full
 * size or the side limit) is RT_ERR_INVALID_ARGUMENT, nothing written.
 * RT_ERR_INVALID_ARGUMENT for an image without pixels or a NULL or empty
 * path; RT_ERR_IO when the path is refused or a write fails (nothing is left
 * behind, and an existing file is as it was); RT_ERR_TOO_LARGE for a path
 * beyond RT_OUTPUT_PATH_MAX. */
RT_API rt_status rt_image_write_ppm(const rt_image *img, const char *path, rt_encoding enc);
RT_API rt_status rt_image_write_pfm(const rt_image *img, const char *path);

/* The same to an open binary stream; RT_ERR_IO if a write fails. */
RT_API rt_status rt_image_write_ppm_stream(const rt_image *img, FILE *f, rt_encoding enc);
RT_API rt_status rt_image_write_pfm_stream(const rt_image *img, FILE *f);

/* The most bytes rt_image_read takes from one file: the largest binary file
 * of the largest image the readers accept, a PFM of RT_IMAGE_MAX_PIXELS with
 * 3 channels of 4 bytes, plus 64 KiB for its header (about 1.5 GiB). A P6
 * file of that size is smaller (at most 2 bytes a channel); only an ASCII P3
 * file of some 90 M pixels or more could need more, far beyond what that
 * format is used for. An endless input (a device, a pipe) stops here. */
#define RT_IMAGE_READ_MAX_BYTES ((size_t)RT_IMAGE_MAX_PIXELS * 12 + 65536)

/* Reads a PPM (P6/P3) or PFM file into *out (which it creates), taking at
 * most RT_IMAGE_READ_MAX_BYTES from it; '#' comments in the header are
 * skipped (in PFM too), and a crop comment as written above fills
 * out->place. Returns RT_ERR_IO if the file cannot be read, RT_ERR_FORMAT
 * if it is malformed (a crop comment whose tile does not fit its full
 * image included), RT_ERR_INPUT_TOO_LARGE if it is longer than the
 * limit. */
RT_API rt_status rt_image_read(const char *path, rt_image *out, const rt_allocator *alloc);

/* rt_image_read with a caller's limit: reading stops, with
 * RT_ERR_INPUT_TOO_LARGE, as soon as byte max_bytes + 1 arrives, so an
 * endless file costs at most max_bytes + 1 bytes of memory; and a file that
 * does not start like a PPM or PFM ("P6", "P3", "PF", "Pf") is refused with
 * RT_ERR_FORMAT after its first bytes, whatever follows. */
RT_API rt_status rt_image_read_limited(const char *path, rt_image *out, const rt_allocator *alloc,
                                size_t max_bytes);

/* Decodes a PPM or PFM file held in memory. Never reads outside data[0..size). */
RT_API rt_status rt_image_decode(const void *data, size_t size, rt_image *out, const rt_allocator *alloc);

/* How far two images of the same size are apart, over all channels.
 * A NaN or infinite sample is infinitely far from every value, itself
 * included: when either image holds one, rmse and max_abs are INFINITY and
 * psnr is -INFINITY, so such images never pass for equal. */
typedef struct rt_image_diff {
    double rmse;           /* root mean square difference */
    double psnr;           /* 10 log10(1 / mse) dB, peak 1; INFINITY if equal */
    double max_abs;        /* largest per-channel difference */
    long differing;        /* pixels with any channel different (bit patterns) */
    long differing_8bit;   /* pixels whose 8-bit codes differ under `enc` */
    long nonfinite_a;      /* samples (channels) of a that are NaN or infinite */
    long nonfinite_b;      /* the same in b */
} rt_image_diff;

/* RT_ERR_INVALID_ARGUMENT if the sizes differ. */
RT_API rt_status rt_image_compare(const rt_image *a, const rt_image *b, rt_encoding enc, rt_image_diff *out);

#ifdef __cplusplus
}
#endif

#endif
