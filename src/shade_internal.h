/* The shading formulas of each material kind as inline functions of values
 * (with the Fresnel equations of material_internal.h): the one-hit shading
 * (trace.c) applies them to one hit, the stream tracer (stream.c) to every
 * lane of a level in a loop the compiler vectorises, so each value is
 * computed by the same operations in the same order. */
#ifndef RTI_SHADE_INTERNAL_H
#define RTI_SHADE_INTERNAL_H

#include "material_internal.h"
#include "hidden_internal.h"

RTI_HIDDEN_BEGIN

/* Without && (the loops over lanes that call it have no branch). */
RTI_INLINE bool rti_vec3_is_zero(rt_vec3 v)
{
    return (v.x == 0) & (v.y == 0) & (v.z == 0);
}

/* Radiance is a sum of non-negative terms, so overflow only ever gives +inf:
 * clamping it keeps every result finite and brighter never darker (a NaN
 * would need inf * 0, which clamping the factors first rules out). The
 * clamp changes nothing below RT_REAL_MAX. */
RTI_INLINE rt_vec3 rti_saturate(rt_vec3 v)
{
    return rt_vec3_min(v, rt_vec3_splat(RT_REAL_MAX));
}

RTI_INLINE rt_real rti_vec3_max_component(rt_vec3 v)
{
    rt_real m = v.x > v.y ? v.x : v.y;
    return m > v.z ? m : v.z;
}

/* Without && either. */
RTI_INLINE bool rti_vec3_same(rt_vec3 a, rt_vec3 b)
{
    return (a.x == b.x) & (a.y == b.y) & (a.z == b.z);
}

/* ---- the normal a hit is shaded with ----
 *
 * A smooth surface is shaded with its shading normal s, which leans away
 * from its geometric normal g; both are unit and turned against the ray's
 * unit direction d, so g's side is the one the ray came from. Where s
 * leans so far that the ray's mirror direction about it, r, would leave
 * below the surface (r.g < RTI_SHADING_LIFT) or graze it, s is bent: r is
 * lifted to r' = unit(r + (lift - r.g) g), just above the surface, and s
 * becomes the half-vector unit(r' - d), about which the ray mirrors to r'
 * exactly (to rounding). Then the viewer sees the front of s (s.d < 0)
 * wherever it sees the front of the face, so a visible face is never shaded
 * from behind, black, and its mirror ray leaves on the side it came from.
 * This is the correction of Keller et al. 2017 ("The Iray light transport
 * simulation and rendering system", appendix A.3). Where s equals g (every
 * flat surface) nothing changes, to the bit. */
#define RTI_SHADING_LIFT ((rt_real)1 / 64)

RTI_INLINE rt_vec3 rti_shading_normal(rt_vec3 d, rt_vec3 g, rt_vec3 s)
{
    rt_vec3 r = rt_vec3_reflect(d, s), lifted, h;
    rt_real rg = rt_vec3_dot(r, g);
    bool bend = !rti_vec3_same(s, g) & (rg < RTI_SHADING_LIFT);
    lifted = rt_vec3_normalize(rt_vec3_add_scaled(r, g, RTI_SHADING_LIFT - rg));
    h = rt_vec3_normalize(rt_vec3_sub(lifted, d));
    return bend ? h : s;
}

/* ---- the material kinds ---- */

/* Rough: a light's term. The half-vector's cosine nh for the unit normal n
 * (turned against d), the ray's unit direction d and the unit direction l
 * to the light; then the term of a light of radiance le at n.l = ndl, with
 * the specular part spec (ks nh^shininess, or 0). */
RTI_INLINE rt_real rti_rough_half(rt_vec3 n, rt_vec3 d, rt_vec3 l)
{
    return rt_vec3_dot(n, rt_vec3_normalize(rt_vec3_sub(l, d)));
}

RTI_INLINE rt_vec3 rti_rough_term(rt_vec3 kd, rt_vec3 le, rt_real ndl, rt_vec3 spec)
{
    return rt_vec3_mul(le, rti_saturate(rt_vec3_add(rt_vec3_scale(kd, ndl), spec)));
}

/* Reflective: the Fresnel factor per channel at cos_i = -d.n, of a metal
 * of index n + i kappa and reflectance f0 at normal incidence. */
RTI_INLINE rt_vec3 rti_reflective_f(rt_vec3 n, rt_vec3 kappa, rt_vec3 f0, rt_real cos_i, bool exact)
{
    return exact ? rti_fresnel_conductor_rgb(cos_i, n, kappa) : rti_fresnel_schlick_rgb(f0, cos_i);
}

RTI_INLINE rt_vec3 rti_reflective_end(rt_vec3 f, rt_vec3 reflected)
{
    return rti_saturate(rt_vec3_mul(f, reflected));
}

/* Refractive: for the ray of unit direction d at the unit normal n turned
 * against it, arriving from outside or not, into glass of index ior (and
 * reflectance f0 at normal incidence): the refracted direction t, and the
 * reflected share f; under total internal reflection refracts is false and
 * f is 1. */
typedef struct rti_refraction {
    rt_vec3 t;
    rt_real f;
    bool refracts;
} rti_refraction;

RTI_INLINE rti_refraction rti_refractive_f(rt_real ior, rt_real f0, rt_vec3 d, rt_vec3 n, bool outside, bool exact)
{
    rti_refraction r;
    rt_real eta = outside ? 1 / ior : ior;
    rt_real cos_i = -rt_vec3_dot(d, n);
    rt_real fe, fs;
    r.t = rt_vec3_splat(0);
    r.refracts = rt_vec3_refract(d, n, eta, &r.t);
    /* Schlick's cosine is the one on the less dense (outer) side */
    fs = rti_fresnel_schlick(f0, outside ? cos_i : -rt_vec3_dot(r.t, n));
    fe = exact ? rti_fresnel_dielectric(cos_i, eta) : fs;
    r.f = r.refracts ? fe : 1;
    return r;
}

RTI_INLINE rt_vec3 rti_refractive_end(rt_real f, bool refracts, rt_vec3 reflected, rt_vec3 refracted)
{
    rt_vec3 c = rt_vec3_scale(reflected, f);
    return refracts ? rti_saturate(rt_vec3_add_scaled(c, refracted, 1 - f)) : c;
}

RTI_HIDDEN_END

#endif
