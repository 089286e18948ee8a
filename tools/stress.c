/* stress: the numerical stability of libraytrace, measured (`make stress`,
 * and a reduced set inside `make test`).
 *
 * With fixed seeds (printed, or --seed N), random rays are fired at spheres
 * and capped cylinders of radius 1e-6 ... 1e6 (log-uniform) from up to 1e7
 * radii away, including grazing, tangent, axis-parallel, perpendicular,
 * inside-origin and denormal cases, and six things are measured, each as
 * rows of one table, per shape and for this build's precision:
 *  1. the error in ulps of rt_sphere_roots / rt_cylinder_roots against the
 *     roots of the same rt_real inputs computed in long double;
 *  2. self-intersections of rays spawned with rt_ray_spawn;
 *  3. misses of rays aimed at a surface from just outside it;
 *  4. non-finite radiance from rt_trace, degenerate rays included;
 *  5. scale invariance of the seed scene, scaled 1e-4 ... 1e6 and translated;
 *  6. watertightness: rays from inside closed triangle meshes at their
 *     edges and vertices, at scales 1e-4 ... 1e6 and offsets up to 1e5
 *     sizes, and the rays spawned from their exits.
 * Every bound is derived from RT_REAL_EPSILON (or is exactly 0) and prints
 * PASS or FAIL; the exit status is non-zero if any bound is broken, and the
 * output ends with "N passed, M failed" (check.h). Failing cases are printed
 * with their inputs in hexadecimal so they can be replayed.
 *
 * Usage: stress [--full] [--seed N]   (run from the repository root: the
 * scale test loads examples/scenes/seed.scene) */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include "check.h" /* tests/check.h */
#include "raytrace.h"

#ifdef RT_REAL_FLOAT
#define REAL_MANT_DIG FLT_MANT_DIG
#define REAL_MIN_EXP FLT_MIN_EXP
#else
#define REAL_MANT_DIG DBL_MANT_DIG
#define REAL_MIN_EXP DBL_MIN_EXP
#endif

#define EPS ((long double)RT_REAL_EPSILON)
#define SEED_SCENE "examples/scenes/seed.scene"

typedef long double ld;

/* ---- configuration ---- */

typedef struct config {
    bool full;
    uint64_t seed;
    long roots;     /* rays per root case and shape */
    long spawn;     /* shapes per kind for the spawn test (8 hits each) */
    long miss;      /* aimed rays per kind */
    long radiance;  /* rays into the seed scene per Fresnel mode */
    int scenes;     /* random scenes */
    long scene_rays; /* rays per random scene and Fresnel mode */
    long mesh_rays;  /* rays per closed mesh, scale and offset */
    int width, height;
} config;

/* ---- random numbers: splitmix64 ---- */

typedef struct rng {
    uint64_t s;
} rng;

