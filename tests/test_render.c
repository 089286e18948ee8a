/* rt_render: the render job, sampling, the weight cutoff, skipped work and
 * the accel paths. */
#include <stdlib.h>
#include <string.h>
#include "check.h"
#include "raytrace.h"

/* The seed scene, and its file's render job in *job. */
static rt_scene *load_seed(rt_render_job *job)
{
    rt_scene *s = NULL;
    rt_error err;
    CHECK_STATUS(rt_scene_load("examples/scenes/seed.scene", &s, job, &err), RT_OK);
    return s;
}

/* The seed's job at w x h. */
static rt_render_job seed_job(const rt_render_job *seed, int w, int h)
{
    rt_render_job job = *seed;
    job.options.width = w;
    job.options.height = h;
    return job;
}

static bool images_identical(const rt_image *a, const rt_image *b)
{
    return a->width == b->width && a->height == b->height &&
           memcmp(a->pixels, b->pixels, (size_t)a->width * (size_t)a->height * 3 * sizeof(float)) == 0;
}

static long differing_8bit(const rt_image *a, const rt_image *b, rt_encoding enc)
{
    rt_image_diff d;
    return rt_image_compare(a, b, enc, &d) == RT_OK ? d.differing_8bit : -1;
}

static void test_default_cutoff_keeps_the_seed_render_byte_identical(void)
{
    rt_render_job seed;
    rt_scene *s = load_seed(&seed);
    rt_render_job job;
    rt_image cut, uncut;
    rt_render_stats st_cut, st_uncut;
    if (!s)
        return;
    job = seed_job(&seed, 640, 480);
    CHECK(job.options.cutoff == RT_DEFAULT_CUTOFF);
    CHECK_STATUS(rt_render(s, &job, &cut, &st_cut), RT_OK);
    job.options.cutoff = 0;
    CHECK_STATUS(rt_render(s, &job, &uncut, &st_uncut), RT_OK);
    CHECK(differing_8bit(&cut, &uncut, RT_ENCODING_LINEAR) == 0);
    CHECK(differing_8bit(&cut, &uncut, RT_ENCODING_SRGB) == 0);
    CHECK(st_uncut.cutoff_branches == 0);
    CHECK(st_cut.cutoff_branches > 0);
    CHECK(st_cut.reflected_rays + st_cut.refracted_rays < st_uncut.reflected_rays + st_uncut.refracted_rays);
    rt_image_free(&cut);
    rt_image_free(&uncut);
    rt_scene_destroy(s);
}

static void test_a_cut_branch_changes_radiance_by_at_most_its_weight_times_the_range(void)
{
    /* A glass sphere seen head-on (F = 0.04 at normal incidence): with
     * cutoff 0.5 both reflection branches, of weights F at the front and
     * (1 - F) F at the back, are cut and return La. The change is at most
     * their total weight times max|L - La|, here 1 (background 1, La 0). */
    rt_scene *s;
    rt_material glass = rt_material_refractive((rt_real)1.5);
    rt_sphere sp;
    rt_render_options o;
    rt_ray r = rt_ray_make(rt_vec3_make(0, 0, 5), rt_vec3_make(0, 0, -1));
    rt_vec3 a, b;
    uint32_t id;
    rt_scene_create(&s, NULL);
    rt_scene_add_material(s, &glass, &id);
    sp.center = rt_vec3_splat(0);
    sp.radius = 1;
    sp.material = id;
    rt_scene_add_sphere(s, sp);
    rt_scene_set_background(s, rt_vec3_splat(1));
    rt_scene_commit(s);
    rt_render_options_default(&o);
    o.cutoff = 0;
    CHECK_STATUS(rt_trace(s, &o, r, 0, NULL, &a), RT_OK);
    o.cutoff = (rt_real)0.5;
    CHECK_STATUS(rt_trace(s, &o, r, 0, NULL, &b), RT_OK);
    CHECK(rt_real_fabs(a.x - b.x) <= (rt_real)(0.04 + 0.96 * 0.04) + 16 * RT_REAL_EPSILON);
    CHECK(a.x != b.x);
    /* the cut render: only the two refractions survive, (1 - F)^2 with F = 0.04 */
    CHECK_NEAR(b.x, (1 - 0.04) * (1 - 0.04), 64 * RT_REAL_EPSILON);
    rt_scene_destroy(s);
}

