/* Tests of smooth shading: a flat shape's shading normal is its geometric
 * normal to the bit; a smooth triangle's is its vertex normals blended by
 * the hit's barycentric coordinates; bad normals are refused; the readers
 * keep a file's normals with the corners that name them, through
 * triangulation; rt_scene_add_mesh places them by the inverse transpose,
 * winds a face the way its normals point, makes vertex normals that are
 * exact on a sphere, and drops them when asked for flat faces; and a
 * visible face of a smooth mirror is never black: every ray that meets a
 * convex smooth mirror from outside brings back the background. */
#include <math.h>
#include <string.h>
#include "raytrace.h"
#include "check.h"
#include "shorthand.h"

/* Stored (float) normals are unit to about 1e-7; blends of them to a few
 * times that. */
#define NORMAL_TOL 1e-6

static rt_vec3 unit(rt_vec3 v)
{
    return rt_vec3_scale(v, 1 / rt_vec3_length(v));
}

static rt_vec3 stored_normal(const rt_triangle *t, int i)
{
    return v3((rt_real)t->n[i][0], (rt_real)t->n[i][1], (rt_real)t->n[i][2]);
}

#define CHECK_VEC_NEAR(a, b, tol)            \
    do {                                     \
        rt_vec3 va_ = (a), vb_ = (b);        \
        CHECK_NEAR(va_.x, vb_.x, tol);       \
        CHECK_NEAR(va_.y, vb_.y, tol);       \
        CHECK_NEAR(va_.z, vb_.z, tol);       \
    } while (0)

static bool same_bits(rt_vec3 a, rt_vec3 b)
{
    return memcmp(&a, &b, sizeof a) == 0;
}

static void test_flat_shapes_shade_with_their_geometric_normal(void)
{
    rt_triangle t = rt_triangle_make(v3(0, 0, 0), v3(1, 0, 0), v3(0, 1, 0), 0);
    rt_sphere s = sphere(v3(0, 0, 0), 1, 0);
    rt_hit h;
    CHECK(rt_triangle_intersect(&t, rt_ray_make(v3((rt_real)0.2, (rt_real)0.3, 1), v3(0, 0, -1)), 0, 10, &h));
    CHECK(same_bits(h.shading, h.normal));
    CHECK(rt_sphere_intersect(&s, rt_ray_make(v3((rt_real)0.3, (rt_real)0.1, 5), unit(v3((rt_real)0.01, 0, -1))), 0,
                              10, &h));
    CHECK(same_bits(h.shading, h.normal));
}

/* At the point (0.25, 0.25, 0) of the triangle (0,0,0), (1,0,0), (0,1,0)
 * the weights are 1/2, 1/4, 1/4: the shading normal is the unit blend of
 * the vertex normals with them; the geometric one stays +z. */
static void test_smooth_triangle_blends_its_vertex_normals_by_the_weights(void)
{
    rt_vec3 na = v3(0, 0, 1), nb = v3(1, 0, 1), nc = v3(0, 2, 2);
    rt_triangle t = rt_triangle_make_smooth(v3(0, 0, 0), v3(1, 0, 0), v3(0, 1, 0), na, nb, nc, 0);
    rt_vec3 want = unit(rt_vec3_add(rt_vec3_add(rt_vec3_scale(unit(na), (rt_real)0.5),
                                                rt_vec3_scale(unit(nb), (rt_real)0.25)),
                                    rt_vec3_scale(unit(nc), (rt_real)0.25)));
    rt_hit h;
    CHECK(t.smooth == 1);
    CHECK_VEC_NEAR(stored_normal(&t, 1), unit(nb), NORMAL_TOL);
    CHECK_STATUS(rt_triangle_check(&t), RT_OK);
    CHECK(rt_triangle_intersect(&t, rt_ray_make(v3((rt_real)0.25, (rt_real)0.25, 2), v3(0, 0, -1)), 0, 10, &h));
    CHECK(h.t == 2 && h.normal.x == 0 && h.normal.y == 0 && h.normal.z == 1);
    CHECK_VEC_NEAR(h.shading, want, NORMAL_TOL);
    /* at a vertex, that vertex's normal, blended at the point's own weights:
     * the clearance moves a hit there a few hundred EPS into the triangle */
    CHECK(rt_triangle_intersect(&t, rt_ray_make(v3(1, 0, 2), v3(0, 0, -1)), 0, 10, &h));
    CHECK(h.point.x < 1 && h.point.x > 1 - 256 * RT_REAL_EPSILON && h.point.y > 0 &&
          h.point.y < 256 * RT_REAL_EPSILON);
    want = unit(rt_vec3_add(rt_vec3_add(rt_vec3_scale(unit(na), 1 - h.point.x - h.point.y),
                                        rt_vec3_scale(unit(nb), h.point.x)),
                            rt_vec3_scale(unit(nc), h.point.y)));
    CHECK_VEC_NEAR(h.shading, want, NORMAL_TOL);
    CHECK_VEC_NEAR(h.shading, unit(nb), NORMAL_TOL + 256 * RT_REAL_EPSILON);
}

