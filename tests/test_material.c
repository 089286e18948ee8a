/* Tests of the materials and the Fresnel functions against closed forms of
 * optics: ((n-1)/(n+1))^2 and ((n-1)^2 + k^2) / ((n+1)^2 + k^2) at normal
 * incidence, Brewster's angle, total internal reflection, and the Fresnel
 * equations evaluated independently with complex arithmetic in long double.
 * Tolerances are multiples of RT_REAL_EPSILON. */
#include <string.h>
#include "raytrace.h"
#include "check.h"
#include "shorthand.h"

#define EPS RT_REAL_EPSILON

/* Gold and silver per RGB channel, as in the seed scene. */
static const rt_real gold_n[3] = {0.17, 0.35, 1.5}, gold_k[3] = {3.1, 2.7, 1.9};
static const rt_real silver_n[3] = {0.14, 0.16, 0.13}, silver_k[3] = {4.1, 2.3, 3.1};

static long double conductor_f0(rt_real n, rt_real k)
{
    long double ln = n, lk = k;
    return ((ln - 1) * (ln - 1) + lk * lk) / ((ln + 1) * (ln + 1) + lk * lk);
}

/* ---- complex numbers in long double, for the reference Fresnel equations ---- */

typedef struct cx {
    long double re, im;
} cx;

static cx cx_make(long double re, long double im)
{
    cx z;
    z.re = re;
    z.im = im;
    return z;
}

static cx cx_add(cx a, cx b) { return cx_make(a.re + b.re, a.im + b.im); }
static cx cx_sub(cx a, cx b) { return cx_make(a.re - b.re, a.im - b.im); }
static cx cx_mul(cx a, cx b) { return cx_make(a.re * b.re - a.im * b.im, a.re * b.im + a.im * b.re); }
static long double cx_abs2(cx a) { return a.re * a.re + a.im * a.im; }

/* The principal square root (non-negative real part). */
static cx cx_sqrt(cx z)
{
    long double m = sqrtl(cx_abs2(z));
    long double re = sqrtl((m + z.re) / 2), im = sqrtl((m - z.re) / 2);
    return cx_make(re, z.im < 0 ? -im : im);
}

/* |a / b|^2 */
static long double cx_ratio2(cx a, cx b)
{
    return cx_abs2(a) / cx_abs2(b);
}

/* The Fresnel equations for light from a medium of index 1 onto one of
 * complex index N = n + i k: with N cos_t = sqrt(N^2 - sin^2),
 *   rs = |(cos - N cos_t) / (cos + N cos_t)|^2,
 *   rp = |(N^2 cos - N cos_t) / (N^2 cos + N cos_t)|^2. */
static long double fresnel_reference(long double cos_i, long double n, long double k, long double *rs,
                                     long double *rp)
{
    cx N = cx_make(n, k), N2 = cx_mul(N, N), c = cx_make(cos_i, 0);
    cx nct = cx_sqrt(cx_sub(N2, cx_make(1 - cos_i * cos_i, 0)));
    cx n2c = cx_mul(N2, c);
    *rs = cx_ratio2(cx_sub(c, nct), cx_add(c, nct));
    *rp = cx_ratio2(cx_sub(n2c, nct), cx_add(n2c, nct));
    return (*rs + *rp) / 2;
}

/* ---- materials ---- */

static void test_glass_of_index_1_5_has_f0_0_04(void)
{
    rt_material m = rt_material_refractive(1.5);
    CHECK(m.kind == RT_MATERIAL_REFRACTIVE);
    CHECK(m.as.refractive.n == (rt_real)1.5);
    CHECK_REL(m.as.refractive.f0, 0.04, 8 * EPS);
}

static void test_rough_material_default_ka_is_pi_times_kd(void)
{
    rt_material m = rt_material_rough(v3(0.3, 0.2, 0.1), v3(2, 2, 2), 50);
    CHECK(m.kind == RT_MATERIAL_ROUGH);
    CHECK_REL(m.as.rough.ka.x, 3.14159265358979323846 * (rt_real)0.3, 4 * EPS);
    CHECK_REL(m.as.rough.ka.y, 3.14159265358979323846 * (rt_real)0.2, 4 * EPS);
    CHECK_REL(m.as.rough.ka.z, 3.14159265358979323846 * (rt_real)0.1, 4 * EPS);
    CHECK(m.as.rough.kd.x == (rt_real)0.3 && m.as.rough.ks.y == 2 && m.as.rough.shininess == 50);
    CHECK_STATUS(rt_material_check(&m), RT_OK);
}