static void test_renders_are_deterministic_in_every_sampling_mode(void)
{
    rt_render_job seed;
    rt_scene *s = load_seed(&seed);
    rt_render_job job;
    rt_image a, b;
    int mode;
    if (!s)
        return;
    for (mode = 0; mode < 3; mode++) {
        job = seed_job(&seed, 48, 36);
        job.options.spp = mode == 1 ? 4 : 1;
        job.options.aa = mode == 2 ? RT_AA_ADAPTIVE : RT_AA_STRATIFIED;
        CHECK_STATUS(rt_render(s, &job, &a, NULL), RT_OK);
        CHECK_STATUS(rt_render(s, &job, &b, NULL), RT_OK);
        CHECK_IMAGE_SAME(&a, &b);
        rt_image_free(&a);
        rt_image_free(&b);
    }
    rt_scene_destroy(s);
}

static void test_the_sample_seed_changes_the_jitter_but_not_the_picture_much(void)
{
    rt_render_job seed;
    rt_scene *s = load_seed(&seed);
    rt_render_job job;
    rt_image a, b;
    rt_image_diff d;
    if (!s)
        return;
    job = seed_job(&seed, 48, 36);
    job.options.spp = 16;
    CHECK_STATUS(rt_render(s, &job, &a, NULL), RT_OK);
    job.options.seed = 7;
    CHECK_STATUS(rt_render(s, &job, &b, NULL), RT_OK);
    CHECK(!images_identical(&a, &b));
    CHECK_STATUS(rt_image_compare(&a, &b, RT_ENCODING_LINEAR, &d), RT_OK);
    CHECK(d.rmse < 0.05);
    rt_image_free(&a);
    rt_image_free(&b);
    rt_scene_destroy(s);
}

static void test_stratified_render_traces_spp_primary_rays_per_pixel(void)
{
    rt_render_job seed;
    rt_scene *s = load_seed(&seed);
    rt_render_job job;
    rt_image img;
    rt_render_stats st;
    int spp[3] = {1, 5, 16}, i;
    if (!s)
        return;
    for (i = 0; i < 3; i++) {
        job = seed_job(&seed, 20, 10);
        job.options.spp = spp[i];
        CHECK_STATUS(rt_render(s, &job, &img, &st), RT_OK);
        CHECK(st.primary_rays == (uint64_t)(20 * 10 * spp[i]));
        rt_image_free(&img);
    }
    rt_scene_destroy(s);
}

static void test_adaptive_pixel_without_subdivision_is_the_mean_of_its_corners(void)
{
    rt_render_job seed;
    rt_scene *s = load_seed(&seed);
    rt_render_job job;
    rt_image img;
    rt_render_stats st;
    int x = 13, y = 7, c;
    if (!s)
        return;
    job = seed_job(&seed, 32, 24);
    job.options.aa = RT_AA_ADAPTIVE;
    job.options.aa_threshold = (rt_real)1e30; /* no two corners differ by more */
    CHECK_STATUS(rt_render(s, &job, &img, &st), RT_OK);
    CHECK(st.primary_rays == 33 * 25); /* every corner once, shared */
    for (c = 0; c < 3; c++) {
        rt_vec3 sum = rt_vec3_splat(0);
        int k;
        for (k = 0; k < 4; k++) {
            rt_ray r = rt_camera_ray(&job.camera, (rt_real)(x + k % 2), (rt_real)(y + k / 2), 32, 24);
            rt_vec3 corner;
            CHECK_STATUS(rt_trace(s, &job.options, r, 0, NULL, &corner), RT_OK);
            sum = rt_vec3_add(sum, corner);
        }
        CHECK_REL(rt_image_at(&img, x, y)[c], (c == 0 ? sum.x : c == 1 ? sum.y : sum.z) / 4, 8 * FLT_EPSILON);
    }
    rt_image_free(&img);
    rt_scene_destroy(s);
}

