/* The material kinds as the scene and its file see them: the checks that
 * say why a material is refused, and each kind's scene-file keys. */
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

/* True if the material passes rt_material_check; else false and why. */
bool rti_material_valid(const rt_material *m, rti_refusal *why);

RTI_HIDDEN_END

#endif