static uint64_t rng_next(rng *g)
{
    uint64_t z = (g->s += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

static double rng_u(rng *g) /* [0, 1) */
{
    return (double)(rng_next(g) >> 11) * 0x1p-53;
}

static double rng_range(rng *g, double lo, double hi)
{
    return lo + (hi - lo) * rng_u(g);
}

static double rng_exp10(rng *g, double lo, double hi) /* log-uniform in [10^lo, 10^hi) */
{
    return pow(10.0, rng_range(g, lo, hi));
}

static double rng_sign(rng *g)
{
    return (rng_next(g) >> 63) ? -1.0 : 1.0;
}

static int rng_int(rng *g, int n) /* [0, n) */
{
    return (int)(rng_u(g) * n);
}

/* ---- long double vectors, for references ---- */

typedef struct lv {
    ld x, y, z;
} lv;

static lv lv_make(ld x, ld y, ld z)
{
    lv v;
    v.x = x;
    v.y = y;
    v.z = z;
    return v;
}

static lv lv_of(rt_vec3 v) { return lv_make(v.x, v.y, v.z); }
static rt_vec3 lv_round(lv v) { return rt_vec3_make((rt_real)v.x, (rt_real)v.y, (rt_real)v.z); }
static lv lv_add(lv a, lv b) { return lv_make(a.x + b.x, a.y + b.y, a.z + b.z); }
static lv lv_sub(lv a, lv b) { return lv_make(a.x - b.x, a.y - b.y, a.z - b.z); }
static lv lv_scale(lv a, ld s) { return lv_make(a.x * s, a.y * s, a.z * s); }
static lv lv_axpy(lv a, lv b, ld s) { return lv_make(a.x + b.x * s, a.y + b.y * s, a.z + b.z * s); }
static ld lv_dot(lv a, lv b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
static ld lv_len(lv a) { return sqrtl(lv_dot(a, a)); }
static ld lv_max_abs(lv a) { return fmaxl(fabsl(a.x), fmaxl(fabsl(a.y), fabsl(a.z))); }

static lv lv_cross(lv a, lv b)
{
    return lv_make(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
}

static lv lv_unit(lv a)
{
    ld l = lv_len(a);
    return l > 0 ? lv_scale(a, 1 / l) : a;
}

static lv rand_unit(rng *g)
{
    ld z = 2 * rng_u(g) - 1, phi = 2 * 3.14159265358979323846L * rng_u(g), s = sqrtl(1 - z * z);
    return lv_make(s * cosl(phi), s * sinl(phi), z);
}

/* A random unit vector perpendicular to n. */
static lv rand_perp(rng *g, lv n)
{
    lv h = fabsl(n.x) <= fabsl(n.y) && fabsl(n.x) <= fabsl(n.z) ? lv_make(1, 0, 0)
         : fabsl(n.y) <= fabsl(n.z)                             ? lv_make(0, 1, 0)
                                                                 : lv_make(0, 0, 1);
    lv u = lv_unit(lv_cross(n, h)), v = lv_unit(lv_cross(n, u));
    ld phi = 2 * 3.14159265358979323846L * rng_u(g);
    return lv_add(lv_scale(u, cosl(phi)), lv_scale(v, sinl(phi)));
}

/* The unit of least precision of rt_real at x (subnormal spacing below the
 * normal range). */
static ld ulp_of(ld x)
{
    int e;
    if (x == 0)
        return ldexpl(1, REAL_MIN_EXP - REAL_MANT_DIG);
    (void)frexpl(fabsl(x), &e);
    e -= REAL_MANT_DIG;
    if (e < REAL_MIN_EXP - REAL_MANT_DIG)
        e = REAL_MIN_EXP - REAL_MANT_DIG;
    return ldexpl(1, e);
}

/* ---- the table ---- */

enum { ROW_BOUND, ROW_INFO, ROW_SKIP };

static void table_header(void)
{
    printf("\n%-52s %-9s %10s %12s %11s  %s\n", "measurement", "shape", "samples", "value", "bound",
           "result");
}

/* One measurement. ROW_BOUND passes if value <= bound (NaN fails); ROW_SKIP
 * is a bound that cannot be checked on this platform and counts as passed. */
static void row(const char *what, const char *shape, long samples, double value, double bound, int mode)
{
    char bound_text[32] = "-";
    const char *verdict = "info";
    if (mode != ROW_INFO)
        snprintf(bound_text, sizeof bound_text, "%.4g", bound);
    if (mode == ROW_BOUND) {
        bool ok = value <= bound;
        verdict = ok ? "PASS" : "FAIL";
        check_current = what;
        check_failures_in_test = !ok;
        if (ok)
            check_tests_passed++;
        else
            check_tests_failed++;
    } else if (mode == ROW_SKIP) {
        verdict = "skip";
        check_tests_passed++;
    }
    printf("%-52s %-9s %10ld %12.4g %11s  %s\n", what, shape, samples, value, bound_text, verdict);
}

/* Failing cases print their inputs, a limited number per kind of failure. */
static int examples_left[16];
enum { EX_ROOTS, EX_PARALLEL, EX_SPAWN_OUT, EX_SPAWN_IN, EX_SPAWN_SIDE, EX_ERROR_BOUND,
       EX_PATH, EX_MISS, EX_NONFINITE, EX_COUNT };

static bool example_wanted(int kind)
{
    return examples_left[kind]-- > 0;
}

static void print_vec(const char *name, rt_vec3 v)
{
    printf(" %s=(%a, %a, %a)", name, (double)v.x, (double)v.y, (double)v.z);
}

/* ---- shapes and their exact geometry ---- */

enum { K_SPHERE, K_CYLINDER, K_PLANE, K_COUNT };
static const char *const kind_name[K_COUNT] = { "sphere", "cylinder", "plane" };
enum { FACE_SIDE = 0, FACE_BASE = 1, FACE_TOP = 2 };

typedef struct shape {
    int kind;
    rt_sphere s;
    rt_cylinder c;
    rt_plane p;
    ld scale;       /* size of the shape (radius, max(radius, height), or a plane's) */
    rt_scene *scene; /* a scene holding just this shape, or NULL */
} shape;

static void print_shape(const shape *sh)
{
    if (sh->kind == K_SPHERE) {
        print_vec("center", sh->s.center);
        printf(" radius=%a", (double)sh->s.radius);
    } else if (sh->kind == K_CYLINDER) {
        print_vec("base", sh->c.base);
        print_vec("axis", sh->c.axis);
        printf(" radius=%a height=%a", (double)sh->c.radius, (double)sh->c.height);
    } else {
        print_vec("point", sh->p.point);
        print_vec("normal", sh->p.normal);
    }
}

static void print_ray(rt_ray r)
{
    print_vec("origin", r.origin);
    print_vec("dir", r.direction);
}

static rt_real rand_radius(rng *g)
{
    return (rt_real)rng_exp10(g, -6, 6);
}

/* Where a shape of size r sits: at the world origin for a quarter of them,
 * else with coordinates of 1e-2 r ... 1e3 r. */
static rt_vec3 rand_centre(rng *g, ld r)
{
    if (rng_u(g) < 0.25)
        return rt_vec3_splat(0);
    return lv_round(lv_make(rng_sign(g) * r * rng_exp10(g, -2, 3), rng_sign(g) * r * rng_exp10(g, -2, 3),
                            rng_sign(g) * r * rng_exp10(g, -2, 3)));
}

/* A third along a coordinate axis (exactly unit), a third within 1e-9 ...
 * 1e-1 rad of one, a third random; a tenth of the random ones are off unit
 * length by up to 7.5 eps, as rt_cylinder_check allows (8 eps). */
static rt_vec3 rand_axis(rng *g)
{
    int kind = rng_int(g, 3);
    lv e = lv_make(0, 0, 0);
    if (kind == 2)
        return lv_round(lv_scale(rand_unit(g), rng_u(g) < 0.1 ? 1 + rng_range(g, -7.5, 7.5) * EPS : 1));
    if (rng_u(g) < 1.0 / 3)
        e.x = rng_sign(g);
    else if (rng_u(g) < 0.5)
        e.y = rng_sign(g);
    else
        e.z = rng_sign(g);
    if (kind == 1)
        e = lv_unit(lv_axpy(e, rand_perp(g, e), rng_exp10(g, -9, -1)));
    return lv_round(e);
}

static rt_sphere rand_sphere(rng *g)
{
    rt_sphere s;
    s.radius = rand_radius(g);
    s.center = rand_centre(g, s.radius);
    s.material = 0;
    return s;
}

static rt_cylinder rand_cylinder(rng *g)
{
    rt_cylinder c;
    do {
        c.radius = rand_radius(g);
        c.height = (rt_real)(c.radius * rng_exp10(g, -2, 3));
        c.base = rand_centre(g, c.radius);
        c.axis = rand_axis(g);
        c.material = 0;
    } while (rt_cylinder_check(&c) != RT_OK);
    return c;
}

static rt_plane rand_plane(rng *g, ld *scale)
{
    rt_plane p;
    *scale = rng_exp10(g, -6, 6);
    p.normal = rand_axis(g);
    p.point = rand_centre(g, *scale);
    p.material = 0;
    return p;
}

/* The cylinder's axial parameter s of v (v = s axis + across), exactly for
 * the stored, nearly unit axis, and the part across. */
static ld cyl_axial(const rt_cylinder *c, lv v)
{
    lv a = lv_of(c->axis);
    return lv_dot(v, a) / lv_dot(a, a);
}

static lv cyl_across(const rt_cylinder *c, lv v)
{
    return lv_axpy(v, lv_of(c->axis), -cyl_axial(c, v));
}

/* Roots of |f + t d|^2 = r^2 with the stable formulation of shape.c, in long
 * double; *p receives the distance of the line from the centre. */
static int ld_quadric(lv f, lv d, ld r, ld t[2], ld *p)
{
    ld a = lv_dot(d, d), b = -lv_dot(f, d), disc, c, q;
    lv l = a > 0 ? lv_axpy(f, d, b / a) : f;
    *p = lv_len(l);
    disc = r * r - lv_dot(l, l);
    if (!(a > 0) || !(disc >= 0))
        return 0;
    c = lv_dot(f, f) - r * r;
    q = b + copysignl(sqrtl(a * disc), b);
    if (q == 0) {
        t[0] = t[1] = 0;
        return 2;
    }
    t[0] = c / q;
    t[1] = q / a;
    if (t[0] > t[1]) {
        ld tmp = t[0];
        t[0] = t[1];
        t[1] = tmp;
    }
    return 2;
}

/* The interval (lo, hi) of t where the ray is inside the solid (a plane's is
 * the half-space behind its normal); false if it never is. */
static bool ref_interval(const shape *sh, rt_ray r, ld *lo, ld *hi)
{
    lv o = lv_of(r.origin), d = lv_of(r.direction);
    ld t[2], p;
    if (sh->kind == K_SPHERE) {
        if (!ld_quadric(lv_sub(o, lv_of(sh->s.center)), d, sh->s.radius, t, &p))
            return false;
        *lo = t[0];
        *hi = t[1];
    } else if (sh->kind == K_CYLINDER) {
        const rt_cylinder *c = &sh->c;
        lv f = lv_sub(o, lv_of(c->base)), fp = cyl_across(c, f), dp = cyl_across(c, d);
        ld fa = cyl_axial(c, f), da = cyl_axial(c, d), R = c->radius, H = c->height;
        *lo = -HUGE_VALL;
        *hi = HUGE_VALL;
        if (lv_dot(dp, dp) == 0) {
            if (!(lv_dot(fp, fp) < R * R))
                return false;
        } else {
            if (!ld_quadric(fp, dp, R, t, &p))
                return false;
            *lo = t[0];
            *hi = t[1];
        }
        if (da == 0) {
            if (!(fa > 0 && fa < H))
                return false;
        } else {
            ld c0 = -fa / da, c1 = (H - fa) / da;
            *lo = fmaxl(*lo, fminl(c0, c1));
            *hi = fminl(*hi, fmaxl(c0, c1));
        }
    } else {
        lv n = lv_of(sh->p.normal);
        ld g0 = lv_dot(lv_sub(o, lv_of(sh->p.point)), n), gd = lv_dot(d, n);
        if (gd == 0) {
            *lo = -HUGE_VALL;
            *hi = g0 < 0 ? HUGE_VALL : -HUGE_VALL;
        } else if (gd > 0) {
            *lo = -HUGE_VALL;
            *hi = -g0 / gd;
        } else {
            *lo = -g0 / gd;
            *hi = HUGE_VALL;
        }
    }
    return *lo < *hi;
}

/* Signed distance of x from one face's surface, positive on its outer side. */
static ld face_distance(const shape *sh, int face, lv x)
{
    if (sh->kind == K_SPHERE)
        return lv_len(lv_sub(x, lv_of(sh->s.center))) - sh->s.radius;
    if (sh->kind == K_PLANE)
        return lv_dot(lv_sub(x, lv_of(sh->p.point)), lv_unit(lv_of(sh->p.normal)));
    {
        const rt_cylinder *c = &sh->c;
        lv f = lv_sub(x, lv_of(c->base));
        ld alen = lv_len(lv_of(c->axis)), s = cyl_axial(c, f);
        if (face == FACE_SIDE)
            return lv_len(cyl_across(c, f)) - c->radius;
        return face == FACE_TOP ? (s - c->height) * alen : -s * alen;
    }
}

/* How deep x is inside the solid: positive inside. */
static ld solid_depth(const shape *sh, lv x)
{
    ld d = -face_distance(sh, FACE_SIDE, x);
    if (sh->kind == K_CYLINDER)
        d = fminl(d, fminl(-face_distance(sh, FACE_BASE, x), -face_distance(sh, FACE_TOP, x)));
    return d;
}

/* The exact outward unit normal of a face at x. */
static lv face_normal(const shape *sh, int face, lv x)
{
    if (sh->kind == K_SPHERE)
        return lv_unit(lv_sub(x, lv_of(sh->s.center)));
    if (sh->kind == K_PLANE)
        return lv_unit(lv_of(sh->p.normal));
    if (face == FACE_SIDE)
        return lv_unit(cyl_across(&sh->c, lv_sub(x, lv_of(sh->c.base))));
    return lv_scale(lv_unit(lv_of(sh->c.axis)), face == FACE_TOP ? 1 : -1);
}

static bool vec3_same(rt_vec3 a, rt_vec3 b)
{
    return memcmp(&a, &b, sizeof a) == 0;
}

/* Which face a hit is on: the cylinder's caps have the axis as normal. */
static int hit_face(const shape *sh, const rt_hit *h)
{
    if (sh->kind != K_CYLINDER)
        return FACE_SIDE;
    if (vec3_same(h->normal, sh->c.axis))
        return FACE_TOP;
    if (vec3_same(h->normal, rt_vec3_neg(sh->c.axis)))
        return FACE_BASE;
    return FACE_SIDE;
}

/* Puts the shape into a scene of its own (flat loop or hierarchy) and takes
 * the scene's stored copy, which rt_scene_add_* may have normalised, as the
 * shape both query paths use. */
static bool shape_make_scene(shape *sh, rt_accel accel)
{
    rt_material m = rt_material_rough(rt_vec3_splat((rt_real)0.5), rt_vec3_splat(0), 1);
    rt_status st;
    size_t n;
    if (rt_scene_create(&sh->scene, NULL) != RT_OK)
        return false;
    st = rt_scene_add_material(sh->scene, &m, NULL);
    if (st == RT_OK)
        st = sh->kind == K_SPHERE   ? rt_scene_add_sphere(sh->scene, sh->s)
           : sh->kind == K_CYLINDER ? rt_scene_add_cylinder(sh->scene, sh->c)
                                    : rt_scene_add_plane(sh->scene, sh->p);
    rt_scene_set_accel(sh->scene, accel);
    if (st == RT_OK)
        st = rt_scene_commit(sh->scene);
    if (st != RT_OK) {
        rt_scene_destroy(sh->scene);
        sh->scene = NULL;
        return false;
    }
    if (sh->kind == K_SPHERE)
        sh->s = rt_scene_spheres(sh->scene, &n)[0];
    else if (sh->kind == K_CYLINDER)
        sh->c = rt_scene_cylinders(sh->scene, &n)[0];
    else
        sh->p = rt_scene_planes(sh->scene, &n)[0];
    return true;
}

static void shape_random(rng *g, int kind, shape *sh, rt_accel accel)
{
    do {
        memset(sh, 0, sizeof *sh);
        sh->kind = kind;
        if (kind == K_SPHERE) {
            sh->s = rand_sphere(g);
            sh->scale = sh->s.radius;
        } else if (kind == K_CYLINDER) {
            sh->c = rand_cylinder(g);
            sh->scale = fmaxl(sh->c.radius, sh->c.height);
        } else {
            sh->p = rand_plane(g, &sh->scale);
        }
    } while (!shape_make_scene(sh, accel));
}

/* Path 0: the shape's own rt_*_intersect; path 1: rt_scene_intersect. */
static bool shape_hit(const shape *sh, int path, rt_ray r, rt_hit *h)
{
    if (path == 1)
        return rt_scene_intersect(sh->scene, r, 0, RT_INFINITY, h);
    if (sh->kind == K_SPHERE)
        return rt_sphere_intersect(&sh->s, r, 0, RT_INFINITY, h);
    if (sh->kind == K_CYLINDER)
        return rt_cylinder_intersect(&sh->c, r, 0, RT_INFINITY, h);
    return rt_plane_intersect(&sh->p, r, 0, RT_INFINITY, h);
}

/* rt_ray_spawn's offset along the normal: the hit's per-coordinate error
 * bound projected on the normal, sum |n_i| error_i. */
static ld spawn_offset(const rt_hit *h)
{
    rt_real d = rt_real_fabs(h->normal.x) * h->error.x + rt_real_fabs(h->normal.y) * h->error.y +
                rt_real_fabs(h->normal.z) * h->error.z;
    return d;
}

/* ---- 1. root accuracy ---- */

enum { C_GENERAL, C_GRAZING, C_TANGENT, C_INSIDE, C_DENORMAL, C_DIRSCALE, C_PARALLEL, C_PERP, C_COUNT };
static const char *const case_name[C_COUNT] = { "general", "grazing", "tangent", "inside origin",
                                                "denormal", "dir 2^k", "axis-parallel", "perpendicular" };

/* Direction lengths 2^k, |k| <= DIR_SCALE_EXP: as far as |d|^2 r^2 stays
 * within the normal range for every radius and distance used. */
#ifdef RT_REAL_FLOAT
#define DIR_SCALE_EXP 32
#else
#define DIR_SCALE_EXP 400
#endif

/* Well-conditioned rays: the line passes within WC_IMPACT r of the centre or
 * axis, the origin is at least WC_CLEARANCE r from the (side) surface, and
 * for cylinders the ray makes an angle of at least asin(WC_SIN) with the
 * axis and the origin lies at most WC_AXIAL times its distance from the axis
 * (or r) along it. The roots' condition number is then a small constant;
 * outside these, the error grows like 1/sqrt(r - p), 1/sin, or the ratio. */
#define WC_IMPACT 0.9L
#define WC_CLEARANCE 0.1L
#define WC_SIN 0.1L
#define WC_AXIAL 10.0L

/* 16 sub-bins per octave of ulp error, from 2^-16 up. */
#define HIST_PER_OCTAVE 16
#define HIST_LO (-16)
#define HIST_BINS (HIST_PER_OCTAVE * 160 + 1)

typedef struct ulp_hist {
    long n;
    double max;
    long bin[HIST_BINS];
} ulp_hist;

static void hist_add(ulp_hist *h, double e)
{
    int b = 0;
    if (!(e <= ldexp(1, HIST_LO))) {
        double l = (log2(e) - HIST_LO) * HIST_PER_OCTAVE;
        b = !(l < HIST_BINS - 2) ? HIST_BINS - 1 : 1 + (int)l;
    }
    h->bin[b]++;
    h->n++;
    if (!(e <= h->max))
        h->max = e == e ? e : HUGE_VAL;
}

/* An upper bound on the q-quantile: the upper edge of its bin (within 4.4%),
 * never above the maximum. */
static double hist_quantile(const ulp_hist *h, double q)
{
    long need = (long)ceil(q * (double)h->n), acc = 0;
    int b;
    for (b = 0; b < HIST_BINS - 1; b++) {
        acc += h->bin[b];
        if (acc >= need && acc > 0) {
            double edge = ldexp(1, HIST_LO) * pow(2.0, (double)b / HIST_PER_OCTAVE);
            return edge < h->max ? edge : h->max;
        }
    }
    return h->max;
}

typedef struct root_stats {
    long rays, wc_rays;
    ulp_hist wc, all;
    double residual; /* max of | |x(t) - centre| - r | / (eps (|f| + |t d| + r)) */
    long differ_excused, differ, parallel, nonfinite;
} root_stats;

static root_stats root_case[2][C_COUNT], root_total[2];

/* Direction length for most cases: 0.1 ... 10. */
static ld rand_dir_length(rng *g)
{
    return rng_exp10(g, -1, 1);
}

static ld rand_dir_scale(rng *g)
{
    return ldexpl(1 + rng_u(g), rng_int(g, 2 * DIR_SCALE_EXP + 1) - DIR_SCALE_EXP);
}

/* Impact parameter in radii for the aimed cases. */
static ld rand_impact(rng *g, int cs)
{
    int digits = (int)(REAL_MANT_DIG * 0.30103) + 1;
    if (cs == C_GRAZING)
        return 1 + rng_sign(g) * rng_exp10(g, -digits, -1);
    if (cs == C_TANGENT)
        return 1;
    return 1.05L * sqrtl(rng_u(g));
}

/* A coordinate that is zero, subnormal, or near the smallest normal. */
static ld rand_tiny(rng *g)
{
    ld s = rng_sign(g);
    switch (rng_int(g, 5)) {
    case 0:
        return 0;
    case 1:
        return s * ldexpl(1 + rng_u(g), REAL_MIN_EXP - REAL_MANT_DIG + rng_int(g, REAL_MANT_DIG - 1));
    case 2:
        return s * RT_REAL_MIN * (1 + 3 * rng_u(g));
    case 3:
        return s * RT_REAL_MIN;
    default:
        return s * ldexpl(1, REAL_MIN_EXP - REAL_MANT_DIG); /* the smallest subnormal */
    }
}

/* A ray along coordinate axis *k whose origin coordinates and other direction
 * components are zero, subnormal or near the smallest normal. */
static void tiny_ray(rng *g, rt_ray *r, int *k)
{
    ld o[3], d[3];
    int i;
    *k = rng_int(g, 3);
    for (i = 0; i < 3; i++) {
        o[i] = rand_tiny(g);
        d[i] = i == *k ? rng_sign(g) * (1 + rng_u(g)) : rand_tiny(g);
    }
    r->origin = lv_round(lv_make(o[0], o[1], o[2]));
    r->direction = lv_round(lv_make(d[0], d[1], d[2]));
}

static void gen_sphere_case(rng *g, int cs, rt_sphere *s, rt_ray *r)
{
    lv c, o, u;
    ld R;
    *s = rand_sphere(g);
    R = s->radius;
    c = lv_of(s->center);
    if (cs == C_INSIDE) {
        r->origin = lv_round(lv_axpy(c, rand_unit(g), 0.9L * R * cbrtl(rng_u(g))));
        r->direction = lv_round(lv_scale(rand_unit(g), rand_dir_length(g)));
    } else if (cs == C_DENORMAL) {
        /* the sphere is placed around the ray */
        int k;
        ld p = rand_impact(g, C_GENERAL) * R, D = R * rng_exp10(g, -1, 7);
        tiny_ray(g, r, &k);
        u = lv_unit(lv_of(r->direction));
        s->center = lv_round(lv_axpy(lv_axpy(lv_of(r->origin), u, D), rand_perp(g, u), p));
    } else {
        ld p = rand_impact(g, cs) * R, D = R * rng_exp10(g, 0.08, 7);
        u = rand_unit(g);
        o = lv_axpy(lv_axpy(c, rand_perp(g, u), p), u, -sqrtl(fmaxl(D * D - p * p, 0)));
        r->origin = lv_round(o);
        r->direction = lv_round(lv_scale(u, cs == C_DIRSCALE ? rand_dir_scale(g) : rand_dir_length(g)));
    }
}

/* A ray with unit direction u whose line passes at distance p from the axis,
 * crossing it at axial parameter s, from D before that point. */
static rt_ray cylinder_aim(const rt_cylinder *c, lv u, ld p, ld s, ld D, ld dir_length)
{
    lv a = lv_of(c->axis), w = lv_unit(lv_cross(a, u));
    lv q = lv_axpy(lv_axpy(lv_of(c->base), a, s), w, p);
    return rt_ray_make(lv_round(lv_axpy(q, u, -D)), lv_round(lv_scale(u, dir_length)));
}

static void gen_cylinder_case(rng *g, int cs, rt_cylinder *c, rt_ray *r)
{
    ld R, H, D;
    lv a;
    *c = rand_cylinder(g);
    R = c->radius;
    H = c->height;
    a = lv_of(c->axis);
    D = R * rng_exp10(g, 0.08, 7);
    switch (cs) {
    case C_INSIDE:
        r->origin = lv_round(lv_axpy(lv_axpy(lv_of(c->base), a, H * rng_u(g)), rand_perp(g, a),
                                     0.9L * R * sqrtl(rng_u(g))));
        r->direction = lv_round(lv_scale(rand_unit(g), rand_dir_length(g)));
        break;
    case C_PARALLEL: {
        lv e = rand_perp(g, a);
        r->origin = lv_round(lv_axpy(lv_axpy(lv_of(c->base), a, H * rng_range(g, -10, 10)), rand_perp(g, a),
                                     R * 2 * rng_u(g)));
        if (rng_int(g, 3) == 0) { /* exactly parallel: +-2^j axis */
            r->direction = rt_vec3_scale(c->axis, (rt_real)ldexp(rng_sign(g), rng_int(g, 9) - 4));
        } else {
            int digits = (int)(REAL_MANT_DIG * 0.30103) + 1;
            ld sn = rng_exp10(g, -digits, -1);
            lv u = lv_axpy(lv_scale(a, sqrtl(1 - sn * sn) * rng_sign(g)), e, sn);
            r->direction = lv_round(lv_scale(u, rand_dir_length(g)));
        }
        break;
    }
    case C_PERP:
        *r = cylinder_aim(c, rand_perp(g, a), rand_impact(g, C_GENERAL) * R, H * rng_u(g), D,
                          rand_dir_length(g));
        break;
    case C_DENORMAL: {
        /* the cylinder is placed around the ray, its axis often a coordinate
         * axis across it */
        int k;
        lv u, w, q;
        ld p = rand_impact(g, C_GENERAL) * R, s = H * rng_range(g, -0.5, 1.5);
        tiny_ray(g, r, &k);
        if (rng_u(g) < 0.5) {
            rt_real v[3] = { 0, 0, 0 };
            v[(k + 1 + rng_int(g, 2)) % 3] = (rt_real)rng_sign(g);
            c->axis = rt_vec3_make(v[0], v[1], v[2]);
            a = lv_of(c->axis);
        }
        u = lv_unit(lv_of(r->direction));
        w = lv_unit(lv_cross(a, u));
        q = lv_axpy(lv_of(r->origin), u, R * rng_exp10(g, -1, 7));
        c->base = lv_round(lv_axpy(lv_axpy(q, w, -p), a, -s));
        break;
    }
    default:
        *r = cylinder_aim(c, rand_unit(g), rand_impact(g, cs) * R, H * rng_range(g, -0.5, 1.5), D,
                          cs == C_DIRSCALE ? rand_dir_scale(g) : rand_dir_length(g));
        break;
    }
}

static void root_example(const char *what, int kind, const rt_sphere *s, const rt_cylinder *c, rt_ray r,
                         int n, const rt_real t[2], int nr, const ld tr[2])
{
    printf("  %s %s:", kind_name[kind], what);
    if (kind == K_SPHERE) {
        print_vec("center", s->center);
        printf(" radius=%a", (double)s->radius);
    } else {
        print_vec("base", c->base);
        print_vec("axis", c->axis);
        printf(" radius=%a", (double)c->radius);
    }
    print_ray(r);
    printf("\n    library %d roots", n);
    if (n == 2)
        printf(" %.17g %.17g", (double)t[0], (double)t[1]);
    printf("; reference %d", nr);
    if (nr == 2)
        printf(" %.17Lg %.17Lg", tr[0], tr[1]);
    printf("\n");
}

static void root_measure(root_stats *st, root_stats *tot, int kind, const rt_sphere *s, const rt_cylinder *c,
                         rt_ray r)
{
    rt_real t[2];
    ld tr[2], R, p, flen, fqlen, dlen, dqlen, sin_axis = 1, axial = 0;
    lv o = lv_of(r.origin), d = lv_of(r.direction), f, fq, dq;
    int n, nr, i;
    bool wc, parallel = false;
    if (kind == K_SPHERE) {
        n = rt_sphere_roots(s, r, t);
        R = s->radius;
        f = lv_sub(o, lv_of(s->center));
        fq = f;
        dq = d;
    } else {
        n = rt_cylinder_roots(c, r, t);
        R = c->radius;
        f = lv_sub(o, lv_of(c->base));
        fq = cyl_across(c, f);
        dq = cyl_across(c, d);
        axial = fabsl(cyl_axial(c, f));
        parallel = lv_dot(dq, dq) == 0;
    }
    nr = ld_quadric(fq, dq, R, tr, &p);
    flen = lv_len(f);
    fqlen = lv_len(fq);
    dlen = lv_len(d);
    dqlen = lv_len(dq);
    if (kind == K_CYLINDER)
        sin_axis = dqlen / dlen;
    wc = nr == 2 && p < WC_IMPACT * R && fabsl(fqlen - R) >= WC_CLEARANCE * R && sin_axis >= WC_SIN &&
         axial <= WC_AXIAL * fmaxl(fqlen, R);
    st->rays++;
    tot->rays++;
    if (wc) {
        st->wc_rays++;
        tot->wc_rays++;
    }
    if (n == 2 && nr == 2) {
        for (i = 0; i < 2; i++) {
            double e = (double)(fabsl(t[i] - tr[i]) / ulp_of(tr[i]));
            hist_add(&st->all, e);
            hist_add(&tot->all, e);
            if (wc) {
                hist_add(&st->wc, e);
                hist_add(&tot->wc, e);
            }
        }
    } else if (n != nr) {
        /* a tangent line's hit or miss is decided by rounding: within the
         * band the line's distance from the centre is uncertain by, a
         * differing count is expected; so it is for a ray parallel to the
         * axis to within rounding, whose part across the axis is noise */
        ld band = 32 * EPS * (flen * (1 + (dqlen > 0 ? dlen / dqlen : HUGE_VALL)) + R);
        if (parallel) {
            st->parallel++;
            tot->parallel++;
            if (example_wanted(EX_PARALLEL))
                root_example("ray parallel to the axis given roots", kind, s, c, r, n, t, nr, tr);
        } else if (fabsl(p - R) <= band || sin_axis <= 64 * EPS) {
            st->differ_excused++;
            tot->differ_excused++;
        } else {
            st->differ++;
            tot->differ++;
            if (example_wanted(EX_ROOTS))
                root_example("root count differs off tangency", kind, s, c, r, n, t, nr, tr);
        }
    }
    if (n == 2) {
        for (i = 0; i < 2; i++) {
            lv x;
            ld dist, res;
            if (!rt_real_is_finite(t[i])) {
                st->nonfinite++;
                tot->nonfinite++;
                if (example_wanted(EX_NONFINITE))
                    root_example("non-finite root", kind, s, c, r, n, t, nr, tr);
                continue;
            }
            x = lv_axpy(o, d, t[i]);
            dist = kind == K_SPHERE ? lv_len(lv_sub(x, lv_of(s->center)))
                                    : lv_len(cyl_across(c, lv_sub(x, lv_of(c->base))));
            res = fabsl(dist - R) / (EPS * (flen + fabsl(t[i]) * dlen + R));
            if (res > st->residual)
                st->residual = (double)res;
            if (res > tot->residual)
                tot->residual = (double)res;
        }
    }
}

/* Bounds on the root error of well-conditioned rays, in ulps of the root.
 * For spheres the small root c / q inherits the relative error of
 * c = |f|^2 - r^2, at most (|f|^2 + r^2) / |c| ~ 10 eps for an origin 0.1 r
 * off the surface, twice that with the rest of the formula: 32 ulp (measured
 * 13 in both precisions, 99.9% within 5). Cylinders add the projection
 * across the axis, amplified by 1/sin <= 10 and the axial ratio <= 10 in the
 * worst case: 128 ulp (measured 54; 99.9% within 6.5). */
#define ROOT_WC_MAX_SPHERE 32.0
#define ROOT_WC_MAX_CYLINDER 128.0
#define ROOT_WC_P999 16.0
/* A backward-stable root leaves x(t) within a few eps (|f| + |t d| + r) of
 * the surface however ill-conditioned t itself is (grazing, tangent):
 * measured 1.5, and 14 for rays a few tens of eps from axis-parallel, whose
 * part across the axis is known to only ~1/16 relative. */
#define ROOT_RESIDUAL_MAX 64.0

static void roots_run(const config *cfg, uint64_t seed, bool ld_ok)
{
    rng g;
    int kind, cs;
    long i;
    g.s = seed;
    for (kind = 0; kind < 2; kind++)
        for (cs = 0; cs < C_COUNT; cs++) {
            if (kind == K_SPHERE && (cs == C_PARALLEL || cs == C_PERP))
                continue;
            for (i = 0; i < cfg->roots; i++) {
                rt_sphere s;
                rt_cylinder c;
                rt_ray r;
                if (kind == K_SPHERE)
                    gen_sphere_case(&g, cs, &s, &r);
                else
                    gen_cylinder_case(&g, cs, &c, &r);
                root_measure(&root_case[kind][cs], &root_total[kind], kind, &s, &c, r);
            }
        }
    for (kind = 0; kind < 2; kind++) {
        const root_stats *t = &root_total[kind];
        int mode = ld_ok ? ROW_BOUND : ROW_SKIP;
        double wc_max = kind == K_SPHERE ? ROOT_WC_MAX_SPHERE : ROOT_WC_MAX_CYLINDER;
        double wc_p = ROOT_WC_P999;
        row("root error, well-conditioned: max [ulp]", kind_name[kind], t->wc.n, t->wc.max, wc_max, mode);
        row("root error, well-conditioned: p99.9 [ulp]", kind_name[kind], t->wc.n, hist_quantile(&t->wc, 0.999),
            wc_p, mode);
        row("root error, all rays: max [ulp]", kind_name[kind], t->all.n, t->all.max, 0, ROW_INFO);
        row("root error, all rays: p99.9 [ulp]", kind_name[kind], t->all.n, hist_quantile(&t->all, 0.999), 0,
            ROW_INFO);
        row("root residual, all rays: max [eps(|f|+|td|+r)]", kind_name[kind], t->all.n, t->residual,
            ROOT_RESIDUAL_MAX, ld_ok ? ROW_BOUND : ROW_SKIP);
        row("root count differs from reference, off tangency", kind_name[kind], t->rays, (double)t->differ, 0,
            ROW_BOUND);
        row("root count differs, within tangency band", kind_name[kind], t->rays, (double)t->differ_excused, 0,
            ROW_INFO);
        if (kind == K_CYLINDER)
            row("side roots for rays exactly parallel to the axis", kind_name[kind],
                root_case[kind][C_PARALLEL].rays, (double)t->parallel, 0, ROW_BOUND);
        row("non-finite roots", kind_name[kind], t->rays, (double)t->nonfinite, 0, ROW_BOUND);
    }
}

static void roots_breakdown(void)
{
    int kind, cs;
    printf("\nroot error by case [ulp]   (wc: well-conditioned; count differs: excused + not)\n");
    printf("  %-8s %-14s %9s %9s %10s %10s %10s %10s %9s\n", "shape", "case", "rays", "wc roots", "wc max",
           "all max", "all p99.9", "residual", "differs");
    for (kind = 0; kind < 2; kind++)
        for (cs = 0; cs < C_COUNT; cs++) {
            const root_stats *t = &root_case[kind][cs];
            if (t->rays == 0)
                continue;
            printf("  %-8s %-14s %9ld %9ld %10.3g %10.3g %10.3g %10.3g %4ld+%-4ld\n", kind_name[kind],
                   case_name[cs], t->rays, t->wc.n, t->wc.max, t->all.max, hist_quantile(&t->all, 0.999),
                   t->residual, t->differ_excused, t->differ + t->parallel);
        }
}

/* ---- 2. self-intersection of spawned rays ---- */

typedef struct spawn_stats {
    long hits, out_rays, out_self, in_rays, in_self, in_lost, wrong_side, error_bound, ambiguous, differs,
        queries;
    double error_used; /* max of the hit point's distance from the surface / spawn offset */
} spawn_stats;

/* A primary ray that hits the shape (from outside or, for solids, inside). */
static rt_ray spawn_primary(rng *g, const shape *sh)
{
    lv o, target;
    if (sh->kind == K_SPHERE) {
        lv c = lv_of(sh->s.center);
        ld R = sh->s.radius;
        target = lv_axpy(c, rand_unit(g), R * cbrtl(rng_u(g)));
        o = rng_u(g) < 0.3 ? lv_axpy(c, rand_unit(g), 0.95L * R * cbrtl(rng_u(g)))
                           : lv_axpy(c, rand_unit(g), R * rng_exp10(g, 0.08, 4));
    } else if (sh->kind == K_CYLINDER) {
        const rt_cylinder *c = &sh->c;
        lv a = lv_of(c->axis), b = lv_of(c->base);
        target = lv_axpy(lv_axpy(b, a, c->height * rng_u(g)), rand_perp(g, a), c->radius * sqrtl(rng_u(g)));
        if (rng_u(g) < 0.3) /* near a rim */
            target = lv_axpy(lv_axpy(b, a, rng_u(g) < 0.5 ? 0 : c->height), rand_perp(g, a),
                             c->radius * (1 - rng_exp10(g, -8, -1)));
        o = rng_u(g) < 0.3 ? lv_axpy(lv_axpy(b, a, c->height * rng_u(g)), rand_perp(g, a),
                                     0.95L * c->radius * sqrtl(rng_u(g)))
                           : lv_axpy(target, rand_unit(g), sh->scale * rng_exp10(g, 0.4, 4));
    } else {
        lv n = lv_unit(lv_of(sh->p.normal)), p0 = lv_of(sh->p.point);
        target = lv_axpy(p0, rand_perp(g, n), sh->scale * rng_u(g));
        o = lv_axpy(lv_axpy(target, rand_perp(g, n), sh->scale * rng_range(g, -10, 10)), n,
                    rng_sign(g) * sh->scale * rng_exp10(g, -3, 3));
    }
    return rt_ray_make(lv_round(o), lv_round(lv_scale(lv_unit(lv_sub(target, o)), rand_dir_length(g))));
}

/* value: the far side's t, or for a misplaced origin its distance from the
 * surface */
static void spawn_example(const char *what, const shape *sh, int path, const rt_hit *h, rt_vec3 dir,
                          rt_ray sr, bool found, const rt_hit *h2, ld value)
{
    printf("  %s %s (path %s):", kind_name[sh->kind], what, path ? "scene" : "direct");
    print_shape(sh);
    printf("\n    hit t=%a", (double)h->t);
    print_vec("point", h->point);
    print_vec("normal", h->normal);
    print_vec("error", h->error);
    printf("\n    spawn dir");
    print_vec("", dir);
    print_vec("origin", sr.origin);
    if (found)
        printf(" -> hit t=%.17g (t_far %.17Lg)", (double)h2->t, value);
    else
        printf(" -> (t_far or distance %.17Lg)", value);
    printf("\n");
}

/* Elevation above the tangent plane of the four spawned directions: random
 * outward, near-grazing outward (1e-12 ... 1e-6 rad), random inward and
 * near-grazing inward. */
static ld spawn_elevation(rng *g, int j)
{
    ld e = j % 2 == 0 ? asinl(1 - rng_u(g)) : rng_exp10(g, -12, -6);
    return j < 2 ? e : -e;
}

static void spawn_one(spawn_stats *st, const shape *sh, int path, const rt_hit *h, rt_vec3 dir)
{
    int face = hit_face(sh, h);
    lv n_true = face_normal(sh, face, lv_of(h->point));
    rt_real side_rt = rt_vec3_dot(dir, h->normal);
    ld side = lv_dot(lv_of(dir), n_true), lo = 0, hi = 0, fd;
    rt_ray sr;
    rt_hit h2;
    bool found, inside;
    /* rt_ray_spawn picks the side by the sign of dir . normal in rt_real; a
     * direction so close to the tangent plane that this differs from the
     * exact side, or that enters the solid (convex: only then), has no
     * defined answer */
    if (side == 0 || (side_rt < 0) != (side < 0)) {
        st->ambiguous++;
        return;
    }
    sr = rt_ray_spawn(h, dir);
    fd = face_distance(sh, face, lv_of(sr.origin));
    if (!(side > 0 ? fd > 0 : fd < 0)) {
        st->wrong_side++;
        if (example_wanted(EX_SPAWN_SIDE))
            spawn_example("spawned origin not beyond the surface", sh, path, h, dir, sr, false, h, fd);
    }
    inside = ref_interval(sh, sr, &lo, &hi) && hi > 0;
    found = shape_hit(sh, path, sr, &h2);
    if (sh->kind == K_PLANE && side < 0) { /* into the back side: leaving too */
        st->in_rays++;
        if (found) {
            st->in_self++;
            if (example_wanted(EX_SPAWN_IN))
                spawn_example("self-hit of a ray into the back side", sh, path, h, dir, sr, found, &h2, 0);
        }
        return;
    }
    if (side > 0) {
        if (inside && sh->kind != K_PLANE) {
            st->ambiguous++;
            return;
        }
        st->out_rays++;
        if (found) {
            st->out_self++;
            if (example_wanted(EX_SPAWN_OUT))
                spawn_example("self-hit of a leaving ray", sh, path, h, dir, sr, found, &h2, 0);
        }
        return;
    }
    st->in_rays++;
    if (!inside) {
        if (found) {
            st->in_self++;
            if (example_wanted(EX_SPAWN_IN))
                spawn_example("inward ray hit, expected none", sh, path, h, dir, sr, found, &h2, 0);
        }
    } else if (!found) {
        st->in_lost++;
        if (example_wanted(EX_SPAWN_IN))
            spawn_example("inward ray missed the far side", sh, path, h, dir, sr, found, &h2, hi);
    } else if (h2.t < 1e-3L * hi) {
        st->in_self++;
        if (example_wanted(EX_SPAWN_IN))
            spawn_example("self-hit of an inward ray", sh, path, h, dir, sr, found, &h2, hi);
    }
}

static bool hits_equal(bool fa, const rt_hit *a, bool fb, const rt_hit *b)
{
    if (fa != fb)
        return false;
    return !fa || (memcmp(&a->t, &b->t, sizeof a->t) == 0 && vec3_same(a->point, b->point) &&
                   vec3_same(a->normal, b->normal) && a->outside == b->outside);
}

static void spawn_run(const config *cfg, uint64_t seed)
{
    static spawn_stats st[K_COUNT];
    rng g;
    int kind, j, path;
    long i, k;
    g.s = seed;
    for (kind = 0; kind < K_COUNT; kind++) {
        spawn_stats *s = &st[kind];
        for (i = 0; i < cfg->spawn; i++) {
            shape sh;
            shape_random(&g, kind, &sh, i % 2 ? RT_ACCEL_BVH : RT_ACCEL_FLAT);
            for (k = 0; k < 8; k++) {
                rt_ray r = spawn_primary(&g, &sh);
                rt_hit h[2];
                bool f[2];
                rt_vec3 dirs[4];
                f[0] = shape_hit(&sh, 0, r, &h[0]);
                f[1] = shape_hit(&sh, 1, r, &h[1]);
                s->queries++;
                if (!hits_equal(f[0], &h[0], f[1], &h[1])) {
                    s->differs++;
                    if (example_wanted(EX_PATH)) {
                        printf("  %s: scene and direct hits differ:", kind_name[kind]);
                        print_shape(&sh);
                        print_ray(r);
                        printf("\n");
                    }
                }
                if (!f[0])
                    continue;
                {
                    lv n = face_normal(&sh, hit_face(&sh, &h[0]), lv_of(h[0].point));
                    for (j = 0; j < 4; j++) {
                        ld e = spawn_elevation(&g, j);
                        dirs[j] = lv_round(lv_scale(lv_axpy(lv_scale(rand_perp(&g, n), cosl(e)), n, sinl(e)),
                                                    rand_dir_length(&g)));
                    }
                }
                for (path = 0; path < 2; path++) {
                    ld fd;
                    if (!f[path])
                        continue;
                    s->hits++;
                    fd = face_distance(&sh, hit_face(&sh, &h[path]), lv_of(h[path].point));
                    if (fabsl(fd) / spawn_offset(&h[path]) > s->error_used)
                        s->error_used = (double)(fabsl(fd) / spawn_offset(&h[path]));
                    if (!(fabsl(fd) <= spawn_offset(&h[path]))) {
                        s->error_bound++;
                        if (example_wanted(EX_ERROR_BOUND)) {
                            printf("  %s: hit point %.3Lg from the surface, |n|.error %.3Lg:", kind_name[kind],
                                   fd, spawn_offset(&h[path]));
                            print_shape(&sh);
                            print_ray(r);
                            printf("\n");
                        }
                    }
                    for (j = 0; j < 4; j++)
                        spawn_one(s, &sh, path, &h[path], dirs[j]);
                }
            }
            rt_scene_destroy(sh.scene);
        }
    }
    for (kind = 0; kind < K_COUNT; kind++) {
        const spawn_stats *s = &st[kind];
        row("self-hits of leaving spawned rays (t_min = 0)", kind_name[kind], s->out_rays, (double)s->out_self, 0,
            ROW_BOUND);
        if (kind != K_PLANE) {
            row("self-hits of inward spawned rays (t < 1e-3 t_far)", kind_name[kind], s->in_rays,
                (double)s->in_self, 0, ROW_BOUND);
            row("inward spawned rays missing the far side", kind_name[kind], s->in_rays, (double)s->in_lost, 0,
                ROW_BOUND);
        } else {
            row("self-hits of spawned rays into the back side", kind_name[kind], s->in_rays,
                (double)s->in_self, 0, ROW_BOUND);
        }
        row("spawned origins not beyond the surface", kind_name[kind], s->out_rays + s->in_rays,
            (double)s->wrong_side, 0, ROW_BOUND);
        row("hit points farther than |n|.error from surface", kind_name[kind], s->hits, (double)s->error_bound,
            0, ROW_BOUND);
        row("hit point distance from surface / offset: max", kind_name[kind], s->hits, s->error_used, 0,
            ROW_INFO);
        row("scene and direct query disagree (bits)", kind_name[kind], s->queries, (double)s->differs, 0,
            ROW_BOUND);
        row("spawned rays skipped: side not defined by dir", kind_name[kind], s->ambiguous + s->out_rays + s->in_rays,
            (double)s->ambiguous, 0, ROW_INFO);
    }
}

/* ---- 3. missed intersections from just outside ---- */

/* Rays are aimed at a surface point (for cylinders a fifth of them at a rim,
 * along the edge's bisector) at angles of at least MISS_MIN_ANGLE from the
 * tangent plane, from k = 2 ... 1000 spawn offsets (|n|.hit.error) off
 * the surface, or, for a quarter of them, from up to 1e7 times the shape's
 * size away. A ray counts if its exact chord's midpoint lies at least
 * MISS_DEPTH_EPS eps (|shape|_max + |origin|_max) inside the solid, so that
 * its hit is not decided by rounding (in float, 1000 offsets is up to
 * ~3e-3 r, from where a shallow ray can pass a sphere geometrically). */
#define MISS_MIN_ANGLE 1e-3L
#define MISS_DEPTH_EPS 64

typedef struct miss_stats {
    long aimed[2], counted[2], missed[2], far_side, not_outside;
} miss_stats;

/* A point on the surface with its exact outward normal there (at a rim, the
 * bisector of the two faces' normals). */
static void miss_target(rng *g, const shape *sh, lv *point, lv *normal)
{
    if (sh->kind == K_SPHERE) {
        *normal = rand_unit(g);
        *point = lv_axpy(lv_of(sh->s.center), *normal, sh->s.radius);
    } else if (sh->kind == K_CYLINDER) {
        const rt_cylinder *c = &sh->c;
        lv a = lv_of(c->axis), e = rand_perp(g, a), b = lv_of(c->base), au = lv_unit(a);
        int face = rng_int(g, 10);
        if (face >= 4) {
            *normal = e;
            *point = lv_axpy(lv_axpy(b, a, c->height * rng_range(g, 0.02, 0.98)), e, c->radius);
        } else if (face >= 2) {
            *normal = lv_scale(au, face == 3 ? 1 : -1);
            *point = lv_axpy(lv_axpy(b, a, face == 3 ? c->height : 0), rand_perp(g, a),
                             0.98L * c->radius * sqrtl(rng_u(g)));
        } else {
            *normal = lv_unit(lv_add(e, lv_scale(au, face ? 1 : -1)));
            *point = lv_axpy(lv_axpy(b, a, face ? c->height : 0), e, c->radius);
        }
    } else {
        *normal = lv_unit(lv_of(sh->p.normal));
        *point = lv_axpy(lv_of(sh->p.point), rand_perp(g, *normal), sh->scale * rng_u(g));
    }
}

/* The magnitude the shape's hit.error scales with. */
static ld shape_magnitude(const shape *sh)
{
    if (sh->kind == K_SPHERE)
        return lv_max_abs(lv_of(sh->s.center)) + sh->s.radius;
    if (sh->kind == K_CYLINDER)
        return lv_max_abs(lv_of(sh->c.base)) + sh->c.height + sh->c.radius;
    return lv_max_abs(lv_of(sh->p.point));
}

static void miss_run(const config *cfg, uint64_t seed)
{
    static miss_stats st[K_COUNT];
    rng g;
    int kind, path;
    long i;
    g.s = seed;
    for (kind = 0; kind < K_COUNT; kind++) {
        shape sh;
        sh.scene = NULL;
        for (i = 0; i < cfg->miss; i++) {
            lv point, n, o, dir;
            rt_hit probe;
            rt_ray r;
            ld k, alpha, lo, hi;
            int far;
            if (i % 8 == 0) {
                rt_scene_destroy(sh.scene);
                shape_random(&g, kind, &sh, i % 16 ? RT_ACCEL_BVH : RT_ACCEL_FLAT);
            }
            miss_target(&g, &sh, &point, &n);
            /* the library's hit at the target, for its error bound */
            r = rt_ray_make(lv_round(lv_axpy(point, n, sh.scale * 0.25L)), lv_round(lv_scale(n, -1)));
            if (!shape_hit(&sh, 0, r, &probe))
                continue;
            far = rng_u(&g) < 0.25;
            k = rng_exp10(&g, 0.30103, 3);
            alpha = rng_range(&g, 0, 1.57079632679489661923L - MISS_MIN_ANGLE);
            dir = lv_axpy(lv_scale(n, -cosl(alpha)), rand_perp(&g, n), sinl(alpha));
            o = far ? lv_axpy(point, dir, -sh.scale * rng_exp10(&g, 0, 7))
                    : lv_axpy(lv_of(probe.point), n, k * spawn_offset(&probe));
            r = rt_ray_make(lv_round(o), lv_round(lv_scale(dir, rand_dir_length(&g))));
            st[kind].aimed[far]++;
            if (!ref_interval(&sh, r, &lo, &hi) || !(lo > 0)) {
                st[kind].not_outside++;
                continue;
            }
            if (kind != K_PLANE &&
                !(solid_depth(&sh, lv_axpy(lv_of(r.origin), lv_of(r.direction), (lo + hi) / 2)) >=
                  MISS_DEPTH_EPS * EPS * (shape_magnitude(&sh) + lv_max_abs(lv_of(r.origin)))))
                continue;
            st[kind].counted[far]++;
            for (path = 0; path < 2; path++) {
                rt_hit h;
                bool found = shape_hit(&sh, path, r, &h);
                bool near = found && (kind == K_PLANE ? fabsl(h.t - lo) <= 0.5L * lo : h.t < (lo + hi) / 2);
                if (!found)
                    st[kind].missed[far]++;
                else if (!near)
                    st[kind].far_side++;
                if (!near && example_wanted(EX_MISS)) {
                    printf("  %s: aimed ray from %s %s (path %s):", kind_name[kind], far ? "afar" : "near",
                           found ? "hit the far side" : "missed", path ? "scene" : "direct");
                    print_shape(&sh);
                    print_ray(r);
                    printf("\n    reference entry %.17Lg exit %.17Lg", lo, hi);
                    if (found)
                        printf(", library t %.17g", (double)h.t);
                    printf("\n");
                }
            }
        }
        rt_scene_destroy(sh.scene);
    }
    for (kind = 0; kind < K_COUNT; kind++) {
        const miss_stats *m = &st[kind];
        row("aimed rays from 2..1000 offsets missing the shape", kind_name[kind], 2 * m->counted[0],
            (double)m->missed[0], 0, ROW_BOUND);
        row("aimed rays from up to 1e7 sizes away missing it", kind_name[kind], 2 * m->counted[1],
            (double)m->missed[1], 0, ROW_BOUND);
        row("aimed rays hitting the far side first", kind_name[kind], 2 * (m->counted[0] + m->counted[1]),
            (double)m->far_side, 0, ROW_BOUND);
        row("aimed rays excluded: chord too shallow", kind_name[kind], m->aimed[0] + m->aimed[1],
            (double)(m->aimed[0] + m->aimed[1] - m->counted[0] - m->counted[1]), 0, ROW_INFO);
    }
}

/* ---- 4. non-finite radiance ---- */

/* A huge finite coordinate: up to a quarter of the type's range. */
static ld rand_huge(rng *g)
{
    return rng_sign(g) * (ld)RT_REAL_MAX * rng_exp10(g, -4, -0.6);
}

/* A direction that is often degenerate: zero, subnormal, huge, NaN, Inf. */
static rt_vec3 rand_degenerate_dir(rng *g)
{
    lv u = rand_unit(g);
    ld v[3];
    int i, which = rng_int(g, 3);
    v[0] = u.x;
    v[1] = u.y;
    v[2] = u.z;
    switch (rng_int(g, 12)) {
    case 0:
        return rt_vec3_splat(0);
    case 1:
        return lv_round(lv_make(rand_tiny(g), rand_tiny(g), rand_tiny(g)));
    case 2:
        for (i = 0; i < 3; i++)
            if (i != which)
                v[i] = rand_tiny(g);
        break;
    case 3:
        for (i = 0; i < 3; i++)
            v[i] = rand_huge(g);
        break;
    case 4:
        v[which] = rand_huge(g);
        v[(which + 1) % 3] = rand_tiny(g);
        break;
    case 5: {
        rt_vec3 d = lv_round(u);
        rt_real nan = (rt_real)NAN;
        if (which == 0)
            d.x = nan;
        else if (which == 1)
            d.y = nan;
        else
            d.z = nan;
        return d;
    }
    case 6: {
        rt_vec3 d = lv_round(u);
        d.x = (rt_real)rng_sign(g) * RT_INFINITY;
        if (which)
            d.z = RT_INFINITY;
        return d;
    }
    case 7:
        v[which] = 0;
        v[(which + 1) % 3] = -0.0;
        break;
    default:
        break;
    }
    return lv_round(lv_make(v[0], v[1], v[2]));
}

/* Origins inside the scene's extent, far away, at sphere centres, exactly
 * on a surface, huge, or non-finite. */
static rt_vec3 rand_origin(rng *g, const rt_scene *scene, ld extent)
{
    size_t ns;
    const rt_sphere *sp = rt_scene_spheres(scene, &ns);
    int which = rng_int(g, 20);
    if (which < 10)
        return lv_round(lv_scale(lv_make(rng_range(g, -1, 1), rng_range(g, -1, 1), rng_range(g, -1, 1)), extent));
    if (which < 13)
        return lv_round(lv_scale(rand_unit(g), 1e30L * rng_u(g)));
    if (which < 15 && ns > 0)
        return sp[rng_int(g, (int)ns)].center;
    if (which < 18) {
        rt_hit h;
        rt_ray r = rt_ray_make(lv_round(lv_scale(rand_unit(g), extent)), lv_round(rand_unit(g)));
        if (rt_scene_intersect(scene, r, 0, RT_INFINITY, &h))
            return h.point;
        return r.origin;
    }
    if (which < 19)
        return lv_round(lv_make(rand_huge(g), rand_huge(g), rand_huge(g)));
    return rt_vec3_make((rt_real)NAN, 0, RT_INFINITY);
}

typedef struct radiance_stats {
    long rays, nonfinite;
} radiance_stats;

static void radiance_trace(radiance_stats *st, const rt_scene *scene, const rt_render_options *opts, rt_ray r,
                           int depth)
{
    rt_vec3 c;
    if (rt_trace(scene, opts, r, depth, NULL, &c) != RT_OK)
        c.x = RT_INFINITY; /* a refused call counts as a failure */
    st->rays++;
    if (!rt_vec3_is_finite(c)) {
        st->nonfinite++;
        if (example_wanted(EX_NONFINITE)) {
            printf("  non-finite radiance (%g, %g, %g), depth %d, fresnel %s:", (double)c.x, (double)c.y,
                   (double)c.z, depth, opts->fresnel == RT_FRESNEL_EXACT ? "exact" : "schlick");
            print_ray(r);
            printf("\n");
        }
    }
}

static rt_material rand_material(rng *g)
{
    switch (rng_int(g, 3)) {
    case 0: {
        rt_vec3 kd = lv_round(lv_make(rng_u(g), rng_u(g), rng_u(g)));
        rt_vec3 ks = rng_u(g) < 0.3 ? rt_vec3_splat(0) : lv_round(lv_make(2 * rng_u(g), 2 * rng_u(g), rng_u(g)));
        rt_real shininess = rng_u(g) < 0.1 ? 0 : (rt_real)rng_exp10(g, 0, 4);
        if (rng_u(g) < 0.2)
            return rt_material_rough_ka(lv_round(lv_make(10 * rng_u(g), rng_u(g), 0)), kd, ks, shininess);
        return rt_material_rough(kd, ks, shininess);
    }
    case 1:
        return rt_material_reflective(lv_round(lv_make(rng_exp10(g, -2, 1), rng_exp10(g, -2, 1), rng_exp10(g, -2, 1))),
                                      lv_round(lv_make(10 * rng_u(g), 10 * rng_u(g), rng_u(g) < 0.2 ? 0 : 5 * rng_u(g))));
    default:
        return rt_material_refractive(rng_u(g) < 0.1 ? 1 : (rt_real)rng_exp10(g, -0.5, 0.7));
    }
}

/* A random scene of spheres, cylinders and planes of sizes 1e-3 ... 30 and
 * extreme materials, lit by directional and point lights (some exactly at a
 * sphere's centre or on its surface), and random options to trace it with. */
static rt_scene *random_scene(rng *g, ld *extent, rt_render_options *opts)
{
    rt_scene *s;
    int i, n, nm = 1 + rng_int(g, 6);
    *extent = rng_exp10(g, -1, 2);
    if (rt_scene_create(&s, NULL) != RT_OK)
        return NULL;
    for (i = 0; i < nm; i++) {
        rt_material m = rand_material(g);
        if (rt_scene_add_material(s, &m, NULL) != RT_OK) {
            m = rt_material_refractive((rt_real)1.5);
            rt_scene_add_material(s, &m, NULL);
        }
    }
    (void)rt_scene_set_ambient(s, lv_round(lv_make(rng_u(g), rng_u(g), rng_u(g))));
    n = 1 + rng_int(g, 12);
    for (i = 0; i < n; i++) {
        rt_sphere sp;
        sp.center = lv_round(lv_scale(lv_make(rng_range(g, -1, 1), rng_range(g, -1, 1), rng_range(g, -1, 1)), *extent));
        sp.radius = (rt_real)(*extent * rng_exp10(g, -3, 0));
        sp.material = (uint32_t)rng_int(g, nm);
        (void)rt_scene_add_sphere(s, sp);
    }
    n = rng_int(g, 4);
    for (i = 0; i < n; i++) {
        rt_cylinder c;
        c.base = lv_round(lv_scale(lv_make(rng_range(g, -1, 1), rng_range(g, -1, 1), rng_range(g, -1, 1)), *extent));
        c.axis = rand_axis(g);
        c.radius = (rt_real)(*extent * rng_exp10(g, -3, -0.5));
        c.height = (rt_real)(*extent * rng_exp10(g, -3, 0));
        c.material = (uint32_t)rng_int(g, nm);
        (void)rt_scene_add_cylinder(s, c);
    }
    n = rng_int(g, 3);
    for (i = 0; i < n; i++) {
        rt_plane p;
        p.point = lv_round(lv_scale(lv_make(0, rng_range(g, -1, 0), 0), *extent));
        p.normal = rand_axis(g);
        p.material = (uint32_t)rng_int(g, nm);
        (void)rt_scene_add_plane(s, p);
    }
    n = 1 + rng_int(g, 3);
    for (i = 0; i < n; i++) {
        rt_vec3 radiance = lv_round(lv_make(5 * rng_u(g), 5 * rng_u(g), rng_u(g) < 0.2 ? 0 : 5 * rng_u(g)));
        size_t ns;
        const rt_sphere *sp = rt_scene_spheres(s, &ns);
        int which = rng_int(g, 4);
        if (which == 0) {
            (void)rt_scene_add_light(s, rt_light_directional(lv_round(rand_unit(g)), radiance));
        } else {
            rt_vec3 pos = lv_round(lv_scale(rand_unit(g), *extent * 2 * rng_u(g)));
            if (which == 2 && ns)
                pos = sp[0].center;
            else if (which == 3 && ns)
                pos = rt_vec3_add(sp[0].center, rt_vec3_make(sp[0].radius, 0, 0));
            (void)rt_scene_add_light(s, rt_light_point(pos, rt_vec3_scale(radiance, (rt_real)(*extent * *extent))));
        }
    }
    rt_render_options_default(opts);
    opts->max_depth = rng_int(g, 13);
    opts->cutoff = rng_u(g) < 0.5 ? 0 : (rt_real)1e-3;
    if (rt_scene_commit(s) != RT_OK) {
        rt_scene_destroy(s);
        return NULL;
    }
    return s;
}

/* True if origin + t direction, exactly, is within the range of rt_real:
 * a hit beyond it (a huge direction) cannot have a finite point. */
static bool point_representable(rt_ray r, rt_real t)
{
    lv x = lv_axpy(lv_of(r.origin), lv_of(r.direction), t);
    return lv_max_abs(x) < (ld)RT_REAL_MAX;
}

/* Non-finite fields of hits that degenerate rays produce (the point and its
 * error only where the exact point is representable). */
static long degenerate_hits(rng *g, long n, long *queries)
{
    long bad = 0, i;
    for (i = 0; i < n; i++) {
        shape sh;
        rt_ray r;
        rt_hit h;
        int kind = (int)(i % K_COUNT), path;
        shape_random(g, kind, &sh, RT_ACCEL_AUTO);
        r.origin = rng_u(g) < 0.7 ? lv_round(lv_axpy(lv_of(kind == K_SPHERE ? sh.s.center : kind == K_CYLINDER ? sh.c.base : sh.p.point),
                                                     rand_unit(g), sh.scale * rng_exp10(g, -1, 2)))
                                  : lv_round(lv_make(rand_huge(g), rand_tiny(g), 0));
        r.direction = rand_degenerate_dir(g);
        for (path = 0; path < 2; path++) {
            (*queries)++;
            if (shape_hit(&sh, path, r, &h) &&
                !(rt_real_is_finite(h.t) && rt_vec3_is_finite(h.normal) &&
                  ((rt_vec3_is_finite(h.point) && rt_vec3_is_finite(h.error)) || !point_representable(r, h.t)))) {
                bad++;
                if (example_wanted(EX_NONFINITE)) {
                    printf("  %s: non-finite hit t=%g from a degenerate ray:", kind_name[kind], (double)h.t);
                    print_shape(&sh);
                    print_ray(r);
                    printf("\n");
                }
            }
        }
        rt_scene_destroy(sh.scene);
    }
    return bad;
}

static long image_nonfinite(const rt_image *img)
{
    long n = 0, i, count = 3L * img->width * img->height;
    for (i = 0; i < count; i++)
        n += !(img->pixels[i] == img->pixels[i] && img->pixels[i] - img->pixels[i] == 0);
    return n;
}

/* seed_scene and seed_job may be NULL (the file did not load). */
static void radiance_run(const config *cfg, uint64_t seed, const rt_scene *seed_scene,
                         const rt_render_job *seed_job)
{
    radiance_stats st[2][2]; /* [seed, random][schlick, exact] */
    rng g;
    long i, bad_hits, hit_queries = 0, bad_pixels = 0, pixels = 0;
    int m, k;
    memset(st, 0, sizeof st);
    g.s = seed;
    for (m = 0; m < 2 && seed_scene; m++) {
        rt_render_options exact = seed_job->options;
        exact.fresnel = RT_FRESNEL_EXACT;
        for (i = 0; i < cfg->radiance; i++) {
            rt_ray r = rt_ray_make(rand_origin(&g, seed_scene, 3), rand_degenerate_dir(&g));
            radiance_trace(&st[0][m], seed_scene, m ? &exact : &seed_job->options, r,
                           rng_u(&g) < 0.9 ? 0 : rng_int(&g, 7));
        }
    }
    for (k = 0; k < cfg->scenes; k++) {
        ld extent;
        rt_render_options opts, exact;
        rt_scene *s = random_scene(&g, &extent, &opts);
        rt_render_job small;
        rt_image img;
        if (!s)
            continue;
        exact = opts;
        exact.fresnel = RT_FRESNEL_EXACT;
        for (m = 0; m < 2; m++)
            for (i = 0; i < cfg->scene_rays; i++) {
                rt_ray r = rt_ray_make(rand_origin(&g, s, extent), rand_degenerate_dir(&g));
                radiance_trace(&st[1][m], s, m ? &exact : &opts, r, 0);
            }
        /* the camera stays the default one if this one cannot be set */
        rt_render_job_default(&small);
        small.options = exact;
        small.options.width = 16;
        small.options.height = 12;
        small.options.fresnel = k % 2 ? RT_FRESNEL_EXACT : RT_FRESNEL_SCHLICK;
        (void)rt_camera_set(&small.camera, lv_round(lv_make(0, extent * 0.5L, extent * 3)), rt_vec3_splat(0),
                            rt_vec3_make(0, 1, 0), 50);
        if (rt_render(s, &small, &img, NULL) == RT_OK) {
            bad_pixels += image_nonfinite(&img);
            pixels += 3L * img.width * img.height;
            rt_image_free(&img);
        }
        rt_scene_destroy(s);
    }
    bad_hits = degenerate_hits(&g, cfg->radiance / 4, &hit_queries);
    row("NaN/Inf radiance components: seed scene, Schlick", "scene", st[0][0].rays, (double)st[0][0].nonfinite, 0,
        ROW_BOUND);
    row("NaN/Inf radiance components: seed scene, exact", "scene", st[0][1].rays, (double)st[0][1].nonfinite, 0,
        ROW_BOUND);
    row("NaN/Inf radiance components: random scenes, Schlick", "scenes", st[1][0].rays, (double)st[1][0].nonfinite,
        0, ROW_BOUND);
    row("NaN/Inf radiance components: random scenes, exact", "scenes", st[1][1].rays, (double)st[1][1].nonfinite,
        0, ROW_BOUND);
    row("non-finite pixels: random scene renders", "scenes", pixels, (double)bad_pixels, 0, ROW_BOUND);
    row("non-finite hit fields from degenerate rays", "all", hit_queries, (double)bad_hits, 0, ROW_BOUND);
}

/* ---- 5. scale invariance ---- */

/* A copy of src with every position x mapped to s x + shift, lengths scaled
 * by s and point-light intensities by s^2 (directional lights unchanged);
 * *cam_out is *cam moved the same way. */
static rt_scene *scene_transform(const rt_scene *src, const rt_camera *cam, rt_real s, rt_vec3 shift,
                                 rt_camera *cam_out)
{
    rt_scene *dst;
    size_t n, i;
    const rt_material *mat = rt_scene_materials(src, &n);
    rt_status st = rt_scene_create(&dst, NULL);
    if (st != RT_OK)
        return NULL;
    for (i = 0; i < n && st == RT_OK; i++)
        st = rt_scene_add_material(dst, &mat[i], NULL);
    {
        const rt_sphere *sp = rt_scene_spheres(src, &n);
        for (i = 0; i < n && st == RT_OK; i++) {
            rt_sphere x = sp[i];
            x.center = rt_vec3_add(rt_vec3_scale(x.center, s), shift);
            x.radius *= s;
            st = rt_scene_add_sphere(dst, x);
        }
    }
    {
        const rt_cylinder *cy = rt_scene_cylinders(src, &n);
        for (i = 0; i < n && st == RT_OK; i++) {
            rt_cylinder x = cy[i];
            x.base = rt_vec3_add(rt_vec3_scale(x.base, s), shift);
            x.radius *= s;
            x.height *= s;
            st = rt_scene_add_cylinder(dst, x);
        }
    }
    {
        const rt_plane *pl = rt_scene_planes(src, &n);
        for (i = 0; i < n && st == RT_OK; i++) {
            rt_plane x = pl[i];
            x.point = rt_vec3_add(rt_vec3_scale(x.point, s), shift);
            st = rt_scene_add_plane(dst, x);
        }
    }
    {
        const rt_light *li = rt_scene_lights(src, &n);
        for (i = 0; i < n && st == RT_OK; i++) {
            rt_light x = li[i];
            if (x.kind == RT_LIGHT_POINT) {
                x.position = rt_vec3_add(rt_vec3_scale(x.position, s), shift);
                x.radiance = rt_vec3_scale(x.radiance, s * s);
            }
            st = rt_scene_add_light(dst, x);
        }
    }
    if (st == RT_OK)
        st = rt_scene_set_ambient(dst, rt_scene_ambient(src));
    if (st == RT_OK)
        st = rt_scene_set_background(dst, rt_scene_background(src));
    if (st == RT_OK)
        st = rt_camera_set(cam_out, rt_vec3_add(rt_vec3_scale(cam->eye, s), shift),
                           rt_vec3_add(rt_vec3_scale(cam->lookat, s), shift), cam->up, cam->fov_deg);
    if (st == RT_OK)
        st = rt_scene_commit(dst);
    if (st != RT_OK) {
        rt_scene_destroy(dst);
        return NULL;
    }
    return dst;
}

/* Bounds for the seed scene against scale 1, from eps. Scaled renders:
 * stored pixels change by a few eps relative at most (measured RMSE: 0 in
 * double, i.e. identical floats, and 8-10 eps in float), so RMSE <= 100 eps;
 * an 8-bit code flips only where a channel lies within its change of a code
 * boundary, about 3 x 255 x 2 x (3 eps) per pixel: at most
 * floor(SCALE_FLIP_EPS eps N) pixels (0 in double; 42 of 76800 in float,
 * measured 2-4).
 * Translated by 1e5, positions lose 1e5 eps absolute. In double (2e-11, far
 * below the 0.18 ... 0.4 features) RMSE <= 2e8 eps (measured 2e7 eps) and the
 * flip estimate, SCALE_FLIP_EPS 1e5 eps N, allows no pixel. In float 1e5 eps
 * = 0.012 is a few percent of a feature: hit points, normals and the camera's
 * rays all move by up to an ulp of 1e5 (0.0078), and shadow rays start 2 or
 * 3 ulps off their surface. A separate, empirical bound: RMSE <= 6e5 eps
 * (0.072; measured 0.039) and 20% of the pixels (measured 15%). (Until
 * 2026-12-15 the spawn offset was 16 eps (|q| + |p|) |n|_1, 0.38 here,
 * which started shadow rays inside spheres 0.15 above the floor: RMSE 0.18,
 * 25% of the pixels.) The regime is told by whether 1e5 eps resolves the
 * features to better than 1e-6 of their size.
 * A ray that passes a silhouette within a few eps of tangency hits or misses
 * by rounding, at every scale alike, and its pixel jumps (by more than
 * SCALE_JUMP; continuous changes are below 1e-5): scaled renders count those
 * pixels apart and take the RMSE over the rest. A pixel's rays pass that
 * close to one of the seed's silhouettes with probability about
 * (silhouette pixels / N) x (a few eps x the silhouettes' radii in pixels),
 * below SCALE_TIP_EPS eps: at most floor(SCALE_TIP_EPS eps N) pixels (0 in
 * double; 9 in float, measured 0 or 1). */
#define SCALE_JUMP 1e-3
#define SCALE_TIP_EPS 1000.0
#define SCALE_RMSE_EPS 100.0
#define SCALE_FLIP_EPS 4590.0
#define SHIFT_FINE (1e5 * (double)RT_REAL_EPSILON < 1e-7)
#define SHIFT_RMSE_EPS (SHIFT_FINE ? 2e8 : 6e5)
#define SHIFT_PIXELS_COARSE 0.2

static double flip_bound(long pixels, double change_eps)
{
    return floor(SCALE_FLIP_EPS * change_eps * (double)RT_REAL_EPSILON * (double)pixels);
}

/* Pixels whose largest channel differs between a and b by more than
 * SCALE_JUMP, and the RMSE over the other pixels' channels. */
static long image_jumps(const rt_image *a, const rt_image *b, double *rmse_rest)
{
    long i, n = (long)a->width * a->height, jumps = 0, rest = 0;
    double se = 0;
    for (i = 0; i < n; i++) {
        const float *p = a->pixels + 3 * i, *q = b->pixels + 3 * i;
        double d0 = fabs((double)p[0] - q[0]), d1 = fabs((double)p[1] - q[1]), d2 = fabs((double)p[2] - q[2]);
        if (!(d0 <= SCALE_JUMP && d1 <= SCALE_JUMP && d2 <= SCALE_JUMP)) {
            jumps++;
            continue;
        }
        se += d0 * d0 + d1 * d1 + d2 * d2;
        rest++;
    }
    *rmse_rest = rest ? sqrt(se / (3.0 * rest)) : 0;
    return jumps;
}

static void scale_run(const config *cfg, const rt_scene *seed_scene, const rt_render_job *seed_job)
{
    static const double scales[] = { 1e-4, 1e-2, 1e2, 1e4, 1e6 };
    rt_render_job job = *seed_job, moved;
    rt_image ref, img;
    int i;
    long pixels = (long)cfg->width * cfg->height;
    job.options.width = cfg->width;
    job.options.height = cfg->height;
    if (rt_render(seed_scene, &job, &ref, NULL) != RT_OK) {
        row("seed scene renders", "scene", 0, 1, 0, ROW_BOUND);
        return;
    }
    row("non-finite pixels: seed scene at scale 1", "scene", 3 * pixels, (double)image_nonfinite(&ref), 0,
        ROW_BOUND);
    for (i = 0; i < 6; i++) {
        bool shift = i == 5;
        rt_real s = shift ? 1 : (rt_real)scales[i];
        rt_vec3 offset = shift ? rt_vec3_splat((rt_real)1e5) : rt_vec3_splat(0);
        rt_scene *sc = scene_transform(seed_scene, &job.camera, s, offset, &moved.camera);
        rt_image_diff diff;
        char what[3][64];
        double rmse_bound = (shift ? SHIFT_RMSE_EPS : SCALE_RMSE_EPS) * (double)RT_REAL_EPSILON;
        double pix_bound = !shift ? flip_bound(pixels, 1) : SHIFT_FINE ? flip_bound(pixels, 1e5) : SHIFT_PIXELS_COARSE * pixels;
        if (shift) {
            snprintf(what[0], sizeof what[0], "seed scene translated by 1e5: RMSE vs scale 1");
            snprintf(what[1], sizeof what[1], "seed scene translated by 1e5: differing 8-bit px");
        } else {
            snprintf(what[0], sizeof what[0], "seed scene scaled by %g: RMSE of untipped px", scales[i]);
            snprintf(what[1], sizeof what[1], "seed scene scaled by %g: differing 8-bit px", scales[i]);
            snprintf(what[2], sizeof what[2], "seed scene scaled by %g: px tipped at silhouettes", scales[i]);
        }
        moved.options = job.options;
        moved.encoding = job.encoding;
        if (!sc || rt_render(sc, &moved, &img, NULL) != RT_OK) {
            row(what[0], "scene", 0, 1, 0, ROW_BOUND);
            rt_scene_destroy(sc);
            continue;
        }
        if (rt_image_compare(&ref, &img, job.encoding, &diff) != RT_OK)
            diff.rmse = HUGE_VAL, diff.differing_8bit = pixels;
        if (shift) {
            row(what[0], "scene", pixels, diff.rmse, rmse_bound, ROW_BOUND);
        } else {
            double rmse_rest;
            long jumps = image_jumps(&ref, &img, &rmse_rest);
            row(what[0], "scene", pixels - jumps, rmse_rest, rmse_bound, ROW_BOUND);
            row(what[2], "scene", pixels, (double)jumps,
                floor(SCALE_TIP_EPS * (double)RT_REAL_EPSILON * (double)pixels), ROW_BOUND);
        }
        row(what[1], "scene", pixels, (double)diff.differing_8bit, pix_bound, ROW_BOUND);
        rt_image_free(&img);
        rt_scene_destroy(sc);
    }
    rt_image_free(&ref);
}

/* ---- main ---- */

static double seconds_since(clock_t start)
{
    return (double)(clock() - start) / CLOCKS_PER_SEC;
}

/* ---- 6. watertight meshes ---- */

/* A closed convex mesh at unit size around the origin, built here: its
 * vertices (shared between faces, so an edge's two faces name the same
 * coordinates) and faces wound outward. */
typedef struct closed_mesh {
    const char *name;
    rt_vec3 v[1024];
    uint32_t f[3 * 2048];
    size_t nv, nf;
} closed_mesh;

static uint32_t mesh_vertex(closed_mesh *m, rt_vec3 p)
{
    size_t i;
    for (i = 0; i < m->nv; i++)
        if (m->v[i].x == p.x && m->v[i].y == p.y && m->v[i].z == p.z)
            return (uint32_t)i;
    m->v[m->nv] = p;
    return (uint32_t)m->nv++;
}

/* The face a, b, c, wound so its normal points away from the centroid c0
 * (the meshes are convex). */
static void mesh_face(closed_mesh *m, uint32_t a, uint32_t b, uint32_t c, rt_vec3 c0)
{
    rt_vec3 n = rt_vec3_cross(rt_vec3_sub(m->v[b], m->v[a]), rt_vec3_sub(m->v[c], m->v[a]));
    bool flip = rt_vec3_dot(n, rt_vec3_sub(m->v[a], c0)) < 0;
    m->f[3 * m->nf] = a;
    m->f[3 * m->nf + 1] = flip ? c : b;
    m->f[3 * m->nf + 2] = flip ? b : c;
    m->nf++;
}

/* An icosahedron subdivided three times onto the unit sphere: 1280 faces. */
static void mesh_icosphere(closed_mesh *m)
{
    static const int ico[20][3] = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                                   {11, 10, 2}, {10, 7, 6}, {7, 1, 8},   {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                                   {3, 8, 9},  {4, 9, 5},  {2, 4, 11},  {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
    static uint32_t faces[3 * 1280], next[3 * 1280];
    const double t = (1 + sqrt(5.0)) / 2;
    const double base[12][3] = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                                {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
    size_t n = 20, i, level;
    memset(m, 0, sizeof *m);
    m->name = "icosphere";
    for (i = 0; i < 12; i++) {
        double l = sqrt(base[i][0] * base[i][0] + base[i][1] * base[i][1] + base[i][2] * base[i][2]);
        mesh_vertex(m, rt_vec3_make((rt_real)(base[i][0] / l), (rt_real)(base[i][1] / l), (rt_real)(base[i][2] / l)));
    }
    for (i = 0; i < 20; i++)
        faces[3 * i] = (uint32_t)ico[i][0], faces[3 * i + 1] = (uint32_t)ico[i][1], faces[3 * i + 2] = (uint32_t)ico[i][2];
    for (level = 0; level < 3; level++) {
        size_t k = 0;
        for (i = 0; i < n; i++) {
            uint32_t c[3], mid[3];
            int e;
            for (e = 0; e < 3; e++)
                c[e] = faces[3 * i + e];
            for (e = 0; e < 3; e++) {
                /* the midpoint from the two ends in a fixed order, so both faces of the edge compute it alike */
                rt_vec3 p = m->v[c[e] < c[(e + 1) % 3] ? c[e] : c[(e + 1) % 3]];
                rt_vec3 q = m->v[c[e] < c[(e + 1) % 3] ? c[(e + 1) % 3] : c[e]];
                mid[e] = mesh_vertex(m, rt_vec3_normalize(rt_vec3_add(p, q)));
            }
            next[k++] = c[0], next[k++] = mid[0], next[k++] = mid[2];
            next[k++] = c[1], next[k++] = mid[1], next[k++] = mid[0];
            next[k++] = c[2], next[k++] = mid[2], next[k++] = mid[1];
            next[k++] = mid[0], next[k++] = mid[1], next[k++] = mid[2];
        }
        n *= 4;
        memcpy(faces, next, n * 3 * sizeof *faces);
    }
    for (i = 0; i < n; i++)
        mesh_face(m, faces[3 * i], faces[3 * i + 1], faces[3 * i + 2], rt_vec3_splat(0));
}

/* The cube [-1, 1]^3, each side a 4 x 4 grid of squares: 192 faces, many
 * of them in one plane with their neighbours. */
static void mesh_cube(closed_mesh *m)
{
    int axis, side, i, j;
    memset(m, 0, sizeof *m);
    m->name = "cube";
    for (axis = 0; axis < 3; axis++)
        for (side = -1; side <= 1; side += 2)
            for (i = 0; i < 4; i++)
                for (j = 0; j < 4; j++) {
                    uint32_t q[4];
                    int c;
                    for (c = 0; c < 4; c++) {
                        rt_real u = (rt_real)((i + (c == 1 || c == 2)) / 2.0 - 1), w = (rt_real)((j + (c >= 2)) / 2.0 - 1);
                        rt_real x[3];
                        x[axis] = (rt_real)side;
                        x[(axis + 1) % 3] = u;
                        x[(axis + 2) % 3] = w;
                        q[c] = mesh_vertex(m, rt_vec3_make(x[0], x[1], x[2]));
                    }
                    mesh_face(m, q[0], q[1], q[2], rt_vec3_splat(0));
                    mesh_face(m, q[0], q[2], q[3], rt_vec3_splat(0));
                }
}

/* A prism 2 long along x whose section is the triangle (0, 0), (y1, 0),
 * (y2, z2), its sides cut 8 times along its length, closed by two caps. */
static void mesh_prism(closed_mesh *m, const char *name, rt_real y1, rt_real y2, rt_real z2)
{
    rt_vec3 c0 = rt_vec3_make(0, (y1 + y2) / 3, z2 / 3);
    uint32_t ring[9][3];
    int i, k;
    memset(m, 0, sizeof *m);
    m->name = name;
    for (i = 0; i <= 8; i++) {
        rt_real x = (rt_real)(i / 4.0 - 1);
        ring[i][0] = mesh_vertex(m, rt_vec3_make(x, 0, 0));
        ring[i][1] = mesh_vertex(m, rt_vec3_make(x, y1, 0));
        ring[i][2] = mesh_vertex(m, rt_vec3_make(x, y2, z2));
    }
    for (i = 0; i < 8; i++)
        for (k = 0; k < 3; k++) {
            mesh_face(m, ring[i][k], ring[i][(k + 1) % 3], ring[i + 1][(k + 1) % 3], c0);
            mesh_face(m, ring[i][k], ring[i + 1][(k + 1) % 3], ring[i + 1][k], c0);
        }
    mesh_face(m, ring[0][0], ring[0][1], ring[0][2], c0);
    mesh_face(m, ring[8][0], ring[8][1], ring[8][2], c0);
}

/* A prism 2e-3 across, its section's sides meeting at 90 and 45 degrees:
 * slivers of aspect 1000. */
static void mesh_sliver(closed_mesh *m)
{
    const rt_real h = (rt_real)2e-3;
    mesh_prism(m, "sliver", h, 0, h);
}

/* A prism 0.1 across whose two long sides meet at 20 degrees (its other
 * edges at 80 and 90). */
static void mesh_wedge(closed_mesh *m)
{
    const double h = 0.1, a = 20 * 3.14159265358979323846 / 180;
    mesh_prism(m, "wedge", (rt_real)h, (rt_real)(h * cos(a)), (rt_real)(h * sin(a)));
}

/* True if, in long double, the placed mesh (rounded to rt_real) is still a
 * solid around centre: centre inside every face's plane by at least 1e-5
 * size and 64 rounding steps of the coordinates (the rays start at 0.3 of
 * its depth or deeper, and must still be inside once rounded), and no
 * vertex more than 1e-6 size outside one (size: the mesh's extent;
 * rounding at large offsets can flatten or dent it). */
static bool placed_convex(const rt_triangle *tri, size_t nt, rt_vec3 centre, ld size)
{
    ld depth = fmaxl(1e-5L * size, 64 * EPS * (lv_max_abs(lv_of(centre)) + size));
    size_t i, j;
    for (i = 0; i < nt; i++) {
        lv a = lv_of(tri[i].a), n = lv_cross(lv_sub(lv_of(tri[i].b), a), lv_sub(lv_of(tri[i].c), a));
        ld len = lv_len(n);
        if (!(lv_dot(n, lv_sub(lv_of(centre), a)) < -depth * len))
            return false;
        for (j = 0; j < nt; j++)
            if (lv_dot(n, lv_sub(lv_of(tri[j].a), a)) > 1e-6L * size * len)
                return false;
    }
    return true;
}

/* t where the ray meets the plane of t, in long double. */
static ld ld_triangle_t(const rt_triangle *tr, rt_vec3 o, rt_vec3 d, ld *cosine)
{
    lv a = lv_of(tr->a), n = lv_cross(lv_sub(lv_of(tr->b), a), lv_sub(lv_of(tr->c), a)), dd = lv_of(d);
    ld nd = lv_dot(n, dd);
    *cosine = fabsl(nd) / (lv_len(n) * lv_len(dd));
    return lv_dot(n, lv_sub(a, lv_of(o))) / nd;
}

/* Rays from inside closed convex meshes (placed at scales 1e-4 .. 1e6 and
 * offsets up to 1e5 sizes, through the scene's hierarchy) aimed at points
 * of random faces' edges and at their vertices: none may miss (pass
 * between two faces); each leaves from the inner side; a ray spawned
 * onwards from the exit finds nothing; one spawned back finds the far
 * side, neither the face it left nor a neighbour across the edge (which
 * meets it at 20 to 90 degrees on the wedge, sliver and cube); one
 * spawned in the mirror direction, into the corner the edge makes inside,
 * finds the mesh again; t agrees with long double. */
enum { MESHES = 4 };
static void mesh_run(const config *cfg, uint64_t seed, bool ld_ok)
{
    static closed_mesh meshes[MESHES];
    static const double scales[] = {1e-4, 1e-2, 1, 1e2, 1e4, 1e6}, offsets[] = {0, 1e2, 1e5};
    rng g;
    long rays = 0, through = 0, outside = 0, self_out = 0, back_miss = 0, skipped = 0;
    long back_self[MESHES] = {0, 0, 0, 0}, mirror_out[MESHES] = {0, 0, 0, 0}, wc[MESHES] = {0, 0, 0, 0}, mesh_rays[MESHES] = {0, 0, 0, 0};
    double worst[MESHES] = {0, 0, 0, 0};
    char what[96];
    int k, si, oi;
    g.s = seed;
    mesh_icosphere(&meshes[0]);
    mesh_cube(&meshes[1]);
    mesh_sliver(&meshes[2]);
    mesh_wedge(&meshes[3]);
    for (k = 0; k < MESHES; k++)
        for (si = 0; si < 6; si++)
            for (oi = 0; oi < 3; oi++) {
                closed_mesh *cm = &meshes[k];
                rt_material mat = rt_material_rough(rt_vec3_splat(0.5f), rt_vec3_splat(0), 1);
                rt_transform xf = rt_transform_identity();
                rt_real sc = (rt_real)scales[si];
                rt_scene *s = NULL;
                rt_mesh m;
                const rt_triangle *tri;
                size_t nt, dropped = 0;
                rt_vec3 centre = rt_vec3_make(0, 0, 0);
                long i;
                memset(&m, 0, sizeof m);
                m.vertices = cm->v;
                m.n_vertices = cm->nv;
                m.faces = cm->f;
                m.n_faces = cm->nf;
                xf.scale = rt_vec3_splat(sc);
                xf.translate = rt_vec3_scale(rt_vec3_make((rt_real)0.8, (rt_real)0.5, (rt_real)0.33),
                                             (rt_real)(offsets[oi] * scales[si]));
                if (rt_scene_create(&s, NULL) != RT_OK || rt_scene_add_material(s, &mat, NULL) != RT_OK ||
                    rt_scene_add_mesh(s, &m, &xf, 0, NULL, RT_MESH_SHADING_FILE, &dropped) != RT_OK || rt_scene_commit(s) != RT_OK) {
                    row("closed mesh scene built", cm->name, 1, 1, 0, ROW_BOUND);
                    rt_scene_destroy(s);
                    continue;
                }
                tri = rt_scene_triangles(s, &nt);
                for (i = 0; i < (long)nt; i++)
                    centre = rt_vec3_add(centre, rt_vec3_add(rt_vec3_add(tri[i].a, tri[i].b), tri[i].c));
                centre = rt_vec3_scale(centre, (rt_real)(1.0 / (3.0 * (double)nt)));
                if (dropped || !placed_convex(tri, nt, centre, 2 * scales[si])) {
                    skipped++; /* rounding at this offset lost faces, or the solid */
                    rt_scene_destroy(s);
                    continue;
                }
                for (i = 0; i < cfg->mesh_rays; i++) {
                    const rt_triangle *f = &tri[rng_int(&g, (int)nt)];
                    rt_real w = (rt_real)rng_u(&g), lift = (rt_real)rng_range(&g, 0.3, 1);
                    int e = rng_int(&g, 3);
                    rt_vec3 p0 = e == 0 ? f->a : e == 1 ? f->b : f->c, p1 = e == 0 ? f->b : e == 1 ? f->c : f->a;
                    rt_vec3 target = i % 8 == 0 ? p0 : rt_vec3_add(rt_vec3_scale(p0, 1 - w), rt_vec3_scale(p1, w));
                    /* inside: between the centre and the face's centre, nearer the centre */
                    rt_vec3 fc = rt_vec3_scale(rt_vec3_add(rt_vec3_add(f->a, f->b), f->c), (rt_real)(1.0 / 3));
                    rt_vec3 o = rt_vec3_add(rt_vec3_scale(centre, lift), rt_vec3_scale(fc, 1 - lift));
                    rt_vec3 d = rt_vec3_sub(target, o);
                    rt_hit h, h2;
                    rays++;
                    mesh_rays[k]++;
                    if (!rt_scene_intersect(s, rt_ray_make(o, d), 0, RT_INFINITY, &h)) {
                        through++;
                        continue;
                    }
                    outside += h.outside;
                    if (ld_ok) {
                        ld cosine, tr = ld_triangle_t(&tri[h.shape], o, d, &cosine);
                        if (cosine >= 0.17L) {
                            double u = (double)(fabsl((ld)h.t - tr) / (EPS * fabsl(tr)));
                            worst[k] = u > worst[k] ? u : worst[k];
                            wc[k]++;
                        }
                    }
                    self_out += rt_scene_intersect(s, rt_ray_spawn(&h, d), 0, RT_INFINITY, &h2);
                    if (!rt_scene_intersect(s, rt_ray_spawn(&h, rt_vec3_neg(d)), 0, RT_INFINITY, &h2))
                        back_miss++;
                    else /* back the way it came: it should pass the origin */
                        back_self[k] += h2.t < (rt_real)0.999;
                    mirror_out[k] += !rt_scene_intersect(s, rt_ray_spawn(&h, rt_vec3_reflect(d, h.normal)), 0,
                                                      RT_INFINITY, &h2);
                }
                rt_scene_destroy(s);
            }
    row("rays from inside closed meshes passing between faces", "triangle", rays, (double)through, 0, ROW_BOUND);
    row("  of the hits, seen from the outward side", "triangle", rays, (double)outside, 0, ROW_BOUND);
    row("self-hits of spawned rays leaving a convex mesh", "triangle", rays, (double)self_out, 0, ROW_BOUND);
    for (k = 0; k < MESHES; k++) {
        snprintf(what, sizeof what, "spawned rays back inside meeting the face left or its neighbour: %s",
                 meshes[k].name);
        row(what, "triangle", mesh_rays[k], (double)back_self[k], 0, ROW_BOUND);
    }
    row("spawned rays back inside missing the far side", "triangle", rays, (double)back_miss, 0, ROW_BOUND);
    for (k = 0; k < MESHES; k++) {
        snprintf(what, sizeof what, "rays spawned in the mirror direction inside escaping: %s", meshes[k].name);
        row(what, "triangle", mesh_rays[k], (double)mirror_out[k], 0, ROW_BOUND);
    }
    /* t's error grows as the face's size^2 over its area: slivers of
     * aspect 1000 are reported, not bounded */
    for (k = 0; k < MESHES; k++) {
        snprintf(what, sizeof what, "t error vs long double, >= 10 deg: max [ulp] %s", meshes[k].name);
        row(what, "triangle", wc[k], worst[k], 64, !ld_ok ? ROW_SKIP : k == 2 ? ROW_INFO : ROW_BOUND);
    }
    row("mesh placements skipped: rounding lost faces or convexity", "triangle", 6 * 3 * MESHES, (double)skipped, 0,
        ROW_INFO);
}

int main(int argc, char **argv)
{
    config cfg;
    bool ld_ok = LDBL_MANT_DIG > REAL_MANT_DIG;
    uint64_t seeds[4];
    rt_scene *seed_scene = NULL;
    rt_render_job seed_job;
    rt_error err;
    rt_status st;
    clock_t t0 = clock(), t;
    double times[6];
    int i;
    memset(&cfg, 0, sizeof cfg);
    cfg.seed = 20240604;
    for (i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--full") == 0)
            cfg.full = true;
        else if (strcmp(argv[i], "--seed") == 0 && i + 1 < argc)
            cfg.seed = strtoull(argv[++i], NULL, 0);
        else {
            fprintf(stderr, "usage: %s [--full] [--seed N]\n", argv[0]);
            return 2;
        }
    }
    if (cfg.full) {
        cfg.roots = 500000;
        cfg.spawn = 62500;
        cfg.miss = 2000000;
        cfg.radiance = 1000000;
        cfg.scenes = 500;
        cfg.scene_rays = 2000;
        cfg.mesh_rays = 250000;
        cfg.width = 320;
        cfg.height = 240;
    } else {
        cfg.roots = 4000;
        cfg.spawn = 500;
        cfg.miss = 20000;
        cfg.radiance = 10000;
        cfg.scenes = 20;
        cfg.scene_rays = 500;
        cfg.mesh_rays = 2000;
        cfg.width = 80;
        cfg.height = 60;
    }
    for (i = 0; i < EX_COUNT; i++)
        examples_left[i] = 4;
    for (i = 0; i < 4; i++)
        seeds[i] = cfg.seed * 4 + (uint64_t)i;
    printf("stress: precision %s (RT_REAL_NAME; %d-bit significand, eps %.3g), %s mode\n", RT_REAL_NAME,
           REAL_MANT_DIG, (double)RT_REAL_EPSILON, cfg.full ? "full" : "quick (--full for millions of rays)");
    printf("reference: long double, %d-bit significand%s\n", LDBL_MANT_DIG,
           ld_ok ? "" : " -- NO MORE PRECISE than rt_real here: ulp bounds are skipped (counted as passed)");
    printf("seeds: roots %llu, spawn %llu, miss %llu, radiance %llu (--seed %llu)\n", (unsigned long long)seeds[0],
           (unsigned long long)seeds[1], (unsigned long long)seeds[2], (unsigned long long)seeds[3],
           (unsigned long long)cfg.seed);
    printf("rays: %ld per root case and shape, %ld shapes x 8 hits x 4 spawned rays x 2 paths per kind,\n"
           "      %ld aimed rays x 2 paths per kind, %ld + %d x %ld rays per Fresnel mode, renders %dx%d\n",
           cfg.roots, cfg.spawn, cfg.miss, cfg.radiance, cfg.scenes, cfg.scene_rays, cfg.width, cfg.height);
    printf("well-conditioned: line within %.2Lg r of the centre/axis, origin >= %.2Lg r off the surface;\n"
           "      cylinders also sin(ray, axis) >= %.2Lg and axial offset <= %.3Lg x distance to the axis\n",
           WC_IMPACT, WC_CLEARANCE, WC_SIN, WC_AXIAL);

    st = rt_scene_load(SEED_SCENE, &seed_scene, &seed_job, &err);
    if (st != RT_OK) {
        char msg[600];
        rt_error_format(&err, msg, sizeof msg);
        printf("cannot load %s (run from the repository root): %s\n", SEED_SCENE, msg);
    }
    table_header();
    t = clock();
    roots_run(&cfg, seeds[0], ld_ok);
    times[0] = seconds_since(t);
    t = clock();
    spawn_run(&cfg, seeds[1]);
    times[1] = seconds_since(t);
    t = clock();
    miss_run(&cfg, seeds[2]);
    times[2] = seconds_since(t);
    t = clock();
    radiance_run(&cfg, seeds[3], seed_scene, seed_scene ? &seed_job : NULL);
    times[3] = seconds_since(t);
    t = clock();
    if (seed_scene)
        scale_run(&cfg, seed_scene, &seed_job);
    else
        row("seed scene loaded", "scene", 0, 1, 0, ROW_BOUND);
    times[4] = seconds_since(t);
    t = clock();
    mesh_run(&cfg, cfg.seed * 4 + 5, ld_ok);
    times[5] = seconds_since(t);
    roots_breakdown();
    printf("\ntime: roots %.2f s, spawn %.2f s, miss %.2f s, radiance %.2f s, scale %.2f s, meshes %.2f s, total %.2f s\n",
           times[0], times[1], times[2], times[3], times[4], times[5], seconds_since(t0));
    rt_scene_destroy(seed_scene);
    return check_summary("stress");
}