static void test_adaptive_threshold_zero_subdivides_every_pixel_to_full_depth(void)
{
    rt_render_job seed;
    rt_scene *s = load_seed(&seed);
    rt_render_job job;
    rt_image img;
    rt_render_stats st;
    int depth;
    if (!s)
        return;
    for (depth = 1; depth <= 2; depth++) {
        uint64_t per_pixel = depth == 1 ? 5 : 5 + 4 * 5; /* new samples per square, summed over levels */
        job = seed_job(&seed, 16, 12);
        job.options.aa = RT_AA_ADAPTIVE;
        job.options.aa_threshold = 0;
        job.options.aa_depth = depth;
        CHECK_STATUS(rt_render(s, &job, &img, &st), RT_OK);
        /* a uniform-background pixel does not differ even at threshold 0 */
        CHECK(st.primary_rays <= 17 * 13 + 16 * 12 * per_pixel);
        CHECK(st.primary_rays > 17 * 13);
        rt_image_free(&img);
    }
    rt_scene_destroy(s);
}

static void test_adaptive_sampling_is_closer_to_the_reference_than_one_sample(void)
{
    rt_render_job seed;
    rt_scene *s = load_seed(&seed);
    rt_render_job job;
    rt_image ref, one, adaptive;
    rt_image_diff d1, da;
    if (!s)
        return;
    job = seed_job(&seed, 64, 48);
    job.options.spp = 64;
    CHECK_STATUS(rt_render(s, &job, &ref, NULL), RT_OK);
    job.options.spp = 1;
    CHECK_STATUS(rt_render(s, &job, &one, NULL), RT_OK);
    job.options.aa = RT_AA_ADAPTIVE;
    job.options.aa_threshold = (rt_real)0.05;
    job.options.aa_depth = 3;
    CHECK_STATUS(rt_render(s, &job, &adaptive, NULL), RT_OK);
    CHECK_STATUS(rt_image_compare(&ref, &one, RT_ENCODING_LINEAR, &d1), RT_OK);
    CHECK_STATUS(rt_image_compare(&ref, &adaptive, RT_ENCODING_LINEAR, &da), RT_OK);
    CHECK(da.rmse < d1.rmse);
    rt_image_free(&ref);
    rt_image_free(&one);
    rt_image_free(&adaptive);
    rt_scene_destroy(s);
}

static int cancel_after_three_rows(void *ud, int rows_done, int rows_total)
{
    (void)rows_total;
    *(int *)ud = rows_done;
    return rows_done >= 3;
}

static void test_a_progress_callback_can_cancel_and_no_image_is_returned(void)
{
    rt_render_job seed;
    rt_scene *s = load_seed(&seed);
    rt_render_job job;
    rt_image img;
    int rows = 0, mode;
    if (!s)
        return;
    for (mode = 0; mode < 2; mode++) {
        job = seed_job(&seed, 16, 12);
        job.options.aa = mode ? RT_AA_ADAPTIVE : RT_AA_STRATIFIED;
        job.options.progress = cancel_after_three_rows;
        job.options.progress_ud = &rows;
        CHECK_STATUS(rt_render(s, &job, &img, NULL), RT_ERR_CANCELLED);
        CHECK(img.pixels == NULL);
        CHECK(rows == 3);
    }
    rt_scene_destroy(s);
}

static void test_bvh_and_flat_loop_render_identical_seed_images(void)
{
    rt_render_job seed;
    rt_scene *s = load_seed(&seed);
    rt_render_job job;
    rt_image flat, bvh;
    if (!s)
        return;
    job = seed_job(&seed, 80, 60);
    rt_scene_set_accel(s, RT_ACCEL_FLAT);
    CHECK_STATUS(rt_scene_commit(s), RT_OK);
    CHECK_STATUS(rt_render(s, &job, &flat, NULL), RT_OK);
    rt_scene_set_accel(s, RT_ACCEL_BVH);
    CHECK_STATUS(rt_render(s, &job, &bvh, NULL), RT_ERR_NOT_COMMITTED);
    CHECK_STATUS(rt_scene_commit(s), RT_OK);
    CHECK_STATUS(rt_render(s, &job, &bvh, NULL), RT_OK);
    CHECK_IMAGE_SAME(&flat, &bvh);
    rt_image_free(&flat);
    rt_image_free(&bvh);
    rt_scene_destroy(s);
}

