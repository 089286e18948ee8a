/* The plane kind: normal . (p - point) = 0, unbounded. */
#include <stddef.h>
#include "scene_internal.h"

/* The hit of o + t d inside (t_min, t_max), if any; no branch. */
RTI_INLINE bool nearest(rt_vec3 normal, rt_vec3 point, rt_vec3 o, rt_vec3 d, rt_real t_min, rt_real t_max,
                           rt_real *t)
{
    rt_real denom = rt_vec3_dot(normal, d);
    rt_real tt = rt_vec3_dot(normal, rt_vec3_sub(point, o)) / (denom != 0 ? denom : 1);
    *t = tt;
    return (denom != 0) & (tt > t_min) & (tt < t_max);
}

/* The surface where the ray o + t d meets the plane through point of
 * normal n. */
RTI_INLINE rti_surface surface(rt_vec3 point, rt_vec3 n, rt_vec3 o, rt_vec3 dir, rt_real t)
{
    rti_surface at;
    rt_vec3 q = rt_vec3_add_scaled(o, dir, t), d = rt_vec3_sub(q, point);
    rt_real s = rt_vec3_dot(n, d), spread;
    q = rt_vec3_add_scaled(q, n, -s);
    /* The point, against the exact projection of the first q onto the
     * plane: s is off by gamma(4) sum |n_j d_j| (and a normal 8 eps from unit
     * length scales it by up to gamma(33)), n s rounds once, the final sum
     * once on |q|. The query's n.(point - o) is off by gamma(4) of the same
     * spread: gamma(9) on it in all. */
    spread = rt_vec3_dot(rt_vec3_abs(n), rt_vec3_abs(d));
    at.point = q;
    at.normal = at.shading = n;
    at.error = rti_error_sum3(rti_gamma(1), q, rti_gamma(9) * spread + rti_gamma(34) * rt_real_fabs(s), n, 0, n);
    return at;
}

static void finish(const void *shape, const rt_ray *r, rt_real t, int part, rt_hit *hit)
{
    const rt_plane *p = shape;
    rti_surface at = surface(p->point, p->normal, r->origin, r->direction, t);
    (void)part;
    rti_hit_set(hit, t, &at, p->material, RT_SHAPE_PLANE, r->direction);
}

/* Member m of plane k, read for a loop over lanes. */
#define MEMBER(k, m) rti_shape_real(shapes, sizeof(rt_plane), offsetof(rt_plane, m), k)

RTI_LANES static void finish_batch(const void *shapes, const rti_batch *b, const uint32_t *lane, size_t from,
                                   size_t to, const rti_surface_lanes *out)
{
    RTI_FINISH_LANES(b, lane, from, to, out, {
        rt_vec3 point = rt_vec3_make(MEMBER(k, point.x), MEMBER(k, point.y), MEMBER(k, point.z));
        rt_vec3 n = rt_vec3_make(MEMBER(k, normal.x), MEMBER(k, normal.y), MEMBER(k, normal.z));
        at = surface(point, n, r.o, r.d, r.t);
    });
}

#undef MEMBER

bool rt_plane_intersect(const rt_plane *p, rt_ray r, rt_real t_min, rt_real t_max, rt_hit *hit)
{
    rt_real t;
    if (!nearest(p->normal, p->point, r.origin, r.direction, t_min, t_max, &t))
        return false;
    finish(p, &r, t, 0, hit);
    return true;
}

static int leaf(const void *data, rti_query *q, uint32_t first, uint32_t count)
{
    const rt_plane *planes = data;
    uint32_t i;
    int hits = 0;
    rt_real t;
    for (i = first; i < first + count; i++)
        if (nearest(planes[i].normal, planes[i].point, q->o, q->d, q->t_min, q->t_max, &t)) {
            q->t_max = t;
            q->index = i;
            hits++;
            if (q->any)
                break;
        }
    return hits;
}

/* Shape k against every lane of a batch (the arrays of rti_batch, passed
 * as restrict parameters so the compiler knows they do not overlap). */
RTI_LANES static void plane_lanes(const rt_plane *p, uint32_t k, size_t lanes, uint32_t stop,
                                  const rt_real *restrict ox, const rt_real *restrict oy, const rt_real *restrict oz,
                                  const rt_real *restrict dx, const rt_real *restrict dy, const rt_real *restrict dz,
                                  const rt_real *restrict t_min, rt_real *restrict t_max, uint32_t *restrict index,
                                  uint32_t *restrict hits, uint32_t *restrict active)
{
    rt_vec3 normal = p->normal, point = p->point;
    size_t i;
    RTI_SIMD
    for (i = 0; i < lanes; i++) {
        rt_real t;
        bool hit = nearest(normal, point, rt_vec3_make(ox[i], oy[i], oz[i]), rt_vec3_make(dx[i], dy[i], dz[i]),
                           t_min[i], t_max[i], &t);
        rti_lane_hit(hit, t, k, stop, &t_max[i], &index[i], &hits[i], &active[i]);
    }
}

static void leaf_batch(const void *data, rti_batch *b, uint32_t first, uint32_t count)
{
    const rt_plane *planes = data;
    uint32_t k;
    for (k = first; k < first + count; k++)
        plane_lanes(&planes[k], k, RTI_BATCH_LANES * b->groups, b->any, b->ox, b->oy, b->oz, b->dx, b->dy, b->dz,
                   b->t_min, b->t_max, b->index, b->hits, b->active);
}

static void pack(void *to, const void *shape)
{
    *(rt_plane *)to = *(const rt_plane *)shape;
}

static bool prepare(void *shape, rti_refusal *why)
{
    rt_plane *p = shape;
    if (!rti_check_finite(p->point, "point", why) || !rti_check_direction(p->normal, "normal", why))
        return false;
    p->normal = rti_direction(p->normal);
    return true;
}

rt_status rt_plane_check(const rt_plane *p)
{
    return rt_vec3_is_finite(p->point) && rti_is_unit(p->normal) ? RT_OK : RT_ERR_INVALID_ARGUMENT;
}


enum { POINT, NORMAL, MATERIAL };
static const rti_key keys[] = {{"point", RTI_VALUE_VEC3, true, NULL},
                               {"normal", RTI_VALUE_VEC3, true, NULL},
                               {"material", RTI_VALUE_NAME, true, NULL}};

static void from_values(void *shape, const rti_value *v)
{
    *(rt_plane *)shape = rt_plane_make(v[POINT].v, v[NORMAL].v, v[MATERIAL].id);
}

const rti_shape_class rti_shape_plane = {
    "plane", sizeof(rt_plane), sizeof(rt_plane), offsetof(rt_plane, material), false,
    prepare, NULL, pack, leaf, leaf_batch, true, finish, finish_batch, keys, sizeof keys / sizeof keys[0], from_values,
};

/* rt_scene_add_plane, rt_scene_planes */
RTI_SHAPE_SCENE_CALLS(PLANE, plane)
