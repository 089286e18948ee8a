/* Tests of rt_trace and rt_render against the shading model worked out by
 * hand: background and depth limit, Lambert and Blinn-Phong terms at hit
 * points computed by hand, shadows, inverse-square point lights, mirrors at
 * normal incidence (F0 times what they reflect), the glass sphere's series of
 * internal reflections cut at max_depth, render statistics, determinism, and
 * the same image at scales 1e-3, 1 and 1e3. */
#include <float.h>
#include <string.h>
#include "raytrace.h"
#include "check.h"
#include "shorthand.h"

#define EPS RT_REAL_EPSILON

static rt_ray ray(rt_vec3 o, rt_vec3 d)
{
    return rt_ray_make(o, d);
}

#define CHECK_RGB_REL(c, rr, gg, bb, tol)                                            \
    do {                                                                             \
        CHECK_REL((c).x, rr, tol);                                                   \
        CHECK_REL((c).y, gg, tol);                                                   \
        CHECK_REL((c).z, bb, tol);                                                   \
    } while (0)

/* An empty scene with ambient La and background bg. */
static rt_scene *empty_scene(rt_vec3 la, rt_vec3 bg)
{
    rt_scene *s = NULL;
    CHECK_STATUS(rt_scene_create(&s, NULL), RT_OK);
    CHECK(s);
    if (!s)
        return NULL;
    CHECK_STATUS(rt_scene_set_ambient(s, la), RT_OK);
    CHECK_STATUS(rt_scene_set_background(s, bg), RT_OK);
    return s;
}

static uint32_t add_material(rt_scene *s, rt_material m)
{
    uint32_t id = 0;
    CHECK_STATUS(rt_scene_add_material(s, &m, &id), RT_OK);
    return id;
}

/* The default options with max_depth and the Fresnel model set, tracing
 * every branch (cutoff 0), so that the closed forms below hold to rounding. */
static rt_render_options exact_options(int depth, rt_fresnel_mode fresnel)
{
    rt_render_options o;
    rt_render_options_default(&o);
    o.max_depth = depth;
    o.fresnel = fresnel;
    o.cutoff = 0;
    return o;
}

/* The radiance rt_trace gives with options o, which it must accept. */
static rt_vec3 trace(const rt_scene *s, const rt_render_options *o, rt_ray r, int depth)
{
    rt_vec3 c;
    CHECK_STATUS(rt_trace(s, o, r, depth, NULL, &c), RT_OK);
    return c;
}

/* ---- background and depth ---- */

static void test_a_miss_returns_the_background(void)
{
    rt_scene *s = empty_scene(v3(0.1, 0.2, 0.3), v3(0.5, 0.25, 0.125));
    rt_vec3 c;
    rt_render_options o;
    rt_render_options_default(&o);
    if (!s)
        return;
    add_material(s, rt_material_rough(v3(1, 1, 1), v3(0, 0, 0), 1));
    CHECK_STATUS(rt_scene_add_sphere(s, sphere(v3(0, 0, 0), 1, 0)), RT_OK);
    CHECK_STATUS(rt_scene_commit(s), RT_OK);
    c = trace(s, &o, ray(v3(0, 5, 5), v3(0, 0, -1)), 0);
    CHECK(c.x == 0.5 && c.y == 0.25 && c.z == 0.125);
    rt_scene_destroy(s);
}

static void test_background_defaults_to_the_ambient_radiance(void)
{
    rt_scene *s = NULL;
    rt_vec3 c;
    rt_render_options o;
    rt_render_options_default(&o);
    CHECK_STATUS(rt_scene_create(&s, NULL), RT_OK);
    CHECK(s);
    if (!s)
        return;
    CHECK_STATUS(rt_scene_set_ambient(s, v3(0.4, 0.4, 0.4)), RT_OK);
    CHECK_STATUS(rt_scene_commit(s), RT_OK);
    c = trace(s, &o, ray(v3(0, 0, 0), v3(0, 0, -1)), 0);
    CHECK(c.x == (rt_real)0.4 && c.y == (rt_real)0.4 && c.z == (rt_real)0.4);
    rt_scene_destroy(s);
}

static void test_depth_beyond_max_depth_returns_ambient(void)
{
    rt_scene *s = empty_scene(v3(0.1, 0.2, 0.3), v3(0.5, 0.25, 0.125));
    rt_ray hit = ray(v3(0, 0, 5), v3(0, 0, -1)), miss = ray(v3(0, 5, 5), v3(0, 0, -1));
    rt_vec3 c;
    rt_render_options o;
    rt_render_options_default(&o);
    if (!s)
        return;
    add_material(s, rt_material_rough(v3(1, 1, 1), v3(0, 0, 0), 1));
    CHECK_STATUS(rt_scene_add_sphere(s, sphere(v3(0, 0, 0), 1, 0)), RT_OK);
    CHECK_STATUS(rt_scene_commit(s), RT_OK);
    CHECK(o.max_depth == 5);
    c = trace(s, &o, hit, 6);
    CHECK(c.x == (rt_real)0.1 && c.y == (rt_real)0.2 && c.z == (rt_real)0.3);
    c = trace(s, &o, miss, 6);
    CHECK(c.x == (rt_real)0.1 && c.y == (rt_real)0.2 && c.z == (rt_real)0.3);
    /* at max_depth itself the ray is still traced: ka La = pi * La here */
    c = trace(s, &o, hit, 5);
    CHECK_REL(c.x, 3.14159265358979323846 * (rt_real)0.1, 8 * EPS);
    c = trace(s, &o, miss, 5);
    CHECK(c.x == 0.5);
    rt_scene_destroy(s);
}

static void test_zero_or_nan_direction_returns_the_background(void)
{
    volatile rt_real zero = 0;
    rt_scene *s = empty_scene(v3(0.1, 0.2, 0.3), v3(0.5, 0.25, 0.125));
    rt_vec3 c;
    rt_render_options o;
    rt_render_options_default(&o);
    if (!s)
        return;
    add_material(s, rt_material_rough(v3(1, 1, 1), v3(0, 0, 0), 1));
    CHECK_STATUS(rt_scene_add_sphere(s, sphere(v3(0, 0, 0), 1, 0)), RT_OK);
    CHECK_STATUS(rt_scene_commit(s), RT_OK);
    c = trace(s, &o, ray(v3(0, 0, 5), v3(0, 0, 0)), 0);
    CHECK(rt_vec3_is_finite(c) && c.x == 0.5 && c.y == 0.25 && c.z == 0.125);
    c = trace(s, &o, ray(v3(0, 0, 0), v3(0, 0, 0)), 0); /* from inside, too */
    CHECK(rt_vec3_is_finite(c) && c.x == 0.5);
    c = trace(s, &o, ray(v3(0, 0, 5), v3(0, zero / zero, -1)), 0);
    CHECK(rt_vec3_is_finite(c) && c.x == 0.5);
    rt_scene_destroy(s);
}