/* A rough floor under one light, counted for each way a shadow ray is spared. */
static rt_render_stats render_floor(rt_vec3 light_dir, rt_vec3 radiance, rt_vec3 kd, rt_vec3 ks)
{
    rt_scene *s;
    rt_material m = rt_material_rough(kd, ks, 10);
    rt_plane p;
    rt_render_job job;
    rt_render_stats st;
    rt_image img;
    uint32_t id;
    rt_scene_create(&s, NULL);
    rt_scene_add_material(s, &m, &id);
    p.point = rt_vec3_splat(0);
    p.normal = rt_vec3_make(0, 1, 0);
    p.material = id;
    rt_scene_add_plane(s, p);
    rt_scene_add_light(s, rt_light_directional(light_dir, radiance));
    rt_scene_commit(s);
    rt_render_job_default(&job);
    rt_camera_set(&job.camera, rt_vec3_make(0, 1, 3), rt_vec3_splat(0), rt_vec3_make(0, 1, 0), 40);
    job.options.width = 8;
    job.options.height = 8;
    memset(&st, 0, sizeof st);
    CHECK_STATUS(rt_render(s, &job, &img, &st), RT_OK);
    rt_image_free(&img);
    rt_scene_destroy(s);
    return st;
}

static void test_shadow_rays_that_cannot_matter_are_not_cast(void)
{
    rt_vec3 up = rt_vec3_make(0, 1, 0), down = rt_vec3_make(0, -1, 0), grey = rt_vec3_splat((rt_real)0.5);
    rt_vec3 zero = rt_vec3_splat(0);
    rt_render_stats lit = render_floor(up, grey, grey, grey);
    rt_render_stats behind = render_floor(down, grey, grey, grey);
    rt_render_stats dark = render_floor(up, zero, grey, grey);
    rt_render_stats black = render_floor(up, grey, zero, zero);
    uint64_t floor_hits = lit.hits[RT_SHAPE_PLANE];
    CHECK(floor_hits > 0);
    CHECK(lit.shadow_rays == floor_hits);
    CHECK(behind.shadow_rays == 0 && behind.shadow_skipped_facing == floor_hits);
    CHECK(dark.shadow_rays == 0 && dark.shadow_skipped_dark == floor_hits);
    CHECK(black.shadow_rays == 0 && black.shadow_skipped_material == floor_hits);
}

static void test_stats_of_two_renders_add_up(void)
{
    rt_render_job seed;
    rt_scene *s = load_seed(&seed);
    rt_render_job job;
    rt_image img;
    rt_render_stats a, b, sum;
    if (!s)
        return;
    job = seed_job(&seed, 16, 12);
    CHECK_STATUS(rt_render(s, &job, &img, &a), RT_OK);
    rt_image_free(&img);
    job.options.max_depth = 1;
    CHECK_STATUS(rt_render(s, &job, &img, &b), RT_OK);
    rt_image_free(&img);
    memset(&sum, 0, sizeof sum);
    rt_render_stats_add(&sum, &a);
    rt_render_stats_add(&sum, &b);
    CHECK(sum.primary_rays == 2 * 16 * 12);
    CHECK(sum.reflected_rays == a.reflected_rays + b.reflected_rays);
    CHECK(sum.tests[RT_SHAPE_SPHERE] == a.tests[RT_SHAPE_SPHERE] + b.tests[RT_SHAPE_SPHERE]);
    CHECK(sum.nodes_visited == a.nodes_visited + b.nodes_visited);
    CHECK(b.deepest == 1 && sum.deepest == a.deepest);
    rt_scene_destroy(s);
}

/* rt_render needs a job (there are no scene options to fall back on);
 * options that fail rt_render_options_check are refused before anything is
 * traced. Either way no image is made and the stats are reset. */
