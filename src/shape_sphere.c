/* The sphere kind: |p - center| = radius. */
#include <stddef.h>
#include "scene_internal.h"

/* A sphere as the leaf reads it. */
typedef struct packed {
    rt_real cx, cy, cz, r2;
} packed;

int rt_sphere_roots(const rt_sphere *s, rt_ray r, rt_real t[2])
{
    return rti_quadric_roots_any(rt_vec3_sub(r.origin, s->center), r.direction, s->radius * s->radius, t);
}

static bool nearest(const rt_sphere *s, rt_ray r, rt_real t_min, rt_real t_max, rt_real *t)
{
    rt_real root[2];
    return rti_roots_nearest_of(rt_sphere_roots(s, r, root), root, t_min, t_max, t);
}

/* The surface where the ray o + t d meets the sphere of centre c. */
RTI_INLINE rti_surface surface(rt_vec3 c, rt_real radius, rt_vec3 o, rt_vec3 d, rt_real t)
{
    rti_surface at;
    rt_vec3 v = rt_vec3_sub(rt_vec3_add_scaled(o, d, t), c);
    rt_real len = rt_vec3_length(v);
    rt_vec3 n = len > 0 ? rt_vec3_scale(v, 1 / len) : rt_vec3_make(0, 0, 1);
    rt_vec3 p = rt_vec3_add_scaled(c, n, radius);
    /* The point, against centre + radius v/|v| (on the sphere): |v| and 1/|v|
     * round n by gamma(5), the product by the radius adds one, the sum with
     * the centre one on |p|. The query rounds o - centre and |f|^2 - r^2 by
     * gamma(6) r^2, gamma(3) r as a distance: gamma(10) on radius n in all. */
    at.point = p;
    at.normal = at.shading = n;
    at.error = rti_error_sum3(rti_gamma(10), rt_vec3_scale(n, radius), rti_gamma(1), p, 0, p);
    return at;
}

static void finish(const void *shape, const rt_ray *r, rt_real t, int part, rt_hit *hit)
{
    const rt_sphere *s = shape;
    rti_surface at = surface(s->center, s->radius, r->origin, r->direction, t);
    (void)part;
    rti_hit_set(hit, t, &at, s->material, RT_SHAPE_SPHERE, r->direction);
}

/* Member m of sphere k, read for a loop over lanes. */
#define MEMBER(k, m) rti_shape_real(shapes, sizeof(rt_sphere), offsetof(rt_sphere, m), k)

RTI_LANES static void finish_batch(const void *shapes, const rti_batch *b, const uint32_t *lane, size_t from,
                                   size_t to, const rti_surface_lanes *out)
{
    RTI_FINISH_LANES(b, lane, from, to, out, {
        rt_vec3 c = rt_vec3_make(MEMBER(k, center.x), MEMBER(k, center.y), MEMBER(k, center.z));
        at = surface(c, MEMBER(k, radius), r.o, r.d, r.t);
    });
}

#undef MEMBER

bool rt_sphere_intersect(const rt_sphere *s, rt_ray r, rt_real t_min, rt_real t_max, rt_hit *hit)
{
    rt_real t;
    if (!nearest(s, r, t_min, t_max, &t))
        return false;
    finish(s, &r, t, 0, hit);
    return true;
}

/* o + t d against packed sphere p, with a = d.d, inv_a = 1 / a. */
RTI_INLINE rti_quadric setup(packed p, rt_vec3 o, rt_vec3 d, rt_real a, rt_real inv_a)
{
    return rti_quadric_setup(rt_vec3_make(o.x - p.cx, o.y - p.cy, o.z - p.cz), d, a, inv_a, p.r2);
}

