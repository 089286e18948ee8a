/* Tests of the scene-file parser: every statement and key, the error corpus
 * under tests/scenes/bad/, robustness on hostile input and allocation
 * failures. Run from the repository root. */
#if defined(__unix__) || defined(__APPLE__)
#define _POSIX_C_SOURCE 200809L
#define RT_TEST_HAVE_DIRENT 1
#include <dirent.h>
#endif
#include <locale.h>
#include <stdint.h>
#include <stdlib.h>
#include "check.h"
#include "counting.h"
#include "raytrace.h"

/* Relative tolerance for values the parser derives (normalised vectors,
 * pi kd); values read directly from the text are compared exactly, since
 * strtod followed by a cast gives the same rt_real as the C literal. */
#define TOL (8 * RT_REAL_EPSILON)

/* A number whose square overflows rt_real. */
#ifdef RT_REAL_FLOAT
#define HUGE_TEXT "1e30"
#else
#define HUGE_TEXT "1e300"
#endif

static const char *const seed_path = "examples/scenes/seed.scene";

static char *read_file(const char *path, size_t *size)
{
    FILE *f = fopen(path, "rb");
    char *buf = NULL;
    size_t n = 0, cap = 0;
    if (!f)
        return NULL;
    for (;;) {
        size_t got;
        if (n == cap) {
            char *p = realloc(buf, cap = cap ? cap * 2 : 4096);
            if (!p) {
                free(buf);
                fclose(f);
                return NULL;
            }
            buf = p;
        }
        got = fread(buf + n, 1, cap - n, f);
        n += got;
        if (got == 0)
            break;
    }
    fclose(f);
    *size = n;
    return buf;
}

static bool vec_eq(rt_vec3 a, rt_real x, rt_real y, rt_real z)
{
    return a.x == x && a.y == y && a.z == z;
}

#define CHECK_VEC(v, X, Y, Z) CHECK(vec_eq((v), (rt_real)(X), (rt_real)(Y), (rt_real)(Z)))

static bool vec_same(rt_vec3 a, rt_vec3 b)
{
    return vec_eq(a, b.x, b.y, b.z);
}

/* Every field of the two jobs is equal (padding aside). */
static bool jobs_equal(const rt_render_job *a, const rt_render_job *b)
{
    const rt_camera *ca = &a->camera, *cb = &b->camera;
    const rt_render_options *oa = &a->options, *ob = &b->options;
    return vec_same(ca->eye, cb->eye) && vec_same(ca->lookat, cb->lookat) && vec_same(ca->up, cb->up) &&
           ca->fov_deg == cb->fov_deg && vec_same(ca->u, cb->u) && vec_same(ca->v, cb->v) &&
           vec_same(ca->w, cb->w) && ca->tan_half == cb->tan_half && ca->orbit_radius == cb->orbit_radius &&
           ca->orbit_height == cb->orbit_height && oa->width == ob->width && oa->height == ob->height &&
           oa->spp == ob->spp && oa->max_depth == ob->max_depth && oa->fresnel == ob->fresnel &&
           oa->seed == ob->seed && oa->cutoff == ob->cutoff && oa->aa == ob->aa &&
           oa->aa_threshold == ob->aa_threshold && oa->aa_depth == ob->aa_depth &&
           oa->progress == ob->progress && oa->progress_ud == ob->progress_ud && oa->cancel == ob->cancel &&
           oa->cancel_ud == ob->cancel_ud && a->encoding == b->encoding;
}
#define CHECK_VEC_NEAR(v, X, Y, Z)                                                   \
    do {                                                                             \
        CHECK_NEAR((v).x, (X), TOL);                                                 \
        CHECK_NEAR((v).y, (Y), TOL);                                                 \
        CHECK_NEAR((v).z, (Z), TOL);                                                 \
    } while (0)

/* Parses text that must be valid, its render job into *job (job may be
 * NULL); NULL (and a printed message) if not. */
static rt_scene *parse_ok(const char *text, rt_render_job *job)
{
    rt_scene *s = NULL;
    rt_error e;
    rt_status st = rt_scene_parse(text, "test", &s, job, &e);
    if (st != RT_OK) {
        char buf[600];
        rt_error_format(&e, buf, sizeof buf);
        printf("  unexpected error: %s (%s)\n", buf, rt_status_string(st));
        return NULL;
    }
    return s;
}

/* Fills *job with a byte pattern no parse writes, so that a job left
 * untouched can be told from one written. */
static void job_poison(rt_render_job *job)
{
    memset(job, 0xA5, sizeof *job);
}

static bool job_is_poison(const rt_render_job *job)
{
    rt_render_job p;
    job_poison(&p);
    return memcmp(job, &p, sizeof p) == 0;
}

/* Parses text that must fail with RT_ERR_PARSE at line:column with a
 * message containing sub; leaves *out NULL and the job untouched. */
static bool parse_fails_at(const char *text, size_t size, int line, int column, const char *sub)
{
    rt_scene *s = (rt_scene *)&s; /* not NULL, to see it cleared */
    rt_render_job job;
    rt_error e;
    rt_status st;
    bool ok;
    job_poison(&job);
    st = rt_scene_parse_buffer(text, size, "t", NULL, &s, &job, &e);
    ok = st == RT_ERR_PARSE && s == NULL && e.line == line && e.column == column &&
         strstr(e.message, sub) != NULL && job_is_poison(&job);
    if (!ok)
        printf("  want %d:%d: ...%s...; got %s %d:%d: %s%s\n", line, column, sub, rt_status_string(st),
               e.line, e.column, e.message, job_is_poison(&job) ? "" : " (and the job was written)");
    if (st == RT_OK)
        rt_scene_destroy(s);
    return ok;
}

#define CHECK_FAILS(text, line, column, sub) CHECK(parse_fails_at((text), strlen(text), line, column, sub))

/* The camera and object every small test scene needs. */
#define MINIMAL                                                                      \
    "camera eye 0 1 4 lookat 0 0 0 up 0 1 0 fov 45\n"                                \
    "material m rough kd 0.5 0.5 0.5 ks 0 0 0 shininess 1\n"                         \
    "sphere center 0 0 0 radius 1 material m\n"

/* ---- the shipped scenes ---- */

static void test_seed_scene_parses_to_the_seed_objects(void)
{
    rt_scene *s = NULL;
    rt_error e;
    size_t n;
    const rt_material *m;
    const rt_sphere *sp;
    const rt_cylinder *cy;
    const rt_plane *pl;
    const rt_light *li;
    rt_render_job job;
    CHECK_STATUS(rt_scene_load(seed_path, &s, &job, &e), RT_OK);
    if (!s)
        return;
    CHECK(rt_scene_is_committed(s));
    CHECK_VEC(job.camera.eye, 0, 0.4, 3.0);
    CHECK_VEC(job.camera.lookat, 0, -0.1, 0);
    CHECK_VEC(job.camera.up, 0, 1, 0);
    CHECK(job.camera.fov_deg == 45);
    CHECK(job.options.width == 640 && job.options.height == 480);
    CHECK(job.encoding == RT_ENCODING_LINEAR);
    CHECK(job.options.max_depth == 5 && job.options.spp == 1 && job.options.fresnel == RT_FRESNEL_SCHLICK);
    CHECK_VEC(rt_scene_ambient(s), 0.4, 0.4, 0.4);
    CHECK_VEC(rt_scene_background(s), 0.4, 0.4, 0.4);

    li = rt_scene_lights(s, &n);
    CHECK(n == 1);
    if (n == 1) {
        rt_real c = 1 / rt_real_sqrt((rt_real)3);
        CHECK(li[0].kind == RT_LIGHT_DIRECTIONAL);
        CHECK_VEC_NEAR(li[0].direction, c, c, c);
        CHECK_VEC(li[0].radiance, 2, 2, 2);
    }

    m = rt_scene_materials(s, &n);
    CHECK(n == 5);
    if (n == 5) {
        CHECK(m[0].kind == RT_MATERIAL_ROUGH);
        CHECK_VEC(m[0].as.rough.kd, 0.3, 0.2, 0.1);
        CHECK_VEC(m[0].as.rough.ks, 2, 2, 2);
        CHECK(m[0].as.rough.shininess == 50);
        CHECK_VEC_NEAR(m[0].as.rough.ka, RT_PI * (rt_real)0.3, RT_PI * (rt_real)0.2, RT_PI * (rt_real)0.1);
        CHECK(m[1].kind == RT_MATERIAL_ROUGH);
        CHECK_VEC(m[1].as.rough.kd, 0.1, 0.2, 0.3);
        CHECK_VEC(m[1].as.rough.ks, 1, 1, 1);
        CHECK(m[1].as.rough.shininess == 30);
        CHECK(m[2].kind == RT_MATERIAL_REFLECTIVE);
        CHECK_VEC(m[2].as.reflective.n, 0.17, 0.35, 1.5);
        CHECK_VEC(m[2].as.reflective.kappa, 3.1, 2.7, 1.9);
        CHECK(m[3].kind == RT_MATERIAL_REFLECTIVE);
        CHECK_VEC(m[3].as.reflective.n, 0.14, 0.16, 0.13);
        CHECK_VEC(m[3].as.reflective.kappa, 4.1, 2.3, 3.1);
        CHECK(m[4].kind == RT_MATERIAL_REFRACTIVE);
        CHECK(m[4].as.refractive.n == (rt_real)1.5);
    }

    sp = rt_scene_spheres(s, &n);
    CHECK(n == 3);
    if (n == 3) {
        CHECK_VEC(sp[0].center, -0.85, -0.15, 0.10);
        CHECK(sp[0].radius == (rt_real)0.35 && sp[0].material == 0);
        CHECK_VEC(sp[1].center, 0.15, -0.10, -0.35);
        CHECK(sp[1].radius == (rt_real)0.40 && sp[1].material == 2);
        CHECK_VEC(sp[2].center, 0.75, -0.20, 0.35);
        CHECK(sp[2].radius == (rt_real)0.30 && sp[2].material == 4);
    }
    cy = rt_scene_cylinders(s, &n);
    CHECK(n == 1);
    if (n == 1) {
        CHECK_VEC(cy[0].base, -0.25, -0.50, -1.00);
        CHECK_VEC(cy[0].axis, 0, 1, 0);
        CHECK(cy[0].radius == (rt_real)0.18 && cy[0].height == (rt_real)0.7 && cy[0].material == 1);
    }
    pl = rt_scene_planes(s, &n);
    CHECK(n == 1);
    if (n == 1) {
        CHECK_VEC(pl[0].point, 0, -0.5, 0);
        CHECK_VEC(pl[0].normal, 0, 1, 0);
        CHECK(pl[0].material == 3);
    }
    rt_scene_destroy(s);
}