/* ---- rough materials ---- */

/* Unit sphere at the origin; the ray down -z at x = 0.6 hits (0.6, 0, 0.8),
 * where the normal is (0.6, 0, 0.8); l = (1, 1, 1)/sqrt 3, so
 * n.l = 1.4 / sqrt 3. With ks = 0 the radiance is kd Le (n.l) + ka La. */
static void test_diffuse_sphere_under_directional_light_is_kd_le_ndotl_plus_ka_la(void)
{
    rt_vec3 la = v3(0.2, 0.3, 0.4), le = v3(2, 3, 4), ka = v3(0.5, 0.25, 0.125), kd = v3(0.6, 0.4, 0.2);
    rt_scene *s = empty_scene(la, v3(0, 0, 0));
    long double ndl = 1.4L / sqrtl(3);
    rt_render_job job;
    rt_image img;
    rt_vec3 c;
    if (!s)
        return;
    rt_render_job_default(&job);
    add_material(s, rt_material_rough_ka(ka, kd, v3(0, 0, 0), 10));
    CHECK_STATUS(rt_scene_add_sphere(s, sphere(v3(0, 0, 0), 1, 0)), RT_OK);
    CHECK_STATUS(rt_scene_add_light(s, rt_light_directional(v3(1, 1, 1), le)), RT_OK);
    CHECK_STATUS(rt_scene_commit(s), RT_OK);
    c = trace(s, &job.options, ray(v3(0.6, 0, 5), v3(0, 0, -1)), 0);
    CHECK_RGB_REL(c, kd.x * le.x * ndl + ka.x * la.x, kd.y * le.y * ndl + ka.y * la.y,
                  kd.z * le.z * ndl + ka.z * la.z, 16 * EPS);
    /* the same through the centre of a 1 x 1 render looking down -z at x = 0.6 */
    CHECK_STATUS(rt_camera_set(&job.camera, v3(0.6, 0, 5), v3(0.6, 0, 0), v3(0, 1, 0), 30), RT_OK);
    job.options.width = job.options.height = 1;
    CHECK_STATUS(rt_render(s, &job, &img, NULL), RT_OK);
    if (img.pixels) {
        float *p = rt_image_at(&img, 0, 0);
        CHECK_RGB_REL(v3(p[0], p[1], p[2]), kd.x * le.x * ndl + ka.x * la.x, kd.y * le.y * ndl + ka.y * la.y,
                      kd.z * le.z * ndl + ka.z * la.z, FLT_EPSILON + 16 * EPS);
    }
    rt_image_free(&img);
    rt_scene_destroy(s);
}

/* A ray to the origin of the plane z = 0 along d = (1, 0, -1)/sqrt 2:
 * with l = (1, 0, 1)/sqrt 2 (the mirror direction) h = n and n.h = 1, so
 * L = Le (kd / sqrt 2 + ks); with l = (0, 0, 1), h bisects n and -d at
 * 22.5 degrees, so L = Le (kd + ks cos^s(pi / 8)). */
static void test_specular_term_is_ks_le_ndoth_to_the_shininess(void)
{
    rt_vec3 le = v3(1, 2, 3), kd = v3(0.3, 0.2, 0.1), ks = v3(0.5, 0.6, 0.7);
    rt_ray r = ray(v3(-1, 0, 1), v3(1, 0, -1));
    long double s2 = sqrtl(2), cs = powl(cosl(3.14159265358979323846264L / 8), 20);
    rt_render_options o;
    int k;
    rt_render_options_default(&o);
    for (k = 0; k < 2; k++) {
        rt_scene *s = empty_scene(v3(0.7, 0.7, 0.7), v3(0, 0, 0));
        rt_vec3 c;
        if (!s)
            return;
        add_material(s, rt_material_rough_ka(v3(0, 0, 0), kd, ks, 20));
        CHECK_STATUS(rt_scene_add_plane(s, plane(v3(0, 0, 0), v3(0, 0, 1), 0)), RT_OK);
        CHECK_STATUS(rt_scene_add_light(s, rt_light_directional(k ? v3(0, 0, 1) : v3(1, 0, 1), le)), RT_OK);
        CHECK_STATUS(rt_scene_commit(s), RT_OK);
        c = trace(s, &o, r, 0);
        if (k == 0)
            CHECK_RGB_REL(c, le.x * (kd.x / s2 + ks.x), le.y * (kd.y / s2 + ks.y), le.z * (kd.z / s2 + ks.z),
                          16 * EPS);
        else /* pow of a cosine rounded to an eps: 20 eps relative */
            CHECK_RGB_REL(c, le.x * (kd.x + ks.x * cs), le.y * (kd.y + ks.y * cs), le.z * (kd.z + ks.z * cs),
                          64 * EPS);
        rt_scene_destroy(s);
    }
}

static void test_light_behind_the_surface_contributes_nothing(void)
{
    rt_scene *s = empty_scene(v3(0.2, 0.2, 0.2), v3(0, 0, 0));
    rt_vec3 c;
    rt_render_options o;
    rt_render_options_default(&o);
    if (!s)
        return;
    add_material(s, rt_material_rough_ka(v3(0.5, 0.5, 0.5), v3(1, 1, 1), v3(1, 1, 1), 1));
    CHECK_STATUS(rt_scene_add_plane(s, plane(v3(0, 0, 0), v3(0, 0, 1), 0)), RT_OK);
    CHECK_STATUS(rt_scene_add_light(s, rt_light_directional(v3(0.3, 0, -1), v3(5, 5, 5))), RT_OK);
    CHECK_STATUS(rt_scene_commit(s), RT_OK);
    c = trace(s, &o, ray(v3(0, 0, 1), v3(0, 0, -1)), 0);
    CHECK_RGB_REL(c, 0.1, 0.1, 0.1, 4 * EPS);
    rt_scene_destroy(s);
}

/* The unit sphere is hit at (0, 0, 1) with n = (0, 0, 1); the light comes
 * from l = (1, 0, 1)/sqrt 2 and a sphere of radius 0.3 sits on that line 2
 * away (off the camera ray, which runs along the z axis). */
