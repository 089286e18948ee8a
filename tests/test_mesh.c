/* Tests of meshes: the PLY reader (text and both byte orders read alike,
 * elements and properties skipped, errors at a line and column or a byte,
 * data cut short anywhere), the OBJ reader (every statement and corner form,
 * negative indices, CRLF, continuations, no final newline, polygons split
 * into faces that cover them exactly, convex or not, usemtl groups), the
 * corpus of broken files in tests/models/bad/ (each names its expected
 * LINE:COLUMN: message on its first line), the transform's order, and
 * rt_scene_add_mesh (faces with no area dropped and counted, mirroring
 * keeps the outward side, a refused mesh leaves the scene unchanged), and
 * the scene file's mesh statement. */
#include <stdio.h>
#include <string.h>
#include "raytrace.h"
#include "check.h"
#include "counting.h"
#include "shorthand.h"

static rt_status parse(const char *text, rt_mesh *m, rt_error *e)
{
    return rt_mesh_parse_obj(text, strlen(text), "t.obj", NULL, m, e);
}

/* Twice the area of face f of m projected on z = 0, signed (> 0 seen from +z
 * counter-clockwise). */
static double face_turn(const rt_mesh *m, size_t f)
{
    rt_vec3 a = m->vertices[m->faces[3 * f]], b = m->vertices[m->faces[3 * f + 1]], c = m->vertices[m->faces[3 * f + 2]];
    return ((double)b.x - a.x) * ((double)c.y - a.y) - ((double)b.y - a.y) * ((double)c.x - a.x);
}

/* The area the faces of m cover, seen from +z; -1 if one of them does not
 * turn counter-clockwise (the polygon's way). */
static double covered_area(const rt_mesh *m)
{
    double sum = 0;
    size_t f;
    for (f = 0; f < m->n_faces; f++) {
        if (!(face_turn(m, f) > 0))
            return -1;
        sum += face_turn(m, f) / 2;
    }
    return sum;
}

static void test_obj_reads_vertices_faces_and_every_corner_form(void)
{
    const char *text = "# a comment\r\n"
                       "v 0 0 0\r\n"
                       "v 1 0 0 1\r\n"       /* w, ignored */
                       "v 1 1 0 0.5 0.5 0.5\r\n" /* a colour, ignored */
                       "v 0 1 0\r\n"
                       "vt 0 0\nvt 1 0 0\nvn 0 0 1\n"
                       "o thing\ng part\ns 1\nmtllib x.mtl\n"
                       "f 1 2 3\n"
                       "f 1/1 3/2 4/1\n"
                       "f 1//1 2//1 \\\n 4//1\n" /* continued */
                       "f -4/-2/-1 -3/2/1 -1/1/1"; /* no final newline */
    rt_mesh m;
    rt_error e;
    CHECK_STATUS(parse(text, &m, &e), RT_OK);
    CHECK(m.n_vertices == 4 && m.n_faces == 4 && m.face_group == NULL && m.n_groups == 0);
    CHECK(m.vertices[2].x == 1 && m.vertices[2].y == 1 && m.vertices[2].z == 0);
    CHECK(m.ignored_line == 12);
    if (m.n_faces == 4) {
        CHECK(m.faces[0] == 0 && m.faces[1] == 1 && m.faces[2] == 2);
        CHECK(m.faces[3] == 0 && m.faces[4] == 2 && m.faces[5] == 3);
        CHECK(m.faces[6] == 0 && m.faces[7] == 1 && m.faces[8] == 3);
        CHECK(m.faces[9] == 0 && m.faces[10] == 1 && m.faces[11] == 3);
    }
    rt_mesh_free(&m);
}

/* A convex hexagon is a fan of 4 faces; a concave "L" of 6 corners is 4
 * faces too, each turning the polygon's way, whose areas sum to the L's (3). */
static void test_obj_polygons_become_faces_that_cover_them(void)
{
    const char *hex = "v 2 0 0\nv 1 1.7 0\nv -1 1.7 0\nv -2 0 0\nv -1 -1.7 0\nv 1 -1.7 0\nf 1 2 3 4 5 6\n";
    const char *ell = "v 0 0 0\nv 2 0 0\nv 2 1 0\nv 1 1 0\nv 1 2 0\nv 0 2 0\nf 1 2 3 4 5 6\n";
    rt_mesh m;
    rt_error e;
    size_t f;
    CHECK_STATUS(parse(hex, &m, &e), RT_OK);
    CHECK(m.n_faces == 4);
    for (f = 0; f < m.n_faces; f++)
        CHECK(m.faces[3 * f] == 0);
    rt_mesh_free(&m);
    CHECK_STATUS(parse(ell, &m, &e), RT_OK);
    CHECK(m.n_faces == 4);
    CHECK(covered_area(&m) == 3);
    rt_mesh_free(&m);
}