static const char *const example_scenes[] = {
    "seed.scene", "tir.scene", "point_lights.scene", "oblique_cylinders.scene", "many_spheres.scene", "mesh.scene",
};

/* On POSIX systems: every *.scene file in dir is listed in names, so a new
 * file cannot be left out of a table-driven test by mistake. */
static void check_directory_is_listed(const char *dir, const char *const *names, size_t count)
{
#ifdef RT_TEST_HAVE_DIRENT
    DIR *d = opendir(dir);
    struct dirent *ent;
    CHECK(d != NULL);
    if (!d)
        return;
    while ((ent = readdir(d)) != NULL) {
        size_t len = strlen(ent->d_name), i;
        bool listed = false;
        if (len < 6 || strcmp(ent->d_name + len - 6, ".scene") != 0)
            continue;
        for (i = 0; i < count; i++)
            listed = listed || strcmp(names[i], ent->d_name) == 0;
        if (!listed)
            printf("  %s/%s is not listed in the test\n", dir, ent->d_name);
        CHECK(listed);
    }
    closedir(d);
#else
    (void)dir;
    (void)names;
    (void)count;
#endif
}

static void test_every_example_scene_loads_and_is_committed(void)
{
    size_t i, count = sizeof example_scenes / sizeof *example_scenes;
    for (i = 0; i < count; i++) {
        char path[256], msg[600];
        rt_scene *s = NULL;
        rt_error e;
        size_t n_sp, n_pl, n_cy;
        snprintf(path, sizeof path, "examples/scenes/%s", example_scenes[i]);
        if (rt_scene_load(path, &s, NULL, &e) != RT_OK) {
            rt_error_format(&e, msg, sizeof msg);
            printf("  %s\n", msg);
            CHECK(!"example scene failed to load");
            continue;
        }
        rt_scene_spheres(s, &n_sp);
        rt_scene_planes(s, &n_pl);
        rt_scene_cylinders(s, &n_cy);
        CHECK(n_sp + n_pl + n_cy > 0);
        CHECK(rt_scene_is_committed(s));
        rt_scene_destroy(s);
    }
    check_directory_is_listed("examples/scenes", example_scenes, count);
}

/* ---- statements and keys ---- */

static const char *const every_key_text =
    "camera eye 1 2 3 lookat 0 0.5 -1 up 0 0 2 fov 60.5\n"
    "image width 320 height 200 encoding srgb\n"
    "render depth 7 spp 4 fresnel exact\n"
    "ambient 0.1 0.2 0.3\n"
    "background 0.5 0.6 0.7\n"
    "light directional direction 0 2 0 radiance 1 2 3\n"
    "light point position 4 5 6 intensity 7 8 9\n"
    "material r rough kd 0.1 0.2 0.3 ks 0.4 0.5 0.6 shininess 20 ka 0.7 0.8 0.9\n"
    "material m reflective n 0.2 0.3 0.4 kappa 3 2 1\n"
    "material g refractive n 1.33\n"
    "sphere center 1 -2 3 radius 0.5 material m\n"
    "plane point 0 -1 0 normal 0 0 -3 material r\n"
    "cylinder base 1 2 3 axis 4 0 3 radius 0.25 height 2.5 material g\n";

/* Checks the scene and job built from every_key_text (or a reordering of it). */
static void check_every_key_scene(const rt_scene *s, const rt_render_job *job)
{
    size_t n;
    const rt_camera *cam = &job->camera;
    const rt_render_options *o = &job->options;
    const rt_light *li = rt_scene_lights(s, &n);
    const rt_material *m;
    const rt_sphere *sp;
    const rt_plane *pl;
    const rt_cylinder *cy;
    CHECK_VEC(cam->eye, 1, 2, 3);
    CHECK_VEC(cam->lookat, 0, 0.5, -1);
    CHECK_VEC(cam->up, 0, 0, 2);
    CHECK(cam->fov_deg == (rt_real)60.5);
    CHECK(o->width == 320 && o->height == 200 && job->encoding == RT_ENCODING_SRGB);
    CHECK(o->max_depth == 7 && o->spp == 4 && o->fresnel == RT_FRESNEL_EXACT);
    CHECK_VEC(rt_scene_ambient(s), 0.1, 0.2, 0.3);
    CHECK_VEC(rt_scene_background(s), 0.5, 0.6, 0.7);
    CHECK(n == 2);
    if (n == 2) {
        CHECK(li[0].kind == RT_LIGHT_DIRECTIONAL);
        CHECK_VEC(li[0].direction, 0, 1, 0);
        CHECK_VEC(li[0].radiance, 1, 2, 3);
        CHECK(li[1].kind == RT_LIGHT_POINT);
        CHECK_VEC(li[1].position, 4, 5, 6);
        CHECK_VEC(li[1].radiance, 7, 8, 9);
    }
    m = rt_scene_materials(s, &n);
    CHECK(n == 3);
    if (n == 3) {
        CHECK(m[0].kind == RT_MATERIAL_ROUGH);
        CHECK_VEC(m[0].as.rough.kd, 0.1, 0.2, 0.3);
        CHECK_VEC(m[0].as.rough.ks, 0.4, 0.5, 0.6);
        CHECK_VEC(m[0].as.rough.ka, 0.7, 0.8, 0.9);
        CHECK(m[0].as.rough.shininess == 20);
        CHECK(m[1].kind == RT_MATERIAL_REFLECTIVE);
        CHECK_VEC(m[1].as.reflective.n, 0.2, 0.3, 0.4);
        CHECK_VEC(m[1].as.reflective.kappa, 3, 2, 1);
        CHECK(m[2].kind == RT_MATERIAL_REFRACTIVE);
        CHECK(m[2].as.refractive.n == (rt_real)1.33);
    }
    sp = rt_scene_spheres(s, &n);
    CHECK(n == 1);
    if (n == 1) {
        CHECK_VEC(sp[0].center, 1, -2, 3);
        CHECK(sp[0].radius == (rt_real)0.5 && sp[0].material == 1);
    }
    pl = rt_scene_planes(s, &n);
    CHECK(n == 1);
    if (n == 1) {
        CHECK_VEC(pl[0].point, 0, -1, 0);
        CHECK_VEC(pl[0].normal, 0, 0, -1);
        CHECK(pl[0].material == 0);
    }
    cy = rt_scene_cylinders(s, &n);
    CHECK(n == 1);
    if (n == 1) {
        CHECK_VEC(cy[0].base, 1, 2, 3);
        CHECK_VEC_NEAR(cy[0].axis, 0.8, 0, 0.6);
        CHECK(cy[0].radius == (rt_real)0.25 && cy[0].height == (rt_real)2.5 && cy[0].material == 2);
    }
}

static void test_every_statement_and_key_is_parsed_to_its_value(void)
{
    rt_render_job job;
    rt_scene *s = parse_ok(every_key_text, &job);
    CHECK(s != NULL);
    if (!s)
        return;
    check_every_key_scene(s, &job);
    rt_scene_destroy(s);
}

static void test_keys_and_statements_may_come_in_any_order(void)
{
    /* Every statement's keys reversed, and the order-free statements moved
     * around (materials still come before their use). */
    static const char *const text =
        "material r rough ka 0.7 0.8 0.9 shininess 20 ks 0.4 0.5 0.6 kd 0.1 0.2 0.3\n"
        "background 0.5 0.6 0.7\n"
        "plane material r normal 0 0 -3 point 0 -1 0\n"
        "light directional radiance 1 2 3 direction 0 2 0\n"
        "render fresnel exact spp 4 depth 7\n"
        "material m reflective kappa 3 2 1 n 0.2 0.3 0.4\n"
        "sphere material m radius 0.5 center 1 -2 3\n"
        "light point intensity 7 8 9 position 4 5 6\n"
        "image encoding srgb height 200 width 320\n"
        "material g refractive n 1.33\n"
        "cylinder material g height 2.5 radius 0.25 axis 4 0 3 base 1 2 3\n"
        "ambient 0.1 0.2 0.3\n"
        "camera fov 60.5 up 0 0 2 lookat 0 0.5 -1 eye 1 2 3\n";
    rt_render_job job;
    rt_scene *s = parse_ok(text, &job);
    CHECK(s != NULL);
    if (!s)
        return;
    check_every_key_scene(s, &job);
    rt_scene_destroy(s);
}

static void test_comments_and_blank_lines_are_ignored_anywhere(void)
{
    static const char *const text =
        "# a full-line comment with keywords: sphere camera radius -1\n"
        "\n"
        "   \t  # an indented comment\n"
        "camera eye 0 1 4 # after a value\n"
        "       lookat 0 0 0 up 0 1 0 fov 45\n";
    static const char *const glued =
        "camera eye 0 1 4 lookat 0 0 0 up 0 1 0 fov 45#glued to the last value\n"
        "material m rough kd 0.5 0.5 0.5 ks 0 0 0 shininess 1 # ka 9 9 9\n"
        "sphere center 0 0 0 radius 1 material m #\x01\x02\xff binary bytes are fine here\n"
        "#";
    rt_scene *s;
    rt_render_job job;
    size_t n;
    /* a statement cannot continue on the next line */
    CHECK_FAILS(text, 4, 1, "missing key 'lookat' in camera");
    s = parse_ok(glued, &job);
    CHECK(s != NULL);
    if (!s)
        return;
    CHECK(job.camera.fov_deg == 45);
    rt_scene_materials(s, &n);
    CHECK(n == 1 && rt_scene_materials(s, &n)[0].as.rough.ka.x == (rt_real)0.5 * RT_PI);
    rt_scene_destroy(s);
    /* the comment swallows the material key */
    CHECK_FAILS(MINIMAL "sphere center 0 0 0 radius 2#material m\n", 4, 1, "missing key 'material' in sphere");
}

