/* Tests of the triangle kind: hand-computed hits (t, barycentrics, point,
 * normal, side), the edge and vertex cases of the watertight test, misses,
 * t against a long double evaluation and the hit point within its error
 * bound at scales 1e-4 to 1e6, rays through an edge two triangles share
 * (never between them), spawned rays that never find their own triangle,
 * and the checks that refuse a triangle with no area. Tolerances are
 * multiples of RT_REAL_EPSILON. */
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include "raytrace.h"
#include "check.h"
#include "shorthand.h"

#define EPS RT_REAL_EPSILON

typedef long double ld;

static rt_triangle tri(rt_vec3 a, rt_vec3 b, rt_vec3 c)
{
    return rt_triangle_make(a, b, c, 0);
}

/* The unit right triangle in z = 0, counter-clockwise seen from +z. */
static rt_triangle unit_triangle(void)
{
    return tri(v3(0, 0, 0), v3(1, 0, 0), v3(0, 1, 0));
}

static bool hits(const rt_triangle *t, rt_vec3 o, rt_vec3 d)
{
    rt_hit h;
    return rt_triangle_intersect(t, rt_ray_make(o, d), 0, RT_INFINITY, &h);
}

/* ---- random numbers: splitmix64 ---- */

static uint64_t rng_next(uint64_t *s)
{
    uint64_t z = (*s += 0x9e3779b97f4a7c15u);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9u;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebu;
    return z ^ (z >> 31);
}

static rt_real rng_range(uint64_t *s, double lo, double hi)
{
    return (rt_real)(lo + (hi - lo) * ((double)(rng_next(s) >> 11) / 9007199254740992.0));
}

static rt_vec3 rng_unit(uint64_t *s)
{
    for (;;) {
        rt_vec3 v = v3(rng_range(s, -1, 1), rng_range(s, -1, 1), rng_range(s, -1, 1));
        rt_real l = rt_vec3_length(v);
        if (l > 0.1 && l <= 1)
            return rt_vec3_scale(v, 1 / l);
    }
}

/* A random triangle of size about sc around centre, not too thin. */
static rt_triangle rng_triangle(uint64_t *s, rt_vec3 centre, rt_real sc)
{
    for (;;) {
        rt_triangle t = tri(rt_vec3_add_scaled(centre, rng_unit(s), sc), rt_vec3_add_scaled(centre, rng_unit(s), sc),
                            rt_vec3_add_scaled(centre, rng_unit(s), sc));
        rt_vec3 n = rt_vec3_cross(rt_vec3_sub(t.b, t.a), rt_vec3_sub(t.c, t.a));
        if (rt_vec3_length(n) > 0.2 * sc * sc)
            return t;
    }
}

/* A random triangle of size sc at up to offset sizes from the origin, and
 * a ray's origin 0.5 to 5 sizes from its point of weights (1 - w1 - w2, w1,
 * w2), each weight at least margin. */
typedef struct aimed {
    rt_triangle t;
    rt_vec3 o, target;
} aimed;

static aimed rng_aimed(uint64_t *rng, rt_real sc, double offset, double margin)
{
    aimed a;
    rt_vec3 centre = rt_vec3_scale(rng_unit(rng), sc * rng_range(rng, 0, offset));
    rt_real w1, w2;
    a.t = rng_triangle(rng, centre, sc);
    w1 = rng_range(rng, margin, 1 - 2 * margin);
    w2 = rng_range(rng, margin, 1 - margin - w1);
    a.target = rt_vec3_add(rt_vec3_add(rt_vec3_scale(a.t.a, 1 - w1 - w2), rt_vec3_scale(a.t.b, w1)),
                           rt_vec3_scale(a.t.c, w2));
    a.o = rt_vec3_add_scaled(a.target, rng_unit(rng), sc * rng_range(rng, 0.5, 5));
    return a;
}

