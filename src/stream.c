/* The stream tracer (stream_internal.h). A level's hits are sorted by
 * material kind, and each kind's steps are loops over its range of lanes
 * with no branch, which the compiler vectorises. What cannot be a vector
 * (pow, a point light's sample, the queues, the scatter to the parents)
 * runs lane by lane in between. */
#include "alloc_internal.h"
#include "scene_internal.h"
#include "shade_internal.h"
#include "ray_internal.h"
#include "stream_internal.h"

#define MISS ((uint32_t)RT_MATERIAL_KIND_COUNT)

RTI_INLINE rt_vec3 get3(const rt_real *x, const rt_real *y, const rt_real *z, size_t i)
{
    return rt_vec3_make(x[i], y[i], z[i]);
}

RTI_INLINE void put3(rt_real *x, rt_real *y, rt_real *z, size_t i, rt_vec3 v)
{
    x[i] = v.x;
    y[i] = v.y;
    z[i] = v.z;
}

/* ---- the arrays, in one block ---- */

/* bytes for n values of the given size at *off in base (NULL: only counted),
 * each array on its own 64-byte line */
static void *take(char *base, size_t *off, size_t n, size_t size)
{
    void *p = base ? base + *off : NULL;
    *off += (n * size + 63) & ~(size_t)63;
    return p;
}

#define TAKE_REALS(p, n) ((p) = (rt_real *)take(base, &off, (n), sizeof(rt_real)))
#define TAKE_U32(p, n) ((p) = (uint32_t *)take(base, &off, (n), sizeof(uint32_t)))

static void batch_layout(rti_batch *b, char *base, size_t *offp, size_t n)
{
    size_t off = *offp;
    TAKE_REALS(b->ox, n), TAKE_REALS(b->oy, n), TAKE_REALS(b->oz, n);
    TAKE_REALS(b->dx, n), TAKE_REALS(b->dy, n), TAKE_REALS(b->dz, n);
    TAKE_REALS(b->a, n), TAKE_REALS(b->inv_a, n), TAKE_REALS(b->t_min, n), TAKE_REALS(b->t_max, n);
    TAKE_U32(b->index, n), TAKE_U32(b->hits, n), TAKE_U32(b->active, n), TAKE_U32(b->found, n);
    TAKE_U32(b->kind, n);
    b->part = (int *)take(base, &off, n, sizeof(int));
    *offp = off;
}

/* Points every array of st into base (NULL: only sizes them); the bytes. */
static size_t layout(rti_stream *st, char *base)
{
    rti_stream_lanes *t = &st->lanes;
    size_t off = 0, n = st->cap, groups = st->cap + RTI_BATCH_LANES;
    int l, s;
    for (l = 0; l < st->levels; l++) {
        rti_stream_level *v = &st->level[l];
        TAKE_REALS(v->weight, n), TAKE_U32(v->parent, n), TAKE_U32(v->slot, n);
        TAKE_U32(v->lane, n);
        TAKE_U32(v->refracts, n), TAKE_REALS(v->fx, n), TAKE_REALS(v->fy, n), TAKE_REALS(v->fz, n);
        for (s = 0; s < RTI_MAX_BRANCHES; s++)
            TAKE_REALS(v->bx[s], n), TAKE_REALS(v->by[s], n), TAKE_REALS(v->bz[s], n);
    }
    TAKE_REALS(t->px, n), TAKE_REALS(t->py, n), TAKE_REALS(t->pz, n);
    TAKE_REALS(t->gx, n), TAKE_REALS(t->gy, n), TAKE_REALS(t->gz, n);
    TAKE_REALS(t->ex, n), TAKE_REALS(t->ey, n), TAKE_REALS(t->ez, n);
    TAKE_REALS(t->nx, n), TAKE_REALS(t->ny, n), TAKE_REALS(t->nz, n);
    TAKE_REALS(t->ux, n), TAKE_REALS(t->uy, n), TAKE_REALS(t->uz, n), TAKE_REALS(t->ws, n);
    TAKE_U32(t->outside, n), TAKE_U32(t->mat, n), TAKE_U32(t->shape, n), TAKE_U32(t->lit, n);
    TAKE_U32(t->scratch, 3 * n);
    for (s = 0; s < RTI_MAX_BRANCHES; s++) {
        TAKE_REALS(t->dx[s], n), TAKE_REALS(t->dy[s], n), TAKE_REALS(t->dz[s], n), TAKE_REALS(t->w[s], n);
        TAKE_REALS(t->ox[s], n), TAKE_REALS(t->oy[s], n), TAKE_REALS(t->oz[s], n);
        TAKE_U32(t->want[s], n), TAKE_U32(t->traced[s], n);
    }
    TAKE_REALS(t->lx, n), TAKE_REALS(t->ly, n), TAKE_REALS(t->lz, n), TAKE_REALS(t->dist, n);
    TAKE_REALS(t->rx, n), TAKE_REALS(t->ry, n), TAKE_REALS(t->rz, n);
    TAKE_REALS(t->ndl, n), TAKE_REALS(t->nh, n), TAKE_REALS(t->pw, n);
    TAKE_REALS(t->tx, n), TAKE_REALS(t->ty, n), TAKE_REALS(t->tz, n);
    TAKE_REALS(t->sx, n), TAKE_REALS(t->sy, n), TAKE_REALS(t->sz, n);
    TAKE_U32(t->sampled, n), TAKE_U32(t->pass, n), TAKE_U32(t->powed, n);
    TAKE_REALS(t->vx, n), TAKE_REALS(t->vy, n), TAKE_REALS(t->vz, n);
    TAKE_REALS(st->materials, st->n_materials * RTI_MATERIAL_REALS);
    batch_layout(&st->rays[0], base, &off, groups);
    batch_layout(&st->rays[1], base, &off, groups);
    batch_layout(&st->shadow, base, &off, st->cap_shadows + RTI_BATCH_LANES);
    TAKE_U32(st->shadow_level, st->cap_shadows), TAKE_U32(st->shadow_lane, st->cap_shadows);
    TAKE_REALS(st->qx, st->cap_shadows), TAKE_REALS(st->qy, st->cap_shadows), TAKE_REALS(st->qz, st->cap_shadows);
    return off;
}

