/* The view the triangle benchmarks trace a mesh with, shared by
 * tools/bench.c (our kernel) and tools/embree_triangles.c (Embree 3), so
 * both fire the same rays at the same triangles: a pinhole camera in
 * front of the mesh's bounding box, looking at its centre, and a
 * directional light. Computed in double from the mesh as rt_mesh_load
 * reads it; each side rounds the rays to its own precision.
 *
 * Camera: the box's centre c and half-diagonal R; the eye at
 * c + R (0.6, 0.5, 1.6), looking at c with up +y, a vertical field of view
 * of 40 degrees over width x height pixels; the ray through the centre of
 * pixel (px, py). Light: towards unit (0.4, 1, 0.6). A shadow ray starts at
 * the hit moved 1e-4 R along the unit geometric normal turned towards the
 * ray's origin. */
#ifndef MESH_VIEW_H
#define MESH_VIEW_H

#include <math.h>
#include <stddef.h>
#include "raytrace/mesh.h"

typedef struct mesh_view {
    double eye[3], w[3], u[3], v[3]; /* forward, right, up (unit) */
    double tan_half, aspect, offset, light[3];
    int width, height;
} mesh_view;

static void mesh_view_unit(double a[3])
{
    double l = sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    a[0] /= l, a[1] /= l, a[2] /= l;
}

static void mesh_view_cross(const double a[3], const double b[3], double out[3])
{
    out[0] = a[1] * b[2] - a[2] * b[1];
    out[1] = a[2] * b[0] - a[0] * b[2];
    out[2] = a[0] * b[1] - a[1] * b[0];
}

/* The view of the box lo .. hi. */
static void mesh_view_init(mesh_view *m, const double lo[3], const double hi[3], int width, int height)
{
    static const double place[3] = {0.6, 0.5, 1.6}, up[3] = {0, 1, 0};
    double c[3], r = 0;
    int k;
    for (k = 0; k < 3; k++) {
        c[k] = 0.5 * (lo[k] + hi[k]);
        r += 0.25 * (hi[k] - lo[k]) * (hi[k] - lo[k]);
    }
    r = sqrt(r);
    for (k = 0; k < 3; k++) {
        m->eye[k] = c[k] + r * place[k];
        m->w[k] = c[k] - m->eye[k];
    }
    mesh_view_unit(m->w);
    mesh_view_cross(m->w, up, m->u);
    mesh_view_unit(m->u);
    mesh_view_cross(m->u, m->w, m->v);
    m->tan_half = tan(20.0 * 3.14159265358979323846 / 180.0);
    m->aspect = (double)width / (double)height;
    m->offset = 1e-4 * r;
    m->light[0] = 0.4, m->light[1] = 1, m->light[2] = 0.6;
    mesh_view_unit(m->light);
    m->width = width;
    m->height = height;
}

/* The view of the box around the mesh's vertices. */
static void mesh_view_of(mesh_view *v, const rt_mesh *m, int width, int height)
{
    double lo[3], hi[3];
    size_t i;
    int k;
    for (k = 0; k < 3; k++)
        lo[k] = INFINITY, hi[k] = -INFINITY;
    for (i = 0; i < m->n_vertices; i++)
        for (k = 0; k < 3; k++) {
            double c = k == 0 ? m->vertices[i].x : k == 1 ? m->vertices[i].y : m->vertices[i].z;
            lo[k] = c < lo[k] ? c : lo[k];
            hi[k] = c > hi[k] ? c : hi[k];
        }
    mesh_view_init(v, lo, hi, width, height);
}

/* The unit direction of the ray through pixel (px, py); it starts at eye. */
static void mesh_view_ray(const mesh_view *m, int px, int py, double d[3])
{
    double sx = ((px + 0.5) * (2.0 / m->width) - 1) * m->tan_half * m->aspect;
    double sy = (1 - (py + 0.5) * (2.0 / m->height)) * m->tan_half;
    int k;
    for (k = 0; k < 3; k++)
        d[k] = m->w[k] + sx * m->u[k] + sy * m->v[k];
    mesh_view_unit(d);
}

#endif