/* A concave polygon of 8 corners, four of them reflex, whose fan from its
 * first corner (itself reflex) would leave it: its 6 faces all turn the
 * polygon's way and cover its area (shoelace: 8). */
static void test_obj_concave_polygon_wound_the_other_way(void)
{
    const char *arrow = "v 1 1 0\nv 0 3 0\nv 2 2 0\nv 4 3 0\nv 3 1 0\nv 4 -1 0\nv 2 0 0\nv 0 -1 0\n"
                        "f 1 8 7 6 5 4 3 2\n";
    rt_mesh m;
    rt_error e;
    CHECK_STATUS(parse(arrow, &m, &e), RT_OK);
    CHECK(m.n_faces == 6);
    CHECK(covered_area(&m) == 8);
    rt_mesh_free(&m);
}

/* OBJ text of a 100-corner polygon: the corners at radius 1, or every
 * other one at 0.5 (a star, 50 of its corners reflex), into buf. */
static void polygon_text(char *buf, size_t size, bool star)
{
    size_t n = 0;
    int i;
    for (i = 0; i < 100; i++) {
        double a = 2 * 3.14159265358979323846 * i / 100, r = star && i % 2 ? 0.5 : 1;
        n += (size_t)snprintf(buf + n, size - n, "v %.17g %.17g 0\n", r * cos(a), r * sin(a));
    }
    n += (size_t)snprintf(buf + n, size - n, "f");
    for (i = 1; i <= 100; i++)
        n += (size_t)snprintf(buf + n, size - n, " %d", i);
    snprintf(buf + n, size - n, "\n");
}

/* Polygons of more corners than the splitter keeps on its stack (64): a
 * convex one is a fan of 98 faces, a star is cut into 98 ears that turn
 * its way; both cover the shoelace area. A bow tie, which has no ear, is
 * finished as a fan: 2 faces. */
static void test_obj_polygons_of_100_corners_and_one_with_no_ear(void)
{
    static char text[8192];
    int star;
    for (star = 0; star < 2; star++) {
        rt_mesh m;
        rt_error e;
        double shoelace = 0;
        size_t i;
        polygon_text(text, sizeof text, star != 0);
        CHECK_STATUS(parse(text, &m, &e), RT_OK);
        CHECK(m.n_faces == 98);
        for (i = 0; i < m.n_vertices; i++) {
            rt_vec3 p = m.vertices[i], q = m.vertices[(i + 1) % m.n_vertices];
            shoelace += ((double)p.x * q.y - (double)q.x * p.y) / 2;
        }
        CHECK_REL(covered_area(&m), shoelace, 1e-12);
        rt_mesh_free(&m);
    }
    {
        rt_mesh m;
        rt_error e;
        CHECK_STATUS(parse("v 0 0 0\nv 1 1 0\nv 1 0 0\nv 0 1 0\nf 1 2 3 4\n", &m, &e), RT_OK);
        CHECK(m.n_faces == 2);
        rt_mesh_free(&m);
    }
}

/* Reading an OBJ with normals, groups and a 100-corner polygon, and a
 * binary PLY, and adding each smooth to a scene, with every allocation
 * failed in turn: each failure is RT_ERR_NO_MEMORY with "out of memory",
 * the mesh is left empty, the scene unchanged, and nothing leaks. */
