/* rt_sample_offset: where stratified sampling puts the samples of a pixel,
 * and what that does to the error at an edge. */
#include <stdlib.h>
#include "check.h"
#include "shorthand.h"

#define MAX_SPP_CHECKED 256

/* The box [x0, x1] x [y0, y1] that the offsets of one sample index fill. */
typedef struct box {
    double x0, x1, y0, y1;
} box;

/* Pixels whose offsets sample the strata of spp: enough that each box's
 * centre is known to about 1e-5 px, at least 1024. */
static long pixels_for(int spp)
{
    long p = 131072 / spp;
    return p > 1024 ? p : 1024;
}

/* The boxes of samples 0 .. spp - 1 over the given number of pixels. */
static void sample_boxes(int spp, long pixels, box *b)
{
    long p;
    int k;
    for (k = 0; k < spp; k++)
        b[k].x0 = b[k].y0 = 2, b[k].x1 = b[k].y1 = -1;
    for (p = 0; p < pixels; p++) {
        for (k = 0; k < spp; k++) {
            rt_real ox, oy;
            rt_sample_offset(k, spp, (uint32_t)p * 2654435761U, 0, &ox, &oy);
            if (ox < b[k].x0)
                b[k].x0 = ox;
            if (ox > b[k].x1)
                b[k].x1 = ox;
            if (oy < b[k].y0)
                b[k].y0 = oy;
            if (oy > b[k].y1)
                b[k].y1 = oy;
        }
    }
}

static bool boxes_overlap(const box *a, const box *b)
{
    return a->x0 < b->x1 && b->x0 < a->x1 && a->y0 < b->y1 && b->y0 < a->y1;
}

/* A jitter fills its stratum, so over P pixels the box of each sample index
 * is its stratum less a sliver at each side (the range of P uniform numbers
 * falls short of the whole by more than 32/P with probability below 1e-11).
 * So: every box lies in the pixel, no two overlap (one sample per stratum),
 * each is at least (1 - 32/P)^2 / spp in area (every stratum is 1/spp: all
 * together tile the pixel), and the mean of their centres, which is the
 * expected mean offset, is the pixel centre. */
static void test_every_spp_to_256_has_equal_strata_and_mean_offset_at_the_centre(void)
{
    static box b[MAX_SPP_CHECKED];
    int spp, i, j, bad_area = 0, bad_overlap = 0, bad_mean = 0, bad_range = 0;
    for (spp = 1; spp <= MAX_SPP_CHECKED; spp++) {
        long pixels = pixels_for(spp);
        double shrink = spp == 1 ? 0 : 32.0 / (double)pixels;
        double min_area = (1 - shrink) * (1 - shrink) / spp, area = 0, mx = 0, my = 0;
        sample_boxes(spp, pixels, b);
        for (i = 0; i < spp; i++) {
            double a = (b[i].x1 - b[i].x0) * (b[i].y1 - b[i].y0);
            if (!(b[i].x0 >= 0 && b[i].x1 < 1 && b[i].y0 >= 0 && b[i].y1 < 1))
                bad_range++;
            if (spp > 1 && !(a >= min_area))
                bad_area++;
            for (j = 0; j < i; j++)
                if (boxes_overlap(&b[i], &b[j]))
                    bad_overlap++;
            area += a;
            mx += (b[i].x0 + b[i].x1) / 2;
            my += (b[i].y0 + b[i].y1) / 2;
        }
        mx /= spp;
        my /= spp;
        if (!(fabs(mx - 0.5) <= 1e-3 && fabs(my - 0.5) <= 1e-3)) {
            if (bad_mean++ < 4)
                printf("  spp %d: mean offset (%.5f, %.5f)\n", spp, mx, my);
        }
        CHECK(area <= 1);
    }
    CHECK(bad_range == 0);
    CHECK(bad_area == 0);
    CHECK(bad_overlap == 0);
    CHECK(bad_mean == 0);
}

/* Above 256, counts without a full grid (the last row of the old layout
 * partly filled), 257 ... 65535: the mean offset of 32 pixels' samples is
 * the pixel centre within 1e-3. Strata of side ~1/m give a pixel's mean a
 * standard deviation of about 1 / (m sqrt(12 spp)), 1.1e-3 at spp 257 and
 * less beyond, so 32 pixels put 1e-3 at 5 of them or more; the old layout
 * was off by 0.027 at 257 and still by 0.0016 at 59834. */
