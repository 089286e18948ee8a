/* Building, committing and querying scenes. */
#include <string.h>
#include "alloc_internal.h"
#include "material_internal.h"
#include "scene_internal.h"

rt_status rt_scene_create(rt_scene **out, const rt_allocator *alloc)
{
    rt_allocator a = rti_allocator_resolve(alloc);
    rt_scene *s = rti_mem_alloc(&a, sizeof *s);
    *out = NULL;
    if (!s)
        return RT_ERR_NO_MEMORY;
    memset(s, 0, sizeof *s);
    s->alloc = a;
    s->ambient = s->background = rt_vec3_splat(0);
    *out = s;
    return RT_OK;
}

/* Frees what rt_scene_commit built. */
static void release_accel(rt_scene *s)
{
    rti_accel_free(&s->accel, &s->alloc);
    s->committed = false;
}

void rt_scene_destroy(rt_scene *s)
{
    rt_allocator a;
    int k;
    if (!s)
        return;
    a = s->alloc;
    rti_mem_free(&a, s->materials, s->cap_materials * sizeof *s->materials);
    for (k = 0; k < RT_SHAPE_KIND_COUNT; k++)
        rti_mem_free(&a, s->shapes[k].data, s->shapes[k].cap * rti_shape_classes[k]->size);
    rti_mem_free(&a, s->lights, s->cap_lights * sizeof *s->lights);
    release_accel(s);
    rti_mem_free(&a, s, sizeof *s);
}

/* Appends one elem-byte item to a growable array of the scene. */
static rt_status push(rt_scene *s, void **data, size_t *count, size_t *cap, size_t elem, const void *item)
{
    rt_status st = rti_array_reserve_one(&s->alloc, data, *count, cap, elem);
    if (st != RT_OK)
        return st;
    memcpy((char *)*data + *count * elem, item, elem);
    (*count)++;
    s->committed = false;
    return RT_OK;
}

rt_status rt_scene_add_material(rt_scene *s, const rt_material *m, uint32_t *id)
{
    return rti_scene_add_material(s, m, id, NULL);
}

rt_status rti_scene_add_material(rt_scene *s, const rt_material *m, uint32_t *id, rti_refusal *why)
{
    rt_status st;
    if (!rti_material_valid(m, why))
        return RT_ERR_INVALID_ARGUMENT;
    if (s->n_materials >= UINT32_MAX - 1) /* UINT32_MAX is never an index */
        return RT_ERR_TOO_LARGE;
    st = push(s, (void **)&s->materials, &s->n_materials, &s->cap_materials, sizeof *m, m);
    if (st == RT_OK && id)
        *id = (uint32_t)(s->n_materials - 1);
    return st;
}

rt_status rti_scene_add_shape(rt_scene *s, rt_shape_kind kind, const void *shape, rti_refusal *why)
{
    const rti_shape_class *c = rti_shape_classes[kind];
    rti_shape_array *arr = &s->shapes[kind];
    rti_any_shape copy;
    uint32_t material;
    memcpy(copy.bytes, shape, c->size);
    if (!c->prepare(copy.bytes, why))
        return RT_ERR_INVALID_ARGUMENT;
    memcpy(&material, copy.bytes + c->material_offset, sizeof material);
    if (!rti_check_material(material, s->n_materials, why))
        return RT_ERR_INVALID_ARGUMENT;
    return push(s, &arr->data, &arr->count, &arr->cap, c->size, copy.bytes);
}

const void *rti_scene_shapes(const rt_scene *s, rt_shape_kind kind, size_t *count)
{
    *count = s->shapes[kind].count;
    return s->shapes[kind].data;
}

/* A light as the scene stores it: a directional light's direction is
 * normalised (rti_direction, then once more: the bits lights have always
 * had), and every value checked, in the scene file's order. */
static bool light_prepare(rt_light *l, rti_refusal *why)
{
    if (l->kind == RT_LIGHT_DIRECTIONAL) {
        if (!rti_check_direction(l->direction, "direction", why) ||
            !rti_check_each_nonnegative(l->radiance, "radiance", why))
            return false;
        l->direction = rt_vec3_normalize(rti_direction(l->direction));
    } else if (l->kind == RT_LIGHT_POINT) {
        if (!rti_check_finite(l->position, "position", why) ||
            !rti_check_each_nonnegative(l->radiance, "intensity", why))
            return false;
    }
    return rt_light_check(l) == RT_OK || rti_refuse(why, "kind", 0, false, RTI_RULE_INT_RANGE, 0, 1, "");
}

