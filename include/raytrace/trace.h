/* Tracing and rendering: the seed's recursive Whitted trace and the image loop.
 *
 * rt_trace(scene, ray, depth) returns the linear RGB radiance along a ray:
 *   depth > max_depth                  -> La (the ambient radiance)
 *   no hit with t > 0                  -> the background
 *   rough      ka La + sum over lights with n.l > 0 and nothing in between of
 *              Le (kd (n.l) + ks max(0, n.h)^shininess), h = unit(l - d)
 *   reflective F trace(reflected, depth + 1)
 *   refractive F trace(reflected) + (1 - F) trace(refracted), eta = 1/n
 *              entering and n leaving; F = 1 and no refracted ray under total
 *              internal reflection
 * with n the unit normal turned against the unit ray direction d and F from
 * Schlick (cosine on the less dense side) or the exact formulas. A ray whose
 * weight (the product of the factors F or 1 - F on its way from the camera)
 * is below the cutoff is not traced and counts as La, like the depth limit.
 * Radiance is never NaN or infinite: sums that would overflow saturate at
 * RT_REAL_MAX per channel, so a brighter light never renders darker. */
#ifndef RAYTRACE_TRACE_H
#define RAYTRACE_TRACE_H

#include <stdint.h>
#include "image.h"
#include "scene.h"
#include "stats.h"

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

typedef struct rt_render_options {
    int width, height;       /* 1 .. RT_IMAGE_MAX_SIDE; default 640 x 480 */
    int spp;                 /* samples per pixel, 1 .. RT_MAX_SPP; default 1:
                                the pixel centre; more: stratified jitter */
    int max_depth;           /* 0 .. RT_MAX_DEPTH_LIMIT; default 5 */
    rt_fresnel_mode fresnel; /* default RT_FRESNEL_SCHLICK */
    rt_encoding encoding;    /* the 8-bit encoding the scene asks for; used by
                                writers, not by rt_render; default sRGB */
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
    const rt_camera *camera; /* NULL: the scene's camera */
    rt_progress_fn progress; /* may be NULL */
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
void rt_render_options_default(rt_render_options *opts);

/* RT_OK if every field is in range; RT_ERR_TOO_LARGE for an image beyond
 * RT_IMAGE_MAX_PIXELS; else RT_ERR_INVALID_ARGUMENT. */
rt_status rt_render_options_check(const rt_render_options *opts);

/* Radiance along r at recursion depth `depth` (0 for a primary ray), with the
 * scene's own options, into *out. The direction need not be unit; a zero or
 * non-finite ray gives the background. opts NULL means the scene's options;
 * counts are added to *stats (may be NULL); opts->cancel is polled as in
 * rt_render. RT_ERR_INVALID_ARGUMENT (and *out black) for a NULL scene or out,
 * options that fail rt_render_options_check, or depth outside
 * 0 .. RT_MAX_DEPTH_LIMIT; RT_ERR_NOT_COMMITTED for a scene changed since its
 * commit; RT_ERR_CANCELLED (and *out black) if opts->cancel asked to stop.
 * The recursion is at most max_depth + 1 calls deep, so the stack it needs
 * is bounded. */
rt_status rt_trace_with(const rt_scene *scene, const rt_render_options *opts, rt_ray r, int depth,
                        rt_render_stats *stats, rt_vec3 *out);

/* rt_trace_with with the scene's options, returning the radiance: black for
 * any call rt_trace_with refuses (a depth < 0 or > RT_MAX_DEPTH_LIMIT, an
 * uncommitted scene). */
rt_vec3 rt_trace(const rt_scene *scene, rt_ray r, int depth);

/* The offset of sample k (0 .. spp - 1) of a pixel in stratified sampling,
 * in pixel units from its top-left corner, each coordinate in [0, 1) (float
 * rounding may give 1): spp = 1 is the centre (0.5, 0.5); otherwise sample k
 * lies in its own stratum of area 1/spp (an m x n grid when spp = m n with
 * m = floor(sqrt(spp)), else rows of m and m + 1 strata, each row as tall as
 * its share of the samples), jittered uniformly inside it by a hash of pixel,
 * k and seed. rt_render samples pixel (x, y) of a width-wide image at
 * (x + ox, y + oy) with pixel = y width + x. spp in 1 .. RT_MAX_SPP. */
void rt_sample_offset(int k, int spp, uint32_t pixel, uint32_t seed, rt_real *ox, rt_real *oy);

/* Renders a committed scene into *out, which it creates (opts->width x
 * opts->height, through the scene's allocator; free it with rt_image_free).
 * opts NULL means the scene's options. stats (may be NULL) is reset, then
 * counted into as the render goes, so a progress callback may read it. On failure *out holds no pixels. The same scene and options give
 * the same pixels, bit for bit. */
rt_status rt_render(const rt_scene *scene, const rt_render_options *opts, rt_image *out,
                    rt_render_stats *stats);

#endif
