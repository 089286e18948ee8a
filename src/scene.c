/* Building, committing and querying scenes. */
#include <string.h>
#include "alloc_internal.h"
#include "scene_internal.h"
#include "shape_internal.h"

rt_status rt_scene_create(rt_scene **out, const rt_allocator *alloc)
{
    rt_allocator a = rt_allocator_resolve(alloc);
    rt_scene *s = rt_mem_alloc(&a, sizeof *s);
    *out = NULL;
    if (!s)
        return RT_ERR_NO_MEMORY;
    memset(s, 0, sizeof *s);
    s->alloc = a;
    s->ambient = s->background = rt_vec3_splat(0);
    rt_render_options_default(&s->options);
    (void)rt_camera_set(&s->camera, rt_vec3_make(0, 0, 1), rt_vec3_splat(0), rt_vec3_make(0, 1, 0), 45);
    *out = s;
    return RT_OK;
}

void rt_scene_destroy(rt_scene *s)
{
    rt_allocator a;
    if (!s)
        return;
    a = s->alloc;
    rt_mem_free(&a, s->materials, s->cap_materials * sizeof *s->materials);
    rt_mem_free(&a, s->spheres, s->cap_spheres * sizeof *s->spheres);
    rt_mem_free(&a, s->planes, s->cap_planes * sizeof *s->planes);
    rt_mem_free(&a, s->cylinders, s->cap_cylinders * sizeof *s->cylinders);
    rt_mem_free(&a, s->lights, s->cap_lights * sizeof *s->lights);
    rt_mem_free(&a, s, sizeof *s);
}

/* Appends one elem-byte item to a growable array of the scene. */
static rt_status rt_scene_push(rt_scene *s, void **data, size_t *count, size_t *cap, size_t elem,
                               const void *item)
{
    rt_status st = rt_array_reserve_one(&s->alloc, data, *count, cap, elem);
    if (st != RT_OK)
        return st;
    memcpy((char *)*data + *count * elem, item, elem);
    (*count)++;
    s->committed = false;
    return RT_OK;
}

rt_status rt_scene_add_material(rt_scene *s, const rt_material *m, uint32_t *id)
{
    rt_status st;
    if (rt_material_check(m) != RT_OK || s->n_materials >= UINT32_MAX)
        return RT_ERR_INVALID_ARGUMENT;
    st = rt_scene_push(s, (void **)&s->materials, &s->n_materials, &s->cap_materials,
                       sizeof *m, m);
    if (st == RT_OK && id)
        *id = (uint32_t)(s->n_materials - 1);
    return st;
}

static bool rt_scene_has_material(const rt_scene *s, uint32_t m)
{
    return m < s->n_materials;
}

rt_status rt_scene_add_sphere(rt_scene *s, rt_sphere sp)
{
    if (rt_sphere_check(&sp) != RT_OK || !rt_scene_has_material(s, sp.material))
        return RT_ERR_INVALID_ARGUMENT;
    return rt_scene_push(s, (void **)&s->spheres, &s->n_spheres, &s->cap_spheres, sizeof sp, &sp);
}

rt_status rt_scene_add_plane(rt_scene *s, rt_plane p)
{
    p.normal = rt_vec3_normalize(p.normal);
    if (rt_plane_check(&p) != RT_OK || !rt_scene_has_material(s, p.material))
        return RT_ERR_INVALID_ARGUMENT;
    return rt_scene_push(s, (void **)&s->planes, &s->n_planes, &s->cap_planes, sizeof p, &p);
}

rt_status rt_scene_add_cylinder(rt_scene *s, rt_cylinder c)
{
    c.axis = rt_vec3_normalize(c.axis);
    if (rt_cylinder_check(&c) != RT_OK || !rt_scene_has_material(s, c.material))
        return RT_ERR_INVALID_ARGUMENT;
    return rt_scene_push(s, (void **)&s->cylinders, &s->n_cylinders, &s->cap_cylinders, sizeof c, &c);
}

rt_status rt_scene_add_light(rt_scene *s, rt_light l)
{
    if (l.kind == RT_LIGHT_DIRECTIONAL)
        l.direction = rt_vec3_normalize(l.direction);
    if (rt_light_check(&l) != RT_OK)
        return RT_ERR_INVALID_ARGUMENT;
    return rt_scene_push(s, (void **)&s->lights, &s->n_lights, &s->cap_lights, sizeof l, &l);
}

static bool rt_is_radiance(rt_vec3 v)
{
    return rt_vec3_is_finite(v) && v.x >= 0 && v.y >= 0 && v.z >= 0;
}

rt_status rt_scene_set_ambient(rt_scene *s, rt_vec3 la)
{
    if (!rt_is_radiance(la))
        return RT_ERR_INVALID_ARGUMENT;
    s->ambient = la;
    if (!s->background_set)
        s->background = la;
    return RT_OK;
}

rt_status rt_scene_set_background(rt_scene *s, rt_vec3 bg)
{
    if (!rt_is_radiance(bg))
        return RT_ERR_INVALID_ARGUMENT;
    s->background = bg;
    s->background_set = true;
    return RT_OK;
}

void rt_scene_set_camera(rt_scene *s, const rt_camera *cam)
{
    s->camera = *cam;
}

rt_status rt_scene_set_options(rt_scene *s, const rt_render_options *opts)
{
    rt_status st = rt_render_options_check(opts);
    if (st != RT_OK)
        return st;
    s->options = *opts;
    s->options.camera = NULL;
    s->options.progress = NULL;
    s->options.progress_ud = NULL;
    return RT_OK;
}