static void test_point_in_shadow_gets_only_the_ambient_term(void)
{
    rt_vec3 la = v3(0.2, 0.3, 0.4), ka = v3(0.5, 0.25, 0.125), kd = v3(0.6, 0.4, 0.2), le = v3(2, 2, 2);
    rt_real s2 = rt_real_sqrt(2);
    rt_render_options o;
    int blocked;
    rt_render_options_default(&o);
    for (blocked = 0; blocked < 2; blocked++) {
        rt_scene *s = empty_scene(la, v3(0, 0, 0));
        rt_vec3 c;
        if (!s)
            return;
        add_material(s, rt_material_rough_ka(ka, kd, v3(0, 0, 0), 1));
        CHECK_STATUS(rt_scene_add_sphere(s, sphere(v3(0, 0, 0), 1, 0)), RT_OK);
        if (blocked)
            CHECK_STATUS(rt_scene_add_sphere(s, sphere(v3(s2, 0, 1 + s2), 0.3, 0)), RT_OK);
        CHECK_STATUS(rt_scene_add_light(s, rt_light_directional(v3(1, 0, 1), le)), RT_OK);
        CHECK_STATUS(rt_scene_commit(s), RT_OK);
        c = trace(s, &o, ray(v3(0, 0, 5), v3(0, 0, -1)), 0);
        if (blocked)
            CHECK_RGB_REL(c, ka.x * la.x, ka.y * la.y, ka.z * la.z, 4 * EPS);
        else
            CHECK_RGB_REL(c, ka.x * la.x + kd.x * 2 / sqrtl(2), ka.y * la.y + kd.y * 2 / sqrtl(2),
                          ka.z * la.z + kd.z * 2 / sqrtl(2), 16 * EPS);
        rt_scene_destroy(s);
    }
}

/* The plane z = 0 seen at its origin from (2, 0, 2); a point light on the
 * normal at height h gives kd I / h^2 (n.l = 1). A sphere beyond the light
 * does not shadow; one between does. */
static void test_point_light_contribution_scales_as_inverse_square(void)
{
    rt_vec3 kd = v3(0.5, 0.25, 1), in = v3(8, 8, 8);
    rt_real heights[2] = {2, 4};
    rt_vec3 c[2];
    rt_render_options o;
    int k, blocker;
    rt_render_options_default(&o);
    for (k = 0; k < 2; k++)
        for (blocker = 0; blocker < 3; blocker++) {
            rt_real h = heights[k];
            rt_scene *s = empty_scene(v3(0.3, 0.3, 0.3), v3(0, 0, 0));
            rt_vec3 got;
            if (!s)
                return;
            add_material(s, rt_material_rough_ka(v3(0, 0, 0), kd, v3(0, 0, 0), 1));
            CHECK_STATUS(rt_scene_add_plane(s, plane(v3(0, 0, 0), v3(0, 0, 1), 0)), RT_OK);
            CHECK_STATUS(rt_scene_add_light(s, rt_light_point(v3(0, 0, h), in)), RT_OK);
            if (blocker == 1) /* beyond the light */
                CHECK_STATUS(rt_scene_add_sphere(s, sphere(v3(0, 0, h + 1), 0.5, 0)), RT_OK);
            if (blocker == 2) /* between */
                CHECK_STATUS(rt_scene_add_sphere(s, sphere(v3(0, 0, h / 2), 0.25, 0)), RT_OK);
            CHECK_STATUS(rt_scene_commit(s), RT_OK);
            got = trace(s, &o, ray(v3(2, 0, 2), v3(-1, 0, -1)), 0);
            if (blocker == 2) {
                CHECK(got.x == 0 && got.y == 0 && got.z == 0);
            } else {
                CHECK_RGB_REL(got, kd.x * in.x / (h * h), kd.y * in.y / (h * h), kd.z * in.z / (h * h), 16 * EPS);
                if (blocker == 0)
                    c[k] = got;
            }
            rt_scene_destroy(s);
        }
    CHECK_REL(c[0].y, 4 * c[1].y, 16 * EPS);
}

/* ---- mirrors ---- */

static const rt_real gold_n[3] = {0.17, 0.35, 1.5}, gold_k[3] = {3.1, 2.7, 1.9};

static long double conductor_f0(int c)
{
    long double n = gold_n[c], k = gold_k[c];
    return ((n - 1) * (n - 1) + k * k) / ((n + 1) * (n + 1) + k * k);
}

/* A gold mirror (the plane z = 0) seen along its normal reflects the ray
 * straight back into the background; Schlick at cos = 1 is F0 and the exact
 * conductor formula at normal incidence is the same closed form. */
static void test_mirror_facing_the_camera_returns_f0_times_background(void)
{
    rt_vec3 bg = v3(0.3, 0.5, 0.7);
    int mode;
    for (mode = 0; mode < 2; mode++) {
        rt_scene *s = empty_scene(v3(0.1, 0.1, 0.1), bg);
        rt_render_options o;
        rt_vec3 c;
        if (!s)
            return;
        add_material(s, rt_material_reflective(v3(gold_n[0], gold_n[1], gold_n[2]), v3(gold_k[0], gold_k[1], gold_k[2])));
        CHECK_STATUS(rt_scene_add_plane(s, plane(v3(0, 0, 0), v3(0, 0, 1), 0)), RT_OK);
        CHECK_STATUS(rt_scene_commit(s), RT_OK);
        o = exact_options(5, mode ? RT_FRESNEL_EXACT : RT_FRESNEL_SCHLICK);
        c = trace(s, &o, ray(v3(0.25, -0.5, 3), v3(0, 0, -1)), 0);
        CHECK_RGB_REL(c, conductor_f0(0) * bg.x, conductor_f0(1) * bg.y, conductor_f0(2) * bg.z, 16 * EPS);
        rt_scene_destroy(s);
    }
}

/* At 53.13 degrees (cos 0.6) the mirror gives Schlick(F0, 0.6) or the
 * exact conductor reflectance per channel, times the background. */
static void test_oblique_mirror_uses_the_selected_fresnel_model(void)
{
    rt_vec3 bg = v3(0.3, 0.5, 0.7), n = v3(gold_n[0], gold_n[1], gold_n[2]), k = v3(gold_k[0], gold_k[1], gold_k[2]);
    rt_material m = rt_material_reflective(n, k);
    rt_ray r = ray(v3(-0.8, 0, 0.6), v3(0.8, 0, -0.6));
    int mode;
    for (mode = 0; mode < 2; mode++) {
        rt_scene *s = empty_scene(v3(0.1, 0.1, 0.1), bg);
        rt_render_options o;
        rt_vec3 c, f;
        if (!s)
            return;
        add_material(s, m);
        CHECK_STATUS(rt_scene_add_plane(s, plane(v3(0, 0, 0), v3(0, 0, 1), 0)), RT_OK);
        CHECK_STATUS(rt_scene_commit(s), RT_OK);
        o = exact_options(5, mode ? RT_FRESNEL_EXACT : RT_FRESNEL_SCHLICK);
        c = trace(s, &o, r, 0);
        f = mode ? rt_fresnel_conductor_rgb(0.6, n, k) : rt_fresnel_schlick_rgb(m.as.reflective.f0, 0.6);
        CHECK_RGB_REL(c, f.x * bg.x, f.y * bg.y, f.z * bg.z, 16 * EPS);
        rt_scene_destroy(s);
    }
}

