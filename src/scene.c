/* Building, committing and querying scenes. */
#include <string.h>
#include "alloc_internal.h"
#include "scene_internal.h"
#include "shape_internal.h"
#include "bvh_internal.h"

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

/* Frees what rt_scene_commit built. */
static void rt_scene_release_accel(rt_scene *s)
{
    rt_mem_free(&s->alloc, s->sphere_data, s->sphere_bvh.n_prims * sizeof *s->sphere_data);
    rt_mem_free(&s->alloc, s->cylinder_data, s->cylinder_bvh.n_prims * sizeof *s->cylinder_data);
    s->sphere_data = NULL;
    s->cylinder_data = NULL;
    rt_bvh_free(&s->sphere_bvh, &s->alloc);
    rt_bvh_free(&s->cylinder_bvh, &s->alloc);
    s->committed = false;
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
    rt_scene_release_accel(s);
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
    s->options.cancel = NULL;
    s->options.cancel_ud = NULL;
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

void rt_scene_set_accel(rt_scene *s, rt_accel accel)
{
    s->accel = accel;
    s->committed = false;
}

/* The box of a shape, widened by a few ulps so rounding in its computation
 * cannot cut the shape off. */
static rt_box rt_box_around(rt_vec3 lo, rt_vec3 hi)
{
    rt_box b;
    rt_real pad = 4 * RT_REAL_EPSILON * (rt_vec3_max_abs(lo) > rt_vec3_max_abs(hi) ? rt_vec3_max_abs(lo)
                                                                                    : rt_vec3_max_abs(hi));
    b.lo = rt_vec3_sub(lo, rt_vec3_splat(pad));
    b.hi = rt_vec3_add(hi, rt_vec3_splat(pad));
    return b;
}

static rt_box rt_sphere_box(const rt_sphere *sp)
{
    rt_vec3 r = rt_vec3_splat(sp->radius);
    return rt_box_around(rt_vec3_sub(sp->center, r), rt_vec3_add(sp->center, r));
}

/* The end discs of radius r across unit axis a reach r sqrt(1 - a_i^2)
 * along each coordinate i. */
static rt_box rt_cylinder_box(const rt_cylinder *c)
{
    rt_vec3 top = rt_vec3_add_scaled(c->base, c->axis, c->height);
    rt_vec3 a2 = rt_vec3_mul(c->axis, c->axis);
    rt_vec3 e = rt_vec3_make(c->radius * rt_rsqrt(a2.x < 1 ? 1 - a2.x : 0),
                             c->radius * rt_rsqrt(a2.y < 1 ? 1 - a2.y : 0),
                             c->radius * rt_rsqrt(a2.z < 1 ? 1 - a2.z : 0));
    return rt_box_around(rt_vec3_sub(rt_vec3_min(c->base, top), e), rt_vec3_add(rt_vec3_max(c->base, top), e));
}

static bool rt_scene_wants_bvh(const rt_scene *s, size_t n)
{
    return s->accel == RT_ACCEL_BVH || (s->accel == RT_ACCEL_AUTO && n >= RT_ACCEL_BVH_MIN);
}

/* Builds the hierarchy of one bounded kind from its boxes (temporary). */
static rt_status rt_scene_build_kind(rt_scene *s, rt_bvh *bvh, size_t n, rt_box (*box_of)(const void *),
                                     const void *items, size_t elem, rt_cancel_fn cancel, void *ud)
{
    rt_box *boxes;
    rt_status st;
    size_t i;
    if (n == 0)
        return RT_OK;
    boxes = rt_mem_alloc(&s->alloc, n * sizeof *boxes);
    if (!boxes)
        return RT_ERR_NO_MEMORY;
    for (i = 0; i < n; i++)
        boxes[i] = box_of((const char *)items + i * elem);
    st = rt_bvh_build(bvh, &s->alloc, boxes, n, !rt_scene_wants_bvh(s, n), cancel, ud);
    rt_mem_free(&s->alloc, boxes, n * sizeof *boxes);
    return st;
}

static rt_box rt_sphere_box_of(const void *p) { return rt_sphere_box(p); }
static rt_box rt_cylinder_box_of(const void *p) { return rt_cylinder_box(p); }

static rt_status rt_scene_build(rt_scene *s, rt_cancel_fn cancel, void *ud)
{
    rt_status st;
    size_t i;
    st = rt_scene_build_kind(s, &s->sphere_bvh, s->n_spheres, rt_sphere_box_of, s->spheres, sizeof *s->spheres,
                             cancel, ud);
    if (st == RT_OK)
        st = rt_scene_build_kind(s, &s->cylinder_bvh, s->n_cylinders, rt_cylinder_box_of, s->cylinders,
                                 sizeof *s->cylinders, cancel, ud);
    if (st != RT_OK)
        return st;
    if (s->n_spheres) {
        s->sphere_data = rt_mem_alloc(&s->alloc, s->n_spheres * sizeof *s->sphere_data);
        if (!s->sphere_data)
            return RT_ERR_NO_MEMORY;
        for (i = 0; i < s->n_spheres; i++) {
            const rt_sphere *sp = &s->spheres[s->sphere_bvh.order[i]];
            s->sphere_data[i].cx = sp->center.x;
            s->sphere_data[i].cy = sp->center.y;
            s->sphere_data[i].cz = sp->center.z;
            s->sphere_data[i].r2 = sp->radius * sp->radius;
        }
    }
    if (s->n_cylinders) {
        s->cylinder_data = rt_mem_alloc(&s->alloc, s->n_cylinders * sizeof *s->cylinder_data);
        if (!s->cylinder_data)
            return RT_ERR_NO_MEMORY;
        for (i = 0; i < s->n_cylinders; i++)
            s->cylinder_data[i] = s->cylinders[s->cylinder_bvh.order[i]];
    }
    return RT_OK;
}

rt_status rt_scene_commit(rt_scene *s)
{
    return rt_scene_commit_with(s, NULL, NULL);
}

rt_status rt_scene_commit_with(rt_scene *s, rt_cancel_fn cancel, void *ud)
{
    rt_status st;
    rt_scene_release_accel(s);
    st = rt_scene_build(s, cancel, ud);
    if (st != RT_OK) {
        rt_scene_release_accel(s);
        return st;
    }
    s->committed = true;
    return RT_OK;
}

bool rt_scene_is_committed(const rt_scene *s)
{
    return s->committed;
}

/* ---- queries ----
 * Each bounded kind is searched through its hierarchy (a flat scene's is one
 * leaf behind one box). A leaf function tests the leaf's shapes in order,
 * shrinking *t_max with every closer hit, and returns how many it found
 * (stopping at the first if `any`). */

typedef struct rt_found {
    rt_real t_max;
    uint32_t index; /* leaf position of the nearest hit so far */
    int part;       /* cylinder part */
} rt_found;

typedef int (*rt_leaf_fn)(const rt_scene *s, const rt_ray_query *q, uint32_t first, uint32_t count,
                          rt_real t_min, rt_found *f, bool any);

static int rt_sphere_leaf(const rt_scene *s, const rt_ray_query *q, uint32_t first, uint32_t count,
                          rt_real t_min, rt_found *f, bool any)
{
    uint32_t i;
    int hits = 0;
    for (i = first; i < first + count; i++) {
        const rt_sphere_packed *p = &s->sphere_data[i];
        rt_vec3 d = rt_vec3_make(q->o.x - p->cx, q->o.y - p->cy, q->o.z - p->cz);
        rt_real root[2], t;
        int n = rt_quadric_roots(d, q->d, q->a, q->inv_a, p->r2, root);
        if (rt_roots_nearest(n, root, t_min, f->t_max, &t)) {
            f->t_max = t;
            f->index = i;
            hits++;
            if (any)
                break;
        }
    }
    return hits;
}

static int rt_cylinder_leaf(const rt_scene *s, const rt_ray_query *q, uint32_t first, uint32_t count,
                            rt_real t_min, rt_found *f, bool any)
{
    rt_ray r = rt_ray_make(q->o, q->d);
    uint32_t i;
    int hits = 0, part;
    rt_real t;
    for (i = first; i < first + count; i++)
        if (rt_cylinder_nearest(&s->cylinder_data[i], r, t_min, f->t_max, &t, &part)) {
            f->t_max = t;
            f->index = i;
            f->part = part;
            hits++;
            if (any)
                break;
        }
    return hits;
}

/* True if the ray may meet the guard sphere of a single-leaf tree within
 * (t_min, t_max). For t_min >= 0 a miss needs no root: the line passes the
 * sphere by, or it starts outside moving away; otherwise the roots decide. */
static bool rt_bvh_guard_hit(const rt_bvh *bvh, const rt_ray_query *q, rt_real t_min, rt_real t_max)
{
    rt_vec3 f = rt_vec3_sub(q->o, bvh->guard_center);
    rt_real b = -rt_vec3_dot(f, q->d), root[2];
    rt_vec3 l = rt_vec3_add_scaled(f, q->d, b * q->inv_a);
    if (!(bvh->guard_r2 - rt_vec3_dot(l, l) >= 0))
        return false;
    if (t_min >= 0)
        return b > 0 || rt_vec3_dot(f, f) <= bvh->guard_r2;
    if (!rt_quadric_roots(f, q->d, q->a, q->inv_a, bvh->guard_r2, root))
        return false;
    return root[1] >= t_min && root[0] <= t_max;
}

/* Ordered traversal: of a node's children hit, the nearest is visited next
 * and the others stay on the stack with their entry distances, to be skipped
 * if a hit found meanwhile is closer. Returns the number of hits
 * found; counts tested boxes and shapes into visited[0] and visited[1]. */
static int rt_bvh_traverse(const rt_scene *s, const rt_bvh *bvh, rt_leaf_fn leaf, rt_ray_query *q,
                           rt_real t_min, rt_found *f, bool any, uint64_t visited[2])
{
    typedef struct rt_bvh_entry {
        uint32_t child, count; /* as in rt_bvh_node */
        rt_real entry;
    } rt_bvh_entry;
    rt_bvh_entry stack[(RT_BVH_WIDTH - 1) * RT_BVH_MAX_DEPTH + 1], cur;
    int sp = 0, hits = 0;
    if (!q->has_inv)
        rt_ray_query_init_inv(q);
    cur.child = 0;
    cur.count = 0;
    for (;;) {
        if (cur.count) {
            visited[1] += cur.count;
            hits += leaf(s, q, cur.child, cur.count, t_min, f, any);
            if (hits && any)
                break;
        } else {
            const rt_bvh_node *n = &bvh->nodes[cur.child];
            rt_real entry[RT_BVH_WIDTH];
            int base = sp, i, j;
            rt_bvh_node_hit(n, q, t_min, f->t_max, entry);
            visited[0] += RT_BVH_WIDTH;
            /* push the children hit, kept sorted nearest on top (equal
             * entries in child order), and take the top one */
            for (i = 0; i < RT_BVH_WIDTH; i++) {
                if (!(entry[i] < RT_INFINITY))
                    continue;
                /* stack[0 .. sp) is always written; cppcheck cannot follow sp */
                /* cppcheck-suppress uninitvar */
                for (j = sp; j > base && stack[j - 1].entry <= entry[i]; j--)
                    stack[j] = stack[j - 1];
                stack[j].child = n->child[i];
                stack[j].count = n->count[i];
                stack[j].entry = entry[i];
                sp++;
            }
            if (sp > base) {
                cur = stack[--sp];
                continue;
            }
        }
        while (sp > 0 && stack[sp - 1].entry > f->t_max)
            sp--;
        if (sp == 0)
            break;
        cur = stack[--sp];
    }
    return hits;
}

/* The shapes of one bounded kind: a single leaf behind its guard sphere, or
 * the hierarchy. */
static int rt_kind_query(const rt_scene *s, const rt_bvh *bvh, rt_leaf_fn leaf, rt_ray_query *q,
                         rt_real t_min, rt_found *f, bool any, rt_shape_kind kind, rt_render_stats *stats)
{
    uint64_t visited[2] = {0, 0};
    int hits = 0;
    if (bvh->n_prims == 0)
        return 0;
    if (bvh->n_nodes == 0) {
        visited[0] = 1;
        if (rt_bvh_guard_hit(bvh, q, t_min, f->t_max)) {
            visited[1] = bvh->n_prims;
            hits = leaf(s, q, 0, (uint32_t)bvh->n_prims, t_min, f, any);
        }
    } else {
        hits = rt_bvh_traverse(s, bvh, leaf, q, t_min, f, any, visited);
    }
    if (stats) {
        stats->nodes_visited += visited[0];
        stats->tests[kind] += visited[1];
        stats->hits[kind] += (uint64_t)hits;
    }
    return hits;
}

static int rt_plane_loop(const rt_scene *s, rt_ray r, rt_real t_min, rt_found *f, bool any,
                         rt_render_stats *stats)
{
    size_t i;
    int hits = 0;
    rt_real t;
    for (i = 0; i < s->n_planes; i++)
        if (rt_plane_nearest(&s->planes[i], r, t_min, f->t_max, &t)) {
            f->t_max = t;
            f->index = (uint32_t)i;
            hits++;
            if (any) {
                i++;
                break;
            }
        }
    if (stats) {
        stats->tests[RT_SHAPE_PLANE] += i;
        stats->hits[RT_SHAPE_PLANE] += (uint64_t)hits;
    }
    return hits;
}

bool rt_scene_intersect_counted(const rt_scene *s, rt_ray r, rt_real t_min, rt_real t_max,
                                rt_hit *hit, rt_render_stats *stats)
{
    rt_ray_query q;
    rt_found f;
    rt_shape_kind kind = RT_SHAPE_KIND_COUNT;
    uint32_t index;
    if (!s->committed)
        return false;
    rt_ray_query_init(&q, r);
    f.t_max = t_max;
    f.index = 0;
    f.part = 0;
    if (rt_kind_query(s, &s->sphere_bvh, rt_sphere_leaf, &q, t_min, &f, false, RT_SHAPE_SPHERE, stats))
        kind = RT_SHAPE_SPHERE;
    if (rt_kind_query(s, &s->cylinder_bvh, rt_cylinder_leaf, &q, t_min, &f, false, RT_SHAPE_CYLINDER, stats))
        kind = RT_SHAPE_CYLINDER;
    if (rt_plane_loop(s, r, t_min, &f, false, stats))
        kind = RT_SHAPE_PLANE;
    switch (kind) {
    case RT_SHAPE_SPHERE:
        index = s->sphere_bvh.order[f.index];
        rt_sphere_finish(&s->spheres[index], r, f.t_max, hit);
        break;
    case RT_SHAPE_CYLINDER:
        index = s->cylinder_bvh.order[f.index];
        rt_cylinder_finish(&s->cylinders[index], r, f.t_max, f.part, hit);
        break;
    case RT_SHAPE_PLANE:
        index = f.index;
        rt_plane_finish(&s->planes[index], r, f.t_max, hit);
        break;
    default:
        return false;
    }
    hit->shape = index;
    return true;
}

bool rt_scene_occluded_counted(const rt_scene *s, rt_ray r, rt_real t_min, rt_real t_max,
                               rt_render_stats *stats)
{
    rt_ray_query q;
    rt_found f;
    if (!s->committed)
        return false;
    rt_ray_query_init(&q, r);
    f.t_max = t_max;
    f.index = 0;
    f.part = 0;
    return rt_kind_query(s, &s->sphere_bvh, rt_sphere_leaf, &q, t_min, &f, true, RT_SHAPE_SPHERE, stats) ||
           rt_kind_query(s, &s->cylinder_bvh, rt_cylinder_leaf, &q, t_min, &f, true, RT_SHAPE_CYLINDER, stats) ||
           rt_plane_loop(s, r, t_min, &f, true, stats);
}

bool rt_scene_intersect(const rt_scene *s, rt_ray r, rt_real t_min, rt_real t_max, rt_hit *hit)
{
    return rt_scene_intersect_counted(s, r, t_min, t_max, hit, NULL);
}

bool rt_scene_occluded(const rt_scene *s, rt_ray r, rt_real t_min, rt_real t_max)
{
    return rt_scene_occluded_counted(s, r, t_min, t_max, NULL);
}