static void test_refractive_index_is_one_number_or_the_first_of_three(void)
{
    rt_scene *s = parse_ok("camera eye 0 1 4 lookat 0 0 0 up 0 1 0 fov 45\n"
                           "material a refractive n 1.5\n"
                           "material b refractive n 1.7 1.8 1.9\n"
                           "sphere center 0 0 0 radius 1 material a\n"
                           "sphere center 2 0 0 radius 1 material b\n", NULL);
    const rt_material *m;
    size_t n;
    CHECK(s != NULL);
    if (!s)
        return;
    m = rt_scene_materials(s, &n);
    CHECK(n == 2);
    CHECK(m[0].kind == RT_MATERIAL_REFRACTIVE && m[0].as.refractive.n == (rt_real)1.5);
    CHECK(m[1].kind == RT_MATERIAL_REFRACTIVE && m[1].as.refractive.n == (rt_real)1.7);
    /* the material behaves as glass of index 1.7: f0 = ((n-1)/(n+1))^2 */
    CHECK_NEAR(m[1].as.refractive.f0, (0.7 / 2.7) * (0.7 / 2.7), 1e-6);
    rt_scene_destroy(s);
}

static void test_ka_defaults_to_pi_kd_and_can_be_given(void)
{
    rt_scene *s = parse_ok("camera eye 0 1 4 lookat 0 0 0 up 0 1 0 fov 45\n"
                           "material a rough kd 0.1 0.2 0.3 ks 0 0 0 shininess 1\n"
                           "material b rough kd 0.1 0.2 0.3 ks 0 0 0 shininess 1 ka 0 0.5 2\n"
                           "sphere center 0 0 0 radius 1 material a\n", NULL);
    const rt_material *m;
    size_t n;
    CHECK(s != NULL);
    if (!s)
        return;
    m = rt_scene_materials(s, &n);
    CHECK(n == 2);
    CHECK_NEAR(m[0].as.rough.ka.x, RT_PI * (rt_real)0.1, TOL);
    CHECK_NEAR(m[0].as.rough.ka.y, RT_PI * (rt_real)0.2, TOL);
    CHECK_NEAR(m[0].as.rough.ka.z, RT_PI * (rt_real)0.3, TOL);
    CHECK_VEC(m[1].as.rough.ka, 0, 0.5, 2);
    rt_scene_destroy(s);
}

static void test_optional_statements_take_their_defaults(void)
{
    rt_render_job job;
    rt_scene *s = parse_ok(MINIMAL, &job);
    rt_render_options d;
    const rt_render_options *o = &job.options;
    size_t n;
    CHECK(s != NULL);
    if (!s)
        return;
    rt_render_options_default(&d);
    CHECK(o->width == 640 && o->height == 480 && job.encoding == RT_ENCODING_SRGB);
    CHECK(o->max_depth == d.max_depth && o->spp == d.spp && o->fresnel == d.fresnel);
    CHECK_VEC(rt_scene_ambient(s), 0, 0, 0);
    CHECK_VEC(rt_scene_background(s), 0, 0, 0);
    rt_scene_lights(s, &n);
    CHECK(n == 0);
    rt_scene_destroy(s);
}

static void test_background_follows_ambient_unless_given(void)
{
    rt_scene *a = parse_ok(MINIMAL "ambient 0.25 0.5 1\n", NULL);
    rt_scene *b = parse_ok("background 0 0 0.125\n" MINIMAL "ambient 0.25 0.5 1\n", NULL);
    CHECK(a && b);
    if (a)
        CHECK_VEC(rt_scene_background(a), 0.25, 0.5, 1);
    if (b) {
        CHECK_VEC(rt_scene_ambient(b), 0.25, 0.5, 1);
        CHECK_VEC(rt_scene_background(b), 0, 0, 0.125);
    }
    rt_scene_destroy(a);
    rt_scene_destroy(b);
}

static void test_render_keys_are_each_optional(void)
{
    rt_render_options d;
    rt_render_job ja, jb, jc, ji;
    rt_scene *a = parse_ok(MINIMAL "render depth 0\n", &ja);
    rt_scene *b = parse_ok(MINIMAL "render spp 65536\n", &jb);
    rt_scene *c = parse_ok(MINIMAL "render fresnel exact\n", &jc);
    rt_scene *i = parse_ok(MINIMAL "image width 1 height 65536 encoding linear\n", &ji);
    rt_render_options_default(&d);
    CHECK(a && b && c && i);
    if (a && b && c && i) {
        const rt_render_options *oa = &ja.options, *ob = &jb.options, *oc = &jc.options, *oi = &ji.options;
        CHECK(oa->max_depth == 0 && oa->spp == d.spp && oa->fresnel == d.fresnel);
        CHECK(ob->max_depth == d.max_depth && ob->spp == 65536 && ob->fresnel == d.fresnel);
        CHECK(oc->max_depth == d.max_depth && oc->spp == d.spp && oc->fresnel == RT_FRESNEL_EXACT);
        CHECK(oi->width == 1 && oi->height == 65536 && ji.encoding == RT_ENCODING_LINEAR);
        /* the image statement leaves the render settings, and the render
         * statement the image settings, as they were */
        CHECK(oi->max_depth == d.max_depth && oi->spp == d.spp && oi->fresnel == d.fresnel);
        CHECK(oa->width == d.width && oa->height == d.height && ja.encoding == RT_ENCODING_SRGB);
    }
    rt_scene_destroy(a);
    rt_scene_destroy(b);
    rt_scene_destroy(c);
    rt_scene_destroy(i);
}

static rt_real sphere_radius_of(const char *radius_text)
{
    char text[1024];
    rt_scene *s;
    rt_real r = -1;
    size_t n;
    snprintf(text, sizeof text,
             "camera eye 0 1 4 lookat 0 0 0 up 0 1 0 fov 45\n"
             "material m rough kd 0.5 0.5 0.5 ks 0 0 0 shininess 1\n"
             "sphere center 0 0 0 radius %s material m\n",
             radius_text);
    s = parse_ok(text, NULL);
    if (s) {
        r = rt_scene_spheres(s, &n)[0].radius;
        rt_scene_destroy(s);
    }
    return r;
}

static void test_numbers_use_c_syntax(void)
{
    CHECK(sphere_radius_of("2") == 2);
    CHECK(sphere_radius_of("2.") == 2);
    CHECK(sphere_radius_of(".5") == (rt_real)0.5);
    CHECK(sphere_radius_of("+1.25") == (rt_real)1.25);
    CHECK(sphere_radius_of("25e-2") == (rt_real)0.25);
    CHECK(sphere_radius_of("1E1") == 10);
    CHECK(sphere_radius_of("0x1.8p1") == 3);
    CHECK(sphere_radius_of("0X10") == 16);
    CHECK(sphere_radius_of("007") == 7);
    CHECK(sphere_radius_of("0.000000000000000000000000000001e30") == 1);
}

static void test_malformed_and_nonfinite_numbers_are_rejected_at_their_column(void)
{
    static const struct {
        const char *value;
        const char *message;
    } cases[] = {
        {"1.2.3", "malformed number '1.2.3'"},
        {"1e", "malformed number '1e'"},
        {"1e+", "malformed number '1e+'"},
        {"--1", "malformed number '--1'"},
        {"+", "malformed number '+'"},
        {".", "malformed number '.'"},
        {"0x", "malformed number '0x'"},
        {"0x1p", "malformed number '0x1p'"},
        {"1f", "malformed number '1f'"},
        {"1,5", "malformed number '1,5'"},
        {"nan", "non-finite number 'nan'"},
        {"NaN", "non-finite number 'NaN'"},
        {"-nan(0x7)", "non-finite number '-nan(0x7)'"},
        {"inf", "non-finite number 'inf'"},
        {"+Infinity", "non-finite number '+Infinity'"},
        {"1e999", "number '1e999' for 'radius' is out of range"},
        {"-1e400", "number '-1e400' for 'radius' is out of range"},
        {"abc", "expected a number for 'radius', found 'abc'"},
        {"infinite", "expected a number for 'radius', found 'infinite'"},
    };
    size_t i;
    for (i = 0; i < sizeof cases / sizeof *cases; i++) {
        char text[512];
        snprintf(text, sizeof text,
                 "camera eye 0 1 4 lookat 0 0 0 up 0 1 0 fov 45\n"
                 "material m rough kd 0.5 0.5 0.5 ks 0 0 0 shininess 1\n"
                 "sphere center 0 0 0 radius %s material m\n",
                 cases[i].value);
        CHECK_FAILS(text, 3, 28, cases[i].message);
    }
}

static void test_numbers_beyond_rt_real_are_out_of_range(void)
{
#ifdef RT_REAL_FLOAT
    CHECK_FAILS(MINIMAL "sphere center 0 0 1e39 radius 1 material m\n", 4, 19, "is out of range");
    CHECK(sphere_radius_of("1e19") == (rt_real)1e19);
    CHECK_FAILS(MINIMAL "sphere center 0 0 0 radius 3e38 material m\n", 4, 28,
                "radius must be in [1e-22, 1e19], found 3e38");
    CHECK_FAILS(MINIMAL "cylinder base 0 0 0 axis 0 1 0 radius 1e-30 height 1 material m\n", 4, 39,
                "radius must be in [1e-22, 1e19], found 1e-30");
#else
    CHECK(sphere_radius_of("1e39") == (rt_real)1e39);
    CHECK_FAILS(MINIMAL "sphere center 0 0 2e308 radius 1 material m\n", 4, 19, "is out of range");
    CHECK_FAILS(MINIMAL "sphere center 0 0 0 radius 1e200 material m\n", 4, 28,
                "radius must be in [1e-161, 1e154], found 1e200");
    CHECK_FAILS(MINIMAL "cylinder base 0 0 0 axis 0 1 0 radius 1e-200 height 1 material m\n", 4, 39,
                "radius must be in [1e-161, 1e154], found 1e-200");
#endif
    /* too small to represent becomes 0 (and 0 is then not a valid radius) */
    CHECK_FAILS(MINIMAL "sphere center 0 0 0 radius 1e-999 material m\n", 4, 28, "radius must be > 0, found 1e-999");
}

/* Values too large or too small to use are reported at their own column
 * (a vector's offending component), naming the key, the value and the
 * accepted range, which README's table of limits lists. */