rt_status rti_scene_add_light(rt_scene *s, rt_light l, rti_refusal *why)
{
    if (!light_prepare(&l, why))
        return RT_ERR_INVALID_ARGUMENT;
    return push(s, (void **)&s->lights, &s->n_lights, &s->cap_lights, sizeof l, &l);
}

rt_status rt_scene_add_light(rt_scene *s, rt_light l)
{
    return rti_scene_add_light(s, l, NULL);
}

rt_status rti_scene_set_ambient(rt_scene *s, rt_vec3 la, rti_refusal *why)
{
    if (!rti_check_each_nonnegative(la, "ambient", why))
        return RT_ERR_INVALID_ARGUMENT;
    s->ambient = la;
    if (!s->background_set)
        s->background = la;
    return RT_OK;
}

rt_status rti_scene_set_background(rt_scene *s, rt_vec3 bg, rti_refusal *why)
{
    if (!rti_check_each_nonnegative(bg, "background", why))
        return RT_ERR_INVALID_ARGUMENT;
    s->background = bg;
    s->background_set = true;
    return RT_OK;
}

rt_status rt_scene_set_ambient(rt_scene *s, rt_vec3 la)
{
    return rti_scene_set_ambient(s, la, NULL);
}

rt_status rt_scene_set_background(rt_scene *s, rt_vec3 bg)
{
    return rti_scene_set_background(s, bg, NULL);
}

rt_vec3 rt_scene_ambient(const rt_scene *s) { return s->ambient; }
rt_vec3 rt_scene_background(const rt_scene *s) { return s->background; }

const rt_material *rt_scene_materials(const rt_scene *s, size_t *count)
{
    *count = s->n_materials;
    return s->materials;
}

const rt_light *rt_scene_lights(const rt_scene *s, size_t *count)
{
    *count = s->n_lights;
    return s->lights;
}

void rt_scene_set_accel(rt_scene *s, rt_accel accel)
{
    s->accel_mode = accel;
    s->committed = false;
}

rt_status rt_scene_commit(rt_scene *s)
{
    return rt_scene_commit_with(s, NULL, NULL);
}

rt_status rt_scene_commit_with(rt_scene *s, rt_cancel_fn cancel, void *ud)
{
    const void *shapes[RT_SHAPE_KIND_COUNT];
    size_t count[RT_SHAPE_KIND_COUNT];
    rti_accel_request req;
    rt_status st;
    int k;
    release_accel(s);
    for (k = 0; k < RT_SHAPE_KIND_COUNT; k++) {
        shapes[k] = s->shapes[k].data;
        count[k] = s->shapes[k].count;
    }
    req.bvh_min = s->accel_mode == RT_ACCEL_BVH ? 0 : s->accel_mode == RT_ACCEL_FLAT ? SIZE_MAX : RT_ACCEL_BVH_MIN;
    req.cancel = cancel;
    req.cancel_ud = ud;
    st = rti_accel_build(&s->accel, &s->alloc, shapes, count, &req);
    s->committed = st == RT_OK;
    return st;
}

bool rt_scene_is_committed(const rt_scene *s)
{
    return s->committed;
}

/* ---- queries ---- */

/* The index within its kind of the shape at leaf position `at`. */
static uint32_t shape_index(const rt_scene *s, rt_shape_kind kind, uint32_t at)
{
    return rti_shape_classes[kind]->bounded ? s->accel.kinds[kind].bvh.order[at] : at;
}

static const char *shape_at(const rt_scene *s, rt_shape_kind kind, uint32_t index)
{
    return (const char *)s->shapes[kind].data + (size_t)index * rti_shape_classes[kind]->size;
}

/* The hit at t on part `part` of the shape at leaf position `at` of the
 * kind (the one shape a query finishes). */