/* Material m's row of the table. */
static void material_put(rt_real *row, const rt_material *m)
{
    rt_vec3 three[3];
    size_t j, n = 0;
    for (j = 0; j < RTI_MATERIAL_REALS; j++)
        row[j] = 0;
    switch (m->kind) {
    case RT_MATERIAL_ROUGH:
        three[0] = m->as.rough.ka, three[1] = m->as.rough.kd, three[2] = m->as.rough.ks;
        row[9] = m->as.rough.shininess;
        row[RTI_ROUGH_SPECULAR] = !rti_vec3_is_zero(m->as.rough.ks);
        row[RTI_ROUGH_LIT] = !rti_vec3_is_zero(m->as.rough.ks) || !rti_vec3_is_zero(m->as.rough.kd);
        n = 3;
        break;
    case RT_MATERIAL_REFLECTIVE:
        three[0] = m->as.reflective.n, three[1] = m->as.reflective.kappa, three[2] = m->as.reflective.f0;
        n = 3;
        break;
    case RT_MATERIAL_REFRACTIVE:
        row[0] = m->as.refractive.n;
        row[1] = m->as.refractive.f0;
        break;
    case RT_MATERIAL_KIND_COUNT:
        break;
    }
    for (j = 0; j < n; j++)
        row[3 * j] = three[j].x, row[3 * j + 1] = three[j].y, row[3 * j + 2] = three[j].z;
}

/* Value j of material k's row, and three of them from j on. */
RTI_INLINE rt_real mat1(const rt_real *t, uint32_t k, int j)
{
    return t[(size_t)k * RTI_MATERIAL_REALS + (size_t)j];
}

RTI_INLINE rt_vec3 mat3(const rt_real *t, uint32_t k, int j)
{
    return rt_vec3_make(mat1(t, k, j), mat1(t, k, j + 1), mat1(t, k, j + 2));
}

rt_status rti_stream_init(rti_stream *st, const rt_scene *scene, size_t batch, int max_depth)
{
    const rt_allocator *a = &scene->alloc;
    size_t k;
    memset(st, 0, sizeof *st);
    st->alloc = a;
    st->n_materials = scene->n_materials;
    st->batch = batch;
    st->levels = max_depth + 1 < RTI_STREAM_LEVELS ? max_depth + 1 : RTI_STREAM_LEVELS;
    st->cap = 2 * batch;
    st->cap_shadows = 2 * batch;
    st->bytes = layout(st, NULL);
    if (!(st->block = rti_mem_alloc(a, st->bytes)))
        return RT_ERR_NO_MEMORY;
    layout(st, st->block);
    for (k = 0; k < scene->n_materials; k++)
        material_put(st->materials + k * RTI_MATERIAL_REALS, &scene->materials[k]);
    return RT_OK;
}

void rti_stream_free(rti_stream *st)
{
    rti_mem_free(st->alloc, st->block, st->bytes);
    memset(st, 0, sizeof *st);
}

/* ---- tracing a batch ---- */

/* The query's values of rays 0 .. n - 1 of b, whose origins, directions and
 * (with_t_max) t_max are set: t from 0 to t_max or infinity. */
