/* The rules values must follow (check_internal.h). */
#include "check_internal.h"

static rt_real component(rt_vec3 v, int k)
{
    return k == 0 ? v.x : k == 1 ? v.y : v.z;
}

bool rti_refuse(rti_refusal *why, const char *field, int k, bool vector, rti_rule rule, rt_real lo, rt_real hi,
                const char *note)
{
    if (why) {
        why->field = field;
        why->label = field;
        why->value = 0;
        why->component = k;
        why->vector = vector;
        why->rule = rule;
        why->lo = lo;
        why->hi = hi;
        why->note = note;
    }
    return false;
}

bool rti_check_finite(rt_vec3 v, const char *field, rti_refusal *why)
{
    int k;
    for (k = 0; k < 3; k++)
        if (!rt_real_is_finite(component(v, k)))
            return rti_refuse(why, field, k, true, RTI_RULE_FINITE, 0, 0, "");
    return true;
}

bool rti_check_positive(rt_real x, const char *field, rti_refusal *why)
{
    if (!rt_real_is_finite(x))
        return rti_refuse(why, field, 0, false, RTI_RULE_FINITE, 0, 0, "");
    return x > 0 || rti_refuse(why, field, 0, false, RTI_RULE_POSITIVE, 0, 0, "");
}

bool rti_check_nonnegative(rt_real x, const char *field, rti_refusal *why)
{
    if (!rt_real_is_finite(x))
        return rti_refuse(why, field, 0, false, RTI_RULE_FINITE, 0, 0, "");
    return x >= 0 || rti_refuse(why, field, 0, false, RTI_RULE_NONNEGATIVE, 0, 0, "");
}

bool rti_check_range(rt_real x, rt_real lo, rt_real hi, const char *field, rti_refusal *why)
{
    return (x >= lo && x <= hi) || rti_refuse(why, field, 0, false, RTI_RULE_RANGE, lo, hi, "");
}

/* Every component >= 0, or > 0 if strict. */
static bool each_signed(rt_vec3 v, bool strict, const char *field, rti_refusal *why)
{
    int k;
    if (!rti_check_finite(v, field, why))
        return false;
    for (k = 0; k < 3; k++) {
        rt_real c = component(v, k);
        if (strict ? !(c > 0) : !(c >= 0))
            return rti_refuse(why, field, k, true, strict ? RTI_RULE_POSITIVE : RTI_RULE_NONNEGATIVE, 0, 0, "");
    }
    return true;
}

bool rti_check_each_nonnegative(rt_vec3 v, const char *field, rti_refusal *why)
{
    return each_signed(v, false, field, why);
}

bool rti_check_each_positive(rt_vec3 v, const char *field, rti_refusal *why)
{
    return each_signed(v, true, field, why);
}

bool rti_check_each_range(rt_vec3 v, rt_real lo, rt_real hi, const char *field, const char *note,
                          rti_refusal *why)
{
    int k;
    for (k = 0; k < 3; k++) {
        rt_real c = component(v, k);
        if (!(c >= lo && c <= hi))
            return rti_refuse(why, field, k, true, RTI_RULE_RANGE, lo, hi, note);
    }
    return true;
}

bool rti_check_direction(rt_vec3 v, const char *field, rti_refusal *why)
{
    if (!rti_check_finite(v, field, why))
        return false;
    return rt_vec3_max_abs(v) > 0 || rti_refuse(why, field, 0, true, RTI_RULE_NONZERO, 0, 0, "");
}

bool rti_check_material(uint32_t material, size_t count, rti_refusal *why)
{
    return material < count || rti_refuse(why, "material", 0, false, RTI_RULE_MATERIAL, 0, 0, "");
}

rt_vec3 rti_unit(rt_vec3 v)
{
    rt_real m = rt_vec3_max_abs(v);
    return rt_vec3_normalize(rt_vec3_make(v.x / m, v.y / m, v.z / m));
}

rt_vec3 rti_direction(rt_vec3 v)
{
    return rt_vec3_normalize(rti_unit(v));
}

bool rti_is_unit(rt_vec3 v)
{
    return rt_vec3_is_finite(v) && rt_real_fabs(rt_vec3_length(v) - 1) <= 8 * RT_REAL_EPSILON;
}