static void hit_finish(const rt_scene *s, rt_shape_kind kind, uint32_t at, int part, const rt_ray *r, rt_real t,
                       rt_hit *hit)
{
    uint32_t index = shape_index(s, kind, at);
    rti_shape_classes[kind]->finish(shape_at(s, kind, index), r, t, part, hit);
    hit->shape = index;
}

bool rti_scene_intersect(const rt_scene *s, const rt_ray *r, rt_real t_min, rt_real t_max, rt_hit *hit,
                         rt_render_stats *stats)
{
    rti_query q;
    if (!s->committed)
        return false;
    rti_query_init(&q, r, t_min, t_max, false);
    if (!rti_accel_query(&s->accel, &q, stats))
        return false;
    hit_finish(s, q.kind, q.index, q.part, r, q.t_max, hit);
    return true;
}

void rti_scene_hits_sorted(const rt_scene *s, const rti_batch *b, uint32_t *scratch, uint32_t *lane,
                           const rti_surface_lanes *out, size_t *seg)
{
    /* bucket m * S + k holds the hits of material kind m on shape kind k;
     * the last one the misses */
    enum { S = RT_SHAPE_KIND_COUNT, M = RT_MATERIAL_KIND_COUNT, BUCKETS = M * S + 1 };
    uint32_t *key = scratch, *shape = scratch + b->n, *material = scratch + 2 * b->n;
    size_t i, j, m, k, at[BUCKETS] = {0}, start[BUCKETS + 1];
    for (i = 0; i < b->n; i++) {
        rt_shape_kind kind = (rt_shape_kind)b->kind[i];
        key[i] = BUCKETS - 1;
        if (b->found[i]) {
            shape[i] = shape_index(s, kind, b->index[i]);
            memcpy(&material[i], shape_at(s, kind, shape[i]) + rti_shape_classes[kind]->material_offset,
                   sizeof(uint32_t));
            key[i] = (uint32_t)s->materials[material[i]].kind * S + (uint32_t)kind;
        }
        at[key[i]]++;
    }
    start[0] = 0;
    for (k = 0; k < BUCKETS; k++) {
        start[k + 1] = start[k] + at[k];
        at[k] = start[k];
    }
    for (m = 0; m <= M; m++)
        seg[m] = start[m * S];
    seg[M + 1] = b->n;
    for (i = 0; i < b->n; i++) {
        j = at[key[i]]++;
        lane[j] = (uint32_t)i;
        if (key[i] != BUCKETS - 1)
            out->shape[j] = shape[i], out->material[j] = material[i];
    }
    for (m = 0; m < M; m++)
        for (k = 0; k < S; k++) {
            const rti_shape_class *c = rti_shape_classes[k];
            size_t from = start[m * S + k], to = start[m * S + k + 1];
            if (from == to)
                continue;
            if (c->finish_batch) {
                c->finish_batch(s->shapes[k].data, b, lane, from, to, out);
                continue;
            }
            for (j = from; j < to; j++) {
                rt_ray r;
                rti_surface at;
                rt_hit h;
                i = lane[j];
                r = rt_ray_make(rt_vec3_make(b->ox[i], b->oy[i], b->oz[i]), rt_vec3_make(b->dx[i], b->dy[i], b->dz[i]));
                hit_finish(s, (rt_shape_kind)k, b->index[i], b->part[i], &r, b->t_max[i], &h);
                at.point = h.point, at.normal = h.normal, at.shading = h.shading, at.error = h.error;
                rti_surface_put(*out, j, at, r.direction);
            }
        }
}

bool rti_scene_occluded(const rt_scene *s, const rt_ray *r, rt_real t_min, rt_real t_max, rt_render_stats *stats)
{
    rti_query q;
    if (!s->committed)
        return false;
    rti_query_init(&q, r, t_min, t_max, true);
    return rti_accel_query(&s->accel, &q, stats);
}

bool rt_scene_intersect(const rt_scene *s, rt_ray r, rt_real t_min, rt_real t_max, rt_hit *hit)
{
    return rti_scene_intersect(s, &r, t_min, t_max, hit, NULL);
}

bool rt_scene_occluded(const rt_scene *s, rt_ray r, rt_real t_min, rt_real t_max)
{
    return rti_scene_occluded(s, &r, t_min, t_max, NULL);
}