static void test_every_allocation_failure_reading_and_adding_a_mesh_is_clean(void)
{
    static char text[8192];
    const char *path[2] = {NULL, "examples/models/icosphere.ply"};
    int which;
    polygon_text(text, sizeof text, true);
    strcat(text, "vn 0 0 1\nusemtl a\nf 1//1 2//1 3//1\nusemtl b\nf 1//1 3//1 4//1\n");
    for (which = 0; which < 2; which++) {
        long k;
        bool all = true, done = false;
        for (k = 1; k < 100000 && !done; k++) {
            counting c;
            rt_allocator a = counting_allocator(&c);
            rt_material mat = rt_material_rough(v3(0.5, 0.5, 0.5), v3(0, 0, 0), 1);
            rt_load_options lo;
            rt_scene *s = NULL;
            rt_mesh m;
            rt_error e;
            rt_status st;
            size_t n = 0;
            c.fail_at = k;
            memset(&lo, 0, sizeof lo);
            lo.alloc = &a;
            st = which == 0 ? rt_mesh_parse_obj(text, strlen(text), "big.obj", &a, &m, &e)
                            : rt_mesh_load(path[which], &lo, &m, &e);
            if (st != RT_OK) { /* the read failed: an empty mesh, and why */
                if (st != RT_ERR_NO_MEMORY || m.n_faces != 0 || m.vertices != NULL ||
                    strcmp(e.message, "out of memory") != 0) {
                    printf("  failing allocation %ld: %s (%s)\n", k, rt_status_string(st), e.message);
                    all = false;
                }
            } else if ((st = rt_scene_create(&s, &a)) == RT_OK && (st = rt_scene_add_material(s, &mat, NULL)) == RT_OK) {
                st = rt_scene_add_mesh(s, &m, NULL, 0, NULL, RT_MESH_SHADING_SMOOTH, NULL);
                rt_scene_triangles(s, &n);
                if (st == RT_OK)
                    done = n > 0;
                else if (n != 0) /* a refused mesh leaves the scene as it was */
                    all = false;
            }
            if (st != RT_OK && st != RT_ERR_NO_MEMORY)
                all = false;
            rt_scene_destroy(s);
            rt_mesh_free(&m);
            if (c.bytes != 0 || c.blocks != 0) {
                printf("  failing allocation %ld: %lld bytes in %ld blocks left\n", k, c.bytes, c.blocks);
                all = false;
            }
        }
        CHECK(done && k > 5);
        CHECK(all);
    }
}