/* Where the ray o + t d meets the plane of triangle tr, in long double from
 * the same rt_real inputs: t = n.(a - o) / n.d with n = (b - a) x (c - a),
 * given in n. */
static ld ld_plane(const rt_triangle *tr, rt_vec3 o, rt_vec3 d, ld n[3])
{
    ld e1[3] = {(ld)tr->b.x - tr->a.x, (ld)tr->b.y - tr->a.y, (ld)tr->b.z - tr->a.z};
    ld e2[3] = {(ld)tr->c.x - tr->a.x, (ld)tr->c.y - tr->a.y, (ld)tr->c.z - tr->a.z};
    ld ao[3] = {(ld)tr->a.x - o.x, (ld)tr->a.y - o.y, (ld)tr->a.z - o.z};
    n[0] = e1[1] * e2[2] - e1[2] * e2[1];
    n[1] = e1[2] * e2[0] - e1[0] * e2[2];
    n[2] = e1[0] * e2[1] - e1[1] * e2[0];
    return (n[0] * ao[0] + n[1] * ao[1] + n[2] * ao[2]) / (n[0] * d.x + n[1] * d.y + n[2] * d.z);
}

/* ---- hand-computed hits ---- */

/* From (1/4, 1/4, 1) straight down: every value of the test is exact, so
 * t = 1, the barycentrics are (1/2, 1/4, 1/4) and the point (1/4, 1/4, 0)
 * to the bit. */
static void test_triangle_hit_from_above_is_t_1_at_weights_half_quarter_quarter(void)
{
    rt_triangle t = unit_triangle();
    rt_ray r = rt_ray_make(v3(0.25, 0.25, 1), v3(0, 0, -1));
    rt_real tt, b[3];
    rt_hit h;
    CHECK(rt_triangle_intersect(&t, r, 0, RT_INFINITY, &h));
    CHECK(h.t == 1);
    CHECK(h.point.x == 0.25 && h.point.y == 0.25 && h.point.z == 0);
    CHECK(h.normal.x == 0 && h.normal.y == 0 && h.normal.z == 1);
    CHECK(h.outside);
    CHECK(h.kind == RT_SHAPE_TRIANGLE);
    CHECK(rt_triangle_barycentrics(&t, r, &tt, b));
    CHECK(tt == 1 && b[0] == 0.5 && b[1] == 0.25 && b[2] == 0.25);
}

/* From below, the same triangle is hit from its inner side: the normal stays
 * the outward one and outside is false. */
static void test_triangle_hit_from_below_is_not_outside_and_keeps_the_normal(void)
{
    rt_triangle t = unit_triangle();
    rt_hit h;
    CHECK(rt_triangle_intersect(&t, rt_ray_make(v3(0.25, 0.5, -2), v3(0, 0, 1)), 0, RT_INFINITY, &h));
    CHECK(h.t == 2);
    CHECK(h.normal.z == 1);
    CHECK(!h.outside);
}

/* (0.2, 0.3, 2) + t (0.1, -0.1, -1) meets z = 0 at t = 2, at (0.4, 0.1, 0),
 * whose weights are (1 - 0.4 - 0.1, 0.4, 0.1). */
static void test_triangle_oblique_hit_is_at_t_2_with_weights_from_the_point(void)
{
    rt_triangle t = unit_triangle();
    rt_ray r = rt_ray_make(v3(0.2, 0.3, 2), v3(0.1, -0.1, -1));
    rt_real tt, b[3];
    rt_hit h;
    CHECK(rt_triangle_intersect(&t, r, 0, RT_INFINITY, &h));
    CHECK_NEAR(h.t, 2, 8 * EPS);
    CHECK_NEAR(h.point.x, 0.4, 8 * EPS);
    CHECK_NEAR(h.point.y, 0.1, 8 * EPS);
    CHECK_NEAR(h.point.z, 0, 8 * EPS);
    CHECK(rt_triangle_barycentrics(&t, r, &tt, b));
    CHECK_NEAR(b[0], 0.5, 8 * EPS);
    CHECK_NEAR(b[1], 0.4, 8 * EPS);
    CHECK_NEAR(b[2], 0.1, 8 * EPS);
    CHECK_NEAR(b[0] + b[1] + b[2], 1, 4 * EPS);
}

