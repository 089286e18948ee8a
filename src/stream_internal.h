/* The stream tracer: many primary rays at once, level by level.
 *
 * rti_stream_trace takes a batch of primary rays and traces them depth level
 * by depth level: every ray of a level is intersected, its hit shaded and
 * its shadow rays (one batch) and reflected and refracted rays (the next
 * level) queued, with the weights for the cutoff. Once the deepest level is
 * done, the radiance of each ray is made from its branches', deepest level
 * first. Each step is a loop over a level's lanes (stream.c) on the same
 * inline formulas (shade_internal.h, ray_internal.h) as the recursive
 * tracer's, so the result equals rti_trace_ray's bit for bit. A level that
 * is full, or a branch deeper than the stream keeps, is traced recursively
 * at once.
 * Buffers are sized once, when the stream is made. */
#ifndef RTI_STREAM_INTERNAL_H
#define RTI_STREAM_INTERNAL_H

#include "raytrace/alloc.h"
#include "shape_internal.h"
#include "trace_internal.h"
#include "hidden_internal.h"

RTI_HIDDEN_BEGIN

/* Depth levels a stream keeps at most; deeper branches are recursive. */
#define RTI_STREAM_LEVELS 16

/* A depth level's rays, from their spawning to their radiance. In the order
 * they were spawned: each ray's weight, and the parent lane (level above)
 * and branch slot its radiance goes to. Once the level's hits are sorted by
 * material kind (rti_stream.seg), lane j is ray lane[j], and holds what its
 * shading left (f: rough, the lights' sum so far; reflective, the Fresnel
 * factor; refractive, the reflected share in fx) and its branches' radiance
 * (La until a traced one comes back). */
typedef struct rti_stream_level {
    rt_real *weight;
    uint32_t *parent, *slot; /* in the order the rays were spawned */
    uint32_t *lane;          /* lane j (sorted by kind) is ray lane[j] */
    uint32_t *refracts;
    rt_real *fx, *fy, *fz;
    rt_real *bx[RTI_MAX_BRANCHES], *by[RTI_MAX_BRANCHES], *bz[RTI_MAX_BRANCHES];
} rti_stream_level;

/* The lanes of the level being shaded, reused level after level: its hits
 * (point, outward normal g, error bound, normal n turned against the ray),
 * its branches (direction, weight, asked for, traced, spawned origin), one
 * light's sample, test and term at a time, and the radiance made at the
 * end. */
typedef struct rti_stream_lanes {
    rt_real *px, *py, *pz, *gx, *gy, *gz, *ex, *ey, *ez, *nx, *ny, *nz;
    rt_real *ux, *uy, *uz, *ws; /* the ray's unit direction and weight */
    uint32_t *outside, *mat, *shape, *lit, *scratch;
    rt_real *dx[RTI_MAX_BRANCHES], *dy[RTI_MAX_BRANCHES], *dz[RTI_MAX_BRANCHES], *w[RTI_MAX_BRANCHES];
    rt_real *ox[RTI_MAX_BRANCHES], *oy[RTI_MAX_BRANCHES], *oz[RTI_MAX_BRANCHES];
    uint32_t *want[RTI_MAX_BRANCHES], *traced[RTI_MAX_BRANCHES];
    rt_real *lx, *ly, *lz, *dist, *rx, *ry, *rz, *ndl, *nh, *pw, *tx, *ty, *tz, *sx, *sy, *sz;
    uint32_t *sampled, *pass, *powed;
    rt_real *vx, *vy, *vz;
} rti_stream_lanes;

/* The scene's materials as a table of reals, a row per material, so a loop
 * over lanes reads them by material index: a material's parameters in the
 * order of its kind's struct (rough: ka, kd, ks, shininess, then 1 where it
 * has a specular part and 1 where the lights can add anything, else 0;
 * reflective: n, kappa, f0; refractive: n, f0). */
#define RTI_MATERIAL_REALS 12
#define RTI_ROUGH_SPECULAR 10
#define RTI_ROUGH_LIT 11

typedef struct rti_stream {
    const rt_allocator *alloc;
    size_t batch;        /* primary rays a call takes at most */
    int levels;          /* depth levels kept: 0 .. levels - 1 */
    size_t cap;          /* lanes a level holds (the first: batch) */
    size_t cap_shadows;  /* shadow rays queued before they are traced */
    size_t count[RTI_STREAM_LEVELS];
    /* a level's lanes of material kind k (misses: k = RT_MATERIAL_KIND_COUNT)
     * are seg[l][k] .. seg[l][k + 1] - 1 */
    size_t seg[RTI_STREAM_LEVELS][RT_MATERIAL_KIND_COUNT + 2];
    rti_stream_level level[RTI_STREAM_LEVELS];
    rti_stream_lanes lanes;
    rt_real *materials;  /* RTI_MATERIAL_REALS per material */
    size_t n_materials;
    rti_batch rays[2];   /* level l's rays are rays[l % 2] */
    rti_batch shadow;    /* the queued shadow rays */
    size_t n_shadows;
    uint32_t *shadow_level, *shadow_lane; /* the lane each adds its term to */
    rt_real *qx, *qy, *qz;            /* and that term */
    void *block;         /* every array above */
    size_t bytes;
} rti_stream;

/* Buffers for batches of up to `batch` primary rays traced to max_depth in
 * the scene, whose materials it copies. */
rt_status rti_stream_init(rti_stream *st, const rt_scene *scene, size_t batch, int max_depth);
void rti_stream_free(rti_stream *st);

/* Where the caller writes the primary rays of a call: origins and unit
 * directions of rays 0 .. n - 1 (n <= st->batch) into ox .. dz. */
rti_batch *rti_stream_primary(rti_stream *st);

/* The radiance along each of those n rays (depth 0, weight 1) into out;
 * false if the tracer's cancel asked to stop (out is then undefined). */
bool rti_stream_trace(rti_stream *st, const rti_tracer *tr, size_t n, rt_vec3 *out);

RTI_HIDDEN_END

#endif