static void test_numeric_limits_name_the_key_the_value_and_the_range(void)
{
#ifdef RT_REAL_FLOAT
#define KD_HUGE "2e38"
#define KD_LIMIT "1.08e38"
#define R_MAX "1e19"
#define R_MIN "1e-22"
#define R_HUGE "1e30"
#define R_TINY "1e-30"
#else
#define KD_HUGE "1e308"
#define KD_LIMIT "5.72e307"
#define R_MAX "1e154"
#define R_MIN "1e-161"
#define R_HUGE "1e300"
#define R_TINY "1e-300"
#endif
    rt_scene *s;
    CHECK_FAILS(MINIMAL "material g refractive n " R_HUGE "\n", 4, 25, "n must be in [1e-6, 1e6], found " R_HUGE);
    CHECK_FAILS(MINIMAL "material g refractive n 1e-7 1 1\n", 4, 25, "n must be in [1e-6, 1e6], found 1e-7");
    /* the distance is reported at lookat's first number */
    CHECK_FAILS("camera eye 0 0 " R_TINY " lookat 0 0 0 up 0 1 0 fov 45\n" MINIMAL, 1, 24 + (int)strlen(R_TINY),
                "eye and lookat are too far apart or too close together: they must be " R_MIN " to " R_MAX
                " apart, found " R_TINY);
    CHECK_FAILS("camera eye 0 0 " R_HUGE " lookat 0 0 -" R_HUGE " up 0 1 0 fov 45\n" MINIMAL, 1,
                24 + (int)strlen(R_HUGE), "apart, found 2e");
    CHECK_FAILS(MINIMAL "material g reflective n 1 " R_HUGE " 1 kappa 0 0 0\n", 4, 27,
                "n must be in [1e-6, 1e6] in every component, found " R_HUGE);
    CHECK_FAILS(MINIMAL "material g reflective n 1 1 1 kappa 0 " R_HUGE " 0\n", 4, 39,
                "kappa must be in [0, 1e6] in every component, found " R_HUGE);
    CHECK_FAILS(MINIMAL "material g rough kd 0.5 " KD_HUGE " 0 ks 0 0 0 shininess 1\n", 4, 25,
                "kd must be in [0, " KD_LIMIT "] in every component when ka is not given (ka = pi kd), found " KD_HUGE);
    CHECK_FAILS(MINIMAL "sphere center 0 0 0 radius " R_HUGE " material m\n", 4, 28,
                "radius must be in [" R_MIN ", " R_MAX "], found " R_HUGE);
    CHECK_FAILS(MINIMAL "cylinder base 0 0 0 axis 0 1 0 radius " R_TINY " height 1 material m\n", 4, 39,
                "radius must be in [" R_MIN ", " R_MAX "], found " R_TINY);
    /* the limits themselves are accepted, and so is a huge kd with its own ka */
    s = parse_ok(MINIMAL "material a refractive n 1e6\n"
                         "material b refractive n 1e-6\n"
                         "material c reflective n 1e-6 1 1e6 kappa 1e6 0 1e6\n"
                         "material d rough kd " KD_HUGE " 0 0 ks 0 0 0 shininess 1 ka 1 1 1\n"
                         "sphere center 0 0 0 radius " R_MAX " material a\n"
                         "cylinder base 0 0 0 axis 0 1 0 radius " R_MIN " height 1 material d\n", NULL);
    CHECK(s != NULL);
    rt_scene_destroy(s);
    /* the same limits hold for materials and shapes built in code */
    {
        rt_material m = rt_material_reflective(rt_vec3_make(1, RT_IOR_MAX * 2, 1), rt_vec3_make(0, 0, 0));
        rt_sphere sp = rt_sphere_make(rt_vec3_make(0, 0, 0), RT_RADIUS_MAX * 2, 0);
        CHECK_STATUS(rt_material_check(&m), RT_ERR_INVALID_ARGUMENT);
        m = rt_material_reflective(rt_vec3_make(1, 1, 1), rt_vec3_make(0, RT_KAPPA_MAX * 2, 0));
        CHECK_STATUS(rt_material_check(&m), RT_ERR_INVALID_ARGUMENT);
        m = rt_material_refractive(RT_IOR_MIN / 2);
        CHECK_STATUS(rt_material_check(&m), RT_ERR_INVALID_ARGUMENT);
        CHECK_STATUS(rt_sphere_check(&sp), RT_ERR_INVALID_ARGUMENT);
        sp.radius = RT_RADIUS_MIN / 2;
        CHECK_STATUS(rt_sphere_check(&sp), RT_ERR_INVALID_ARGUMENT);
        sp.radius = RT_RADIUS_MIN;
        CHECK_STATUS(rt_sphere_check(&sp), RT_OK);
    }
#undef KD_HUGE
#undef KD_LIMIT
#undef R_MAX
#undef R_MIN
#undef R_HUGE
#undef R_TINY
}

/* rt_text_escape keeps printable ASCII and well-formed UTF-8 from U+00A0
 * and writes every other byte as \xHH; the parser quotes tokens with it. */
static void test_text_escape_keeps_utf8_and_escapes_everything_else(void)
{
    static const struct {
        const char *in, *out;
    } cases[] = {
        {"plain \\ text", "plain \\ text"},
        {"\033[31m", "\\x1B[31m"},
        {"caf\xC3\xA9 \xE2\x82\xAC \xF0\x9F\x98\x80", "caf\xC3\xA9 \xE2\x82\xAC \xF0\x9F\x98\x80"},
        {"\xC2\x9B" "2J", "\\xC2\\x9B2J"},                 /* C1 control CSI */
        {"\xC2\xA0", "\xC2\xA0"},                           /* U+00A0, the first kept */
        {"\xC0\xAF", "\\xC0\\xAF"},                         /* overlong '/' */
        {"\xED\xA0\x80", "\\xED\\xA0\\x80"},                /* a surrogate */
        {"\xF4\x90\x80\x80", "\\xF4\\x90\\x80\\x80"},       /* beyond U+10FFFF */
        {"a\xFF" "b\x7F", "a\\xFFb\\x7F"},
        {"\xE2\x82", "\\xE2\\x82"},                         /* cut short */
    };
    char buf[64];
    size_t i;
    for (i = 0; i < sizeof cases / sizeof *cases; i++) {
        rt_text_escape(cases[i].in, strlen(cases[i].in), buf, sizeof buf);
        if (strcmp(buf, cases[i].out) != 0) {
            printf("  case %lu: got '%s'\n", (unsigned long)i, buf);
            CHECK(strcmp(buf, cases[i].out) == 0);
        }
    }
    /* NUL inside the bytes is escaped; text that does not fit ends with "..."
     * cut before a whole escape or character */
    CHECK(strcmp(rt_text_escape("a\0b", 3, buf, sizeof buf), "a\\x00b") == 0);
    CHECK(strcmp(rt_text_escape("abcdefghij", 10, buf, 8), "abcd...") == 0);
    CHECK(strcmp(rt_text_escape("abcdefg", 7, buf, 8), "abcdefg") == 0);
    CHECK(strcmp(rt_text_escape("a\033bcdef", 7, buf, 9), "a\\x1B...") == 0);
    CHECK(strcmp(rt_text_escape("ab\033", 3, buf, 8), "ab\\x1B") == 0);
    CHECK(strcmp(rt_text_escape("abc\xE2\x82\xAC" "d", 7, buf, 7), "abc...") == 0);
    CHECK(strcmp(rt_text_escape("abc\xE2\x82\xAC" "d", 7, buf, 8), "abc\xE2\x82\xAC" "d") == 0);
    CHECK(strcmp(rt_text_escape("abc", 3, buf, 3), "") == 0);
    /* the parser's quotes follow the same rule */
    CHECK_FAILS(MINIMAL "sphere r\xC3\xA4" "dius 1\n", 4, 8, "unknown key 'r\xC3\xA4" "dius' in sphere");
    CHECK_FAILS(MINIMAL "sphere \xFF\xC2\x9B 1\n", 4, 8, "unknown key '\\xFF\\xC2\\x9B' in sphere");
}

static void test_integers_must_be_decimal_integers(void)
{
    CHECK_FAILS(MINIMAL "image width 1.5 height 2\n", 4, 13, "expected an integer for 'width', found '1.5'");
    CHECK_FAILS(MINIMAL "image width 1e3 height 2\n", 4, 13, "expected an integer for 'width', found '1e3'");
    CHECK_FAILS(MINIMAL "image width 0x10 height 2\n", 4, 13, "expected an integer for 'width', found '0x10'");
    CHECK_FAILS(MINIMAL "render spp 1.2.3\n", 4, 12, "malformed number '1.2.3' for 'spp'");
    CHECK_FAILS(MINIMAL "render spp nan\n", 4, 12, "non-finite number 'nan' for 'spp'");
    CHECK_FAILS(MINIMAL "render depth 99999999999999999999999\n", 4, 14,
                "depth must be in 0..64, found 99999999999999999999999");
    CHECK_FAILS(MINIMAL "render depth -1\n", 4, 14, "depth must be in 0..64, found -1");
    CHECK_FAILS(MINIMAL "image width 65537 height 1\n", 4, 13, "image 65537 x 1 is too large");
    CHECK_FAILS(MINIMAL "image width 10 height 65537\n", 4, 23, "image 10 x 65537 is too large");
}

static void test_decimal_point_does_not_depend_on_the_locale(void)
{
    static const char *const locales[] = {"de_DE.UTF-8", "de_DE.utf8", "fr_FR.UTF-8", "de_DE", "C.UTF-8"};
    size_t i;
    const char *old = setlocale(LC_NUMERIC, NULL);
    char saved[64];
    snprintf(saved, sizeof saved, "%s", old ? old : "C");
    for (i = 0; i < sizeof locales / sizeof *locales; i++) {
        if (!setlocale(LC_NUMERIC, locales[i]))
            continue;
        CHECK(sphere_radius_of("0.25") == (rt_real)0.25);
        CHECK(sphere_radius_of("1.5e1") == 15);
    }
    setlocale(LC_NUMERIC, saved);
}

