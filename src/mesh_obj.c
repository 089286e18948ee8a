/* Wavefront OBJ files read into an rt_mesh: a hand-written tokenizer over
 * a byte buffer, one statement a line.
 *
 * Read: v (x y z, then up to four more numbers, w or a colour, ignored),
 * vn (a normal), vt (counted, so faces may name them; not used), f with
 * v, v/t, v//n or v/t/n corners (indices from 1, negative ones counting
 * back from the last defined; polygons of any size, split into faces by
 * rti_mesh_add_polygon; a face takes normals where every corner names
 * one), usemtl NAME (the material group of the
 * faces that follow). Skipped: o, g, s, l, p, mtllib (noted in
 * ignored_line: materials come from the scene), comments from # to the
 * end of the line. A line ending in a backslash continues on the next; CR
 * is white space, so CRLF files read the same; the last line needs no
 * newline. Anything else is an error at its line and column. */
#include <limits.h>
#include <stdio.h>
#include <string.h>
#include "mesh_internal.h"
#include "text_internal.h"
#include "raytrace/scene_file.h"

#define QUOTE_BYTES 64

typedef struct token {
    const char *s;
    size_t len;
    int line, column;
} token;

typedef struct reader {
    const char *cur, *end, *line_start;
    int line;
    rt_error *err;
    rt_mesh *m;
    size_t n_texcoords;
    uint32_t group; /* of the faces that follow; UINT32_MAX: none */
} reader;

static int column_of(const reader *r, const char *c)
{
    size_t col = (size_t)(c - r->line_start) + 1;
    return col > INT_MAX ? INT_MAX : (int)col;
}

/* A backslash that ends its physical line: the statement goes on. */
static bool continuation(const reader *r, const char *c)
{
    if (c >= r->end || *c != '\\')
        return false;
    c++;
    while (c < r->end && *c == '\r')
        c++;
    return c < r->end && *c == '\n';
}

static void skip_continuation(reader *r)
{
    while (*r->cur != '\n')
        r->cur++;
    r->cur++;
    r->line++;
    r->line_start = r->cur;
}

/* The next token of the statement; false at its end (a newline, the end of
 * the text, or a comment). */
static bool next_token(reader *r, token *t)
{
    for (;;) {
        while (r->cur < r->end && rti_is_blank((unsigned char)*r->cur))
            r->cur++;
        if (!continuation(r, r->cur))
            break;
        skip_continuation(r);
    }
    if (r->cur == r->end || *r->cur == '\n' || *r->cur == '#')
        return false;
    t->s = r->cur;
    t->line = r->line;
    t->column = column_of(r, r->cur);
    while (r->cur < r->end && !rti_is_blank((unsigned char)*r->cur) && *r->cur != '\n' && *r->cur != '#' &&
           !continuation(r, r->cur))
        r->cur++;
    t->len = (size_t)(r->cur - t->s);
    return true;
}

/* Past the end of the statement: its comment and newline. */
static void end_statement(reader *r)
{
    token t;
    while (next_token(r, &t))
        ;
    while (r->cur < r->end && *r->cur != '\n')
        r->cur++;
    if (r->cur < r->end) {
        r->cur++;
        r->line++;
        r->line_start = r->cur;
    }
}

static const char *quote(const token *t, char *buf)
{
    char inner[QUOTE_BYTES];
    rt_text_escape(t->s, t->len, inner, sizeof inner);
    snprintf(buf, QUOTE_BYTES + 3, "'%s'", inner);
    return buf;
}

static rt_status fail(reader *r, const token *t, const char *fmt, const char *a, const char *b)
{
    return rti_error_at(r->err, t->line, t->column, RT_ERR_PARSE, fmt, a, b);
}

static rt_status fail_here(reader *r, const char *fmt, const char *a)
{
    return rti_error_at(r->err, r->line, column_of(r, r->cur), RT_ERR_PARSE, fmt, a);
}

static rt_status number(reader *r, const token *t, const char *what, rt_real *out)
{
    char q[QUOTE_BYTES + 3];
    switch (rti_number_scan(t->s, t->len, out)) {
    case RTI_NUMBER_OK:
        return RT_OK;
    case RTI_NUMBER_NONFINITE:
        return fail(r, t, "non-finite number %s in '%s'", quote(t, q), what);
    case RTI_NUMBER_RANGE:
        return fail(r, t, "number %s in '%s' is out of range", quote(t, q), what);
    default:
        return fail(r, t, "expected a number in '%s', found %s", what, quote(t, q));
    }
}

