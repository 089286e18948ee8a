/* PLY files read into an rt_mesh: ASCII, binary little-endian and binary
 * big-endian, whatever the host's byte order.
 *
 * The header names the elements in the order their data follows, each
 * with its properties. Read: vertex (x, y, z, and nx, ny, nz, its normal,
 * where all three are given; any other property skipped) and face (a list
 * called vertex_indices or vertex_index, of any count: polygons, split by
 * rti_mesh_add_polygon, with the normals of their vertices);
 * every other element and property is read past. The vertex element must
 * come before the face element. Errors name the header's or the ASCII
 * body's line and column, or the byte offset in a binary body. */
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "mesh_internal.h"
#include "text_internal.h"

#define MAX_PROPERTIES 32
#define MAX_ELEMENTS 16

typedef enum type { T_NONE, T_I8, T_U8, T_I16, T_U16, T_I32, T_U32, T_F32, T_F64 } type;

static const struct {
    const char *name;
    type t;
} type_names[] = {{"char", T_I8},    {"int8", T_I8},    {"uchar", T_U8},   {"uint8", T_U8},   {"short", T_I16},
                  {"int16", T_I16},  {"ushort", T_U16}, {"uint16", T_U16}, {"int", T_I32},    {"int32", T_I32},
                  {"uint", T_U32},   {"uint32", T_U32}, {"float", T_F32},  {"float32", T_F32}, {"double", T_F64},
                  {"float64", T_F64}};

static size_t type_size(type t)
{
    return t == T_I8 || t == T_U8 ? 1 : t == T_I16 || t == T_U16 ? 2 : t == T_F64 ? 8 : 4;
}

typedef struct property {
    char name[32];
    type t, count_t; /* count_t: T_NONE unless a list */
} property;

typedef struct element {
    char name[32];
    size_t count;
    property p[MAX_PROPERTIES];
    int n;
    int x, y, z, nx, ny, nz, indices; /* property positions, -1 if absent */
} element;

typedef enum format { ASCII, LITTLE, BIG } format;

typedef struct reader {
    const unsigned char *data, *cur, *end, *line_start;
    int line;
    format fmt;
    rt_error *err;
    rt_mesh *m;
    element e[MAX_ELEMENTS];
    int n_elements;
} reader;

static int column_of(const reader *r, const unsigned char *c)
{
    size_t col = (size_t)(c - r->line_start) + 1;
    return col > INT_MAX ? INT_MAX : (int)col;
}

/* An error at the current place: line and column in text, the byte offset
 * in a binary body. */
static rt_status fail(reader *r, const unsigned char *at, const char *fmt, const char *a)
{
    char msg[200];
    snprintf(msg, sizeof msg, fmt, a);
    if (r->line > 0)
        return rti_error_at(r->err, r->line, column_of(r, at), RT_ERR_PARSE, "%s", msg);
    return rti_error_at(r->err, 0, 0, RT_ERR_PARSE, "at byte %lu: %s", (unsigned long)(at - r->data), msg);
}

/* ---- text: the header, and an ASCII body ---- */

/* The next token on the current line (false at its end). */
static bool token(reader *r, const unsigned char **s, size_t *len)
{
    while (r->cur < r->end && rti_is_blank(*r->cur))
        r->cur++;
    if (r->cur == r->end || *r->cur == '\n')
        return false;
    *s = r->cur;
    while (r->cur < r->end && !rti_is_blank(*r->cur) && *r->cur != '\n')
        r->cur++;
    *len = (size_t)(r->cur - *s);
    return true;
}

static void next_line(reader *r)
{
    while (r->cur < r->end && *r->cur != '\n')
        r->cur++;
    if (r->cur < r->end)
        r->cur++;
    r->line++;
    r->line_start = r->cur;
}

static bool is(const unsigned char *s, size_t len, const char *word)
{
    return len == strlen(word) && memcmp(s, word, len) == 0;
}

static type type_of(const unsigned char *s, size_t len)
{
    size_t i;
    for (i = 0; i < sizeof type_names / sizeof type_names[0]; i++)
        if (is(s, len, type_names[i].name))
            return type_names[i].t;
    return T_NONE;
}

/* A decimal count for an element, below 2^32 - 1. */
static bool count_of(const unsigned char *s, size_t len, size_t *out)
{
    size_t i, v = 0;
    if (len == 0 || len > 10)
        return false;
    for (i = 0; i < len; i++) {
        if (!rti_is_digit(s[i]))
            return false;
        v = v * 10 + (size_t)(s[i] - '0');
    }
    *out = v;
    return v < (size_t)UINT32_MAX;
}

