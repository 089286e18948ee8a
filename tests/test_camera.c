/* Tests of the pinhole camera: where primary rays point (centre, top row,
 * edges, aspect ratio; tan(22.5 deg) = sqrt 2 - 1 gives exact edge slopes),
 * the orbit of rt_camera_animate against the seed's formula, its lack of
 * drift over a million steps, and the rejection of degenerate placements.
 * Tolerances are multiples of RT_REAL_EPSILON. */
#include <string.h>
#include "raytrace.h"
#include "check.h"
#include "shorthand.h"

#define EPS RT_REAL_EPSILON

/* The seed's camera. */
static rt_camera seed_camera(void)
{
    rt_camera cam;
    rt_status st = rt_camera_set(&cam, v3(0, 0.4, 3), v3(0, -0.1, 0), v3(0, 1, 0), 45);
    CHECK_STATUS(st, RT_OK);
    return cam;
}

/* The frame computed by hand: forward, right = forward x up, true up. */
static void hand_frame(rt_vec3 eye, rt_vec3 lookat, rt_vec3 up, rt_vec3 *f, rt_vec3 *r, rt_vec3 *tu)
{
    *f = rt_vec3_normalize(rt_vec3_sub(lookat, eye));
    *r = rt_vec3_normalize(rt_vec3_cross(*f, up));
    *tu = rt_vec3_cross(*r, *f);
}

static void test_centre_pixel_ray_points_at_lookat(void)
{
    rt_camera cam = seed_camera();
    rt_vec3 want = rt_vec3_normalize(v3(0, -0.5, -3));
    rt_ray r = rt_camera_ray(&cam, 32, 24, 64, 48);
    CHECK(r.origin.x == 0 && r.origin.y == (rt_real)0.4 && r.origin.z == 3);
    CHECK_NEAR(rt_vec3_length(r.direction), 1, 4 * EPS);
    CHECK_NEAR(r.direction.x, want.x, 4 * EPS);
    CHECK_NEAR(r.direction.y, want.y, 4 * EPS);
    CHECK_NEAR(r.direction.z, want.z, 4 * EPS);
    /* odd sizes too: the centre is at width/2, height/2 */
    r = rt_camera_ray(&cam, 1.5, 2.5, 3, 5);
    CHECK_NEAR(rt_vec3_length(rt_vec3_cross(r.direction, want)), 0, 8 * EPS);
}

static void test_row_0_is_the_top_along_the_true_up(void)
{
    rt_vec3 eye = v3(2, 1, 3), lookat = v3(-0.5, 0.2, 0), up = v3(0.1, 1, 0.2), f, rt, tu;
    rt_camera cam;
    rt_ray top, bottom, left, right;
    CHECK_STATUS(rt_camera_set(&cam, eye, lookat, up, 60), RT_OK);
    hand_frame(eye, lookat, up, &f, &rt, &tu);
    top = rt_camera_ray(&cam, 20, 0.5, 40, 30);
    bottom = rt_camera_ray(&cam, 20, 29.5, 40, 30);
    left = rt_camera_ray(&cam, 0.5, 15, 40, 30);
    right = rt_camera_ray(&cam, 39.5, 15, 40, 30);
    CHECK(rt_vec3_dot(top.direction, tu) > 0 && rt_vec3_dot(bottom.direction, tu) < 0);
    CHECK(rt_vec3_dot(left.direction, rt) < 0 && rt_vec3_dot(right.direction, rt) > 0);
    /* the middle column and row stay in the planes through the view axis */
    CHECK_NEAR(rt_vec3_dot(top.direction, rt), 0, 8 * EPS);
    CHECK_NEAR(rt_vec3_dot(left.direction, tu), 0, 8 * EPS);
}

/* fov 45: the top edge of the middle column has slope tan(22.5 deg) =
 * sqrt 2 - 1 against the forward axis, the right edge of the middle row
 * that times the aspect ratio 64/48 = 4/3. */