static void test_mirror_at_max_depth_0_reflects_the_ambient_radiance(void)
{
    rt_vec3 la = v3(0.1, 0.2, 0.4);
    rt_scene *s = empty_scene(la, v3(0.3, 0.5, 0.7));
    rt_render_options o;
    rt_vec3 c;
    if (!s)
        return;
    add_material(s, rt_material_reflective(v3(gold_n[0], gold_n[1], gold_n[2]), v3(gold_k[0], gold_k[1], gold_k[2])));
    CHECK_STATUS(rt_scene_add_plane(s, plane(v3(0, 0, 0), v3(0, 0, 1), 0)), RT_OK);
    CHECK_STATUS(rt_scene_commit(s), RT_OK);
    o = exact_options(0, RT_FRESNEL_SCHLICK);
    c = trace(s, &o, ray(v3(0, 0, 3), v3(0, 0, -1)), 0);
    CHECK_RGB_REL(c, conductor_f0(0) * la.x, conductor_f0(1) * la.y, conductor_f0(2) * la.z, 16 * EPS);
    rt_scene_destroy(s);
}

/* Two parallel mirrors facing each other, seen along their normal: each
 * bounce multiplies by F0, and after max_depth bounces the ray returns La,
 * so L = F0^(D+1) La per channel. */
static void test_facing_mirrors_attenuate_by_f0_per_bounce_until_max_depth(void)
{
    rt_vec3 la = v3(0.5, 0.5, 0.5);
    int depth;
    for (depth = 0; depth <= 4; depth++) {
        rt_scene *s = empty_scene(la, v3(1, 1, 1));
        rt_render_options o;
        rt_vec3 c;
        if (!s)
            return;
        add_material(s, rt_material_reflective(v3(gold_n[0], gold_n[1], gold_n[2]), v3(gold_k[0], gold_k[1], gold_k[2])));
        CHECK_STATUS(rt_scene_add_plane(s, plane(v3(0, 0, 0), v3(0, 0, 1), 0)), RT_OK);
        CHECK_STATUS(rt_scene_add_plane(s, plane(v3(0, 0, 2), v3(0, 0, -1), 0)), RT_OK);
        CHECK_STATUS(rt_scene_commit(s), RT_OK);
        o = exact_options(depth, RT_FRESNEL_SCHLICK);
        c = trace(s, &o, ray(v3(0, 0, 1), v3(0, 0, -1)), 0);
        CHECK_RGB_REL(c, powl(conductor_f0(0), depth + 1) * la.x, powl(conductor_f0(1), depth + 1) * la.y,
                      powl(conductor_f0(2), depth + 1) * la.z, 16 * (depth + 1) * EPS);
        rt_scene_destroy(s);
    }
}

/* ---- glass ---- */

/* The radiance of a ray through the centre of a glass sphere (index 1.5),
 * at normal incidence everywhere, with F = ((n-1)/(n+1))^2 = 0.04 on both
 * sides (Schlick at cos 1 and the exact formula agree). A ray at depth k
 * inside the glass reaches the surface and splits into an inner reflection
 * and an outgoing ray at depth k + 1; an outgoing ray sees the background;
 * any ray deeper than D returns La:
 *   inner(k) = k > D ? La : F inner(k+1) + (1 - F) out(k+1)
 *   out(k)   = k > D ? La : bg
 *   L        = F out(1) + (1 - F) inner(1)          (for D >= 0) */
static long double glass_inner(int k, int depth, long double f, long double la, long double bg)
{
    long double out = k + 1 > depth ? la : bg;
    if (k > depth)
        return la;
    return f * glass_inner(k + 1, depth, f, la, bg) + (1 - f) * out;
}

static long double glass_centre_radiance(int depth, long double f, long double la, long double bg)
{
    return f * (1 > depth ? la : bg) + (1 - f) * glass_inner(1, depth, f, la, bg);
}

static void test_ray_through_glass_sphere_centre_sums_the_internal_reflections(void)
{
    rt_vec3 la = v3(0.2, 0.4, 0.6), bg = v3(0.9, 0.5, 0.1);
    long double f = 0.04L;
    int depth, mode;
    for (mode = 0; mode < 2; mode++)
        for (depth = 0; depth <= 5; depth++) {
            rt_scene *s = empty_scene(la, bg);
            rt_render_options o;
            rt_vec3 c;
            if (!s)
                return;
            add_material(s, rt_material_refractive(1.5));
            CHECK_STATUS(rt_scene_add_sphere(s, sphere(v3(0, 0, 0), 1, 0)), RT_OK);
            CHECK_STATUS(rt_scene_commit(s), RT_OK);
            o = exact_options(depth, mode ? RT_FRESNEL_EXACT : RT_FRESNEL_SCHLICK);
            c = trace(s, &o, ray(v3(0, 0, 5), v3(0, 0, -1)), 0);
            CHECK_RGB_REL(c, glass_centre_radiance(depth, f, la.x, bg.x), glass_centre_radiance(depth, f, la.y, bg.y),
                          glass_centre_radiance(depth, f, la.z, bg.z), 32 * EPS);
            rt_scene_destroy(s);
        }
    /* the two shallowest by hand: D = 1 gives F bg + (1 - F) La, and
     * D = 2 gives F bg + (1 - F)(F La + (1 - F) bg) */
    CHECK_NEAR(glass_centre_radiance(1, f, 0.2L, 0.9L), 0.04L * 0.9L + 0.96L * 0.2L, 2 * DBL_EPSILON);
    CHECK_NEAR(glass_centre_radiance(2, f, 0.2L, 0.9L), 0.04L * 0.9L + 0.96L * (0.04L * 0.2L + 0.96L * 0.9L), 2 * DBL_EPSILON);
}

/* The exact reflectance of light going from index n1 into n2 at incidence
 * cosine c (Snell for the transmitted cosine), from the textbook amplitudes. */
static long double fresnel_textbook(long double c, long double n1, long double n2)
{
    long double s = sqrtl(1 - c * c) * n1 / n2, ct = sqrtl(1 - s * s);
    long double rs = (n1 * c - n2 * ct) / (n1 * c + n2 * ct), rp = (n1 * ct - n2 * c) / (n1 * ct + n2 * c);
    return (rs * rs + rp * rp) / 2;
}

static long double schlick_ld(long double f0, long double c)
{
    return f0 + (1 - f0) * powl(1 - c, 5);
}

/* A glass slab between the planes z = -1 and z = 1, max_depth 1: a ray
 * meeting a face at 30 degrees splits into a reflected and a refracted ray
 * at depth 1. The one that leaves the slab sees the background; the one
 * that stays inside meets the other face at depth 1 and both its children,
 * at depth 2, return La. So entering, L = F bg + (1 - F) La, and leaving,
 * L = F La + (1 - F) bg, with F from Schlick at the cosine on the air side
 * (the transmitted one when leaving: sqrt(1 - (1.5 sin 30)^2)) or the exact
 * dielectric formula. */