RTI_LANES static void batch_prepare(rti_batch *b, size_t n, bool with_t_max)
{
    const rt_real *restrict dx = b->dx, *restrict dy = b->dy, *restrict dz = b->dz;
    rt_real *restrict a = b->a, *restrict inv_a = b->inv_a, *restrict t_min = b->t_min, *restrict t_max = b->t_max;
    size_t i;
    RTI_SIMD
    for (i = 0; i < n; i++) {
        rt_vec3 d = rt_vec3_make(dx[i], dy[i], dz[i]);
        a[i] = rt_vec3_dot(d, d);
        inv_a[i] = 1 / a[i];
        t_min[i] = 0;
    }
    if (!with_t_max) {
        RTI_SIMD
        for (i = 0; i < n; i++)
            t_max[i] = RT_INFINITY;
    }
    b->n = n;
}

/* Traces the queued shadow rays and adds the terms of those unblocked to
 * their lanes, in queue order (so each lane's lights in their order). The
 * queue holds the shadow rays of every level until it is full or the last
 * level is done, so that a batch is not one level's few. */
static void shadows_flush(rti_stream *st, const rti_tracer *tr)
{
    rti_batch *b = &st->shadow;
    size_t k;
    batch_prepare(b, st->n_shadows, true);
    b->any = true;
    b->coherent = true;
    rti_accel_query_batch(&tr->scene->accel, b, tr->stats);
    for (k = 0; k < st->n_shadows; k++)
        if (!b->found[k]) {
            const rti_stream_level *v = &st->level[st->shadow_level[k]];
            uint32_t i = st->shadow_lane[k];
            v->fx[i] += st->qx[k];
            v->fy[i] += st->qy[k];
            v->fz[i] += st->qz[k];
        }
    st->n_shadows = 0;
}

/* ---- shading a level, step by step ----
 *
 * A level's hits are sorted by material kind as they are finished, rough
 * lanes first, then reflective, refractive, and the misses last, so each
 * kind's steps run over one range of lanes: seg[k] .. seg[k + 1] - 1. The
 * level's lanes keep that order (level->lane[j] is the ray it came from);
 * its rays' children point back to it. */

/* Finishes level l's hits, sorted by material kind (scene.c). */
static void level_hits(rti_stream *st, const rti_tracer *tr, int l)
{
    const rti_stream_lanes *t = &st->lanes;
    rti_surface_lanes out;
    out.shape = t->shape, out.material = t->mat;
    out.px = t->px, out.py = t->py, out.pz = t->pz;
    out.nx = t->gx, out.ny = t->gy, out.nz = t->gz;
    out.sx = t->nx, out.sy = t->ny, out.sz = t->nz;
    out.ex = t->ex, out.ey = t->ey, out.ez = t->ez;
    out.outside = t->outside;
    out.dx = t->ux, out.dy = t->uy, out.dz = t->uz;
    rti_scene_hits_sorted(tr->scene, &st->rays[l % 2], t->scratch, st->level[l].lane, &out, st->seg[l]);
}

/* What every hit starts from: its ray's weight, the shading normal turned
 * against the ray, nothing asked for (a branch of direction 0 and weight
 * 0), La for every branch. True if a lane's shading normal is not its
 * geometric one. */
RTI_LANES static bool level_begin(rti_stream *st, const rti_tracer *tr, int l, size_t from, size_t to)
{
    const rti_stream_lanes *t = &st->lanes;
    const rti_stream_level *v = &st->level[l];
    const rt_real *restrict gx = t->gx, *restrict gy = t->gy, *restrict gz = t->gz;
    const uint32_t *restrict outside = t->outside;
    rt_real *restrict nx = t->nx, *restrict ny = t->ny, *restrict nz = t->nz;
    rt_real *restrict fx = v->fx, *restrict fy = v->fy, *restrict fz = v->fz;
    rt_real *restrict b0x = v->bx[0], *restrict b0y = v->by[0], *restrict b0z = v->bz[0];
    rt_real *restrict b1x = v->bx[1], *restrict b1y = v->by[1], *restrict b1z = v->bz[1];
    uint32_t *restrict refracts = v->refracts, *restrict want0 = t->want[0], *restrict want1 = t->want[1];
    rt_real *restrict d0x = t->dx[0], *restrict d0y = t->dy[0], *restrict d0z = t->dz[0], *restrict w0 = t->w[0];
    rt_real *restrict d1x = t->dx[1], *restrict d1y = t->dy[1], *restrict d1z = t->dz[1], *restrict w1 = t->w[1];
    const rt_real *restrict weight = v->weight;
    const uint32_t *restrict lane = v->lane;
    rt_real *restrict ws = t->ws;
    rt_vec3 la = tr->scene->ambient;
    uint32_t smooth = 0;
    size_t i;
    RTI_SIMD
    for (i = from; i < to; i++) {
        rt_vec3 g = rt_vec3_make(gx[i], gy[i], gz[i]), s = rt_vec3_make(nx[i], ny[i], nz[i]);
        smooth |= !rti_vec3_same(g, s);
        ws[i] = weight[lane[i]];
        put3(d0x, d0y, d0z, i, rt_vec3_splat(0));
        put3(d1x, d1y, d1z, i, rt_vec3_splat(0));
        w0[i] = w1[i] = 0;
        put3(nx, ny, nz, i, outside[i] ? s : rt_vec3_neg(s));
        fx[i] = fy[i] = fz[i] = 0;
        refracts[i] = want0[i] = want1[i] = 0;
        put3(b0x, b0y, b0z, i, la);
        put3(b1x, b1y, b1z, i, la);
    }
    return smooth != 0;
}