static void test_image_edges_have_the_slopes_of_fov_and_aspect(void)
{
    rt_camera cam = seed_camera();
    rt_vec3 f, r, tu;
    rt_ray top = rt_camera_ray(&cam, 32, 0, 64, 48), right = rt_camera_ray(&cam, 64, 24, 64, 48);
    rt_ray corner = rt_camera_ray(&cam, 0, 48, 64, 48);
    long double t = sqrtl(2) - 1;
    hand_frame(cam.eye, cam.lookat, cam.up, &f, &r, &tu);
    CHECK_REL(rt_vec3_dot(top.direction, tu) / rt_vec3_dot(top.direction, f), t, 16 * EPS);
    CHECK_NEAR(rt_vec3_dot(top.direction, r), 0, 8 * EPS);
    CHECK_REL(rt_vec3_dot(right.direction, r) / rt_vec3_dot(right.direction, f), t * 4 / 3, 16 * EPS);
    CHECK_NEAR(rt_vec3_dot(right.direction, tu), 0, 8 * EPS);
    /* the bottom-left corner: left and down by both */
    CHECK_REL(rt_vec3_dot(corner.direction, r) / rt_vec3_dot(corner.direction, f), -t * 4 / 3, 16 * EPS);
    CHECK_REL(rt_vec3_dot(corner.direction, tu) / rt_vec3_dot(corner.direction, f), -t, 16 * EPS);
}

static void test_horizontal_extent_follows_aspect_and_vertical_does_not(void)
{
    rt_camera cam = seed_camera();
    rt_vec3 f, r, tu;
    rt_ray wide = rt_camera_ray(&cam, 200, 50, 200, 100), square = rt_camera_ray(&cam, 100, 50, 100, 100);
    rt_ray wide_top = rt_camera_ray(&cam, 100, 0, 200, 100), square_top = rt_camera_ray(&cam, 50, 0, 100, 100);
    hand_frame(cam.eye, cam.lookat, cam.up, &f, &r, &tu);
    CHECK_REL(rt_vec3_dot(wide.direction, r) / rt_vec3_dot(wide.direction, f),
              2 * rt_vec3_dot(square.direction, r) / rt_vec3_dot(square.direction, f), 16 * EPS);
    CHECK_REL(rt_vec3_dot(wide_top.direction, tu), rt_vec3_dot(square_top.direction, tu), 16 * EPS);
}

static void test_camera_basis_is_orthonormal_with_w_backwards(void)
{
    rt_camera cam;
    CHECK_STATUS(rt_camera_set(&cam, v3(2, 1, 3), v3(-0.5, 0.2, 0), v3(0.1, 1, 0.2), 60), RT_OK);
    CHECK_NEAR(rt_vec3_length(cam.u), 1, 4 * EPS);
    CHECK_NEAR(rt_vec3_length(cam.v), 1, 4 * EPS);
    CHECK_NEAR(rt_vec3_length(cam.w), 1, 4 * EPS);
    CHECK_NEAR(rt_vec3_dot(cam.u, cam.v), 0, 4 * EPS);
    CHECK_NEAR(rt_vec3_dot(cam.v, cam.w), 0, 4 * EPS);
    CHECK_NEAR(rt_vec3_dot(cam.u, cam.w), 0, 4 * EPS);
    /* w points from lookat to the eye */
    CHECK_NEAR(rt_vec3_dot(cam.w, rt_vec3_normalize(v3(2.5, 0.8, 3))), 1, 4 * EPS);
}

