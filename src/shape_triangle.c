/* The triangle kind: the flat triangle a, b, c, whose outward side is the
 * one it is seen counter-clockwise from (normal (b - a) x (c - a)).
 *
 * Rays meet it by the watertight test of Woop, Benthin and Wald (2013), as
 * pbrt-v4 and Embree's robust mode do: the vertices are taken relative to
 * the ray's origin and sheared so that the ray runs along +z from (0, 0);
 * the three edge functions e_i are then 2D cross products of the sheared
 * vertices, and the ray hits where none is negative or none is positive.
 * The shear of a vertex depends only on the vertex and the ray, and the
 * edge function of an edge is the same two products subtracted, so two
 * triangles sharing an edge compute exactly opposite values for it (x y' -
 * y x' rounds to minus y x' - x y'; no FMA contraction): a ray is inside
 * one or the other, or on the edge of both, and never passes between them,
 * at any scale. A zero edge function counts as inside. */
#include <stddef.h>
#include "alloc_internal.h"
#include "scene_internal.h"
#include "raytrace/mesh.h"

/* A triangle as the leaf reads it: a, b, c. */
typedef struct packed {
    rt_real v[9];
} packed;

/* Component k (0, 1, 2) of v, without a branch. */
RTI_INLINE rt_real axis(rt_vec3 v, int k)
{
    return k == 0 ? v.x : k == 1 ? v.y : v.z;
}

/* The shear that takes a ray's direction to +z: kz the axis of its largest
 * component, kx and ky the next two; then x += sx z, y += sy z, z *= sz
 * (sx = -d_kx / d_kz, sy = -d_ky / d_kz, sz = 1 / d_kz). */
typedef struct shear {
    int kx, ky, kz;
    rt_real sx, sy, sz;
} shear;

RTI_INLINE shear shear_of(rt_vec3 d)
{
    shear s;
    rt_vec3 m = rt_vec3_abs(d);
    s.kz = m.x > m.y ? (m.x > m.z ? 0 : 2) : (m.y > m.z ? 1 : 2);
    s.kx = s.kz == 2 ? 0 : s.kz + 1;
    s.ky = s.kx == 2 ? 0 : s.kx + 1;
    s.sz = 1 / axis(d, s.kz);
    s.sx = -axis(d, s.kx) * s.sz;
    s.sy = -axis(d, s.ky) * s.sz;
    return s;
}

/* A vertex relative to the origin, sheared (zr: its z before the scaling
 * by sz, in the units of x and y). */
typedef struct sheared {
    rt_real x, y, z, zr;
} sheared;

RTI_INLINE sheared shear_vertex(rt_vec3 v, rt_vec3 o, shear s)
{
    rt_vec3 p = rt_vec3_sub(v, o);
    sheared r;
    r.zr = axis(p, s.kz);
    r.x = axis(p, s.kx) + s.sx * r.zr;
    r.y = axis(p, s.ky) + s.sy * r.zr;
    r.z = s.sz * r.zr;
    return r;
}

/* The test's result: the edge functions, their sum and t. */
typedef struct crossing {
    rt_real e0, e1, e2, det, t;
    bool hit;
} crossing;

/* The ray o + t d (of shear s) against triangle a, b, c, inside
 * (t_min, t_max); no branch.
 *
 * Near t = 0 the sign of t is not known: a hit with |t| within the bound
 * on the rounding of t is refused, so a ray spawned from the triangle cannot
 * find it again. The bound follows the operations (pbrt-v4's, for this
 * formula without FMA, with x and y measured against z before its scaling,
 * in their own units: pbrt's form, which takes the scaled z, assumes a
 * direction of about unit length): with X, Y, Z the largest |x|, |y|, |z|
 * of the sheared vertices and R the largest unscaled |z|, z is off by
 * dZ = gamma(3) Z at most (a difference, the product with sz), x and y
 * (a difference, sx of two roundings times the unscaled z, |sx| <= 1, and
 * a sum) by dX = gamma(5) (X + R) and dY = gamma(5) (Y + R); an edge
 * function x y' - y x' by dE = 2 (gamma(2) X Y + dY X + dX Y); their t
 * numerator, a sum of three e z, by 3 (gamma(3) max|e| Z + dE Z + dZ max|e|),
 * and t by that over |det|. */
