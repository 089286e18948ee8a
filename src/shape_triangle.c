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
 * at any scale. A zero edge function counts as inside.
 *
 * A hit near an edge or a vertex is moved into the triangle, so that rays
 * spawned there meet the faces across the edge as the solid says (see
 * surface and surely_ahead).
 *
 * A smooth triangle is shaded with the normal interpolated from its
 * vertex normals at the hit's barycentric coordinates; its geometric
 * normal still says which side a ray arrived from and where a spawned ray
 * starts. */
#include <stddef.h>
#include <string.h>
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

/* The same for a vertex and an origin held as arrays, indexed by axis
 * (the ray-by-ray leaf's): each component is the same difference, so the
 * same bits. */
RTI_INLINE sheared shear_at(const rt_real *v, const rt_real *o, shear s)
{
    sheared r;
    r.zr = v[s.kz] - o[s.kz];
    r.x = (v[s.kx] - o[s.kx]) + s.sx * r.zr;
    r.y = (v[s.ky] - o[s.ky]) + s.sy * r.zr;
    r.z = s.sz * r.zr;
    return r;
}

/* The test's result: the sheared vertices, the edge functions, their sum
 * and t; inside: the ray meets the triangle's plane within the interval
 * through its inside or an edge; hit: and |t| is beyond its rounding
 * bound. */
typedef struct crossing {
    sheared p0, p1, p2;
    rt_real e0, e1, e2, det, t;
    bool inside, hit;
} crossing;

/* The edge functions, the inside test and t of the sheared vertices. */
RTI_INLINE crossing crossing_edges(sheared p0, sheared p1, sheared p2, rt_real t_min, rt_real t_max)
{
    crossing r;
    bool neg, pos;
    rt_real num;
    r.p0 = p0, r.p1 = p1, r.p2 = p2;
    r.e0 = p1.x * p2.y - p1.y * p2.x;
    r.e1 = p2.x * p0.y - p2.y * p0.x;
    r.e2 = p0.x * p1.y - p0.y * p1.x;
    neg = (r.e0 < 0) | (r.e1 < 0) | (r.e2 < 0);
    pos = (r.e0 > 0) | (r.e1 > 0) | (r.e2 > 0);
    r.det = r.e0 + r.e1 + r.e2;
    num = r.e0 * p0.z + r.e1 * p1.z + r.e2 * p2.z;
    r.t = num / (r.det != 0 ? r.det : 1);
    r.inside = !(neg & pos) & (r.det != 0) & (r.t > t_min) & (r.t < t_max);
    r.hit = false;
    return r;
}

/* True if |t| is beyond the bound on its rounding. Near t = 0 the sign of
 * t is not known: a hit with |t| within the bound on the rounding of t is
 * refused unless surely_ahead (below) finds it ahead, so a ray spawned
 * from the triangle cannot find it again. The bound follows the operations (pbrt-v4's, for this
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
RTI_INLINE bool crossing_beyond_bound(const crossing *r)
{
    rt_real zmax, rmax, xmax, ymax, emax, dz, dx, dy, de, dt;
    zmax = rt_vec3_max_abs(rt_vec3_make(r->p0.z, r->p1.z, r->p2.z));
    rmax = rt_vec3_max_abs(rt_vec3_make(r->p0.zr, r->p1.zr, r->p2.zr));
    xmax = rt_vec3_max_abs(rt_vec3_make(r->p0.x, r->p1.x, r->p2.x));
    ymax = rt_vec3_max_abs(rt_vec3_make(r->p0.y, r->p1.y, r->p2.y));
    emax = rt_vec3_max_abs(rt_vec3_make(r->e0, r->e1, r->e2));
    dz = rti_gamma(3) * zmax;
    dx = rti_gamma(5) * (xmax + rmax);
    dy = rti_gamma(5) * (ymax + rmax);
    de = 2 * (rti_gamma(2) * xmax * ymax + dy * xmax + dx * ymax);
    dt = 3 * (rti_gamma(3) * emax * zmax + de * zmax + dz * emax) / rt_real_fabs(r->det != 0 ? r->det : 1);
    return rt_real_fabs(r->t) > dt;
}

/* The ray o + t d (of shear s) against triangle a, b, c, inside
 * (t_min, t_max); no branch. */
