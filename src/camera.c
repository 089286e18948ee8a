/* The pinhole camera and its orbit. */
#include <string.h>
#include "raytrace/camera.h"

/* up counts as parallel to the view direction when the sine of the angle
 * between them is below this: the basis would then lose most of its digits. */
#define RT_CAMERA_MIN_SINE (1024 * RT_REAL_EPSILON)

/* Derives u, v, w from eye, lookat and up; false if they are degenerate. */
static bool rt_camera_basis(rt_camera *cam)
{
    rt_vec3 d = rt_vec3_sub(cam->eye, cam->lookat);
    rt_vec3 up = rt_vec3_normalize(cam->up);
    rt_vec3 w, u;
    rt_real h;
    if (!(rt_vec3_length2(d) > 0) || !(rt_vec3_length2(up) > 0))
        return false;
    w = rt_vec3_normalize(d);
    u = rt_vec3_cross(up, w);
    if (!(rt_vec3_length(u) > RT_CAMERA_MIN_SINE))
        return false;
    cam->w = w;
    cam->u = rt_vec3_normalize(u);
    cam->v = rt_vec3_cross(cam->w, cam->u);
    h = rt_vec3_dot(d, up);
    cam->orbit_height = h;
    cam->orbit_radius = rt_vec3_length(rt_vec3_add_scaled(d, up, -h));
    return rt_vec3_is_finite(cam->u) && rt_vec3_is_finite(cam->v);
}

rt_status rt_camera_set(rt_camera *cam, rt_vec3 eye, rt_vec3 lookat, rt_vec3 up, rt_real fov_deg)
{
    rt_camera c;
    memset(&c, 0, sizeof c);
    if (!rt_vec3_is_finite(eye) || !rt_vec3_is_finite(lookat) || !rt_vec3_is_finite(up) ||
        !rt_real_is_finite(fov_deg) || !(fov_deg > 0 && fov_deg < 180))
        return RT_ERR_INVALID_ARGUMENT;
    c.eye = eye;
    c.lookat = lookat;
    c.up = up;
    c.fov_deg = fov_deg;
    c.tan_half = rt_rtan(fov_deg * (RT_PI / 360));
    if (!rt_camera_basis(&c) || !rt_real_is_finite(c.tan_half))
        return RT_ERR_INVALID_ARGUMENT;
    *cam = c;
    return RT_OK;
}

rt_ray rt_camera_ray(const rt_camera *cam, rt_real px, rt_real py, int width, int height)
{
    rt_real aspect = (rt_real)width / (rt_real)height;
    rt_real sx = (2 * px / (rt_real)width - 1) * cam->tan_half * aspect;
    rt_real sy = (1 - 2 * py / (rt_real)height) * cam->tan_half;
    rt_vec3 d = rt_vec3_sub(rt_vec3_add(rt_vec3_scale(cam->u, sx), rt_vec3_scale(cam->v, sy)), cam->w);
    return rt_ray_make(cam->eye, rt_vec3_normalize(d));
}

/* Rodrigues' rotation of d about the unit axis k by angle a, with the
 * component along k and the length across it then restored to the values
 * recorded by rt_camera_set, so repeated steps cannot drift. */
void rt_camera_animate(rt_camera *cam, rt_real dt)
{
    rt_vec3 k = rt_vec3_normalize(cam->up);
    rt_vec3 d = rt_vec3_sub(cam->eye, cam->lookat);
    rt_real c = rt_rcos(dt), s = rt_rsin(dt);
    rt_vec3 across = rt_vec3_add_scaled(d, k, -rt_vec3_dot(d, k));
    rt_vec3 rotated = rt_vec3_add(rt_vec3_scale(across, c), rt_vec3_scale(rt_vec3_cross(k, across), s));
    rt_real len = rt_vec3_length(rotated);
    if (len > 0)
        rotated = rt_vec3_scale(rotated, cam->orbit_radius / len);
    cam->eye = rt_vec3_add(cam->lookat, rt_vec3_add_scaled(rotated, k, cam->orbit_height));
    cam->w = rt_vec3_normalize(rt_vec3_sub(cam->eye, cam->lookat));
    cam->u = rt_vec3_normalize(rt_vec3_cross(k, cam->w));
    cam->v = rt_vec3_cross(cam->w, cam->u);
}