static void test_render_refuses_a_null_job_and_bad_options(void)
{
    rt_render_job seed;
    rt_scene *s = load_seed(&seed);
    rt_render_job job;
    rt_image img;
    rt_render_stats st;
    if (!s)
        return;
    memset(&st, 0xFF, sizeof st);
    img.pixels = (float *)&img;
    CHECK_STATUS(rt_render(s, NULL, &img, &st), RT_ERR_INVALID_ARGUMENT);
    CHECK(img.pixels == NULL && st.primary_rays == 0 && st.deepest == 0);
    job = seed_job(&seed, 24, 18);
    CHECK_STATUS(rt_render(NULL, &job, &img, NULL), RT_ERR_INVALID_ARGUMENT);
    CHECK(img.pixels == NULL);
    job.options.spp = 0;
    CHECK_STATUS(rt_render(s, &job, &img, &st), RT_ERR_INVALID_ARGUMENT);
    CHECK(img.pixels == NULL && st.primary_rays == 0);
    rt_scene_destroy(s);
}

/* The documented defaults: a camera at (0, 0, 1) looking at the origin with
 * up (0, 1, 0) and a 45 degree field of view, rt_render_options_default, and
 * sRGB. The camera is the one rt_camera_set makes of those, so it looks down
 * -z with +y up. */
static void test_default_job_looks_from_z_1_at_the_origin_with_the_default_options_in_srgb(void)
{
    rt_render_job job;
    rt_render_options d;
    const rt_camera *c = &job.camera;
    memset(&job, 0x5A, sizeof job);
    rt_render_job_default(&job);
    CHECK(c->eye.x == 0 && c->eye.y == 0 && c->eye.z == 1);
    CHECK(c->lookat.x == 0 && c->lookat.y == 0 && c->lookat.z == 0);
    CHECK(c->up.x == 0 && c->up.y == 1 && c->up.z == 0);
    CHECK(c->fov_deg == 45);
    CHECK_NEAR(c->w.z, 1, 2 * RT_REAL_EPSILON);
    CHECK_NEAR(c->v.y, 1, 2 * RT_REAL_EPSILON);
    CHECK_NEAR(c->u.x, 1, 2 * RT_REAL_EPSILON);
    CHECK_NEAR(c->tan_half, tan(3.14159265358979323846 / 8), 4 * RT_REAL_EPSILON);
    rt_render_options_default(&d);
    CHECK(job.options.width == d.width && job.options.height == d.height && job.options.spp == d.spp);
    CHECK(job.options.max_depth == d.max_depth && job.options.fresnel == d.fresnel && job.options.seed == d.seed);
    CHECK(job.options.cutoff == d.cutoff && job.options.aa == d.aa && job.options.aa_threshold == d.aa_threshold);
    CHECK(job.options.aa_depth == d.aa_depth);
    CHECK(job.options.progress == NULL && job.options.progress_ud == NULL);
    CHECK(job.options.cancel == NULL && job.options.cancel_ud == NULL);
    CHECK(job.encoding == RT_ENCODING_SRGB);
    CHECK_STATUS(rt_render_options_check(&job.options), RT_OK);
}

/* Two jobs with different cameras (and sampling, Fresnel model and depth),
 * taking turns on one committed scene, give byte for byte the image each
 * gives alone on a scene of its own: a render leaves nothing behind in the
 * scene that the next one sees. */
