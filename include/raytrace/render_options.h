/* rt_render_options: how an image is made (size, sampling, recursion,
 * Fresnel model, weight cutoff) and the callbacks of one call. They are
 * half of a render job (render.h); rt_trace takes them alone. */
#ifndef RAYTRACE_RENDER_OPTIONS_H
#define RAYTRACE_RENDER_OPTIONS_H

#include <stdint.h>
#include "api.h"
#include "status.h"
#include "vec3.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum rt_fresnel_mode {
    RT_FRESNEL_SCHLICK, /* F0 + (1 - F0)(1 - cos)^5: the seed's model */
    RT_FRESNEL_EXACT    /* rt_fresnel_conductor / rt_fresnel_dielectric */
} rt_fresnel_mode;

/* Called after each finished row; a non-zero return cancels the render (for
 * prompt stopping use the options' cancel, which is asked far more often). */
typedef int (*rt_progress_fn)(void *ud, int rows_done, int rows_total);

/* How pixels are sampled. */
typedef enum rt_aa_mode {
    RT_AA_STRATIFIED, /* spp samples per pixel, jittered in strata */
    RT_AA_ADAPTIVE    /* pixel corners, shared between neighbours, and
                         subdivision where they differ (POV-Ray's method 2) */
} rt_aa_mode;

/* The default weight cutoff. The seed scene's 8-bit render stays
 * byte-identical to the uncut one up to 5e-5 and first changes at 7e-5
 * (measured; `make bench` repeats it); README, "Skipping work", gives the
 * error bound. */
#define RT_DEFAULT_CUTOFF ((rt_real)1e-5)

#define RT_MAX_DEPTH_LIMIT 64
#define RT_MAX_AA_DEPTH 8
#define RT_MAX_SPP 65536

/* A rectangle of an image's pixels: columns x .. x + width - 1 and rows
 * y .. y + height - 1, row 0 at the top. */
typedef struct rt_region {
    int x, y, width, height;
} rt_region;

typedef struct rt_render_options {
    int width, height;       /* 1 .. RT_IMAGE_MAX_SIDE; default 640 x 480 */
    int spp;                 /* samples per pixel, 1 .. RT_MAX_SPP; default 1:
                                the pixel centre; more: stratified jitter */
    int max_depth;           /* 0 .. RT_MAX_DEPTH_LIMIT; default 5 */
    rt_fresnel_mode fresnel; /* default RT_FRESNEL_SCHLICK */
    uint32_t seed;           /* of the per-pixel sample sequence; default 0 */
    rt_real cutoff;          /* ray weight below which a secondary ray is not
                                traced; 0 traces every branch; default
                                RT_DEFAULT_CUTOFF */
    rt_aa_mode aa;           /* default RT_AA_STRATIFIED */
    rt_real aa_threshold;    /* adaptive: subdivide a square whose corners
                                differ by more than this in a channel of
                                linear radiance; default 0.1 */
    int aa_depth;            /* adaptive: at most this many halvings of a
                                pixel, 0 .. RT_MAX_AA_DEPTH; default 2 */
    rt_region region;        /* the pixels to render of the width x height
                                image, inside it; all zero (the default):
                                all of them. A region's pixels equal the
                                same pixels of the whole render, bit for
                                bit, in either aa mode: each is sampled as
                                there (see rt_render) */
    rt_progress_fn progress; /* may be NULL; its rows are the region's */
    void *progress_ud;
    rt_cancel_fn cancel;     /* asked every RT_CANCEL_POLL_RAYS rays traced
                                (shadow rays included) and so at least every
                                few milliseconds, however deep a pixel's
                                tree; may be NULL */
    void *cancel_ud;
} rt_render_options;

/* How many rays rt_render traces between two calls of opts->cancel: a ray
 * costs well under 10 microseconds even in a 10^6-shape scene, so a cancel
 * is seen within milliseconds. */
#define RT_CANCEL_POLL_RAYS 256

/* Fills *opts with the defaults above. */
RT_API void rt_render_options_default(rt_render_options *opts);

/* RT_OK if every field is in range (a region: all zero, or at least one
 * pixel wide and high and inside the image); RT_ERR_TOO_LARGE for an image
 * beyond RT_IMAGE_MAX_PIXELS; else RT_ERR_INVALID_ARGUMENT. */
RT_API rt_status rt_render_options_check(const rt_render_options *opts);

#ifdef __cplusplus
}
#endif

#endif
