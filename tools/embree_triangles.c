/* Embree 3's single-ray kernel on a triangle mesh, the peer of
 * tools/bench.c's triangle section: the same model file (read with
 * rt_mesh_load, so both sides have the same triangles, Embree's rounded to
 * float), the same view and light (mesh_view.h), one thread.
 *
 *   embree_triangles MESH [-r PASSES] [-b BUILDS] [-W WIDTH] [-H HEIGHT]
 *
 * A pass traces the ray of every pixel with rtcIntersect1, then one shadow
 * ray per hit with rtcOccluded1 (from the hit moved along its normal, as
 * mesh_view.h says). Prints one line of key=value: the median of the
 * passes' times (wall and CPU), as Mrays/s, the hits and occluded rays, the
 * median rtcCommitScene time over BUILDS fresh scenes, and the bytes Embree
 * allocated for the scene (its memory monitor: buffers and hierarchy).
 * Built by tools/bench.sh when libembree-dev is installed; the project
 * itself never links Embree. */
#define _POSIX_C_SOURCE 199309L
#include <embree3/rtcore.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#if defined(__SSE__) || defined(__x86_64__)
#include <pmmintrin.h>
#include <xmmintrin.h>
#endif
#include "raytrace.h"
#include "mesh_view.h"

#define MAX_PASSES 64

static double now(clockid_t id)
{
    struct timespec ts;
    clock_gettime(id, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

static double median(double *v, int n)
{
    qsort(v, (size_t)n, sizeof *v, cmp_double);
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

static void on_error(void *ud, enum RTCError code, const char *what)
{
    (void)ud;
    fprintf(stderr, "embree_triangles: Embree error %d: %s\n", (int)code, what);
    exit(1);
}

/* Bytes Embree holds: its memory monitor's running sum. */
static long long embree_bytes;

static bool on_memory(void *ud, ssize_t bytes, bool post)
{
    (void)ud;
    (void)post;
    embree_bytes += bytes;
    return true;
}

/* A committed scene of the mesh's faces; *commit_s the commit's time. */
static RTCScene scene_build(RTCDevice dev, const rt_mesh *m, double *commit_s)
{
    RTCScene scene = rtcNewScene(dev);
    RTCGeometry g = rtcNewGeometry(dev, RTC_GEOMETRY_TYPE_TRIANGLE);
    float *vb = rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float),
                                        m->n_vertices);
    unsigned *ib = rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned),
                                           m->n_faces);
    size_t i;
    double t0;
    for (i = 0; i < m->n_vertices; i++) {
        vb[3 * i] = (float)m->vertices[i].x;
        vb[3 * i + 1] = (float)m->vertices[i].y;
        vb[3 * i + 2] = (float)m->vertices[i].z;
    }
    for (i = 0; i < 3 * m->n_faces; i++)
        ib[i] = m->faces[i];
    rtcCommitGeometry(g);
    rtcAttachGeometry(scene, g);
    rtcReleaseGeometry(g);
    t0 = now(CLOCK_MONOTONIC);
    rtcCommitScene(scene);
    *commit_s = now(CLOCK_MONOTONIC) - t0;
    return scene;
}

typedef struct hit {
    float org[3];
} hit;

/* Every pixel's ray; the hits' shadow-ray origins into hits. */
static long trace_primary(RTCScene scene, const mesh_view *v, hit *hits)
{
    struct RTCIntersectContext ctx;
    long nh = 0;
    int x, y, k;
    rtcInitIntersectContext(&ctx);
    for (y = 0; y < v->height; y++)
        for (x = 0; x < v->width; x++) {
            struct RTCRayHit rh;
            double d[3], ng[3], t, l, facing;
            mesh_view_ray(v, x, y, d);
            memset(&rh, 0, sizeof rh);
            rh.ray.org_x = (float)v->eye[0], rh.ray.org_y = (float)v->eye[1], rh.ray.org_z = (float)v->eye[2];
            rh.ray.dir_x = (float)d[0], rh.ray.dir_y = (float)d[1], rh.ray.dir_z = (float)d[2];
            rh.ray.tnear = 0;
            rh.ray.tfar = INFINITY;
            rh.ray.mask = (unsigned)-1;
            rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
            rtcIntersect1(scene, &ctx, &rh);
            if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID)
                continue;
            ng[0] = rh.hit.Ng_x, ng[1] = rh.hit.Ng_y, ng[2] = rh.hit.Ng_z;
            l = sqrt(ng[0] * ng[0] + ng[1] * ng[1] + ng[2] * ng[2]);
            facing = ng[0] * d[0] + ng[1] * d[1] + ng[2] * d[2] > 0 ? -1 : 1;
            t = rh.ray.tfar;
            for (k = 0; k < 3; k++)
                hits[nh].org[k] = (float)((double)(k == 0 ? rh.ray.org_x : k == 1 ? rh.ray.org_y : rh.ray.org_z) +
                                          t * (k == 0 ? rh.ray.dir_x : k == 1 ? rh.ray.dir_y : rh.ray.dir_z) +
                                          v->offset * facing * ng[k] / l);
            nh++;
        }
    return nh;
}