RTI_INLINE crossing crossing_of(rt_vec3 a, rt_vec3 b, rt_vec3 c, rt_vec3 o, shear s, rt_real t_min, rt_real t_max)
{
    crossing r = crossing_edges(shear_vertex(a, o, s), shear_vertex(b, o, s), shear_vertex(c, o, s), t_min, t_max);
    r.hit = r.inside & crossing_beyond_bound(&r);
    return r;
}

/* Where the test finds the ray inside but cannot tell the sign of t (the
 * origin within rounding of the plane): true if the ray still surely runs
 * towards the plane, told by the plane's own equation, t = n.(v - o) / n.d,
 * with n = (u - v) x (w - v) at the vertex v opposite the longest edge
 * (its angle the widest, so n loses the fewest digits). With A = |u - v| x
 * |w - v| (the cross product's products taken in magnitude), n is off by
 * gamma(5) A at most, n.(v - o) by gamma(10) A.|v - o| and n.d by gamma(8)
 * A.|d| (two differences, the products, the sums); when both are beyond
 * their bounds, t's sign is theirs. A ray spawned from a face is moved off
 * its plane, away from the direction it leaves in, by the hit's bound, so
 * this finds that face behind; it finds ahead the neighbour a ray spawned
 * into the corner of an edge meets a few bounds on. */
static bool surely_ahead(rt_vec3 a, rt_vec3 b, rt_vec3 c, rt_vec3 o, rt_vec3 d)
{
    rt_real ab = rt_vec3_length2(rt_vec3_sub(b, a)), bc = rt_vec3_length2(rt_vec3_sub(c, b)),
            ca = rt_vec3_length2(rt_vec3_sub(a, c));
    rt_vec3 v = bc >= ab && bc >= ca ? a : ca >= ab ? b : c;
    rt_vec3 u = bc >= ab && bc >= ca ? b : ca >= ab ? c : a;
    rt_vec3 w = bc >= ab && bc >= ca ? c : ca >= ab ? a : b;
    rt_vec3 e1 = rt_vec3_sub(u, v), e2 = rt_vec3_sub(w, v), m1 = rt_vec3_abs(e1), m2 = rt_vec3_abs(e2);
    rt_vec3 n = rt_vec3_cross(e1, e2), to = rt_vec3_sub(v, o);
    rt_vec3 mag = rt_vec3_make(m1.y * m2.z + m1.z * m2.y, m1.z * m2.x + m1.x * m2.z, m1.x * m2.y + m1.y * m2.x);
    rt_real num = rt_vec3_dot(n, to), den = rt_vec3_dot(n, d);
    rt_real num_bound = rti_gamma(10) * rt_vec3_dot(mag, rt_vec3_abs(to));
    rt_real den_bound = rti_gamma(8) * rt_vec3_dot(mag, rt_vec3_abs(d));
    return rt_real_fabs(num) > num_bound && rt_real_fabs(den) > den_bound && (num > 0) == (den > 0);
}

/* The test's verdict: a hit if t is surely beyond its bound, or, within
 * it, surely ahead by the plane. */
RTI_INLINE bool crossing_accepts(const crossing *x, rt_vec3 a, rt_vec3 b, rt_vec3 c, rt_vec3 o, rt_vec3 d)
{
    return x->hit || (x->inside && surely_ahead(a, b, c, o, d));
}

/* Vertex normal i of a smooth triangle. */
static rt_vec3 vertex_normal(const rt_triangle *tr, int i)
{
    return rt_vec3_make((rt_real)tr->n[i][0], (rt_real)tr->n[i][1], (rt_real)tr->n[i][2]);
}

