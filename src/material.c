/* Material constructors and the Fresnel equations. */
#include <string.h>
#include "material_internal.h"

/* A material of the kind with every parameter zero. */
static rt_material zero(rt_material_kind kind)
{
    rt_material m;
    memset(&m, 0, sizeof m);
    m.kind = kind;
    return m;
}

rt_material rt_material_rough_ka(rt_vec3 ka, rt_vec3 kd, rt_vec3 ks, rt_real shininess)
{
    rt_material m = zero(RT_MATERIAL_ROUGH);
    m.as.rough.ka = ka;
    m.as.rough.kd = kd;
    m.as.rough.ks = ks;
    m.as.rough.shininess = shininess;
    return m;
}

rt_material rt_material_rough(rt_vec3 kd, rt_vec3 ks, rt_real shininess)
{
    return rt_material_rough_ka(rt_vec3_scale(kd, RT_PI), kd, ks, shininess);
}

static rt_real conductor_f0(rt_real n, rt_real k)
{
    return ((n - 1) * (n - 1) + k * k) / ((n + 1) * (n + 1) + k * k);
}

rt_material rt_material_reflective(rt_vec3 n, rt_vec3 kappa)
{
    rt_material m = zero(RT_MATERIAL_REFLECTIVE);
    m.as.reflective.n = n;
    m.as.reflective.kappa = kappa;
    m.as.reflective.f0 = rt_vec3_make(conductor_f0(n.x, kappa.x), conductor_f0(n.y, kappa.y),
                                      conductor_f0(n.z, kappa.z));
    return m;
}

rt_material rt_material_refractive(rt_real n)
{
    rt_material m = zero(RT_MATERIAL_REFRACTIVE);
    m.as.refractive.n = n;
    m.as.refractive.f0 = conductor_f0(n, 0);
    return m;
}

const char *rt_material_kind_name(rt_material_kind kind)
{
#define KIND_NAME(KIND, name) #name,
    static const char *const names[RT_MATERIAL_KIND_COUNT] = {RT_MATERIAL_KINDS(KIND_NAME)};
#undef KIND_NAME
    return (unsigned)kind < RT_MATERIAL_KIND_COUNT ? names[kind] : "unknown";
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
    cos_t = rt_real_sqrt(1 - sin2_t);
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

rt_vec3 rt_fresnel_conductor_rgb(rt_real cos_i, rt_vec3 n, rt_vec3 kappa)
{
    return rt_vec3_make(rt_fresnel_conductor(cos_i, n.x, kappa.x),
                        rt_fresnel_conductor(cos_i, n.y, kappa.y),
                        rt_fresnel_conductor(cos_i, n.z, kappa.z));
}

/* ---- checks ---- */

/* A rough material's ka = pi kd (rt_material_rough) is finite only for
 * kd <= RT_REAL_MAX / pi: a ka that overflowed that way is kd's fault. */
static bool rough_valid(const rt_rough *r, rti_refusal *why)
{
    rt_vec3 pi_kd = rt_vec3_scale(r->kd, RT_PI);
    bool derived = !rt_vec3_is_finite(r->ka) && r->ka.x == pi_kd.x && r->ka.y == pi_kd.y && r->ka.z == pi_kd.z;
    if (!rti_check_each_nonnegative(r->kd, "kd", why) || !rti_check_each_nonnegative(r->ks, "ks", why))
        return false;
    if (derived && !rti_check_each_range(r->kd, 0, RT_REAL_MAX / RT_PI, "kd", " when ka is not given (ka = pi kd)",
                                         why))
        return false;
    return rti_check_nonnegative(r->shininess, "shininess", why) && rti_check_each_nonnegative(r->ka, "ka", why);
}

static bool reflective_valid(const rt_reflective *r, rti_refusal *why)
{
    return rti_check_each_positive(r->n, "n", why) &&
           rti_check_each_range(r->n, RT_IOR_MIN, RT_IOR_MAX, "n", "", why) &&
           rti_check_each_nonnegative(r->kappa, "kappa", why) &&
           rti_check_each_range(r->kappa, 0, RT_KAPPA_MAX, "kappa", "", why) &&
           rti_check_each_nonnegative(r->f0, "f0", why);
}

static bool refractive_valid(const rt_refractive *r, rti_refusal *why)
{
    return rti_check_positive(r->n, "n", why) && rti_check_range(r->n, RT_IOR_MIN, RT_IOR_MAX, "n", why) &&
           rti_check_nonnegative(r->f0, "f0", why);
}

bool rti_material_valid(const rt_material *m, rti_refusal *why)
{
    switch (m->kind) {
    case RT_MATERIAL_ROUGH:
        return rough_valid(&m->as.rough, why);
    case RT_MATERIAL_REFLECTIVE:
        return reflective_valid(&m->as.reflective, why);
    case RT_MATERIAL_REFRACTIVE:
        return refractive_valid(&m->as.refractive, why);
    case RT_MATERIAL_KIND_COUNT:
        break;
    }
    return rti_refuse(why, "kind", 0, false, RTI_RULE_INT_RANGE, 0, RT_MATERIAL_KIND_COUNT - 1, "");
}

rt_status rt_material_check(const rt_material *m)
{
    return rti_material_valid(m, NULL) ? RT_OK : RT_ERR_INVALID_ARGUMENT;
}

/* ---- scene-file keys ---- */

enum { ROUGH_KD, ROUGH_KS, ROUGH_SHININESS, ROUGH_KA };
static const rti_key rough_keys[] = {{"kd", RTI_VALUE_VEC3, true, NULL},
                                     {"ks", RTI_VALUE_VEC3, true, NULL},
                                     {"shininess", RTI_VALUE_REAL, true, NULL},
                                     {"ka", RTI_VALUE_VEC3, false, NULL}};

static rt_material rough_from_values(const rti_value *v)
{
    if (v[ROUGH_KA].set)
        return rt_material_rough_ka(v[ROUGH_KA].v, v[ROUGH_KD].v, v[ROUGH_KS].v, v[ROUGH_SHININESS].v.x);
    return rt_material_rough(v[ROUGH_KD].v, v[ROUGH_KS].v, v[ROUGH_SHININESS].v.x);
}

enum { METAL_N, METAL_KAPPA };
static const rti_key reflective_keys[] = {{"n", RTI_VALUE_VEC3, true, NULL}, {"kappa", RTI_VALUE_VEC3, true, NULL}};

static rt_material reflective_from_values(const rti_value *v)
{
    return rt_material_reflective(v[METAL_N].v, v[METAL_KAPPA].v);
}

/* n N, or n R G B of which R is the index (G and B are read and ignored) */
static const rti_key refractive_keys[] = {{"n", RTI_VALUE_IOR, true, NULL}};

static rt_material refractive_from_values(const rti_value *v)
{
    return rt_material_refractive(v[0].v.x);
}

#define CLASS_ENTRY(KIND, name) {name##_keys, sizeof name##_keys / sizeof name##_keys[0], name##_from_values},
const rti_material_class rti_material_classes[RT_MATERIAL_KIND_COUNT] = {RT_MATERIAL_KINDS(CLASS_ENTRY)};
#undef CLASS_ENTRY
