/* Validation: the library's one set of rules for the values callers give.
 *
 * The scene API checks everything it is given with these, and when it
 * refuses a value it says why in an rti_refusal: which value (by its
 * scene-file key), which component, and the rule broken. The scene-file
 * parser has no rules of its own: it turns a refusal into a message at the
 * offending token. */
#ifndef RTI_CHECK_INTERNAL_H
#define RTI_CHECK_INTERNAL_H

#include <stddef.h>
#include <stdint.h>
#include "raytrace/status.h"
#include "raytrace/vec3.h"
#include "hidden_internal.h"

RTI_HIDDEN_BEGIN

typedef enum rti_rule {
    RTI_RULE_FINITE,      /* a finite number */
    RTI_RULE_POSITIVE,    /* > 0 */
    RTI_RULE_NONNEGATIVE, /* >= 0 */
    RTI_RULE_RANGE,       /* in [lo, hi] */
    RTI_RULE_NONZERO,     /* a direction: not zero-length */
    RTI_RULE_MATERIAL,    /* the index of a material of the scene */
    RTI_RULE_OPEN_RANGE,  /* in (lo, hi) */
    RTI_RULE_INT_RANGE,   /* an integer in lo..hi */
    RTI_RULE_AT_LEAST,    /* an integer >= lo */
    RTI_RULE_DIFFERENT,   /* differs from the value named by note */
    RTI_RULE_APART,       /* a distance (value) from the value named by note in [lo, hi] */
    RTI_RULE_PARALLEL,    /* not parallel to what note names */
    RTI_RULE_COLLINEAR,   /* not on the line through the points note names */
    RTI_RULE_IMAGE_SIZE   /* width x height within the image limits */
} rti_rule;

typedef struct rti_refusal {
    const char *field; /* the value's scene-file key ("radius", "kd") */
    const char *label; /* how messages name it: the field, or e.g. "image width" */
    int component;     /* 0..2 within a vector; 0 for a number */
    bool vector;       /* the value is a vector ("in every component") */
    rti_rule rule;
    rt_real lo, hi;    /* the rule's limits */
    rt_real value;     /* RTI_RULE_APART: the distance found */
    const char *note;  /* said after the rule, or "" */
} rti_refusal;

/* Describes a refusal in *why (if not NULL) and returns false. */
bool rti_refuse(rti_refusal *why, const char *field, int component, bool vector, rti_rule rule, rt_real lo,
                rt_real hi, const char *note);

/* Each check returns true if the value passes; otherwise it describes the
 * first failing component in *why (which may be NULL) and returns false. */
bool rti_check_finite(rt_vec3 v, const char *field, rti_refusal *why);
bool rti_check_positive(rt_real x, const char *field, rti_refusal *why);
bool rti_check_nonnegative(rt_real x, const char *field, rti_refusal *why);
bool rti_check_range(rt_real x, rt_real lo, rt_real hi, const char *field, rti_refusal *why);
bool rti_check_each_nonnegative(rt_vec3 v, const char *field, rti_refusal *why);
bool rti_check_each_positive(rt_vec3 v, const char *field, rti_refusal *why);
bool rti_check_each_range(rt_vec3 v, rt_real lo, rt_real hi, const char *field, const char *note,
                          rti_refusal *why);

/* A direction: finite and not zero-length. */
bool rti_check_direction(rt_vec3 v, const char *field, rti_refusal *why);

/* A material index below count. */
bool rti_check_material(uint32_t material, size_t count, rti_refusal *why);

/* v / |v| for any non-zero finite v: dividing by the largest component
 * first keeps tiny and huge vectors from underflowing or overflowing. */
rt_vec3 rti_unit(rt_vec3 v);

/* A direction as the scene stores it: rti_unit, normalised once more (the
 * bits every stored direction has had, which renders depend on). */
rt_vec3 rti_direction(rt_vec3 v);

/* True if v is finite and of unit length to within rounding. */
bool rti_is_unit(rt_vec3 v);

RTI_HIDDEN_END

#endif
