/* Directional and point lights. */
#include "raytrace/light.h"

rt_light rt_light_directional(rt_vec3 direction, rt_vec3 radiance)
{
    rt_light l;
    l.kind = RT_LIGHT_DIRECTIONAL;
    l.direction = rt_vec3_normalize(direction);
    l.position = rt_vec3_splat(0);
    l.radiance = radiance;
    return l;
}

rt_light rt_light_point(rt_vec3 position, rt_vec3 intensity)
{
    rt_light l;
    l.kind = RT_LIGHT_POINT;
    l.direction = rt_vec3_splat(0);
    l.position = position;
    l.radiance = intensity;
    return l;
}

/* A radiance that overflowed saturates at the largest finite rt_real, so a
 * brighter light never delivers less. */
static rt_vec3 radiance_saturate(rt_vec3 r)
{
    return rt_vec3_min(r, rt_vec3_splat(RT_REAL_MAX));
}

/* A point light so near (d^2 underflows) or so far (d^2 overflows) that
 * 1 / d^2 is not finite: the distance comes from v scaled by its largest
 * component, and the radiance from dividing by d twice. */
static bool light_sample_scaled(const rt_light *light, rt_vec3 v, rt_vec3 *to_light,
                                   rt_real *distance, rt_vec3 *radiance)
{
    rt_real m = rt_vec3_max_abs(v), len, d;
    rt_vec3 u, r = light->radiance;
    if (!(m > 0) || !rt_real_is_finite(m))
        return false;
    u = rt_vec3_scale(v, 1 / m);
    len = rt_vec3_length(u);
    d = m * len;
    *to_light = rt_vec3_scale(u, 1 / len);
    *distance = d;
    *radiance = radiance_saturate(rt_vec3_make(r.x / d / d, r.y / d / d, r.z / d / d));
    return true;
}

bool rt_light_sample(const rt_light *light, rt_vec3 p, rt_vec3 *to_light, rt_real *distance,
                     rt_vec3 *radiance)
{
    rt_vec3 v;
    rt_real d2, inv, d;
    if (light->kind == RT_LIGHT_DIRECTIONAL) {
        *to_light = light->direction;
        *distance = RT_INFINITY;
        *radiance = light->radiance;
        return true;
    }
    v = rt_vec3_sub(light->position, p);
    d2 = rt_vec3_length2(v);
    inv = 1 / d2;
    if (!rt_real_is_finite(d2) || !rt_real_is_finite(inv))
        return light_sample_scaled(light, v, to_light, distance, radiance);
    d = rt_real_sqrt(d2);
    *to_light = rt_vec3_scale(v, 1 / d);
    *distance = d;
    *radiance = radiance_saturate(rt_vec3_scale(light->radiance, inv));
    return true;
}

rt_status rt_light_check(const rt_light *light)
{
    rt_vec3 r = light->radiance;
    bool ok = rt_vec3_is_finite(r) && r.x >= 0 && r.y >= 0 && r.z >= 0;
    if (light->kind == RT_LIGHT_DIRECTIONAL) {
        rt_real len = rt_vec3_length(light->direction);
        ok = ok && rt_vec3_is_finite(light->direction) &&
             rt_real_fabs(len - 1) <= 8 * RT_REAL_EPSILON;
    } else {
        ok = ok && light->kind == RT_LIGHT_POINT && rt_vec3_is_finite(light->position);
    }
    return ok ? RT_OK : RT_ERR_INVALID_ARGUMENT;
}