static void test_oblique_glass_reflectance_uses_the_cosine_on_the_air_side(void)
{
    rt_vec3 la = v3(0.2, 0.4, 0.6), bg = v3(0.9, 0.5, 0.1);
    long double ci = sqrtl(3) / 2, ct = sqrtl(1 - 0.5625L);
    long double f0 = 0.04L;
    int mode, leaving;
    for (mode = 0; mode < 2; mode++)
        for (leaving = 0; leaving < 2; leaving++) {
            rt_scene *s = empty_scene(la, bg);
            long double f = mode ? (leaving ? fresnel_textbook(ci, 1.5L, 1) : fresnel_textbook(ci, 1, 1.5L))
                                 : schlick_ld(f0, leaving ? ct : ci);
            rt_render_options o;
            rt_vec3 c;
            rt_ray r = leaving ? ray(v3(0, 0, 0), v3(0.5, 0, rt_real_sqrt(3) / 2))
                               : ray(v3(-1, 0, 1 + rt_real_sqrt(3)), v3(0.5, 0, -rt_real_sqrt(3) / 2));
            if (!s)
                return;
            add_material(s, rt_material_refractive(1.5));
            CHECK_STATUS(rt_scene_add_plane(s, plane(v3(0, 0, 1), v3(0, 0, 1), 0)), RT_OK);
            CHECK_STATUS(rt_scene_add_plane(s, plane(v3(0, 0, -1), v3(0, 0, -1), 0)), RT_OK);
            CHECK_STATUS(rt_scene_commit(s), RT_OK);
            o = exact_options(1, mode ? RT_FRESNEL_EXACT : RT_FRESNEL_SCHLICK);
            c = trace(s, &o, r, 0);
            if (leaving)
                CHECK_RGB_REL(c, f * la.x + (1 - f) * bg.x, f * la.y + (1 - f) * bg.y, f * la.z + (1 - f) * bg.z,
                              64 * EPS);
            else
                CHECK_RGB_REL(c, f * bg.x + (1 - f) * la.x, f * bg.y + (1 - f) * la.y, f * bg.z + (1 - f) * la.z,
                              64 * EPS);
            rt_scene_destroy(s);
        }
}

/* Leaving glass beyond the critical angle everything reflects: a ray
 * started inside a glass slab (two planes) at 60 degrees from the normal,
 * sin 60 * 1.5 = 1.3 > 1, bounces between the faces until max_depth; each
 * bounce has F = 1, so the result is La exactly. */
static void test_total_internal_reflection_traps_the_ray_until_max_depth(void)
{
    rt_vec3 la = v3(0.2, 0.4, 0.6);
    rt_scene *s = empty_scene(la, v3(1, 1, 1));
    rt_render_stats st;
    rt_render_options o;
    rt_vec3 c;
    if (!s)
        return;
    add_material(s, rt_material_refractive(1.5));
    CHECK_STATUS(rt_scene_add_plane(s, plane(v3(0, 0, 1), v3(0, 0, 1), 0)), RT_OK);
    CHECK_STATUS(rt_scene_add_plane(s, plane(v3(0, 0, -1), v3(0, 0, -1), 0)), RT_OK);
    CHECK_STATUS(rt_scene_commit(s), RT_OK);
    rt_render_options_default(&o);
    memset(&st, 0, sizeof st);
    CHECK_STATUS(rt_trace(s, &o, ray(v3(0, 0, 0), v3(rt_real_sin(RT_PI / 3), 0, rt_real_cos(RT_PI / 3))), 0, &st, &c),
                 RT_OK);
    CHECK(c.x == la.x && c.y == la.y && c.z == la.z);
    CHECK(st.refracted_rays == 0);     /* never, under total internal reflection */
    CHECK(st.reflected_rays >= 5);     /* at depths 1 .. 5 (and the one at 6 returns La) */
    CHECK(st.deepest == 5);
    rt_scene_destroy(s);
}

/* ---- render ---- */

/* A diffuse plane filling the view from above, lit from above: every
 * primary ray hits it and casts one shadow ray that escapes. */
static void test_render_stats_count_primary_shadow_and_reflected_rays(void)
{
    rt_camera cam;
    int reflective;
    CHECK_STATUS(rt_camera_set(&cam, v3(0, 0, 1), v3(0, 0, 0), v3(0, 1, 0), 60), RT_OK);
    for (reflective = 0; reflective < 2; reflective++) {
        rt_scene *s = empty_scene(v3(0.1, 0.1, 0.1), v3(0, 0, 0));
        rt_render_job job;
        rt_render_stats st;
        rt_image img;
        uint64_t n = 8 * 6 * 4;
        if (!s)
            return;
        add_material(s, reflective ? rt_material_reflective(v3(0.2, 0.2, 0.2), v3(3, 3, 3))
                                   : rt_material_rough(v3(0.5, 0.5, 0.5), v3(0, 0, 0), 1));
        CHECK_STATUS(rt_scene_add_plane(s, plane(v3(0, 0, 0), v3(0, 0, 1), 0)), RT_OK);
        CHECK_STATUS(rt_scene_add_light(s, rt_light_directional(v3(0, 0, 1), v3(1, 1, 1))), RT_OK);
        CHECK_STATUS(rt_scene_commit(s), RT_OK);
        rt_render_job_default(&job);
        job.camera = cam;
        job.options.width = 8;
        job.options.height = 6;
        job.options.spp = 4;
        CHECK_STATUS(rt_render(s, &job, &img, &st), RT_OK);
        CHECK(st.primary_rays == n);
        CHECK(st.shadow_rays == (reflective ? 0 : n));
        CHECK(st.reflected_rays == (reflective ? n : 0));
        CHECK(st.refracted_rays == 0);
        /* primary and shadow or reflected rays each test the one plane;
         * only the primary rays hit it */
        CHECK(st.tests[RT_SHAPE_PLANE] == 2 * n);
        CHECK(st.hits[RT_SHAPE_PLANE] == n);
        CHECK(st.tests[RT_SHAPE_SPHERE] == 0 && st.tests[RT_SHAPE_CYLINDER] == 0);
        CHECK(st.deepest == reflective);
        CHECK(st.cutoff_branches == 0);
        rt_image_free(&img);
        rt_scene_destroy(s);
    }
}

/* Every sample sees the same uniformly lit plane, so supersampling changes
 * nothing but rounding: each pixel is kd Le + ka La. */
