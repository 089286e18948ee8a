/* bench.c: `make bench`, run time against error (not part of `make test`).
 *
 * One run measures this binary's precision (rt_real: double, or float with
 * make REAL=float); tools/bench.sh runs both binaries, merges their CSVs, draws
 * the chart with --chart, adds Embree and POV-Ray and writes summary.md.
 *
 *   bench [--quick] [--out DIR] [--shared DIR] [--sections LIST] [--cloud-max N]
 *         run the benchmark; writes DIR/bench_<precision>.{csv,md,kv}
 *   bench --refs-only K/M [--quick] [--out DIR] [--shared DIR]
 *         only render the missing references i with i % M == K (bench.sh runs
 *         two of these side by side on a fresh checkout)
 *   bench --chart CSV SVG [SCENE]    time against RMSE chart of SCENE (seed)
 *   bench --report CSV               markdown tables of the render rows
 *
 * Sections (LIST is a comma list; default all):
 *   seed, glass   time against error for sampling methods, the weight cutoff,
 *                 Schlick against exact Fresnel, BVH against flat loop
 *   spheres       the N-random-spheres scenes at 1 spp (the POV-Ray anchors)
 *   growth        per-ray cost of primary and primary + shadow rays against N,
 *                 BVH build time and memory per object
 *   breakeven     flat loop against BVH on small sphere clouds
 *   cloud         Embree's kernel on Embree's sphere cloud
 *   png           writing the seed render as PPM, PNG (8-bit sRGB and linear,
 *                 16-bit) and PFM: bytes and median write time
 *
 * Timing: wall time from CLOCK_MONOTONIC and process CPU time from
 * CLOCK_PROCESS_CPUTIME_ID around each rt_render (scene parsing and commit
 * excluded); a configuration reports the median of its runs, both clocks:
 * 5 for the headline (1 spp) configurations and for any faster than MEDIUM_S,
 * else 3, 2 (over SLOW_S) or 1 (over VERY_SLOW_S); headline ones after an
 * untimed warm-up render. The first run passes an rt_render_stats, for the
 * ray counts and the image (the counters cost under 1%).
 * Rays/s, ns/ray, ratios and the chart use CPU time (--clock wall: wall
 * time), because the machines are shared and a descheduled process's wall
 * time says nothing about the code.
 *
 * Error: against a reference of the same scene and size, 256 spp stratified,
 * cutoff 0, rendered by the double build and cached as a PFM under
 * DIR/ref/, named by the scene file's FNV-1a hash (an edited scene gets a new
 * one), with a fingerprint of the library's shading beside it (a hash of a
 * tiny render; the double build renders the reference again when it
 * changes). The float build reads the double reference. rmse and max_err are over all
 * channels in linear radiance, diff8 counts pixels whose 8-bit codes differ
 * under the scene file's encoding (rt_image_compare). */
#define _POSIX_C_SOURCE 199309L
#include <math.h>
#include <stdarg.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include "raytrace.h"
#include "mesh_view.h"

#define REF_SPP 256
#define MEDIUM_S 0.3
#define SLOW_S 1.5
#define VERY_SLOW_S 4.0
#define MAX_SAMPLES 7

/* ---- clocks and medians ---- */