/* v, vn and vt: at least lo numbers, at most hi; the first three (or
 * fewer) into v. */
static rt_status numbers(reader *r, const char *what, int lo, int hi, rt_vec3 *v)
{
    rt_real x[3] = {0, 0, 0};
    token t;
    int n = 0;
    rt_status st;
    while (next_token(r, &t)) {
        char q[QUOTE_BYTES + 3];
        rt_real y;
        if (n == hi)
            return fail(r, &t, "unexpected %s after the numbers of '%s'", quote(&t, q), what);
        st = number(r, &t, what, &y);
        if (st != RT_OK)
            return st;
        if (n < 3)
            x[n] = y;
        n++;
    }
    if (n < lo) {
        char lo_text[16];
        snprintf(lo_text, sizeof lo_text, "%d", lo);
        return fail_here(r, n ? "too few numbers in this statement: it needs %s" : "expected %s numbers", lo_text);
    }
    *v = rt_vec3_make(x[0], x[1], x[2]);
    return RT_OK;
}

/* One index of a corner, s[0..len) of token t, into 0 .. count - 1. */
static rt_status corner_index(reader *r, const token *t, const char *s, size_t len, size_t count, const char *what,
                              uint32_t *out)
{
    char q[QUOTE_BYTES + 3], n_text[32];
    size_t i = s[0] == '-' || s[0] == '+' ? 1 : 0, v = 0;
    token at = *t;
    at.column += (int)(s - t->s);
    at.s = s;
    at.len = len;
    if (i == len || rti_skip_digits(s, i, len, false) != len)
        return fail(r, &at, "expected a %s index, found %s", what, quote(&at, q));
    for (; i < len; i++)
        v = v > (size_t)UINT32_MAX ? v : v * 10 + (size_t)(s[i] - '0');
    snprintf(n_text, sizeof n_text, "%lu", (unsigned long)count);
    if (v == 0)
        return fail(r, &at, "%s index 0: OBJ indices start at 1 (or count back from -1)%s", what, "");
    if (v > count)
        return fail(r, &at, "%s index out of range: only %s defined so far", what, n_text);
    *out = (uint32_t)(s[0] == '-' ? count - v : v - 1);
    return RT_OK;
}

/* A corner v, v/t, v//n or v/t/n: its vertex into *v, its normal into *n
 * (UINT32_MAX if it names none). */
static rt_status corner(reader *r, const token *t, uint32_t *v, uint32_t *n)
{
    const char *s = t->s, *end = t->s + t->len, *slash = memchr(s, '/', t->len);
    uint32_t ignored;
    rt_status st = corner_index(r, t, s, (size_t)((slash ? slash : end) - s), r->m->n_vertices, "vertex", v);
    *n = UINT32_MAX;
    if (st != RT_OK || !slash)
        return st;
    s = slash + 1;
    slash = memchr(s, '/', (size_t)(end - s));
    if (s < (slash ? slash : end))
        st = corner_index(r, t, s, (size_t)((slash ? slash : end) - s), r->n_texcoords, "texture", &ignored);
    if (st != RT_OK || !slash)
        return st;
    s = slash + 1;
    if (s == end || memchr(s, '/', (size_t)(end - s))) {
        char q[QUOTE_BYTES + 3];
        return fail(r, t, "malformed corner %s: expected v, v/t, v//n or v/t/n%s", quote(t, q), "");
    }
    return corner_index(r, t, s, (size_t)(end - s), r->m->n_normals, "normal", n);
}

/* The corners are read as pairs (vertex, normal) into the scratch, then
 * laid out as rti_mesh_add_polygon takes them: the n vertices, then from
 * 2n the n normals, or none unless every corner names one. */