static void test_material_names_are_case_sensitive_and_may_be_keywords(void)
{
    rt_scene *s = parse_ok("camera eye 0 1 4 lookat 0 0 0 up 0 1 0 fov 45\n"
                           "material Gold reflective n 1 1 1 kappa 1 1 1\n"
                           "material gold refractive n 1.5\n"
                           "material sphere rough kd 1 1 1 ks 0 0 0 shininess 0\n"
                           "material _a-1_B rough kd 0 0 0 ks 0 0 0 shininess 0\n"
                           "sphere center 0 0 0 radius 1 material gold\n"
                           "sphere center 0 0 0 radius 1 material Gold\n"
                           "sphere center 0 0 0 radius 1 material sphere\n"
                           "sphere center 0 0 0 radius 1 material _a-1_B\n", NULL);
    const rt_sphere *sp;
    size_t n;
    CHECK(s != NULL);
    if (!s)
        return;
    sp = rt_scene_spheres(s, &n);
    CHECK(n == 4);
    if (n == 4)
        CHECK(sp[0].material == 1 && sp[1].material == 0 && sp[2].material == 2 && sp[3].material == 3);
    rt_scene_destroy(s);
    CHECK_FAILS(MINIMAL "material -x rough kd 0 0 0 ks 0 0 0 shininess 0\n", 4, 10, "invalid material name '-x'");
    CHECK_FAILS(MINIMAL "material a.b rough kd 0 0 0 ks 0 0 0 shininess 0\n", 4, 10, "invalid material name 'a.b'");
    CHECK_FAILS(MINIMAL "sphere center 0 0 0 radius 1 material m!\n", 4, 39, "invalid material name 'm!'");
}

static void test_many_materials_are_found_by_name(void)
{
    enum { COUNT = 2000 };
    size_t cap = 64 * 2 * COUNT + 256, len = 0, n, i;
    char *text = malloc(cap);
    rt_scene *s = NULL;
    rt_error e;
    const rt_sphere *sp;
    CHECK(text != NULL);
    if (!text)
        return;
    len += (size_t)snprintf(text + len, cap - len, "camera eye 0 1 4 lookat 0 0 0 up 0 1 0 fov 45\n");
    for (i = 0; i < COUNT; i++)
        len += (size_t)snprintf(text + len, cap - len, "material m%lu refractive n %lu\n", (unsigned long)i,
                                (unsigned long)i + 1);
    for (i = 0; i < COUNT; i++)
        len += (size_t)snprintf(text + len, cap - len, "sphere center 0 0 0 radius 1 material m%lu\n",
                                (unsigned long)(COUNT - 1 - i));
    CHECK_STATUS(rt_scene_parse_buffer(text, len, "many", NULL, &s, NULL, &e), RT_OK);
    if (s) {
        const rt_material *m = rt_scene_materials(s, &n);
        bool all = n == COUNT;
        sp = rt_scene_spheres(s, &n);
        all = all && n == COUNT;
        for (i = 0; all && i < COUNT; i++)
            all = sp[i].material == COUNT - 1 - i && m[sp[i].material].as.refractive.n == (rt_real)(COUNT - i);
        CHECK(all);
        rt_scene_destroy(s);
    }
    free(text);
}

static void test_keywords_and_keys_are_lowercase(void)
{
    CHECK_FAILS(MINIMAL "SPHERE center 0 0 0 radius 1 material m\n", 4, 1, "unknown keyword 'SPHERE'");
    CHECK_FAILS(MINIMAL "sphere Center 0 0 0 radius 1 material m\n", 4, 8, "unknown key 'Center' in sphere");
    CHECK_FAILS(MINIMAL "render fresnel Exact\n", 4, 16, "expected schlick or exact for 'fresnel', found 'Exact'");
    CHECK_FAILS(MINIMAL "light Point position 0 0 0 intensity 1 1 1\n", 4, 7, "unknown light type 'Point'");
}

static void test_other_statement_errors(void)
{
    CHECK_FAILS(MINIMAL "light\n", 4, 1, "expected a light type after 'light'");
    CHECK_FAILS(MINIMAL "material x\n", 4, 10, "expected a material kind after 'x'");
    CHECK_FAILS(MINIMAL "ambient 1 1\n", 4, 1, "expected 3 numbers for 'ambient', found 2");
    CHECK_FAILS(MINIMAL "ambient\n", 4, 1, "expected 3 numbers for 'ambient', found end of line");
    CHECK_FAILS(MINIMAL "background x 1 1\n", 4, 12, "expected 3 numbers for 'background', found 'x'");
    CHECK_FAILS(MINIMAL "light point position 0 0 0 intensity 1 -1 1\n", 4, 40,
                "intensity must be >= 0 in every component, found -1");
    CHECK_FAILS(MINIMAL "image width 10 height 10 width 20\n", 4, 26, "duplicate key 'width' in image (first at column 7)");
    CHECK_FAILS(MINIMAL "image height 10\n", 4, 1, "missing key 'width' in image");
    CHECK_FAILS(MINIMAL "image width 10 height 10\nimage width 10 height 10\n", 5, 1,
                "duplicate statement 'image' (first on line 4)");
    CHECK_FAILS(MINIMAL "ambient 0 0 0\nambient 0 0 0\n", 5, 1, "duplicate statement 'ambient' (first on line 4)");
    CHECK_FAILS(MINIMAL "background 0 0 0\nbackground 0 0 0\n", 5, 1, "duplicate statement 'background'");
    CHECK_FAILS(MINIMAL "render spp 1\nrender spp 2\n", 5, 1, "duplicate statement 'render'");
    CHECK_FAILS(MINIMAL "material m2 reflective n 1 1 1 kappa 1 -1 1\n", 4, 40,
                "kappa must be >= 0 in every component, found -1");
    CHECK_FAILS(MINIMAL "material m2 rough kd 0 0 0 ks 0 0 0 shininess 1 ka 0 0 -1\n", 4, 56,
                "ka must be >= 0 in every component, found -1");
    CHECK_FAILS(MINIMAL "sphere center 0 0 0 radius 1 material\n", 4, 30, "expected a material name for 'material', found end of line");
    CHECK_FAILS(MINIMAL "render fresnel\n", 4, 8, "expected schlick or exact for 'fresnel', found end of line");
    CHECK_FAILS(MINIMAL "image width\n", 4, 7, "expected an integer for 'width', found end of line");
    CHECK_FAILS("camera eye 0 0 0 lookat " HUGE_TEXT " 0 0 up 0 1 0 fov 45\n" MINIMAL, 1, 25,
                "eye and lookat are too far apart or too close together");
    CHECK_FAILS("camera eye 0 1 4 lookat 0 0 0 up 0 1 4.0000000000000001 fov 45\n" MINIMAL, 1, 34,
                "up is parallel to the view direction");
}

static void test_tiny_and_huge_directions_are_normalised(void)
{
    rt_render_job job;
    rt_scene *s = parse_ok("camera eye 0 1 4 lookat 0 0 0 up 0 1e-30 0 fov 45\n"
                           "material m rough kd 0.5 0.5 0.5 ks 0 0 0 shininess 1\n"
                           "plane point 0 0 0 normal 0 1e-30 1e-30 material m\n"
                           "cylinder base 0 0 0 axis 3e30 0 4e30 radius 1 height 1 material m\n"
                           "light directional direction 1e-30 0 0 radiance 1 1 1\n", &job);
    size_t n;
    CHECK(s != NULL);
    if (!s)
        return;
    {
        rt_real h = 1 / rt_real_sqrt((rt_real)2);
        CHECK_VEC_NEAR(rt_scene_planes(s, &n)[0].normal, 0, h, h);
        CHECK_VEC_NEAR(rt_scene_cylinders(s, &n)[0].axis, 0.6, 0, 0.8);
        CHECK_VEC_NEAR(rt_scene_lights(s, &n)[0].direction, 1, 0, 0);
        CHECK_VEC_NEAR(job.camera.v, 0, 4 / rt_real_sqrt((rt_real)17), -1 / rt_real_sqrt((rt_real)17));
    }
    rt_scene_destroy(s);
}

/* ---- the render job ---- */

/* The camera, image and render statements of a file over
 * rt_render_job_default: every other field keeps its default. */
static void test_a_files_job_is_the_default_job_with_its_camera_image_and_render_statements(void)
{
    static const char *const text =
        "camera eye 1 2 3 lookat 0 0.5 -1 up 0 0 2 fov 60.5\n"
        "image width 320 height 200 encoding linear\n"
        "render depth 7 spp 4 fresnel exact\n"
        "material m rough kd 0.5 0.5 0.5 ks 0 0 0 shininess 1\n"
        "sphere center 0 0 0 radius 1 material m\n";
    rt_render_job want, job, buffered;
    rt_scene *s = NULL;
    rt_error e;
    rt_render_job_default(&want);
    CHECK_STATUS(rt_camera_set(&want.camera, rt_vec3_make(1, 2, 3), rt_vec3_make(0, (rt_real)0.5, -1),
                               rt_vec3_make(0, 0, 2), (rt_real)60.5), RT_OK);
    want.options.width = 320;
    want.options.height = 200;
    want.encoding = RT_ENCODING_LINEAR;
    want.options.max_depth = 7;
    want.options.spp = 4;
    want.options.fresnel = RT_FRESNEL_EXACT;
    job_poison(&job);
    CHECK_STATUS(rt_scene_parse(text, "job", &s, &job, &e), RT_OK);
    CHECK(jobs_equal(&job, &want));
    rt_scene_destroy(s);
    job_poison(&buffered);
    CHECK_STATUS(rt_scene_parse_buffer(text, strlen(text), "job", NULL, &s, &buffered, &e), RT_OK);
    CHECK(jobs_equal(&buffered, &want));
    rt_scene_destroy(s);
}

/* A file read from disk gives the job its text gives. */
static void test_loading_a_file_gives_the_job_parsing_its_text_gives(void)
{
    size_t size;
    char *text = read_file(seed_path, &size);
    rt_render_job loaded, parsed, want;
    rt_load_options lo;
    rt_scene *a = NULL, *b = NULL;
    rt_error e;
    CHECK(text != NULL);
    if (!text)
        return;
    memset(&lo, 0, sizeof lo);
    job_poison(&loaded);
    job_poison(&parsed);
    CHECK_STATUS(rt_scene_load_with(seed_path, &lo, &a, &loaded, &e), RT_OK);
    CHECK_STATUS(rt_scene_parse_buffer(text, size, seed_path, NULL, &b, &parsed, &e), RT_OK);
    CHECK(jobs_equal(&loaded, &parsed));
    /* the seed's: its camera, 640 x 480 linear, the default render settings */
    rt_render_job_default(&want);
    CHECK_STATUS(rt_camera_set(&want.camera, rt_vec3_make(0, (rt_real)0.4, (rt_real)3.0),
                               rt_vec3_make(0, (rt_real)-0.1, 0), rt_vec3_make(0, 1, 0), 45), RT_OK);
    want.encoding = RT_ENCODING_LINEAR;
    CHECK(jobs_equal(&loaded, &want));
    rt_scene_destroy(a);
    rt_scene_destroy(b);
    free(text);
}