RTI_INLINE crossing crossing_of(rt_vec3 a, rt_vec3 b, rt_vec3 c, rt_vec3 o, shear s, rt_real t_min, rt_real t_max)
{
    sheared p0 = shear_vertex(a, o, s), p1 = shear_vertex(b, o, s), p2 = shear_vertex(c, o, s);
    crossing r;
    bool neg, pos;
    rt_real zmax, rmax, xmax, ymax, emax, dz, dx, dy, de, dt, num;
    r.e0 = p1.x * p2.y - p1.y * p2.x;
    r.e1 = p2.x * p0.y - p2.y * p0.x;
    r.e2 = p0.x * p1.y - p0.y * p1.x;
    neg = (r.e0 < 0) | (r.e1 < 0) | (r.e2 < 0);
    pos = (r.e0 > 0) | (r.e1 > 0) | (r.e2 > 0);
    r.det = r.e0 + r.e1 + r.e2;
    num = r.e0 * p0.z + r.e1 * p1.z + r.e2 * p2.z;
    r.t = num / (r.det != 0 ? r.det : 1);
    zmax = rt_vec3_max_abs(rt_vec3_make(p0.z, p1.z, p2.z));
    rmax = rt_vec3_max_abs(rt_vec3_make(p0.zr, p1.zr, p2.zr));
    xmax = rt_vec3_max_abs(rt_vec3_make(p0.x, p1.x, p2.x));
    ymax = rt_vec3_max_abs(rt_vec3_make(p0.y, p1.y, p2.y));
    emax = rt_vec3_max_abs(rt_vec3_make(r.e0, r.e1, r.e2));
    dz = rti_gamma(3) * zmax;
    dx = rti_gamma(5) * (xmax + rmax);
    dy = rti_gamma(5) * (ymax + rmax);
    de = 2 * (rti_gamma(2) * xmax * ymax + dy * xmax + dx * ymax);
    dt = 3 * (rti_gamma(3) * emax * zmax + de * zmax + dz * emax) / rt_real_fabs(r.det != 0 ? r.det : 1);
    r.hit = !(neg & pos) & (r.det != 0) & (r.t > t_min) & (r.t < t_max) & (rt_real_fabs(r.t) > dt);
    return r;
}

/* The unit outward normal. */
RTI_INLINE rt_vec3 normal_of(rt_vec3 a, rt_vec3 b, rt_vec3 c)
{
    return rti_unit(rt_vec3_cross(rt_vec3_sub(b, a), rt_vec3_sub(c, a)));
}

/* The surface where the ray o + t d meets the triangle: the point from the
 * barycentric coordinates e_i / det of the ray's own test, so that it lies
 * on the triangle, with pbrt-v4's bound gamma(7) sum |b_i v_i| on its
 * distance from the exact hit (the b_i carry the test's rounding). */
RTI_INLINE rti_surface surface(rt_vec3 a, rt_vec3 b, rt_vec3 c, rt_vec3 o, rt_vec3 d)
{
    crossing x = crossing_of(a, b, c, o, shear_of(d), -RT_REAL_MAX, RT_REAL_MAX);
    rt_real inv = 1 / (x.det != 0 ? x.det : 1), b0 = x.e0 * inv, b1 = x.e1 * inv, b2 = x.e2 * inv;
    rt_vec3 p0 = rt_vec3_scale(a, b0), p1 = rt_vec3_scale(b, b1), p2 = rt_vec3_scale(c, b2);
    rti_surface at;
    at.point = rt_vec3_add(rt_vec3_add(p0, p1), p2);
    at.normal = normal_of(a, b, c);
    at.error = rti_error_sum3(rti_gamma(7), p0, rti_gamma(7), p1, rti_gamma(7), p2);
    return at;
}

static void finish(const void *shape, const rt_ray *r, rt_real t, int part, rt_hit *hit)
{
    const rt_triangle *tr = shape;
    rti_surface at = surface(tr->a, tr->b, tr->c, r->origin, r->direction);
    (void)part;
    rti_hit_set(hit, t, &at, tr->material, RT_SHAPE_TRIANGLE, r->direction);
}

bool rt_triangle_intersect(const rt_triangle *tr, rt_ray r, rt_real t_min, rt_real t_max, rt_hit *hit)
{
    crossing x = crossing_of(tr->a, tr->b, tr->c, r.origin, shear_of(r.direction), t_min, t_max);
    if (!x.hit)
        return false;
    finish(tr, &r, x.t, 0, hit);
    return true;
}