/* The shading normals of lanes from .. to - 1 corrected where they lean too
 * far from the geometric ones (rti_shading_normal). */
RTI_LANES static void level_bend(rti_stream *st, size_t from, size_t to)
{
    const rti_stream_lanes *t = &st->lanes;
    const rt_real *restrict gx = t->gx, *restrict gy = t->gy, *restrict gz = t->gz;
    const rt_real *restrict ux = t->ux, *restrict uy = t->uy, *restrict uz = t->uz;
    const uint32_t *restrict outside = t->outside;
    rt_real *restrict nx = t->nx, *restrict ny = t->ny, *restrict nz = t->nz;
    size_t i;
    RTI_SIMD
    for (i = from; i < to; i++) {
        rt_vec3 g = rt_vec3_make(gx[i], gy[i], gz[i]);
        put3(nx, ny, nz, i,
             rti_shading_normal(rt_vec3_make(ux[i], uy[i], uz[i]), outside[i] ? g : rt_vec3_neg(g),
                                rt_vec3_make(nx[i], ny[i], nz[i])));
    }
}

/* Rough lanes: f = ka La, and whether the lights can add anything. */
RTI_LANES static void rough_begin(rti_stream *st, const rti_tracer *tr, int l, size_t from, size_t to)
{
    const rt_real *restrict mats = st->materials;
    const rti_stream_level *v = &st->level[l];
    const uint32_t *restrict mat = st->lanes.mat;
    rt_real *restrict fx = v->fx, *restrict fy = v->fy, *restrict fz = v->fz;
    uint32_t *restrict lit = st->lanes.lit;
    rt_vec3 la = tr->scene->ambient;
    size_t i;
    RTI_SIMD
    for (i = from; i < to; i++) {
        put3(fx, fy, fz, i, rt_vec3_mul(mat3(mats, mat[i], 0), la));
        lit[i] = mat1(mats, mat[i], RTI_ROUGH_LIT) != 0;
    }
}

/* A light's direction, distance and radiance at each lit lane. */
static void light_sample(rti_stream *st, size_t from, size_t to, const rt_light *light)
{
    const rti_stream_lanes *t = &st->lanes;
    size_t i;
    for (i = from; i < to; i++) {
        rt_vec3 l = rt_vec3_splat(0), le = rt_vec3_splat(0);
        rt_real dist = 0;
        t->sampled[i] = t->lit[i] && rt_light_sample(light, get3(t->px, t->py, t->pz, i), &l, &dist, &le);
        put3(t->lx, t->ly, t->lz, i, l);
        put3(t->rx, t->ry, t->rz, i, le);
        t->dist[i] = dist;
    }
}

/* A light's test at each lit lane: it passes if it delivers something and
 * lies in front of the surface; then the half-vector's cosine, and whether
 * the specular power is needed. */
RTI_LANES static void light_test(rti_stream *st, size_t from, size_t to)
{
    const rt_real *restrict mats = st->materials;
    const rti_stream_lanes *t = &st->lanes;
    const rt_real *restrict nx = t->nx, *restrict ny = t->ny, *restrict nz = t->nz;
    const rt_real *restrict ux = t->ux, *restrict uy = t->uy, *restrict uz = t->uz;
    const rt_real *restrict lx = t->lx, *restrict ly = t->ly, *restrict lz = t->lz;
    const rt_real *restrict rx = t->rx, *restrict ry = t->ry, *restrict rz = t->rz;
    const uint32_t *restrict mat = t->mat, *restrict sampled = t->sampled;
    rt_real *restrict ndl = t->ndl, *restrict nh = t->nh;
    uint32_t *restrict pass = t->pass, *restrict powed = t->powed;
    size_t i;
    RTI_SIMD
    for (i = from; i < to; i++) {
        rt_vec3 nn = rt_vec3_make(nx[i], ny[i], nz[i]), l = rt_vec3_make(lx[i], ly[i], lz[i]);
        uint32_t lights = sampled[i] & !rti_vec3_is_zero(rt_vec3_make(rx[i], ry[i], rz[i]));
        ndl[i] = rt_vec3_dot(nn, l);
        pass[i] = lights & (ndl[i] > 0);
        nh[i] = rti_rough_half(nn, rt_vec3_make(ux[i], uy[i], uz[i]), l);
        powed[i] = pass[i] & (mat1(mats, mat[i], RTI_ROUGH_SPECULAR) != 0) & (nh[i] > 0);
    }
}