static rt_status face(reader *r, const token *kw)
{
    size_t n = 0, i;
    token t;
    rt_status st;
    uint32_t *corners = NULL;
    bool normals = true;
    while (next_token(r, &t)) {
        if ((corners = rti_mesh_corners(r->m, 3 * (n + 1))) == NULL)
            return rti_out_of_memory(r->err);
        st = corner(r, &t, &corners[2 * n], &corners[2 * n + 1]);
        if (st != RT_OK)
            return st;
        normals &= corners[2 * n + 1] != UINT32_MAX;
        n++;
    }
    if (n < 3) {
        char n_text[16];
        snprintf(n_text, sizeof n_text, "%lu", (unsigned long)n);
        return fail(r, kw, "a face needs at least 3 corners, found %s%s", n_text, "");
    }
    for (i = 0; i < n; i++)
        corners[2 * n + i] = corners[2 * i + 1];
    for (i = 0; i < n; i++)
        corners[i] = corners[2 * i];
    st = rti_mesh_add_polygon(r->m, corners, normals ? corners + 2 * n : NULL, n, r->group);
    if (st == RT_ERR_NO_MEMORY)
        return rti_out_of_memory(r->err);
    if (st != RT_OK)
        return fail(r, kw, "too many faces (at most %s)%s", "4294967294", "");
    return RT_OK;
}

static rt_status usemtl(reader *r, const token *kw)
{
    token name, extra;
    char q[QUOTE_BYTES + 3];
    rt_status st;
    if (!next_token(r, &name))
        return fail(r, kw, "expected a material name after '%s'%s", "usemtl", "");
    if (next_token(r, &extra))
        return fail(r, &extra, "unexpected %s after the material name of '%s'", quote(&extra, q), "usemtl");
    st = rti_mesh_group(r->m, name.s, name.len, &r->group);
    if (st == RT_ERR_NO_MEMORY)
        return rti_out_of_memory(r->err);
    return st == RT_OK ? RT_OK : fail(r, &name, "too many material groups%s%s", "", "");
}

static bool is(const token *t, const char *word)
{
    return t->len == strlen(word) && memcmp(t->s, word, t->len) == 0;
}

/* v or vn (kw, named name): 3 to most numbers, the first three added by
 * add to the mesh's `what`. */
static rt_status point(reader *r, const token *kw, const char *name, int most, rt_status (*add)(rt_mesh *, rt_vec3),
                       const char *what)
{
    rt_vec3 v = rt_vec3_make(0, 0, 0);
    rt_status st;
    if ((st = numbers(r, name, 3, most, &v)) != RT_OK)
        return st;
    st = add(r->m, v);
    if (st == RT_ERR_NO_MEMORY)
        return rti_out_of_memory(r->err);
    return st == RT_OK ? RT_OK : fail(r, kw, "too many %s (at most 4294967294)%s", what, "");
}

static rt_status statement(reader *r)
{
    static const char *const skipped[] = {"o", "g", "s", "l", "p", "mtllib", NULL};
    token kw;
    rt_vec3 v = rt_vec3_make(0, 0, 0);
    size_t i;
    char q[QUOTE_BYTES + 3];
    if (!next_token(r, &kw))
        return RT_OK;
    if (is(&kw, "v"))
        return point(r, &kw, "v", 7, rti_mesh_add_vertex, "vertices");
    if (is(&kw, "vn"))
        return point(r, &kw, "vn", 3, rti_mesh_add_normal, "normals");
    if (is(&kw, "vt")) {
        r->n_texcoords++;
        return numbers(r, "vt", 1, 3, &v);
    }
    if (is(&kw, "f"))
        return face(r, &kw);
    if (is(&kw, "usemtl"))
        return usemtl(r, &kw);
    for (i = 0; skipped[i]; i++)
        if (is(&kw, skipped[i])) {
            if (is(&kw, "mtllib") && !r->m->ignored_line)
                r->m->ignored_line = kw.line;
            return RT_OK;
        }
    return fail(r, &kw, "unknown OBJ statement %s (expected v, vn, vt, f, usemtl, o, g, s, l, p or mtllib)%s",
                quote(&kw, q), "");
}

static rt_status read_obj(const char *data, size_t size, rt_mesh *m, rt_error *err)
{
    reader r;
    rt_status st = RT_OK;
    memset(&r, 0, sizeof r);
    r.cur = r.line_start = data;
    r.end = data + size;
    r.line = 1;
    r.err = err;
    r.m = m;
    r.group = UINT32_MAX;
    while (st == RT_OK && r.cur < r.end) {
        st = statement(&r);
        if (st == RT_OK)
            end_statement(&r);
    }
    return st;
}

rt_status rt_mesh_parse_obj(const char *data, size_t size, const char *name, const rt_allocator *alloc,
                            rt_mesh *out, rt_error *err)
{
    return rti_mesh_read(data, size, name, alloc, out, err, read_obj);
}
