/* Out of memory: every allocation goes through the caller's allocator, and
 * failing any one of them returns RT_ERR_NO_MEMORY, leaks nothing and leaves
 * the caller's objects usable (the SQLite way: fail the k-th allocation for
 * every k until the whole job succeeds). */
#include <stdlib.h>
#include <string.h>
#include "check.h"
#include "raytrace.h"

typedef struct counting {
    long calls;        /* allocations (new_size > 0) so far */
    long fail_at;      /* the call that fails; 0: none */
    long live;         /* blocks not freed */
    long long bytes;   /* bytes not freed, by the sizes the library reports */
    int bad_size;      /* a free or resize claimed a wrong old size */
} counting;

/* Each block is preceded by its size, so the sizes the library passes back
 * can be checked. */
static void *counting_alloc(void *ud, void *ptr, size_t old_size, size_t new_size)
{
    counting *c = ud;
    size_t *h = ptr ? (size_t *)ptr - 2 : NULL;
    if (h && h[0] != old_size)
        c->bad_size = 1;
    if (new_size == 0) {
        if (h) {
            c->live--;
            c->bytes -= (long long)h[0];
            free(h);
        }
        return NULL;
    }
    if (++c->calls == c->fail_at)
        return NULL;
    {
        size_t *n = realloc(h, new_size + 2 * sizeof(size_t));
        if (!n)
            return NULL;
        if (!h)
            c->live++;
        c->bytes += (long long)new_size - (long long)(h ? old_size : 0);
        n[0] = new_size;
        return n + 2;
    }
}

/* Load, commit (by the loader), render (with the given sampling: the
 * stratified renderer's stream and the adaptive one allocate differently)
 * and write the seed scene, with the fail_at-th allocation failing.
 * Returns the first status that is not RT_OK. */
static rt_status seed_job(counting *c, const char *out_path, rt_aa_mode aa)
{
    rt_allocator a;
    rt_load_options lo;
    rt_scene *s = NULL;
    rt_error err;
    rt_render_job job;
    rt_image img;
    rt_status st;
    a.fn = counting_alloc;
    a.ud = c;
    memset(&lo, 0, sizeof lo);
    lo.alloc = &a;
    st = rt_scene_load_with("examples/scenes/seed.scene", &lo, &s, &job, &err);
    if (st != RT_OK) {
        CHECK(s == NULL);
        return st;
    }
    job.options.width = 8;
    job.options.height = 6;
    job.options.aa = aa;
    st = rt_render(s, &job, &img, NULL);
    if (st == RT_OK) {
        st = rt_image_write_ppm(&img, out_path, RT_ENCODING_LINEAR);
        rt_image_free(&img);
    } else {
        CHECK(img.pixels == NULL);
    }
    rt_scene_destroy(s);
    return st;
}

static void every_failed_allocation(rt_aa_mode aa)
{
    char path[512];
    long k, wrong_status = 0, leaks = 0;
    const char *dir = getenv("BUILD");
    snprintf(path, sizeof path, "%s/alloc-test.ppm", dir && *dir ? dir : ".");
    for (k = 1; k < 100000; k++) {
        counting c;
        rt_status st;
        memset(&c, 0, sizeof c);
        c.fail_at = k;
        st = seed_job(&c, path, aa);
        if (c.live != 0 || c.bytes != 0 || c.bad_size) {
            printf("  allocation %ld failed: %ld blocks, %lld bytes left%s\n", k, c.live, c.bytes,
                   c.bad_size ? ", a wrong size was passed back" : "");
            leaks++;
        }
        if (c.calls < k) { /* no allocation failed: the job is done */
            CHECK_STATUS(st, RT_OK);
            break;
        }
        if (st != RT_ERR_NO_MEMORY) {
            printf("  allocation %ld failed, status %s\n", k, rt_status_string(st));
            wrong_status++;
        }
    }
    CHECK(k > 10); /* the job does allocate */
    CHECK(wrong_status == 0);
    CHECK(leaks == 0);
    remove(path);
}

