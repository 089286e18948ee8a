/* Tests of the render options: their documented defaults, and that options
 * out of range are refused by rt_render_options_check and, with the same
 * status, by rt_render before it makes an image. */
#include <string.h>
#include "raytrace.h"
#include "check.h"
#include "shorthand.h"

static void test_default_options_are_the_documented_ones(void)
{
    rt_render_options o;
    memset(&o, 0x5A, sizeof o);
    rt_render_options_default(&o);
    CHECK(o.width == 640 && o.height == 480 && o.spp == 1 && o.max_depth == 5);
    CHECK(o.fresnel == RT_FRESNEL_SCHLICK && o.seed == 0 && o.cutoff == RT_DEFAULT_CUTOFF);
    CHECK(o.aa == RT_AA_STRATIFIED && o.aa_threshold == (rt_real)0.1 && o.aa_depth == 2);
    CHECK(o.progress == NULL && o.progress_ud == NULL && o.cancel == NULL && o.cancel_ud == NULL);
    CHECK_STATUS(rt_render_options_check(&o), RT_OK);
}

/* A unit sphere in front of the default camera, committed. */
static rt_scene *one_sphere(void)
{
    rt_scene *s = NULL;
    rt_material m = rt_material_rough(v3(0.5, 0.5, 0.5), v3(0, 0, 0), 1);
    uint32_t id = 0;
    CHECK_STATUS(rt_scene_create(&s, NULL), RT_OK);
    if (!s)
        return NULL;
    CHECK_STATUS(rt_scene_add_material(s, &m, &id), RT_OK);
    CHECK_STATUS(rt_scene_add_sphere(s, sphere(v3(0, 0, -3), 1, id)), RT_OK);
    CHECK_STATUS(rt_scene_commit(s), RT_OK);
    return s;
}

/* rt_render_options_check gives want for o, and rt_render of a job with o
 * gives it too, with no image and nothing counted. */
static void check_refused(const rt_scene *s, const rt_render_options *o, rt_status want)
{
    rt_render_job job;
    rt_image img;
    rt_render_stats st;
    CHECK_STATUS(rt_render_options_check(o), want);
    rt_render_job_default(&job);
    job.options = *o;
    st.primary_rays = 1;
    CHECK_STATUS(rt_render(s, &job, &img, &st), want);
    CHECK(img.pixels == NULL && st.primary_rays == 0);
}

static void test_invalid_options_are_refused_and_render_makes_no_image(void)
{
    rt_scene *s = one_sphere();
    rt_render_job job;
    rt_image img;
    if (!s)
        return;
    rt_render_job_default(&job);
    job.options.width = 0;
    check_refused(s, &job.options, RT_ERR_INVALID_ARGUMENT);
    rt_render_job_default(&job);
    job.options.max_depth = -1;
    check_refused(s, &job.options, RT_ERR_INVALID_ARGUMENT);
    rt_render_job_default(&job);
    job.options.spp = 0;
    check_refused(s, &job.options, RT_ERR_INVALID_ARGUMENT);
    rt_render_job_default(&job);
    job.options.width = RT_IMAGE_MAX_SIDE;
    job.options.height = RT_IMAGE_MAX_SIDE;
    check_refused(s, &job.options, RT_ERR_TOO_LARGE);
    /* options in range are taken as they are */
    rt_render_job_default(&job);
    job.options.width = 32;
    job.options.height = 2;
    job.options.max_depth = 2;
    CHECK_STATUS(rt_render_options_check(&job.options), RT_OK);
    CHECK_STATUS(rt_render(s, &job, &img, NULL), RT_OK);
    CHECK(img.pixels != NULL && img.width == 32 && img.height == 2);
    rt_image_free(&img);
    rt_scene_destroy(s);
}

int main(void)
{
    RUN(test_default_options_are_the_documented_ones);
    RUN(test_invalid_options_are_refused_and_render_makes_no_image);
    return check_summary("test_render_options");
}