bool rt_triangle_barycentrics(const rt_triangle *tr, rt_ray r, rt_real *t, rt_real b[3])
{
    crossing x = crossing_of(tr->a, tr->b, tr->c, r.origin, shear_of(r.direction), 0, RT_REAL_MAX);
    if (!x.hit)
        return false;
    *t = x.t;
    b[0] = x.e0 / x.det;
    b[1] = x.e1 / x.det;
    b[2] = x.e2 / x.det;
    return true;
}

RTI_INLINE rt_vec3 vertex(const packed *p, size_t i)
{
    return rt_vec3_make(p->v[3 * i], p->v[3 * i + 1], p->v[3 * i + 2]);
}

static int leaf(const void *data, rti_query *q, uint32_t first, uint32_t count)
{
    const packed *tris = data;
    shear s = shear_of(q->d);
    uint32_t i;
    int hits = 0;
    for (i = first; i < first + count; i++) {
        crossing x = crossing_of(vertex(&tris[i], 0), vertex(&tris[i], 1), vertex(&tris[i], 2), q->o, s, q->t_min,
                                 q->t_max);
        if (x.hit) {
            q->t_max = x.t;
            q->index = i;
            hits++;
            if (q->any)
                break;
        }
    }
    return hits;
}

/* Triangle k against every lane of a batch (the arrays of rti_batch, passed
 * as restrict parameters so the compiler knows they do not overlap): each
 * lane's shear, then the same test as the ray-by-ray leaf, to the bit. */
RTI_LANES static void triangle_lanes(const packed *p, uint32_t k, size_t lanes, uint32_t stop,
                                     const rt_real *restrict ox, const rt_real *restrict oy,
                                     const rt_real *restrict oz, const rt_real *restrict dx,
                                     const rt_real *restrict dy, const rt_real *restrict dz,
                                     const rt_real *restrict t_min, rt_real *restrict t_max,
                                     uint32_t *restrict index, uint32_t *restrict hits, uint32_t *restrict active)
{
    rt_vec3 a = vertex(p, 0), b = vertex(p, 1), c = vertex(p, 2);
    size_t i;
    RTI_SIMD
    for (i = 0; i < lanes; i++) {
        crossing x = crossing_of(a, b, c, rt_vec3_make(ox[i], oy[i], oz[i]),
                                 shear_of(rt_vec3_make(dx[i], dy[i], dz[i])), t_min[i], t_max[i]);
        rti_lane_hit(x.hit, x.t, k, stop, &t_max[i], &index[i], &hits[i], &active[i]);
    }
}

static void leaf_batch(const void *data, rti_batch *b, uint32_t first, uint32_t count)
{
    const packed *tris = data;
    uint32_t k;
    for (k = first; k < first + count; k++)
        triangle_lanes(&tris[k], k, RTI_BATCH_LANES * b->groups, b->any, b->ox, b->oy, b->oz, b->dx, b->dy, b->dz,
                       b->t_min, b->t_max, b->index, b->hits, b->active);
}

static void pack(void *to, const void *shape)
{
    const rt_triangle *tr = shape;
    packed *p = to;
    p->v[0] = tr->a.x, p->v[1] = tr->a.y, p->v[2] = tr->a.z;
    p->v[3] = tr->b.x, p->v[4] = tr->b.y, p->v[5] = tr->b.z;
    p->v[6] = tr->c.x, p->v[7] = tr->c.y, p->v[8] = tr->c.z;
}

static rti_box box(const void *shape)
{
    const rt_triangle *tr = shape;
    return rti_box_around(rt_vec3_min(rt_vec3_min(tr->a, tr->b), tr->c), rt_vec3_max(rt_vec3_max(tr->a, tr->b), tr->c));
}

static bool in_range(const rt_triangle *tr, rti_refusal *why)
{
    return rti_check_each_range(tr->a, -RT_TRIANGLE_MAX, RT_TRIANGLE_MAX, "a", "", why) &&
           rti_check_each_range(tr->b, -RT_TRIANGLE_MAX, RT_TRIANGLE_MAX, "b", "", why) &&
           rti_check_each_range(tr->c, -RT_TRIANGLE_MAX, RT_TRIANGLE_MAX, "c", "", why);
}

/* An area (in rt_real): else no normal, and no ray could hit it. */
static bool has_area(const rt_triangle *tr)
{
    return rt_vec3_max_abs(rt_vec3_cross(rt_vec3_sub(tr->b, tr->a), rt_vec3_sub(tr->c, tr->a))) > 0;
}