static void test_smooth_triangle_checks_refuse_unusable_normals(void)
{
    volatile rt_real zero = 0;
    rt_vec3 z = v3(0, 0, 1), a = v3(0, 0, 0), b = v3(1, 0, 0), c = v3(0, 1, 0);
    rt_triangle t = rt_triangle_make_smooth(a, b, c, z, v3(0, 0, 0), z, 0);
    CHECK_STATUS(rt_triangle_check(&t), RT_ERR_INVALID_ARGUMENT);
    t = rt_triangle_make_smooth(a, b, c, z, z, v3(0, zero / zero, 1), 0);
    CHECK_STATUS(rt_triangle_check(&t), RT_ERR_INVALID_ARGUMENT);
    t = rt_triangle_make_smooth(a, b, c, z, z, z, 0);
    CHECK_STATUS(rt_triangle_check(&t), RT_OK);
    t.smooth = 2;
    CHECK_STATUS(rt_triangle_check(&t), RT_ERR_INVALID_ARGUMENT);
}

/* A quad whose corners name normals 4, 3, 2, 1 is split into two faces
 * that keep each corner's normal; a face with one corner naming none has
 * no normals at all. */
static void test_obj_normals_stay_with_their_corners_through_triangulation(void)
{
    const char *text = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
                       "vn 0 0 1\nvn 0 0.1 1\nvn 0.1 0 1\nvn 0.1 0.1 1\n"
                       "f 1//4 2//3 3//2 4//1\n"
                       "f 1//1 2 3//1\n";
    rt_mesh m;
    rt_error e;
    size_t f, k;
    CHECK_STATUS(rt_mesh_parse_obj(text, strlen(text), "n.obj", NULL, &m, &e), RT_OK);
    CHECK(m.n_normals == 4 && m.n_faces == 3 && m.face_normals != NULL);
    if (m.n_faces == 3 && m.face_normals) {
        for (f = 0; f < 2; f++)
            for (k = 0; k < 3; k++)
                CHECK(m.face_normals[3 * f + k] == 3 - m.faces[3 * f + k]);
        CHECK(m.face_normals[6] == UINT32_MAX && m.face_normals[7] == UINT32_MAX && m.face_normals[8] == UINT32_MAX);
        CHECK(m.normals[1].y == (rt_real)0.1 && m.normals[1].z == 1);
    }
    rt_mesh_free(&m);
    CHECK_STATUS(rt_mesh_parse_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1 2 3\n", 40, "f.obj", NULL, &m, &e),
                 RT_OK);
    CHECK(m.n_normals == 1 && m.face_normals == NULL);
    rt_mesh_free(&m);
}

static void test_ply_vertex_normals_are_read_for_the_faces(void)
{
    const char *text = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                       "property float z\nproperty float nz\nproperty float nx\nproperty float ny\n"
                       "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
                       "0 0 0 1 0 0\n1 0 0 1 0.5 0\n0 1 0 1 0 0.25\n3 0 1 2\n";
    rt_mesh m;
    rt_error e;
    CHECK_STATUS(rt_mesh_parse_ply(text, strlen(text), "n.ply", NULL, &m, &e), RT_OK);
    CHECK(m.n_normals == 3 && m.face_normals != NULL);
    if (m.n_normals == 3 && m.face_normals) {
        CHECK(m.normals[1].x == (rt_real)0.5 && m.normals[1].y == 0 && m.normals[1].z == 1);
        CHECK(m.normals[2].y == (rt_real)0.25);
        CHECK(m.face_normals[0] == 0 && m.face_normals[1] == 1 && m.face_normals[2] == 2);
    }
    rt_mesh_free(&m);
}

