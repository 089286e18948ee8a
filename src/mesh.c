/* Meshes: storage, polygons split into faces, material groups, transforms
 * and reading a model file by its extension. */
#include <math.h>
#include <string.h>
#include "alloc_internal.h"
#include "check_internal.h"
#include "mesh_internal.h"
#include "text_internal.h"

/* Indices and counts stay below this (UINT32_MAX marks "no group"). */
#define MESH_MAX ((size_t)UINT32_MAX - 1)

/* Polygons up to this many vertices split with no allocation. */
#define POLYGON_STACK 64

void rti_mesh_init(rt_mesh *m, const rt_allocator *alloc)
{
    memset(m, 0, sizeof *m);
    m->alloc = rti_allocator_resolve(alloc);
}

void rt_mesh_free(rt_mesh *m)
{
    rt_allocator a;
    if (!m)
        return;
    a = m->alloc.fn ? m->alloc : rti_allocator_resolve(NULL);
    rti_mem_free(&a, m->vertices, m->cap_vertices * sizeof *m->vertices);
    rti_mem_free(&a, m->normals, m->cap_normals * sizeof *m->normals);
    rti_mem_free(&a, m->faces, m->cap_faces * 3 * sizeof *m->faces);
    rti_mem_free(&a, m->face_normals, m->cap_face_normals * 3 * sizeof *m->face_normals);
    rti_mem_free(&a, m->face_group, m->cap_face_group * sizeof *m->face_group);
    rti_mem_free(&a, m->group_names, m->cap_names);
    rti_mem_free(&a, m->scratch, m->cap_scratch * sizeof *m->scratch);
    memset(m, 0, sizeof *m);
    m->alloc = a;
}

const char *rt_mesh_group_name(const rt_mesh *m, size_t g)
{
    const char *s = m->group_names;
    while (g-- > 0)
        s += strlen(s) + 1;
    return s;
}

/* v appended to the array *p of *n points (*cap of room). */
static rt_status point_add(rt_mesh *m, rt_vec3 **p, size_t *n, size_t *cap, rt_vec3 v)
{
    rt_status st;
    if (*n >= MESH_MAX)
        return RT_ERR_TOO_LARGE;
    st = rti_array_reserve_one(&m->alloc, (void **)p, *n, cap, sizeof v);
    if (st == RT_OK)
        (*p)[(*n)++] = v;
    return st;
}

rt_status rti_mesh_add_vertex(rt_mesh *m, rt_vec3 v)
{
    return point_add(m, &m->vertices, &m->n_vertices, &m->cap_vertices, v);
}

rt_status rti_mesh_add_normal(rt_mesh *m, rt_vec3 n)
{
    return point_add(m, &m->normals, &m->n_normals, &m->cap_normals, n);
}

/* Room for need items of elem bytes at *p (of *cap items), doubling. */
static rt_status grow(const rt_allocator *a, void **p, size_t *cap, size_t need, size_t elem)
{
    size_t n = *cap ? 2 * *cap : 64;
    void *q;
    if (need <= *cap)
        return RT_OK;
    if (n > (size_t)-1 / elem)
        return RT_ERR_NO_MEMORY;
    q = a->fn(a->ud, *p, *cap * elem, n * elem);
    if (!q)
        return RT_ERR_NO_MEMORY;
    *p = q;
    *cap = n;
    return RT_OK;
}

/* Room for one more face in faces (3 indices), face_normals and face_group. */
static rt_status face_reserve(rt_mesh *m)
{
    rt_status st;
    if (m->n_faces >= MESH_MAX)
        return RT_ERR_TOO_LARGE;
    st = grow(&m->alloc, (void **)&m->faces, &m->cap_faces, m->n_faces + 1, 3 * sizeof *m->faces);
    if (st == RT_OK)
        st = grow(&m->alloc, (void **)&m->face_normals, &m->cap_face_normals, m->n_faces + 1,
                  3 * sizeof *m->face_normals);
    if (st == RT_OK)
        st = grow(&m->alloc, (void **)&m->face_group, &m->cap_face_group, m->n_faces + 1, sizeof *m->face_group);
    return st;
}

/* The face of the polygon's corners i, j, k (of v and nrm, as
 * rti_mesh_add_polygon takes them). */