static void test_rough_material_with_explicit_ka_keeps_it(void)
{
    rt_material m = rt_material_rough_ka(v3(0.5, 0.25, 0), v3(0.3, 0.2, 0.1), v3(0, 0, 0), 1);
    CHECK(m.as.rough.ka.x == 0.5 && m.as.rough.ka.y == 0.25 && m.as.rough.ka.z == 0);
    CHECK(m.as.rough.kd.z == (rt_real)0.1);
}

static void test_reflective_f0_matches_conductor_closed_form_per_channel(void)
{
    rt_material m = rt_material_reflective(v3(gold_n[0], gold_n[1], gold_n[2]),
                                           v3(gold_k[0], gold_k[1], gold_k[2]));
    CHECK(m.kind == RT_MATERIAL_REFLECTIVE);
    CHECK_REL(m.as.reflective.f0.x, conductor_f0(gold_n[0], gold_k[0]), 8 * EPS);
    CHECK_REL(m.as.reflective.f0.y, conductor_f0(gold_n[1], gold_k[1]), 8 * EPS);
    CHECK_REL(m.as.reflective.f0.z, conductor_f0(gold_n[2], gold_k[2]), 8 * EPS);
    CHECK(m.as.reflective.n.y == gold_n[1] && m.as.reflective.kappa.z == gold_k[2]);
}

static void test_material_check_rejects_out_of_range_parameters(void)
{
    volatile rt_real zero = 0;
    rt_real nan = zero / zero;
    rt_material m = rt_material_rough(v3(-0.1, 0, 0), v3(0, 0, 0), 1);
    CHECK_STATUS(rt_material_check(&m), RT_ERR_INVALID_ARGUMENT);
    m = rt_material_rough(v3(0.1, 0, 0), v3(0, 0, 0), nan);
    CHECK_STATUS(rt_material_check(&m), RT_ERR_INVALID_ARGUMENT);
    m = rt_material_rough(v3(0.1, 0, 0), v3(0, 0, 0), -1);
    CHECK_STATUS(rt_material_check(&m), RT_ERR_INVALID_ARGUMENT);
    m = rt_material_refractive(0);
    CHECK_STATUS(rt_material_check(&m), RT_ERR_INVALID_ARGUMENT);
    m = rt_material_refractive(nan);
    CHECK_STATUS(rt_material_check(&m), RT_ERR_INVALID_ARGUMENT);
    m = rt_material_reflective(v3(0.2, 0.2, 0.2), v3(1, -1, 1));
    CHECK_STATUS(rt_material_check(&m), RT_ERR_INVALID_ARGUMENT);
    m = rt_material_reflective(v3(0.2, 0, 0.2), v3(1, 1, 1));
    CHECK_STATUS(rt_material_check(&m), RT_ERR_INVALID_ARGUMENT);
    m = rt_material_reflective(v3(0.2, 0.2, 0.2), v3(1, 1, 1));
    CHECK_STATUS(rt_material_check(&m), RT_OK);
    /* beyond the range where the Fresnel formulas stay finite */
    m = rt_material_reflective(v3(0.2, 2 * RT_IOR_MAX, 0.2), v3(1, 1, 1));
    CHECK_STATUS(rt_material_check(&m), RT_ERR_INVALID_ARGUMENT);
    m = rt_material_reflective(v3(0.2, RT_IOR_MIN / 2, 0.2), v3(1, 1, 1));
    CHECK_STATUS(rt_material_check(&m), RT_ERR_INVALID_ARGUMENT);
    m = rt_material_reflective(v3(0.2, 0.2, 0.2), v3(1, 1, 2 * RT_KAPPA_MAX));
    CHECK_STATUS(rt_material_check(&m), RT_ERR_INVALID_ARGUMENT);
    m = rt_material_refractive(2 * RT_IOR_MAX);
    CHECK_STATUS(rt_material_check(&m), RT_ERR_INVALID_ARGUMENT);
    m = rt_material_rough(v3(RT_REAL_MAX / 2, 0, 0), v3(0, 0, 0), 1); /* ka = pi kd overflows */
    CHECK_STATUS(rt_material_check(&m), RT_ERR_INVALID_ARGUMENT);
}