static rt_status header_property(reader *r, const unsigned char *kw)
{
    element *el;
    property *p;
    const unsigned char *s;
    size_t len;
    if (r->n_elements == 0)
        return fail(r, kw, "a property before any element%s", "");
    el = &r->e[r->n_elements - 1];
    if (el->n == MAX_PROPERTIES)
        return fail(r, kw, "more than 32 properties in one element%s", "");
    p = &el->p[el->n];
    p->count_t = T_NONE;
    if (!token(r, &s, &len))
        return fail(r, r->cur, "expected a property type%s", "");
    if (is(s, len, "list")) {
        if (!token(r, &s, &len) || (p->count_t = type_of(s, len)) == T_NONE || p->count_t == T_F32 ||
            p->count_t == T_F64)
            return fail(r, s, "expected an integer type for a list's count%s", "");
        if (!token(r, &s, &len))
            return fail(r, r->cur, "expected the list's value type%s", "");
    }
    if ((p->t = type_of(s, len)) == T_NONE)
        return fail(r, s, "unknown property type (expected char, uchar, short, ushort, int, uint, float, double%s)",
                    "");
    if (!token(r, &s, &len) || len >= sizeof p->name)
        return fail(r, r->cur, "expected a property name (at most 31 bytes)%s", "");
    memcpy(p->name, s, len);
    p->name[len] = '\0';
    if (token(r, &s, &len))
        return fail(r, s, "unexpected text after the property name%s", "");
    if (p->count_t == T_NONE) {
        if (strcmp(p->name, "x") == 0)
            el->x = el->n;
        if (strcmp(p->name, "y") == 0)
            el->y = el->n;
        if (strcmp(p->name, "z") == 0)
            el->z = el->n;
        if (strcmp(p->name, "nx") == 0)
            el->nx = el->n;
        if (strcmp(p->name, "ny") == 0)
            el->ny = el->n;
        if (strcmp(p->name, "nz") == 0)
            el->nz = el->n;
    }
    if (p->count_t != T_NONE && (strcmp(p->name, "vertex_indices") == 0 || strcmp(p->name, "vertex_index") == 0))
        el->indices = el->n;
    el->n++;
    return RT_OK;
}

static rt_status header(reader *r)
{
    const unsigned char *s, *kw;
    size_t len;
    bool have_format = false;
    if (!token(r, &s, &len) || !is(s, len, "ply"))
        return fail(r, r->line_start, "not a PLY file: it must start with 'ply'%s", "");
    next_line(r);
    for (;;) {
        if (r->cur == r->end)
            return fail(r, r->cur, "no end_header: the header never ends%s", "");
        if (!token(r, &kw, &len)) {
            next_line(r);
            continue;
        }
        if (is(kw, len, "end_header"))
            break;
        if (is(kw, len, "comment") || is(kw, len, "obj_info")) {
            next_line(r);
            continue;
        }
        if (is(kw, len, "format")) {
            if (!token(r, &s, &len))
                return fail(r, r->cur, "expected ascii, binary_little_endian or binary_big_endian%s", "");
            if (is(s, len, "ascii"))
                r->fmt = ASCII;
            else if (is(s, len, "binary_little_endian"))
                r->fmt = LITTLE;
            else if (is(s, len, "binary_big_endian"))
                r->fmt = BIG;
            else
                return fail(r, s, "expected ascii, binary_little_endian or binary_big_endian%s", "");
            if (!token(r, &s, &len))
                return fail(r, r->cur, "expected the format version 1.0%s", "");
            if (!is(s, len, "1.0"))
                return fail(r, s, "expected the format version 1.0%s", "");
            have_format = true;
        } else if (is(kw, len, "element")) {
            element *el;
            if (r->n_elements == MAX_ELEMENTS)
                return fail(r, kw, "more than 16 elements%s", "");
            el = &r->e[r->n_elements++];
            memset(el, 0, sizeof *el);
            el->x = el->y = el->z = el->nx = el->ny = el->nz = el->indices = -1;
            if (!token(r, &s, &len) || len >= sizeof el->name)
                return fail(r, r->cur, "expected an element name (at most 31 bytes)%s", "");
            memcpy(el->name, s, len);
            if (!token(r, &s, &len) || !count_of(s, len, &el->count))
                return fail(r, len ? s : r->cur, "expected the element's count (a decimal below 2^32 - 1)%s", "");
        } else if (is(kw, len, "property")) {
            rt_status st = header_property(r, kw);
            if (st != RT_OK)
                return st;
        } else
            return fail(r, kw, "unknown header line (expected format, element, property, comment or end_header)%s",
                        "");
        if (token(r, &s, &len))
            return fail(r, s, "unexpected text at the end of the header line%s", "");
        next_line(r);
    }
    if (!have_format)
        return fail(r, kw, "end_header before any format line%s", "");
    next_line(r);
    return RT_OK;
}

