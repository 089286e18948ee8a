/* rt_camera_set, saying why a camera is refused (check_internal.h); the
 * primary rays of a batch, as a loop over lanes. */
#ifndef RTI_CAMERA_INTERNAL_H
#define RTI_CAMERA_INTERNAL_H

#include "raytrace/camera.h"
#include "check_internal.h"
#include "hidden_internal.h"

RTI_HIDDEN_BEGIN

rt_status rti_camera_set(rt_camera *cam, rt_vec3 eye, rt_vec3 lookat, rt_vec3 up, rt_real fov_deg, rti_refusal *why);

/* rt_camera_ray for n image positions (px[i], py[i]): the origins into ox,
 * oy, oz and the directions into dx, dy, dz, with the same bits. */
void rti_camera_rays(const rt_camera *cam, int width, int height, size_t n, const rt_real *px, const rt_real *py,
                     rt_real *ox, rt_real *oy, rt_real *oz, rt_real *dx, rt_real *dy, rt_real *dz);

RTI_HIDDEN_END

#endif