/* The term of each passing lane's light and its shadow ray's origin. */
RTI_LANES static void light_term(rti_stream *st, size_t from, size_t to)
{
    const rt_real *restrict mats = st->materials;
    const rti_stream_lanes *t = &st->lanes;
    const rt_real *restrict px = t->px, *restrict py = t->py, *restrict pz = t->pz;
    const rt_real *restrict gx = t->gx, *restrict gy = t->gy, *restrict gz = t->gz;
    const rt_real *restrict ex = t->ex, *restrict ey = t->ey, *restrict ez = t->ez;
    const rt_real *restrict lx = t->lx, *restrict ly = t->ly, *restrict lz = t->lz;
    const rt_real *restrict rx = t->rx, *restrict ry = t->ry, *restrict rz = t->rz;
    const rt_real *restrict ndl = t->ndl, *restrict pw = t->pw;
    const uint32_t *restrict mat = t->mat, *restrict powed = t->powed;
    rt_real *restrict tx = t->tx, *restrict ty = t->ty, *restrict tz = t->tz;
    rt_real *restrict sx = t->sx, *restrict sy = t->sy, *restrict sz = t->sz;
    size_t i;
    RTI_SIMD
    for (i = from; i < to; i++) {
        rt_vec3 l = rt_vec3_make(lx[i], ly[i], lz[i]);
        rt_vec3 ks_pw = rt_vec3_scale(mat3(mats, mat[i], 6), pw[i]);
        rt_vec3 spec = powed[i] ? ks_pw : rt_vec3_splat(0);
        put3(tx, ty, tz, i, rti_rough_term(mat3(mats, mat[i], 3), rt_vec3_make(rx[i], ry[i], rz[i]), ndl[i], spec));
        put3(sx, sy, sz, i,
             rti_spawn_origin(rt_vec3_make(px[i], py[i], pz[i]), rt_vec3_make(gx[i], gy[i], gz[i]),
                              rt_vec3_make(ex[i], ey[i], ez[i]), l));
    }
}

/* The rough lanes' lights, light by light: each lane's passing lights queue
 * a shadow ray (shadows_flush); false if cancelled. Skipped lights are
 * counted. */
static bool level_lights(rti_stream *st, const rti_tracer *tr, int l, size_t from, size_t to)
{
    const rt_scene *s = tr->scene;
    const rti_stream_lanes *t = &st->lanes;
    rt_render_stats *stats = tr->stats;
    size_t j, i;
    for (j = 0; j < s->n_lights; j++) {
        light_sample(st, from, to, &s->lights[j]);
        light_test(st, from, to);
        for (i = from; i < to; i++)
            t->pw[i] = t->powed[i] ? rt_real_pow(t->nh[i], mat1(st->materials, t->mat[i], 9)) : 0;
        light_term(st, from, to);
        for (i = from; i < to; i++) {
            rti_batch *q = &st->shadow;
            size_t k = st->n_shadows;
            if (!t->pass[i]) {
                if (stats && t->lit[i]) {
                    bool dark = !t->sampled[i] || rti_vec3_is_zero(get3(t->rx, t->ry, t->rz, i));
                    stats->shadow_skipped_dark += dark;
                    stats->shadow_skipped_facing += !dark;
                }
                continue;
            }
            if (stats)
                stats->shadow_rays++;
            if (rti_poll_stop(tr->poll))
                return false;
            q->ox[k] = t->sx[i], q->oy[k] = t->sy[i], q->oz[k] = t->sz[i];
            q->dx[k] = t->lx[i], q->dy[k] = t->ly[i], q->dz[k] = t->lz[i];
            q->t_max[k] = t->dist[i];
            st->shadow_level[k] = (uint32_t)l;
            st->shadow_lane[k] = (uint32_t)i;
            st->qx[k] = t->tx[i], st->qy[k] = t->ty[i], st->qz[k] = t->tz[i];
            if (++st->n_shadows == st->cap_shadows)
                shadows_flush(st, tr);
        }
    }
    return true;
}