static void test_two_jobs_on_one_scene_give_the_images_each_gives_alone(void)
{
    rt_render_job seed, a, b;
    rt_scene *shared = load_seed(&seed), *only_a = load_seed(&seed), *only_b = load_seed(&seed);
    rt_image alone_a, alone_b, img[4];
    int k;
    if (!shared || !only_a || !only_b) {
        rt_scene_destroy(shared);
        rt_scene_destroy(only_a);
        rt_scene_destroy(only_b);
        return;
    }
    a = seed_job(&seed, 32, 24);
    b = seed_job(&seed, 32, 24);
    CHECK_STATUS(rt_camera_set(&b.camera, rt_vec3_make((rt_real)-2.5, (rt_real)1.5, (rt_real)1.0),
                               rt_vec3_make(0, (rt_real)-0.2, 0), rt_vec3_make(0, 1, 0), 60), RT_OK);
    b.options.spp = 4;
    b.options.fresnel = RT_FRESNEL_EXACT;
    b.options.max_depth = 3;
    CHECK_STATUS(rt_render(only_a, &a, &alone_a, NULL), RT_OK);
    CHECK_STATUS(rt_render(only_b, &b, &alone_b, NULL), RT_OK);
    for (k = 0; k < 4; k++)
        CHECK_STATUS(rt_render(shared, k % 2 ? &b : &a, &img[k], NULL), RT_OK);
    CHECK_IMAGE_SAME(&img[0], &alone_a);
    CHECK_IMAGE_SAME(&img[1], &alone_b);
    CHECK_IMAGE_SAME(&img[2], &alone_a);
    CHECK_IMAGE_SAME(&img[3], &alone_b);
    CHECK(alone_a.pixels && alone_b.pixels && !images_identical(&alone_a, &alone_b));
    for (k = 0; k < 4; k++)
        rt_image_free(&img[k]);
    rt_image_free(&alone_a);
    rt_image_free(&alone_b);
    rt_scene_destroy(shared);
    rt_scene_destroy(only_a);
    rt_scene_destroy(only_b);
}

/* The job's encoding is for the writers: rt_render does not read it. */
static void test_the_jobs_encoding_does_not_change_the_pixels(void)
{
    rt_render_job seed, job;
    rt_scene *s = load_seed(&seed);
    rt_image srgb, linear;
    if (!s)
        return;
    job = seed_job(&seed, 20, 15);
    job.encoding = RT_ENCODING_SRGB;
    CHECK_STATUS(rt_render(s, &job, &srgb, NULL), RT_OK);
    job.encoding = RT_ENCODING_LINEAR;
    CHECK_STATUS(rt_render(s, &job, &linear, NULL), RT_OK);
    CHECK_IMAGE_SAME(&srgb, &linear);
    rt_image_free(&srgb);
    rt_image_free(&linear);
    rt_scene_destroy(s);
}

/* ---- regions ---- */

/* The region x, y, w, h of job's image, rendered alone, has the same pixels
 * as that rectangle of the whole render, bit for bit, and says where it
 * lies. */
static bool region_matches(const rt_scene *s, rt_render_job job, const rt_image *whole, int x, int y, int w, int h)
{
    rt_image tile;
    bool same = true;
    int j;
    job.options.region.x = x, job.options.region.y = y;
    job.options.region.width = w, job.options.region.height = h;
    if (rt_render(s, &job, &tile, NULL) != RT_OK)
        return false;
    same = tile.width == w && tile.height == h && tile.place.x == x && tile.place.y == y &&
           tile.place.full_width == whole->width && tile.place.full_height == whole->height;
    for (j = 0; same && j < h; j++)
        same = memcmp(rt_image_at(&tile, 0, j), rt_image_at(whole, x, y + j), (size_t)w * 3 * sizeof(float)) == 0;
    rt_image_free(&tile);
    return same;
}

/* Columns at xs[0] = 0 < xs[1] < ... < xs[nx] = width, rows likewise. */
static int tiling_mismatches(const rt_scene *s, const rt_render_job *job, const rt_image *whole, const int *xs,
                             int nx, const int *ys, int ny)
{
    int i, j, bad = 0;
    for (j = 0; j < ny; j++)
        for (i = 0; i < nx; i++)
            bad += !region_matches(s, *job, whole, xs[i], ys[j], xs[i + 1] - xs[i], ys[j + 1] - ys[j]);
    return bad;
}

/* For the seed and a mesh scene (triangles, smooth normals, glass) at spp 1
 * and 4 and adaptive: 2 x 2, 3 x 1 and ragged tilings of a 37 x 23 image
 * (sizes that do not divide it) are the whole render's pixels. */
