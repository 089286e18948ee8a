/* rt_camera: a pinhole camera that can orbit its target.
 *
 * The vertical field of view is fov_deg; the horizontal extent follows the
 * image's aspect ratio. Image position (px, py) is measured in pixels from the
 * top-left corner: pixel (i, j) covers [i, i+1) x [j, j+1) and has its centre
 * at (i + 0.5, j + 0.5); row 0 is the top row. */
#ifndef RAYTRACE_CAMERA_H
#define RAYTRACE_CAMERA_H

#include "api.h"
#include "ray.h"
#include "status.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct rt_camera {
    rt_vec3 eye, lookat, up; /* as given (up need not be unit or orthogonal) */
    rt_real fov_deg;
    /* derived by rt_camera_set / rt_camera_animate */
    rt_vec3 u, v, w;  /* right, true up, backwards (w = unit(eye - lookat)) */
    rt_real tan_half; /* tan(fov / 2) */
    rt_real orbit_radius, orbit_height; /* of eye - lookat, across and along up */
} rt_camera;

/* Places the camera. Returns RT_ERR_INVALID_ARGUMENT (leaving *cam as it was)
 * for a non-finite value, fov_deg outside (0, 180), eye == lookat, a zero up,
 * |eye - lookat| outside [RT_RADIUS_MIN, RT_RADIUS_MAX] (shape.h), or up
 * parallel to the view direction. Only up's direction counts: it may have
 * any non-zero finite length. */
RT_API rt_status rt_camera_set(rt_camera *cam, rt_vec3 eye, rt_vec3 lookat, rt_vec3 up, rt_real fov_deg);

/* The primary ray through image position (px, py) of a width x height image:
 * origin at the eye, unit direction. */
RT_API rt_ray rt_camera_ray(const rt_camera *cam, rt_real px, rt_real py, int width, int height);

/* Orbits the eye about the axis through lookat parallel to up by dt radians
 * (counter-clockwise seen from the up side) and re-derives the basis. The
 * distance to the axis and the height along up are kept exactly as set, so
 * any number of small steps does not drift. For up = (0,1,0) this is
 * eye' = lookat + (d.x cos dt + d.z sin dt, d.y, -d.x sin dt + d.z cos dt),
 * d = eye - lookat. */
RT_API void rt_camera_animate(rt_camera *cam, rt_real dt);

#ifdef __cplusplus
}
#endif

#endif