static void test_supersampled_uniform_plane_gives_the_single_sample_radiance(void)
{
    rt_scene *s = empty_scene(v3(0.1, 0.2, 0.3), v3(0, 0, 0));
    rt_render_job job;
    rt_image img;
    int i;
    if (!s)
        return;
    add_material(s, rt_material_rough_ka(v3(1, 1, 1), v3(0.5, 0.25, 0.125), v3(0, 0, 0), 1));
    CHECK_STATUS(rt_scene_add_plane(s, plane(v3(0, 0, 0), v3(0, 0, 1), 0)), RT_OK);
    CHECK_STATUS(rt_scene_add_light(s, rt_light_directional(v3(0, 0, 1), v3(2, 2, 2))), RT_OK);
    CHECK_STATUS(rt_scene_commit(s), RT_OK);
    rt_render_job_default(&job);
    CHECK_STATUS(rt_camera_set(&job.camera, v3(0, 0, 1), v3(0, 0, 0), v3(0, 1, 0), 60), RT_OK);
    job.options.width = 5;
    job.options.height = 4;
    job.options.spp = 7;
    CHECK_STATUS(rt_render(s, &job, &img, NULL), RT_OK);
    if (img.pixels)
        for (i = 0; i < 5 * 4; i++) {
            CHECK_REL(img.pixels[3 * i + 0], 1.1, 2 * FLT_EPSILON + 16 * EPS);
            CHECK_REL(img.pixels[3 * i + 1], 0.7, 2 * FLT_EPSILON + 16 * EPS);
            CHECK_REL(img.pixels[3 * i + 2], 0.55, 2 * FLT_EPSILON + 16 * EPS);
        }
    rt_image_free(&img);
    rt_scene_destroy(s);
}

/* A weak mirror (F0 = 0.04) with a cutoff of 0.5: its reflected ray is not
 * traced and counts as La, so the pixel is F0 La. */
static void test_branches_below_the_cutoff_count_as_ambient(void)
{
    rt_vec3 la = v3(0.5, 0.25, 1);
    rt_scene *s = empty_scene(la, v3(1, 1, 1));
    rt_render_options o;
    rt_render_stats st;
    rt_vec3 c;
    if (!s)
        return;
    add_material(s, rt_material_reflective(v3(1.5, 1.5, 1.5), v3(0, 0, 0)));
    CHECK_STATUS(rt_scene_add_plane(s, plane(v3(0, 0, 0), v3(0, 0, 1), 0)), RT_OK);
    CHECK_STATUS(rt_scene_commit(s), RT_OK);
    rt_render_options_default(&o);
    o.cutoff = 0.5;
    memset(&st, 0, sizeof st);
    CHECK_STATUS(rt_trace(s, &o, ray(v3(0, 0, 1), v3(0, 0, -1)), 0, &st, &c), RT_OK);
    CHECK_RGB_REL(c, 0.04 * la.x, 0.04 * la.y, 0.04 * la.z, 16 * EPS);
    CHECK(st.cutoff_branches == 1 && st.reflected_rays == 0);
    rt_scene_destroy(s);
}

static int cancel_after_two_rows(void *ud, int rows_done, int rows_total)
{
    int *calls = ud;
    (*calls)++;
    return rows_done >= 2 && rows_total == 6;
}

static void test_progress_callback_can_cancel_the_render(void)
{
    rt_scene *s = empty_scene(v3(0.1, 0.1, 0.1), v3(0, 0, 0));
    rt_render_job job;
    rt_image img;
    int calls = 0;
    if (!s)
        return;
    CHECK_STATUS(rt_scene_commit(s), RT_OK);
    rt_render_job_default(&job);
    job.options.width = 4;
    job.options.height = 6;
    job.options.progress = cancel_after_two_rows;
    job.options.progress_ud = &calls;
    CHECK_STATUS(rt_render(s, &job, &img, NULL), RT_ERR_CANCELLED);
    CHECK(img.pixels == NULL && calls == 2);
    rt_scene_destroy(s);
}

/* ---- the seed scene ---- */

/* The seed scene with geometry and camera (into *cam) scaled by `scale`
 * about the origin (light direction and radiances unchanged). */
static rt_scene *seed_scene(rt_real scale, rt_camera *cam)
{
    rt_scene *s = NULL;
    uint32_t orange, blue, gold, silver, glass;
    CHECK_STATUS(rt_camera_set(cam, rt_vec3_scale(v3(0, 0.4, 3.0), scale), rt_vec3_scale(v3(0, -0.1, 0), scale),
                               v3(0, 1, 0), 45), RT_OK);
    CHECK_STATUS(rt_scene_create(&s, NULL), RT_OK);
    CHECK(s);
    if (!s)
        return NULL;
    CHECK_STATUS(rt_scene_set_ambient(s, v3(0.4, 0.4, 0.4)), RT_OK);
    CHECK_STATUS(rt_scene_add_light(s, rt_light_directional(v3(1, 1, 1), v3(2, 2, 2))), RT_OK);
    orange = add_material(s, rt_material_rough(v3(.3, .2, .1), v3(2, 2, 2), 50));
    blue = add_material(s, rt_material_rough(v3(.1, .2, .3), v3(1, 1, 1), 30));
    gold = add_material(s, rt_material_reflective(v3(.17, .35, 1.5), v3(3.1, 2.7, 1.9)));
    silver = add_material(s, rt_material_reflective(v3(.14, .16, .13), v3(4.1, 2.3, 3.1)));
    glass = add_material(s, rt_material_refractive(1.5));
    CHECK_STATUS(rt_scene_add_sphere(s, sphere(rt_vec3_scale(v3(-0.85, -0.15, 0.10), scale), (rt_real)0.35 * scale, orange)),
                 RT_OK);
    CHECK_STATUS(rt_scene_add_sphere(s, sphere(rt_vec3_scale(v3(0.15, -0.10, -0.35), scale), (rt_real)0.40 * scale, gold)),
                 RT_OK);
    CHECK_STATUS(rt_scene_add_sphere(s, sphere(rt_vec3_scale(v3(0.75, -0.20, 0.35), scale), (rt_real)0.30 * scale, glass)),
                 RT_OK);
    CHECK_STATUS(rt_scene_add_cylinder(s, cylinder(rt_vec3_scale(v3(-0.25, -0.5, -1), scale), v3(0, 1, 0),
                                                   (rt_real)0.18 * scale, (rt_real)0.7 * scale, blue)), RT_OK);
    CHECK_STATUS(rt_scene_add_plane(s, plane(rt_vec3_scale(v3(0, -0.5, 0), scale), v3(0, 1, 0), silver)), RT_OK);
    CHECK_STATUS(rt_scene_commit(s), RT_OK);
    return s;
}

static rt_status render_small(const rt_scene *s, const rt_camera *cam, rt_fresnel_mode fresnel, int spp,
                              rt_image *img)
{
    rt_render_job job;
    rt_render_job_default(&job);
    job.camera = *cam;
    job.options.width = 64;
    job.options.height = 48;
    job.options.spp = spp;
    job.options.fresnel = fresnel;
    return rt_render(s, &job, img, NULL);
}

