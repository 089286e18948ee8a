/* The render options' defaults and their check. */
#include <string.h>
#include "raytrace/image.h"
#include "raytrace/render_options.h"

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

rt_status rt_render_options_check(const rt_render_options *o)
{
    if (o->width < 1 || o->height < 1 || o->spp < 1 || o->spp > RT_MAX_SPP || o->max_depth < 0 ||
        o->max_depth > RT_MAX_DEPTH_LIMIT ||
        (o->fresnel != RT_FRESNEL_SCHLICK && o->fresnel != RT_FRESNEL_EXACT) ||
        !rt_real_is_finite(o->cutoff) || o->cutoff < 0 || o->cutoff > 1 ||
        (o->aa != RT_AA_STRATIFIED && o->aa != RT_AA_ADAPTIVE) || !rt_real_is_finite(o->aa_threshold) ||
        o->aa_threshold < 0 || o->aa_depth < 0 || o->aa_depth > RT_MAX_AA_DEPTH)
        return RT_ERR_INVALID_ARGUMENT;
    if (o->width > RT_IMAGE_MAX_SIDE || o->height > RT_IMAGE_MAX_SIDE ||
        o->width > RT_IMAGE_MAX_PIXELS / o->height)
        return RT_ERR_TOO_LARGE;
    return RT_OK;
}