/* ---- values ---- */

/* An ASCII body's integer of type t, s[0..len): a sign and decimal digits
 * (read exactly, not through rt_real, which may be float), within the
 * type's range. */
static rt_status ascii_integer(reader *r, const unsigned char *s, size_t len, type t, double *v)
{
    static const double lo[] = {0, -128, 0, -32768, 0, -2147483648.0, 0};
    static const double hi[] = {0, 127, 255, 32767, 65535, 2147483647.0, 4294967295.0};
    size_t i = s[0] == '-' || s[0] == '+' ? 1 : 0;
    double x = 0;
    if (i == len || rti_skip_digits((const char *)s, i, len, false) != len)
        return fail(r, s, "expected an integer%s", "");
    for (; i < len; i++)
        x = x > hi[T_U32] ? x : x * 10 + (s[i] - '0'); /* exact below 2^53; past 2^32 only "too large" matters */
    x = s[0] == '-' ? -x : x;
    if (x < lo[t] || x > hi[t])
        return fail(r, s, "an integer beyond the range of its type%s", "");
    *v = x;
    return RT_OK;
}

/* The next value of type t into *v: a token of an ASCII body (a finite
 * number), or bytes (a binary float may be an infinity or a NaN, which is
 * an error only where the value is used); *at: where it starts. */
static rt_status value(reader *r, type t, double *v, const unsigned char **at_out)
{
    const unsigned char *at = r->cur;
    *at_out = at;
    if (r->fmt == ASCII) {
        const unsigned char *s;
        size_t len;
        rt_real x;
        while (r->cur < r->end && (rti_is_blank(*r->cur) || *r->cur == '\n')) {
            if (*r->cur == '\n') {
                r->cur++;
                r->line++;
                r->line_start = r->cur;
            } else
                r->cur++;
        }
        if (!token(r, &s, &len))
            return fail(r, r->cur, "the data ends early: expected a number%s", "");
        *at_out = s;
        if (t != T_F32 && t != T_F64)
            return ascii_integer(r, s, len, t, v);
        if (rti_number_scan((const char *)s, len, &x) != RTI_NUMBER_OK)
            return fail(r, s, "expected a finite number%s", "");
        *v = (double)x;
        return RT_OK;
    } else {
        size_t n = type_size(t), i;
        unsigned char b[8];
        uint64_t u = 0;
        if ((size_t)(r->end - r->cur) < n)
            return fail(r, at, "the data ends early%s", "");
        for (i = 0; i < n; i++)
            b[i] = r->cur[r->fmt == LITTLE ? i : n - 1 - i];
        r->cur += n;
        for (i = n; i-- > 0;)
            u = u << 8 | b[i];
        switch (t) {
        /* two's complement by arithmetic, whatever the host's */
        case T_I8: *v = (u & 0x80u) ? (double)u - 256.0 : (double)u; break;
        case T_I16: *v = (u & 0x8000u) ? (double)u - 65536.0 : (double)u; break;
        case T_I32: *v = (u & 0x80000000u) ? (double)u - 4294967296.0 : (double)u; break;
        case T_U8: case T_U16: case T_U32: *v = (double)u; break;
        case T_F32: {
            uint32_t w = (uint32_t)u;
            float f;
            memcpy(&f, &w, sizeof f);
            *v = f;
            break;
        }
        default: {
            double d;
            memcpy(&d, &u, sizeof d);
            *v = d;
            break;
        }
        }
        return RT_OK; /* perhaps not finite: the values used are checked */
    }
}

/* ---- the body ---- */