static void test_counts_above_256_have_their_mean_offset_at_the_centre(void)
{
    int i, bad = 0, tried = 0;
    for (i = 0; i < 24; i++) {
        int spp = 257 + i * 2837, m, k;
        uint32_t p;
        double mx = 0, my = 0;
        for (m = 1; (m + 1) * (m + 1) <= spp; m++)
            ;
        if (spp % m == 0)
            continue;
        tried++;
        for (p = 0; p < 32; p++)
            for (k = 0; k < spp; k++) {
                rt_real ox, oy;
                rt_sample_offset(k, spp, p * 40503U, 1, &ox, &oy);
                mx += ox;
                my += oy;
            }
        mx /= 32.0 * spp;
        my /= 32.0 * spp;
        if (!(fabs(mx - 0.5) <= 1e-3 && fabs(my - 0.5) <= 1e-3) && bad++ < 4)
            printf("  spp %d: mean offset (%.5f, %.5f)\n", spp, mx, my);
    }
    CHECK(tried == 24);
    CHECK(bad == 0);
}

static void test_one_sample_is_the_pixel_centre(void)
{
    rt_real ox, oy;
    rt_sample_offset(0, 1, 12345, 678, &ox, &oy);
    CHECK(ox == (rt_real)0.5 && oy == (rt_real)0.5);
}

/* True if value is (integer + some u on the 2^-24 lattice of the jitter) /
 * divisor, computed as the sampler computes it. */
static bool is_lattice_offset(rt_real value, int integer, int divisor)
{
    double guess = floor(((double)value * divisor - integer) * 16777216.0 + 0.5);
    int d;
    for (d = -64; d <= 64; d++) {
        rt_real u = (rt_real)((guess + d) / 16777216.0);
        if (u >= 0 && u < 1 && ((rt_real)integer + u) / (rt_real)divisor == value)
            return true;
    }
    return false;
}

/* Samples of spp = m n (m = floor(sqrt(spp)), m^2 included) fill the m x n
 * grid row by row at exactly ((column + u) / m, (row + v) / n) with u, v on
 * the 2^-24 lattice of the jitter: the formula whose bits the images of
 * these counts keep. */
static void test_full_grids_put_sample_k_at_column_plus_jitter_over_m(void)
{
    int spp, k, bad = 0, grids = 0;
    uint32_t p;
    for (spp = 2; spp <= MAX_SPP_CHECKED; spp++) {
        int m = 1, n;
        while ((m + 1) * (m + 1) <= spp)
            m++;
        if (spp % m != 0)
            continue;
        n = spp / m;
        grids++;
        for (p = 0; p < 16; p++) {
            for (k = 0; k < spp; k++) {
                rt_real ox, oy;
                rt_sample_offset(k, spp, p * 7919U, 3, &ox, &oy);
                if (!is_lattice_offset(ox, k % m, m) || !is_lattice_offset(oy, k / m, n))
                    bad++;
            }
        }
    }
    CHECK(grids == 45); /* the m n with m = floor(sqrt) up to 256: 15 squares and 30 others */
    CHECK(bad == 0);
}

/* ---- edge error ---- */

/* An infinite plane's horizon is an exact straight line in a pinhole image:
 * the pixels where the unnormalised view direction D = sx u + sy v - w
 * points down, D.y < 0, see the plane y = 0 below the eye. With ka = 1,
 * ambient 1, background 0 and no lights, a pixel's exact value is the area
 * of it on that side of the line. Views of the horizon at EDGE_VIEWS roll
 * angles over half a turn, in tiny images, so most pixels are edge pixels. */
#define EDGE_VIEWS 64
#define EDGE_SIDE 8
#define EDGE_MAX_SPP 64

typedef struct line {
    double a, b, c; /* D.y = a px + b py + c */
} line;

/* The part of the unit pixel (i, j) where a px + b py + c < 0. */
static double pixel_coverage(const line *l, int i, int j)
{
    double px[4], py[4], qx[8], qy[8], s = 0;
    int a, m = 0;
    px[0] = i, py[0] = j, px[1] = i + 1, py[1] = j, px[2] = i + 1, py[2] = j + 1, px[3] = i, py[3] = j + 1;
    for (a = 0; a < 4; a++) {
        int b = (a + 1) % 4;
        double fa = l->a * px[a] + l->b * py[a] + l->c, fb = l->a * px[b] + l->b * py[b] + l->c;
        if (fa < 0)
            qx[m] = px[a], qy[m] = py[a], m++;
        if ((fa < 0) != (fb < 0)) {
            double t = fa / (fa - fb);
            qx[m] = px[a] + t * (px[b] - px[a]), qy[m] = py[a] + t * (py[b] - py[a]), m++;
        }
    }
    for (a = 0; a < m; a++)
        s += qx[a] * qy[(a + 1) % m] - qx[(a + 1) % m] * qy[a];
    return fabs(s) / 2;
}

