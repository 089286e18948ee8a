/* Rendering: a scene seen through a render job into an image.
 *
 * The scene (scene.h) holds the world: shapes, materials, lights, ambient
 * and background. A render job holds how to look at it: the camera, the
 * render options and the 8-bit encoding asked for the output. A scene file
 * gives both (scene_file.h); one scene serves any number of jobs. */
#ifndef RAYTRACE_RENDER_H
#define RAYTRACE_RENDER_H

#include <stdint.h>
#include "api.h"
#include "camera.h"
#include "image.h"
#include "render_options.h"
#include "scene.h"
#include "stats.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct rt_render_job {
    rt_camera camera;
    rt_render_options options;
    rt_encoding encoding; /* what the output's 8-bit writers should use (a
                             scene file's `image encoding`); rt_render does
                             not read it; default sRGB */
} rt_render_job;

/* The defaults: a camera at (0, 0, 1) looking at the origin with up
 * (0, 1, 0) and a 45 degree field of view, rt_render_options_default, and
 * sRGB. */
RT_API void rt_render_job_default(rt_render_job *job);

/* The offset of sample k (0 .. spp - 1) of a pixel in stratified sampling,
 * in pixel units from its top-left corner, each coordinate in [0, 1) (float
 * rounding may give 1): spp = 1 is the centre (0.5, 0.5); otherwise sample k
 * lies in its own stratum of area 1/spp (an m x n grid when spp = m n with
 * m = floor(sqrt(spp)), else rows of m and m + 1 strata, each row as tall as
 * its share of the samples), jittered uniformly inside it by a hash of pixel,
 * k and seed. rt_render samples pixel (x, y) of a width-wide image at
 * (x + ox, y + oy) with pixel = y width + x. spp in 1 .. RT_MAX_SPP. */
RT_API void rt_sample_offset(int k, int spp, uint32_t pixel, uint32_t seed, rt_real *ox, rt_real *oy);

/* Renders a committed scene as the job says into *out, which it creates
 * (width x height of job->options, through the scene's allocator; free it
 * with rt_image_free), seen by job->camera. RT_ERR_INVALID_ARGUMENT for a
 * NULL scene or job, else what rt_render_options_check says;
 * RT_ERR_NOT_COMMITTED for a scene changed since its commit. stats (may be
 * NULL) is reset, then counted into as the render goes, so a progress
 * callback may read it; NULL counts nothing, which is faster. On failure
 * *out holds no pixels. The same scene and job give the same pixels, bit
 * for bit. A stratified pixel is the mean of its samples' rt_trace
 * radiance (rt_camera_ray through x + ox, y + oy; summed in sample order,
 * scaled by 1/spp, stored as float, saturating at FLT_MAX), bit for bit,
 * though rt_render traces many rays at once: a batch of samples, depth
 * level by depth level. */
RT_API rt_status rt_render(const rt_scene *scene, const rt_render_job *job, rt_image *out, rt_render_stats *stats);

#ifdef __cplusplus
}
#endif

#endif