static int stop_at_once(void *ud)
{
    (void)ud;
    return 1;
}

/* However a parse or load fails (a statement, the whole file, a missing
 * file, a cancel, a NULL text), the caller's job keeps every byte, even
 * when the camera, image and render statements came before the error. */
static void test_a_failed_parse_or_load_leaves_the_job_untouched(void)
{
    static const char *const statement_error =
        "camera eye 1 2 3 lookat 0 0 0 up 0 1 0 fov 30\n"
        "image width 32 height 16 encoding linear\n"
        "render depth 2 spp 9 fresnel exact\n"
        "material m rough kd 0.5 0.5 0.5 ks 0 0 0 shininess 1\n"
        "sphere center 0 0 0 radius -1 material m\n";
    static const char *const no_objects =
        "camera eye 1 2 3 lookat 0 0 0 up 0 1 0 fov 30\n"
        "image width 32 height 16 encoding linear\n"
        "render depth 2 spp 9 fresnel exact\n";
    rt_render_job job;
    rt_load_options lo;
    rt_scene *s = (rt_scene *)&s;
    rt_error e;
    job_poison(&job);
    CHECK_STATUS(rt_scene_parse(statement_error, "t", &s, &job, &e), RT_ERR_PARSE);
    CHECK(s == NULL && e.line == 5 && job_is_poison(&job));
    CHECK_STATUS(rt_scene_parse_buffer(no_objects, strlen(no_objects), "t", NULL, &s, &job, &e), RT_ERR_PARSE);
    CHECK(s == NULL && e.line == 0 && job_is_poison(&job));
    CHECK_STATUS(rt_scene_parse(NULL, "t", &s, &job, &e), RT_ERR_INVALID_ARGUMENT);
    CHECK(job_is_poison(&job));
    CHECK_STATUS(rt_scene_load("tests/scenes/no-such-file.scene", &s, &job, &e), RT_ERR_IO);
    CHECK(s == NULL && job_is_poison(&job));
    CHECK_STATUS(rt_scene_load("tests/scenes/bad/zero_axis.scene", &s, &job, &e), RT_ERR_PARSE);
    CHECK(s == NULL && job_is_poison(&job));
    memset(&lo, 0, sizeof lo);
    lo.cancel = stop_at_once;
    CHECK_STATUS(rt_scene_load_with(seed_path, &lo, &s, &job, &e), RT_ERR_CANCELLED);
    CHECK(s == NULL && job_is_poison(&job));
    lo.cancel = NULL;
    lo.max_bytes = 16;
    CHECK_STATUS(rt_scene_load_with(seed_path, &lo, &s, &job, &e), RT_ERR_INPUT_TOO_LARGE);
    CHECK(s == NULL && job_is_poison(&job));
}

/* Renders scene and job at 16 x 12 into img (zeroed on failure). */
static void render_small(const rt_scene *scene, rt_render_job job, rt_image *img)
{
    job.options.width = 16;
    job.options.height = 12;
    img->pixels = NULL;
    CHECK_STATUS(rt_render(scene, &job, img, NULL), RT_OK);
}

static void test_a_scene_is_read_from_a_stream(void)
{
    rt_scene *a = NULL, *b = NULL;
    rt_render_job ja, jb;
    rt_image ia, ib;
    rt_error e;
    rt_load_options lo;
    FILE *f;
    /* the file's scene, read from an open stream, renders the same pixels */
    CHECK_STATUS(rt_scene_load("examples/scenes/mesh.scene", &a, &ja, &e), RT_OK);
    f = fopen("examples/scenes/mesh.scene", "rb");
    CHECK(f != NULL);
    if (!f || !a) {
        rt_scene_destroy(a);
        return;
    }
    /* model files are found from the name's directory, as from a path's */
    CHECK_STATUS(rt_scene_load_stream(f, "examples/scenes/piped", NULL, &b, &jb, &e), RT_OK);
    CHECK(feof(f)); /* read to its end, and left open */
    fclose(f);
    if (b) {
        render_small(a, ja, &ia);
        render_small(b, jb, &ib);
        CHECK(ia.pixels && ib.pixels && memcmp(ia.pixels, ib.pixels, 16 * 12 * 3 * sizeof(float)) == 0);
        rt_image_free(&ia);
        rt_image_free(&ib);
    }
    rt_scene_destroy(a);
    rt_scene_destroy(b);
    /* errors name the stream as the caller called it */
    f = tmpfile();
    CHECK(f != NULL);
    if (!f)
        return;
    fputs("material m rough kd 1 1 1 ks 0 0 0 shininess 1\nsphere center 0 0 0 radius -1 material m\n", f);
    rewind(f);
    CHECK_STATUS(rt_scene_load_stream(f, "<stdin>", NULL, &b, &jb, &e), RT_ERR_PARSE);
    CHECK(b == NULL && strcmp(e.file, "<stdin>") == 0 && e.line == 2);
    /* the size limit holds for a stream too */
    rewind(f);
    memset(&lo, 0, sizeof lo);
    lo.max_bytes = 16;
    CHECK_STATUS(rt_scene_load_stream(f, "<stdin>", &lo, &b, &jb, &e), RT_ERR_INPUT_TOO_LARGE);
    CHECK(b == NULL);
    CHECK_STATUS(rt_scene_load_stream(f, NULL, NULL, &b, &jb, &e), RT_ERR_INVALID_ARGUMENT);
    CHECK(b == NULL);
    fclose(f);
    CHECK_STATUS(rt_scene_load_stream(NULL, "x", NULL, &b, &jb, &e), RT_ERR_INVALID_ARGUMENT);
    CHECK(b == NULL);
}

/* ---- the broken-scene corpus ---- */

static const char *const bad_scenes[] = {
    "ambient_extra_token.scene", "bad_encoding.scene", "bad_fresnel.scene",
    "comment_glued_to_token.scene", "control_character.scene", "crlf_columns.scene",
    "cylinder_height_negative.scene", "cylinder_height_zero.scene", "cylinder_radius_zero.scene",
    "duplicate_key.scene", "duplicate_statement.scene", "empty.scene", "eye_is_lookat.scene",
    "fov_180.scene", "fov_zero.scene", "glass_n_negative.scene", "glass_n_too_large.scene",
    "glass_n_two_numbers.scene",
    "hex_without_digits.scene", "image_height_negative.scene", "image_too_large.scene",
    "image_too_many_pixels.scene", "image_width_not_integer.scene", "image_width_zero.scene",
    "infinity.scene", "invalid_material_name.scene", "keyword_uppercase.scene", "long_number.scene",
    "malformed_exponent.scene", "malformed_number.scene", "material_name_case.scene",
    "material_used_before_defined.scene", "metal_kappa_too_large.scene", "metal_n_zero.scene",
    "missing_key.scene",
    "missing_key_camera.scene", "missing_material_name.scene", "missing_value.scene", "nan.scene",
    "negative_ambient.scene", "negative_colour.scene", "negative_radiance.scene",
    "negative_shininess.scene", "no_camera.scene", "no_final_newline.scene", "no_objects.scene",
    "not_a_number.scene", "number_out_of_range.scene", "radius_negative.scene", "radius_zero.scene",
    "redefined_material.scene", "render_depth_too_large.scene", "render_empty.scene",
    "render_spp_zero.scene", "tab_columns.scene", "too_few_numbers.scene", "too_many_numbers.scene",
    "triangle_collinear.scene", "triangle_equal_vertices.scene", "triangle_missing_key.scene",
    "triangle_too_large.scene", "mesh_smooth_and_flat.scene", "mesh_missing_file.scene",
    "undefined_material.scene", "unknown_key.scene", "unknown_keyword.scene",
    "unknown_light_type.scene", "unknown_material_kind.scene", "up_parallel.scene", "up_zero.scene",
    "zero_axis.scene", "zero_direction.scene", "zero_normal.scene",
};

/* Reads "# expect: LINE:COLUMN: substring" from the first line of text. */
static bool corpus_expectation(const char *text, size_t size, int *line, int *column, char *sub, size_t n)
{
    const char *prefix = "# expect: ";
    size_t plen = strlen(prefix), i, k = 0;
    char *end;
    if (size < plen || memcmp(text, prefix, plen) != 0)
        return false;
    i = plen;
    *line = (int)strtol(text + i, &end, 10);
    if (end == text + i || *end != ':')
        return false;
    i = (size_t)(end - text) + 1;
    *column = (int)strtol(text + i, &end, 10);
    if (end == text + i || end[0] != ':' || end[1] != ' ')
        return false;
    for (i = (size_t)(end - text) + 2; i < size && text[i] != '\n' && text[i] != '\r' && k + 1 < n; i++)
        sub[k++] = text[i];
    sub[k] = '\0';
    return k > 0;
}

static void test_each_broken_scene_gives_its_error(void)
{
    size_t i, count = sizeof bad_scenes / sizeof *bad_scenes;
    for (i = 0; i < count; i++) {
        char path[256], sub[256], formatted[700], prefix[300];
        int line, column;
        size_t size;
        char *text;
        rt_scene *s = (rt_scene *)&s;
        rt_render_job job;
        rt_error e;
        rt_status st;
        bool ok;
        snprintf(path, sizeof path, "tests/scenes/bad/%s", bad_scenes[i]);
        text = read_file(path, &size);
        CHECK(text != NULL);
        if (!text)
            continue;
        ok = corpus_expectation(text, size, &line, &column, sub, sizeof sub);
        free(text);
        if (!ok) {
            printf("  %s: no '# expect: LINE:COLUMN: message' first line\n", path);
            CHECK(ok);
            continue;
        }
        job_poison(&job);
        st = rt_scene_load(path, &s, &job, &e);
        rt_error_format(&e, formatted, sizeof formatted);
        if (line > 0)
            snprintf(prefix, sizeof prefix, "%s:%d:%d: ", path, line, column);
        else
            snprintf(prefix, sizeof prefix, "%s: ", path);
        ok = st == RT_ERR_PARSE && s == NULL && e.line == line && e.column == column &&
             strstr(e.message, sub) != NULL && strcmp(e.file, path) == 0 &&
             strncmp(formatted, prefix, strlen(prefix)) == 0 && job_is_poison(&job);
        if (!ok)
            printf("  %s: want %d:%d: %s\n    got %s: %s\n", path, line, column, sub, rt_status_string(st),
                   formatted);
        CHECK(ok);
        if (st == RT_OK)
            rt_scene_destroy(s);
    }
    check_directory_is_listed("tests/scenes/bad", bad_scenes, count);
}