static void test_regions_of_any_tiling_are_the_whole_renders_pixels(void)
{
    static const char *const scenes[] = {"examples/scenes/seed.scene", "examples/scenes/mesh.scene"};
    static const int half_x[] = {0, 18, 37}, half_y[] = {0, 11, 23}, third_x[] = {0, 12, 25, 37}, all_y[] = {0, 23};
    static const int ragged_x[] = {0, 1, 20, 31, 37}, ragged_y[] = {0, 7, 8, 23};
    int k, mode;
    for (k = 0; k < 2; k++)
        for (mode = 0; mode < 3; mode++) {
            rt_scene *s = NULL;
            rt_render_job job;
            rt_error err;
            rt_image whole;
            if (rt_scene_load(scenes[k], &s, &job, &err) != RT_OK) {
                CHECK(false);
                continue;
            }
            job.options.width = 37, job.options.height = 23;
            job.options.spp = mode == 1 ? 4 : 1;
            job.options.aa = mode == 2 ? RT_AA_ADAPTIVE : RT_AA_STRATIFIED;
            job.options.aa_threshold = (rt_real)0.02; /* subdivide often */
            CHECK_STATUS(rt_render(s, &job, &whole, NULL), RT_OK);
            CHECK(whole.place.full_width == 0 && whole.place.full_height == 0);
            CHECK(tiling_mismatches(s, &job, &whole, half_x, 2, half_y, 2) == 0);
            CHECK(tiling_mismatches(s, &job, &whole, third_x, 3, all_y, 1) == 0);
            CHECK(tiling_mismatches(s, &job, &whole, ragged_x, 4, ragged_y, 3) == 0);
            /* the whole image as a region is a tile of itself */
            CHECK(region_matches(s, job, &whole, 0, 0, 37, 23));
            rt_image_free(&whole);
            rt_scene_destroy(s);
        }
}

/* A region must lie inside the image and hold a pixel; all zero is all. */
static void test_a_region_outside_the_image_or_empty_is_refused(void)
{
    static const int bad[][4] = {{-1, 0, 4, 4}, {0, -1, 4, 4}, {0, 0, 0, 4}, {0, 0, 4, 0}, {21, 0, 4, 4},
                                 {0, 15, 4, 4}, {24, 0, 1, 1}, {0, 0, 25, 1}, {1, 0, 0, 0}};
    rt_render_options o;
    size_t i;
    rt_render_options_default(&o);
    o.width = 24, o.height = 18;
    CHECK_STATUS(rt_render_options_check(&o), RT_OK);
    o.region.x = 20, o.region.y = 14, o.region.width = 4, o.region.height = 4;
    CHECK_STATUS(rt_render_options_check(&o), RT_OK);
    for (i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        o.region.x = bad[i][0], o.region.y = bad[i][1], o.region.width = bad[i][2], o.region.height = bad[i][3];
        CHECK_STATUS(rt_render_options_check(&o), RT_ERR_INVALID_ARGUMENT);
    }
}

int main(void)
{
    RUN(test_default_cutoff_keeps_the_seed_render_byte_identical);
    RUN(test_a_cut_branch_changes_radiance_by_at_most_its_weight_times_the_range);
    RUN(test_renders_are_deterministic_in_every_sampling_mode);
    RUN(test_the_sample_seed_changes_the_jitter_but_not_the_picture_much);
    RUN(test_stratified_render_traces_spp_primary_rays_per_pixel);
    RUN(test_adaptive_pixel_without_subdivision_is_the_mean_of_its_corners);
    RUN(test_adaptive_threshold_zero_subdivides_every_pixel_to_full_depth);
    RUN(test_adaptive_sampling_is_closer_to_the_reference_than_one_sample);
    RUN(test_a_progress_callback_can_cancel_and_no_image_is_returned);
    RUN(test_bvh_and_flat_loop_render_identical_seed_images);
    RUN(test_shadow_rays_that_cannot_matter_are_not_cast);
    RUN(test_stats_of_two_renders_add_up);
    RUN(test_render_refuses_a_null_job_and_bad_options);
    RUN(test_default_job_looks_from_z_1_at_the_origin_with_the_default_options_in_srgb);
    RUN(test_two_jobs_on_one_scene_give_the_images_each_gives_alone);
    RUN(test_the_jobs_encoding_does_not_change_the_pixels);
    RUN(test_regions_of_any_tiling_are_the_whole_renders_pixels);
    RUN(test_a_region_outside_the_image_or_empty_is_refused);
    return check_summary("test_render");
}