/* ---- Schlick ---- */

static void test_schlick_at_normal_incidence_is_f0(void)
{
    CHECK(rt_fresnel_schlick(0.04, 1) == (rt_real)0.04);
    CHECK(rt_fresnel_schlick(0.9, 1) == (rt_real)0.9);
}

static void test_schlick_at_grazing_incidence_is_1(void)
{
    CHECK_NEAR(rt_fresnel_schlick(0.04, 0), 1, 2 * EPS);
    CHECK_NEAR(rt_fresnel_schlick(0.9, 0), 1, 2 * EPS);
}

static void test_schlick_at_cos_one_half_is_f0_plus_one_32nd_of_the_rest(void)
{
    /* (1 - 1/2)^5 = 1/32 */
    CHECK_REL(rt_fresnel_schlick(0.04, 0.5), 0.04 + 0.96 / 32, 4 * EPS);
}

static void test_schlick_rgb_is_schlick_per_channel(void)
{
    rt_vec3 f = rt_fresnel_schlick_rgb(v3(0.04, 0.5, 0.9), 0.3);
    CHECK(f.x == rt_fresnel_schlick(0.04, 0.3));
    CHECK(f.y == rt_fresnel_schlick(0.5, 0.3));
    CHECK(f.z == rt_fresnel_schlick(0.9, 0.3));
}

/* ---- exact dielectric ---- */

static void test_exact_dielectric_at_normal_incidence_is_f0_from_both_sides(void)
{
    rt_real ns[4] = {1.5, 1.33, 2.4, 1.0};
    int i;
    for (i = 0; i < 4; i++) {
        long double n = ns[i], f0 = ((n - 1) / (n + 1)) * ((n - 1) / (n + 1));
        rt_real rs, rp;
        CHECK_NEAR(rt_fresnel_dielectric(1, 1 / ns[i]), f0, 8 * EPS);
        CHECK_NEAR(rt_fresnel_dielectric(1, ns[i]), f0, 8 * EPS);
        rt_fresnel_dielectric_sp(1, 1 / ns[i], &rs, &rp);
        CHECK_NEAR(rs, rp, 8 * EPS); /* no distinction at normal incidence */
    }
}

/* Brewster's angle, tan(theta_B) = n2 / n1: reflected light is s-polarised
 * only, and rs = cos^2(2 theta_B) = ((n2^2 - n1^2) / (n2^2 + n1^2))^2. */
static void check_brewster(rt_real n1, rt_real n2)
{
    long double ratio = (long double)n2 / n1;
    rt_real cos_b = (rt_real)(1 / sqrtl(1 + ratio * ratio));
    long double n12 = (long double)n1 * n1, n22 = (long double)n2 * n2;
    long double rs_closed = ((n22 - n12) / (n22 + n12)) * ((n22 - n12) / (n22 + n12));
    rt_real rs, rp;
    rt_fresnel_dielectric_sp(cos_b, n1 / n2, &rs, &rp);
    /* rp is the square of an amplitude that cancels to a few eps */
    CHECK_NEAR(rp, 0, (16 * EPS) * (16 * EPS));
    CHECK_REL(rs, rs_closed, 64 * EPS);
    CHECK_REL(rt_fresnel_dielectric(cos_b, n1 / n2), rs_closed / 2, 64 * EPS);
}

static void test_p_reflectance_vanishes_at_brewsters_angle_entering_glass(void)
{
    check_brewster(1, 1.5); /* rs = (1.25 / 3.25)^2 = 25/169 */
    check_brewster(1, 2.4);
}

static void test_p_reflectance_vanishes_at_brewsters_angle_leaving_glass(void)
{
    check_brewster(1.5, 1);
    check_brewster(1.33, 1);
}