/* The normal is (b - a) x (c - a), unit: reversing the winding reverses it. */
static void test_triangle_normal_follows_the_winding(void)
{
    rt_triangle t = tri(v3(0, 0, 0), v3(0, 2, 0), v3(0, 0, 3)); /* +x */
    rt_triangle u = tri(v3(0, 0, 0), v3(0, 0, 3), v3(0, 2, 0)); /* -x */
    rt_hit h;
    CHECK(rt_triangle_intersect(&t, rt_ray_make(v3(5, 0.5, 0.5), v3(-1, 0, 0)), 0, RT_INFINITY, &h));
    CHECK(h.normal.x == 1 && h.normal.y == 0 && h.normal.z == 0 && h.outside && h.t == 5);
    CHECK(rt_triangle_intersect(&u, rt_ray_make(v3(5, 0.5, 0.5), v3(-1, 0, 0)), 0, RT_INFINITY, &h));
    CHECK(h.normal.x == -1 && !h.outside);
}

/* ---- edges, vertices and misses ---- */

/* A ray through a point exactly on an edge or at a vertex has a zero edge
 * function, which counts as inside; one ulp further out it misses. */
static void test_triangle_edges_and_vertices_hit_and_one_ulp_outside_misses(void)
{
    rt_triangle t = unit_triangle();
    rt_vec3 down = v3(0, 0, -1);
    rt_real below0 = -EPS / 4;
    CHECK(hits(&t, v3(0.5, 0, 1), down));    /* edge a-b */
    CHECK(hits(&t, v3(0, 0.5, 1), down));    /* edge c-a */
    CHECK(hits(&t, v3(0.5, 0.5, 1), down));  /* edge b-c */
    CHECK(hits(&t, v3(0, 0, 1), down));      /* vertices */
    CHECK(hits(&t, v3(1, 0, 1), down));
    CHECK(hits(&t, v3(0, 1, 1), down));
    CHECK(!hits(&t, v3(0.5, below0, 1), down));
    CHECK(!hits(&t, v3(below0, 0.5, 1), down));
    CHECK(!hits(&t, v3(0.5, NEXTAFTER((rt_real)0.5, 1), 1), down));
    CHECK(!hits(&t, v3(NEXTAFTER((rt_real)1, 2), 0, 1), down));
}

static void test_triangle_misses_beside_behind_parallel_and_beyond_t_max(void)
{
    rt_triangle t = unit_triangle();
    rt_hit h;
    CHECK(!hits(&t, v3(0.6, 0.6, 1), v3(0, 0, -1)));  /* beyond the hypotenuse */
    CHECK(!hits(&t, v3(-0.1, 0.2, 1), v3(0, 0, -1))); /* beside a leg */
    CHECK(!hits(&t, v3(0.2, 0.2, 1), v3(0, 0, 1)));   /* behind the ray */
    CHECK(!hits(&t, v3(-1, 0.2, 0), v3(1, 0, 0)));    /* in its plane */
    CHECK(!hits(&t, v3(-1, 0.2, 1), v3(1, 0, 0)));    /* parallel above */
    CHECK(!rt_triangle_intersect(&t, rt_ray_make(v3(0.2, 0.2, 1), v3(0, 0, -1)), 0, 1, &h));
    CHECK(rt_triangle_intersect(&t, rt_ray_make(v3(0.2, 0.2, 1), v3(0, 0, -1)), 0, NEXTAFTER((rt_real)1, 2), &h));
    CHECK(!rt_triangle_intersect(&t, rt_ray_make(v3(0.2, 0.2, 1), v3(0, 0, -1)), 1, 5, &h));
    CHECK(!hits(&t, v3(0.2, 0.2, 1), v3(0, 0, 0))); /* no direction */
}