static void test_seed_scene_render_has_no_nan_or_inf(void)
{
    rt_camera cam;
    rt_scene *s = seed_scene(1, &cam);
    int mode, i, bad = 0;
    if (!s)
        return;
    for (mode = 0; mode < 2; mode++) {
        rt_image img;
        CHECK_STATUS(render_small(s, &cam, mode ? RT_FRESNEL_EXACT : RT_FRESNEL_SCHLICK, 1, &img), RT_OK);
        if (!img.pixels)
            continue;
        for (i = 0; i < 64 * 48 * 3; i++) {
            float v = img.pixels[i];
            if (!(v == v && v - v == 0 && v >= 0))
                bad++;
        }
        rt_image_free(&img);
    }
    CHECK(bad == 0);
    rt_scene_destroy(s);
}

static void test_rendering_the_same_scene_twice_gives_identical_bytes(void)
{
    rt_camera cam;
    rt_scene *s = seed_scene(1, &cam);
    int spp;
    if (!s)
        return;
    for (spp = 1; spp <= 4; spp += 3) {
        rt_image a, b;
        CHECK_STATUS(render_small(s, &cam, RT_FRESNEL_SCHLICK, spp, &a), RT_OK);
        CHECK_STATUS(render_small(s, &cam, RT_FRESNEL_SCHLICK, spp, &b), RT_OK);
        if (a.pixels && b.pixels)
            CHECK_IMAGE_SAME(&a, &b);
        rt_image_free(&a);
        rt_image_free(&b);
    }
    rt_scene_destroy(s);
}

static double image_rms(const rt_image *img)
{
    double sum = 0;
    size_t i, n = (size_t)img->width * (size_t)img->height * 3;
    for (i = 0; i < n; i++)
        sum += (double)img->pixels[i] * img->pixels[i];
    return sqrt(sum / (double)n);
}

/* The issue asks for the seed scene scaled by 1e-3 and 1e3 to render the
 * same image as at scale 1 within 1e-6 relative RMSE in double. The pixels
 * are floats, so a computation that differs in its last rt_real bits still
 * rounds to a different float now and then: that storage rounding allows
 * 8 FLT_EPSILON (9.5e-7, inside the 1e-6 asked for). The computation itself
 * is allowed 512 RT_REAL_EPSILON of relative error: 1.1e-13 in double, and
 * 6.1e-5 in float, for rounding that differs between the scales and is
 * amplified along the deepest paths (a reflected, refracted, internally
 * reflected ray inherits every earlier rounding); float measures about
 * 30 eps, while shadow acne or a light leak costs whole pixels (one pixel
 * wrong by the image's rms alone is 1 / sqrt(64 * 48) = 1.8% in rmse). */
static void test_scene_scaled_by_1e_3_and_1e3_renders_the_same_image(void)
{
    rt_real scales[2] = {1e-3, 1e3};
    double tol = 8 * FLT_EPSILON + 512 * RT_REAL_EPSILON;
    rt_camera cam, scaled_cam;
    rt_scene *s = seed_scene(1, &cam);
    rt_image ref;
    int k, mode;
    if (!s)
        return;
    for (mode = 0; mode < 2; mode++) {
        rt_fresnel_mode fm = mode ? RT_FRESNEL_EXACT : RT_FRESNEL_SCHLICK;
        CHECK_STATUS(render_small(s, &cam, fm, 1, &ref), RT_OK);
        if (!ref.pixels)
            continue;
        for (k = 0; k < 2; k++) {
            rt_scene *t = seed_scene(scales[k], &scaled_cam);
            rt_image img;
            rt_image_diff d;
            if (!t)
                continue;
            CHECK_STATUS(render_small(t, &scaled_cam, fm, 1, &img), RT_OK);
            if (img.pixels) {
                CHECK_STATUS(rt_image_compare(&ref, &img, RT_ENCODING_SRGB, &d), RT_OK);
                CHECK_NEAR(d.rmse / image_rms(&ref), 0, tol);
            }
            rt_image_free(&img);
            rt_scene_destroy(t);
        }
        rt_image_free(&ref);
    }
    rt_scene_destroy(s);
}

/* ---- radiance at the edge of rt_real ---- */

static bool is_finite_rgb(rt_vec3 c)
{
    return rt_vec3_is_finite(c) && c.x >= 0 && c.y >= 0 && c.z >= 0;
}

/* A ray straight down onto the plane z = 0 under a light straight above:
 * n.l = n.h = 1, so L = Le (kd + ks). In double these are kd 3e307,
 * ks 1e308 and Le 1e308, whose product overflows; in float the same
 * fractions of RT_REAL_MAX. Where Le (kd + ks) is beyond RT_REAL_MAX the
 * result is RT_REAL_MAX; kd + ks itself overflowing times Le = 0 is 0, not
 * NaN. */
static void test_overflowing_shading_saturates_at_the_largest_real(void)
{
#ifdef RT_REAL_FLOAT
    const rt_real kd = RT_REAL_MAX / 6, ks = RT_REAL_MAX / (rt_real)1.8, le = RT_REAL_MAX / (rt_real)1.8;
#else
    const rt_real kd = 3e307, ks = 1e308, le = 1e308;
#endif
    rt_scene *s = empty_scene(v3(0, 0, 0), v3(0, 0, 0));
    rt_vec3 c;
    rt_render_options o;
    rt_render_options_default(&o);
    if (!s)
        return;
    add_material(s, rt_material_rough_ka(v3(0, 0, 0), v3(kd, RT_REAL_MAX / 2, RT_REAL_MAX / 2),
                                         v3(ks, RT_REAL_MAX * (rt_real)0.75, RT_REAL_MAX * (rt_real)0.75), 10));
    CHECK_STATUS(rt_scene_add_plane(s, plane(v3(0, 0, 0), v3(0, 0, 1), 0)), RT_OK);
    CHECK_STATUS(rt_scene_add_light(s, rt_light_directional(v3(0, 0, 1), v3(le, 0, 0.5))), RT_OK);
    CHECK_STATUS(rt_scene_commit(s), RT_OK);
    c = trace(s, &o, ray(v3(0, 0, 1), v3(0, 0, -1)), 0);
    CHECK(is_finite_rgb(c));
    CHECK(c.x == RT_REAL_MAX);
    CHECK(c.y == 0);
    CHECK(c.z == RT_REAL_MAX / 2);
    rt_scene_destroy(s);
}

/* ka La beyond RT_REAL_MAX, a point light at distance 0.5 whose I / d^2
 * overflows, and a mirror and a glass sphere reflecting that: all finite,
 * and the saturated channels exactly RT_REAL_MAX (F * MAX for the mirror
 * and the glass within rounding). */