/* The shading normal at barycentric coordinates b: the vertex normals so
 * weighted, made unit; g, the geometric normal, for a flat triangle or
 * where they cancel. */
static rt_vec3 shading_of(const rt_triangle *tr, const rt_real b[3], rt_vec3 g)
{
    rt_vec3 n;
    if (!tr->smooth)
        return g;
    n = rt_vec3_add(rt_vec3_add(rt_vec3_scale(vertex_normal(tr, 0), b[0]), rt_vec3_scale(vertex_normal(tr, 1), b[1])),
                    rt_vec3_scale(vertex_normal(tr, 2), b[2]));
    return rt_vec3_max_abs(n) > 0 ? rti_unit(n) : g;
}

/* (b - a) x (c - a): its length is twice the area. */
static rt_vec3 area_normal(rt_vec3 a, rt_vec3 b, rt_vec3 c)
{
    return rt_vec3_cross(rt_vec3_sub(b, a), rt_vec3_sub(c, a));
}

/* How many error bounds a hit point is kept from each edge (see surface). */
#define EDGE_CLEARANCE 8

/* The sum of the magnitudes of v's components (at least its length). */
RTI_INLINE rt_real sum_abs(rt_vec3 v)
{
    v = rt_vec3_abs(v);
    return v.x + v.y + v.z;
}

/* Barycentric coordinates b, each raised to at least the share m_i that
 * puts the point a clearance c from the edge opposite vertex i, c being
 * EDGE_CLEARANCE times err (a bound on the point's distance from the
 * exact hit) plus 4 rounding steps of the longest edge; what a coordinate
 * gains the largest gives. m_i is at most 1/4, so on a triangle too small
 * for the clearance the point goes no further than towards its middle.
 * n is the triangle's area_normal. False if no coordinate moved. */
static bool clear_of_edges(const rt_triangle *tr, rt_vec3 n, rt_real err, rt_real b[3])
{
    rt_vec3 e[3];
    rt_real l1[3], longest, c, twice_area;
    bool moved = false;
    int i;
    e[0] = rt_vec3_sub(tr->c, tr->b), e[1] = rt_vec3_sub(tr->a, tr->c), e[2] = rt_vec3_sub(tr->b, tr->a);
    l1[0] = sum_abs(e[0]), l1[1] = sum_abs(e[1]), l1[2] = sum_abs(e[2]);
    longest = l1[0] > l1[1] ? (l1[0] > l1[2] ? l1[0] : l1[2]) : (l1[1] > l1[2] ? l1[1] : l1[2]);
    c = EDGE_CLEARANCE * (err + 4 * RT_REAL_EPSILON * longest);
    /* the distance from edge i is b_i times the height, twice_area / |e_i|;
     * with |n| >= its largest component and |e_i| <= l1_i, most points are
     * seen to be clear without a square root */
    if (b[0] * rt_vec3_max_abs(n) >= c * l1[0] && b[1] * rt_vec3_max_abs(n) >= c * l1[1] &&
        b[2] * rt_vec3_max_abs(n) >= c * l1[2])
        return false;
    twice_area = rt_vec3_length(n);
    for (i = 0; i < 3; i++) {
        rt_real m = c * rt_vec3_length(e[i]) / twice_area;
        m = m < (rt_real)0.25 ? m : (rt_real)0.25;
        if (b[i] < m) {
            int big = b[0] >= b[1] ? (b[0] >= b[2] ? 0 : 2) : (b[1] >= b[2] ? 1 : 2);
            b[big] -= m - b[i];
            b[i] = m;
            moved = true;
        }
    }
    return moved;
}

/* The point of barycentric coordinates b, with pbrt-v4's bound gamma(n)
 * sum |b_i v_i| on its distance from the exact surface. */
RTI_INLINE void surface_point(const rt_triangle *tr, const rt_real b[3], int n, rti_surface *at)
{
    rt_vec3 p0 = rt_vec3_scale(tr->a, b[0]), p1 = rt_vec3_scale(tr->b, b[1]), p2 = rt_vec3_scale(tr->c, b[2]);
    at->point = rt_vec3_add(rt_vec3_add(p0, p1), p2);
    at->error = rti_error_sum3(rti_gamma(n), p0, rti_gamma(n), p1, rti_gamma(n), p2);
}