static void test_dielectric_reflectance_is_1_beyond_the_critical_angle(void)
{
    /* leaving glass (eta = 1.5) the critical sine is 1/1.5 */
    rt_real sines[4] = {0.67, 0.7, 0.9, 1};
    int i;
    for (i = 0; i < 4; i++) {
        rt_real c = rt_real_sqrt(1 - sines[i] * sines[i]), rs, rp;
        rt_fresnel_dielectric_sp(c, 1.5, &rs, &rp);
        CHECK(rs == 1 && rp == 1);
        CHECK(rt_fresnel_dielectric(c, 1.5) == 1);
    }
    /* just inside the critical angle some light still gets through */
    CHECK(rt_fresnel_dielectric(rt_real_sqrt(1 - (rt_real)0.66 * (rt_real)0.66), 1.5) < 1);
}

static void test_dielectric_s_reflectance_is_never_below_p(void)
{
    int i;
    for (i = 0; i <= 100; i++) {
        rt_real c = (rt_real)i / 100, rs, rp;
        rt_fresnel_dielectric_sp(c, 1 / (rt_real)1.5, &rs, &rp);
        CHECK(rs >= rp - 4 * EPS);
        CHECK(rs >= 0 && rs <= 1 && rp >= 0 && rp <= 1);
    }
}

static void test_dielectric_reflectance_rises_monotonically_to_1_at_grazing(void)
{
    rt_real etas[2] = {1 / (rt_real)1.5, 1.5};
    int k, i;
    for (k = 0; k < 2; k++) {
        rt_real prev = rt_fresnel_dielectric(1, etas[k]);
        for (i = 999; i >= 0; i--) {
            rt_real f = rt_fresnel_dielectric((rt_real)i / 1000, etas[k]);
            /* near normal incidence the change is fourth order in the
             * angle, below rounding: allow a few eps of noise */
            CHECK(f >= prev - 4 * EPS);
            CHECK(f >= 0 && f <= 1);
            prev = f;
        }
        CHECK_NEAR(prev, 1, 4 * EPS);
    }
}

/* ---- exact conductor ---- */

static void test_conductor_fresnel_at_normal_incidence_matches_closed_form(void)
{
    int c;
    for (c = 0; c < 3; c++) {
        CHECK_REL(rt_fresnel_conductor(1, gold_n[c], gold_k[c]), conductor_f0(gold_n[c], gold_k[c]),
                  16 * EPS);
        CHECK_REL(rt_fresnel_conductor(1, silver_n[c], silver_k[c]),
                  conductor_f0(silver_n[c], silver_k[c]), 16 * EPS);
    }
}

static void test_conductor_rgb_is_conductor_per_channel(void)
{
    rt_vec3 f = rt_fresnel_conductor_rgb(0.4, v3(gold_n[0], gold_n[1], gold_n[2]),
                                         v3(gold_k[0], gold_k[1], gold_k[2]));
    CHECK(f.x == rt_fresnel_conductor(0.4, gold_n[0], gold_k[0]));
    CHECK(f.y == rt_fresnel_conductor(0.4, gold_n[1], gold_k[1]));
    CHECK(f.z == rt_fresnel_conductor(0.4, gold_n[2], gold_k[2]));
}

/* The closed form (pbrt's a^2 + b^2 form) agrees with the Fresnel equations
 * in complex arithmetic at every angle. Its a = sqrt((a2b2 + t0) / 2) loses
 * digits to cancellation when kappa >> n: a2b2 + t0 ~ 2 n^2 against
 * a2b2 ~ kappa^2, so for silver's red channel (n = 0.14, kappa = 4.1) a^2
 * carries ~450 eps of relative error and a ~225 eps. rs depends on a only
 * through t2 = 2 cos a, with |d rs / d t2| ~ 2 / t1 ~ 0.11 and t2 <= 0.3,
 * which makes about 7 eps in the reflectance: hence the bound of 16 eps. */
static void test_conductor_fresnel_matches_complex_fresnel_equations_at_all_angles(void)
{
    int c, i;
    for (c = 0; c < 6; c++) {
        rt_real n = c < 3 ? gold_n[c] : silver_n[c - 3], k = c < 3 ? gold_k[c] : silver_k[c - 3];
        for (i = 0; i <= 200; i++) {
            rt_real cos_i = (rt_real)i / 200;
            long double rs, rp, ref = fresnel_reference(cos_i, n, k, &rs, &rp);
            CHECK_NEAR(rt_fresnel_conductor(cos_i, n, k), ref, 16 * EPS);
        }
    }
}