static rt_status face_add(rt_mesh *m, const uint32_t *v, const uint32_t *nrm, size_t i, size_t j, size_t k,
                          uint32_t group)
{
    rt_status st = face_reserve(m);
    uint32_t *f, *fn;
    if (st != RT_OK)
        return st;
    f = m->faces + 3 * m->n_faces;
    fn = m->face_normals + 3 * m->n_faces;
    f[0] = v[i], f[1] = v[j], f[2] = v[k];
    fn[0] = nrm ? nrm[i] : UINT32_MAX;
    fn[1] = nrm ? nrm[j] : UINT32_MAX;
    fn[2] = nrm ? nrm[k] : UINT32_MAX;
    m->face_group[m->n_faces++] = group;
    return RT_OK;
}

/* ---- polygons ---- */

/* A polygon's vertices in the plane that fits it best (the one across the
 * largest component of its Newell normal), oriented so that a
 * counter-clockwise polygon runs counter-clockwise there too. */
typedef struct flat {
    double u, v;
} flat;

static void polygon_flatten(const rt_mesh *m, const uint32_t *idx, size_t n, flat *out)
{
    double nx = 0, ny = 0, nz = 0;
    size_t i;
    int drop;
    bool flip;
    for (i = 0; i < n; i++) {
        rt_vec3 p = m->vertices[idx[i]], q = m->vertices[idx[(i + 1) % n]];
        nx += ((double)p.y - q.y) * ((double)p.z + q.z);
        ny += ((double)p.z - q.z) * ((double)p.x + q.x);
        nz += ((double)p.x - q.x) * ((double)p.y + q.y);
    }
    drop = fabs(nx) >= fabs(ny) && fabs(nx) >= fabs(nz) ? 0 : fabs(ny) >= fabs(nz) ? 1 : 2;
    flip = (drop == 0 ? nx : drop == 1 ? ny : nz) < 0;
    for (i = 0; i < n; i++) {
        rt_vec3 p = m->vertices[idx[i]];
        /* (y, z), (z, x), (x, y): right-handed about the dropped axis */
        double u = drop == 0 ? p.y : drop == 1 ? p.z : p.x;
        double v = drop == 0 ? p.z : drop == 1 ? p.x : p.y;
        out[i].u = flip ? v : u;
        out[i].v = flip ? u : v;
    }
}

/* Twice the signed area of a, b, c: > 0 counter-clockwise. */
static double turn(flat a, flat b, flat c)
{
    return (b.u - a.u) * (c.v - a.v) - (b.v - a.v) * (c.u - a.u);
}

/* p inside triangle a, b, c (counter-clockwise) or on its edges. */
static bool covers(flat a, flat b, flat c, flat p)
{
    return turn(a, b, p) >= 0 && turn(b, c, p) >= 0 && turn(c, a, p) >= 0;
}

static bool convex(const flat *f, size_t n)
{
    size_t i;
    for (i = 0; i < n; i++)
        if (turn(f[i], f[(i + 1) % n], f[(i + 2) % n]) < 0)
            return false;
    return true;
}

/* Cuts ears off the polygon (left[0..n) indexes idx and f): a corner that
 * turns left and whose triangle holds no other corner. A polygon with no
 * such corner left (it folds onto itself or is degenerate) is finished as
 * a fan; rt_scene_add_mesh drops the faces with no area. */
static rt_status ear_clip(rt_mesh *m, const uint32_t *idx, const uint32_t *nrm, const flat *f, size_t *left, size_t n,
                          uint32_t group)
{
    rt_status st;
    while (n > 3) {
        size_t i, j, cut = n;
        for (i = 0; i < n && cut == n; i++) {
            size_t a = left[(i + n - 1) % n], b = left[i], c = left[(i + 1) % n];
            bool ear = turn(f[a], f[b], f[c]) > 0;
            for (j = 0; j < n && ear; j++) {
                size_t k = left[j];
                ear = k == a || k == b || k == c || !covers(f[a], f[b], f[c], f[k]);
            }
            if (ear)
                cut = i;
        }
        if (cut == n)
            break;
        st = face_add(m, idx, nrm, left[(cut + n - 1) % n], left[cut], left[(cut + 1) % n], group);
        if (st != RT_OK)
            return st;
        memmove(left + cut, left + cut + 1, (n - cut - 1) * sizeof *left);
        n--;
    }
    for (st = RT_OK; n >= 3 && st == RT_OK; n--)
        st = face_add(m, idx, nrm, left[0], left[n - 2], left[n - 1], group);
    return st;
}