/* The one face of a mesh, added with the transform and shading given. */
static bool add_one(const char *obj, const rt_transform *xf, rt_mesh_shading shading, rt_triangle *out)
{
    rt_material mat = rt_material_rough(v3(0.5, 0.5, 0.5), v3(0, 0, 0), 1);
    rt_scene *s = NULL;
    rt_mesh m;
    rt_error e;
    const rt_triangle *t;
    size_t n = 0;
    bool ok;
    if (rt_mesh_parse_obj(obj, strlen(obj), "one.obj", NULL, &m, &e) != RT_OK || rt_scene_create(&s, NULL) != RT_OK) {
        rt_mesh_free(&m);
        return false;
    }
    ok = rt_scene_add_material(s, &mat, NULL) == RT_OK &&
         rt_scene_add_mesh(s, &m, xf, 0, NULL, shading, NULL) == RT_OK && (t = rt_scene_triangles(s, &n)) && n == 1;
    if (ok)
        *out = t[0];
    rt_mesh_free(&m);
    rt_scene_destroy(s);
    return ok;
}

/* The face a (1,0,0), b (0,1,0), c (1,0,1) lies in x + y = 1, normal
 * (1,1,0); scaled by (2,1,1) it lies in x/2 + y = 1, normal (1/2,1,0): the
 * file's normal placed, as the inverse transpose places it, is the placed
 * face's normal. Flat shading keeps no normals. */
static void test_mesh_normals_are_placed_perpendicular_to_the_placed_face(void)
{
    const char *obj = "v 1 0 0\nv 0 1 0\nv 1 0 1\nvn 1 1 0\nf 1//1 2//1 3//1\n";
    rt_transform xf = rt_transform_identity();
    rt_triangle t;
    xf.scale = v3(2, 1, 1);
    CHECK(add_one(obj, &xf, RT_MESH_SHADING_FILE, &t));
    CHECK(t.smooth == 1);
    CHECK_VEC_NEAR(stored_normal(&t, 0), unit(v3((rt_real)0.5, 1, 0)), NORMAL_TOL);
    CHECK_VEC_NEAR(stored_normal(&t, 2), unit(rt_vec3_cross(rt_vec3_sub(t.b, t.a), rt_vec3_sub(t.c, t.a))),
                   NORMAL_TOL);
    CHECK(add_one(obj, &xf, RT_MESH_SHADING_FLAT, &t));
    CHECK(t.smooth == 0);
}

/* A face wound clockwise seen from +z, whose normals point to +z, is wound
 * the other way: its outward side is the side its normals give. */
static void test_mesh_face_is_wound_the_way_its_normals_point(void)
{
    rt_triangle t;
    rt_vec3 g;
    CHECK(add_one("v 0 0 0\nv 0 1 0\nv 1 0 0\nvn 0 0 1\nf 1//1 2//1 3//1\n", NULL, RT_MESH_SHADING_FILE, &t));
    g = rt_vec3_cross(rt_vec3_sub(t.b, t.a), rt_vec3_sub(t.c, t.a));
    CHECK(g.z > 0 && t.smooth == 1);
    /* without normals the winding stands */
    CHECK(add_one("v 0 0 0\nv 0 1 0\nv 1 0 0\nf 1 2 3\n", NULL, RT_MESH_SHADING_FILE, &t));
    g = rt_vec3_cross(rt_vec3_sub(t.b, t.a), rt_vec3_sub(t.c, t.a));
    CHECK(g.z < 0 && t.smooth == 0);
}

static const char OCTAHEDRON[] = "v 1 0 0\nv -1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\nv 0 0 -1\n"
                                 "f 1 3 5\nf 3 2 5\nf 2 4 5\nf 4 1 5\nf 3 1 6\nf 2 3 6\nf 4 2 6\nf 1 4 6\n";

/* An octahedron of scene material 0 added smooth (vertex normals made
 * from its faces) into a scene of one mirror, black ambient and a white
 * background, committed. */
static rt_scene *smooth_octahedron(rt_mesh_shading shading)
{
    rt_material gold = rt_material_reflective(v3((rt_real)0.17, (rt_real)0.35, (rt_real)1.5), v3(3.1, 2.7, 1.9));
    rt_scene *s = NULL;
    rt_mesh m;
    rt_error e;
    rt_status st = rt_mesh_parse_obj(OCTAHEDRON, strlen(OCTAHEDRON), "oct.obj", NULL, &m, &e);
    if (st == RT_OK)
        st = rt_scene_create(&s, NULL);
    if (st == RT_OK)
        st = rt_scene_add_material(s, &gold, NULL);
    if (st == RT_OK)
        st = rt_scene_add_mesh(s, &m, NULL, 0, NULL, shading, NULL);
    if (st == RT_OK)
        st = rt_scene_set_ambient(s, v3(0, 0, 0));
    if (st == RT_OK)
        st = rt_scene_set_background(s, v3(1, 1, 1));
    if (st == RT_OK)
        st = rt_scene_commit(s);
    rt_mesh_free(&m);
    if (st != RT_OK) {
        rt_scene_destroy(s);
        return NULL;
    }
    return s;
}