/* With kappa = 0 a conductor is a dielectric of index n seen from outside. */
static void test_conductor_without_absorption_is_the_dielectric(void)
{
    int i;
    for (i = 0; i <= 100; i++) {
        rt_real c = (rt_real)i / 100;
        CHECK_NEAR(rt_fresnel_conductor(c, 1.5, 0), rt_fresnel_dielectric(c, 1 / (rt_real)1.5), 16 * EPS);
    }
}

static void test_conductor_reflectance_is_in_0_1_and_reaches_1_at_grazing(void)
{
    int c, i;
    for (c = 0; c < 6; c++) {
        rt_real n = c < 3 ? gold_n[c] : silver_n[c - 3], k = c < 3 ? gold_k[c] : silver_k[c - 3];
        for (i = 0; i <= 1000; i++) {
            rt_real f = rt_fresnel_conductor((rt_real)i / 1000, n, k);
            CHECK(f >= 0 && f <= 1);
        }
        CHECK_NEAR(rt_fresnel_conductor(0, n, k), 1, 4 * EPS);
    }
}

/* The unpolarised reflectance of a metal is NOT monotone in the angle: rp
 * has a minimum at the principal angle, and for gold's red channel
 * (n = 0.17, k = 3.1) the average dips from 0.938 at normal incidence to
 * about 0.933 near cos = 0.42 (the reference equations above agree). Between
 * that minimum and grazing it rises monotonically to 1, and for a channel
 * with n > 1 (gold's blue, n = 1.5, k = 1.9) it rises over the whole sweep. */
static void test_conductor_reflectance_rises_monotonically_towards_grazing(void)
{
    int c, i;
    rt_real prev;
    for (c = 0; c < 6; c++) {
        rt_real n = c < 3 ? gold_n[c] : silver_n[c - 3], k = c < 3 ? gold_k[c] : silver_k[c - 3];
        /* cos <= 0.25 lies beyond the principal angle of all six channels */
        prev = rt_fresnel_conductor(0.25, n, k);
        for (i = 249; i >= 0; i--) {
            rt_real f = rt_fresnel_conductor((rt_real)i / 1000, n, k);
            CHECK(f >= prev - 4 * EPS);
            prev = f;
        }
    }
    prev = rt_fresnel_conductor(1, gold_n[2], gold_k[2]);
    for (i = 999; i >= 0; i--) {
        rt_real f = rt_fresnel_conductor((rt_real)i / 1000, gold_n[2], gold_k[2]);
        CHECK(f >= prev - 4 * EPS);
        prev = f;
    }
}

static void test_gold_red_reflectance_dips_below_f0_before_grazing(void)
{
    rt_real f0 = rt_fresnel_conductor(1, gold_n[0], gold_k[0]);
    long double rs, rp, ref = fresnel_reference(0.42L, gold_n[0], gold_k[0], &rs, &rp);
    CHECK(rt_fresnel_conductor(0.42, gold_n[0], gold_k[0]) < f0 - (rt_real)0.004);
    CHECK(ref < f0 - 0.004L);
    CHECK(rp < rs); /* the dip comes from the p component */
}

/* At the corners of the accepted range (n from RT_IOR_MIN to RT_IOR_MAX,
 * kappa from 0 to RT_KAPPA_MAX) every Fresnel formula gives a reflectance
 * in [0, 1] (the exact conductor to within 4 eps of rounding) at normal,
 * oblique and grazing incidence, in float and double; so does the
 * dielectric with eta = n and 1 / n. n = 1, kappa = 0 at grazing incidence
 * used to give 0 / 0. */