/* Reflective lanes: the Fresnel factor and the reflected branch. */
RTI_INLINE void reflective_lanes(rti_stream *st, int l, size_t from, size_t to, bool exact)
{
    const rt_real *restrict mats = st->materials;
    const rti_stream_level *v = &st->level[l];
    const rti_stream_lanes *t = &st->lanes;
    const rt_real *restrict ux = t->ux, *restrict uy = t->uy, *restrict uz = t->uz, *restrict ws = t->ws;
    const rt_real *restrict nx = t->nx, *restrict ny = t->ny, *restrict nz = t->nz;
    const uint32_t *restrict mat = t->mat;
    rt_real *restrict fx = v->fx, *restrict fy = v->fy, *restrict fz = v->fz;
    rt_real *restrict rx = t->dx[0], *restrict ry = t->dy[0], *restrict rz = t->dz[0], *restrict w = t->w[0];
    uint32_t *restrict want = t->want[0];
    size_t i;
    RTI_SIMD
    for (i = from; i < to; i++) {
        rt_vec3 d = rt_vec3_make(ux[i], uy[i], uz[i]), nn = rt_vec3_make(nx[i], ny[i], nz[i]);
        rt_vec3 f = rti_reflective_f(mat3(mats, mat[i], 0), mat3(mats, mat[i], 3), mat3(mats, mat[i], 6),
                                     -rt_vec3_dot(d, nn), exact);
        put3(fx, fy, fz, i, f);
        put3(rx, ry, rz, i, rt_vec3_reflect(d, nn));
        w[i] = ws[i] * rti_vec3_max_component(f);
        want[i] = 1;
    }
}

RTI_LANES static void reflective_begin(rti_stream *st, const rti_tracer *tr, int l, size_t from, size_t to)
{
    if (tr->opts->fresnel == RT_FRESNEL_EXACT)
        reflective_lanes(st, l, from, to, true);
    else
        reflective_lanes(st, l, from, to, false);
}

/* Refractive lanes: the reflected share, the reflected branch and (unless
 * totally reflected) the refracted one. */
RTI_INLINE void refractive_lanes(rti_stream *st, int l, size_t from, size_t to, bool exact)
{
    const rt_real *restrict mats = st->materials;
    const rti_stream_level *v = &st->level[l];
    const rti_stream_lanes *t = &st->lanes;
    const rt_real *restrict ux = t->ux, *restrict uy = t->uy, *restrict uz = t->uz, *restrict ws = t->ws;
    const rt_real *restrict nx = t->nx, *restrict ny = t->ny, *restrict nz = t->nz;
    const uint32_t *restrict mat = t->mat, *restrict outside = t->outside;
    rt_real *restrict fx = v->fx;
    uint32_t *restrict refracts = v->refracts;
    rt_real *restrict rx = t->dx[0], *restrict ry = t->dy[0], *restrict rz = t->dz[0], *restrict w0 = t->w[0];
    rt_real *restrict sx = t->dx[1], *restrict sy = t->dy[1], *restrict sz = t->dz[1], *restrict w1 = t->w[1];
    uint32_t *restrict want0 = t->want[0], *restrict want1 = t->want[1];
    size_t i;
    RTI_SIMD
    for (i = from; i < to; i++) {
        rt_vec3 d = rt_vec3_make(ux[i], uy[i], uz[i]), nn = rt_vec3_make(nx[i], ny[i], nz[i]);
        rti_refraction r = rti_refractive_f(mat1(mats, mat[i], 0), mat1(mats, mat[i], 1), d, nn, outside[i] != 0, exact);
        fx[i] = r.f;
        refracts[i] = r.refracts;
        put3(rx, ry, rz, i, rt_vec3_reflect(d, nn));
        w0[i] = ws[i] * r.f;
        want0[i] = 1;
        put3(sx, sy, sz, i, r.t);
        w1[i] = ws[i] * (1 - r.f);
        want1[i] = r.refracts;
    }
}

RTI_LANES static void refractive_begin(rti_stream *st, const rti_tracer *tr, int l, size_t from, size_t to)
{
    if (tr->opts->fresnel == RT_FRESNEL_EXACT)
        refractive_lanes(st, l, from, to, true);
    else
        refractive_lanes(st, l, from, to, false);
}

/* Branch slot s of lanes from .. to - 1: traced if asked for, within the
 * depth limit and not below the cutoff; then its spawned origin. */