/* Its vertices lie on the unit sphere: the normal made at each is the
 * vertex itself (the weights are exact on a sphere). */
static void test_smooth_mesh_vertex_normals_of_an_octahedron_point_from_its_centre(void)
{
    rt_scene *s = smooth_octahedron(RT_MESH_SHADING_SMOOTH);
    const rt_triangle *t;
    size_t n = 0, i;
    int k;
    CHECK(s != NULL);
    if (!s)
        return;
    t = rt_scene_triangles(s, &n);
    CHECK(n == 8);
    for (i = 0; i < n; i++) {
        CHECK(t[i].smooth == 1);
        for (k = 0; k < 3; k++)
            CHECK_VEC_NEAR(stored_normal(&t[i], k), k == 0 ? t[i].a : k == 1 ? t[i].b : t[i].c, NORMAL_TOL);
    }
    rt_scene_destroy(s);
}

/* A ray that meets the convex mirror from outside mirrors off it and, the
 * mirror ray leaving on the outward side, meets nothing again: it brings
 * back the white background times the Fresnel factor, never black. Its
 * shading normals lean up to 55 degrees from the faces', so without the
 * correction a grazing ray's mirror direction would point into the solid
 * and be lost there. Rays from 8 directions, 48 x 48 each. */
static void test_visible_smooth_mirror_is_never_black(void)
{
    rt_scene *s = smooth_octahedron(RT_MESH_SHADING_SMOOTH);
    rt_render_options opts;
    int dir, x, y, hits = 0, black = 0;
    CHECK(s != NULL);
    if (!s)
        return;
    rt_render_options_default(&opts);
    for (dir = 0; dir < 8; dir++) {
        rt_real ang = (rt_real)0.37 + (rt_real)dir * (rt_real)0.785;
        rt_vec3 eye = v3(4 * cos(ang), (rt_real)0.9 * (dir % 3) - 1, 4 * sin(ang));
        rt_vec3 w = unit(rt_vec3_neg(eye)), u = unit(rt_vec3_cross(w, v3(0, 1, 0))), v = rt_vec3_cross(u, w);
        for (y = 0; y < 48; y++)
            for (x = 0; x < 48; x++) {
                rt_real sx = ((rt_real)x + (rt_real)0.5) / 24 - 1, sy = ((rt_real)y + (rt_real)0.5) / 24 - 1;
                rt_ray r = rt_ray_make(eye, unit(rt_vec3_add(w, rt_vec3_add(rt_vec3_scale(u, (rt_real)0.3 * sx),
                                                                             rt_vec3_scale(v, (rt_real)0.3 * sy)))));
                rt_hit h;
                rt_vec3 c;
                if (!rt_scene_intersect(s, r, 0, RT_INFINITY, &h))
                    continue;
                hits++;
                CHECK_STATUS(rt_trace(s, &opts, r, 0, NULL, &c), RT_OK);
                black += !(c.x > (rt_real)0.05 && c.y > (rt_real)0.05 && c.z > (rt_real)0.05);
            }
    }
    CHECK(hits > 2000);
    CHECK(black == 0);
    if (black)
        printf("  %d of %d rays on the mirror came back dark\n", black, hits);
    rt_scene_destroy(s);
}

int main(void)
{
    RUN(test_flat_shapes_shade_with_their_geometric_normal);
    RUN(test_smooth_triangle_blends_its_vertex_normals_by_the_weights);
    RUN(test_smooth_triangle_checks_refuse_unusable_normals);
    RUN(test_obj_normals_stay_with_their_corners_through_triangulation);
    RUN(test_ply_vertex_normals_are_read_for_the_faces);
    RUN(test_mesh_normals_are_placed_perpendicular_to_the_placed_face);
    RUN(test_mesh_face_is_wound_the_way_its_normals_point);
    RUN(test_smooth_mesh_vertex_normals_of_an_octahedron_point_from_its_centre);
    RUN(test_visible_smooth_mirror_is_never_black);
    return check_summary("test_smooth");
}