static void test_fresnel_stays_in_0_1_across_the_accepted_range(void)
{
    const rt_real ns[] = {RT_IOR_MIN, 1, RT_IOR_MAX}, ks[] = {0, 1, RT_KAPPA_MAX};
    const rt_real cosines[] = {0, (rt_real)1e-3, (rt_real)0.5, 1};
    int i, j, c, bad = 0;
    for (i = 0; i < 3; i++)
        for (c = 0; c < 4; c++) {
            rt_real f[3];
            int k;
            rt_material m = rt_material_refractive(ns[i]);
            f[0] = rt_fresnel_dielectric(cosines[c], ns[i]);
            f[1] = rt_fresnel_dielectric(cosines[c], 1 / ns[i]);
            f[2] = rt_fresnel_schlick(m.as.refractive.f0, cosines[c]);
            for (k = 0; k < 3; k++)
                bad += !(f[k] >= 0 && f[k] <= 1);
            CHECK_STATUS(rt_material_check(&m), RT_OK);
            for (j = 0; j < 3; j++) {
                rt_material mm = rt_material_reflective(rt_vec3_splat(ns[i]), rt_vec3_splat(ks[j]));
                rt_real fc = rt_fresnel_conductor(cosines[c], ns[i], ks[j]);
                rt_real fs = rt_fresnel_schlick(mm.as.reflective.f0.x, cosines[c]);
                CHECK_STATUS(rt_material_check(&mm), RT_OK);
                if (!(fc >= -4 * RT_REAL_EPSILON && fc <= 1 + 4 * RT_REAL_EPSILON && fs >= 0 && fs <= 1)) {
                    bad++;
                    printf("  n %g kappa %g cos %g: exact %g, schlick %g\n", (double)ns[i], (double)ks[j],
                           (double)cosines[c], (double)fc, (double)fs);
                }
            }
        }
    CHECK(bad == 0);
}

static void test_each_material_kind_has_its_name_and_out_of_range_is_unknown(void)
{
    CHECK(strcmp(rt_material_kind_name(RT_MATERIAL_ROUGH), "rough") == 0);
    CHECK(strcmp(rt_material_kind_name(RT_MATERIAL_REFLECTIVE), "reflective") == 0);
    CHECK(strcmp(rt_material_kind_name(RT_MATERIAL_REFRACTIVE), "refractive") == 0);
    CHECK(strcmp(rt_material_kind_name(RT_MATERIAL_KIND_COUNT), "unknown") == 0);
}

/* A material whose kind is outside the list is refused, not shaded. */
static void test_a_material_of_no_kind_is_refused(void)
{
    rt_material m = rt_material_rough(v3(1, 1, 1), v3(0, 0, 0), 1);
    m.kind = RT_MATERIAL_KIND_COUNT;
    CHECK_STATUS(rt_material_check(&m), RT_ERR_INVALID_ARGUMENT);
}

int main(void)
{
    RUN(test_glass_of_index_1_5_has_f0_0_04);
    RUN(test_rough_material_default_ka_is_pi_times_kd);
    RUN(test_rough_material_with_explicit_ka_keeps_it);
    RUN(test_reflective_f0_matches_conductor_closed_form_per_channel);
    RUN(test_material_check_rejects_out_of_range_parameters);
    RUN(test_schlick_at_normal_incidence_is_f0);
    RUN(test_schlick_at_grazing_incidence_is_1);
    RUN(test_schlick_at_cos_one_half_is_f0_plus_one_32nd_of_the_rest);
    RUN(test_schlick_rgb_is_schlick_per_channel);
    RUN(test_exact_dielectric_at_normal_incidence_is_f0_from_both_sides);
    RUN(test_p_reflectance_vanishes_at_brewsters_angle_entering_glass);
    RUN(test_p_reflectance_vanishes_at_brewsters_angle_leaving_glass);
    RUN(test_dielectric_reflectance_is_1_beyond_the_critical_angle);
    RUN(test_dielectric_s_reflectance_is_never_below_p);
    RUN(test_dielectric_reflectance_rises_monotonically_to_1_at_grazing);
    RUN(test_conductor_fresnel_at_normal_incidence_matches_closed_form);
    RUN(test_conductor_rgb_is_conductor_per_channel);
    RUN(test_conductor_fresnel_matches_complex_fresnel_equations_at_all_angles);
    RUN(test_conductor_without_absorption_is_the_dielectric);
    RUN(test_conductor_reflectance_is_in_0_1_and_reaches_1_at_grazing);
    RUN(test_conductor_reflectance_rises_monotonically_towards_grazing);
    RUN(test_gold_red_reflectance_dips_below_f0_before_grazing);
    RUN(test_fresnel_stays_in_0_1_across_the_accepted_range);
    RUN(test_each_material_kind_has_its_name_and_out_of_range_is_unknown);
    RUN(test_a_material_of_no_kind_is_refused);
    return check_summary("test_material");
}
