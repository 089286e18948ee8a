/* Materials and Fresnel reflectance.
 *
 * Three kinds, as in the seed program:
 *   rough:      ambient + Lambert + Blinn-Phong: ka, kd, ks, shininess;
 *   reflective: a metal given by its complex index of refraction n + i kappa
 *               per RGB channel; reflects with Fresnel factor F;
 *   refractive: a dielectric of index n (glass); reflects F and transmits 1-F.
 * Fresnel comes as pure functions: Schlick's approximation (the default) and
 * the exact unpolarised dielectric and conductor formulas. */
#ifndef RAYTRACE_MATERIAL_H
#define RAYTRACE_MATERIAL_H

#include "api.h"
#include "status.h"
#include "vec3.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The material kinds, one list: X(KIND, name) gives RT_MATERIAL_<KIND>, the
 * member `name` of rt_material's union and the scene-file word. */
#define RT_MATERIAL_KINDS(X) X(ROUGH, rough) X(REFLECTIVE, reflective) X(REFRACTIVE, refractive)

typedef enum rt_material_kind {
#define RT_MATERIAL_KIND_ENUM_(KIND, name) RT_MATERIAL_##KIND,
    RT_MATERIAL_KINDS(RT_MATERIAL_KIND_ENUM_)
#undef RT_MATERIAL_KIND_ENUM_
    RT_MATERIAL_KIND_COUNT
} rt_material_kind;

/* Ambient + Lambert + Blinn-Phong. */
typedef struct rt_rough {
    rt_vec3 ka, kd, ks;
    rt_real shininess;
} rt_rough;

/* A metal of complex index n + i kappa per channel. */
typedef struct rt_reflective {
    rt_vec3 n, kappa;
    rt_vec3 f0; /* reflectance at normal incidence, derived */
} rt_reflective;

/* A dielectric (glass) of index n. */
typedef struct rt_refractive {
    rt_real n;
    rt_real f0; /* ((n - 1) / (n + 1))^2, derived */
} rt_refractive;

/* A material: its kind, and the parameters of that kind only (make one
 * with the constructors below, which derive f0). */
typedef struct rt_material {
    rt_material_kind kind;
    union {
        rt_rough rough;
        rt_reflective reflective;
        rt_refractive refractive;
    } as;
} rt_material;

/* The kind's name ("rough"), or "unknown" for a value outside the list. */
RT_API const char *rt_material_kind_name(rt_material_kind kind);

/* The range of a metal's n and kappa and of a glass's index n, the same in
 * float and double. Within it every Fresnel formula stays finite: the exact
 * conductor's n^4 and n^2 kappa^2 (about 1e24 at most) fit a float, and so
 * do n^2 and the dielectric's eta^2 = 1 / n^2 at the small end. Real
 * materials lie between 0.01 and 100; beyond 1e6 the exact formula overflowed
 * to NaN (n 1e100 rendered white). */
#define RT_IOR_MIN ((rt_real)1e-6)
#define RT_IOR_MAX ((rt_real)1e6)
#define RT_KAPPA_MAX ((rt_real)1e6)

/* A rough material with ka = pi * kd (the seed's convention). */
RT_API rt_material rt_material_rough(rt_vec3 kd, rt_vec3 ks, rt_real shininess);

/* A rough material with an explicit ambient reflectance. */
RT_API rt_material rt_material_rough_ka(rt_vec3 ka, rt_vec3 kd, rt_vec3 ks, rt_real shininess);

/* A metal; f0 = ((n-1)^2 + kappa^2) / ((n+1)^2 + kappa^2) per channel. */
RT_API rt_material rt_material_reflective(rt_vec3 n, rt_vec3 kappa);

/* Glass of index n > 0; f0 = ((n-1)/(n+1))^2 in every channel. */
RT_API rt_material rt_material_refractive(rt_real n);

/* Schlick's approximation F0 + (1 - F0)(1 - cos_theta)^5, cos_theta in [0, 1]. */
RT_API rt_real rt_fresnel_schlick(rt_real f0, rt_real cos_theta);

/* Schlick per channel. */
RT_API rt_vec3 rt_fresnel_schlick_rgb(rt_vec3 f0, rt_real cos_theta);

/* Exact reflectances of a dielectric interface for s- and p-polarised light.
 * cos_i in [0, 1] is the cosine of the angle of incidence and
 * eta = n_incident / n_transmitted. Both are 1 under total internal reflection. */
RT_API void rt_fresnel_dielectric_sp(rt_real cos_i, rt_real eta, rt_real *rs, rt_real *rp);

/* Exact unpolarised reflectance (rs + rp) / 2 of a dielectric interface;
 * 1 under total internal reflection. */
RT_API rt_real rt_fresnel_dielectric(rt_real cos_i, rt_real eta);

/* Exact unpolarised reflectance of a conductor of complex index n + i kappa
 * seen from a medium of index 1, at incidence cosine cos_i in [0, 1]. */
RT_API rt_real rt_fresnel_conductor(rt_real cos_i, rt_real n, rt_real kappa);

/* The conductor formula per channel. */
RT_API rt_vec3 rt_fresnel_conductor_rgb(rt_real cos_i, rt_vec3 n, rt_vec3 kappa);

/* RT_OK if every parameter is finite and in range (kd, ks, ka >= 0,
 * shininess >= 0; n in [RT_IOR_MIN, RT_IOR_MAX], kappa in [0, RT_KAPPA_MAX]),
 * else RT_ERR_INVALID_ARGUMENT. rt_material_rough's ka = pi kd must be finite
 * too, so there kd <= RT_REAL_MAX / pi. */
RT_API rt_status rt_material_check(const rt_material *m);

#ifdef __cplusplus
}
#endif

#endif