static bool valid(const rt_triangle *tr, rti_refusal *why)
{
    return in_range(tr, why) && (has_area(tr) || rti_refuse(why, "c", 0, true, RTI_RULE_COLLINEAR, 0, 0, "a and b"));
}

static bool prepare(void *shape, rti_refusal *why)
{
    return valid(shape, why);
}

rt_status rt_triangle_check(const rt_triangle *tr)
{
    return valid(tr, NULL) ? RT_OK : RT_ERR_INVALID_ARGUMENT;
}

enum { A, B, C, MATERIAL };
static const rti_key keys[] = {{"a", RTI_VALUE_VEC3, true, NULL},
                               {"b", RTI_VALUE_VEC3, true, NULL},
                               {"c", RTI_VALUE_VEC3, true, NULL},
                               {"material", RTI_VALUE_NAME, true, NULL}};

static void from_values(void *shape, const rti_value *v)
{
    *(rt_triangle *)shape = rt_triangle_make(v[A].v, v[B].v, v[C].v, v[MATERIAL].id);
}

const rti_shape_class rti_shape_triangle = {
    "triangle", sizeof(rt_triangle), sizeof(packed), offsetof(rt_triangle, material), true,
    prepare, box, pack, leaf, leaf_batch, false, finish, NULL, keys, sizeof keys / sizeof keys[0], from_values,
};

/* rt_scene_add_triangle, rt_scene_triangles */
RTI_SHAPE_SCENE_CALLS(TRIANGLE, triangle)

/* Face f of mesh m over the placed vertices p, wound back if mirrored. */
static rt_triangle mesh_face(const rt_mesh *m, const rt_vec3 *p, size_t f, bool mirror, uint32_t material,
                             const uint32_t *group_material)
{
    const uint32_t *v = m->faces + 3 * f;
    uint32_t g = m->face_group ? m->face_group[f] : UINT32_MAX, mat = material;
    if (group_material && g < m->n_groups && group_material[g] != UINT32_MAX)
        mat = group_material[g];
    return rt_triangle_make(p[v[0]], p[mirror ? v[2] : v[1]], p[mirror ? v[1] : v[2]], mat);
}

rt_status rti_scene_add_mesh(rt_scene *s, const rt_mesh *m, const rt_transform *xf, uint32_t material,
                             const uint32_t *group_material, size_t *dropped, size_t *face, rti_refusal *why)
{
    rti_shape_array *arr = &s->shapes[RT_SHAPE_TRIANGLE];
    size_t before = arr->count, i, n_dropped = 0;
    rt_transform id = rt_transform_identity();
    rt_status st = RT_OK;
    rt_vec3 *p;
    bool mirror;
    if (!xf)
        xf = &id;
    if (rt_transform_check(xf) != RT_OK)
        return RT_ERR_INVALID_ARGUMENT;
    for (i = 0; i < 3 * m->n_faces; i++)
        if (m->faces[i] >= m->n_vertices)
            return RT_ERR_INVALID_ARGUMENT;
    if (dropped)
        *dropped = 0;
    if (m->n_faces == 0) /* and with faces, the check above saw vertices */
        return RT_OK;
    mirror = (xf->scale.x < 0) ^ (xf->scale.y < 0) ^ (xf->scale.z < 0);
    p = rti_mem_alloc(&s->alloc, m->n_vertices * sizeof *p);
    if (!p)
        return RT_ERR_NO_MEMORY;
    for (i = 0; i < m->n_vertices; i++)
        p[i] = rt_transform_point(xf, m->vertices[i]);
    for (i = 0; i < m->n_faces && st == RT_OK; i++) {
        rt_triangle t = mesh_face(m, p, i, mirror, material, group_material);
        if (face)
            *face = i;
        if (!in_range(&t, why))
            st = RT_ERR_INVALID_ARGUMENT;
        else if (!has_area(&t))
            n_dropped++;
        else
            st = rti_scene_add_shape(s, RT_SHAPE_TRIANGLE, &t, why);
    }
    rti_mem_free(&s->alloc, p, m->n_vertices * sizeof *p);
    if (st != RT_OK) {
        arr->count = before;
        return st;
    }
    if (dropped)
        *dropped = n_dropped;
    return RT_OK;
}

rt_status rt_scene_add_mesh(rt_scene *s, const rt_mesh *m, const rt_transform *xf, uint32_t material,
                            const uint32_t *group_material, size_t *dropped)
{
    return rti_scene_add_mesh(s, m, xf, material, group_material, dropped, NULL, NULL);
}