rt_vec3 rt_scene_ambient(const rt_scene *s) { return s->ambient; }
rt_vec3 rt_scene_background(const rt_scene *s) { return s->background; }
const rt_camera *rt_scene_camera(const rt_scene *s) { return &s->camera; }
const rt_render_options *rt_scene_options(const rt_scene *s) { return &s->options; }

const rt_material *rt_scene_materials(const rt_scene *s, size_t *count)
{
    *count = s->n_materials;
    return s->materials;
}

const rt_sphere *rt_scene_spheres(const rt_scene *s, size_t *count)
{
    *count = s->n_spheres;
    return s->spheres;
}

const rt_plane *rt_scene_planes(const rt_scene *s, size_t *count)
{
    *count = s->n_planes;
    return s->planes;
}

const rt_cylinder *rt_scene_cylinders(const rt_scene *s, size_t *count)
{
    *count = s->n_cylinders;
    return s->cylinders;
}

const rt_light *rt_scene_lights(const rt_scene *s, size_t *count)
{
    *count = s->n_lights;
    return s->lights;
}

rt_status rt_scene_commit(rt_scene *s)
{
    s->committed = true;
    return RT_OK;
}

bool rt_scene_is_committed(const rt_scene *s)
{
    return s->committed;
}

/* The nearest hit over each kind in turn; every closer hit shrinks t_max. */
bool rt_scene_intersect_counted(const rt_scene *s, rt_ray r, rt_real t_min, rt_real t_max,
                                rt_hit *hit, rt_render_stats *stats)
{
    size_t i, best = 0;
    int kind = -1, part = RT_CYLINDER_SIDE, best_part = RT_CYLINDER_SIDE;
    uint64_t found[RT_SHAPE_KIND_COUNT] = {0, 0, 0};
    rt_real t;
    if (!s->committed)
        return false;
    for (i = 0; i < s->n_spheres; i++)
        if (rt_sphere_nearest(&s->spheres[i], r, t_min, t_max, &t)) {
            t_max = t;
            best = i;
            kind = RT_SHAPE_SPHERE;
            found[RT_SHAPE_SPHERE]++;
        }
    for (i = 0; i < s->n_cylinders; i++)
        if (rt_cylinder_nearest(&s->cylinders[i], r, t_min, t_max, &t, &part)) {
            t_max = t;
            best = i;
            best_part = part;
            kind = RT_SHAPE_CYLINDER;
            found[RT_SHAPE_CYLINDER]++;
        }
    for (i = 0; i < s->n_planes; i++)
        if (rt_plane_nearest(&s->planes[i], r, t_min, t_max, &t)) {
            t_max = t;
            best = i;
            kind = RT_SHAPE_PLANE;
            found[RT_SHAPE_PLANE]++;
        }
    if (stats) {
        stats->tests[RT_SHAPE_SPHERE] += s->n_spheres;
        stats->tests[RT_SHAPE_CYLINDER] += s->n_cylinders;
        stats->tests[RT_SHAPE_PLANE] += s->n_planes;
        for (i = 0; i < RT_SHAPE_KIND_COUNT; i++)
            stats->hits[i] += found[i];
    }
    switch (kind) {
    case RT_SHAPE_SPHERE:
        rt_sphere_finish(&s->spheres[best], r, t_max, hit);
        break;
    case RT_SHAPE_CYLINDER:
        rt_cylinder_finish(&s->cylinders[best], r, t_max, best_part, hit);
        break;
    case RT_SHAPE_PLANE:
        rt_plane_finish(&s->planes[best], r, t_max, hit);
        break;
    default:
        return false;
    }
    hit->shape = (uint32_t)best;
    return true;
}

bool rt_scene_occluded_counted(const rt_scene *s, rt_ray r, rt_real t_min, rt_real t_max,
                               rt_render_stats *stats)
{
    size_t i, tested[RT_SHAPE_KIND_COUNT] = {0, 0, 0};
    int kind = -1, part;
    rt_real t;
    if (!s->committed)
        return false;
    for (i = 0; kind < 0 && i < s->n_spheres; i++)
        if (rt_sphere_nearest(&s->spheres[i], r, t_min, t_max, &t))
            kind = RT_SHAPE_SPHERE;
    tested[RT_SHAPE_SPHERE] = i;
    for (i = 0; kind < 0 && i < s->n_cylinders; i++)
        if (rt_cylinder_nearest(&s->cylinders[i], r, t_min, t_max, &t, &part))
            kind = RT_SHAPE_CYLINDER;
    tested[RT_SHAPE_CYLINDER] = i;
    for (i = 0; kind < 0 && i < s->n_planes; i++)
        if (rt_plane_nearest(&s->planes[i], r, t_min, t_max, &t))
            kind = RT_SHAPE_PLANE;
    tested[RT_SHAPE_PLANE] = i;
    if (stats) {
        for (i = 0; i < RT_SHAPE_KIND_COUNT; i++)
            stats->tests[i] += tested[i];
        if (kind >= 0)
            stats->hits[kind]++;
    }
    return kind >= 0;
}

bool rt_scene_intersect(const rt_scene *s, rt_ray r, rt_real t_min, rt_real t_max, rt_hit *hit)
{
    return rt_scene_intersect_counted(s, r, t_min, t_max, hit, NULL);
}

bool rt_scene_occluded(const rt_scene *s, rt_ray r, rt_real t_min, rt_real t_max)
{
    return rt_scene_occluded_counted(s, r, t_min, t_max, NULL);
}
