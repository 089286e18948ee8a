/* Adding up render counts. */
#include "raytrace/stats.h"

void rt_render_stats_add(rt_render_stats *sum, const rt_render_stats *add)
{
    int i;
    sum->primary_rays += add->primary_rays;
    sum->shadow_rays += add->shadow_rays;
    sum->reflected_rays += add->reflected_rays;
    sum->refracted_rays += add->refracted_rays;
    for (i = 0; i < RT_SHAPE_KIND_COUNT; i++) {
        sum->tests[i] += add->tests[i];
        sum->hits[i] += add->hits[i];
    }
    sum->nodes_visited += add->nodes_visited;
    sum->shadow_skipped_facing += add->shadow_skipped_facing;
    sum->shadow_skipped_dark += add->shadow_skipped_dark;
    sum->shadow_skipped_material += add->shadow_skipped_material;
    sum->cutoff_branches += add->cutoff_branches;
    if (add->deepest > sum->deepest)
        sum->deepest = add->deepest;
}