RTI_LANES static void branch_spawn(rti_stream *st, const rti_tracer *tr, int l, size_t from, size_t to, int s)
{
    const rti_stream_lanes *t = &st->lanes;
    const rt_real *restrict px = t->px, *restrict py = t->py, *restrict pz = t->pz;
    const rt_real *restrict gx = t->gx, *restrict gy = t->gy, *restrict gz = t->gz;
    const rt_real *restrict ex = t->ex, *restrict ey = t->ey, *restrict ez = t->ez;
    const rt_real *restrict dx = t->dx[s], *restrict dy = t->dy[s], *restrict dz = t->dz[s], *restrict w = t->w[s];
    const uint32_t *restrict want = t->want[s];
    rt_real *restrict ox = t->ox[s], *restrict oy = t->oy[s], *restrict oz = t->oz[s];
    uint32_t *restrict traced = t->traced[s];
    uint32_t deep_enough = l + 1 <= tr->opts->max_depth;
    rt_real cutoff = tr->opts->cutoff;
    size_t i;
    RTI_SIMD
    for (i = from; i < to; i++) {
        traced[i] = want[i] & deep_enough & !(w[i] < cutoff);
        put3(ox, oy, oz, i,
             rti_spawn_origin(rt_vec3_make(px[i], py[i], pz[i]), rt_vec3_make(gx[i], gy[i], gz[i]),
                              rt_vec3_make(ex[i], ey[i], ez[i]), rt_vec3_make(dx[i], dy[i], dz[i])));
    }
}

/* The traced branches of lanes from .. to - 1 (slots below slots), slot
 * by slot in lane order, into level l + 1 (or traced at once where it cannot hold
 * them); counts them. */
static void level_branches(rti_stream *st, const rti_tracer *tr, int l, size_t from, size_t to, int slots)
{
    const rti_stream_lanes *t = &st->lanes;
    const rti_stream_level *v = &st->level[l];
    rt_render_stats *stats = tr->stats;
    /* the next level's arrays, and how full it is, in locals: the stores
     * below cannot change them */
    rti_batch next = st->rays[(l + 1) % 2];
    rti_stream_level child = st->level[l + 1 < st->levels ? l + 1 : l];
    size_t i, k = st->count[l + 1 < st->levels ? l + 1 : l], room = l + 1 < st->levels ? st->cap : 0;
    int s;
    for (s = 0; s < slots; s++) {
        const rt_real *ox = t->ox[s], *oy = t->oy[s], *oz = t->oz[s];
        const rt_real *dx = t->dx[s], *dy = t->dy[s], *dz = t->dz[s], *w = t->w[s];
        const uint32_t *traced = t->traced[s], *want = t->want[s];
        branch_spawn(st, tr, l, from, to, s);
        for (i = from; i < to; i++) {
            if (!traced[i]) {
                if (stats && want[i] && l + 1 <= tr->opts->max_depth)
                    stats->cutoff_branches++;
                continue;
            }
            if (stats) {
                /* slot 1 only ever holds a refracted branch */
                if (s == 1)
                    stats->refracted_rays++;
                else
                    stats->reflected_rays++;
            }
            if (k < room) {
                next.ox[k] = ox[i], next.oy[k] = oy[i], next.oz[k] = oz[i];
                next.dx[k] = dx[i], next.dy[k] = dy[i], next.dz[k] = dz[i];
                child.weight[k] = w[i];
                child.parent[k] = (uint32_t)i;
                child.slot[k] = (uint32_t)s;
                k++;
            } else {
                rt_ray r = rt_ray_make(get3(ox, oy, oz, i), get3(dx, dy, dz, i));
                put3(v->bx[s], v->by[s], v->bz[s], i, rti_trace_ray(tr, &r, l + 1, w[i]));
            }
        }
    }
    if (room)
        st->count[l + 1] = k;
}

/* Intersects and shades every lane of level l; false if cancelled. */
static bool level_trace(rti_stream *st, const rti_tracer *tr, int l)
{
    const rt_scene *s = tr->scene;
    rti_batch *b = &st->rays[l % 2];
    size_t i, n = st->count[l], *seg = st->seg[l];
    const int reflective = RT_MATERIAL_REFLECTIVE, refractive = RT_MATERIAL_REFRACTIVE;
    if (tr->stats && l > tr->stats->deepest)
        tr->stats->deepest = l;
    if (rti_poll_stop_n(tr->poll, n))
        return false;
    batch_prepare(b, n, false);
    b->any = false;
    b->coherent = l == 0;
    rti_accel_query_batch(&s->accel, b, tr->stats);
    level_hits(st, tr, l);
    if (level_begin(st, tr, l, 0, seg[MISS]))
        level_bend(st, 0, seg[MISS]);
    if (seg[RT_MATERIAL_ROUGH] < seg[RT_MATERIAL_ROUGH + 1]) {
        size_t from = seg[RT_MATERIAL_ROUGH], to = seg[RT_MATERIAL_ROUGH + 1];
        rough_begin(st, tr, l, from, to);
        if (tr->stats)
            for (i = from; i < to; i++)
                tr->stats->shadow_skipped_material += st->lanes.lit[i] ? 0 : s->n_lights;
        if (!level_lights(st, tr, l, from, to))
            return false;
    }
    if (seg[reflective] < seg[reflective + 1]) {
        reflective_begin(st, tr, l, seg[reflective], seg[reflective + 1]);
        level_branches(st, tr, l, seg[reflective], seg[reflective + 1], 1);
    }
    if (seg[refractive] < seg[refractive + 1]) {
        refractive_begin(st, tr, l, seg[refractive], seg[refractive + 1]);
        level_branches(st, tr, l, seg[refractive], seg[refractive + 1], 2);
    }
    return !(tr->poll && tr->poll->cancelled);
}