/* The horizon's line for a camera over a side x side image (rt_camera_ray). */
static line horizon_line(const rt_camera *c, int side)
{
    line l;
    double t = c->tan_half;
    l.a = 2 * t * c->u.y / side;
    l.b = -2 * t * c->v.y / side;
    l.c = -t * c->u.y + t * c->v.y - c->w.y;
    return l;
}

static rt_scene *horizon_scene(void)
{
    rt_scene *s = NULL;
    rt_material m = rt_material_rough_ka(rt_vec3_splat(1), rt_vec3_splat(0), rt_vec3_splat(0), 1);
    uint32_t id;
    CHECK_STATUS(rt_scene_create(&s, NULL), RT_OK);
    CHECK_STATUS(rt_scene_add_material(s, &m, &id), RT_OK);
    CHECK_STATUS(rt_scene_add_plane(s, plane(v3(0, 0, 0), v3(0, 1, 0), id)), RT_OK);
    CHECK_STATUS(rt_scene_set_ambient(s, rt_vec3_splat(1)), RT_OK);
    CHECK_STATUS(rt_scene_set_background(s, rt_vec3_splat(0)), RT_OK);
    CHECK_STATUS(rt_scene_commit(s), RT_OK);
    return s;
}

/* RMSE against exact coverage over every pixel of every view. */
static double edge_rmse(const rt_scene *s, const rt_camera *views, int spp)
{
    rt_render_job job;
    rt_image img;
    double se = 0;
    int v, i, j;
    rt_render_job_default(&job);
    job.options.width = job.options.height = EDGE_SIDE;
    job.options.spp = spp;
    for (v = 0; v < EDGE_VIEWS; v++) {
        line l = horizon_line(&views[v], EDGE_SIDE);
        job.camera = views[v];
        if (rt_render(s, &job, &img, NULL) != RT_OK)
            return HUGE_VAL;
        for (j = 0; j < EDGE_SIDE; j++)
            for (i = 0; i < EDGE_SIDE; i++) {
                double e = rt_image_at(&img, i, j)[0] - pixel_coverage(&l, i, j);
                se += e * e;
            }
        rt_image_free(&img);
    }
    return sqrt(se / (EDGE_VIEWS * EDGE_SIDE * EDGE_SIDE));
}

/* More samples never make an edge worse: the RMSE against exact coverage at
 * any spp in (m^2, (m+1)^2) is at most 1.1 times that at m^2, and each square
 * beats the one before. (Measured, over other seeds too: at most 1.04 times;
 * the sampler that filled the last row from the left reached 2.08, at 50.) */
static void test_edge_error_between_squares_is_within_1_1_of_the_square_below(void)
{
    rt_scene *s = horizon_scene();
    static rt_camera views[EDGE_VIEWS];
    double rmse[EDGE_MAX_SPP + 1];
    int v, spp, m = 1, bad = 0;
    bool ok;
    for (v = 0; v < EDGE_VIEWS; v++) {
        double roll = (v + 0.5) * 3.14159265358979323846 / EDGE_VIEWS, pitch = 0.2 * sin(v * 2.399);
        CHECK_STATUS(rt_camera_set(&views[v], v3(0, 1, 0), v3(0, (rt_real)(1 + pitch), -1),
                                   v3((rt_real)sin(roll), (rt_real)cos(roll), 0), 30), RT_OK);
    }
    for (spp = 1; spp <= EDGE_MAX_SPP; spp++) {
        rmse[spp] = edge_rmse(s, views, spp);
        if ((m + 1) * (m + 1) == spp) {
            ok = rmse[spp] < rmse[m * m];
            m++;
        } else {
            ok = rmse[spp] <= 1.1 * rmse[m * m];
        }
        if (!ok && bad++ < 4)
            printf("  spp %d: edge RMSE %.5f, at %d: %.5f\n", spp, rmse[spp], m * m, rmse[m * m]);
    }
    CHECK(bad == 0);
    /* stratification pays: 64 samples beat one by more than 1/sqrt(64) */
    CHECK(rmse[64] < rmse[1] / 8);
    rt_scene_destroy(s);
}

int main(void)
{
    RUN(test_one_sample_is_the_pixel_centre);
    RUN(test_full_grids_put_sample_k_at_column_plus_jitter_over_m);
    RUN(test_every_spp_to_256_has_equal_strata_and_mean_offset_at_the_centre);
    RUN(test_counts_above_256_have_their_mean_offset_at_the_centre);
    RUN(test_edge_error_between_squares_is_within_1_1_of_the_square_below);
    return check_summary("test_sample");
}