/* ---- files, errors and their formatting ---- */

static void test_a_missing_file_is_an_io_error(void)
{
    rt_scene *s = (rt_scene *)&s;
    rt_error e;
    CHECK_STATUS(rt_scene_load("tests/scenes/no-such-file.scene", &s, NULL, &e), RT_ERR_IO);
    CHECK(s == NULL);
    CHECK(e.line == 0 && strstr(e.message, "cannot open") != NULL);
    CHECK(strcmp(e.file, "tests/scenes/no-such-file.scene") == 0);
#ifdef __linux__
    s = (rt_scene *)&s;
    CHECK_STATUS(rt_scene_load("tests", &s, NULL, &e), RT_ERR_IO);
    CHECK(s == NULL && strstr(e.message, "cannot") != NULL);
#endif
}

static void test_error_format_puts_file_line_and_column_first(void)
{
    rt_error e;
    char buf[600], small[8];
    memset(&e, 0, sizeof e);
    strcpy(e.file, "a.scene");
    strcpy(e.message, "bad thing");
    e.line = 12;
    e.column = 5;
    rt_error_format(&e, buf, sizeof buf);
    CHECK(strcmp(buf, "a.scene:12:5: bad thing") == 0);
    e.column = 0;
    rt_error_format(&e, buf, sizeof buf);
    CHECK(strcmp(buf, "a.scene:12: bad thing") == 0);
    e.line = 0;
    rt_error_format(&e, buf, sizeof buf);
    CHECK(strcmp(buf, "a.scene: bad thing") == 0);
    memset(small, 'x', sizeof small);
    rt_error_format(&e, small, sizeof small);
    CHECK(strcmp(small, "a.scene") == 0);
    small[0] = 'x';
    rt_error_format(&e, small, 0);
    CHECK(small[0] == 'x');
}

static void test_long_names_are_truncated_in_the_error(void)
{
    char name[1000];
    rt_scene *s;
    rt_error e;
    memset(name, 'n', sizeof name - 1);
    name[sizeof name - 1] = '\0';
    CHECK_STATUS(rt_scene_parse("", name, &s, NULL, &e), RT_ERR_PARSE);
    CHECK(strlen(e.file) == sizeof e.file - 1 && strncmp(e.file, name, sizeof e.file - 1) == 0);
    CHECK_STATUS(rt_scene_parse("", NULL, &s, NULL, &e), RT_ERR_PARSE);
    CHECK(strlen(e.file) > 0);
}

static void test_null_arguments_are_invalid(void)
{
    rt_scene *s = (rt_scene *)&s;
    rt_error e;
    rt_render_job job;
    job_poison(&job);
    CHECK_STATUS(rt_scene_parse(NULL, "x", &s, &job, &e), RT_ERR_INVALID_ARGUMENT);
    CHECK(s == NULL);
    CHECK_STATUS(rt_scene_parse(MINIMAL, "x", NULL, &job, &e), RT_ERR_INVALID_ARGUMENT);
    s = (rt_scene *)&s;
    CHECK_STATUS(rt_scene_parse_buffer(NULL, 3, "x", NULL, &s, &job, &e), RT_ERR_INVALID_ARGUMENT);
    CHECK(s == NULL);
    CHECK_STATUS(rt_scene_load(NULL, &s, &job, &e), RT_ERR_INVALID_ARGUMENT);
    CHECK(s == NULL);
    CHECK(job_is_poison(&job));
    /* err and job may be NULL */
    CHECK_STATUS(rt_scene_parse("", "x", &s, NULL, NULL), RT_ERR_PARSE);
    CHECK(s == NULL);
    CHECK_STATUS(rt_scene_parse(MINIMAL, "x", &s, NULL, NULL), RT_OK);
    CHECK(s != NULL);
    rt_scene_destroy(s);
}

/* ---- robustness ---- */

static void test_empty_and_comment_only_input_has_no_objects(void)
{
    CHECK(parse_fails_at("", 0, 0, 0, "no objects"));
    CHECK(parse_fails_at(NULL, 0, 0, 0, "no objects"));
    CHECK_FAILS("\n\n\n", 0, 0, "no objects");
    CHECK_FAILS("# nothing\n   # here\n\t\r\n#", 0, 0, "no objects");
    CHECK_FAILS("camera eye 0 1 4 lookat 0 0 0 up 0 1 0 fov 45\n", 0, 0, "no objects");
    CHECK_FAILS("material m rough kd 0.5 0.5 0.5 ks 0 0 0 shininess 1\n"
                "sphere center 0 0 0 radius 1 material m\n",
                0, 0, "no camera");
}

static void test_seed_without_final_newline_or_with_crlf_or_bom_parses_the_same(void)
{
    size_t size, i, k = 0;
    char *text = read_file(seed_path, &size), *crlf;
    rt_scene *a = NULL, *b = NULL, *c = NULL;
    rt_render_job ja, jb, jc;
    rt_error e;
    CHECK(text != NULL && size > 1 && text[size - 1] == '\n');
    if (!text)
        return;
    crlf = malloc(2 * size + 3);
    CHECK(crlf != NULL);
    if (!crlf) {
        free(text);
        return;
    }
    memcpy(crlf, "\xEF\xBB\xBF", 3);
    k = 3;
    for (i = 0; i < size; i++) {
        if (text[i] == '\n')
            crlf[k++] = '\r';
        crlf[k++] = text[i];
    }
    CHECK_STATUS(rt_scene_parse_buffer(text, size - 1, "a", NULL, &a, &ja, &e), RT_OK);
    CHECK_STATUS(rt_scene_parse_buffer(crlf, k, "b", NULL, &b, &jb, &e), RT_OK);
    CHECK_STATUS(rt_scene_parse_buffer(crlf + 3, k - 3, "c", NULL, &c, &jc, &e), RT_OK);
    if (a && b && c) {
        size_t na, nb, nc;
        const rt_sphere *sa = rt_scene_spheres(a, &na), *sb = rt_scene_spheres(b, &nb),
                        *sc = rt_scene_spheres(c, &nc);
        CHECK(na == 3 && nb == 3 && nc == 3);
        CHECK(memcmp(sa, sb, 3 * sizeof *sa) == 0 && memcmp(sa, sc, 3 * sizeof *sa) == 0);
        rt_scene_planes(a, &na);
        rt_scene_planes(b, &nb);
        CHECK(na == 1 && nb == 1);
        CHECK(jobs_equal(&ja, &jb) && jobs_equal(&ja, &jc));
    }
    /* with a BOM, columns on line 1 still count from the first real byte */
    crlf[3] = 'X';
    CHECK(parse_fails_at(crlf, k, 1, 1, "unknown keyword 'X"));
    rt_scene_destroy(a);
    rt_scene_destroy(b);
    rt_scene_destroy(c);
    free(crlf);
    free(text);
}

static void test_nul_bytes_are_errors_outside_comments_and_size_bounds_the_input(void)
{
    static const char text[] = MINIMAL "# a NUL \0 in a comment\n";
    static const char bad[] = MINIMAL "sphere center 0 0 0 radius 1\0 material m\n";
    static const char tail[] = MINIMAL "garbage that is never read";
    rt_scene *s = NULL;
    rt_error e;
    CHECK_STATUS(rt_scene_parse_buffer(text, sizeof text - 1, "t", NULL, &s, NULL, &e), RT_OK);
    rt_scene_destroy(s);
    CHECK(parse_fails_at(bad, sizeof bad - 1, 4, 29, "unexpected control character \\x00"));
    CHECK_STATUS(rt_scene_parse_buffer(tail, strlen(MINIMAL), "t", NULL, &s, NULL, &e), RT_OK);
    rt_scene_destroy(s);
    /* a buffer cut inside a token */
    CHECK(parse_fails_at(MINIMAL, strlen(MINIMAL) - 3, 3, 30, "expected a material name for 'material', found end of line"));
}

static void test_a_one_megabyte_line_is_read_whole(void)
{
    enum { BIG = 1 << 20 };
    char *text = malloc(2 * BIG + 256);
    size_t len;
    rt_scene *s = NULL;
    rt_error e;
    CHECK(text != NULL);
    if (!text)
        return;
    /* 1 MB of spaces inside a statement: the sphere is still whole */
    len = (size_t)sprintf(text, "%s", MINIMAL "sphere center 0 0 0");
    memset(text + len, ' ', BIG);
    len += BIG;
    len += (size_t)sprintf(text + len, "radius 3 material m\n");
    CHECK_STATUS(rt_scene_parse_buffer(text, len, "big", NULL, &s, NULL, &e), RT_OK);
    if (s) {
        size_t n;
        const rt_sphere *sp = rt_scene_spheres(s, &n);
        CHECK(n == 2 && sp[1].radius == 3);
        rt_scene_destroy(s);
    }
    /* an error after it has the right column */
    len = (size_t)sprintf(text, "%s", MINIMAL "sphere center 0 0 0");
    memset(text + len, ' ', BIG);
    len += BIG;
    len += (size_t)sprintf(text + len, "radius x material m\n");
    CHECK(parse_fails_at(text, len, 4, 20 + BIG + 7, "expected a number for 'radius', found 'x'"));
    /* a 1 MB comment, then a 1 MB keyword (quoted, shortened) */
    text[0] = '#';
    memset(text + 1, 'c', BIG);
    text[BIG + 1] = '\n';
    memset(text + BIG + 2, 'k', BIG - 2);
    CHECK(parse_fails_at(text, 2 * BIG, 2, 1, "unknown keyword 'kkkkkkkkkk"));
    /* a 1 MB number */
    len = (size_t)sprintf(text, "%s", MINIMAL "sphere center 0 0 0 radius 1");
    memset(text + len, '0', BIG);
    len += BIG;
    len += (size_t)sprintf(text + len, " material m\n");
    CHECK(parse_fails_at(text, len, 4, 28, "(longer than 256 characters)"));
    free(text);
}

static uint32_t lcg(uint32_t *state)
{
    *state = *state * 1664525u + 1013904223u;
    return *state >> 8;
}