static void test_every_failed_allocation_of_a_whole_job_is_reported_and_leaks_nothing(void)
{
    every_failed_allocation(RT_AA_ADAPTIVE);
}

static void test_every_failed_allocation_of_a_stratified_job_and_its_stream_is_reported_and_leaks_nothing(void)
{
    every_failed_allocation(RT_AA_STRATIFIED);
}

static void test_a_failed_commit_leaves_the_scene_intact_and_committable(void)
{
    counting c;
    rt_allocator a;
    rt_scene *s;
    rt_material m = rt_material_rough(rt_vec3_splat((rt_real)0.5), rt_vec3_splat(0), 1);
    uint32_t id;
    int i, failures = 0;
    long k;
    memset(&c, 0, sizeof c);
    a.fn = counting_alloc;
    a.ud = &c;
    CHECK_STATUS(rt_scene_create(&s, &a), RT_OK);
    CHECK_STATUS(rt_scene_add_material(s, &m, &id), RT_OK);
    for (i = 0; i < 100; i++) {
        rt_sphere sp;
        sp.center = rt_vec3_make((rt_real)i, 0, 0);
        sp.radius = (rt_real)0.4;
        sp.material = id;
        CHECK_STATUS(rt_scene_add_sphere(s, sp), RT_OK);
    }
    for (k = 1;; k++) { /* fail the k-th allocation of the commit */
        rt_hit h;
        c.fail_at = c.calls + k;
        if (rt_scene_commit(s) == RT_OK)
            break;
        failures++;
        CHECK(!rt_scene_is_committed(s));
        CHECK(!rt_scene_intersect(s, rt_ray_make(rt_vec3_make(0, 0, 5), rt_vec3_make(0, 0, -1)), 0,
                                  RT_INFINITY, &h));
    }
    CHECK(failures > 0);
    {
        size_t n;
        rt_hit h;
        rt_scene_spheres(s, &n);
        CHECK(n == 100);
        CHECK(rt_scene_intersect(s, rt_ray_make(rt_vec3_make(0, 0, 5), rt_vec3_make(0, 0, -1)), 0,
                                 RT_INFINITY, &h));
        CHECK_NEAR(h.t, 4.6, 64 * RT_REAL_EPSILON);
    }
    rt_scene_destroy(s);
    CHECK(c.live == 0 && c.bytes == 0 && !c.bad_size);
}

static void test_a_failed_add_leaves_the_scene_unchanged(void)
{
    counting c;
    rt_allocator a;
    rt_scene *s;
    rt_material m = rt_material_rough(rt_vec3_splat((rt_real)0.5), rt_vec3_splat(0), 1);
    uint32_t id;
    size_t n = 0, before;
    int i;
    memset(&c, 0, sizeof c);
    a.fn = counting_alloc;
    a.ud = &c;
    CHECK_STATUS(rt_scene_create(&s, &a), RT_OK);
    CHECK_STATUS(rt_scene_add_material(s, &m, &id), RT_OK);
    for (i = 0; i < 40; i++) {
        rt_sphere sp;
        rt_status st;
        sp.center = rt_vec3_make((rt_real)i, 0, 0);
        sp.radius = 1;
        sp.material = id;
        rt_scene_spheres(s, &before);
        c.fail_at = c.calls + 1; /* the next allocation, if any, fails */
        st = rt_scene_add_sphere(s, sp);
        rt_scene_spheres(s, &n);
        CHECK(st == RT_OK ? n == before + 1 : (st == RT_ERR_NO_MEMORY && n == before));
    }
    rt_scene_destroy(s);
    CHECK(c.live == 0 && c.bytes == 0 && !c.bad_size);
}

int main(void)
{
    RUN(test_every_failed_allocation_of_a_whole_job_is_reported_and_leaks_nothing);
    RUN(test_every_failed_allocation_of_a_stratified_job_and_its_stream_is_reported_and_leaks_nothing);
    RUN(test_a_failed_commit_leaves_the_scene_intact_and_committable);
    RUN(test_a_failed_add_leaves_the_scene_unchanged);
    return check_summary("test_alloc");
}