/* The surface where the ray o + t d meets the triangle: the point from the
 * barycentric coordinates e_i / det of the ray's own test, so that it lies
 * on the triangle, within gamma(7) sum |b_i v_i| of the exact hit (the b_i
 * carry the test's rounding).
 *
 * A hit that close to an edge or a vertex is moved, in the plane, to
 * EDGE_CLEARANCE times that bound from each edge (two more roundings, of
 * the coordinates moved, in its bound). Left within its bound of an edge,
 * the point may lie outside the plane of the face across it; a ray spawned
 * from there into the solid, where the two meet at an angle of 90 degrees
 * or less, then meets that face at once, and one spawned into the corner
 * of a concave edge may miss it. Kept clear, the spawned origin is inside
 * the plane of every neighbour meeting the face at an angle a of 15
 * degrees or more (the distance in the plane, 8 bounds, times sin a, beats
 * the offset along the normal, one bound, times cos a, plus the point's own
 * bound: 8 sin a > cos a + 1), and in front of one meeting it concave. The
 * clearance's floor, 4 rounding steps of the longest edge, keeps a point
 * computed exactly (a bound of 0, at a vertex at the origin) clear too, by
 * more than the plane test of surely_ahead resolves. */
static rti_surface surface(const rt_triangle *tr, rt_vec3 o, rt_vec3 d)
{
    crossing x = crossing_of(tr->a, tr->b, tr->c, o, shear_of(d), -RT_REAL_MAX, RT_REAL_MAX);
    rt_real inv = 1 / (x.det != 0 ? x.det : 1), b[3];
    rt_vec3 n = area_normal(tr->a, tr->b, tr->c);
    rti_surface at;
    b[0] = x.e0 * inv, b[1] = x.e1 * inv, b[2] = x.e2 * inv;
    surface_point(tr, b, 7, &at);
    if (clear_of_edges(tr, n, at.error.x + at.error.y + at.error.z, b))
        surface_point(tr, b, 9, &at);
    at.normal = rti_unit(n); /* the unit outward normal */
    at.shading = shading_of(tr, b, at.normal);
    return at;
}

static void finish(const void *shape, const rt_ray *r, rt_real t, int part, rt_hit *hit)
{
    const rt_triangle *tr = shape;
    rti_surface at = surface(tr, r->origin, r->direction);
    (void)part;
    rti_hit_set(hit, t, &at, tr->material, RT_SHAPE_TRIANGLE, r->direction);
}

bool rt_triangle_intersect(const rt_triangle *tr, rt_ray r, rt_real t_min, rt_real t_max, rt_hit *hit)
{
    crossing x = crossing_of(tr->a, tr->b, tr->c, r.origin, shear_of(r.direction), t_min, t_max);
    if (!crossing_accepts(&x, tr->a, tr->b, tr->c, r.origin, r.direction))
        return false;
    finish(tr, &r, x.t, 0, hit);
    return true;
}