/* One buffer: OK or PARSE, *out set accordingly, a sane position. */
static bool parses_cleanly(const char *buf, size_t len)
{
    rt_scene *s = (rt_scene *)&s;
    rt_error e;
    size_t lines = 1, i;
    rt_status st = rt_scene_parse_buffer(buf, len, "fuzz", NULL, &s, NULL, &e);
    for (i = 0; i < len; i++)
        lines += buf[i] == '\n';
    if (st == RT_OK) {
        bool ok = s != NULL && rt_scene_is_committed(s);
        rt_scene_destroy(s);
        return ok;
    }
    return st == RT_ERR_PARSE && s == NULL && e.line >= 0 && (size_t)e.line <= lines && e.column >= 0 &&
           (e.line == 0 || e.column >= 1) && e.message[0] != '\0' &&
           memchr(e.message, '\0', sizeof e.message) != NULL;
}

static void test_random_garbage_never_crashes(void)
{
    enum { BUFFERS = 4000, MAX_LEN = 600 };
    static const char alphabet[] = "0123456789.-+eEx #\n\r\t abcdefghijklmnopqrstuvwxyz_";
    char buf[MAX_LEN];
    uint32_t seed = 20240611u, state = seed;
    int i;
    bool all = true;
    for (i = 0; i < BUFFERS && all; i++) {
        size_t len = lcg(&state) % MAX_LEN, k;
        bool text = i & 1; /* half bytes, half text-like tokens */
        for (k = 0; k < len; k++)
            buf[k] = text ? alphabet[lcg(&state) % (sizeof alphabet - 1)] : (char)(lcg(&state) & 255);
        all = parses_cleanly(buf, len);
        if (!all)
            printf("  buffer %d of seed %lu failed\n", i, (unsigned long)seed);
    }
    CHECK(all);
}

static void test_mutated_seed_scenes_never_crash(void)
{
    enum { MUTANTS = 4000 };
    size_t size;
    char *seed_text = read_file(seed_path, &size), *buf;
    uint32_t seed = 7u, state = seed;
    int i, ok = 0;
    bool all = true;
    CHECK(seed_text != NULL);
    if (!seed_text)
        return;
    buf = malloc(size);
    for (i = 0; buf && i < MUTANTS && all; i++) {
        int edits = 1 + (int)(lcg(&state) % 4), j;
        size_t len = size;
        memcpy(buf, seed_text, size);
        for (j = 0; j < edits; j++) {
            size_t at = lcg(&state) % len;
            switch (lcg(&state) % 4) {
            case 0: buf[at] = (char)(lcg(&state) & 255); break;           /* any byte */
            case 1: buf[at] = " \n#.-e0x"[lcg(&state) % 8]; break;       /* a telling one */
            case 2: len = at + 1; break;                                    /* truncate */
            default: memmove(buf + at, buf + at + 1, len - at - 1); len--; /* delete */
            }
            if (len == 0)
                break;
        }
        all = parses_cleanly(buf, len);
        if (!all)
            printf("  mutant %d of seed %lu failed\n", i, (unsigned long)seed);
        ok += all;
    }
    CHECK(all);
    CHECK(ok == MUTANTS);
    free(buf);
    free(seed_text);
}

/* ---- memory ---- */

static void test_every_allocation_failure_is_clean(void)
{
    size_t size;
    char *text = read_file(seed_path, &size);
    counting c;
    rt_allocator a = counting_allocator(&c);
    long k;
    bool all = true;
    rt_status st = RT_ERR_NO_MEMORY;
    CHECK(text != NULL);
    if (!text)
        return;
    for (k = 1; k < 10000 && st != RT_OK; k++) {
        rt_scene *s = (rt_scene *)&s;
        rt_render_job job;
        rt_error e;
        a = counting_allocator(&c);
        c.fail_at = k;
        job_poison(&job);
        st = rt_scene_parse_buffer(text, size, "seed", &a, &s, &job, &e);
        if (st == RT_OK) {
            all = all && s != NULL && c.bytes > 0 && !job_is_poison(&job);
            rt_scene_destroy(s);
        } else if (st != RT_ERR_NO_MEMORY || s != NULL || strcmp(e.message, "out of memory") != 0 ||
                   !job_is_poison(&job)) {
            printf("  failing allocation %ld: %s\n", k, rt_status_string(st));
            all = false;
        }
        if (c.bytes != 0 || c.blocks != 0) {
            printf("  failing allocation %ld: %lld bytes in %ld blocks left\n", k, c.bytes, c.blocks);
            all = false;
        }
    }
    CHECK_STATUS(st, RT_OK);
    CHECK(k > 2); /* at least the scene and one array were allocated */
    CHECK(all);
    free(text);
}

static void test_every_allocation_failure_while_loading_a_file_is_clean(void)
{
    counting c;
    rt_allocator a;
    rt_load_options lo = { NULL, 0, NULL, NULL };
    long k;
    bool all = true;
    rt_status st = RT_ERR_NO_MEMORY;
    lo.alloc = &a;
    for (k = 1; k < 10000 && st != RT_OK; k++) {
        rt_scene *s = (rt_scene *)&s;
        rt_error e;
        a = counting_allocator(&c);
        c.fail_at = k;
        st = rt_scene_load_with(seed_path, &lo, &s, NULL, &e);
        if (st == RT_OK)
            rt_scene_destroy(s);
        else if (st != RT_ERR_NO_MEMORY || s != NULL)
            all = false;
        all = all && c.bytes == 0 && c.blocks == 0;
    }
    CHECK_STATUS(st, RT_OK);
    CHECK(all);
}

static void test_a_failing_allocator_with_many_materials_is_clean(void)
{
    /* enough materials to grow the name table and the scene's arrays */
    char text[8192];
    size_t len = 0;
    counting c;
    rt_allocator a;
    long k;
    int i;
    bool all = true;
    rt_status st = RT_ERR_NO_MEMORY;
    len += (size_t)snprintf(text + len, sizeof text - len, "camera eye 0 1 4 lookat 0 0 0 up 0 1 0 fov 45\n");
    for (i = 0; i < 40; i++)
        len += (size_t)snprintf(text + len, sizeof text - len,
                                "material m%d rough kd 0.5 0.5 0.5 ks 0 0 0 shininess 1\n"
                                "sphere center %d 0 0 radius 1 material m%d\n",
                                i, i, i);
    for (k = 1; k < 10000 && st != RT_OK; k++) {
        rt_scene *s = (rt_scene *)&s;
        rt_error e;
        a = counting_allocator(&c);
        c.fail_at = k;
        st = rt_scene_parse_buffer(text, len, "many", &a, &s, NULL, &e);
        if (st == RT_OK)
            rt_scene_destroy(s);
        else if (st != RT_ERR_NO_MEMORY || s != NULL)
            all = false;
        all = all && c.bytes == 0 && c.blocks == 0;
    }
    CHECK_STATUS(st, RT_OK);
    CHECK(k > 10);
    CHECK(all);
}

static void test_a_parse_error_frees_everything(void)
{
    counting c;
    rt_allocator a = counting_allocator(&c);
    rt_load_options lo = { NULL, 0, NULL, NULL };
    rt_scene *s = (rt_scene *)&s;
    rt_error e;
    lo.alloc = &a;
    CHECK_STATUS(rt_scene_parse_buffer(MINIMAL MINIMAL, strlen(MINIMAL MINIMAL), "t", &a, &s, NULL, &e), RT_ERR_PARSE);
    CHECK(s == NULL);
    CHECK(c.allocations > 0 && c.bytes == 0 && c.blocks == 0);
    CHECK_STATUS(rt_scene_load_with("tests/scenes/bad/zero_axis.scene", &lo, &s, NULL, &e), RT_ERR_PARSE);
    CHECK(c.bytes == 0 && c.blocks == 0);
}

int main(void)
{
    RUN(test_seed_scene_parses_to_the_seed_objects);
    RUN(test_every_example_scene_loads_and_is_committed);
    RUN(test_every_statement_and_key_is_parsed_to_its_value);
    RUN(test_keys_and_statements_may_come_in_any_order);
    RUN(test_comments_and_blank_lines_are_ignored_anywhere);
    RUN(test_refractive_index_is_one_number_or_the_first_of_three);
    RUN(test_ka_defaults_to_pi_kd_and_can_be_given);
    RUN(test_optional_statements_take_their_defaults);
    RUN(test_background_follows_ambient_unless_given);
    RUN(test_render_keys_are_each_optional);
    RUN(test_numbers_use_c_syntax);
    RUN(test_malformed_and_nonfinite_numbers_are_rejected_at_their_column);
    RUN(test_numbers_beyond_rt_real_are_out_of_range);
    RUN(test_numeric_limits_name_the_key_the_value_and_the_range);
    RUN(test_text_escape_keeps_utf8_and_escapes_everything_else);
    RUN(test_integers_must_be_decimal_integers);
    RUN(test_decimal_point_does_not_depend_on_the_locale);
    RUN(test_material_names_are_case_sensitive_and_may_be_keywords);
    RUN(test_many_materials_are_found_by_name);
    RUN(test_keywords_and_keys_are_lowercase);
    RUN(test_other_statement_errors);
    RUN(test_tiny_and_huge_directions_are_normalised);
    RUN(test_a_files_job_is_the_default_job_with_its_camera_image_and_render_statements);
    RUN(test_loading_a_file_gives_the_job_parsing_its_text_gives);
    RUN(test_a_failed_parse_or_load_leaves_the_job_untouched);
    RUN(test_each_broken_scene_gives_its_error);
    RUN(test_a_missing_file_is_an_io_error);
    RUN(test_a_scene_is_read_from_a_stream);
    RUN(test_error_format_puts_file_line_and_column_first);
    RUN(test_long_names_are_truncated_in_the_error);
    RUN(test_null_arguments_are_invalid);
    RUN(test_empty_and_comment_only_input_has_no_objects);
    RUN(test_seed_without_final_newline_or_with_crlf_or_bom_parses_the_same);
    RUN(test_nul_bytes_are_errors_outside_comments_and_size_bounds_the_input);
    RUN(test_a_one_megabyte_line_is_read_whole);
    RUN(test_random_garbage_never_crashes);
    RUN(test_mutated_seed_scenes_never_crash);
    RUN(test_every_allocation_failure_is_clean);
    RUN(test_every_allocation_failure_while_loading_a_file_is_clean);
    RUN(test_a_failing_allocator_with_many_materials_is_clean);
    RUN(test_a_parse_error_frees_everything);
    return check_summary("test_scene_file");
}
