/* The material kinds as the scene and its file see them: the checks that
 * say why a material is refused, each kind's scene-file keys, and the
 * Fresnel equations as inline functions. */
#ifndef RTI_MATERIAL_INTERNAL_H
#define RTI_MATERIAL_INTERNAL_H

#include "raytrace/material.h"
#include "check_internal.h"
#include "statement_internal.h"
#include "hidden_internal.h"

RTI_HIDDEN_BEGIN

typedef struct rti_material_class {
    const rti_key *keys; /* the words after `material NAME <kind>` */
    size_t n_keys;
    /* The material the values make (unchecked). */
    rt_material (*from_values)(const rti_value *values);
} rti_material_class;

/* Indexed by rt_material_kind. */
extern const rti_material_class rti_material_classes[RT_MATERIAL_KIND_COUNT];

/* The Fresnel equations as inline functions, so that the loops over lanes
 * that call them vectorise (shade_internal.h); the public calls in
 * material.c are these. */

RTI_INLINE rt_real rti_fresnel_schlick(rt_real f0, rt_real cos_theta)
{
    rt_real m = 1 - cos_theta;
    rt_real m2 = m * m;
    return f0 + (1 - f0) * (m2 * m2 * m);
}

RTI_INLINE rt_vec3 rti_fresnel_schlick_rgb(rt_vec3 f0, rt_real cos_theta)
{
    return rt_vec3_make(rti_fresnel_schlick(f0.x, cos_theta), rti_fresnel_schlick(f0.y, cos_theta),
                        rti_fresnel_schlick(f0.z, cos_theta));
}

/* The dielectric's reflectances for s and p polarisation; 1 and 1 under
 * total internal reflection. */
RTI_INLINE void rti_fresnel_dielectric_sp(rt_real cos_i, rt_real eta, rt_real *rs, rt_real *rp)
{
    rt_real sin2_t = eta * eta * (1 - cos_i * cos_i);
    bool total = sin2_t >= 1;
    /* under total reflection the root is taken of 0, and its result unused */
    rt_real cos_t = rt_real_sqrt(total ? 0 : 1 - sin2_t);
    /* amplitude ratios with eta = n_i / n_t, divided through by n_t */
    rt_real s = (eta * cos_i - cos_t) / (eta * cos_i + cos_t);
    rt_real p = (cos_i - eta * cos_t) / (cos_i + eta * cos_t);
    *rs = total ? 1 : s * s;
    *rp = total ? 1 : p * p;
}

RTI_INLINE rt_real rti_fresnel_dielectric(rt_real cos_i, rt_real eta)
{
    rt_real rs, rp;
    rti_fresnel_dielectric_sp(cos_i, eta, &rs, &rp);
    return (rs + rp) / 2;
}

/* The conductor's reflectances from a^2 + b^2 = |(n + i k)^2 - sin^2| and
 * a = Re sqrt((n + i k)^2 - sin^2) (the standard closed form, as in pbrt). */
RTI_INLINE rt_real rti_fresnel_conductor(rt_real cos_i, rt_real n, rt_real kappa)
{
    rt_real cos2 = cos_i * cos_i, sin2 = 1 - cos2;
    rt_real t0 = n * n - kappa * kappa - sin2;
    rt_real a2b2 = rt_real_sqrt(t0 * t0 + 4 * n * n * kappa * kappa);
    rt_real a = rt_real_sqrt((a2b2 + t0) / 2);
    rt_real t1 = a2b2 + cos2, t2 = 2 * cos_i * a;
    /* 0 / 0 only for n = 1, kappa = 0 at grazing incidence: take the
     * grazing limit of every other interface, as the dielectric does */
    rt_real rs = t1 + t2 > 0 ? (t1 - t2) / (t1 + t2) : 1;
    rt_real t3 = cos2 * a2b2 + sin2 * sin2, t4 = t2 * sin2;
    rt_real rp = rs * (t3 - t4) / (t3 + t4);
    return (rs + rp) / 2;
}

RTI_INLINE rt_vec3 rti_fresnel_conductor_rgb(rt_real cos_i, rt_vec3 n, rt_vec3 kappa)
{
    return rt_vec3_make(rti_fresnel_conductor(cos_i, n.x, kappa.x), rti_fresnel_conductor(cos_i, n.y, kappa.y),
                        rti_fresnel_conductor(cos_i, n.z, kappa.z));
}

/* True if the material passes rt_material_check; else false and why. */
bool rti_material_valid(const rt_material *m, rti_refusal *why);

RTI_HIDDEN_END

#endif