/* The calls refuse what is not there. */
static void test_mesh_calls_refuse_missing_arguments(void)
{
    rt_mesh m;
    rt_error e;
    CHECK_STATUS(rt_mesh_parse_obj("v 0 0 0\n", 8, "a.obj", NULL, NULL, &e), RT_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(rt_mesh_parse_obj(NULL, 8, "a.obj", NULL, &m, NULL), RT_ERR_INVALID_ARGUMENT);
    CHECK(m.n_vertices == 0 && m.vertices == NULL);
    rt_mesh_free(&m);
    CHECK_STATUS(rt_mesh_parse_ply(NULL, 0, "a.ply", NULL, &m, NULL), RT_ERR_PARSE); /* empty: not a PLY file */
    rt_mesh_free(&m);
    CHECK_STATUS(rt_mesh_load(NULL, NULL, &m, &e), RT_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(rt_mesh_load("examples/models/torus.obj", NULL, NULL, NULL), RT_ERR_INVALID_ARGUMENT);
    rt_mesh_free(&m);
    rt_mesh_free(NULL);
}

static void test_obj_usemtl_groups_the_faces_that_follow(void)
{
    const char *text = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nusemtl red\nf 1 2 3\nusemtl blue\nf 3 2 1\n"
                       "usemtl red\nf 1 3 2\n";
    rt_mesh m;
    rt_error e;
    CHECK_STATUS(parse(text, &m, &e), RT_OK);
    CHECK(m.n_faces == 4 && m.n_groups == 2 && m.face_group != NULL);
    if (m.face_group && m.n_groups == 2) {
        CHECK(m.face_group[0] == UINT32_MAX && m.face_group[1] == 0 && m.face_group[2] == 1 && m.face_group[3] == 0);
        CHECK(strcmp(rt_mesh_group_name(&m, 0), "red") == 0 && strcmp(rt_mesh_group_name(&m, 1), "blue") == 0);
    }
    rt_mesh_free(&m);
}

/* ---- the broken-file corpus ---- */

static const char *const bad_models[] = {
    "continuation_column.obj", "corner_four_parts.obj",   "index_not_a_number.obj",  "index_out_of_range.obj",
    "index_zero.obj",          "malformed_number.obj",    "negative_index_out_of_range.obj",
    "normal_out_of_range.obj", "texture_out_of_range.obj", "too_few_corners.obj",    "unknown_statement.obj",
    "usemtl_no_name.obj",      "vertex_eight_numbers.obj", "vertex_nan.obj",         "vertex_two_numbers.obj",
};

static void test_each_broken_model_gives_its_error(void)
{
    size_t i;
    for (i = 0; i < sizeof bad_models / sizeof bad_models[0]; i++) {
        char path[256], first[256], want[256], got[512];
        int line = 0, col = 0, off = 0;
        FILE *f;
        rt_mesh m;
        rt_error e;
        snprintf(path, sizeof path, "tests/models/bad/%s", bad_models[i]);
        f = fopen(path, "rb");
        CHECK(f != NULL);
        if (!f)
            continue;
        first[0] = '\0';
        if (!fgets(first, sizeof first, f))
            first[0] = '\0';
        fclose(f);
        first[strcspn(first, "\n")] = '\0';
        CHECK(sscanf(first, "# expect: %d:%d: %n", &line, &col, &off) == 2 && off > 0);
        snprintf(want, sizeof want, "%s", first + off);
        CHECK_STATUS(rt_mesh_load(path, NULL, &m, &e), RT_ERR_PARSE);
        CHECK(m.n_vertices == 0 && m.n_faces == 0 && m.vertices == NULL);
        rt_error_format(&e, got, sizeof got);
        if (e.line != line || e.column != col || strncmp(e.message, want, strlen(want)) != 0) {
            CHECK(!"the error is as expected");
            printf("  %s: got '%s', want %d:%d: %s\n", path, got, line, col, want);
        }
        rt_mesh_free(&m);
    }
}

static void test_mesh_load_refuses_unknown_formats_and_missing_files(void)
{
    rt_mesh m;
    rt_error e;
    CHECK_STATUS(rt_mesh_load("tests/models/bad/none.obj", NULL, &m, &e), RT_ERR_IO);
    CHECK(strncmp(e.message, "cannot open", 11) == 0);
    CHECK_STATUS(rt_mesh_load("examples/scenes/seed.scene", NULL, &m, &e), RT_ERR_IO);
    CHECK(strstr(e.message, "unknown model format") != NULL);
    CHECK_STATUS(rt_mesh_load("examples/models/torus.obj", NULL, &m, &e), RT_OK);
    CHECK(m.n_vertices == 48 * 24 && m.n_faces == 2 * 48 * 24 && m.n_groups == 2);
    rt_mesh_free(&m);
}

/* ---- PLY ---- */

/* A PLY file of 5 vertices (with a skipped colour and a signed byte) and
 * two faces, a triangle and a quad, then an element the reader skips; as
 * text or as binary of either byte order. */
static size_t ply_file(int fmt, char *buf, size_t cap)
{
    static const double xyz[5][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.5, 0.5, -2.25}};
    static const int face[2][5] = {{3, 0, 1, 4}, {4, 0, 1, 2, 3}};
    const char *fmts[3] = {"ascii", "binary_little_endian", "binary_big_endian"};
    size_t n = (size_t)snprintf(buf, cap,
                                "ply\r\nformat %s 1.0\ncomment made by test_mesh\nelement vertex 5\nproperty double x\n"
                                "property float y\nproperty uchar red\nproperty float z\nproperty char s\n"
                                "element face 2\nproperty list uchar uint vertex_index\nelement edge 1\n"
                                "property int a\nproperty list ushort short b\nend_header\n",
                                fmts[fmt]);
    int i, j;
    for (i = 0; i < 5; i++) {
        if (fmt == 0)
            n += (size_t)snprintf(buf + n, cap - n, "%g %g 200 %g -3\n", xyz[i][0], xyz[i][1], xyz[i][2]);
        else {
            /* bytes from the values' bit patterns, by shifts: the same
             * file whatever the host's byte order */
            unsigned char b[8 + 4 + 1 + 4 + 1];
            double d = xyz[i][0];
            float fy = (float)xyz[i][1], fz = (float)xyz[i][2];
            uint64_t u64;
            uint32_t u32;
            int k;
            memcpy(&u64, &d, 8);
            for (k = 0; k < 8; k++)
                b[fmt == 1 ? k : 7 - k] = (unsigned char)(u64 >> (8 * k));
            memcpy(&u32, &fy, 4);
            for (k = 0; k < 4; k++)
                b[8 + (fmt == 1 ? k : 3 - k)] = (unsigned char)(u32 >> (8 * k));
            b[12] = 200;
            memcpy(&u32, &fz, 4);
            for (k = 0; k < 4; k++)
                b[13 + (fmt == 1 ? k : 3 - k)] = (unsigned char)(u32 >> (8 * k));
            b[17] = (unsigned char)0xfd; /* -3 */
            memcpy(buf + n, b, sizeof b);
            n += sizeof b;
        }
    }
    for (i = 0; i < 2; i++) {
        if (fmt == 0) {
            n += (size_t)snprintf(buf + n, cap - n, "%d", face[i][0]);
            for (j = 1; j <= face[i][0]; j++)
                n += (size_t)snprintf(buf + n, cap - n, " %d", face[i][j]);
            n += (size_t)snprintf(buf + n, cap - n, "\n");
        } else {
            buf[n++] = (char)face[i][0];
            for (j = 1; j <= face[i][0]; j++) {
                uint32_t u = (uint32_t)face[i][j];
                int k;
                for (k = 0; k < 4; k++)
                    buf[n++] = (char)((u >> (8 * (fmt == 1 ? k : 3 - k))) & 0xff);
            }
        }
    }
    if (fmt == 0)
        n += (size_t)snprintf(buf + n, cap - n, "7 2 -1 -2\n");
    else {
        static const unsigned char le[] = {7, 0, 0, 0, 2, 0, 0xff, 0xff, 0xfe, 0xff};
        static const unsigned char be[] = {0, 0, 0, 7, 0, 2, 0xff, 0xff, 0xff, 0xfe};
        memcpy(buf + n, fmt == 1 ? le : be, sizeof le);
        n += sizeof le;
    }
    return n;
}

static void test_ply_text_and_both_byte_orders_read_the_same_mesh(void)
{
    char buf[1024];
    int fmt;
    for (fmt = 0; fmt < 3; fmt++) {
        size_t n = ply_file(fmt, buf, sizeof buf);
        rt_mesh m;
        rt_error e;
        char msg[600];
        rt_status st = rt_mesh_parse_ply(buf, n, "t.ply", NULL, &m, &e);
        CHECK_STATUS(st, RT_OK);
        if (st != RT_OK) {
            rt_error_format(&e, msg, sizeof msg);
            printf("  format %d: %s\n", fmt, msg);
            continue;
        }
        CHECK(m.n_vertices == 5 && m.n_faces == 3 && m.face_group == NULL);
        if (m.n_vertices == 5 && m.n_faces == 3) {
            CHECK(m.vertices[4].x == 0.5 && m.vertices[4].y == 0.5 && m.vertices[4].z == -2.25);
            CHECK(m.faces[0] == 0 && m.faces[1] == 1 && m.faces[2] == 4);
            CHECK(m.faces[3] == 0 && m.faces[4] == 1 && m.faces[5] == 2);
            CHECK(m.faces[6] == 0 && m.faces[7] == 2 && m.faces[8] == 3);
        }
        rt_mesh_free(&m);
        /* cut short anywhere in the data (text: by more than its last
         * newline and digit): an error, never a read past the end */
        for (n -= fmt == 0 ? 3 : 1; n > 300; n -= 7)
            CHECK_STATUS(rt_mesh_parse_ply(buf, n, "t.ply", NULL, &m, &e), RT_ERR_PARSE);
    }
}

static void test_ply_errors_name_the_line_column_or_byte(void)
{
    static const struct {
        const char *text;
        int line, column;
        const char *message;
    } bad[] = {
        {"plx\n", 1, 1, "not a PLY file"},
        {"ply\nformat ascii 2.0\n", 2, 14, "expected the format version 1.0"},
        {"ply\nformat ascii 1.0\nelement vertex 1\nproperty half x\n", 4, 10, "unknown property type"},
        {"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
         "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n",
         13, 7, "vertex index out of range"},
        {"ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\n"
         "end_header\n0 zero 0\n", 8, 3, "expected a finite number"},
        {"ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nend_header\n0 0\n", 0, 0,
         "the vertex element needs x, y and z"},
        {"ply\nformat ascii 1.0\nelement face 1\nproperty list uchar int vertex_indices\nelement vertex 1\n"
         "property float x\nproperty float y\nproperty float z\nend_header\n3 0 0 0\n0 0 0\n", 0, 0,
         "the face element must come after the vertex element"},
        {"ply\nformat binary_little_endian 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
         "property float z\nend_header\n\1\2\3\4\5", 0, 0, "at byte 119: the data ends early"},
        {"ply\nformat ascii 1.0\nelement vertex 1\n", 4, 1, "no end_header"},
        /* the header, line by line */
        {"ply\nformat ascii 1.0\nproperty float x\n", 3, 1, "a property before any element"},
        {"ply\nformat ascii 1.0\nelement vertex 1\nproperty\n", 4, 9, "expected a property type"},
        {"ply\nformat ascii 1.0\nelement face 1\nproperty list float int vertex_indices\n", 4, 15,
         "expected an integer type for a list's count"},
        {"ply\nformat ascii 1.0\nelement face 1\nproperty list uchar\n", 4, 20, "expected the list's value type"},
        {"ply\nformat ascii 1.0\nelement vertex 1\nproperty float\n", 4, 15, "expected a property name"},
        {"ply\nformat ascii 1.0\nelement vertex 1\nproperty float x y\n", 4, 18,
         "unexpected text after the property name"},
        {"ply\nformat\n", 2, 7, "expected ascii, binary_little_endian or binary_big_endian"},
        {"ply\nformat text 1.0\n", 2, 8, "expected ascii, binary_little_endian or binary_big_endian"},
        {"ply\nformat ascii 1.0\nelement\n", 3, 8, "expected an element name"},
        {"ply\nformat ascii 1.0\nelement vertex x\n", 3, 16, "expected the element's count"},
        {"ply\nformat ascii 1.0\nvertex 3\n", 3, 1, "unknown header line"},
        {"ply\nformat ascii 1.0 more\n", 2, 18, "unexpected text at the end of the header line"},
        {"ply\nelement vertex 1\nend_header\n", 3, 1, "end_header before any format line"},
        /* the body */
        {"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
         "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3.5 0 1 2\n",
         13, 1, "expected an integer"},
        {"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
         "element face 1\nproperty list int int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n-1 0 1 2\n",
         13, 1, "a negative list count"},
        {"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
         "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n",
         13, 1, "a face needs at least 3 corners"},
        {"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
         "element face 1\nproperty list uchar float vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
         13, 3, "vertex indices must be integers"},
        /* integers are read exactly, within their type */
        {"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
         "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n"
         "40000000000000000000000000000000 0 1 2\n",
         13, 1, "an integer beyond the range of its type"},
        {"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
         "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n"
         "3 0 1 2147483648\n",
         13, 7, "an integer beyond the range of its type"},
        {"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
         "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2e0\n",
         13, 7, "expected an integer"},
        /* a binary float NaN as a coordinate: x of the first vertex, right
         * after the 112 bytes of the header (no zero byte: the text is
         * measured by strlen) */
        {"ply\nformat binary_big_endian 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
         "property float z\nend_header\n\177\300\1\1\77\200\1\1\77\200\1\1", 0, 0,
         "at byte 112: a coordinate that is not finite"},
    };
    size_t i;
    for (i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        rt_mesh m;
        rt_error e;
        CHECK_STATUS(rt_mesh_parse_ply(bad[i].text, strlen(bad[i].text), "b.ply", NULL, &m, &e), RT_ERR_PARSE);
        if (e.line != bad[i].line || e.column != bad[i].column ||
            strncmp(e.message, bad[i].message, strlen(bad[i].message)) != 0) {
            CHECK(!"the error is as expected");
            printf("  case %lu: got %d:%d: %s\n", (unsigned long)i, e.line, e.column, e.message);
        }
        CHECK(m.n_vertices == 0 && m.vertices == NULL);
    }
}

/* examples/models/icosphere.ply: 162 vertices on the unit sphere (to float
 * rounding), 320 faces, each wound outward. */
static void test_ply_example_icosphere_is_a_closed_outward_sphere(void)
{
    rt_mesh m;
    rt_error e;
    size_t i, outward = 0;
    CHECK_STATUS(rt_mesh_load("examples/models/icosphere.ply", NULL, &m, &e), RT_OK);
    CHECK(m.n_vertices == 162 && m.n_faces == 320);
    for (i = 0; i < m.n_vertices; i++)
        CHECK_NEAR(rt_vec3_length(m.vertices[i]), 1, 1e-6);
    for (i = 0; i < m.n_faces; i++) {
        rt_vec3 a = m.vertices[m.faces[3 * i]], b = m.vertices[m.faces[3 * i + 1]], c = m.vertices[m.faces[3 * i + 2]];
        outward += rt_vec3_dot(rt_vec3_cross(rt_vec3_sub(b, a), rt_vec3_sub(c, a)), a) > 0;
    }
    CHECK(outward == m.n_faces);
    rt_mesh_free(&m);
}

/* An element without properties holds nothing, whatever its count: a
 * count of 4294967294 of them (the largest) is passed over at once, and the
 * vertices and the face after it are read as they are. */
static void test_ply_element_without_properties_holds_nothing(void)
{
    static const char ply[] = "ply\nformat ascii 1.0\nelement nothing 4294967294\n"
                              "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                              "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
                              "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
    rt_mesh m;
    rt_error e;
    CHECK_STATUS(rt_mesh_parse_ply(ply, sizeof ply - 1, "t.ply", NULL, &m, &e), RT_OK);
    CHECK(m.n_vertices == 3 && m.n_faces == 1);
    if (m.n_vertices == 3)
        CHECK(m.vertices[1].x == 1 && m.vertices[2].y == 1);
    rt_mesh_free(&m);
}

/* ---- transforms and the scene ---- */

/* Scale, then rotate, then translate: (1, 0, 0) scaled by 2 is (2, 0, 0),
 * turned 90 degrees about +z is (0, 2, 0), moved by (0, 0, 5): (0, 2, 5),
 * exactly (the multiples of 90 degrees have exact sines). */
static void test_transform_scales_then_rotates_then_translates(void)
{
    rt_transform t = rt_transform_identity();
    rt_vec3 p;
    t.scale = v3(2, 3, 4);
    t.axis = v3(0, 0, 7);
    t.angle_deg = 90;
    t.translate = v3(0, 0, 5);
    p = rt_transform_point(&t, v3(1, 0, 0));
    CHECK(p.x == 0 && p.y == 2 && p.z == 5);
    p = rt_transform_point(&t, v3(0, 1, 1)); /* (0, 3, 4) -> (-3, 0, 4) -> (-3, 0, 9) */
    CHECK(p.x == -3 && p.y == 0 && p.z == 9);
    t.angle_deg = -270; /* the same turn */
    p = rt_transform_point(&t, v3(1, 0, 0));
    CHECK(p.x == 0 && p.y == 2 && p.z == 5);
    t.angle_deg = 30;
    t.axis = v3(1, 0, 0);
    t.scale = v3(1, 1, 1);
    t.translate = v3(0, 0, 0);
    p = rt_transform_point(&t, v3(0, 1, 0));
    CHECK_NEAR(p.y, 0.8660254037844386, 4 * RT_REAL_EPSILON);
    CHECK_NEAR(p.z, 0.5, 4 * RT_REAL_EPSILON);
    t.scale.y = 0;
    CHECK_STATUS(rt_transform_check(&t), RT_ERR_INVALID_ARGUMENT);
}

static void test_scene_add_mesh_drops_faces_with_no_area_and_keeps_outward_sides(void)
{
    /* a unit square facing +z as two faces, and a face on a line */
    const char *text = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 2 0\nf 1 2 3 4\nf 1 3 5\n";
    rt_material mat = rt_material_rough(v3(0.5, 0.5, 0.5), v3(0, 0, 0), 1);
    rt_transform mirror = rt_transform_identity();
    rt_scene *s = NULL;
    rt_mesh m;
    rt_error e;
    rt_hit h;
    size_t dropped = 99, n;
    CHECK_STATUS(parse(text, &m, &e), RT_OK);
    CHECK_STATUS(rt_scene_create(&s, NULL), RT_OK);
    if (!s) {
        rt_mesh_free(&m);
        return;
    }
    CHECK_STATUS(rt_scene_add_material(s, &mat, NULL), RT_OK);
    CHECK_STATUS(rt_scene_add_mesh(s, &m, NULL, 0, NULL, RT_MESH_SHADING_FILE, &dropped), RT_OK);
    CHECK(dropped == 1);
    CHECK(rt_scene_triangles(s, &n) != NULL && n == 2);
    /* mirrored in x: the square lies at x in [-1, 0] and still faces +z */
    mirror.scale = v3(-1, 1, 1);
    mirror.translate = v3(0, 0, -1);
    CHECK_STATUS(rt_scene_add_mesh(s, &m, &mirror, 0, NULL, RT_MESH_SHADING_FILE, &dropped), RT_OK);
    CHECK_STATUS(rt_scene_commit(s), RT_OK);
    CHECK(rt_scene_intersect(s, rt_ray_make(v3(-0.3, 0.4, 5), v3(0, 0, -1)), 0, RT_INFINITY, &h));
    CHECK_NEAR(h.t, 6, 8 * RT_REAL_EPSILON);
    CHECK(h.outside && h.normal.z == 1);
    CHECK(rt_scene_intersect(s, rt_ray_make(v3(0.3, 0.4, 5), v3(0, 0, -1)), 0, RT_INFINITY, &h));
    CHECK_NEAR(h.t, 5, 8 * RT_REAL_EPSILON);
    CHECK(h.outside && h.normal.z == 1);
    /* an undefined material, or a corner placed beyond RT_TRIANGLE_MAX: the
     * scene keeps its four faces */
    CHECK_STATUS(rt_scene_add_mesh(s, &m, NULL, 7, NULL, RT_MESH_SHADING_FILE, NULL), RT_ERR_INVALID_ARGUMENT);
    mirror.scale = v3(RT_TRIANGLE_MAX, 1, 1);
    CHECK_STATUS(rt_scene_add_mesh(s, &m, &mirror, 0, NULL, RT_MESH_SHADING_FILE, NULL), RT_ERR_INVALID_ARGUMENT);
    CHECK(rt_scene_triangles(s, &n) != NULL && n == 4);
    /* the scene counts the drops of the two meshes added, not the refused */
    CHECK(rt_scene_dropped_faces(s) == 2);
    rt_scene_destroy(s);
    rt_mesh_free(&m);
}

/* examples/scenes/mesh.scene finds its model from its own directory; the
 * inner halves take the scene's material "inner", the outer the mesh's. */
static void test_scene_file_mesh_statement_places_the_model(void)
{
    rt_scene *s = NULL;
    rt_error e;
    size_t n = 0;
    const rt_triangle *t;
    CHECK_STATUS(rt_scene_load("examples/scenes/mesh.scene", &s, NULL, &e), RT_OK);
    if (!s)
        return;
    t = rt_scene_triangles(s, &n);
    CHECK(n == 2 * 2 * 48 * 24 + 320);
    if (n == 2 * 2 * 48 * 24 + 320) {
        /* file order: the outer group first (material glass, 0), then inner (2) */
        CHECK(t[0].material == 0 && t[2 * 48 * 24 - 1].material == 2);
        CHECK(t[2 * 48 * 24].material == 1 && t[2 * 2 * 48 * 24 - 1].material == 2 && t[n - 1].material == 4);
    }
    rt_scene_destroy(s);
}

static void test_scene_file_mesh_errors_name_the_file_or_the_statement(void)
{
    const char *head = "camera eye 0 0 5 lookat 0 0 0 up 0 1 0 fov 40\n"
                       "material m rough kd 1 1 1 ks 0 0 0 shininess 1\n";
    char text[512];
    rt_scene *s = NULL;
    rt_error e;
    snprintf(text, sizeof text, "%smesh file nowhere.obj material m\n", head);
    CHECK_STATUS(rt_scene_parse(text, "tests/x.scene", &s, NULL, &e), RT_ERR_PARSE);
    CHECK(e.line == 3 && e.column == 11 && strncmp(e.message, "'nowhere.obj': cannot open", 26) == 0);
    snprintf(text, sizeof text, "%smesh file \"../examples/models/torus.obj\" material m scale 0\n", head);
    CHECK_STATUS(rt_scene_parse(text, "tests/x.scene", &s, NULL, &e), RT_ERR_PARSE);
    CHECK(e.line == 3 && strcmp(e.message, "scale must not be 0") == 0);
    snprintf(text, sizeof text, "%smesh file ../examples/models/torus.obj material q\n", head);
    CHECK_STATUS(rt_scene_parse(text, "tests/x.scene", &s, NULL, &e), RT_ERR_PARSE);
    CHECK(e.line == 3 && strncmp(e.message, "undefined material", 18) == 0);
    snprintf(text, sizeof text, "%smesh file ../examples/models/torus.obj material m rotate 0 0 0 45\n", head);
    CHECK_STATUS(rt_scene_parse(text, "tests/x.scene", &s, NULL, &e), RT_ERR_PARSE);
    CHECK(e.line == 3 && strncmp(e.message, "rotate's axis", 13) == 0);
    snprintf(text, sizeof text, "%smesh file models/bad/index_zero.obj material m\n", head);
    CHECK_STATUS(rt_scene_parse(text, "tests/x.scene", &s, NULL, &e), RT_ERR_PARSE);
    CHECK(e.line == 4 && e.column == 7 && strcmp(e.file, "tests/models/bad/index_zero.obj") == 0);
    CHECK(s == NULL);
}

int main(void)
{
    RUN(test_obj_reads_vertices_faces_and_every_corner_form);
    RUN(test_obj_polygons_become_faces_that_cover_them);
    RUN(test_obj_concave_polygon_wound_the_other_way);
    RUN(test_obj_polygons_of_100_corners_and_one_with_no_ear);
    RUN(test_every_allocation_failure_reading_and_adding_a_mesh_is_clean);
    RUN(test_mesh_calls_refuse_missing_arguments);
    RUN(test_obj_usemtl_groups_the_faces_that_follow);
    RUN(test_each_broken_model_gives_its_error);
    RUN(test_mesh_load_refuses_unknown_formats_and_missing_files);
    RUN(test_ply_text_and_both_byte_orders_read_the_same_mesh);
    RUN(test_ply_errors_name_the_line_column_or_byte);
    RUN(test_ply_example_icosphere_is_a_closed_outward_sphere);
    RUN(test_ply_element_without_properties_holds_nothing);
    RUN(test_transform_scales_then_rotates_then_translates);
    RUN(test_scene_add_mesh_drops_faces_with_no_area_and_keeps_outward_sides);
    RUN(test_scene_file_mesh_statement_places_the_model);
    RUN(test_scene_file_mesh_errors_name_the_file_or_the_statement);
    return check_summary("test_mesh");
}