static double clock_s(clockid_t id)
{
    struct timespec ts;
    clock_gettime(id, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static double wall_s(void) { return clock_s(CLOCK_MONOTONIC); }
static double cpu_s(void) { return clock_s(CLOCK_PROCESS_CPUTIME_ID); }

/* The clock that derived numbers (rays/s, ns/ray, ratios, the chart) use:
 * process CPU time by default, since the machines are shared (--clock wall). */
static bool clock_is_cpu = true;

static double clock_pick(double wall, double cpu)
{
    return clock_is_cpu ? cpu : wall;
}

static const char *clock_name(void)
{
    return clock_is_cpu ? "cpu" : "wall";
}

static int double_cmp(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* Median of v[0..n) (sorts v). */
static double median(double *v, int n)
{
    if (n <= 0)
        return NAN;
    qsort(v, (size_t)n, sizeof *v, double_cmp);
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/* ---- a counting allocator: each block carries its size in front ---- */

typedef union mem_header {
    size_t size;
    double d;
    void *p;
    long double ld;
} mem_header;

typedef struct mem_counter {
    size_t live, peak;
    unsigned long calls, size_mismatches; /* old_size not what was allocated */
} mem_counter;

static void *mem_counter_fn(void *ud, void *ptr, size_t old_size, size_t new_size)
{
    mem_counter *mc = ud;
    mem_header *h = ptr ? (mem_header *)ptr - 1 : NULL, *nh;
    size_t had = h ? h->size : 0;
    mc->calls++;
    if (h && had != old_size)
        mc->size_mismatches++;
    if (new_size == 0) {
        mc->live -= had;
        free(h);
        return NULL;
    }
    nh = realloc(h, sizeof *nh + new_size);
    if (!nh)
        return NULL;
    nh->size = new_size;
    mc->live = mc->live - had + new_size;
    if (mc->live > mc->peak)
        mc->peak = mc->live;
    return nh + 1;
}

static rt_allocator mem_counter_allocator(mem_counter *mc)
{
    rt_allocator a;
    memset(mc, 0, sizeof *mc);
    a.fn = mem_counter_fn;
    a.ud = mc;
    return a;
}

/* ---- aligned text tables, printed as markdown ---- */

#define TABLE_COLS 20
#define TABLE_ROWS 96
#define CELL 48

typedef struct table {
    int cols, rows;
    char head[TABLE_COLS][CELL];
    bool right[TABLE_COLS];
    char cell[TABLE_ROWS][TABLE_COLS][CELL];
} table;

/* Splits s at '|' into at most TABLE_COLS cells of out. */
static int cells_split(const char *s, char out[][CELL])
{
    int n = 0;
    while (n < TABLE_COLS) {
        const char *e = strchr(s, '|');
        size_t len = e ? (size_t)(e - s) : strlen(s);
        if (len >= CELL)
            len = CELL - 1;
        memcpy(out[n], s, len);
        out[n++][len] = '\0';
        if (!e)
            break;
        s = e + 1;
    }
    return n;
}

/* Columns as "name|name|...", a leading '>' right-aligns one. */
static table *table_new(const char *columns)
{
    table *t = calloc(1, sizeof *t);
    int i;
    if (!t) {
        fprintf(stderr, "bench: out of memory\n");
        exit(1);
    }
    t->cols = cells_split(columns, t->head);
    for (i = 0; i < t->cols; i++)
        if (t->head[i][0] == '>') {
            t->right[i] = true;
            memmove(t->head[i], t->head[i] + 1, strlen(t->head[i]));
        }
    return t;
}

static void table_add(table *t, const char *fmt, ...)
{
    char buf[TABLE_COLS * CELL];
    va_list ap;
    if (t->rows >= TABLE_ROWS)
        return;
    va_start(ap, fmt);
    vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    cells_split(buf, t->cell[t->rows++]);
}

static void table_print(const table *t, FILE *f)
{
    int w[TABLE_COLS], i, r, k;
    if (!f)
        return;
    for (i = 0; i < t->cols; i++) {
        w[i] = (int)strlen(t->head[i]);
        for (r = 0; r < t->rows; r++)
            if ((int)strlen(t->cell[r][i]) > w[i])
                w[i] = (int)strlen(t->cell[r][i]);
        if (w[i] < 3)
            w[i] = 3;
    }
    for (i = 0; i < t->cols; i++)
        fprintf(f, "| %*s ", t->right[i] ? w[i] : -w[i], t->head[i]);
    fprintf(f, "|\n");
    for (i = 0; i < t->cols; i++) {
        fprintf(f, "|");
        for (k = 0; k < w[i] + 1; k++)
            fputc('-', f);
        fputc(t->right[i] ? ':' : '-', f);
    }
    fprintf(f, "|\n");
    for (r = 0; r < t->rows; r++) {
        for (i = 0; i < t->cols; i++)
            fprintf(f, "| %*s ", t->right[i] ? w[i] : -w[i], t->cell[r][i]);
        fprintf(f, "|\n");
    }
}

/* ---- the run's settings and outputs ---- */

enum {
    SEC_SEED = 1,
    SEC_GLASS = 2,
    SEC_SPHERES = 4,
    SEC_GROWTH = 8,
    SEC_BREAKEVEN = 16,
    SEC_CLOUD = 32,
    SEC_TRIANGLES = 64,
    SEC_PNG = 128,
    SEC_ALL = 255
};

typedef struct bench {
    const char *out_dir, *shared_dir;
    bool quick;
    unsigned sections;
    size_t cloud_max;
    const char *model; /* the real model of the triangle section */
    FILE *csv, *md, *kv;
} bench;

/* Prints to stdout and to the markdown fragment. */
static void say(const bench *b, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vprintf(fmt, ap);
    va_end(ap);
    if (b->md) {
        va_start(ap, fmt);
        vfprintf(b->md, fmt, ap);
        va_end(ap);
    }
    fflush(stdout);
}

static void table_emit(const bench *b, table *t)
{
    table_print(t, stdout);
    table_print(t, b->md);
    say(b, "\n");
    fflush(stdout);
    free(t);
}

static void kv(const bench *b, const char *key, double v)
{
    if (b->kv)
        fprintf(b->kv, "%s=%.9g\n", key, v);
}

static void progress(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vfprintf(stderr, fmt, ap);
    va_end(ap);
    fflush(stderr);
}

/* ---- scenes ---- */

typedef struct scene_def {
    char name[32];
    char path[512];
    int width, height; /* render size of the error sweeps */
    size_t n;          /* spheres_N: N */
} scene_def;

static bool file_exists(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (f)
        fclose(f);
    return f != NULL;
}

/* Reads a whole file; NULL if it cannot. */
static char *file_read(const char *path, size_t *size)
{
    FILE *f = fopen(path, "rb");
    char *data = NULL;
    size_t cap = 0, n = 0, got;
    if (!f)
        return NULL;
    do {
        if (n == cap) {
            char *p = realloc(data, cap = cap ? 2 * cap : 65536);
            if (!p) {
                free(data);
                fclose(f);
                return NULL;
            }
            data = p;
        }
        got = fread(data + n, 1, cap - n, f);
        n += got;
    } while (got > 0);
    fclose(f);
    *size = n;
    return data;
}

static uint32_t fnv1a(const char *data, size_t n)
{
    uint32_t h = 2166136261u;
    size_t i;
    for (i = 0; i < n; i++)
        h = (h ^ (unsigned char)data[i]) * 16777619u;
    return h;
}

/* Loads and commits a scene file through alloc (NULL: default), its render
 * job into *job; *hash gets the FNV-1a hash of its bytes. Prints the reason
 * and returns NULL on failure. */
static rt_scene *scene_load(const char *path, const rt_allocator *alloc, uint32_t *hash, rt_render_job *job)
{
    size_t size = 0;
    char *data = file_read(path, &size);
    rt_scene *s = NULL;
    rt_error err;
    char msg[600];
    rt_status st;
    if (!data) {
        fprintf(stderr, "bench: %s: cannot read\n", path);
        return NULL;
    }
    if (hash)
        *hash = fnv1a(data, size);
    st = rt_scene_parse_buffer(data, size, path, alloc, &s, job, &err);
    free(data);
    if (st != RT_OK) {
        rt_error_format(&err, msg, sizeof msg);
        fprintf(stderr, "bench: %s (%s)\n", msg, rt_status_string(st));
        return NULL;
    }
    return s;
}

static rt_status scene_set_accel(rt_scene *s, rt_accel a)
{
    rt_scene_set_accel(s, a);
    return rt_scene_commit(s);
}

static size_t scene_shape_count(const rt_scene *s)
{
    size_t a, b, c;
    (void)rt_scene_spheres(s, &a);
    (void)rt_scene_planes(s, &b);
    (void)rt_scene_cylinders(s, &c);
    return a + b + c;
}

/* Copies everything src holds into a new uncommitted scene using alloc, with
 * only the public API (to count what a commit allocates). */
static rt_scene *scene_clone(const rt_scene *src, const rt_allocator *alloc)
{
    rt_scene *s;
    size_t n, i;
    const rt_material *m;
    const rt_sphere *sp;
    const rt_plane *pl;
    const rt_cylinder *cy;
    const rt_triangle *tr;
    const rt_light *li;
    bool ok = true;
    if (rt_scene_create(&s, alloc) != RT_OK)
        return NULL;
    m = rt_scene_materials(src, &n);
    for (i = 0; i < n && ok; i++)
        ok = rt_scene_add_material(s, &m[i], NULL) == RT_OK;
    sp = rt_scene_spheres(src, &n);
    for (i = 0; i < n && ok; i++)
        ok = rt_scene_add_sphere(s, sp[i]) == RT_OK;
    pl = rt_scene_planes(src, &n);
    for (i = 0; i < n && ok; i++)
        ok = rt_scene_add_plane(s, pl[i]) == RT_OK;
    cy = rt_scene_cylinders(src, &n);
    for (i = 0; i < n && ok; i++)
        ok = rt_scene_add_cylinder(s, cy[i]) == RT_OK;
    tr = rt_scene_triangles(src, &n);
    for (i = 0; i < n && ok; i++)
        ok = rt_scene_add_triangle(s, tr[i]) == RT_OK;
    li = rt_scene_lights(src, &n);
    for (i = 0; i < n && ok; i++)
        ok = rt_scene_add_light(s, li[i]) == RT_OK;
    ok = ok && rt_scene_set_ambient(s, rt_scene_ambient(src)) == RT_OK &&
         rt_scene_set_background(s, rt_scene_background(src)) == RT_OK;
    if (!ok) {
        rt_scene_destroy(s);
        return NULL;
    }
    return s;
}

static const size_t SPHERES_N[] = {10, 100, 1000, 10000, 100000};
#define SPHERES_COUNT (sizeof SPHERES_N / sizeof SPHERES_N[0])

/* Where spheres_N.scene is: the shared directory, else the output one (where
 * bench.sh generates the N = 100 000 scene). False if neither has it. */
static bool spheres_path(const bench *b, size_t n, char *path, size_t size)
{
    snprintf(path, size, "%s/spheres_%lu.scene", b->shared_dir, (unsigned long)n);
    if (file_exists(path))
        return true;
    snprintf(path, size, "%s/spheres_%lu.scene", b->out_dir, (unsigned long)n);
    return file_exists(path);
}

static bool shared_present(const bench *b)
{
    char path[512];
    snprintf(path, sizeof path, "%s/spheres_10.scene", b->shared_dir);
    return file_exists(path);
}

/* The scenes with a time-against-error sweep, and so a reference. */
static int scene_defs(const bench *b, scene_def *defs, int max)
{
    int n = 0;
    size_t i;
    int big = b->quick ? 160 : 640, small = b->quick ? 160 : 320;
    if (n < max && (b->sections & SEC_SEED)) {
        scene_def *d = &defs[n++];
        memset(d, 0, sizeof *d);
        strcpy(d->name, "seed");
        strcpy(d->path, "examples/scenes/seed.scene");
        d->width = big, d->height = big * 3 / 4;
    }
    if (n < max && (b->sections & SEC_GLASS)) {
        scene_def *d = &defs[n++];
        memset(d, 0, sizeof *d);
        strcpy(d->name, "glass");
        strcpy(d->path, "tests/scenes/glass_heavy.scene");
        d->width = small, d->height = small * 3 / 4;
    }
    for (i = 0; i < SPHERES_COUNT && (b->sections & SEC_SPHERES); i++) {
        scene_def *d;
        char path[512];
        if (n >= max || (b->quick && SPHERES_N[i] > 10000) || !spheres_path(b, SPHERES_N[i], path, sizeof path))
            continue;
        d = &defs[n++];
        memset(d, 0, sizeof *d);
        snprintf(d->name, sizeof d->name, "spheres_%lu", (unsigned long)SPHERES_N[i]);
        snprintf(d->path, sizeof d->path, "%s", path);
        d->width = big, d->height = big * 3 / 4;
        d->n = SPHERES_N[i];
    }
    return n;
}

/* ---- references ---- */

static void reference_path(const bench *b, const scene_def *d, uint32_t hash, const char *suffix, char *path,
                           size_t size)
{
    snprintf(path, size, "%.400s/ref/%.31s_%dx%d_%08lx%.16s.pfm", b->out_dir, d->name, d->width, d->height,
             (unsigned long)hash, suffix);
}

/* The scene file's job at the size of d. */
static rt_render_job job_for(const rt_render_job *file_job, const scene_def *d)
{
    rt_render_job job = *file_job;
    job.options.width = d->width;
    job.options.height = d->height;
    job.options.progress = NULL;
    job.options.progress_ud = NULL;
    return job;
}

/* A hash of a tiny render of the scene through its file's job (32x24, 4 spp,
 * cutoff 0): it changes when the library's shading does, which makes a
 * cached reference stale. */
static uint32_t reference_fingerprint(const rt_scene *s, const rt_render_job *file_job)
{
    rt_render_job job = *file_job;
    rt_render_options *o = &job.options;
    rt_image img;
    uint32_t h = 0;
    o->width = 32, o->height = 24, o->spp = 4, o->aa = RT_AA_STRATIFIED, o->cutoff = 0;
    o->progress = NULL;
    if (rt_render(s, &job, &img, NULL) == RT_OK) {
        h = fnv1a((const char *)img.pixels, (size_t)img.width * (size_t)img.height * 3 * sizeof(float));
        rt_image_free(&img);
    }
    return h;
}

/* The fingerprint stored beside a reference, 0 if none. */
static uint32_t fingerprint_read(const char *ref_path)
{
    char path[720];
    unsigned long v = 0;
    FILE *f;
    snprintf(path, sizeof path, "%s.fingerprint", ref_path);
    if (!(f = fopen(path, "rb")))
        return 0;
    if (fscanf(f, "%lx", &v) != 1)
        v = 0;
    fclose(f);
    return (uint32_t)v;
}

static void fingerprint_write(const char *ref_path, uint32_t fp)
{
    char path[720];
    FILE *f;
    snprintf(path, sizeof path, "%s.fingerprint", ref_path);
    if ((f = fopen(path, "wb")) != NULL) {
        fprintf(f, "%08lx\n", (unsigned long)fp);
        if (fclose(f) != 0)
            fprintf(stderr, "bench: %s: write failed\n", path);
    }
}

/* Renders the reference of d into *ref and caches it as a PFM, with the
 * library's fingerprint beside it. */
static bool reference_render(const bench *b, const scene_def *d, const rt_scene *s, const rt_render_job *file_job,
                             const char *path, rt_image *ref)
{
    rt_render_job job = job_for(file_job, d);
    double t0 = wall_s();
    rt_status st;
    job.options.spp = REF_SPP;
    job.options.aa = RT_AA_STRATIFIED;
    job.options.cutoff = 0;
    progress("  reference %s %dx%d, %d spp (%s) ...\n", d->name, d->width, d->height, REF_SPP, RT_REAL_NAME);
    if ((st = rt_render(s, &job, ref, NULL)) != RT_OK) {
        fprintf(stderr, "bench: %s: %s\n", d->name, rt_status_string(st));
        return false;
    }
    progress("  reference %s done in %.1f s\n", d->name, wall_s() - t0);
    if ((st = rt_image_write_pfm(ref, path)) != RT_OK)
        fprintf(stderr, "bench: %s: %s (reference not cached)\n", path, rt_status_string(st));
    else
        fingerprint_write(path, reference_fingerprint(s, file_job));
    (void)b;
    return true;
}

/* Reads a cached reference of the right size into *ref; with check, only if
 * its fingerprint matches this library's. */
static bool reference_read(const char *path, const scene_def *d, const rt_scene *s, const rt_render_job *file_job,
                           bool check, rt_image *ref)
{
    uint32_t fp = fingerprint_read(path);
    if (check && (fp == 0 || fp != reference_fingerprint(s, file_job))) {
        if (file_exists(path))
            progress("  reference %s is stale (the library's shading changed): rendering it again\n", path);
        return false;
    }
    if (rt_image_read(path, ref, NULL) != RT_OK)
        return false;
    if (ref->width == d->width && ref->height == d->height)
        return true;
    rt_image_free(ref);
    return false;
}

/* The cached reference, or a new one: the double build's if there is one
 * (the float build takes it as it is, since its own fingerprint differs). */
static bool reference_get(const bench *b, const scene_def *d, const rt_scene *s, const rt_render_job *file_job,
                          uint32_t hash, rt_image *ref, bool *own_precision)
{
    char path[700], own[700];
    bool is_double = strcmp(RT_REAL_NAME, "double") == 0;
    reference_path(b, d, hash, "", path, sizeof path);
    reference_path(b, d, hash, "_float", own, sizeof own);
    *own_precision = false;
    if (reference_read(path, d, s, file_job, is_double, ref))
        return true;
    if (is_double)
        return reference_render(b, d, s, file_job, path, ref);
    fprintf(stderr, "bench: no double reference %s; using a float one (run the double bench first)\n", path);
    *own_precision = true;
    if (reference_read(own, d, s, file_job, true, ref))
        return true;
    return reference_render(b, d, s, file_job, own, ref);
}

/* ---- measuring renders ---- */

typedef struct config {
    char method[24];
    char param[24];
    rt_render_job job;
    rt_accel accel;
    bool headline; /* always the full number of runs */
} config;

typedef struct result {
    double wall, cpu; /* medians, seconds */
    double time;      /* the one of them clock_pick chooses */
    int runs;
    uint64_t rays;
    rt_render_stats stats;
    rt_image_diff diff;
    bool has_diff;
} result;

static uint64_t stats_rays(const rt_render_stats *st)
{
    return st->primary_rays + st->shadow_rays + st->reflected_rays + st->refracted_rays;
}

/* Renders with cfg into *img (kept for the caller) and times it. */
static bool render_measure(const bench *b, rt_scene *s, const config *cfg, const rt_image *ref, rt_encoding enc,
                           rt_image *img, result *res)
{
    double w[MAX_SAMPLES], c[MAX_SAMPLES], w0, c0, first_w, first_c, first;
    int runs = b->quick ? 3 : 5, n = 0;
    rt_status st;
    memset(res, 0, sizeof *res);
    if (cfg->accel != RT_ACCEL_AUTO && scene_set_accel(s, cfg->accel) != RT_OK)
        return false;
    if (cfg->headline) { /* an untimed warm-up: the first render of a scene runs measurably slower */
        rt_image tmp;
        if (rt_render(s, &cfg->job, &tmp, NULL) == RT_OK)
            rt_image_free(&tmp);
    }
    w0 = wall_s(), c0 = cpu_s();
    st = rt_render(s, &cfg->job, img, &res->stats);
    first_w = wall_s() - w0, first_c = cpu_s() - c0;
    if (st != RT_OK) {
        fprintf(stderr, "bench: render: %s\n", rt_status_string(st));
        if (cfg->accel != RT_ACCEL_AUTO)
            (void)scene_set_accel(s, RT_ACCEL_AUTO);
        return false;
    }
    first = clock_pick(first_w, first_c);
    if (!cfg->headline && !b->quick)
        runs = first > VERY_SLOW_S ? 1 : first > SLOW_S ? 2 : first > MEDIUM_S ? 3 : 5;
    w[n] = first_w;
    c[n++] = first_c;
    while (n < runs) {
        rt_image tmp;
        w0 = wall_s(), c0 = cpu_s();
        st = rt_render(s, &cfg->job, &tmp, NULL);
        w[n] = wall_s() - w0, c[n++] = cpu_s() - c0;
        rt_image_free(&tmp);
    }
    if (cfg->accel != RT_ACCEL_AUTO)
        (void)scene_set_accel(s, RT_ACCEL_AUTO);
    res->runs = n;
    res->wall = median(w, n);
    res->cpu = median(c, n);
    res->time = clock_pick(res->wall, res->cpu);
    res->rays = stats_rays(&res->stats);
    if (ref && ref->pixels && rt_image_compare(img, ref, enc, &res->diff) == RT_OK)
        res->has_diff = true;
    return true;
}

static const char CSV_HEADER[] = "scene,precision,method,parameter,median_s,rays,rays_per_s,ns_per_ray,rmse,max_err,"
                                 "diff8,width,height,runs,cpu_s,wall_s,clock\n";

static void csv_row(const bench *b, const char *scene, const char *method, const char *param, int w, int h,
                    double wall, double cpu, int runs, uint64_t rays, const rt_image_diff *diff)
{
    double t = clock_pick(wall, cpu);
    if (!b->csv)
        return;
    fprintf(b->csv, "%s,%s,%s,%s,%.6f,%llu,%.1f,%.3f,", scene, RT_REAL_NAME, method, param, t,
            (unsigned long long)rays, rays / t, t * 1e9 / (double)(rays ? rays : 1));
    if (diff)
        fprintf(b->csv, "%.6g,%.6g,%ld,", diff->rmse, diff->max_abs, diff->differing_8bit);
    else
        fprintf(b->csv, ",,,");
    fprintf(b->csv, "%d,%d,%d,%.6f,%.6f,%s\n", w, h, runs, cpu, wall, clock_name());
    fflush(b->csv);
}

static config config_base(const rt_render_job *file_job, const scene_def *d)
{
    config c;
    memset(&c, 0, sizeof c);
    c.job = job_for(file_job, d);
    c.accel = RT_ACCEL_AUTO;
    return c;
}

static config config_stratified(const rt_render_job *file_job, const scene_def *d, int spp)
{
    config c = config_base(file_job, d);
    strcpy(c.method, "stratified");
    snprintf(c.param, sizeof c.param, "spp=%d", spp);
    c.job.options.spp = spp;
    c.job.options.aa = RT_AA_STRATIFIED;
    c.headline = spp == 1;
    return c;
}

static config config_adaptive(const rt_render_job *file_job, const scene_def *d, int depth, double threshold)
{
    config c = config_base(file_job, d);
    snprintf(c.method, sizeof c.method, "adaptive-d%d", depth);
    snprintf(c.param, sizeof c.param, "t=%g", threshold);
    c.job.options.aa = RT_AA_ADAPTIVE;
    c.job.options.aa_depth = depth;
    c.job.options.aa_threshold = (rt_real)threshold;
    return c;
}

static config config_cutoff(const rt_render_job *file_job, const scene_def *d, double cutoff)
{
    config c = config_base(file_job, d);
    strcpy(c.method, "cutoff");
    snprintf(c.param, sizeof c.param, "w=%g", cutoff);
    c.job.options.spp = 1;
    c.job.options.cutoff = (rt_real)cutoff;
    return c;
}

/* What one sweep row needs to print. */
static void result_line(const char *scene, const config *cfg, const result *r)
{
    progress("  %-10s %-6s %-12s %-10s %8.4f s %s (%d runs) %7.2f Mrays/s", scene, RT_REAL_NAME, cfg->method,
             cfg->param, r->time, clock_name(), r->runs, r->rays / r->time * 1e-6);
    if (r->has_diff)
        progress("  rmse %.3g  max %.3g  diff8 %ld", r->diff.rmse, r->diff.max_abs, r->diff.differing_8bit);
    progress("\n");
}

static void table_result(table *t, const char *scene, const config *cfg, const result *r)
{
    char rmse[32] = "", maxe[32] = "", d8[32] = "";
    if (r->has_diff) {
        snprintf(rmse, sizeof rmse, "%.3e", r->diff.rmse);
        snprintf(maxe, sizeof maxe, "%.3g", r->diff.max_abs);
        snprintf(d8, sizeof d8, "%ld", r->diff.differing_8bit);
    }
    table_add(t, "%s|%s|%s|%s|%d|%.4f|%.4f|%.3f|%.1f|%s|%s|%s", scene, RT_REAL_NAME, cfg->method, cfg->param,
              r->runs, r->cpu, r->wall, r->rays / r->time * 1e-6, r->time * 1e9 / (double)r->rays, rmse, maxe, d8);
}

static bool ppm_bytes_equal(const rt_image *a, const rt_image *b, rt_encoding enc)
{
    FILE *fa = tmpfile(), *fb = tmpfile();
    bool same = false;
    if (fa && fb && rt_image_write_ppm_stream(a, fa, enc) == RT_OK && rt_image_write_ppm_stream(b, fb, enc) == RT_OK) {
        long na = ftell(fa), nb = ftell(fb);
        same = na == nb && na > 0;
        rewind(fa);
        rewind(fb);
        while (same) {
            char ba[8192], bb[8192];
            size_t ga = fread(ba, 1, sizeof ba, fa), gb = fread(bb, 1, sizeof bb, fb);
            if (ga != gb || memcmp(ba, bb, ga) != 0)
                same = false;
            if (ga == 0)
                break;
        }
    }
    if (fa)
        fclose(fa);
    if (fb)
        fclose(fb);
    return same;
}

/* The time-against-error sweep of one scene, then its cutoff, Fresnel and
 * accel tables. */
static void sweep_scene(const bench *b, const scene_def *d)
{
    static const int spp_seed[] = {1, 4, 16, 64}, spp_glass[] = {1, 4, 16};
    static const double thresholds[] = {0.3, 0.1, 0.03, 0.01};
    static const double cutoffs[] = {0, 1e-2, 3e-3, 1e-3, 1e-4, 1e-5};
    bool is_seed = strcmp(d->name, "seed") == 0, own_ref;
    uint32_t hash = 0;
    rt_render_job file_job;
    rt_scene *s = scene_load(d->path, NULL, &hash, &file_job);
    rt_image ref, base, cut0, img;
    rt_encoding enc;
    result r, r_base;
    config cfg;
    table *t, *tc, *tx;
    size_t i, n_spp = is_seed ? 4 : 3;
    int depth;
    double t_cut0;

    if (!s)
        return;
    enc = file_job.encoding;
    memset(&ref, 0, sizeof ref);
    memset(&base, 0, sizeof base);
    memset(&r_base, 0, sizeof r_base);
    r_base.wall = r_base.cpu = r_base.time = NAN;
    if (!reference_get(b, d, s, &file_job, hash, &ref, &own_ref))
        memset(&ref, 0, sizeof ref);
    say(b, "### %s scene (%s, %dx%d, depth %d), %s\n\n", d->name, d->path, d->width, d->height,
        file_job.options.max_depth, RT_REAL_NAME);
    say(b, "Error against %d spp stratified, cutoff 0, %s build%s; rows use the library defaults (cutoff %g, "
           "accel auto) unless the method says otherwise.\n\n",
        REF_SPP, own_ref ? "float" : "double", own_ref ? " (no double reference was found)" : "",
        (double)file_job.options.cutoff);
    t = table_new("scene|precision|method|parameter|>runs|>cpu s|>wall s|>Mrays/s|>ns/ray|>rmse|>max err|>diff8");

    /* sampling methods */
    for (i = 0; i < n_spp; i++) {
        cfg = config_stratified(&file_job, d, is_seed ? spp_seed[i] : spp_glass[i]);
        if (!render_measure(b, s, &cfg, &ref, enc, &img, &r))
            continue;
        result_line(d->name, &cfg, &r);
        table_result(t, d->name, &cfg, &r);
        csv_row(b, d->name, cfg.method, cfg.param, d->width, d->height, r.wall, r.cpu, r.runs, r.rays,
                r.has_diff ? &r.diff : NULL);
        if (i == 0) {
            base = img;
            r_base = r;
            if (is_seed) {
                kv(b, "seed_1spp_wall", r.wall);
                kv(b, "seed_1spp_cpu", r.cpu);
                kv(b, "seed_1spp_rays", (double)r.rays);
            }
        } else {
            rt_image_free(&img);
        }
    }
    for (depth = 2; depth <= 4; depth++) {
        if (!is_seed && depth > 2)
            break;
        for (i = depth == 4 ? 2 : 0; i < 4; i++) {
            if (!is_seed && i == 3)
                break;
            cfg = config_adaptive(&file_job, d, depth, thresholds[i]);
            if (!render_measure(b, s, &cfg, &ref, enc, &img, &r))
                continue;
            result_line(d->name, &cfg, &r);
            table_result(t, d->name, &cfg, &r);
            csv_row(b, d->name, cfg.method, cfg.param, d->width, d->height, r.wall, r.cpu, r.runs, r.rays,
                    r.has_diff ? &r.diff : NULL);
            rt_image_free(&img);
        }
    }

    /* the weight cutoff, against the uncut render */
    tc = table_new("scene|precision|cutoff|>cpu s|>wall s|>speed-up|>branches cut|>diff8 vs uncut|>rmse vs uncut|"
                   ">max vs uncut|PPM identical");
    memset(&cut0, 0, sizeof cut0);
    t_cut0 = 0;
    for (i = 0; i < sizeof cutoffs / sizeof cutoffs[0]; i++) {
        rt_image_diff dd;
        cfg = config_cutoff(&file_job, d, cutoffs[i]);
        cfg.headline = i == 0;
        if (!render_measure(b, s, &cfg, &ref, enc, &img, &r))
            continue;
        result_line(d->name, &cfg, &r);
        table_result(t, d->name, &cfg, &r);
        csv_row(b, d->name, cfg.method, cfg.param, d->width, d->height, r.wall, r.cpu, r.runs, r.rays,
                r.has_diff ? &r.diff : NULL);
        if (i == 0) {
            cut0 = img;
            t_cut0 = r.time;
        }
        if (cut0.pixels && rt_image_compare(&img, &cut0, enc, &dd) == RT_OK)
            table_add(tc, "%s|%s|%g|%.4f|%.4f|%.2fx|%llu|%ld|%.3g|%.3g|%s", d->name, RT_REAL_NAME, cutoffs[i], r.cpu,
                      r.wall, t_cut0 / r.time, (unsigned long long)r.stats.cutoff_branches, dd.differing_8bit,
                      dd.rmse, dd.max_abs, ppm_bytes_equal(&img, &cut0, enc) ? "yes" : "no");
        if (i != 0)
            rt_image_free(&img);
    }
    if (cut0.pixels && base.pixels) {
        rt_image_diff dd;
        bool same = ppm_bytes_equal(&base, &cut0, enc);
        char key[64];
        if (rt_image_compare(&base, &cut0, enc, &dd) == RT_OK)
            table_add(tc, "%s|%s|default (%g)|%.4f|%.4f|%.2fx|%llu|%ld|%.3g|%.3g|%s", d->name, RT_REAL_NAME,
                      (double)RT_DEFAULT_CUTOFF, r_base.cpu, r_base.wall, t_cut0 / r_base.time,
                      (unsigned long long)r_base.stats.cutoff_branches, dd.differing_8bit, dd.rmse, dd.max_abs,
                      same ? "yes" : "no");
        snprintf(key, sizeof key, "%.31s_default_ppm_identical", d->name);
        kv(b, key, same);
    }

    /* Fresnel model and acceleration structure, at 1 spp */
    tx = table_new("scene|precision|variant|>cpu s|>wall s|>time vs default|>diff8 vs default|>bit-identical|"
                   ">rmse vs ref");
    {
        static const struct {
            const char *method, *param;
            rt_fresnel_mode fresnel;
            rt_accel accel;
        } variants[] = {{"fresnel", "exact", RT_FRESNEL_EXACT, RT_ACCEL_AUTO},
                        {"accel", "flat", RT_FRESNEL_SCHLICK, RT_ACCEL_FLAT},
                        {"accel", "bvh", RT_FRESNEL_SCHLICK, RT_ACCEL_BVH}};
        table_add(tx, "%s|%s|default (schlick, auto)|%.4f|%.4f|1.00x|0|yes|%.3e", d->name, RT_REAL_NAME, r_base.cpu,
                  r_base.wall, r_base.has_diff ? r_base.diff.rmse : NAN);
        for (i = 0; i < sizeof variants / sizeof variants[0]; i++) {
            rt_image_diff dd;
            cfg = config_stratified(&file_job, d, 1);
            strcpy(cfg.method, variants[i].method);
            strcpy(cfg.param, variants[i].param);
            cfg.job.options.fresnel = variants[i].fresnel;
            cfg.accel = variants[i].accel;
            cfg.headline = false;
            if (!render_measure(b, s, &cfg, &ref, enc, &img, &r))
                continue;
            result_line(d->name, &cfg, &r);
            table_result(t, d->name, &cfg, &r);
            csv_row(b, d->name, cfg.method, cfg.param, d->width, d->height, r.wall, r.cpu, r.runs, r.rays,
                    r.has_diff ? &r.diff : NULL);
            if (variants[i].accel != RT_ACCEL_AUTO && base.pixels && rt_image_compare(&img, &base, enc, &dd) == RT_OK) {
                char key[64];
                snprintf(key, sizeof key, "%.31s_accel_%s_identical", d->name, variants[i].param);
                kv(b, key, dd.differing == 0);
            }
            if (base.pixels && rt_image_compare(&img, &base, enc, &dd) == RT_OK)
                table_add(tx, "%s|%s|%s %s|%.4f|%.4f|%.2fx|%ld|%s|%.3e", d->name, RT_REAL_NAME, cfg.method, cfg.param,
                          r.cpu, r.wall, r.time / r_base.time, dd.differing_8bit, dd.differing == 0 ? "yes" : "no",
                          r.has_diff ? r.diff.rmse : NAN);
            rt_image_free(&img);
        }
    }
    say(b, "Time against error:\n\n");
    table_emit(b, t);
    say(b, "Weight cutoff on the %s scene at 1 spp (against the cutoff-0 render of this build; "
           "PPM identical = the 8-bit PPM files are byte for byte the same):\n\n", d->name);
    table_emit(b, tc);
    say(b, "Fresnel model and acceleration structure at 1 spp (bit-identical: every float of the image):\n\n");
    table_emit(b, tx);
    rt_image_free(&base);
    rt_image_free(&cut0);
    rt_image_free(&ref);
    rt_scene_destroy(s);
}

/* ---- the spheres scenes at 1 spp (the POV-Ray anchors) ---- */

static void section_spheres(const bench *b, const scene_def *defs, int n_defs)
{
    table *t = table_new("scene|precision|method|parameter|>runs|>cpu s|>wall s|>Mrays/s|>ns/ray|>rmse|>max err|>diff8");
    int k;
    bool any = false;
    say(b, "### N random spheres (%s)\n\n", RT_REAL_NAME);
    for (k = 0; k < n_defs; k++) {
        const scene_def *d = &defs[k];
        uint32_t hash = 0;
        rt_render_job file_job;
        rt_scene *s;
        rt_image ref, img;
        rt_encoding enc;
        result r;
        config cfg[4];
        int nc = 0, i;
        bool own;
        char key[64];
        if (d->n == 0)
            continue;
        if (!(s = scene_load(d->path, NULL, &hash, &file_job)))
            continue;
        any = true;
        enc = file_job.encoding;
        if (!reference_get(b, d, s, &file_job, hash, &ref, &own))
            memset(&ref, 0, sizeof ref);
        cfg[nc] = config_stratified(&file_job, d, 1);
        cfg[nc++].headline = true;
        cfg[nc++] = config_adaptive(&file_job, d, 2, 0.1);
        if (d->n <= 1000) {
            cfg[nc] = config_stratified(&file_job, d, 1);
            strcpy(cfg[nc].method, "accel");
            strcpy(cfg[nc].param, "flat");
            cfg[nc].headline = false;
            cfg[nc++].accel = RT_ACCEL_FLAT;
        }
        if (d->n < RT_ACCEL_BVH_MIN) {
            cfg[nc] = config_stratified(&file_job, d, 1);
            strcpy(cfg[nc].method, "accel");
            strcpy(cfg[nc].param, "bvh");
            cfg[nc].headline = false;
            cfg[nc++].accel = RT_ACCEL_BVH;
        }
        for (i = 0; i < nc; i++) {
            if (!render_measure(b, s, &cfg[i], &ref, enc, &img, &r))
                continue;
            result_line(d->name, &cfg[i], &r);
            table_result(t, d->name, &cfg[i], &r);
            csv_row(b, d->name, cfg[i].method, cfg[i].param, d->width, d->height, r.wall, r.cpu, r.runs, r.rays,
                    r.has_diff ? &r.diff : NULL);
            if (i == 0) {
                snprintf(key, sizeof key, "%.31s_1spp_wall", d->name);
                kv(b, key, r.wall);
                snprintf(key, sizeof key, "%.31s_1spp_cpu", d->name);
                kv(b, key, r.cpu);
                snprintf(key, sizeof key, "%.31s_1spp_rays", d->name);
                kv(b, key, (double)r.rays);
            }
            rt_image_free(&img);
        }
        rt_image_free(&ref);
        rt_scene_destroy(s);
    }
    if (any) {
        say(b, "1 spp, depth 5, at %dx%d; rmse/diff8 against the %d spp reference.\n\n", defs[n_defs - 1].width,
            defs[n_defs - 1].height, REF_SPP);
        table_emit(b, t);
    } else {
        say(b, "(no spheres_N.scene found in %s or %s: skipped)\n\n", b->shared_dir, b->out_dir);
        free(t);
    }
}

/* ---- the ray kernel: one primary ray per pixel, one shadow ray per hit ---- */

typedef struct kernel_view {
    int width, height;
    const rt_camera *cam; /* NULL: the sphere cloud's camera (scene_common.h) */
    const mesh_view *mesh; /* if set (cam NULL), the mesh's (mesh_view.h) */
    rt_vec3 light;        /* unit, towards the light */
    bool shadows;
    bool embree_offset;   /* shadow origin hit + offset normal (turned to the ray's side), as Embree's programs */
    rt_real offset;
} kernel_view;

typedef struct kernel_result {
    double prim_wall, prim_cpu, shadow_wall, shadow_cpu; /* medians per pass */
    double prim, shadow;                                 /* clock_pick of them */
    long rays, hits, occluded;
    long facing_away; /* hits with n.l <= 0: the shadow ray starts into its own shape */
    int passes;
} kernel_result;

/* Embree's camera: pinhole at the origin looking down -z, tan(half vertical
 * fov) = 0.25, aspect 4:3; normalize(u, v, -1) with
 * u = ((px + 0.5) (2 / W) - 1) tan_half aspect, v = (1 - (py + 0.5) (2 / H)) tan_half. */
static rt_ray cloud_camera_ray(int px, int py, int w, int h)
{
    rt_real u = (((rt_real)px + (rt_real)0.5) * ((rt_real)2 / (rt_real)w) - 1) * (rt_real)(0.25 * (4.0 / 3.0));
    rt_real v = (1 - ((rt_real)py + (rt_real)0.5) * ((rt_real)2 / (rt_real)h)) * (rt_real)0.25;
    rt_real inv = 1 / rt_real_sqrt(u * u + v * v + 1);
    return rt_ray_make(rt_vec3_splat(0), rt_vec3_make(u * inv, v * inv, -inv));
}

static rt_ray mesh_ray(const mesh_view *m, int x, int y)
{
    double d[3];
    mesh_view_ray(m, x, y, d);
    return rt_ray_make(rt_vec3_make((rt_real)m->eye[0], (rt_real)m->eye[1], (rt_real)m->eye[2]),
                       rt_vec3_make((rt_real)d[0], (rt_real)d[1], (rt_real)d[2]));
}

static long kernel_primary(const rt_scene *s, const kernel_view *v, rt_hit *hits)
{
    long nh = 0;
    int x, y;
    for (y = 0; y < v->height; y++)
        for (x = 0; x < v->width; x++) {
            rt_ray r = v->cam ? rt_camera_ray(v->cam, (rt_real)x + (rt_real)0.5, (rt_real)y + (rt_real)0.5,
                                              v->width, v->height)
                       : v->mesh ? mesh_ray(v->mesh, x, y)
                                 : cloud_camera_ray(x, y, v->width, v->height);
            if (rt_scene_intersect(s, r, 0, RT_INFINITY, &hits[nh]))
                nh++;
        }
    return nh;
}

/* The shadow ray starts at rt_ray_spawn(hit, light), the library's own
 * offset, or, for the comparison with Embree, where embree_spheres starts it:
 * hit + 1e-4 * outward normal, whichever side the light is on (which lets a
 * few rays from grazing points facing away from the light escape their own
 * sphere: rt_ray_spawn finds about 5% more occluded rays). t in (0, inf). */
static long kernel_shadow(const rt_scene *s, const kernel_view *v, const rt_hit *hits, long nh)
{
    long i, occ = 0;
    if (v->embree_offset)
        for (i = 0; i < nh; i++)
            occ += rt_scene_occluded(s,
                                     rt_ray_make(rt_vec3_add_scaled(hits[i].point, hits[i].normal,
                                                                    hits[i].outside ? v->offset : -v->offset),
                                                 v->light),
                                     0, RT_INFINITY);
    else
        for (i = 0; i < nh; i++)
            occ += rt_scene_occluded(s, rt_ray_spawn(&hits[i], v->light), 0, RT_INFINITY);
    return occ;
}

/* One untimed pass, then `samples` timed samples (unless `exact`: 3 if a
 * pass takes over 0.3 s, 1 over a second). A sample repeats the pass until it has run for at least
 * kernel_sample_s (50 ms, 20 in quick mode), so that short passes are not lost
 * in timer and scheduler noise; the times are per pass. */
static double kernel_sample_s = 0.05;

static bool kernel_run(const rt_scene *s, const kernel_view *v, int samples, bool exact, kernel_result *res)
{
    rt_hit *hits = malloc((size_t)v->width * (size_t)v->height * sizeof *hits);
    double pw[MAX_SAMPLES], pc[MAX_SAMPLES], sw[MAX_SAMPLES], sc[MAX_SAMPLES], w0, c0, first;
    long nh = 0, k;
    int i, reps;
    memset(res, 0, sizeof *res);
    if (!hits) {
        fprintf(stderr, "bench: out of memory for %d x %d hits\n", v->width, v->height);
        return false;
    }
    if (samples > MAX_SAMPLES)
        samples = MAX_SAMPLES;
    w0 = wall_s(), c0 = cpu_s();
    nh = kernel_primary(s, v, hits);
    res->occluded = v->shadows ? kernel_shadow(s, v, hits, nh) : 0;
    first = clock_pick(wall_s() - w0, cpu_s() - c0);
    if (!exact && first > 1.0)
        samples = 1;
    else if (!exact && first > 0.3 && samples > 3)
        samples = 3;
    reps = first > 0 && first < kernel_sample_s ? (int)ceil(kernel_sample_s / first) : 1;
    for (i = 0; i < samples; i++) {
        pw[i] = pc[i] = sw[i] = sc[i] = 0;
        for (k = 0; k < (long)reps; k++) {
            w0 = wall_s(), c0 = cpu_s();
            nh = kernel_primary(s, v, hits);
            pw[i] += wall_s() - w0, pc[i] += cpu_s() - c0;
            w0 = wall_s(), c0 = cpu_s();
            if (v->shadows)
                res->occluded = kernel_shadow(s, v, hits, nh);
            sw[i] += wall_s() - w0, sc[i] += cpu_s() - c0;
        }
        pw[i] /= reps, pc[i] /= reps, sw[i] /= reps, sc[i] /= reps;
    }
    res->passes = samples * reps;
    res->hits = nh;
    res->rays = (long)v->width * v->height;
    res->prim_wall = median(pw, samples);
    res->prim_cpu = median(pc, samples);
    res->shadow_wall = median(sw, samples);
    res->shadow_cpu = median(sc, samples);
    res->prim = clock_pick(res->prim_wall, res->prim_cpu);
    res->shadow = clock_pick(res->shadow_wall, res->shadow_cpu);
    for (k = 0; k < nh; k++)
        res->facing_away += !(rt_vec3_dot(hits[k].normal, v->light) > 0);
    free(hits);
    return true;
}

/* kv's key PREFIX_what. */
static void kv_under(const bench *b, const char *prefix, const char *what, double v)
{
    char key[128];
    snprintf(key, sizeof key, "%s_%s", prefix, what);
    kv(b, key, v);
}

/* A kernel run's throughput (both clocks), work and build time as kv keys
 * under prefix, for tools/bench.sh to set beside Embree's. */
static void kernel_kv(const bench *b, const char *prefix, const kernel_result *k, double build)
{
    kv_under(b, prefix, "prim_mrays", k->rays / k->prim_wall * 1e-6);
    kv_under(b, prefix, "shadow_mrays", k->hits / k->shadow_wall * 1e-6);
    kv_under(b, prefix, "prim_mrays_cpu", k->rays / k->prim_cpu * 1e-6);
    kv_under(b, prefix, "shadow_mrays_cpu", k->hits / k->shadow_cpu * 1e-6);
    kv_under(b, prefix, "hits", (double)k->hits);
    kv_under(b, prefix, "occluded", (double)k->occluded);
    kv_under(b, prefix, "build_ms", build * 1e3);
}

/* ns per ray over primary and shadow rays together. */
static double kernel_ns_both(const kernel_result *k)
{
    return (k->prim + k->shadow) * 1e9 / (double)(k->rays + k->hits);
}

static double kernel_ns_primary(const kernel_result *k)
{
    return k->prim * 1e9 / (double)k->rays;
}

/* The median time of `count` commits (each rebuilds the structures). */
static double commit_time(rt_scene *s, int count)
{
    double t[MAX_SAMPLES], w0;
    int i;
    if (count > MAX_SAMPLES)
        count = MAX_SAMPLES;
    for (i = 0; i < count; i++) {
        w0 = wall_s();
        if (rt_scene_commit(s) != RT_OK)
            return NAN;
        t[i] = wall_s() - w0;
    }
    return median(t, count);
}

/* Bytes a commit adds to an uncommitted copy of s, and the copy's total. */
static bool commit_bytes(const rt_scene *s, rt_accel accel, size_t *before, size_t *after, size_t *peak,
                         unsigned long *mismatches)
{
    mem_counter mc;
    rt_allocator a = mem_counter_allocator(&mc);
    rt_scene *c = scene_clone(s, &a);
    if (!c)
        return false;
    rt_scene_set_accel(c, accel);
    *before = mc.live;
    mc.peak = mc.live;
    if (rt_scene_commit(c) != RT_OK) {
        rt_scene_destroy(c);
        return false;
    }
    *after = mc.live;
    *peak = mc.peak;
    rt_scene_destroy(c);
    *mismatches = mc.size_mismatches + (mc.live != 0);
    return true;
}

static bool scene_light_direction(const rt_scene *s, rt_vec3 *dir)
{
    size_t n, i;
    const rt_light *l = rt_scene_lights(s, &n);
    for (i = 0; i < n; i++)
        if (l[i].kind == RT_LIGHT_DIRECTIONAL) {
            *dir = l[i].direction;
            return true;
        }
    return false;
}

/* Least-squares slope of y against x. */
static double slope(const double *x, const double *y, int n)
{
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    int i;
    for (i = 0; i < n; i++) {
        sx += x[i], sy += y[i], sxx += x[i] * x[i], sxy += x[i] * y[i];
    }
    return n < 2 ? NAN : (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

static void csv_kernel(const bench *b, const char *scene, const char *param, int w, int h, double seconds,
                       long rays, int passes, double cpu)
{
    csv_row(b, scene, "kernel", param, w, h, seconds, cpu, passes, (uint64_t)rays, NULL);
}

static void section_growth(const bench *b)
{
    table *t = table_new("N|accel|>primary ns/ray|>prim+shadow ns/ray|>Mrays/s (both)|>hits|>build ms|"
                         ">accel bytes/shape|>total bytes/shape");
    double lx[SPHERES_COUNT], lyb[SPHERES_COUNT], lyp[SPHERES_COUNT];
    double t_first_b = NAN, t_last_b = NAN, t_first_p = NAN, t_last_p = NAN;
    size_t n_first = 0, n_last = 0, i;
    int n_pts = 0, side = b->quick ? 320 : 640, passes = b->quick ? 3 : 5;
    say(b, "### Cost growth on the N-spheres scenes (%s, %dx%d, one primary ray per pixel centre through "
           "rt_scene_intersect, one shadow ray per hit through rt_scene_occluded)\n\n",
        RT_REAL_NAME, side, side * 3 / 4);
    for (i = 0; i < SPHERES_COUNT; i++) {
        char path[512], name[64];
        rt_scene *s;
        kernel_view v;
        kernel_result kb, kf;
        size_t before = 0, after = 0, peak = 0, shapes, total;
        unsigned long mism = 0;
        double build;
        mem_counter mc;
        rt_allocator a = mem_counter_allocator(&mc);
        rt_load_options lo;
        rt_render_job job;
        rt_error err;
        rt_status st;
        memset(&lo, 0, sizeof lo);
        lo.alloc = &a;
        if (b->quick && SPHERES_N[i] > 10000)
            continue;
        if (!spheres_path(b, SPHERES_N[i], path, sizeof path)) {
            say(b, "(spheres_%lu.scene not found: skipped)\n\n", (unsigned long)SPHERES_N[i]);
            continue;
        }
        if ((st = rt_scene_load_with(path, &lo, &s, &job, &err)) != RT_OK) {
            char msg[600];
            rt_error_format(&err, msg, sizeof msg);
            fprintf(stderr, "bench: %s (%s)\n", msg, rt_status_string(st));
            continue;
        }
        snprintf(name, sizeof name, "spheres_%lu", (unsigned long)SPHERES_N[i]);
        shapes = scene_shape_count(s);
        memset(&v, 0, sizeof v);
        v.width = side, v.height = side * 3 / 4;
        v.cam = &job.camera;
        v.shadows = scene_light_direction(s, &v.light);
        if (scene_set_accel(s, RT_ACCEL_BVH) != RT_OK) {
            rt_scene_destroy(s);
            continue;
        }
        total = mc.live;
        build = commit_time(s, SPHERES_N[i] >= 100000 ? 3 : 5);
        if (!commit_bytes(s, RT_ACCEL_BVH, &before, &after, &peak, &mism))
            before = after = 0;
        if (mism)
            say(b, "(allocator: %lu frees with a wrong size or leaked blocks on %s)\n", mism, name);
        if (!kernel_run(s, &v, passes, false, &kb)) {
            rt_scene_destroy(s);
            continue;
        }
        progress("  growth %-14s bvh  %7.1f ns/ray primary, %7.1f ns/ray both, build %.2f ms\n", name,
                 kernel_ns_primary(&kb), kernel_ns_both(&kb), build * 1e3);
        table_add(t, "%lu|bvh|%.1f|%.1f|%.2f|%ld|%.3f|%.1f|%.1f", (unsigned long)SPHERES_N[i], kernel_ns_primary(&kb),
                  kernel_ns_both(&kb), 1e3 / kernel_ns_both(&kb), kb.hits, build * 1e3,
                  (double)(after - before) / (double)shapes, (double)total / (double)shapes);
        csv_kernel(b, name, "bvh-primary", v.width, v.height, kb.prim_wall, kb.rays, kb.passes, kb.prim_cpu);
        csv_kernel(b, name, "bvh-primary+shadow", v.width, v.height, kb.prim_wall + kb.shadow_wall, kb.rays + kb.hits,
                   kb.passes, kb.prim_cpu + kb.shadow_cpu);
        lx[n_pts] = log((double)SPHERES_N[i]);
        lyb[n_pts] = log(kernel_ns_both(&kb));
        lyp[n_pts++] = log(kernel_ns_primary(&kb));
        if (n_first == 0) {
            n_first = SPHERES_N[i];
            t_first_b = kernel_ns_both(&kb);
            t_first_p = kernel_ns_primary(&kb);
        }
        n_last = SPHERES_N[i];
        t_last_b = kernel_ns_both(&kb);
        t_last_p = kernel_ns_primary(&kb);
        {
            char key[64];
            snprintf(key, sizeof key, "growth_%lu_ns_both", (unsigned long)SPHERES_N[i]);
            kv(b, key, kernel_ns_both(&kb));
            snprintf(key, sizeof key, "growth_%lu_ns_primary", (unsigned long)SPHERES_N[i]);
            kv(b, key, kernel_ns_primary(&kb));
        }
        if (SPHERES_N[i] <= 1000 && scene_set_accel(s, RT_ACCEL_FLAT) == RT_OK &&
            commit_bytes(s, RT_ACCEL_FLAT, &before, &after, &peak, &mism) && kernel_run(s, &v, passes, false, &kf)) {
            total = mc.live;
            build = commit_time(s, 5);
            progress("  growth %-14s flat %7.1f ns/ray primary, %7.1f ns/ray both\n", name, kernel_ns_primary(&kf),
                     kernel_ns_both(&kf));
            table_add(t, "%lu|flat|%.1f|%.1f|%.2f|%ld|%.3f|%.1f|%.1f", (unsigned long)SPHERES_N[i],
                      kernel_ns_primary(&kf), kernel_ns_both(&kf), 1e3 / kernel_ns_both(&kf), kf.hits, build * 1e3,
                      (double)(after - before) / (double)shapes, (double)total / (double)shapes);
            csv_kernel(b, name, "flat-primary", v.width, v.height, kf.prim_wall, kf.rays, kf.passes, kf.prim_cpu);
            csv_kernel(b, name, "flat-primary+shadow", v.width, v.height, kf.prim_wall + kf.shadow_wall,
                       kf.rays + kf.hits, kf.passes, kf.prim_cpu + kf.shadow_cpu);
        }
        rt_scene_destroy(s);
        if (mc.live != 0 || mc.size_mismatches != 0)
            say(b, "(allocator on %s: %lu bytes still held after rt_scene_destroy, %lu frees with a wrong size)\n", name,
                (unsigned long)mc.live, mc.size_mismatches);
    }
    if (n_pts == 0) {
        say(b, "(no spheres_N scenes: skipped)\n\n");
        free(t);
        return;
    }
    table_emit(b, t);
    say(b, "BVH: slope of log(time per ray) against log N: %.3f (primary + shadow), %.3f (primary only); "
           "a cost growing like log N would give about %.3f over this range.\n",
        slope(lx, lyb, n_pts), slope(lx, lyp, n_pts),
        n_pts > 1 ? log(log((double)n_last) / log((double)n_first)) / log((double)n_last / (double)n_first) : NAN);
    say(b, "Per-ray cost ratio t(N=%lu) / t(N=%lu): %.2fx (primary + shadow), %.2fx (primary only); target <= 4x.\n"
           "Bytes per shape, counted by an rt_allocator: what a commit allocates (BVH nodes, index order, packed shape "
           "data: a copy of the scene built with the same allocator, before and after rt_scene_commit), and the whole "
           "committed scene loaded with rt_scene_load_with (shape arrays with their growth slack included).\n\n",
        (unsigned long)n_last, (unsigned long)n_first, t_last_b / t_first_b, t_last_p / t_first_p);
    kv(b, "growth_slope_both", slope(lx, lyb, n_pts));
    kv(b, "growth_ratio_both", t_last_b / t_first_b);
    kv(b, "growth_ratio_primary", t_last_p / t_first_p);
}

/* ---- Embree's sphere cloud (scene_common.h), built in C ---- */

static uint64_t splitmix64_next(uint64_t *state)
{
    uint64_t z = (*state += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
}

/* [0, 1) from the top 53 bits. */
static double splitmix64_unit(uint64_t *state)
{
    return (double)(splitmix64_next(state) >> 11) * (1.0 / 9007199254740992.0);
}

/* N spheres: centres uniform in x [-5, 5], y [-3.75, 3.75], z [-20, -10],
 * radius r0 (0.75 + 0.5 u) with r0 = sqrt(75 / (N pi)); generated in double
 * and rounded to float, as embree_spheres and cloud_scene do. */
static rt_scene *cloud_scene(size_t n, const rt_allocator *alloc)
{
    const double pi = 3.14159265358979323846;
    double r0 = sqrt(1.0 * 10.0 * 7.5 / ((double)n * pi));
    uint64_t state = 0x5EEDC0FFEEULL;
    rt_material m = rt_material_rough(rt_vec3_splat((rt_real)0.5), rt_vec3_splat(0), 1);
    rt_scene *s;
    size_t i;
    if (rt_scene_create(&s, alloc) != RT_OK)
        return NULL;
    if (rt_scene_add_material(s, &m, NULL) != RT_OK ||
        rt_scene_add_light(s, rt_light_directional(rt_vec3_make(-1, 2, (rt_real)1.5), rt_vec3_splat(1))) != RT_OK ||
        rt_scene_set_ambient(s, rt_vec3_splat((rt_real)0.1)) != RT_OK)
        goto fail;
    for (i = 0; i < n; i++) {
        rt_sphere sp;
        float x = (float)(-5.0 + 10.0 * splitmix64_unit(&state));
        float y = (float)(-3.75 + 7.5 * splitmix64_unit(&state));
        float z = (float)(-20.0 + 10.0 * splitmix64_unit(&state));
        float r = (float)(r0 * (0.75 + 0.5 * splitmix64_unit(&state)));
        sp.center = rt_vec3_make((rt_real)x, (rt_real)y, (rt_real)z);
        sp.radius = (rt_real)r;
        sp.material = 0;
        if (rt_scene_add_sphere(s, sp) != RT_OK)
            goto fail;
    }
    return s;
fail:
    rt_scene_destroy(s);
    return NULL;
}

static rt_vec3 cloud_light(void)
{
    double l = sqrt(1.0 + 4.0 + 2.25);
    return rt_vec3_make((rt_real)(-1.0 / l), (rt_real)(2.0 / l), (rt_real)(1.5 / l));
}

/* The first measured N from which flat / bvh stays at least `margin` for
 * every larger N; -1 if the last one is below it. */
static int persistent_from(const double *ratio, int count, double margin)
{
    int i, j = -1;
    for (i = count - 1; i >= 0 && ratio[i] >= margin; i--)
        j = i;
    return j;
}

/* Where the flat loop and the BVH cost the same: the first N from which the
 * BVH wins at every larger N, refined by interpolating the zero of
 * log(flat / bvh) on log N; and, since below it the two are usually equal
 * within the noise, from where the BVH is reliably 5% and 10% faster. */
static void breakeven_report(const bench *b, const size_t *ns, const double *ratio, int count)
{
    int j = persistent_from(ratio, count, 1.0), j5 = persistent_from(ratio, count, 1.05),
        j10 = persistent_from(ratio, count, 1.1);
    double nx = NAN;
    if (j < 0)
        say(b, "The flat loop is not beaten up to N = %lu.\n", (unsigned long)ns[count - 1]);
    else if (j == 0)
        say(b, "The BVH is at least as fast at every N measured (from N = %lu).\n", (unsigned long)ns[0]);
    else {
        double x0 = log((double)ns[j - 1]), x1 = log((double)ns[j]), y0 = log(ratio[j - 1]), y1 = log(ratio[j]);
        nx = exp(x0 + (0 - y0) * (x1 - x0) / (y1 - y0));
        say(b, "Measured break-even: N = %.1f (the BVH is faster from N = %lu on: flat/bvh %.2f at N = %lu, %.2f at "
               "N = %lu).\n",
            nx, (unsigned long)ns[j], ratio[j - 1], (unsigned long)ns[j - 1], ratio[j], (unsigned long)ns[j]);
    }
    if (j5 >= 0)
        say(b, "The BVH is at least 5%% faster from N = %lu on", (unsigned long)ns[j5]);
    if (j10 >= 0)
        say(b, ", at least 10%% faster from N = %lu on", (unsigned long)ns[j10]);
    say(b, ". RT_ACCEL_BVH_MIN is %d.\n\n", RT_ACCEL_BVH_MIN);
    kv(b, "breakeven_n", j < 0 ? (double)ns[count - 1] : j == 0 ? (double)ns[0] : nx);
    kv(b, "breakeven_5pct_n", j5 >= 0 ? (double)ns[j5] : NAN);
    kv(b, "breakeven_10pct_n", j10 >= 0 ? (double)ns[j10] : NAN);
}

static void section_breakeven(const bench *b)
{
    static const size_t ns[] = {1, 2, 4, 8, 12, 16, 24, 32, 48, 64, 96, 128};
    enum { COUNT = sizeof ns / sizeof ns[0] };
    double ratio[COUNT];
    int i, side = b->quick ? 160 : 320, passes = b->quick ? 3 : 5;
    table *t = table_new(">N|>flat ns/ray|>bvh ns/ray|>flat/bvh|>flat prim ns|>bvh prim ns|faster");
    say(b, "### Flat loop against BVH on the sphere cloud (%s, %dx%d, primary + shadow rays)\n\n", RT_REAL_NAME, side,
        side * 3 / 4);
    for (i = 0; i < COUNT; i++) {
        rt_scene *s = cloud_scene(ns[i], NULL);
        kernel_view v;
        kernel_result kf, kb;
        char param[48];
        memset(&v, 0, sizeof v);
        v.width = side, v.height = side * 3 / 4;
        v.light = cloud_light();
        v.shadows = true;
        if (!s || scene_set_accel(s, RT_ACCEL_FLAT) != RT_OK || !kernel_run(s, &v, passes, false, &kf) ||
            scene_set_accel(s, RT_ACCEL_BVH) != RT_OK || !kernel_run(s, &v, passes, false, &kb)) {
            rt_scene_destroy(s);
            ratio[i] = NAN;
            continue;
        }
        ratio[i] = kernel_ns_both(&kf) / kernel_ns_both(&kb);
        table_add(t, "%lu|%.1f|%.1f|%.2f|%.1f|%.1f|%s", (unsigned long)ns[i], kernel_ns_both(&kf), kernel_ns_both(&kb),
                  ratio[i], kernel_ns_primary(&kf), kernel_ns_primary(&kb), ratio[i] > 1 ? "bvh" : "flat");
        snprintf(param, sizeof param, "cloud_%lu", (unsigned long)ns[i]);
        csv_kernel(b, param, "flat-primary+shadow", v.width, v.height, kf.prim_wall + kf.shadow_wall, kf.rays + kf.hits,
                   kf.passes, kf.prim_cpu + kf.shadow_cpu);
        csv_kernel(b, param, "bvh-primary+shadow", v.width, v.height, kb.prim_wall + kb.shadow_wall, kb.rays + kb.hits,
                   kb.passes, kb.prim_cpu + kb.shadow_cpu);
        progress("  breakeven N=%-4lu flat %6.1f ns/ray  bvh %6.1f ns/ray\n", (unsigned long)ns[i], kernel_ns_both(&kf),
                 kernel_ns_both(&kb));
        rt_scene_destroy(s);
    }
    table_emit(b, t);
    breakeven_report(b, ns, ratio, COUNT);
}

static void section_cloud(const bench *b)
{
    static const size_t ns[] = {5, 100, 10000, 1000000};
    table *t = table_new(">N|accel|>build ms|>bytes/sphere|>primary Mrays/s|>shadow Mrays/s|>primary Mrays/s cpu|"
                         ">shadow Mrays/s cpu|>hits|>occluded|>of them n.l <= 0|>passes");
    size_t i;
    say(b, "### Embree's kernel on Embree's sphere cloud (%s, 640x480; Mrays/s from the median wall time of the "
           "passes, 'cpu' from process CPU time)\n\n",
        RT_REAL_NAME);
    for (i = 0; i < sizeof ns / sizeof ns[0]; i++) {
        mem_counter mc;
        rt_allocator a = mem_counter_allocator(&mc);
        rt_scene *s;
        kernel_view v;
        kernel_result k;
        size_t before;
        double build, w0;
        char name[32];
        if (ns[i] > b->cloud_max || (b->quick && ns[i] > 10000))
            continue;
        w0 = wall_s();
        if (!(s = cloud_scene(ns[i], &a))) {
            say(b, "(cloud N = %lu: out of memory)\n", (unsigned long)ns[i]);
            continue;
        }
        before = mc.live;
        if (rt_scene_commit(s) != RT_OK) {
            say(b, "(cloud N = %lu: commit failed)\n", (unsigned long)ns[i]);
            rt_scene_destroy(s);
            continue;
        }
        build = commit_time(s, ns[i] >= 1000000 ? 1 : 5);
        progress("  cloud N=%-8lu set up in %.2f s, build %.1f ms\n", (unsigned long)ns[i], wall_s() - w0, build * 1e3);
        memset(&v, 0, sizeof v);
        v.width = 640, v.height = 480;
        v.light = cloud_light();
        v.shadows = true;
        v.embree_offset = true;
        v.offset = (rt_real)1e-4;
        if (!kernel_run(s, &v, b->quick ? 3 : 5, true, &k)) {
            rt_scene_destroy(s);
            continue;
        }
        table_add(t, "%lu|%s|%.3f|%.1f|%.3f|%.3f|%.3f|%.3f|%ld|%ld|%ld|%d", (unsigned long)ns[i],
                  ns[i] >= RT_ACCEL_BVH_MIN ? "bvh" : "flat", build * 1e3, (double)(mc.live - before) / (double)ns[i],
                  k.rays / k.prim_wall * 1e-6, k.hits / k.shadow_wall * 1e-6, k.rays / k.prim_cpu * 1e-6,
                  k.hits / k.shadow_cpu * 1e-6, k.hits, k.occluded, k.facing_away, k.passes);
        progress("  cloud N=%-8lu primary %.3f Mrays/s, shadow %.3f Mrays/s\n", (unsigned long)ns[i],
                 k.rays / k.prim_wall * 1e-6, k.hits / k.shadow_wall * 1e-6);
        snprintf(name, sizeof name, "cloud_%lu", (unsigned long)ns[i]);
        csv_kernel(b, name, "auto-primary", v.width, v.height, k.prim_wall, k.rays, k.passes, k.prim_cpu);
        csv_kernel(b, name, "auto-shadow", v.width, v.height, k.shadow_wall, k.hits, k.passes, k.shadow_cpu);
        snprintf(name, sizeof name, "cloud_%lu", (unsigned long)ns[i]);
        kernel_kv(b, name, &k, build);
        rt_scene_destroy(s);
    }
    table_emit(b, t);
    say(b, "Camera rays follow scene_common.h's formula in rt_real; shadow rays start where embree_spheres starts "
           "them, hit + 1e-4 * outward normal, t in (0, inf), so both trace the same rays (hits and occluded counts "
           "should match Embree's to a few rays). With rt_ray_spawn instead, every shadow ray from a point facing away "
           "from the light (n.l <= 0 column) is occluded by its own sphere: about 5%% more occluded rays. accel: what "
           "RT_ACCEL_AUTO chose (RT_ACCEL_BVH_MIN = %d).\n\n",
        RT_ACCEL_BVH_MIN);
}

/* ---- triangles: our kernel on the meshes Embree's triangle program traces ---- */

/* Writes a torus of rings x segments quads (2 rings segments faces; major
 * radius 1, minor 0.35, its surface rippled by 5% so no two faces are
 * alike) as a binary little-endian PLY file, its bytes put one by one. */
static bool torus_write(const char *path, int rings, int segments)
{
    FILE *f = fopen(path, "wb");
    int i, j, k;
    bool ok;
    if (!f)
        return false;
    fprintf(f, "ply\nformat binary_little_endian 1.0\ncomment torus %d x %d (tools/bench.c)\nelement vertex %d\n"
               "property float x\nproperty float y\nproperty float z\nelement face %d\n"
               "property list uchar int vertex_indices\nend_header\n",
            rings, segments, rings * segments, 2 * rings * segments);
    for (i = 0; i < rings; i++)
        for (j = 0; j < segments; j++) {
            double u = 2 * 3.14159265358979323846 * i / rings, w = 2 * 3.14159265358979323846 * j / segments;
            double r = 0.35 * (1 + 0.05 * sin(7 * u) * sin(5 * w));
            float p[3];
            p[0] = (float)((1 + r * cos(w)) * cos(u));
            p[1] = (float)(r * sin(w));
            p[2] = (float)((1 + r * cos(w)) * sin(u));
            for (k = 0; k < 3; k++) {
                uint32_t bits;
                int byte;
                memcpy(&bits, &p[k], 4);
                for (byte = 0; byte < 4; byte++)
                    fputc((int)(bits >> (8 * byte) & 0xff), f);
            }
        }
    for (i = 0; i < rings; i++)
        for (j = 0; j < segments; j++) {
            uint32_t a = (uint32_t)(i * segments + j), b = (uint32_t)(((i + 1) % rings) * segments + j),
                     c = (uint32_t)(((i + 1) % rings) * segments + (j + 1) % segments),
                     d = (uint32_t)(i * segments + (j + 1) % segments), face[2][3];
            int q, byte;
            face[0][0] = a, face[0][1] = d, face[0][2] = c;
            face[1][0] = a, face[1][1] = c, face[1][2] = b;
            for (q = 0; q < 2; q++) {
                fputc(3, f);
                for (k = 0; k < 3; k++)
                    for (byte = 0; byte < 4; byte++)
                        fputc((int)(face[q][k] >> (8 * byte) & 0xff), f);
            }
        }
    ok = !ferror(f);
    return fclose(f) == 0 && ok;
}

/* The meshes: two generated tori, 10^4 and 10^6 faces (the second not in
 * quick mode), written into the output directory, and a real model when
 * one is there (b->model: assimp-testmodels' WusonOBJ.obj by default).
 * Each is traced through mesh_view.h's view; tools/bench.sh runs
 * embree_triangles on the files listed in triangle_meshes.txt and sets
 * the two side by side. */
static void section_triangles(const bench *b)
{
    static const struct {
        const char *name;
        int rings, segments;
    } tori[] = {{"torus_1e4", 50, 100}, {"torus_1e6", 500, 1000}};
    table *t = table_new("mesh|>faces|>build ms|>scene bytes/face|>commit bytes/face|>primary Mrays/s|"
                         ">shadow Mrays/s|>primary Mrays/s cpu|>shadow Mrays/s cpu|>hits|>occluded|>passes");
    char list_path[600];
    FILE *list;
    int i;
    snprintf(list_path, sizeof list_path, "%s/triangle_meshes.txt", b->out_dir);
    list = strcmp(RT_REAL_NAME, "double") == 0 ? fopen(list_path, "w") : NULL;
    say(b, "### Triangle meshes, ray by ray (%s, 640x480, the view of tools/mesh_view.h; Mrays/s from the median "
           "wall time of the passes, 'cpu' from process CPU time)\n\n",
        RT_REAL_NAME);
    for (i = 0; i < 3; i++) {
        char path[600], key[96];
        const char *name = i < 2 ? tori[i].name : "model";
        rt_material mat = rt_material_rough(rt_vec3_splat((rt_real)0.5), rt_vec3_splat(0), 1);
        rt_load_options lo;
        rt_mesh m;
        rt_error e;
        rt_scene *s = NULL;
        kernel_view v;
        kernel_result k;
        mesh_view mv;
        size_t before = 0, after = 0, peak = 0, faces = 0;
        unsigned long mismatches = 0;
        double build;
        if (i < 2) {
            if (b->quick && i == 1)
                continue;
            snprintf(path, sizeof path, "%s/%s.ply", b->out_dir, name);
            if (!file_exists(path) && !torus_write(path, tori[i].rings, tori[i].segments)) {
                say(b, "(%s: cannot write %s)\n", name, path);
                continue;
            }
        } else {
            if (!b->model || !file_exists(b->model)) {
                say(b, "(no model file %s: the real model's row is skipped; apt-get install assimp-testmodels)\n\n",
                    b->model ? b->model : "given");
                continue;
            }
            snprintf(path, sizeof path, "%s", b->model);
        }
        memset(&lo, 0, sizeof lo);
        lo.max_bytes = (size_t)1 << 30;
        if (rt_mesh_load(path, &lo, &m, &e) != RT_OK) {
            say(b, "(%s: %s:%d:%d: %s)\n", name, e.file, e.line, e.column, e.message);
            continue;
        }
        mesh_view_of(&mv, &m, 640, 480);
        if (rt_scene_create(&s, NULL) != RT_OK || rt_scene_add_material(s, &mat, NULL) != RT_OK ||
            rt_scene_add_mesh(s, &m, NULL, 0, NULL, RT_MESH_SHADING_FLAT, NULL) != RT_OK ||
            rt_scene_commit(s) != RT_OK) {
            say(b, "(%s: the scene could not be made)\n", name);
            rt_mesh_free(&m);
            rt_scene_destroy(s);
            continue;
        }
        rt_mesh_free(&m);
        rt_scene_triangles(s, &faces);
        build = commit_time(s, faces >= 1000000 ? 1 : 5);
        commit_bytes(s, RT_ACCEL_AUTO, &before, &after, &peak, &mismatches);
        memset(&v, 0, sizeof v);
        v.width = 640, v.height = 480;
        v.mesh = &mv;
        v.light = rt_vec3_make((rt_real)mv.light[0], (rt_real)mv.light[1], (rt_real)mv.light[2]);
        v.shadows = true;
        v.embree_offset = true;
        v.offset = (rt_real)mv.offset;
        if (!kernel_run(s, &v, b->quick ? 3 : 5, true, &k)) {
            rt_scene_destroy(s);
            continue;
        }
        table_add(t, "%s|%lu|%.3f|%.1f|%.1f|%.3f|%.3f|%.3f|%.3f|%ld|%ld|%d", name, (unsigned long)faces, build * 1e3,
                  (double)before / (double)faces, (double)(after - before) / (double)faces, k.rays / k.prim_wall * 1e-6,
                  k.hits / k.shadow_wall * 1e-6, k.rays / k.prim_cpu * 1e-6, k.hits / k.shadow_cpu * 1e-6, k.hits,
                  k.occluded, k.passes);
        progress("  %-10s %lu faces: primary %.3f Mrays/s, shadow %.3f Mrays/s\n", name, (unsigned long)faces,
                 k.rays / k.prim_wall * 1e-6, k.hits / k.shadow_wall * 1e-6);
        csv_kernel(b, name, "auto-primary", v.width, v.height, k.prim_wall, k.rays, k.passes, k.prim_cpu);
        csv_kernel(b, name, "auto-shadow", v.width, v.height, k.shadow_wall, k.hits, k.passes, k.shadow_cpu);
        snprintf(key, sizeof key, "tri_%s", name);
        kernel_kv(b, key, &k, build);
        kv_under(b, key, "faces", (double)faces);
        kv_under(b, key, "scene_bytes", (double)before);
        kv_under(b, key, "commit_bytes", (double)(after - before));
        if (list)
            fprintf(list, "%s %s\n", name, path);
        rt_scene_destroy(s);
    }
    if (list)
        fclose(list);
    table_emit(b, t);
    say(b, "Flat faces, one rough material. Scene bytes: the triangles as the scene keeps them (rt_triangle); "
           "commit bytes: what rt_scene_commit adds (the hierarchy and its packed copy of the vertices).\n\n");
}

/* ---- CSV reading, the chart and the report ---- */

typedef struct csv_rec {
    char scene[32], precision[8], method[24], param[24];
    double median_s, rays_per_s, ns_per_ray, rmse, max_err, cpu_s, wall_s;
    char clock[8];
    long diff8;
    int width, height, runs;
    bool has_err;
} csv_rec;

static int csv_read(const char *path, csv_rec **out)
{
    FILE *f = fopen(path, "rb");
    char line[1024];
    csv_rec *v = NULL;
    int n = 0, cap = 0;
    *out = NULL;
    if (!f) {
        fprintf(stderr, "bench: %s: cannot read\n", path);
        return -1;
    }
    while (fgets(line, sizeof line, f)) {
        char field[TABLE_COLS][CELL];
        int nf;
        csv_rec r;
        line[strcspn(line, "\r\n")] = '\0';
        {
            char *p;
            for (p = line; *p; p++)
                if (*p == ',')
                    *p = '|';
        }
        nf = cells_split(line, field);
        if (nf < 15 || strcmp(field[0], "scene") == 0)
            continue;
        memset(&r, 0, sizeof r);
        snprintf(r.scene, sizeof r.scene, "%.31s", field[0]);
        snprintf(r.precision, sizeof r.precision, "%.7s", field[1]);
        snprintf(r.method, sizeof r.method, "%.23s", field[2]);
        snprintf(r.param, sizeof r.param, "%.23s", field[3]);
        r.median_s = atof(field[4]);
        r.rays_per_s = atof(field[6]);
        r.ns_per_ray = atof(field[7]);
        r.has_err = field[8][0] != '\0';
        r.rmse = atof(field[8]);
        r.max_err = atof(field[9]);
        r.diff8 = atol(field[10]);
        r.width = atoi(field[11]);
        r.height = atoi(field[12]);
        r.runs = atoi(field[13]);
        r.cpu_s = atof(field[14]);
        r.wall_s = nf > 15 ? atof(field[15]) : NAN;
        snprintf(r.clock, sizeof r.clock, "%.7s", nf > 16 ? field[16] : "wall");
        if (n == cap) {
            csv_rec *p = realloc(v, (size_t)(cap = cap ? 2 * cap : 64) * sizeof *p);
            if (!p)
                break;
            v = p;
        }
        v[n++] = r;
    }
    fclose(f);
    *out = v;
    return n;
}

static bool is_sampling_method(const char *m)
{
    return strncmp(m, "stratified", 10) == 0 || strncmp(m, "adaptive", 8) == 0;
}

typedef struct chart_axis {
    double lo, hi; /* decades: log10 bounds */
    double p0, p1; /* pixels */
} chart_axis;

static void axis_fit(chart_axis *a, double vmin, double vmax)
{
    a->lo = floor(log10(vmin));
    a->hi = ceil(log10(vmax));
    if (a->hi <= a->lo)
        a->hi = a->lo + 1;
}

static double axis_map(const chart_axis *a, double v)
{
    return a->p0 + (log10(v) - a->lo) / (a->hi - a->lo) * (a->p1 - a->p0);
}

/* The rank of group g's method (the name before " (precision)") among the
 * distinct methods of groups[0..g], so both precisions share a colour. */
static int method_index(char groups[][40], int g)
{
    char seen[16][40];
    int n = 0, i, j;
    for (i = 0; i <= g; i++) {
        char m[40];
        snprintf(m, sizeof m, "%.39s", groups[i]);
        m[strcspn(m, " ")] = '\0';
        for (j = 0; j < n && strcmp(seen[j], m) != 0; j++)
            ;
        if (j == n)
            strcpy(seen[n++], m);
        if (i == g)
            return j;
    }
    return 0;
}

static int chart_write(const char *csv_path, const char *svg_path, const char *scene)
{
    static const char *colors[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#e377c2", "#17becf"};
    csv_rec *v;
    int n = csv_read(csv_path, &v), i, j, g, n_groups = 0, n_pts = 0, *pts, n_front = 0, *front;
    char groups[16][40];
    double tmin = HUGE_VAL, tmax = 0, emin = HUGE_VAL, emax = 0, k, best;
    chart_axis ax, ay;
    FILE *f;
    const double W = 820, H = 540, L = 90, R = 640, T = 50, B = 470;
    if (n < 0)
        return 1;
    pts = malloc((size_t)(n + 1) * sizeof *pts);
    front = malloc((size_t)(n + 1) * sizeof *front);
    if (!pts || !front)
        return 1;
    for (i = 0; i < n; i++) {
        char key[40];
        if (strcmp(v[i].scene, scene) != 0 || !is_sampling_method(v[i].method) || !v[i].has_err || !(v[i].rmse > 0) ||
            !(v[i].median_s > 0))
            continue;
        pts[n_pts++] = i;
        snprintf(key, sizeof key, "%s (%s)", v[i].method, v[i].precision);
        for (g = 0; g < n_groups && strcmp(groups[g], key) != 0; g++)
            ;
        if (g == n_groups && n_groups < 16)
            strcpy(groups[n_groups++], key);
        if (v[i].median_s < tmin)
            tmin = v[i].median_s;
        if (v[i].median_s > tmax)
            tmax = v[i].median_s;
        if (v[i].rmse < emin)
            emin = v[i].rmse;
        if (v[i].rmse > emax)
            emax = v[i].rmse;
    }
    if (n_pts == 0) {
        fprintf(stderr, "bench: %s: no sampling rows with an error for scene %s\n", csv_path, scene);
        free(v), free(pts), free(front);
        return 1;
    }
    axis_fit(&ax, tmin, tmax);
    axis_fit(&ay, emin, emax);
    ax.p0 = L, ax.p1 = R, ay.p0 = B, ay.p1 = T;
    if (!(f = fopen(svg_path, "wb"))) {
        fprintf(stderr, "bench: %s: cannot write\n", svg_path);
        free(v), free(pts), free(front);
        return 1;
    }
    fprintf(f, "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\" viewBox=\"0 0 %.0f %.0f\" "
               "font-family=\"sans-serif\" font-size=\"12\">\n", W, H, W, H);
    fprintf(f, "<rect width=\"100%%\" height=\"100%%\" fill=\"white\"/>\n");
    fprintf(f, "<text x=\"%.0f\" y=\"24\" font-size=\"15\" text-anchor=\"middle\">%s scene: render time against error "
               "(RMSE against %d spp)</text>\n", (L + R) / 2, scene, REF_SPP);
    /* grid, ticks and decade labels */
    for (k = ax.lo; k <= ax.hi + 1e-9; k++) {
        double x = axis_map(&ax, pow(10, k)), m;
        fprintf(f, "<line x1=\"%.1f\" y1=\"%.0f\" x2=\"%.1f\" y2=\"%.0f\" stroke=\"#ddd\"/>\n", x, T, x, B);
        fprintf(f, "<line x1=\"%.1f\" y1=\"%.0f\" x2=\"%.1f\" y2=\"%.0f\" stroke=\"black\"/>\n", x, B, x, B + 6);
        fprintf(f, "<text x=\"%.1f\" y=\"%.0f\" text-anchor=\"middle\">10<tspan dy=\"-5\" font-size=\"9\">%.0f</tspan>"
                   "</text>\n", x, B + 20, k);
        for (m = 2; m < 10 && k < ax.hi; m++) {
            double xm = axis_map(&ax, m * pow(10, k));
            fprintf(f, "<line x1=\"%.1f\" y1=\"%.0f\" x2=\"%.1f\" y2=\"%.0f\" stroke=\"black\"/>\n", xm, B, xm, B + 3);
        }
    }
    for (k = ay.lo; k <= ay.hi + 1e-9; k++) {
        double y = axis_map(&ay, pow(10, k)), m;
        fprintf(f, "<line x1=\"%.0f\" y1=\"%.1f\" x2=\"%.0f\" y2=\"%.1f\" stroke=\"#ddd\"/>\n", L, y, R, y);
        fprintf(f, "<line x1=\"%.0f\" y1=\"%.1f\" x2=\"%.0f\" y2=\"%.1f\" stroke=\"black\"/>\n", L - 6, y, L, y);
        fprintf(f, "<text x=\"%.0f\" y=\"%.1f\" text-anchor=\"end\">10<tspan dy=\"-5\" font-size=\"9\">%.0f</tspan>"
                   "</text>\n", L - 9, y + 4, k);
        for (m = 2; m < 10 && k < ay.hi; m++) {
            double ym = axis_map(&ay, m * pow(10, k));
            fprintf(f, "<line x1=\"%.0f\" y1=\"%.1f\" x2=\"%.0f\" y2=\"%.1f\" stroke=\"black\"/>\n", L - 3, ym, L, ym);
        }
    }
    fprintf(f, "<rect x=\"%.0f\" y=\"%.0f\" width=\"%.0f\" height=\"%.0f\" fill=\"none\" stroke=\"black\"/>\n", L, T,
            R - L, B - T);
    fprintf(f, "<text x=\"%.0f\" y=\"%.0f\" text-anchor=\"middle\">median render time [s, %s clock]</text>\n",
            (L + R) / 2, B + 45, strcmp(v[pts[0]].clock, "cpu") == 0 ? "process CPU" : "wall");
    fprintf(f, "<text transform=\"translate(24 %.0f) rotate(-90)\" text-anchor=\"middle\">RMSE (linear radiance)"
               "</text>\n", (T + B) / 2);
    /* one curve per method and precision: double solid with circles, float
     * dotted with squares */
    for (g = 0; g < n_groups; g++) {
        bool flt = strstr(groups[g], "(float)") != NULL;
        const char *color = colors[method_index(groups, g) % 8];
        fprintf(f, "<polyline fill=\"none\" stroke=\"%s\" stroke-width=\"1.8\"%s points=\"", color,
                flt ? " stroke-dasharray=\"2 3\"" : "");
        for (j = 0; j < n_pts; j++) {
            char key[40];
            const csv_rec *r = &v[pts[j]];
            snprintf(key, sizeof key, "%s (%s)", r->method, r->precision);
            if (strcmp(key, groups[g]) == 0)
                fprintf(f, "%.1f,%.1f ", axis_map(&ax, r->median_s), axis_map(&ay, r->rmse));
        }
        fprintf(f, "\"/>\n");
        for (j = 0; j < n_pts; j++) {
            char key[40];
            const csv_rec *r = &v[pts[j]];
            double x, y;
            snprintf(key, sizeof key, "%s (%s)", r->method, r->precision);
            if (strcmp(key, groups[g]) != 0)
                continue;
            x = axis_map(&ax, r->median_s), y = axis_map(&ay, r->rmse);
            if (flt)
                fprintf(f, "<rect x=\"%.1f\" y=\"%.1f\" width=\"7\" height=\"7\" fill=\"white\" stroke=\"%s\" "
                           "stroke-width=\"1.5\"><title>%s %s %s: %.4g s, rmse %.3g</title></rect>\n",
                        x - 3.5, y - 3.5, color, r->method, r->param, r->precision, r->median_s, r->rmse);
            else
                fprintf(f, "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"3.5\" fill=\"%s\"><title>%s %s %s: %.4g s, rmse %.3g"
                           "</title></circle>\n", x, y, color, r->method, r->param, r->precision, r->median_s, r->rmse);
            if (!flt)
                fprintf(f, "<text x=\"%.1f\" y=\"%.1f\" font-size=\"9\" fill=\"%s\">%s</text>\n", x + 5, y - 5, color,
                        r->param);
        }
        /* legend */
        {
            double ly = T + 10 + 20 * g;
            fprintf(f, "<line x1=\"%.0f\" y1=\"%.0f\" x2=\"%.0f\" y2=\"%.0f\" stroke=\"%s\" stroke-width=\"1.8\"%s/>\n",
                    R + 15, ly, R + 45, ly, color, flt ? " stroke-dasharray=\"2 3\"" : "");
            if (flt)
                fprintf(f, "<rect x=\"%.1f\" y=\"%.1f\" width=\"7\" height=\"7\" fill=\"white\" stroke=\"%s\"/>\n",
                        R + 26.5, ly - 3.5, color);
            else
                fprintf(f, "<circle cx=\"%.0f\" cy=\"%.0f\" r=\"3.5\" fill=\"%s\"/>\n", R + 30, ly, color);
            fprintf(f, "<text x=\"%.0f\" y=\"%.0f\">%s</text>\n", R + 52, ly + 4, groups[g]);
        }
    }
    /* Pareto front: sorted by time, each point better than every faster one */
    for (i = 0; i < n_pts; i++)
        for (j = i + 1; j < n_pts; j++)
            if (v[pts[j]].median_s < v[pts[i]].median_s ||
                (v[pts[j]].median_s == v[pts[i]].median_s && v[pts[j]].rmse < v[pts[i]].rmse)) {
                int tmp = pts[i];
                pts[i] = pts[j];
                pts[j] = tmp;
            }
    best = HUGE_VAL;
    for (i = 0; i < n_pts; i++)
        if (v[pts[i]].rmse < best) {
            best = v[pts[i]].rmse;
            front[n_front++] = pts[i];
        }
    fprintf(f, "<polyline fill=\"none\" stroke=\"black\" stroke-width=\"1.2\" stroke-dasharray=\"7 4\" points=\"");
    for (i = 0; i < n_front; i++)
        fprintf(f, "%.1f,%.1f ", axis_map(&ax, v[front[i]].median_s), axis_map(&ay, v[front[i]].rmse));
    fprintf(f, "\"/>\n");
    for (i = 0; i < n_front; i++)
        fprintf(f, "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"7\" fill=\"none\" stroke=\"black\"/>\n",
                axis_map(&ax, v[front[i]].median_s), axis_map(&ay, v[front[i]].rmse));
    {
        double ly = T + 10 + 20 * n_groups;
        fprintf(f, "<line x1=\"%.0f\" y1=\"%.0f\" x2=\"%.0f\" y2=\"%.0f\" stroke=\"black\" stroke-dasharray=\"7 4\"/>\n",
                R + 15, ly, R + 45, ly);
        fprintf(f, "<circle cx=\"%.0f\" cy=\"%.0f\" r=\"7\" fill=\"none\" stroke=\"black\"/>\n", R + 30, ly);
        fprintf(f, "<text x=\"%.0f\" y=\"%.0f\">Pareto front</text>\n", R + 52, ly + 4);
        fprintf(f, "<text x=\"%.0f\" y=\"%.0f\" font-size=\"10\" fill=\"#555\">%s, %dx%d</text>\n", R + 15, ly + 30,
                scene, v[pts[0]].width, v[pts[0]].height);
    }
    fprintf(f, "</svg>\n");
    free(v), free(pts), free(front);
    if (fclose(f) != 0) {
        fprintf(stderr, "bench: %s: write failed\n", svg_path);
        return 1;
    }
    return 0;
}

/* Markdown tables of every render row, by scene, and the adaptive target. */
static int report_write(const char *csv_path)
{
    csv_rec *v;
    int n = csv_read(csv_path, &v), i, j;
    char scenes[32][32];
    int n_scenes = 0;
    if (n < 0)
        return 1;
    for (i = 0; i < n; i++) {
        if (strcmp(v[i].method, "kernel") == 0)
            continue;
        for (j = 0; j < n_scenes && strcmp(scenes[j], v[i].scene) != 0; j++)
            ;
        if (j == n_scenes && n_scenes < 32)
            strcpy(scenes[n_scenes++], v[i].scene);
    }
    for (j = 0; j < n_scenes; j++) {
        table *t = table_new("precision|method|parameter|size|>runs|>cpu s|>wall s|>Mrays/s|>ns/ray|>rmse|>max err|"
                             ">diff8");
        printf("#### %s\n\n", scenes[j]);
        for (i = 0; i < n; i++) {
            const csv_rec *r = &v[i];
            char rmse[32] = "", maxe[32] = "", d8[32] = "";
            if (strcmp(r->scene, scenes[j]) != 0 || strcmp(r->method, "kernel") == 0)
                continue;
            if (r->has_err) {
                snprintf(rmse, sizeof rmse, "%.3e", r->rmse);
                snprintf(maxe, sizeof maxe, "%.3g", r->max_err);
                snprintf(d8, sizeof d8, "%ld", r->diff8);
            }
            table_add(t, "%s|%s|%s|%dx%d|%d|%.4f|%.4f|%.2f|%.1f|%s|%s|%s", r->precision, r->method, r->param, r->width,
                      r->height, r->runs, r->cpu_s, r->wall_s, r->rays_per_s * 1e-6, r->ns_per_ray, rmse, maxe, d8);
        }
        table_print(t, stdout);
        printf("\n");
        free(t);
    }
    /* Adaptive AA against 16 spp stratified on the seed scene, per precision,
     * by rmse (the target) and by diff8 */
    for (j = 0; j < 2; j++) {
        const char *prec = j ? "float" : "double";
        const csv_rec *s16 = NULL, *best = NULL, *closest = NULL, *best8 = NULL;
        for (i = 0; i < n; i++)
            if (!strcmp(v[i].scene, "seed") && !strcmp(v[i].precision, prec) && !strcmp(v[i].method, "stratified") &&
                !strcmp(v[i].param, "spp=16") && v[i].has_err)
                s16 = &v[i];
        if (!s16)
            continue;
        for (i = 0; i < n; i++) {
            const csv_rec *r = &v[i];
            if (strcmp(r->scene, "seed") || strcmp(r->precision, prec) || strncmp(r->method, "adaptive", 8) ||
                !r->has_err)
                continue;
            if (r->rmse <= s16->rmse && (!best || r->median_s < best->median_s))
                best = r;
            if (!closest || r->rmse < closest->rmse)
                closest = r;
            if (r->diff8 <= s16->diff8 && (!best8 || r->median_s < best8->median_s))
                best8 = r;
        }
        if (best)
            printf("Adaptive target (%s): 16 spp stratified has rmse %.3e in %.3f s; %s %s reaches rmse %.3e in "
                   "%.3f s = %.0f%% of that time (target <= 50%%: %s).\n\n",
                   prec, s16->rmse, s16->median_s, best->method, best->param, best->rmse, best->median_s,
                   100 * best->median_s / s16->median_s, best->median_s <= 0.5 * s16->median_s ? "met" : "not met");
        else if (closest)
            printf("Adaptive target (%s): no adaptive configuration reached the rmse of 16 spp stratified (%.3e in "
                   "%.3f s); the closest, %s %s, has %.3e (%.1f%% more) in %.3f s = %.0f%% of that time "
                   "(target <= 50%%: not met).\n\n",
                   prec, s16->rmse, s16->median_s, closest->method, closest->param, closest->rmse,
                   100 * (closest->rmse / s16->rmse - 1), closest->median_s, 100 * closest->median_s / s16->median_s);
        if (best8)
            printf("By 8-bit pixels (%s): 16 spp stratified differs from the reference in %ld pixels; %s %s in %ld, in "
                   "%.0f%% of its time.\n\n",
                   prec, s16->diff8, best8->method, best8->param, best8->diff8, 100 * best8->median_s / s16->median_s);
    }
    free(v);
    return 0;
}

/* ---- main ---- */

static unsigned sections_parse(const char *list)
{
    static const char *names[] = {"seed", "glass", "spheres", "growth", "breakeven", "cloud", "triangles", "png"};
    unsigned m = 0;
    char buf[256], *p;
    int i;
    snprintf(buf, sizeof buf, "%s", list);
    for (p = strtok(buf, ","); p; p = strtok(NULL, ",")) {
        for (i = 0; i < 8 && strcmp(p, names[i]) != 0; i++)
            ;
        if (i == 8 && strcmp(p, "all") != 0) {
            fprintf(stderr, "bench: unknown section '%s' (seed, glass, spheres, growth, breakeven, cloud, triangles, "
                            "png, all)\n", p);
            exit(2);
        }
        m |= i == 8 ? SEC_ALL : 1u << i;
    }
    return m;
}

/* ---- image files ---- */

/* One way of writing an image to a stream. */
typedef struct file_format {
    const char *name, *key;
    int kind; /* 0 PPM, 1 PNG, 2 PFM */
    rt_encoding enc;
    rt_png_depth depth;
} file_format;

static rt_status format_write(const file_format *ff, const rt_image *img, FILE *f)
{
    switch (ff->kind) {
    case 1: return rt_image_write_png_stream(img, f, ff->enc, ff->depth);
    case 2: return rt_image_write_pfm_stream(img, f);
    default: return rt_image_write_ppm_stream(img, f, ff->enc);
    }
}

/* The seed render at 640 x 480 (160 x 120 quick) written to PPM, PNG
 * (8-bit sRGB and linear, 16-bit) and PFM, each into a temporary file,
 * median of 7 writes (3 quick) by the bench's clock; the 8-bit sRGB PPM is
 * kept as BENCH_DIR/png_seed.ppm for bench.sh's pnmtopng comparison. */
static void section_png(const bench *b)
{
    static const file_format formats[] = {
        {"PPM 8-bit sRGB", "ppm", 0, RT_ENCODING_SRGB, RT_PNG_8BIT},
        {"PNG 8-bit sRGB", "png8", 1, RT_ENCODING_SRGB, RT_PNG_8BIT},
        {"PNG 8-bit linear", "png8_linear", 1, RT_ENCODING_LINEAR, RT_PNG_8BIT},
        {"PNG 16-bit linear", "png16", 1, RT_ENCODING_LINEAR, RT_PNG_16BIT},
        {"PFM", "pfm", 2, RT_ENCODING_LINEAR, RT_PNG_8BIT},
    };
    int w = b->quick ? 160 : 640, h = w * 3 / 4, runs = b->quick ? 3 : 7, i, k;
    rt_render_job job;
    rt_scene *s = scene_load("examples/scenes/seed.scene", NULL, NULL, &job);
    rt_image img;
    table *t;
    char path[600];
    FILE *keep;
    if (!s)
        return;
    job.options.width = w, job.options.height = h;
    if (rt_render(s, &job, &img, NULL) != RT_OK) {
        rt_scene_destroy(s);
        return;
    }
    t = table_new("format|>bytes|>of the PPM|>write ms|>MB/s of pixels|>write ms cpu");
    say(b, "### Image files (%s, the seed at %dx%d, median of %d writes to a temporary file, %s clock)\n\n",
        RT_REAL_NAME, w, h, runs, clock_name());
    for (k = 0; k < (int)(sizeof formats / sizeof formats[0]); k++) {
        double wall[7], cpu[7], ms;
        long bytes = 0, ppm_bytes = 3L * w * h + 15;
        char key[64];
        for (i = 0; i < runs; i++) {
            FILE *f = tmpfile();
            double w0 = wall_s(), c0 = cpu_s();
            rt_status st = f ? format_write(&formats[k], &img, f) : RT_ERR_IO;
            if (st == RT_OK && fflush(f) != 0)
                st = RT_ERR_IO;
            wall[i] = wall_s() - w0, cpu[i] = cpu_s() - c0;
            bytes = f ? ftell(f) : 0;
            if (f)
                fclose(f);
            if (st != RT_OK) {
                fprintf(stderr, "bench: writing %s: %s\n", formats[k].name, rt_status_string(st));
                break;
            }
        }
        if (i < runs)
            continue;
        ms = 1000 * clock_pick(median(wall, runs), median(cpu, runs));
        table_add(t, "%s|%ld|%.3f|%.2f|%.0f|%.2f", formats[k].name, bytes, (double)bytes / (double)ppm_bytes, ms,
                  3.0 * w * h / 1e6 / (ms / 1000), 1000 * median(cpu, runs));
        snprintf(key, sizeof key, "file_%s_bytes", formats[k].key);
        kv(b, key, (double)bytes);
        snprintf(key, sizeof key, "file_%s_ms", formats[k].key);
        kv(b, key, ms);
    }
    table_emit(b, t);
    snprintf(path, sizeof path, "%s/png_seed.ppm", b->out_dir);
    if ((keep = fopen(path, "wb")) != NULL) {
        if (rt_image_write_ppm_stream(&img, keep, RT_ENCODING_SRGB) != RT_OK)
            fprintf(stderr, "bench: %s: write failed\n", path);
        fclose(keep);
    }
    rt_image_free(&img);
    rt_scene_destroy(s);
}

static void section_begin(double lap[2])
{
    lap[0] = wall_s();
    lap[1] = cpu_s();
}

/* Reports the time since the last lap (if the section did anything) and
 * starts the next. */
static void section_end(const bench *b, double lap[2], const char *name)
{
    double w = wall_s() - lap[0], c = cpu_s() - lap[1];
    char key[64];
    if (w > 0.01) {
        progress("  [%s %s: %.1f s wall, %.1f s cpu]\n", RT_REAL_NAME, name, w, c);
        snprintf(key, sizeof key, "section_%s_wall", name);
        kv(b, key, w);
        snprintf(key, sizeof key, "section_%s_cpu", name);
        kv(b, key, c);
    }
    section_begin(lap);
}

static FILE *open_out(const bench *b, const char *ext)
{
    char path[600];
    FILE *f;
    snprintf(path, sizeof path, "%s/bench_%s.%s", b->out_dir, RT_REAL_NAME, ext);
    if (!(f = fopen(path, "wb")))
        fprintf(stderr, "bench: %s: cannot write (does %s exist?)\n", path, b->out_dir);
    return f;
}

static int refs_only(const bench *b, int k, int m)
{
    scene_def defs[16];
    int n = scene_defs(b, defs, 16), i;
    for (i = 0; i < n; i++) {
        uint32_t hash = 0;
        rt_render_job file_job;
        rt_scene *s;
        rt_image ref;
        char path[700];
        if (i % m != k)
            continue;
        if (!(s = scene_load(defs[i].path, NULL, &hash, &file_job)))
            continue;
        reference_path(b, &defs[i], hash, "", path, sizeof path);
        if (strcmp(RT_REAL_NAME, "double") == 0 &&
            (reference_read(path, &defs[i], s, &file_job, true, &ref) ||
             reference_render(b, &defs[i], s, &file_job, path, &ref)))
            rt_image_free(&ref);
        rt_scene_destroy(s);
    }
    return 0;
}

int main(int argc, char **argv)
{
    bench b;
    int i, refs_k = -1, refs_m = 0;
    double t0 = wall_s();
    scene_def defs[16];
    int n_defs;
    double lap[2];
    memset(&b, 0, sizeof b);
    b.out_dir = "build/bench";
    b.shared_dir = "../shared/bench";
    b.sections = SEC_ALL;
    b.cloud_max = 1000000;
    b.model = "/usr/share/assimp/models/OBJ/WusonOBJ.obj";
    if (argc >= 4 && strcmp(argv[1], "--chart") == 0)
        return chart_write(argv[2], argv[3], argc > 4 ? argv[4] : "seed");
    if (argc >= 3 && strcmp(argv[1], "--report") == 0)
        return report_write(argv[2]);
    for (i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--quick"))
            b.quick = true;
        else if (!strcmp(argv[i], "--out") && i + 1 < argc)
            b.out_dir = argv[++i];
        else if (!strcmp(argv[i], "--shared") && i + 1 < argc)
            b.shared_dir = argv[++i];
        else if (!strcmp(argv[i], "--sections") && i + 1 < argc)
            b.sections = sections_parse(argv[++i]);
        else if (!strcmp(argv[i], "--clock") && i + 1 < argc && (!strcmp(argv[i + 1], "cpu") || !strcmp(argv[i + 1], "wall")))
            clock_is_cpu = !strcmp(argv[++i], "cpu");
        else if (!strcmp(argv[i], "--model") && i + 1 < argc)
            b.model = argv[++i];
        else if (!strcmp(argv[i], "--cloud-max") && i + 1 < argc)
            b.cloud_max = (size_t)atof(argv[++i]);
        else if (!strcmp(argv[i], "--refs-only") && i + 1 < argc && sscanf(argv[i + 1], "%d/%d", &refs_k, &refs_m) == 2 &&
                 refs_m > 0 && refs_k >= 0 && refs_k < refs_m)
            i++;
        else {
            fprintf(stderr, "usage: bench [--quick] [--out DIR] [--shared DIR] [--sections LIST] [--cloud-max N]\n"
                            "             [--clock cpu|wall] [--model FILE]\n"
                            "       bench --refs-only K/M [--quick] [--out DIR] [--shared DIR]\n"
                            "       bench --chart CSV SVG [SCENE]\n"
                            "       bench --report CSV\n");
            return 2;
        }
    }
    if (b.quick)
        kernel_sample_s = 0.02;
    if (refs_m > 0)
        return refs_only(&b, refs_k, refs_m);
    b.csv = open_out(&b, "csv");
    b.md = open_out(&b, "md");
    b.kv = open_out(&b, "kv");
    if (b.csv)
        fputs(CSV_HEADER, b.csv);
    kv(&b, "accel_bvh_min", RT_ACCEL_BVH_MIN);
    kv(&b, "default_cutoff", (double)RT_DEFAULT_CUTOFF);
    printf("== raytrace bench: %s build, %s mode, %s clock (RT_DEFAULT_CUTOFF %g, RT_ACCEL_BVH_MIN %d) ==\n\n",
           RT_REAL_NAME, b.quick ? "quick" : "full", clock_name(), (double)RT_DEFAULT_CUTOFF, RT_ACCEL_BVH_MIN);
    n_defs = scene_defs(&b, defs, 16);
    if ((b.sections & SEC_SPHERES) && !shared_present(&b))
        say(&b, "(note: %s is absent: the N-spheres scenes are skipped)\n\n", b.shared_dir);
    for (i = 0; i < n_defs; i++)
        if (defs[i].n == 0) {
            section_begin(lap);
            sweep_scene(&b, &defs[i]);
            section_end(&b, lap, defs[i].name);
        }
    section_begin(lap);
    if (b.sections & SEC_SPHERES)
        section_spheres(&b, defs, n_defs);
    section_end(&b, lap, "spheres");
    if (b.sections & SEC_GROWTH)
        section_growth(&b);
    section_end(&b, lap, "growth");
    if (b.sections & SEC_BREAKEVEN)
        section_breakeven(&b);
    section_end(&b, lap, "breakeven");
    if (b.sections & SEC_CLOUD)
        section_cloud(&b);
    section_end(&b, lap, "cloud");
    if (b.sections & SEC_TRIANGLES)
        section_triangles(&b);
    section_end(&b, lap, "triangles");
    if (b.sections & SEC_PNG)
        section_png(&b);
    section_end(&b, lap, "png");
    kv(&b, "bench_seconds", wall_s() - t0);
    printf("(%s bench: %.1f s)\n", RT_REAL_NAME, wall_s() - t0);
    if (b.csv && fclose(b.csv) != 0)
        fprintf(stderr, "bench: writing the CSV failed\n");
    if (b.md)
        fclose(b.md);
    if (b.kv)
        fclose(b.kv);
    return 0;
}