static int leaf(const void *data, rti_query *q, uint32_t first, uint32_t count)
{
    const packed *spheres = data;
    uint32_t i;
    int hits = 0;
    for (i = first; i < first + count; i++) {
        rti_quadric qd = setup(spheres[i], q->o, q->d, q->a, q->inv_a);
        rt_real t;
        if (rti_quadric_real(&qd) && rti_roots_nearest(rti_quadric_solve(&qd), q->t_min, q->t_max, &t)) {
            q->t_max = t;
            q->index = i;
            hits++;
            if (q->any)
                break;
        }
    }
    return hits;
}

/* Shape k against every lane of a batch (the arrays of rti_batch, passed
 * as restrict parameters so the compiler knows they do not overlap). */
RTI_LANES static void sphere_lanes(packed p, uint32_t k, size_t lanes, uint32_t stop, const rt_real *restrict ox,
                                   const rt_real *restrict oy, const rt_real *restrict oz, const rt_real *restrict dx,
                                   const rt_real *restrict dy, const rt_real *restrict dz, const rt_real *restrict a,
                                   const rt_real *restrict inv_a, const rt_real *restrict t_min,
                                   rt_real *restrict t_max, uint32_t *restrict index, uint32_t *restrict hits,
                                   uint32_t *restrict active)
{
    size_t i;
    RTI_SIMD
    for (i = 0; i < lanes; i++) {
        rt_real t;
        rti_quadric qd = setup(p, rt_vec3_make(ox[i], oy[i], oz[i]), rt_vec3_make(dx[i], dy[i], dz[i]), a[i], inv_a[i]);
        bool hit = rti_roots_nearest(rti_quadric_solve(&qd), t_min[i], t_max[i], &t);
        rti_lane_hit(hit, t, k, stop, &t_max[i], &index[i], &hits[i], &active[i]);
    }
}

static void leaf_batch(const void *data, rti_batch *b, uint32_t first, uint32_t count)
{
    const packed *spheres = data;
    uint32_t k;
    for (k = first; k < first + count; k++)
        sphere_lanes(spheres[k], k, RTI_BATCH_LANES * b->groups, b->any, b->ox, b->oy, b->oz, b->dx, b->dy, b->dz, b->a,
                   b->inv_a, b->t_min, b->t_max, b->index, b->hits, b->active);
}

static void pack(void *to, const void *shape)
{
    const rt_sphere *s = shape;
    packed *p = to;
    p->cx = s->center.x;
    p->cy = s->center.y;
    p->cz = s->center.z;
    p->r2 = s->radius * s->radius;
}

static rti_box box(const void *shape)
{
    const rt_sphere *s = shape;
    rt_vec3 r = rt_vec3_splat(s->radius);
    return rti_box_around(rt_vec3_sub(s->center, r), rt_vec3_add(s->center, r));
}

static bool valid(const rt_sphere *s, rti_refusal *why)
{
    return rti_check_finite(s->center, "center", why) && rti_check_radius(s->radius, "radius", why);
}

static bool prepare(void *shape, rti_refusal *why)
{
    return valid(shape, why);
}

rt_status rt_sphere_check(const rt_sphere *s)
{
    return valid(s, NULL) ? RT_OK : RT_ERR_INVALID_ARGUMENT;
}


enum { CENTER, RADIUS, MATERIAL };
static const rti_key keys[] = {{"center", RTI_VALUE_VEC3, true, NULL},
                               {"radius", RTI_VALUE_REAL, true, NULL},
                               {"material", RTI_VALUE_NAME, true, NULL}};

static void from_values(void *shape, const rti_value *v)
{
    *(rt_sphere *)shape = rt_sphere_make(v[CENTER].v, v[RADIUS].v.x, v[MATERIAL].id);
}

const rti_shape_class rti_shape_sphere = {
    "sphere", sizeof(rt_sphere), sizeof(packed), offsetof(rt_sphere, material), true,
    prepare, box, pack, leaf, leaf_batch, true, finish, finish_batch, keys, sizeof keys / sizeof keys[0], from_values,
};

/* rt_scene_add_sphere, rt_scene_spheres */
RTI_SHAPE_SCENE_CALLS(SPHERE, sphere)