bool rt_triangle_barycentrics(const rt_triangle *tr, rt_ray r, rt_real *t, rt_real b[3])
{
    crossing x = crossing_of(tr->a, tr->b, tr->c, r.origin, shear_of(r.direction), 0, RT_REAL_MAX);
    if (!crossing_accepts(&x, tr->a, tr->b, tr->c, r.origin, r.direction))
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

/* Ray by ray: the same test, the bound on t computed only where the ray
 * meets the triangle inside the interval (few of the triangles a leaf
 * holds). */
static int leaf(const void *data, rti_query *q, uint32_t first, uint32_t count)
{
    const packed *tris = data;
    shear s = shear_of(q->d);
    rt_real o[3];
    uint32_t i;
    int hits = 0;
    o[0] = q->o.x, o[1] = q->o.y, o[2] = q->o.z;
    for (i = first; i < first + count; i++) {
        const rt_real *v = tris[i].v;
        crossing x = crossing_edges(shear_at(v, o, s), shear_at(v + 3, o, s), shear_at(v + 6, o, s), q->t_min, q->t_max);
        if (x.inside && (crossing_beyond_bound(&x) ||
                         surely_ahead(vertex(&tris[i], 0), vertex(&tris[i], 1), vertex(&tris[i], 2), q->o, q->d))) {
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
    uint32_t m = 0;
    size_t i;
    RTI_SIMD_OR_M
    for (i = 0; i < lanes; i++) {
        crossing x = crossing_of(a, b, c, rt_vec3_make(ox[i], oy[i], oz[i]),
                                 shear_of(rt_vec3_make(dx[i], dy[i], dz[i])), t_min[i], t_max[i]);
        m |= (uint32_t)(x.inside & !x.hit);
        rti_lane_hit(x.hit, x.t, k, stop, &t_max[i], &index[i], &hits[i], &active[i]);
    }
    if (!m)
        return;
    /* lanes where t was within its bound (rays spawned near the triangle):
     * the plane decides, lane by lane */
    for (i = 0; i < lanes; i++) {
        rt_vec3 o = rt_vec3_make(ox[i], oy[i], oz[i]), d = rt_vec3_make(dx[i], dy[i], dz[i]);
        crossing x = crossing_of(a, b, c, o, shear_of(d), t_min[i], t_max[i]);
        if (x.inside && !x.hit)
            rti_lane_hit(surely_ahead(a, b, c, o, d), x.t, k, stop, &t_max[i], &index[i], &hits[i], &active[i]);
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
    return rt_vec3_max_abs(area_normal(tr->a, tr->b, tr->c)) > 0;
}

/* Flat, or smooth with three usable normals. */
static bool shading_valid(const rt_triangle *tr, rti_refusal *why)
{
    static const char *const field[3] = {"na", "nb", "nc"};
    int i;
    if (tr->smooth == 0)
        return true;
    if (tr->smooth != 1)
        return rti_refuse(why, "smooth", 0, false, RTI_RULE_INT_RANGE, 0, 1, NULL);
    for (i = 0; i < 3; i++)
        if (!rti_check_direction(vertex_normal(tr, i), field[i], why))
            return false;
    return true;
}

static bool valid(const rt_triangle *tr, rti_refusal *why)
{
    return in_range(tr, why) && (has_area(tr) || rti_refuse(why, "c", 0, true, RTI_RULE_COLLINEAR, 0, 0, "a and b")) &&
           shading_valid(tr, why);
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

/* ---- making triangles, adding meshes ---- */

static void normal_store(float out[3], rt_vec3 n)
{
    out[0] = (float)n.x, out[1] = (float)n.y, out[2] = (float)n.z;
}

rt_triangle rt_triangle_make(rt_vec3 a, rt_vec3 b, rt_vec3 c, uint32_t material)
{
    rt_triangle t;
    memset(&t, 0, sizeof t);
    t.a = a;
    t.b = b;
    t.c = c;
    t.material = material;
    return t;
}

/* Unit n[0..3) into t, which is then smooth; a normal with no direction is
 * stored as given, for the check to refuse. */
static void normals_put(rt_triangle *t, const rt_vec3 n[3])
{
    int i;
    for (i = 0; i < 3; i++)
        normal_store(t->n[i], rt_vec3_is_finite(n[i]) && rt_vec3_max_abs(n[i]) > 0 ? rti_unit(n[i]) : n[i]);
    t->smooth = 1;
}

rt_triangle rt_triangle_make_smooth(rt_vec3 a, rt_vec3 b, rt_vec3 c, rt_vec3 na, rt_vec3 nb, rt_vec3 nc,
                                    uint32_t material)
{
    rt_triangle t = rt_triangle_make(a, b, c, material);
    rt_vec3 n[3];
    n[0] = na, n[1] = nb, n[2] = nc;
    normals_put(&t, n);
    return t;
}

/* The weight of face a, b, c in the normal at a (Max 1999): (b - a) x
 * (c - a) / (|b - a|^2 |c - a|^2), the face's direction times the sine of
 * its angle at a over the lengths of its edges there; the sum over a
 * vertex's faces is exact where they lie on a sphere. Zero where it does
 * not exist. */
static rt_vec3 corner_weight(rt_vec3 a, rt_vec3 b, rt_vec3 c)
{
    rt_vec3 e1 = rt_vec3_sub(b, a), e2 = rt_vec3_sub(c, a);
    rt_real l1 = rt_vec3_length(e1), l2 = rt_vec3_length(e2);
    rt_vec3 w;
    if (!(l1 > 0) || !(l2 > 0))
        return rt_vec3_splat(0);
    w = rt_vec3_scale(rt_vec3_cross(rt_vec3_scale(e1, 1 / l1), rt_vec3_scale(e2, 1 / l2)), 1 / (l1 * l2));
    return rt_vec3_is_finite(w) ? w : rt_vec3_splat(0);
}

/* Where corner k (0, 1, 2) of face f is in a mesh's index arrays, as the
 * triangle has its corners: b and c swapped if mirrored. */
static size_t corner_of(size_t f, int k, bool mirror)
{
    return 3 * f + (size_t)(mirror && k ? 3 - k : k);
}

/* The normal at each vertex from the faces around it, into vn (n_vertices,
 * zeroed), over the placed vertices p. */
static void vertex_normals(const rt_mesh *m, const rt_vec3 *p, bool mirror, rt_vec3 *vn)
{
    size_t f;
    int k;
    for (f = 0; f < m->n_faces; f++)
        for (k = 0; k < 3; k++) {
            uint32_t a = m->faces[corner_of(f, k, mirror)], b = m->faces[corner_of(f, (k + 1) % 3, mirror)],
                     c = m->faces[corner_of(f, (k + 2) % 3, mirror)];
            vn[a] = rt_vec3_add(vn[a], corner_weight(p[a], p[b], p[c]));
        }
}

/* Face f as a triangle over the placed vertices p (wound back if
 * mirrored), with its material and, unless flat, its normals: the file's,
 * placed, where it has them, else vn's (NULL: none). A face whose file
 * normals point against its winding's normal is wound the other way; one
 * with a normal of no direction stays flat. */
static rt_triangle mesh_face(const rt_mesh *m, const rt_vec3 *p, const rt_vec3 *vn, size_t f, bool mirror,
                             const rt_transform *xf, rt_mesh_shading shading, uint32_t material,
                             const uint32_t *group_material)
{
    const uint32_t *fn = m->face_normals ? m->face_normals + 3 * f : NULL;
    uint32_t g = m->face_group ? m->face_group[f] : UINT32_MAX, mat = material, v[3], nv[3];
    bool file = fn && fn[0] != UINT32_MAX && fn[1] != UINT32_MAX && fn[2] != UINT32_MAX;
    rt_vec3 n[3], t;
    rt_triangle tr;
    int k;
    if (group_material && g < m->n_groups && group_material[g] != UINT32_MAX)
        mat = group_material[g];
    for (k = 0; k < 3; k++) {
        v[k] = m->faces[corner_of(f, k, mirror)];
        nv[k] = file ? m->face_normals[corner_of(f, k, mirror)] : UINT32_MAX;
    }
    tr = rt_triangle_make(p[v[0]], p[v[1]], p[v[2]], mat);
    if (shading == RT_MESH_SHADING_FLAT || (!file && !vn))
        return tr;
    for (k = 0; k < 3; k++) {
        n[k] = file ? rt_transform_normal(xf, m->normals[nv[k]]) : vn[v[k]];
        if (!rt_vec3_is_finite(n[k]) || !(rt_vec3_max_abs(n[k]) > 0))
            return tr;
        n[k] = rti_unit(n[k]);
    }
    if (file && rt_vec3_dot(rt_vec3_add(rt_vec3_add(n[0], n[1]), n[2]), area_normal(tr.a, tr.b, tr.c)) < 0) {
        t = tr.b, tr.b = tr.c, tr.c = t;
        t = n[1], n[1] = n[2], n[2] = t;
    }
    normals_put(&tr, n);
    return tr;
}

/* Every index of the mesh in range. */
static bool mesh_indices_valid(const rt_mesh *m)
{
    size_t i;
    for (i = 0; i < 3 * m->n_faces; i++)
        if (m->faces[i] >= m->n_vertices ||
            (m->face_normals && m->face_normals[i] != UINT32_MAX && m->face_normals[i] >= m->n_normals))
            return false;
    return true;
}

/* The faces need vertex normals made from the mesh: asked to be smooth,
 * and some face has none from the file. */
static bool needs_vertex_normals(const rt_mesh *m, rt_mesh_shading shading)
{
    size_t f;
    if (shading != RT_MESH_SHADING_SMOOTH)
        return false;
    for (f = 0; f < m->n_faces; f++) {
        const uint32_t *fn = m->face_normals ? m->face_normals + 3 * f : NULL;
        if (!fn || fn[0] == UINT32_MAX || fn[1] == UINT32_MAX || fn[2] == UINT32_MAX)
            return true;
    }
    return false;
}

rt_status rti_scene_add_mesh(rt_scene *s, const rt_mesh *m, const rt_transform *xf, uint32_t material,
                             const uint32_t *group_material, rt_mesh_shading shading, size_t *dropped, size_t *face,
                             rti_refusal *why)
{
    rti_shape_array *arr = &s->shapes[RT_SHAPE_TRIANGLE];
    size_t before = arr->count, i, n_dropped = 0, vn_bytes = 0;
    rt_transform id = rt_transform_identity();
    rt_status st = RT_OK;
    rt_vec3 *p, *vn = NULL;
    bool mirror;
    if (!xf)
        xf = &id;
    if (rt_transform_check(xf) != RT_OK || (unsigned)shading > (unsigned)RT_MESH_SHADING_FLAT ||
        !mesh_indices_valid(m))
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
    if (needs_vertex_normals(m, shading)) {
        vn_bytes = m->n_vertices * sizeof *vn;
        if (!(vn = rti_mem_alloc(&s->alloc, vn_bytes)))
            st = RT_ERR_NO_MEMORY;
        for (i = 0; vn && i < m->n_vertices; i++)
            vn[i] = rt_vec3_splat(0);
        if (vn)
            vertex_normals(m, p, mirror, vn);
    }
    for (i = 0; i < m->n_faces && st == RT_OK; i++) {
        rt_triangle t = mesh_face(m, p, vn, i, mirror, xf, shading, material, group_material);
        if (face)
            *face = i;
        if (!in_range(&t, why))
            st = RT_ERR_INVALID_ARGUMENT;
        else if (!has_area(&t))
            n_dropped++;
        else
            st = rti_scene_add_shape(s, RT_SHAPE_TRIANGLE, &t, why);
    }
    rti_mem_free(&s->alloc, vn, vn_bytes);
    rti_mem_free(&s->alloc, p, m->n_vertices * sizeof *p);
    if (st != RT_OK) {
        arr->count = before;
        return st;
    }
    if (dropped)
        *dropped = n_dropped;
    s->dropped_faces += n_dropped;
    return RT_OK;
}

size_t rt_scene_dropped_faces(const rt_scene *s)
{
    return s ? s->dropped_faces : 0;
}

rt_status rt_scene_add_mesh(rt_scene *s, const rt_mesh *m, const rt_transform *xf, uint32_t material,
                            const uint32_t *group_material, rt_mesh_shading shading, size_t *dropped)
{
    return rti_scene_add_mesh(s, m, xf, material, group_material, shading, dropped, NULL, NULL);
}
