/* The shape kinds: the one list every part of the library that handles
 * "each kind" is generated from.
 *
 * X(KIND, name): RT_SHAPE_<KIND> is the kind's value (and its index into
 * rt_render_stats' per-kind counts); name is its scene-file keyword and the
 * name rt_shape_kind_name gives. A kind's code is one file,
 * src/shape_<name>.c; its public struct and calls are declared in shape.h.
 * Queries search the bounded kinds in this order, then the unbounded ones;
 * of two hits at the same distance the one found first is kept. */
#ifndef RAYTRACE_SHAPE_KINDS_H
#define RAYTRACE_SHAPE_KINDS_H

#include "api.h"

#ifdef __cplusplus
extern "C" {
#endif

#define RT_SHAPE_KINDS(X) X(SPHERE, sphere) X(PLANE, plane) X(CYLINDER, cylinder) X(TRIANGLE, triangle)

typedef enum rt_shape_kind {
#define RT_SHAPE_KIND_ENUM_(KIND, name) RT_SHAPE_##KIND,
    RT_SHAPE_KINDS(RT_SHAPE_KIND_ENUM_)
#undef RT_SHAPE_KIND_ENUM_
    RT_SHAPE_KIND_COUNT
} rt_shape_kind;

/* The kind's name ("sphere"), or "unknown" for a value outside the list. */
RT_API const char *rt_shape_kind_name(rt_shape_kind kind);

#ifdef __cplusplus
}
#endif

#endif