rt_status rti_mesh_add_polygon(rt_mesh *m, const uint32_t *idx, const uint32_t *nrm, size_t n, uint32_t group)
{
    flat f_stack[POLYGON_STACK], *f = f_stack;
    size_t left_stack[POLYGON_STACK], *left = left_stack, i, before = m->n_faces;
    rt_status st = RT_OK;
    if (n == 3)
        return face_add(m, idx, nrm, 0, 1, 2, group);
    if (n > POLYGON_STACK) {
        if (n > (size_t)-1 / (sizeof *f + sizeof *left))
            return RT_ERR_NO_MEMORY;
        f = rti_mem_alloc(&m->alloc, n * sizeof *f);
        left = rti_mem_alloc(&m->alloc, n * sizeof *left);
        if (!f || !left)
            st = RT_ERR_NO_MEMORY;
    }
    if (st == RT_OK) {
        polygon_flatten(m, idx, n, f);
        if (convex(f, n)) {
            for (i = 1; i + 1 < n && st == RT_OK; i++)
                st = face_add(m, idx, nrm, 0, i, i + 1, group);
        } else {
            for (i = 0; i < n; i++)
                left[i] = i;
            st = ear_clip(m, idx, nrm, f, left, n, group);
        }
    }
    if (n > POLYGON_STACK) {
        rti_mem_free(&m->alloc, f, f ? n * sizeof *f : 0);
        rti_mem_free(&m->alloc, left, left ? n * sizeof *left : 0);
    }
    if (st != RT_OK)
        m->n_faces = before;
    return st;
}

/* ---- groups ---- */

rt_status rti_mesh_group(rt_mesh *m, const char *name, size_t len, uint32_t *group)
{
    const char *s = m->group_names;
    size_t g, need;
    for (g = 0; g < m->n_groups; g++, s += strlen(s) + 1)
        if (strlen(s) == len && memcmp(s, name, len) == 0) {
            *group = (uint32_t)g;
            return RT_OK;
        }
    if (m->n_groups >= MESH_MAX || len > (size_t)-1 / 2 - m->size_names)
        return RT_ERR_TOO_LARGE;
    need = m->size_names + len + 1;
    if (need > m->cap_names) {
        size_t cap = need > 2 * m->cap_names ? need : 2 * m->cap_names;
        char *p = m->alloc.fn(m->alloc.ud, m->group_names, m->cap_names, cap);
        if (!p)
            return RT_ERR_NO_MEMORY;
        m->group_names = p;
        m->cap_names = cap;
    }
    memcpy(m->group_names + m->size_names, name, len);
    m->group_names[m->size_names + len] = '\0';
    m->size_names = need;
    *group = (uint32_t)m->n_groups++;
    return RT_OK;
}

uint32_t *rti_mesh_corners(rt_mesh *m, size_t n)
{
    return grow(&m->alloc, (void **)&m->scratch, &m->cap_scratch, n, sizeof *m->scratch) == RT_OK ? m->scratch : NULL;
}

rt_status rti_mesh_read(const char *data, size_t size, const char *name, const rt_allocator *alloc, rt_mesh *out,
                        rt_error *err, rti_mesh_body body)
{
    rt_error scratch;
    rt_status st;
    size_t i;
    if (!err)
        err = &scratch;
    rti_error_init(err, name);
    if (!out)
        return RT_ERR_INVALID_ARGUMENT;
    rti_mesh_init(out, alloc);
    if (!data && size)
        return RT_ERR_INVALID_ARGUMENT;
    st = body(data ? data : "", size, out, err);
    rti_mem_free(&out->alloc, out->scratch, out->cap_scratch * sizeof *out->scratch);
    out->scratch = NULL;
    out->cap_scratch = 0;
    if (st != RT_OK) {
        rt_mesh_free(out);
        return st;
    }
    /* no face has normals: no face_normals; no face has a group: no face_group */
    for (i = 0; i < 3 * out->n_faces && out->face_normals[i] == UINT32_MAX; i++)
        ;
    if (i == 3 * out->n_faces) {
        rti_mem_free(&out->alloc, out->face_normals, out->cap_face_normals * 3 * sizeof *out->face_normals);
        out->face_normals = NULL;
        out->cap_face_normals = 0;
    }
    if (out->n_groups == 0) {
        rti_mem_free(&out->alloc, out->face_group, out->cap_face_group * sizeof *out->face_group);
        out->face_group = NULL;
        out->cap_face_group = 0;
    }
    return RT_OK;
}

