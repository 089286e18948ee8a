/* A scene-file statement as its keys describe it: what the parser reads for
 * each key, and the values it read. A shape kind gives its statement this
 * way (its keyword is the kind's name), so the parser needs no code of its
 * own for any kind. */
#ifndef RTI_STATEMENT_INTERNAL_H
#define RTI_STATEMENT_INTERNAL_H

#include <stddef.h>
#include <stdint.h>
#include "raytrace/vec3.h"

typedef struct rti_token {
    const char *s;
    size_t len;
    int column;
} rti_token;

typedef enum rti_value_kind {
    RTI_VALUE_VEC3, /* three numbers */
    RTI_VALUE_IOR,  /* one or three numbers */
    RTI_VALUE_REAL, /* one number */
    RTI_VALUE_INT,  /* a decimal integer */
    RTI_VALUE_NAME, /* a material name */
    RTI_VALUE_WORD, /* one of key->words */
    RTI_VALUE_PATH, /* a file name: one token, or "..." with spaces (no quote inside) */
    RTI_VALUE_ROTATION, /* an axis (three numbers) and an angle in degrees */
    RTI_VALUE_FLAG      /* the key alone */
} rti_value_kind;

typedef struct rti_key {
    const char *name;
    rti_value_kind kind;
    bool required;
    const char *const *words; /* RTI_VALUE_WORD: the choices, NULL-terminated */
} rti_key;

typedef struct rti_value {
    long i;           /* RTI_VALUE_INT: the integer, saturated; RTI_VALUE_WORD: its index */
    rti_token key;    /* the key as written */
    rt_vec3 v;        /* numbers; a single one is in v.x (and copied to y, z) */
    rt_real w;        /* RTI_VALUE_ROTATION: the angle */
    rti_token tok[3]; /* the value's tokens; RTI_VALUE_PATH: tok[0] is the name, unquoted */
    uint32_t id;      /* RTI_VALUE_NAME: the material's index (UINT32_MAX if undefined) */
    bool set;
} rti_value;

/* The most keys a statement has (each table is checked against it where
 * it is defined). */
#define RTI_KEYS_MAX 8

#endif
