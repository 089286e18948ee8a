/* Material constructors, checks and scene-file keys; the Fresnel calls
 * (their formulas are in material_internal.h). */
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
    return rti_fresnel_schlick(f0, cos_theta);
}

rt_vec3 rt_fresnel_schlick_rgb(rt_vec3 f0, rt_real cos_theta)
{
    return rti_fresnel_schlick_rgb(f0, cos_theta);
}

void rt_fresnel_dielectric_sp(rt_real cos_i, rt_real eta, rt_real *rs, rt_real *rp)
{
    rti_fresnel_dielectric_sp(cos_i, eta, rs, rp);
}

rt_real rt_fresnel_dielectric(rt_real cos_i, rt_real eta)
{
    return rti_fresnel_dielectric(cos_i, eta);
}

rt_real rt_fresnel_conductor(rt_real cos_i, rt_real n, rt_real kappa)
{
    return rti_fresnel_conductor(cos_i, n, kappa);
}

rt_vec3 rt_fresnel_conductor_rgb(rt_real cos_i, rt_vec3 n, rt_vec3 kappa)
{
    return rti_fresnel_conductor_rgb(cos_i, n, kappa);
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