/* ---- transforms ---- */

rt_transform rt_transform_identity(void)
{
    rt_transform t;
    t.scale = rt_vec3_splat(1);
    t.axis = rt_vec3_make(0, 0, 1);
    t.angle_deg = 0;
    t.translate = rt_vec3_splat(0);
    return t;
}

rt_status rt_transform_check(const rt_transform *t)
{
    bool ok = rt_vec3_is_finite(t->scale) && t->scale.x != 0 && t->scale.y != 0 && t->scale.z != 0 &&
              rt_vec3_is_finite(t->axis) && rt_vec3_max_abs(t->axis) > 0 && rt_real_is_finite(t->angle_deg) &&
              rt_vec3_is_finite(t->translate);
    return ok ? RT_OK : RT_ERR_INVALID_ARGUMENT;
}

/* cos and sin of the angle, exact at the multiples of 90 degrees. */
static void angle_cos_sin(rt_real deg, rt_real *c, rt_real *s)
{
    double d = fmod((double)deg, 360.0), r;
    if (d < 0)
        d += 360;
    if (d == 0 || d == 90 || d == 180 || d == 270) {
        *c = d == 0 ? 1 : d == 180 ? -1 : 0;
        *s = d == 90 ? 1 : d == 270 ? -1 : 0;
        return;
    }
    r = d * (3.14159265358979323846 / 180);
    *c = (rt_real)cos(r);
    *s = (rt_real)sin(r);
}

/* v turned by the transform's rotation. */
static rt_vec3 rotate(const rt_transform *t, rt_vec3 v)
{
    rt_vec3 k = rti_direction(t->axis);
    rt_real c, s;
    angle_cos_sin(t->angle_deg, &c, &s);
    /* Rodrigues: v cos + (k x v) sin + k (k.v)(1 - cos) */
    return rt_vec3_add(rt_vec3_add(rt_vec3_scale(v, c), rt_vec3_scale(rt_vec3_cross(k, v), s)),
                       rt_vec3_scale(k, rt_vec3_dot(k, v) * (1 - c)));
}

rt_vec3 rt_transform_point(const rt_transform *t, rt_vec3 p)
{
    return rt_vec3_add(rotate(t, rt_vec3_mul(t->scale, p)), t->translate);
}

rt_vec3 rt_transform_normal(const rt_transform *t, rt_vec3 n)
{
    return rotate(t, rt_vec3_make(n.x / t->scale.x, n.y / t->scale.y, n.z / t->scale.z));
}

/* ---- files ---- */

/* True if path ends in ext (lowercase, with its dot), in any case. */
static bool has_extension(const char *path, const char *ext)
{
    size_t n = strlen(path), e = strlen(ext);
    return n > e && rti_equal_nocase(path + n - e, e, ext);
}

rt_status rt_mesh_load(const char *path, const rt_load_options *opts, rt_mesh *out, rt_error *err)
{
    rt_error scratch;
    rti_file_limits lim;
    rt_allocator a;
    char *data = NULL;
    size_t len = 0, cap = 0;
    rt_status st;
    if (!err)
        err = &scratch;
    rti_error_init(err, path);
    if (!out)
        return RT_ERR_INVALID_ARGUMENT;
    rti_mesh_init(out, opts ? opts->alloc : NULL);
    if (!path)
        return RT_ERR_INVALID_ARGUMENT;
    if (!has_extension(path, ".obj") && !has_extension(path, ".ply"))
        return rti_error_at(err, 0, 0, RT_ERR_IO, "unknown model format: expected a .obj or .ply file");
    a = out->alloc;
    lim.max = opts && opts->max_bytes ? opts->max_bytes : RT_SCENE_MAX_BYTES;
    lim.cancel = opts ? opts->cancel : NULL;
    lim.cancel_ud = opts ? opts->cancel_ud : NULL;
    st = rti_file_read(path, &lim, &a, "a model file", &data, &len, &cap, err);
    if (st == RT_OK)
        st = (has_extension(path, ".obj") ? rt_mesh_parse_obj : rt_mesh_parse_ply)(data, len, path, &a, out, err);
    rti_mem_free(&a, data, cap);
    return st;
}
