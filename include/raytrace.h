/* raytrace: a portable, single-threaded Whitted-style CPU ray tracer in C99.
 *
 * One header per concept under raytrace/; this one includes them all. See
 * README.md for a tour of the API and the exact shading model. */
#ifndef RAYTRACE_H
#define RAYTRACE_H

#include "raytrace/version.h"
#include "raytrace/real.h"
#include "raytrace/vec3.h"
#include "raytrace/status.h"
#include "raytrace/alloc.h"
#include "raytrace/shape_kinds.h"
#include "raytrace/ray.h"
#include "raytrace/material.h"
#include "raytrace/shape.h"
#include "raytrace/light.h"
#include "raytrace/camera.h"
#include "raytrace/scene.h"
#include "raytrace/image.h"
#include "raytrace/png.h"
#include "raytrace/file.h"
#include "raytrace/output.h"
#include "raytrace/stats.h"
#include "raytrace/render_options.h"
#include "raytrace/trace.h"
#include "raytrace/render.h"
#include "raytrace/load_options.h"
#include "raytrace/scene_file.h"
#include "raytrace/mesh.h"

#endif