/* One item of element el; normals: the vertex element has nx, ny and nz. */
static rt_status item(reader *r, const element *el, bool vertex, bool face, bool normals)
{
    double xyz[3] = {0, 0, 0}, n[3] = {0, 0, 0};
    int k;
    rt_status st;
    for (k = 0; k < el->n; k++) {
        const property *p = &el->p[k];
        const unsigned char *at, *vat;
        uint32_t *corners = NULL;
        double v = 0, count = 0;
        size_t i;
        if (p->count_t == T_NONE) {
            if ((st = value(r, p->t, &v, &at)) != RT_OK)
                return st;
            if (vertex && (k == el->x || k == el->y || k == el->z)) {
                if (!(fabs(v) <= (double)RT_REAL_MAX))
                    return fail(r, at, "a coordinate that is not finite or beyond the largest rt_real%s", "");
                xyz[k == el->x ? 0 : k == el->y ? 1 : 2] = v;
            }
            /* a normal that is not finite (some scanners write NaN) leaves
             * the faces at its vertex flat (rt_scene_add_mesh) */
            if (vertex && (k == el->nx || k == el->ny || k == el->nz))
                n[k == el->nx ? 0 : k == el->ny ? 1 : 2] = v;
            continue;
        }
        if ((st = value(r, p->count_t, &count, &at)) != RT_OK)
            return st;
        if (count < 0)
            return fail(r, at, "a negative list count%s", "");
        if (face && k == el->indices && count < 3)
            return fail(r, at, "a face needs at least 3 corners%s", "");
        for (i = 0; i < (size_t)count; i++) {
            if ((st = value(r, p->t, &v, &vat)) != RT_OK)
                return st;
            if (!(face && k == el->indices))
                continue;
            if (p->t == T_F32 || p->t == T_F64)
                return fail(r, vat, "vertex indices must be integers%s", "");
            if (v < 0 || v >= (double)r->m->n_vertices)
                return fail(r, vat, "vertex index out of range (counting from 0)%s", "");
            if ((corners = rti_mesh_corners(r->m, i + 1)) == NULL)
                return rti_out_of_memory(r->err);
            corners[i] = (uint32_t)v;
        }
        if (face && k == el->indices) {
            st = rti_mesh_add_polygon(r->m, corners, normals ? corners : NULL, (size_t)count, UINT32_MAX);
            if (st == RT_ERR_NO_MEMORY)
                return rti_out_of_memory(r->err);
            if (st != RT_OK)
                return fail(r, at, "too many faces%s", "");
        }
    }
    if (vertex) {
        st = rti_mesh_add_vertex(r->m, rt_vec3_make((rt_real)xyz[0], (rt_real)xyz[1], (rt_real)xyz[2]));
        if (st == RT_OK && normals)
            st = rti_mesh_add_normal(r->m, rt_vec3_make((rt_real)n[0], (rt_real)n[1], (rt_real)n[2]));
        if (st == RT_ERR_NO_MEMORY)
            return rti_out_of_memory(r->err);
        if (st != RT_OK)
            return fail(r, r->cur, "too many vertices%s", "");
    }
    return RT_OK;
}

static rt_status body(reader *r)
{
    int i;
    bool seen_vertex = false, normals = false;
    if (r->fmt != ASCII)
        r->line = 0; /* binary: byte offsets */
    for (i = 0; i < r->n_elements; i++) {
        const element *el = &r->e[i];
        bool vertex = strcmp(el->name, "vertex") == 0, face = strcmp(el->name, "face") == 0;
        size_t j;
        rt_status st;
        if (vertex && (el->x < 0 || el->y < 0 || el->z < 0))
            return rti_error_at(r->err, 0, 0, RT_ERR_PARSE, "the vertex element needs x, y and z properties");
        if (face && el->indices < 0)
            return rti_error_at(r->err, 0, 0, RT_ERR_PARSE,
                                "the face element needs a list property vertex_indices (or vertex_index)");
        if (face && !seen_vertex)
            return rti_error_at(r->err, 0, 0, RT_ERR_PARSE, "the face element must come after the vertex element");
        seen_vertex |= vertex;
        if (vertex)
            normals = el->nx >= 0 && el->ny >= 0 && el->nz >= 0;
        /* an element without properties holds no data, whatever its count
         * (up to 2^32 - 2 items of nothing would be read one by one) */
        if (el->n == 0)
            continue;
        for (j = 0; j < el->count; j++)
            if ((st = item(r, el, vertex, face, normals && (vertex || r->m->n_normals == r->m->n_vertices))) != RT_OK)
                return st;
    }
    return RT_OK;
}

static rt_status read_ply(const char *data, size_t size, rt_mesh *m, rt_error *err)
{
    reader r;
    rt_status st;
    memset(&r, 0, sizeof r);
    r.data = r.cur = r.line_start = (const unsigned char *)data;
    r.end = r.data + size;
    r.line = 1;
    r.err = err;
    r.m = m;
    st = header(&r);
    return st == RT_OK ? body(&r) : st;
}

rt_status rt_mesh_parse_ply(const char *data, size_t size, const char *name, const rt_allocator *alloc,
                            rt_mesh *out, rt_error *err)
{
    return rti_mesh_read(data, size, name, alloc, out, err, read_ply);
}
