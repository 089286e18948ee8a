/* Material constructors and the Fresnel equations. */
#include "raytrace/material.h"

static rt_material rt_material_zero(rt_material_kind kind)
{
    rt_material m;
    m.kind = kind;
    m.ka = m.kd = m.ks = m.n = m.kappa = m.f0 = rt_vec3_splat(0);
    m.shininess = 0;
    return m;
}

rt_material rt_material_rough_ka(rt_vec3 ka, rt_vec3 kd, rt_vec3 ks, rt_real shininess)
{
    rt_material m = rt_material_zero(RT_MATERIAL_ROUGH);
    m.ka = ka;
    m.kd = kd;
    m.ks = ks;
    m.shininess = shininess;
    return m;
}

rt_material rt_material_rough(rt_vec3 kd, rt_vec3 ks, rt_real shininess)
{
    return rt_material_rough_ka(rt_vec3_scale(kd, RT_PI), kd, ks, shininess);
}

static rt_real rt_conductor_f0(rt_real n, rt_real k)
{
    return ((n - 1) * (n - 1) + k * k) / ((n + 1) * (n + 1) + k * k);
}

rt_material rt_material_reflective(rt_vec3 n, rt_vec3 kappa)
{
    rt_material m = rt_material_zero(RT_MATERIAL_REFLECTIVE);
    m.n = n;
    m.kappa = kappa;
    m.f0 = rt_vec3_make(rt_conductor_f0(n.x, kappa.x), rt_conductor_f0(n.y, kappa.y),
                        rt_conductor_f0(n.z, kappa.z));
    return m;
}

rt_material rt_material_refractive(rt_real n)
{
    rt_material m = rt_material_zero(RT_MATERIAL_REFRACTIVE);
    m.n = rt_vec3_splat(n);
    m.f0 = rt_vec3_splat(rt_conductor_f0(n, 0));
    return m;
}

rt_real rt_fresnel_schlick(rt_real f0, rt_real cos_theta)
{
    rt_real m = 1 - cos_theta;
    rt_real m2 = m * m;
    return f0 + (1 - f0) * (m2 * m2 * m);
}

rt_vec3 rt_fresnel_schlick_rgb(rt_vec3 f0, rt_real cos_theta)
{
    return rt_vec3_make(rt_fresnel_schlick(f0.x, cos_theta), rt_fresnel_schlick(f0.y, cos_theta),
                        rt_fresnel_schlick(f0.z, cos_theta));
}

void rt_fresnel_dielectric_sp(rt_real cos_i, rt_real eta, rt_real *rs, rt_real *rp)
{
    rt_real sin2_t = eta * eta * (1 - cos_i * cos_i);
    rt_real cos_t, s, p;
    if (sin2_t >= 1) {
        *rs = *rp = 1;
        return;
    }
    cos_t = rt_rsqrt(1 - sin2_t);
    /* amplitude ratios with eta = n_i / n_t, divided through by n_t */
    s = (eta * cos_i - cos_t) / (eta * cos_i + cos_t);
    p = (cos_i - eta * cos_t) / (cos_i + eta * cos_t);
    *rs = s * s;
    *rp = p * p;
}

rt_real rt_fresnel_dielectric(rt_real cos_i, rt_real eta)
{
    rt_real rs, rp;
    rt_fresnel_dielectric_sp(cos_i, eta, &rs, &rp);
    return (rs + rp) / 2;
}

/* The conductor's reflectances from a^2 + b^2 = |(n + i k)^2 - sin^2| and
 * a = Re sqrt((n + i k)^2 - sin^2) (the standard closed form, as in pbrt). */
rt_real rt_fresnel_conductor(rt_real cos_i, rt_real n, rt_real kappa)
{
    rt_real cos2 = cos_i * cos_i, sin2 = 1 - cos2;
    rt_real t0 = n * n - kappa * kappa - sin2;
    rt_real a2b2 = rt_rsqrt(t0 * t0 + 4 * n * n * kappa * kappa);
    rt_real a = rt_rsqrt((a2b2 + t0) / 2);
    rt_real t1 = a2b2 + cos2, t2 = 2 * cos_i * a;
    /* 0 / 0 only for n = 1, kappa = 0 at grazing incidence: take the
     * grazing limit of every other interface, as the dielectric does */
    rt_real rs = t1 + t2 > 0 ? (t1 - t2) / (t1 + t2) : 1;
    rt_real t3 = cos2 * a2b2 + sin2 * sin2, t4 = t2 * sin2;
    rt_real rp = rs * (t3 - t4) / (t3 + t4);
    return (rs + rp) / 2;
}

rt_vec3 rt_fresnel_conductor_rgb(rt_real cos_i, rt_vec3 n, rt_vec3 kappa)
{
    return rt_vec3_make(rt_fresnel_conductor(cos_i, n.x, kappa.x),
                        rt_fresnel_conductor(cos_i, n.y, kappa.y),
                        rt_fresnel_conductor(cos_i, n.z, kappa.z));
}

static bool rt_nonneg(rt_vec3 v)
{
    return rt_vec3_is_finite(v) && v.x >= 0 && v.y >= 0 && v.z >= 0;
}

/* Every component in [lo, hi] (so not NaN). */
static bool rt_within(rt_vec3 v, rt_real lo, rt_real hi)
{
    return v.x >= lo && v.x <= hi && v.y >= lo && v.y <= hi && v.z >= lo && v.z <= hi;
}

rt_status rt_material_check(const rt_material *m)
{
    bool ok = false;
    switch (m->kind) {
    case RT_MATERIAL_ROUGH:
        ok = rt_nonneg(m->ka) && rt_nonneg(m->kd) && rt_nonneg(m->ks) &&
             rt_real_is_finite(m->shininess) && m->shininess >= 0;
        break;
    case RT_MATERIAL_REFLECTIVE:
        ok = rt_within(m->n, RT_IOR_MIN, RT_IOR_MAX) && rt_within(m->kappa, 0, RT_KAPPA_MAX);
        break;
    case RT_MATERIAL_REFRACTIVE:
        ok = rt_within(m->n, RT_IOR_MIN, RT_IOR_MAX);
        break;
    }
    return ok && rt_nonneg(m->f0) ? RT_OK : RT_ERR_INVALID_ARGUMENT;
}
