/* rt_render_stats: what a render or a query did, counted.
 *
 * Renders, traces and scene queries add to one when given one; the per-kind
 * arrays are indexed by rt_shape_kind (see rt_shape_kind_name). */
#ifndef RAYTRACE_STATS_H
#define RAYTRACE_STATS_H

#include <stdint.h>
#include "api.h"
#include "shape_kinds.h"

#ifdef __cplusplus
extern "C" {
#endif

/* What a render did; every field counts for one rt_render call. */
typedef struct rt_render_stats {
    uint64_t primary_rays, shadow_rays, reflected_rays, refracted_rays;
    uint64_t tests[RT_SHAPE_KIND_COUNT]; /* ray-shape tests, per kind */
    uint64_t hits[RT_SHAPE_KIND_COUNT];  /* tests that found a hit in range */
    uint64_t nodes_visited;              /* bounding boxes tested */
    uint64_t shadow_skipped_facing;      /* not cast: light behind the surface (n.l <= 0) */
    uint64_t shadow_skipped_dark;        /* not cast: the light delivers no radiance */
    uint64_t shadow_skipped_material;    /* not cast: the material has kd = ks = 0 */
    uint64_t cutoff_branches;            /* secondary rays not traced: weight < cutoff */
    int deepest;                         /* deepest recursion level traced */
} rt_render_stats;

/* Adds the counts of *add to *sum (deepest: the larger). */
RT_API void rt_render_stats_add(rt_render_stats *sum, const rt_render_stats *add);

#ifdef __cplusplus
}
#endif

#endif
