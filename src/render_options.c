/* The render options' defaults and their check. */
#include <string.h>
#include "raytrace/image.h"
#include "render_options_internal.h"

void rt_render_options_default(rt_render_options *o)
{
    memset(o, 0, sizeof *o);
    o->width = 640;
    o->height = 480;
    o->spp = 1;
    o->max_depth = 5;
    o->fresnel = RT_FRESNEL_SCHLICK;
    o->seed = 0;
    o->cutoff = RT_DEFAULT_CUTOFF;
    o->aa = RT_AA_STRATIFIED;
    o->aa_threshold = (rt_real)0.1;
    o->aa_depth = 2;
    o->progress = NULL;
    o->progress_ud = NULL;
    o->cancel = NULL;
    o->cancel_ud = NULL;
}

/* The integer field in lo..hi. */
static bool int_in(int x, int lo, int hi, const char *field, rti_refusal *why)
{
    return (x >= lo && x <= hi) || rti_refuse(why, field, 0, false, RTI_RULE_INT_RANGE, lo, hi, "");
}

/* All zero, or a rectangle of at least one pixel inside the image. */
static bool region_valid(const rt_render_options *o, rti_refusal *why)
{
    const rt_region *r = &o->region;
    if (r->x == 0 && r->y == 0 && r->width == 0 && r->height == 0)
        return true;
    return int_in(r->x, 0, o->width - 1, "region.x", why) && int_in(r->y, 0, o->height - 1, "region.y", why) &&
           int_in(r->width, 1, o->width - r->x, "region.width", why) &&
           int_in(r->height, 1, o->height - r->y, "region.height", why);
}

/* The size first (the scene file's image statement), then the rest. */
rt_status rti_render_options_valid(const rt_render_options *o, rti_refusal *why)
{
    if (o->width < 1 || o->height < 1) {
        rti_refuse(why, o->width < 1 ? "width" : "height", 0, false, RTI_RULE_AT_LEAST, 1, 0, "");
        if (why)
            why->label = o->width < 1 ? "image width" : "image height";
        return RT_ERR_INVALID_ARGUMENT;
    }
    if (o->width > RT_IMAGE_MAX_SIDE || o->height > RT_IMAGE_MAX_SIDE || o->width > RT_IMAGE_MAX_PIXELS / o->height) {
        rti_refuse(why, o->width > RT_IMAGE_MAX_SIDE ? "width" : o->height > RT_IMAGE_MAX_SIDE ? "height" : "image", 0,
                   false, RTI_RULE_IMAGE_SIZE, RT_IMAGE_MAX_SIDE, (rt_real)RT_IMAGE_MAX_PIXELS, "");
        return RT_ERR_TOO_LARGE;
    }
    if (!region_valid(o, why) || !int_in(o->max_depth, 0, RT_MAX_DEPTH_LIMIT, "depth", why) ||
        !int_in(o->spp, 1, RT_MAX_SPP, "spp", why) ||
        !int_in((int)o->fresnel, RT_FRESNEL_SCHLICK, RT_FRESNEL_EXACT, "fresnel", why) ||
        !int_in((int)o->aa, RT_AA_STRATIFIED, RT_AA_ADAPTIVE, "aa", why) ||
        !int_in(o->aa_depth, 0, RT_MAX_AA_DEPTH, "aa_depth", why) ||
        !rti_check_range(o->cutoff, 0, 1, "cutoff", why) ||
        !rti_check_nonnegative(o->aa_threshold, "aa_threshold", why))
        return RT_ERR_INVALID_ARGUMENT;
    return RT_OK;
}

rt_status rt_render_options_check(const rt_render_options *o)
{
    return rti_render_options_valid(o, NULL);
}