/* ---- numerical checks at many scales ---- */

static const rt_real scales[] = {(rt_real)1e-4, (rt_real)1e-2, 1, (rt_real)1e2, (rt_real)1e4, (rt_real)1e6};

/* Rays from a few sizes away aimed at random points of random triangles (at
 * offsets up to 100 sizes): t within 64 ulps of the plane's t in long double
 * where the ray meets the plane at 10 degrees or more (the bound grows as
 * 1 / cos at grazing angles); and the hit point within hit.error of the
 * exact plane, as sum |n_i| error_i, the bound rt_ray_spawn moves the origin
 * by, at any angle. */
static void test_triangle_t_matches_long_double_and_the_point_is_within_its_bound(void)
{
    uint64_t rng = 0x7269616e676c65u;
    int k, i, misses = 0, t_bad = 0, p_bad = 0, steep = 0;
    double worst = 0;
    for (k = 0; k < 6; k++)
        for (i = 0; i < 2000; i++) {
            aimed a = rng_aimed(&rng, scales[k], 100, 0.01);
            rt_triangle t = a.t;
            rt_vec3 o = a.o, d = rt_vec3_sub(a.target, o);
            rt_hit h;
            ld tr, n[3], len, dist, bound, cosine;
            if (!rt_triangle_intersect(&t, rt_ray_make(o, d), 0, RT_INFINITY, &h)) {
                misses++;
                continue;
            }
            tr = ld_plane(&t, o, d, n);
            len = sqrtl(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
            cosine = fabsl(n[0] * d.x + n[1] * d.y + n[2] * d.z) / (len * rt_vec3_length(d));
            if (cosine >= 0.17L) {
                double u = (double)(fabsl((ld)h.t - tr) / (EPS * fabsl(tr)));
                steep++;
                worst = u > worst ? u : worst;
                t_bad += u > 64;
            }
            dist = fabsl(n[0] * ((ld)h.point.x - t.a.x) + n[1] * ((ld)h.point.y - t.a.y) +
                         n[2] * ((ld)h.point.z - t.a.z)) / len;
            bound = (fabsl(n[0]) * h.error.x + fabsl(n[1]) * h.error.y + fabsl(n[2]) * h.error.z) / len;
            p_bad += dist > bound;
        }
    /* aimed inside by 1% of the weights: none may miss */
    CHECK(misses == 0);
    CHECK(steep > 8000);
    CHECK(t_bad == 0);
    CHECK(p_bad == 0);
    if (misses || t_bad || p_bad)
        printf("  misses %d, t off %d (worst %.1f eps), points beyond their bound %d\n", misses, t_bad, worst, p_bad);
}

/* A tetrahedron's four faces, wound outward, from four vertices (of any
 * order: the faces are wound by the side the fourth vertex is on). */
static void tetrahedron(const rt_vec3 v[4], rt_triangle face[4])
{
    static const int f[4][4] = {{0, 1, 2, 3}, {0, 3, 1, 2}, {0, 2, 3, 1}, {1, 3, 2, 0}};
    int i;
    for (i = 0; i < 4; i++) {
        rt_vec3 a = v[f[i][0]], b = v[f[i][1]], c = v[f[i][2]], opposite = v[f[i][3]];
        rt_vec3 n = rt_vec3_cross(rt_vec3_sub(b, a), rt_vec3_sub(c, a));
        face[i] = rt_vec3_dot(n, rt_vec3_sub(opposite, a)) < 0 ? tri(a, b, c) : tri(a, c, b);
    }
}

/* (b - a) x (c - a) . (p - a) in long double: negative where p is on the
 * inner side of a face wound outward. */
static ld ld_orient(const rt_triangle *f, rt_vec3 p)
{
    ld e1[3] = {(ld)f->b.x - f->a.x, (ld)f->b.y - f->a.y, (ld)f->b.z - f->a.z};
    ld e2[3] = {(ld)f->c.x - f->a.x, (ld)f->c.y - f->a.y, (ld)f->c.z - f->a.z};
    ld q[3] = {(ld)p.x - f->a.x, (ld)p.y - f->a.y, (ld)p.z - f->a.z};
    return (e1[1] * e2[2] - e1[2] * e2[1]) * q[0] + (e1[2] * e2[0] - e1[0] * e2[2]) * q[1] +
           (e1[0] * e2[1] - e1[1] * e2[0]) * q[2];
}

/* Rays from inside a closed tetrahedron, aimed at points of its edges
 * (rounded, so a little to either side of an edge) and at its vertices,
 * always leave through a face, from its inner side: a ray through an edge
 * two faces share never passes between them, at every scale and at
 * offsets up to 1e5 sizes. */
static void test_triangle_rays_through_shared_edges_and_vertices_never_pass_between(void)
{
    static const int edge[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
    uint64_t rng = 0x65646765u;
    int k, i, through = 0, inward = 0, rays = 0;
    for (k = 0; k < 6; k++)
        for (i = 0; i < 20000; i++) {
            rt_real sc = scales[k];
            rt_vec3 centre = rt_vec3_scale(rng_unit(&rng), sc * rng_range(&rng, 0, 1e5)), v[4], o, target;
            rt_triangle face[4];
            rt_real w[4], sum = 0;
            int j, e = (int)(rng_next(&rng) % 6);
            bool any = false;
            for (j = 0; j < 4; j++) {
                v[j] = rt_vec3_add_scaled(centre, rng_unit(&rng), sc);
                w[j] = rng_range(&rng, 0.1, 1);
                sum += w[j];
            }
            if (rt_vec3_dot(rt_vec3_cross(rt_vec3_sub(v[1], v[0]), rt_vec3_sub(v[2], v[0])), rt_vec3_sub(v[3], v[0])) ==
                0)
                continue;
            tetrahedron(v, face);
            /* an origin inside (weights of at least 0.1 / 4), a target on an
             * edge, at a vertex one time in eight */
            o = rt_vec3_scale(v[0], w[0] / sum);
            for (j = 1; j < 4; j++)
                o = rt_vec3_add_scaled(o, v[j], w[j] / sum);
            if (i % 8 == 0)
                target = v[edge[e][0]];
            else {
                rt_real s = rng_range(&rng, 0, 1);
                target = rt_vec3_add(rt_vec3_scale(v[edge[e][0]], 1 - s), rt_vec3_scale(v[edge[e][1]], s));
            }
            /* rounded to rt_real, the origin must still be inside, by a
             * millionth of the vertices' own distances from the faces */
            for (j = 0; j < 4; j++) {
                ld deepest = 0;
                int m;
                for (m = 0; m < 4; m++)
                    deepest = fminl(deepest, ld_orient(&face[j], v[m]));
                if (!(ld_orient(&face[j], o) < 1e-6L * deepest))
                    break;
            }
            if (j < 4)
                continue;
            rays++;
            for (j = 0; j < 4; j++) {
                rt_hit h;
                if (rt_triangle_intersect(&face[j], rt_ray_make(o, rt_vec3_sub(target, o)), 0, RT_INFINITY, &h)) {
                    any = true;
                    inward += h.outside;
                }
            }
            through += !any;
        }
    CHECK(rays > 100000);
    CHECK(through == 0);
    CHECK(inward == 0);
    if (through || inward)
        printf("  %d of %d rays passed between two faces; %d hits from outside\n", through, rays, inward);
}

/* Random hits at every scale; rays spawned from them in random directions
 * on both sides never find the triangle they leave (t_min 0). */
static void test_spawned_ray_does_not_hit_its_own_triangle(void)
{
    uint64_t rng = 0x737061776eu;
    int k, i, again = 0, n = 0;
    for (k = 0; k < 6; k++)
        for (i = 0; i < 2000; i++) {
            aimed a = rng_aimed(&rng, scales[k], 1000, 0);
            rt_triangle t = a.t;
            rt_vec3 o = a.o, target = a.target;
            rt_hit h, h2;
            int j;
            if (!rt_triangle_intersect(&t, rt_ray_make(o, rt_vec3_sub(target, o)), 0, RT_INFINITY, &h))
                continue;
            for (j = 0; j < 8; j++) {
                rt_vec3 dir = rng_unit(&rng);
                rt_ray s = rt_ray_spawn(&h, dir);
                n++;
                again += rt_triangle_intersect(&t, s, 0, RT_INFINITY, &h2);
            }
        }
    CHECK(n > 80000);
    CHECK(again == 0);
    if (again)
        printf("  %d of %d spawned rays hit the triangle they left\n", again, n);
}

/* A hit on an edge or at a vertex is moved into the triangle by the
 * clearance, 8 (error bound + 4 EPS x the longest edge's |x|+|y|+|z|): at
 * vertex a = (0, 0, 0) of the unit triangle the bound is 0 (every product
 * is 0), so the clearance is 8 x 4 EPS x 2 and the point lands at
 * (64 EPS, 64 EPS, 0), exactly (powers of two). On edge a-b at x = 0.5
 * only y moves, by at most the clearance. */
static void test_triangle_hit_on_an_edge_or_vertex_is_moved_inside_by_its_clearance(void)
{
    rt_triangle t = unit_triangle();
    rt_hit h;
    rt_real c;
    CHECK(rt_triangle_intersect(&t, rt_ray_make(v3(0, 0, 1), v3(0, 0, -1)), 0, RT_INFINITY, &h));
    CHECK(h.point.x == 64 * EPS && h.point.y == 64 * EPS && h.point.z == 0);
    CHECK(h.t == 1);
    CHECK(rt_triangle_intersect(&t, rt_ray_make(v3(0.5, 0, 1), v3(0, 0, -1)), 0, RT_INFINITY, &h));
    c = 8 * (h.error.x + h.error.y + h.error.z + 8 * EPS);
    CHECK(h.point.y > 0 && h.point.y <= c);
    CHECK(rt_real_fabs(h.point.x - (rt_real)0.5) <= c && h.point.z == 0);
    /* well inside, nothing moves: the weights of the ray's own test */
    CHECK(rt_triangle_intersect(&t, rt_ray_make(v3(0.5, 0.25, 1), v3(0, 0, -1)), 0, RT_INFINITY, &h));
    CHECK(h.point.x == (rt_real)0.5 && h.point.y == (rt_real)0.25);
}

/* Two faces meeting along the x axis (through at) at an angle (20, 45, 90
 * degrees), 64 sc in size (a ray spawned at the edge and moved off it by
 * the clearance, up to half of sc in float at offset 1e5, stays on them): F in
 * z = 0, G at the angle above it, the solid between them, both wound
 * outward. */
static void wedge(rt_real angle_deg, rt_real sc, rt_vec3 at, rt_triangle *f, rt_triangle *g)
{
    rt_real a = angle_deg * (rt_real)(3.14159265358979323846 / 180), s = 64 * sc;
    rt_vec3 p = rt_vec3_add(at, v3(-s, 0, 0)), q = rt_vec3_add(at, v3(s, 0, 0));
    rt_vec3 rf = rt_vec3_add(at, v3(0, s, 0)), rg = rt_vec3_add(at, v3(0, s * rt_real_cos(a), s * rt_real_sin(a)));
    *f = tri(p, rf, q); /* normal -z */
    *g = tri(p, q, rg); /* normal (0, -sin, cos) */
}

/* Rays from inside a wedge aimed at points of its edge (d rounded: just
 * to one side of it or the other) hit F or G, watertight; one spawned
 * back the way it came must meet neither (its origin, were it left within
 * its error bound of the edge, could lie outside the other face's plane),
 * and one spawned in the mirror direction, into the corner, must meet the
 * other face (not pass out through it), at scales 1e-4 to 1e6 and offsets
 * to 1e5 sizes. */
static void test_rays_spawned_at_a_wedge_edge_miss_or_meet_the_neighbour_as_they_should(void)
{
    static const rt_real angles[] = {20, 45, 90};
    uint64_t rng = 0x7765646765u;
    int k, j, i, n = 0, lost = 0, back = 0, missed = 0;
    for (j = 0; j < 3; j++)
        for (k = 0; k < 6; k++)
            for (i = 0; i < 300; i++) {
                rt_real sc = scales[k], a = angles[j] * (rt_real)(3.14159265358979323846 / 180);
                rt_vec3 at = rt_vec3_scale(v3(0.8, 0.5, 0.33), sc * (rt_real)(i % 3 == 0 ? 0 : i % 3 == 1 ? 1e2 : 1e5));
                rt_triangle face[2];
                rt_real x = sc * rng_range(&rng, -0.5, 0.5), r = sc * rng_range(&rng, 0.1, 0.6);
                rt_real w = a * rng_range(&rng, 0.2, 0.8);
                rt_vec3 target = rt_vec3_add(at, v3(x, 0, 0));
                rt_vec3 o = rt_vec3_add(at, v3(x + sc * rng_range(&rng, -0.3, 0.3), r * rt_real_cos(w),
                                               r * rt_real_sin(w)));
                rt_vec3 d = rt_vec3_sub(target, o);
                rt_hit h, h2;
                int m;
                wedge(angles[j], sc, at, &face[0], &face[1]);
                m = rt_triangle_intersect(&face[0], rt_ray_make(o, d), 0, RT_INFINITY, &h) ? 0
                    : rt_triangle_intersect(&face[1], rt_ray_make(o, d), 0, RT_INFINITY, &h) ? 1 : -1;
                if (m < 0) {
                    lost++;
                    continue;
                }
                n++;
                back += rt_triangle_intersect(&face[0], rt_ray_spawn(&h, rt_vec3_neg(d)), 0, RT_INFINITY, &h2) ||
                        rt_triangle_intersect(&face[1], rt_ray_spawn(&h, rt_vec3_neg(d)), 0, RT_INFINITY, &h2);
                missed += !rt_triangle_intersect(&face[1 - m], rt_ray_spawn(&h, rt_vec3_reflect(d, h.normal)), 0,
                                                 RT_INFINITY, &h2);
            }
    CHECK(lost == 0);
    CHECK(n == 5400);
    CHECK(back == 0);
    CHECK(missed == 0);
    if (lost || back || missed)
        printf("  %d rays passed the edge; of %d, %d spawned back met a face, %d mirrored missed the other\n", lost,
               n, back, missed);
}

/* ---- checks and the scene ---- */

static void test_triangle_checks_refuse_no_area_huge_and_nan(void)
{
    volatile rt_real zero = 0;
    rt_real nan = zero / zero;
    rt_triangle t = unit_triangle();
    rt_material m = rt_material_rough(v3(0.5, 0.5, 0.5), v3(0, 0, 0), 1);
    rt_scene *s = NULL;
    size_t n;
    CHECK_STATUS(rt_triangle_check(&t), RT_OK);
    t.c = v3(2, 0, 0); /* on the line through a and b */
    CHECK_STATUS(rt_triangle_check(&t), RT_ERR_INVALID_ARGUMENT);
    t = unit_triangle();
    t.b = t.a;
    CHECK_STATUS(rt_triangle_check(&t), RT_ERR_INVALID_ARGUMENT);
    t = unit_triangle();
    t.c.z = nan;
    CHECK_STATUS(rt_triangle_check(&t), RT_ERR_INVALID_ARGUMENT);
    t = unit_triangle();
    t.a.y = -2 * RT_TRIANGLE_MAX;
    CHECK_STATUS(rt_triangle_check(&t), RT_ERR_INVALID_ARGUMENT);
    t.a.y = -RT_TRIANGLE_MAX;
    CHECK_STATUS(rt_triangle_check(&t), RT_OK);
    /* thin, tiny and huge triangles with an area are kept */
    t = tri(v3(0, 0, 0), v3(1, 0, 0), v3(0.5, (rt_real)1e-6, 0));
    CHECK_STATUS(rt_triangle_check(&t), RT_OK);
    t = tri(v3(0, 0, 0), v3((rt_real)1e-15, 0, 0), v3(0, (rt_real)1e-15, 0));
    CHECK_STATUS(rt_triangle_check(&t), RT_OK);
    CHECK_STATUS(rt_scene_create(&s, NULL), RT_OK);
    if (!s)
        return;
    CHECK_STATUS(rt_scene_add_material(s, &m, NULL), RT_OK);
    CHECK_STATUS(rt_scene_add_triangle(s, unit_triangle()), RT_OK);
    t = unit_triangle();
    t.c = t.b;
    CHECK_STATUS(rt_scene_add_triangle(s, t), RT_ERR_INVALID_ARGUMENT);
    t = unit_triangle();
    t.material = 1; /* undefined */
    CHECK_STATUS(rt_scene_add_triangle(s, t), RT_ERR_INVALID_ARGUMENT);
    CHECK(rt_scene_triangles(s, &n) != NULL && n == 1);
    rt_scene_destroy(s);
}

/* The scene file's triangle is the API's, vertex for vertex. */
static void test_scene_file_triangle_is_the_api_triangle(void)
{
    const char *text = "camera eye 0 0 5 lookat 0 0 0 up 0 1 0 fov 40\n"
                       "material m rough kd 0.5 0.5 0.5 ks 0 0 0 shininess 1\n"
                       "triangle a 0 0 0  b 1 0 0  c 0 1 0.5  material m\n";
    rt_scene *s = NULL;
    rt_error e;
    size_t n = 0;
    const rt_triangle *t;
    CHECK_STATUS(rt_scene_parse(text, "inline", &s, NULL, &e), RT_OK);
    if (!s)
        return;
    t = rt_scene_triangles(s, &n);
    CHECK(n == 1);
    if (n == 1) {
        CHECK(t[0].a.x == 0 && t[0].b.x == 1 && t[0].c.y == 1 && t[0].c.z == (rt_real)0.5);
        CHECK(t[0].material == 0);
    }
    rt_scene_destroy(s);
}

int main(void)
{
    RUN(test_triangle_hit_from_above_is_t_1_at_weights_half_quarter_quarter);
    RUN(test_triangle_hit_from_below_is_not_outside_and_keeps_the_normal);
    RUN(test_triangle_oblique_hit_is_at_t_2_with_weights_from_the_point);
    RUN(test_triangle_normal_follows_the_winding);
    RUN(test_triangle_edges_and_vertices_hit_and_one_ulp_outside_misses);
    RUN(test_triangle_misses_beside_behind_parallel_and_beyond_t_max);
    RUN(test_triangle_t_matches_long_double_and_the_point_is_within_its_bound);
    RUN(test_triangle_rays_through_shared_edges_and_vertices_never_pass_between);
    RUN(test_spawned_ray_does_not_hit_its_own_triangle);
    RUN(test_triangle_hit_on_an_edge_or_vertex_is_moved_inside_by_its_clearance);
    RUN(test_rays_spawned_at_a_wedge_edge_miss_or_meet_the_neighbour_as_they_should);
    RUN(test_triangle_checks_refuse_no_area_huge_and_nan);
    RUN(test_scene_file_triangle_is_the_api_triangle);
    return check_summary("test_shape_triangle");
}