static void test_rt_camera_set_rejects_degenerate_placements_and_keeps_the_camera(void)
{
    volatile rt_real zero = 0;
    rt_real nan = zero / zero;
    rt_camera cam = seed_camera(), before = cam;
    rt_vec3 eye = v3(0, 0.4, 3), at = v3(0, -0.1, 0), up = v3(0, 1, 0);
    CHECK_STATUS(rt_camera_set(&cam, v3(0, 5, 0), v3(0, 1, 0), up, 45), RT_ERR_INVALID_ARGUMENT);  /* up parallel */
    CHECK_STATUS(rt_camera_set(&cam, v3(0, -5, 0), v3(0, 1, 0), up, 45), RT_ERR_INVALID_ARGUMENT); /* anti-parallel */
    CHECK_STATUS(rt_camera_set(&cam, v3(1, 2, 3), v3(1, 2, 3), up, 45), RT_ERR_INVALID_ARGUMENT);  /* eye == lookat */
    CHECK_STATUS(rt_camera_set(&cam, eye, at, v3(0, 0, 0), 45), RT_ERR_INVALID_ARGUMENT);          /* zero up */
    CHECK_STATUS(rt_camera_set(&cam, eye, at, up, 0), RT_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(rt_camera_set(&cam, eye, at, up, 180), RT_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(rt_camera_set(&cam, eye, at, up, -30), RT_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(rt_camera_set(&cam, eye, at, up, nan), RT_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(rt_camera_set(&cam, v3(nan, 0, 0), at, up, 45), RT_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(rt_camera_set(&cam, eye, v3(0, 1 / zero, 0), up, 45), RT_ERR_INVALID_ARGUMENT);
    CHECK(memcmp(&cam, &before, sizeof cam) == 0);
    /* nearly but not quite parallel is fine, and so is a non-unit up */
    CHECK_STATUS(rt_camera_set(&cam, v3(0.01, 5, 0), v3(0, 1, 0), v3(0, 7, 0), 45), RT_OK);
    CHECK_STATUS(rt_camera_set(&cam, eye, at, up, 179), RT_OK);
}

static void test_orbit_returns_to_start_after_one_period(void)
{
    rt_camera cam = seed_camera(), start = cam;
    rt_real r = rt_vec3_length(rt_vec3_sub(cam.eye, cam.lookat));
    rt_camera_animate(&cam, 2 * RT_PI);
    CHECK_NEAR(cam.eye.x, start.eye.x, 16 * EPS * r);
    CHECK_NEAR(cam.eye.y, start.eye.y, 16 * EPS * r);
    CHECK_NEAR(cam.eye.z, start.eye.z, 16 * EPS * r);
    CHECK_NEAR(cam.w.z, start.w.z, 16 * EPS);
    CHECK_NEAR(cam.u.x, start.u.x, 16 * EPS);
}

static void test_quarter_orbit_moves_the_eye_to_plus_x_and_still_looks_at_lookat(void)
{
    /* d = (0, 0.5, 3): after pi/2, (d.z, d.y, -d.x) = (3, 0.5, 0) */
    rt_camera cam = seed_camera();
    rt_ray r;
    rt_camera_animate(&cam, RT_PI / 2);
    CHECK_NEAR(cam.eye.x, 3, 16 * EPS * 3);
    CHECK_NEAR(cam.eye.y, 0.4, 16 * EPS * 3);
    CHECK_NEAR(cam.eye.z, 0, 16 * EPS * 3);
    r = rt_camera_ray(&cam, 32, 24, 64, 48);
    CHECK_NEAR(rt_vec3_length(rt_vec3_cross(r.direction, rt_vec3_normalize(v3(-3, -0.5, 0)))), 0, 16 * EPS);
    /* the right vector turned with it: from +x to -z */
    CHECK_NEAR(cam.u.z, -1, 16 * EPS);
}

/* For up = (0, 1, 0) one step is exactly the seed's
 * eye' = lookat + (d.x cos dt + d.z sin dt, d.y, -d.x sin dt + d.z cos dt). */
static void test_one_animate_step_matches_the_seed_formula(void)
{
    rt_vec3 eye = v3(1, 2, 3), at = v3(0.5, -0.5, 0.25);
    rt_real dts[4] = {0.3, -1.2, 2.5, 1e-3};
    int i;
    for (i = 0; i < 4; i++) {
        rt_camera cam;
        long double dx = (long double)eye.x - at.x, dy = (long double)eye.y - at.y, dz = (long double)eye.z - at.z;
        long double c = cosl(dts[i]), s = sinl(dts[i]);
        rt_real tol = 16 * EPS * (rt_vec3_length(rt_vec3_sub(eye, at)) + rt_vec3_length(at));
        CHECK_STATUS(rt_camera_set(&cam, eye, at, v3(0, 1, 0), 45), RT_OK);
        rt_camera_animate(&cam, dts[i]);
        CHECK_NEAR(cam.eye.x, at.x + dx * c + dz * s, tol);
        CHECK_NEAR(cam.eye.y, at.y + dy, tol);
        CHECK_NEAR(cam.eye.z, at.z - dx * s + dz * c, tol);
    }
}

static void test_orbit_about_a_tilted_up_keeps_height_and_radius(void)
{
    rt_vec3 up = rt_vec3_normalize(v3(0.3, 1, -0.2)), at = v3(1, -2, 0.5);
    rt_camera cam;
    rt_real h0, r0;
    int i;
    CHECK_STATUS(rt_camera_set(&cam, v3(4, 1, 2), at, v3(0.3, 1, -0.2), 50), RT_OK);
    h0 = rt_vec3_dot(rt_vec3_sub(cam.eye, at), up);
    r0 = rt_vec3_length(rt_vec3_add_scaled(rt_vec3_sub(cam.eye, at), up, -h0));
    for (i = 0; i < 7; i++) {
        rt_vec3 d;
        rt_real h;
        rt_camera_animate(&cam, 0.9);
        d = rt_vec3_sub(cam.eye, at);
        h = rt_vec3_dot(d, up);
        CHECK_NEAR(h, h0, 32 * EPS * 5);
        CHECK_NEAR(rt_vec3_length(rt_vec3_add_scaled(d, up, -h)), r0, 32 * EPS * 5);
    }
    /* seven steps of 0.9 turn by 6.3 rad: the eye has moved, about the axis */
    CHECK(rt_vec3_length(rt_vec3_sub(cam.eye, v3(4, 1, 2))) > (rt_real)0.01);
}

/* The issue asks for |eye - lookat| and the height along up to stay within
 * 1e-9 relative after a million small steps in double. rt_camera_animate
 * restores the radius across up and the height along it from the values
 * rt_camera_set recorded, so its error does not grow with the number of
 * steps: it stays that of one step, a few eps of |eye| + |lookat| relative
 * to |eye - lookat| (1.2 here). The bound is therefore 64 eps, independent of
 * the step count: 1.4e-14 in double, far inside 1e-9, and 7.6e-6 in float.
 * The angle, in contrast, is not restored: each step may turn it wrongly by
 * the rounding of the rotated vector, a few eps (at most 4 eps here, where
 * |lookat| << |eye - lookat|), so after 1e6 steps of 2 pi / 1e6 the eye is
 * back at the start within 1e6 * 4 eps of the radius: 8.9e-10 relative in
 * double, 0.48 in float (which thus only checks that a full turn was made;
 * rounding errors that do not conspire leave ~600 eps in both). */
static void test_million_animate_steps_keep_distance_and_height(void)
{
    rt_camera cam = seed_camera();
    rt_vec3 up = v3(0, 1, 0), start = cam.eye;
    rt_vec3 d0 = rt_vec3_sub(cam.eye, cam.lookat);
    rt_real len0 = rt_vec3_length(d0), h0 = rt_vec3_dot(d0, up);
    rt_real dt = 2 * RT_PI / 1000000, worst_len = 0, worst_h = 0;
    long i;
    for (i = 1; i <= 1000000; i++) {
        rt_camera_animate(&cam, dt);
        if (i % 1000 == 0) {
            rt_vec3 d = rt_vec3_sub(cam.eye, cam.lookat);
            rt_real el = rt_real_fabs(rt_vec3_length(d) - len0) / len0, eh = rt_real_fabs(rt_vec3_dot(d, up) - h0) / h0;
            worst_len = el > worst_len ? el : worst_len;
            worst_h = eh > worst_h ? eh : worst_h;
        }
    }
    CHECK_NEAR(worst_len, 0, 64 * EPS);
    CHECK_NEAR(worst_h, 0, 64 * EPS);
    CHECK_NEAR(rt_vec3_length(rt_vec3_sub(cam.eye, start)), 0, 1e6 * 4 * EPS * len0);
}

/* Only up's direction counts: one near the largest or smallest rt_real gives
 * the basis a unit up gives, bit for bit. */
static void test_up_of_any_finite_length_gives_the_unit_up_basis(void)
{
    rt_camera unit, huge, tiny;
    rt_vec3 eye = v3(1, 2, 5), at = v3(0, 0, 0);
    CHECK_STATUS(rt_camera_set(&unit, eye, at, v3(0, 1, 0), 50), RT_OK);
    CHECK_STATUS(rt_camera_set(&huge, eye, at, v3(0, RT_REAL_MAX, 0), 50), RT_OK);
    CHECK_STATUS(rt_camera_set(&tiny, eye, at, v3(0, RT_REAL_MIN / 4, 0), 50), RT_OK);
    CHECK(memcmp(&unit.u, &huge.u, sizeof unit.u) == 0 && memcmp(&unit.v, &huge.v, sizeof unit.v) == 0);
    CHECK(memcmp(&unit.u, &tiny.u, sizeof unit.u) == 0 && memcmp(&unit.v, &tiny.v, sizeof unit.v) == 0);
}

/* eye and lookat must be RT_RADIUS_MIN to RT_RADIUS_MAX apart, for the API
 * as for a scene file (one rule, in rt_camera_set). */
static void test_eye_and_lookat_too_far_apart_or_too_close_are_refused(void)
{
    rt_camera c;
    CHECK_STATUS(rt_camera_set(&c, v3(0, 0, RT_RADIUS_MAX), v3(0, 0, -RT_RADIUS_MAX), v3(0, 1, 0), 45),
                 RT_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(rt_camera_set(&c, v3(0, 0, RT_RADIUS_MIN / 4), v3(0, 0, 0), v3(0, 1, 0), 45),
                 RT_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(rt_camera_set(&c, v3(0, 0, RT_RADIUS_MAX / 2), v3(0, 0, 0), v3(0, 1, 0), 45), RT_OK);
    CHECK_STATUS(rt_camera_set(&c, v3(0, 0, RT_RADIUS_MIN * 2), v3(0, 0, 0), v3(0, 1, 0), 45), RT_OK);
}

int main(void)
{
    RUN(test_centre_pixel_ray_points_at_lookat);
    RUN(test_row_0_is_the_top_along_the_true_up);
    RUN(test_image_edges_have_the_slopes_of_fov_and_aspect);
    RUN(test_horizontal_extent_follows_aspect_and_vertical_does_not);
    RUN(test_camera_basis_is_orthonormal_with_w_backwards);
    RUN(test_rt_camera_set_rejects_degenerate_placements_and_keeps_the_camera);
    RUN(test_orbit_returns_to_start_after_one_period);
    RUN(test_quarter_orbit_moves_the_eye_to_plus_x_and_still_looks_at_lookat);
    RUN(test_one_animate_step_matches_the_seed_formula);
    RUN(test_orbit_about_a_tilted_up_keeps_height_and_radius);
    RUN(test_million_animate_steps_keep_distance_and_height);
    RUN(test_up_of_any_finite_length_gives_the_unit_up_basis);
    RUN(test_eye_and_lookat_too_far_apart_or_too_close_are_refused);
    return check_summary("test_camera");
}
