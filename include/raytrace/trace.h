/* Tracing: the seed's recursive Whitted trace.
 *
 * rt_trace(scene, options, ray, depth) gives the linear RGB radiance along a ray:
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

#include "api.h"
#include "render_options.h"
#include "scene.h"
#include "stats.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Radiance along r at recursion depth `depth` (0 for a primary ray) into
 * *out, with the options' max_depth, fresnel, cutoff and cancel (the image
 * fields are not used). The direction need not be unit (it is normalised
 * unless its length is within 4 RT_REAL_EPSILON of 1, as rt_camera_ray's
 * are: then it is used as given, and a loop over the samples of
 * rt_sample_offset and rt_camera_ray gives rt_render's image bit for bit);
 * a zero or non-finite ray gives the background. Counts are added to *stats (may be
 * NULL); opts->cancel is polled as in rt_render. RT_ERR_INVALID_ARGUMENT
 * (and *out black) for a NULL scene, opts or out, options that fail
 * rt_render_options_check, or depth outside 0 .. RT_MAX_DEPTH_LIMIT;
 * RT_ERR_NOT_COMMITTED for a scene changed since its commit;
 * RT_ERR_CANCELLED (and *out black) if opts->cancel asked to stop. The
 * recursion is at most max_depth + 1 calls deep, so the stack it needs is
 * bounded. */
RT_API rt_status rt_trace(const rt_scene *scene, const rt_render_options *opts, rt_ray r, int depth,
                   rt_render_stats *stats, rt_vec3 *out);

#ifdef __cplusplus
}
#endif

#endif
