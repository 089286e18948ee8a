/* The pinhole camera and its orbit. */
#include <string.h>
#include "camera_internal.h"
#include "raytrace/shape.h"

/* up counts as parallel to the view direction when the sine of the angle
 * between them is below this: the basis would then lose most of its digits. */
#define CAMERA_MIN_SINE (1024 * RT_REAL_EPSILON)

/* Derives u, v, w from eye, lookat and up; false if they are degenerate. */
static bool camera_basis(rt_camera *cam)
{
    rt_vec3 d = rt_vec3_sub(cam->eye, cam->lookat);
    rt_vec3 up = rt_vec3_normalize(cam->up);
    rt_vec3 w, u;
    rt_real h;
    if (!(rt_vec3_length2(d) > 0) || !(rt_vec3_length2(up) > 0))
        return false;
    w = rt_vec3_normalize(d);
    u = rt_vec3_cross(up, w);
    if (!(rt_vec3_length(u) > CAMERA_MIN_SINE))
        return false;
    cam->w = w;
    cam->u = rt_vec3_normalize(u);
    cam->v = rt_vec3_cross(cam->w, cam->u);
    h = rt_vec3_dot(d, up);
    cam->orbit_height = h;
    cam->orbit_radius = rt_vec3_length(rt_vec3_add_scaled(d, up, -h));
    return rt_vec3_is_finite(cam->u) && rt_vec3_is_finite(cam->v);
}

/* |d| from d scaled by its largest component, which cannot overflow. */
static rt_real distance(rt_vec3 d)
{
    rt_real m = rt_vec3_max_abs(d);
    return rt_real_is_finite(m) ? m * rt_vec3_length(rt_vec3_scale(d, 1 / m)) : m;
}

/* The rules in the order the scene file reports them: fov, eye and lookat
 * apart, up non-zero, the distance (whose square, which the basis needs,
 * must be positive and finite), up not along the view. */
rt_status rti_camera_set(rt_camera *cam, rt_vec3 eye, rt_vec3 lookat, rt_vec3 up, rt_real fov_deg, rti_refusal *why)
{
    rt_camera c;
    rt_real dist;
    if (!rti_check_finite(eye, "eye", why) || !rti_check_finite(lookat, "lookat", why) ||
        !rti_check_finite(up, "up", why))
        return RT_ERR_INVALID_ARGUMENT;
    if (!(fov_deg > 0 && fov_deg < 180)) {
        rti_refuse(why, "fov", 0, false, RTI_RULE_OPEN_RANGE, 0, 180, "");
        return RT_ERR_INVALID_ARGUMENT;
    }
    if (eye.x == lookat.x && eye.y == lookat.y && eye.z == lookat.z) {
        rti_refuse(why, "lookat", 0, true, RTI_RULE_DIFFERENT, 0, 0, "eye");
        return RT_ERR_INVALID_ARGUMENT;
    }
    if (!rti_check_direction(up, "up", why))
        return RT_ERR_INVALID_ARGUMENT;
    dist = distance(rt_vec3_sub(eye, lookat));
    if (!(dist >= RT_RADIUS_MIN && dist <= RT_RADIUS_MAX)) {
        rti_refuse(why, "lookat", 0, true, RTI_RULE_APART, RT_RADIUS_MIN, RT_RADIUS_MAX, "eye");
        if (why)
            why->value = dist;
        return RT_ERR_INVALID_ARGUMENT;
    }
    /* a tiny or huge up only gives a direction: scaled, it cannot underflow
     * or overflow */
    if (!rt_real_is_finite(rt_vec3_length2(up)) || !(rt_vec3_length2(up) > 0))
        up = rti_unit(up);
    memset(&c, 0, sizeof c);
    c.eye = eye;
    c.lookat = lookat;
    c.up = up;
    c.fov_deg = fov_deg;
    c.tan_half = rt_real_tan(fov_deg * (RT_PI / 360));
    if (!camera_basis(&c) || !rt_real_is_finite(c.tan_half)) {
        rti_refuse(why, "up", 0, true, RTI_RULE_PARALLEL, 0, 0, "the view direction");
        return RT_ERR_INVALID_ARGUMENT;
    }
    *cam = c;
    return RT_OK;
}

rt_status rt_camera_set(rt_camera *cam, rt_vec3 eye, rt_vec3 lookat, rt_vec3 up, rt_real fov_deg)
{
    return rti_camera_set(cam, eye, lookat, up, fov_deg, NULL);
}

/* The unit direction through image position (px, py) of a camera whose
 * basis is u, v, w. */
RTI_INLINE rt_vec3 direction(rt_vec3 u, rt_vec3 v, rt_vec3 w, rt_real tan_half, rt_real px, rt_real py, int width,
                             int height)
{
    rt_real aspect = (rt_real)width / (rt_real)height;
    rt_real sx = (2 * px / (rt_real)width - 1) * tan_half * aspect;
    rt_real sy = (1 - 2 * py / (rt_real)height) * tan_half;
    rt_vec3 d = rt_vec3_sub(rt_vec3_add(rt_vec3_scale(u, sx), rt_vec3_scale(v, sy)), w);
    return rt_vec3_normalize(d);
}

rt_ray rt_camera_ray(const rt_camera *cam, rt_real px, rt_real py, int width, int height)
{
    return rt_ray_make(cam->eye, direction(cam->u, cam->v, cam->w, cam->tan_half, px, py, width, height));
}

RTI_LANES static void rays(const rt_camera *cam, int width, int height, size_t n, const rt_real *restrict px,
                           const rt_real *restrict py, rt_real *restrict ox, rt_real *restrict oy, rt_real *restrict oz,
                           rt_real *restrict dx, rt_real *restrict dy, rt_real *restrict dz)
{
    rt_vec3 u = cam->u, v = cam->v, w = cam->w, eye = cam->eye;
    rt_real tan_half = cam->tan_half;
    size_t i;
    RTI_SIMD
    for (i = 0; i < n; i++) {
        rt_vec3 d = direction(u, v, w, tan_half, px[i], py[i], width, height);
        ox[i] = eye.x, oy[i] = eye.y, oz[i] = eye.z;
        dx[i] = d.x, dy[i] = d.y, dz[i] = d.z;
    }
}

void rti_camera_rays(const rt_camera *cam, int width, int height, size_t n, const rt_real *px, const rt_real *py,
                     rt_real *ox, rt_real *oy, rt_real *oz, rt_real *dx, rt_real *dy, rt_real *dz)
{
    rays(cam, width, height, n, px, py, ox, oy, oz, dx, dy, dz);
}

/* Rodrigues' rotation of d about the unit axis k by angle a, with the
 * component along k and the length across it then restored to the values
 * recorded by rt_camera_set, so repeated steps cannot drift. */
void rt_camera_animate(rt_camera *cam, rt_real dt)
{
    rt_vec3 k = rt_vec3_normalize(cam->up);
    rt_vec3 d = rt_vec3_sub(cam->eye, cam->lookat);
    rt_real c = rt_real_cos(dt), s = rt_real_sin(dt);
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