static long trace_shadow(RTCScene scene, const mesh_view *v, const hit *hits, long nh)
{
    struct RTCIntersectContext ctx;
    long i, occ = 0;
    rtcInitIntersectContext(&ctx);
    for (i = 0; i < nh; i++) {
        struct RTCRay r;
        memset(&r, 0, sizeof r);
        r.org_x = hits[i].org[0], r.org_y = hits[i].org[1], r.org_z = hits[i].org[2];
        r.dir_x = (float)v->light[0], r.dir_y = (float)v->light[1], r.dir_z = (float)v->light[2];
        r.tnear = 0;
        r.tfar = INFINITY;
        r.mask = (unsigned)-1;
        rtcOccluded1(scene, &ctx, &r);
        occ += r.tfar < 0; /* -inf where occluded */
    }
    return occ;
}

int main(int argc, char **argv)
{
    const char *path = NULL;
    int passes = 5, builds = 3, width = 640, height = 480, i;
    double pw[MAX_PASSES], pc[MAX_PASSES], sw[MAX_PASSES], sc[MAX_PASSES], bt[MAX_PASSES], w0, c0;
    long long bytes = 0;
    long nh = 0, occ = 0;
    rt_mesh m;
    rt_error e;
    mesh_view v;
    RTCDevice dev;
    RTCScene scene = NULL;
    hit *hits;
    for (i = 1; i < argc; i++) {
        if (i + 1 < argc && !strcmp(argv[i], "-r"))
            passes = atoi(argv[++i]);
        else if (i + 1 < argc && !strcmp(argv[i], "-b"))
            builds = atoi(argv[++i]);
        else if (i + 1 < argc && !strcmp(argv[i], "-W"))
            width = atoi(argv[++i]);
        else if (i + 1 < argc && !strcmp(argv[i], "-H"))
            height = atoi(argv[++i]);
        else if (!path && argv[i][0] != '-')
            path = argv[i];
        else
            path = NULL, i = argc;
    }
    if (!path || passes < 1 || passes > MAX_PASSES || builds < 1 || builds > MAX_PASSES || width < 1 || height < 1) {
        fprintf(stderr, "usage: embree_triangles MESH [-r PASSES] [-b BUILDS] [-W WIDTH] [-H HEIGHT]\n");
        return 2;
    }
#if defined(__SSE__) || defined(__x86_64__)
    _MM_SET_FLUSH_ZERO_MODE(_MM_FLUSH_ZERO_ON);
    _MM_SET_DENORMALS_ZERO_MODE(_MM_DENORMALS_ZERO_ON);
#endif
    if (rt_mesh_load(path, NULL, &m, &e) != RT_OK) {
        fprintf(stderr, "embree_triangles: %s:%d:%d: %s\n", e.file, e.line, e.column, e.message);
        return 1;
    }
    mesh_view_of(&v, &m, width, height);
    dev = rtcNewDevice("threads=1");
    if (!dev) {
        fprintf(stderr, "embree_triangles: rtcNewDevice failed\n");
        return 1;
    }
    rtcSetDeviceErrorFunction(dev, on_error, NULL);
    rtcSetDeviceMemoryMonitorFunction(dev, on_memory, NULL);
    for (i = 0; i < builds; i++) {
        long long before;
        if (scene)
            rtcReleaseScene(scene);
        before = embree_bytes;
        scene = scene_build(dev, &m, &bt[i]);
        bytes = embree_bytes - before;
    }
    hits = malloc((size_t)width * (size_t)height * sizeof *hits);
    if (!hits) {
        fprintf(stderr, "embree_triangles: out of memory\n");
        return 1;
    }
    trace_primary(scene, &v, hits); /* warm */
    for (i = 0; i < passes; i++) {
        w0 = now(CLOCK_MONOTONIC), c0 = now(CLOCK_PROCESS_CPUTIME_ID);
        nh = trace_primary(scene, &v, hits);
        pw[i] = now(CLOCK_MONOTONIC) - w0, pc[i] = now(CLOCK_PROCESS_CPUTIME_ID) - c0;
        w0 = now(CLOCK_MONOTONIC), c0 = now(CLOCK_PROCESS_CPUTIME_ID);
        occ = trace_shadow(scene, &v, hits, nh);
        sw[i] = now(CLOCK_MONOTONIC) - w0, sc[i] = now(CLOCK_PROCESS_CPUTIME_ID) - c0;
    }
    printf("embree_triangles faces=%lu rays=%ld hits=%ld occluded=%ld build_ms=%.3f bytes=%lld "
           "prim_Mrays=%.4f shadow_Mrays=%.4f prim_Mrays_cpu=%.4f shadow_Mrays_cpu=%.4f passes=%d\n",
           (unsigned long)m.n_faces, (long)width * height, nh, occ, 1e3 * median(bt, builds), bytes,
           (double)width * height / median(pw, passes) * 1e-6, (double)nh / median(sw, passes) * 1e-6,
           (double)width * height / median(pc, passes) * 1e-6, (double)nh / median(sc, passes) * 1e-6, passes);
    free(hits);
    rtcReleaseScene(scene);
    rtcReleaseDevice(dev);
    rt_mesh_free(&m);
    return 0;
}