static void test_saturated_radiance_stays_finite_through_mirrors_and_glass(void)
{
    rt_scene *s = empty_scene(v3(RT_REAL_MAX, RT_REAL_MAX, RT_REAL_MAX), v3(RT_REAL_MAX, 1, 0));
    rt_vec3 c;
    uint32_t rough, mirror, glass;
    rt_render_options o;
    rt_render_options_default(&o);
    if (!s)
        return;
    rough = add_material(s, rt_material_rough_ka(v3(2, 2, 2), v3(1, 1, 1), v3(1, 1, 1), 10));
    mirror = add_material(s, rt_material_reflective(v3(1.5, 1.5, 1.5), v3(0, 0, 0)));
    glass = add_material(s, rt_material_refractive(1.5));
    CHECK_STATUS(rt_scene_add_plane(s, plane(v3(0, 0, 0), v3(0, 0, 1), rough)), RT_OK);
    CHECK_STATUS(rt_scene_add_sphere(s, sphere(v3(10, 0, 1), 1, mirror)), RT_OK);
    CHECK_STATUS(rt_scene_add_sphere(s, sphere(v3(20, 0, 1), 1, glass)), RT_OK);
    CHECK_STATUS(rt_scene_add_light(s, rt_light_point(v3(0, 0, 0.5), v3(RT_REAL_MAX / 2, 0, 0))), RT_OK);
    CHECK_STATUS(rt_scene_commit(s), RT_OK);
    c = trace(s, &o, ray(v3(0, 0, 1), v3(0, 0, -1)), 0);
    CHECK(is_finite_rgb(c) && c.x == RT_REAL_MAX && c.y == RT_REAL_MAX && c.z == RT_REAL_MAX);
    /* straight down onto the mirror's top: it reflects the background */
    c = trace(s, &o, ray(v3(10, 0, 5), v3(0, 0, -1)), 0);
    CHECK(is_finite_rgb(c));
    CHECK_REL(c.x, (rt_real)0.04 * RT_REAL_MAX, 16 * EPS);
    /* through the glass sphere's centre, every branch ends in the ambient
     * or the background, both RT_REAL_MAX in red */
    c = trace(s, &o, ray(v3(20, 0, 5), v3(0, 0, -1)), 0);
    CHECK(is_finite_rgb(c));
    CHECK_REL(c.x, RT_REAL_MAX, 64 * EPS);
    rt_scene_destroy(s);
}

/* A row of pixels across the plane z = 0 under a point light 0.5 above it:
 * for intensities from RT_REAL_MAX / 16 down by factors of 10, the render
 * with 10 times the intensity is nowhere darker (overflowing I / d^2 used to
 * count as no light, leaving the brightest spot black). */
static void test_a_ten_times_brighter_light_never_renders_a_darker_pixel(void)
{
    enum { W = 33 };
    rt_scene *s[2];
    rt_render_job job;
    rt_real i0 = RT_REAL_MAX / 16;
    int k, j, x, bad = 0;
    rt_render_job_default(&job);
    CHECK_STATUS(rt_camera_set(&job.camera, v3(0, 0, 3), v3(0, 0, 0), v3(0, 1, 0), 60), RT_OK);
    job.options.width = W;
    job.options.height = 1;
    for (k = 0; k < 30; k++, i0 /= 10) {
        rt_image img[2];
        for (j = 0; j < 2; j++) {
            rt_real i = j ? 10 * i0 : i0;
            img[j].pixels = NULL;
            s[j] = empty_scene(v3(0.1, 0.1, 0.1), v3(0, 0, 0));
            if (!s[j])
                continue;
            add_material(s[j], rt_material_rough(v3(0.5, 0.5, 0.5), v3(0.5, 0.5, 0.5), 10));
            CHECK_STATUS(rt_scene_add_plane(s[j], plane(v3(0, 0, 0), v3(0, 0, 1), 0)), RT_OK);
            CHECK_STATUS(rt_scene_add_light(s[j], rt_light_point(v3(0, 0, 0.5), v3(i, i, i))), RT_OK);
            CHECK_STATUS(rt_scene_commit(s[j]), RT_OK);
            CHECK_STATUS(rt_render(s[j], &job, &img[j], NULL), RT_OK);
        }
        if (img[0].pixels && img[1].pixels)
            for (x = 0; x < 3 * W; x++) {
                float a = img[0].pixels[x], b = img[1].pixels[x];
                if (!(b >= a && b - b == 0)) {
                    if (bad++ < 5)
                        printf("  I = %g, sample %d: %g, at 10 I: %g\n", (double)i0, x, a, b);
                }
            }
        for (j = 0; j < 2; j++) {
            rt_image_free(&img[j]);
            rt_scene_destroy(s[j]);
        }
    }
    CHECK(bad == 0);
}

int main(void)
{
    RUN(test_a_miss_returns_the_background);
    RUN(test_background_defaults_to_the_ambient_radiance);
    RUN(test_depth_beyond_max_depth_returns_ambient);
    RUN(test_zero_or_nan_direction_returns_the_background);
    RUN(test_diffuse_sphere_under_directional_light_is_kd_le_ndotl_plus_ka_la);
    RUN(test_specular_term_is_ks_le_ndoth_to_the_shininess);
    RUN(test_light_behind_the_surface_contributes_nothing);
    RUN(test_point_in_shadow_gets_only_the_ambient_term);
    RUN(test_point_light_contribution_scales_as_inverse_square);
    RUN(test_mirror_facing_the_camera_returns_f0_times_background);
    RUN(test_oblique_mirror_uses_the_selected_fresnel_model);
    RUN(test_mirror_at_max_depth_0_reflects_the_ambient_radiance);
    RUN(test_facing_mirrors_attenuate_by_f0_per_bounce_until_max_depth);
    RUN(test_ray_through_glass_sphere_centre_sums_the_internal_reflections);
    RUN(test_oblique_glass_reflectance_uses_the_cosine_on_the_air_side);
    RUN(test_total_internal_reflection_traps_the_ray_until_max_depth);
    RUN(test_render_stats_count_primary_shadow_and_reflected_rays);
    RUN(test_supersampled_uniform_plane_gives_the_single_sample_radiance);
    RUN(test_branches_below_the_cutoff_count_as_ambient);
    RUN(test_progress_callback_can_cancel_the_render);
    RUN(test_seed_scene_render_has_no_nan_or_inf);
    RUN(test_rendering_the_same_scene_twice_gives_identical_bytes);
    RUN(test_scene_scaled_by_1e_3_and_1e3_renders_the_same_image);
    RUN(test_overflowing_shading_saturates_at_the_largest_real);
    RUN(test_saturated_radiance_stays_finite_through_mirrors_and_glass);
    RUN(test_a_ten_times_brighter_light_never_renders_a_darker_pixel);
    return check_summary("test_trace");
}