/* The radiance of lanes from .. to - 1 of level l, all of material kind k
 * (or misses), from what their shading left and their branches'. */
RTI_INLINE void end_lanes(rti_stream *st, const rti_tracer *tr, int l, size_t from, size_t to, uint32_t k)
{
    const rti_stream_level *v = &st->level[l];
    const rti_stream_lanes *t = &st->lanes;
    const rt_real *restrict fx = v->fx, *restrict fy = v->fy, *restrict fz = v->fz;
    const rt_real *restrict b0x = v->bx[0], *restrict b0y = v->by[0], *restrict b0z = v->bz[0];
    const rt_real *restrict b1x = v->bx[1], *restrict b1y = v->by[1], *restrict b1z = v->bz[1];
    const uint32_t *restrict refracts = v->refracts;
    rt_real *restrict vx = t->vx, *restrict vy = t->vy, *restrict vz = t->vz;
    rt_vec3 background = tr->scene->background;
    size_t i;
    RTI_SIMD
    for (i = from; i < to; i++) {
        rt_vec3 c = background;
        if (k == RT_MATERIAL_ROUGH)
            c = rti_saturate(rt_vec3_make(fx[i], fy[i], fz[i]));
        else if (k == RT_MATERIAL_REFLECTIVE)
            c = rti_reflective_end(rt_vec3_make(fx[i], fy[i], fz[i]), rt_vec3_make(b0x[i], b0y[i], b0z[i]));
        else if (k == RT_MATERIAL_REFRACTIVE)
            c = rti_refractive_end(fx[i], refracts[i] != 0, rt_vec3_make(b0x[i], b0y[i], b0z[i]),
                                   rt_vec3_make(b1x[i], b1y[i], b1z[i]));
        put3(vx, vy, vz, i, c);
    }
}

RTI_LANES static void level_end(rti_stream *st, const rti_tracer *tr, int l)
{
    const size_t *seg = st->seg[l];
    end_lanes(st, tr, l, seg[RT_MATERIAL_ROUGH], seg[RT_MATERIAL_ROUGH + 1], RT_MATERIAL_ROUGH);
    end_lanes(st, tr, l, seg[RT_MATERIAL_REFLECTIVE], seg[RT_MATERIAL_REFLECTIVE + 1], RT_MATERIAL_REFLECTIVE);
    end_lanes(st, tr, l, seg[RT_MATERIAL_REFRACTIVE], seg[RT_MATERIAL_REFRACTIVE + 1], RT_MATERIAL_REFRACTIVE);
    end_lanes(st, tr, l, seg[MISS], seg[MISS + 1], MISS);
}

rti_batch *rti_stream_primary(rti_stream *st)
{
    return &st->rays[0];
}

bool rti_stream_trace(rti_stream *st, const rti_tracer *tr, size_t n, rt_vec3 *out)
{
    const rti_stream_lanes *t = &st->lanes;
    int l, deepest;
    size_t i;
    for (l = 0; l < st->levels; l++)
        st->count[l] = 0;
    st->n_shadows = 0; /* a cancelled call may have left some */
    for (i = 0; i < n; i++)
        st->level[0].weight[i] = 1;
    st->count[0] = n;
    for (l = 0; l < st->levels && st->count[l] > 0; l++)
        if (!level_trace(st, tr, l))
            return false;
    shadows_flush(st, tr);
    /* each lane's radiance, from the deepest level up */
    deepest = l - 1;
    for (l = deepest; l >= 0; l--) {
        const rti_stream_level *v = &st->level[l];
        level_end(st, tr, l);
        for (i = 0; i < st->count[l]; i++) {
            rt_vec3 c = get3(t->vx, t->vy, t->vz, i);
            uint32_t k = v->lane[i];
            if (l > 0) {
                const rti_stream_level *p = &st->level[l - 1];
                uint32_t s = v->slot[k];
                put3(p->bx[s], p->by[s], p->bz[s], v->parent[k], c);
            } else {
                out[k] = c;
            }
        }
    }
    return true;
}
