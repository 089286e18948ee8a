/* Scene files: a hand-written, line-at-a-time parser over a byte buffer.
 *
 * The format, as implemented here (the README's "Scene files" section is
 * copied from this comment):
 *
 * Lines and tokens
 *   - A file is a sequence of bytes split into lines at '\n'; the last line
 *     needs no final newline. '\r' is whitespace, so CRLF files work (a lone
 *     '\r' does not end a line). A UTF-8 byte order mark at the very start is
 *     skipped.
 *   - '#' starts a comment that runs to the end of the line, anywhere on a
 *     line, even straight after a token ("radius 1#big" is "radius 1").
 *   - Tokens are separated by spaces, tabs, '\r', '\v' or '\f'. Outside
 *     comments any other control byte (NUL included) is an error; inside
 *     comments anything goes. Lines and tokens may be of any length.
 *   - Each non-empty line is one statement: a keyword, then its arguments.
 *     Keywords, keys and words (srgb, schlick, ...) are lowercase and
 *     case-sensitive.
 *   - Positions: line 1 is the first line; a column is the 1-based byte
 *     offset of a token in its line (a tab counts as one column).
 *
 * Values
 *   - Numbers use C syntax: decimal (1, -2.5, .5, 1e-3) or hexadecimal
 *     (0x1.8p1), read with strtod in the "C" locale's notation whatever the
 *     current locale is. NaN and infinity are rejected ("non-finite number"),
 *     so is a number too large for rt_real ("out of range", e.g. 1e999, or
 *     1e39 in a float build); one too small becomes 0 or a denormal. A token
 *     starting with a digit, '+', '-' or '.' that is not a whole number, or
 *     a number longer than 256 characters, is "malformed".
 *   - Vectors and colours are three numbers. Integers (image width and
 *     height, render depth and spp) are decimal digits with an optional
 *     sign: 1.5, 1e3 and 0x10 are rejected there.
 *   - Material names are [A-Za-z_][A-Za-z0-9_-]*, case-sensitive, of any
 *     length; they may equal a keyword.
 *
 * Statements
 *   - Keys may come in any order; each at most once ("duplicate key").
 *     Keys in [brackets] below are optional, all others required
 *     ("missing key").
 *       camera     eye X Y Z  lookat X Y Z  up X Y Z  fov DEGREES
 *       image      width W  height H  [encoding srgb|linear]
 *       render     [depth D]  [spp S]  [fresnel schlick|exact]  (at least one)
 *       ambient    R G B
 *       background R G B
 *       light      directional  direction X Y Z  radiance R G B
 *       light      point        position X Y Z  intensity R G B
 *       material   NAME rough       kd R G B  ks R G B  shininess S  [ka R G B]
 *       material   NAME reflective  n R G B  kappa R G B
 *       material   NAME refractive  n N      (or n R G B: R is the index, G
 *                                             and B are read and ignored)
 *       sphere     center X Y Z  radius R  material NAME
 *       plane      point X Y Z  normal X Y Z  material NAME
 *       cylinder   base X Y Z  axis X Y Z  radius R  height H  material NAME
 *       triangle   a X Y Z  b X Y Z  c X Y Z  material NAME
 *       mesh       file PATH  material NAME  [smooth | flat]  [scale S | scale X Y Z]  [rotate X Y Z DEGREES]  [translate X Y Z]
 *   - camera is required, and at least one sphere, plane, cylinder, triangle or mesh face. Every
 *     other statement is optional; lights are optional too (the scene is
 *     then lit by the ambient term alone).
 *   - camera, image, render, ambient and background may each appear at most
 *     once ("duplicate statement"); light, material and the shapes any
 *     number of times. Statements may come in any order, except that a
 *     material must be defined on an earlier line than its first use
 *     ("undefined material"), and a name may be defined once only.
 *   - Defaults: image 640 x 480, encoding srgb; render depth 5, spp 1,
 *     fresnel schlick (the library's rt_render_options_default); ambient
 *     0 0 0; background = ambient; ka = pi kd.
 *   - Ranges: fov in (0, 180) degrees; eye != lookat, |eye - lookat| in
 *     [RT_RADIUS_MIN, RT_RADIUS_MAX] (its square must be positive and
 *     finite); up non-zero and not
 *     parallel to lookat - eye; width and height >= 1, each at most
 *     RT_IMAGE_MAX_SIDE and width * height at most RT_IMAGE_MAX_PIXELS;
 *     depth 0..RT_MAX_DEPTH_LIMIT; spp 1..RT_MAX_SPP; height > 0; radius
 *     in [RT_RADIUS_MIN, RT_RADIUS_MAX] (1e-161..1e154, float
 *     1e-22..1e19: radius^2 neither overflows nor underflows); normal,
 *     axis, direction non-zero (they are normalised); ambient,
 *     background, radiance, intensity, ka, kd, ks, kappa >= 0 and
 *     shininess >= 0 in every component; without ka, kd <= RT_REAL_MAX / pi
 *     (so that ka = pi kd is finite); a metal's n in [RT_IOR_MIN,
 *     RT_IOR_MAX] = [1e-6, 1e6] and kappa in [0, RT_KAPPA_MAX] = [0, 1e6]
 *     in every component; a glass's index n in [1e-6, 1e6].
 *   - A value below 0 (or not above 0 where it must be) is reported as
 *     "KEY must be >= 0" ("> 0"); one beyond a limit as "KEY must be in
 *     [LO, HI], found VALUE", at the value (a vector's component).
 *
 * Errors
 *   - The first problem stops the parse. It is reported as
 *     FILE:LINE:COLUMN: message, the column being that of the offending
 *     token: the bad value (for a vector, the bad component), or the key
 *     when its values are missing or too few, or the statement's keyword for
 *     a missing key or a duplicate statement.
 *   - "no objects" and "no camera" concern the whole file: line 0, printed
 *     as FILE: message. "no objects" is checked first.
 *   - rt_status: RT_ERR_PARSE for every problem in the text, RT_ERR_IO for
 *     a file that cannot be opened or read ("cannot open: <strerror>",
 *     line 0), RT_ERR_NO_MEMORY when an allocation fails ("out of memory",
 *     line 0), RT_ERR_INVALID_ARGUMENT for a NULL out, text or path.
 *   - Tokens are quoted in messages by rt_text_escape: printable ASCII and
 *     well-formed UTF-8 from U+00A0 kept, every other byte as \xHH; long
 *     tokens are cut to 40 bytes (and the rest of a character cut there)
 *     followed by "...". */
#include <errno.h>
#include <limits.h>
#include <locale.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "alloc_internal.h"
#include "camera_internal.h"
#include "material_internal.h"
#include "render_options_internal.h"
#include "scene_internal.h"
#include "text_internal.h"
#include "raytrace/image.h"
#include "raytrace/render.h"
#include "raytrace/scene_file.h"
#include "raytrace/mesh.h"

#define QUOTE_MAX 40   /* token bytes shown in a message */
#define QUOTE_SIZE (4 * (QUOTE_MAX + 3) + 8)
#define INT_SATURATE 1000000000L /* integers beyond this are kept at it */
/* Lines parsed between two calls of the cancel callback (about a millisecond). */
#define CANCEL_LINES 4096


/* A defined material name: its bytes live in the caller's buffer. */
typedef struct defined_name {
    const char *s;
    size_t len;
    uint32_t material;
    int line;
} defined_name;

/* Statements allowed once, indexing parser.first_line. */
enum { ONCE_CAMERA, ONCE_IMAGE, ONCE_RENDER, ONCE_AMBIENT, ONCE_BACKGROUND, ONCE_COUNT };

typedef struct parser {
    const char *line_start, *cur, *end; /* the current line, [line_start, end) */
    int line;
    rt_allocator alloc;
    rt_scene *scene;
    rt_error *err;
    rt_render_job job; /* the camera, image and render statements */
    int first_line[ONCE_COUNT]; /* 0: not seen yet */
    defined_name *names;           /* open-addressing hash table */
    size_t names_cap, names_count;
    size_t objects;
    rt_cancel_fn cancel; /* may be NULL */
    void *cancel_ud;
    const char *name;   /* of the scene, whose directory model files are found from */
    size_t max_bytes;   /* for each model file read */
} parser;

/* ---- bytes and tokens ---- */

static int column(const parser *p, const char *c)
{
    size_t col = (size_t)(c - p->line_start) + 1;
    return col > INT_MAX ? INT_MAX : (int)col;
}

/* The next token of the current line; false at the end of the line or at a
 * comment. */
static bool next_token(parser *p, rti_token *t)
{
    while (p->cur < p->end && rti_is_blank((unsigned char)*p->cur))
        p->cur++;
    if (p->cur == p->end || *p->cur == '#') {
        p->cur = p->end;
        return false;
    }
    t->s = p->cur;
    while (p->cur < p->end && !rti_is_blank((unsigned char)*p->cur) && *p->cur != '#')
        p->cur++;
    t->len = (size_t)(p->cur - t->s);
    t->column = column(p, t->s);
    return true;
}

static bool peek(parser *p, rti_token *t)
{
    const char *save = p->cur;
    bool found = next_token(p, t);
    p->cur = save;
    return found;
}

static bool token_is(const rti_token *t, const char *word)
{
    size_t n = strlen(word);
    return t->len == n && memcmp(t->s, word, n) == 0;
}

/* The length of the UTF-8 character of code point U+00A0 or above that
 * starts s[0..n), or 0 if none does. */
static size_t utf8_length(const unsigned char *s, size_t n)
{
    unsigned long cp;
    size_t len, i;
    if (s[0] >= 0xC2 && s[0] <= 0xDF)
        len = 2, cp = s[0] & 0x1Fu;
    else if (s[0] >= 0xE0 && s[0] <= 0xEF)
        len = 3, cp = s[0] & 0x0Fu;
    else if (s[0] >= 0xF0 && s[0] <= 0xF4)
        len = 4, cp = s[0] & 0x07u;
    else
        return 0;
    if (len > n)
        return 0;
    for (i = 1; i < len; i++) {
        if ((s[i] & 0xC0) != 0x80)
            return 0;
        cp = cp << 6 | (s[i] & 0x3Fu);
    }
    if (cp < 0xA0 || (len == 3 && cp < 0x800) || (len == 4 && cp < 0x10000) ||
        (cp >= 0xD800 && cp <= 0xDFFF) || cp > 0x10FFFF)
        return 0;
    return len;
}

/* How many bytes the escape of the byte or character at s[0..n) takes in and
 * gives out. */
static size_t escape_piece(const unsigned char *s, size_t n, size_t *in)
{
    size_t len = s[0] >= 0x20 && s[0] < 0x7f ? 1 : utf8_length(s, n);
    *in = len ? len : 1;
    return len ? len : 4;
}

const char *rt_text_escape(const char *s, size_t n, char *buf, size_t size)
{
    static const char hex[] = "0123456789ABCDEF";
    const unsigned char *p = (const unsigned char *)s;
    size_t i, in, o = 0, total = 0;
    if (size < 4) {
        if (size > 0)
            buf[0] = '\0';
        return buf;
    }
    for (i = 0; i < n; i += in)
        total += escape_piece(p + i, n - i, &in);
    for (i = 0; i < n; i += in) {
        size_t out = escape_piece(p + i, n - i, &in);
        /* when not all fits, keep room for "..." */
        if (total > size - 1 && o + out + 3 > size - 1) {
            memcpy(buf + o, "...", 3);
            o += 3;
            break;
        }
        if (out == in) {
            memcpy(buf + o, p + i, in);
        } else {
            buf[o] = '\\';
            buf[o + 1] = 'x';
            buf[o + 2] = hex[p[i] >> 4];
            buf[o + 3] = hex[p[i] & 15];
        }
        o += out;
    }
    buf[o] = '\0';
    return buf;
}

/* The token in single quotes, escaped by rt_text_escape: at most its first
 * QUOTE_MAX bytes (and the rest of a UTF-8 character cut there), then
 * "..." if there is more. */
static const char *quote(const rti_token *t, char *buf)
{
    size_t cut = t->len < QUOTE_MAX ? t->len : QUOTE_MAX, o;
    while (cut < t->len && cut < QUOTE_MAX + 3 && ((unsigned char)t->s[cut] & 0xC0) == 0x80)
        cut++;
    buf[0] = '\'';
    rt_text_escape(t->s, cut, buf + 1, QUOTE_SIZE - 5);
    o = strlen(buf);
    buf[o++] = '\'';
    if (cut < t->len) {
        memcpy(buf + o, "...", 3);
        o += 3;
    }
    buf[o] = '\0';
    return buf;
}

/* ---- errors ---- */

/* Reports a problem at column of the current line; returns RT_ERR_PARSE. */
static rt_status fail(parser *p, int column, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    rti_error_vset(p->err, p->line, column, fmt, ap);
    va_end(ap);
    return RT_ERR_PARSE;
}

/* Reports a problem of the whole file (line 0). */
static rt_status fail_file(parser *p, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    rti_error_vset(p->err, 0, 0, fmt, ap);
    va_end(ap);
    return RT_ERR_PARSE;
}

/* A failure of the scene API other than a refused value (which refused()
 * reports at its token): out of memory, or a limit of the scene's size. */
static rt_status added(parser *p, rt_status st, const rti_token *kw, const char *what)
{
    if (st == RT_OK)
        return RT_OK;
    if (st == RT_ERR_NO_MEMORY)
        return rti_out_of_memory(p->err);
    return fail(p, kw->column, "invalid %s: a value is too large or too small to use", what);
}

/* ---- numbers ---- */

/* The token as a number (rti_number_scan). */
static rti_number number_scan(const rti_token *t, rt_real *out)
{
    return rti_number_scan(t->s, t->len, out);
}

static rt_status number_error(parser *p, const rti_token *t, rti_number kind, const char *key)
{
    char q[QUOTE_SIZE];
    quote(t, q);
    switch (kind) {
    case RTI_NUMBER_NONFINITE:
        return fail(p, t->column, "non-finite number %s for '%s'", q, key);
    case RTI_NUMBER_RANGE:
        return fail(p, t->column, "number %s for '%s' is out of range", q, key);
    default:
        if (t->len > RTI_NUMBER_MAX)
            return fail(p, t->column, "malformed number %s for '%s' (longer than %d characters)",
                           q, key, RTI_NUMBER_MAX);
        return fail(p, t->column, "malformed number %s for '%s'", q, key);
    }
}

/* ---- keys and values ---- */


/* "a, b or c" from a NULL-terminated list. */
static const char *words_join(const char *const *words, const char *last_sep, char *buf, size_t n)
{
    size_t i;
    buf[0] = '\0';
    for (i = 0; words[i]; i++) {
        size_t len = strlen(buf);
        const char *sep = i == 0 ? "" : words[i + 1] ? ", " : last_sep;
        snprintf(buf + len, n - len, "%s%s", sep, words[i]);
    }
    return buf;
}

/* Reads lo..hi numbers (1..1, 3..3 or 1..3) for key into v->v and v->tok. */
static rt_status numbers_parse(parser *p, const char *key, int lo, int hi, rti_value *v)
{
    const char *what = hi == 1 ? "a number" : lo == 3 ? "3 numbers" : "1 or 3 numbers";
    rt_real x[3] = {0, 0, 0};
    rti_token t;
    bool more = false;
    int n;
    for (n = 0; n < hi; n++) {
        rti_number kind = RTI_NUMBER_NONE;
        if (!(more = peek(p, &t)) || (kind = number_scan(&t, &x[n])) == RTI_NUMBER_NONE)
            break;
        if (kind != RTI_NUMBER_OK)
            return number_error(p, &t, kind, key);
        next_token(p, &v->tok[n]);
    }
    if (n == 0) {
        char q[QUOTE_SIZE];
        if (!more)
            return fail(p, v->key.column, "expected %s for '%s', found end of line", what, key);
        return fail(p, t.column, "expected %s for '%s', found %s", what, key, quote(&t, q));
    }
    if (n < lo || (n > 1 && n < hi))
        return fail(p, v->key.column, "expected %s for '%s', found %d", what, key, n);
    for (; n < 3; n++) {
        x[n] = x[0];
        v->tok[n] = v->tok[0];
    }
    v->v = rt_vec3_make(x[0], x[1], x[2]);
    return RT_OK;
}

static rt_status int_parse(parser *p, const char *key, rti_value *v)
{
    char q[QUOTE_SIZE];
    rti_token t;
    size_t i = 0;
    long x = 0;
    rt_real r;
    rti_number kind;
    if (!next_token(p, &t))
        return fail(p, v->key.column, "expected an integer for '%s', found end of line", key);
    v->tok[0] = v->tok[1] = v->tok[2] = t;
    if (t.s[0] == '+' || t.s[0] == '-')
        i++;
    if (i < t.len && rti_skip_digits(t.s, i, t.len, false) == t.len) {
        for (; i < t.len; i++)
            x = x >= INT_SATURATE ? INT_SATURATE : x * 10 + (t.s[i] - '0');
        v->i = t.s[0] == '-' ? -x : x;
        return RT_OK;
    }
    kind = number_scan(&t, &r);
    if (kind != RTI_NUMBER_OK && kind != RTI_NUMBER_NONE)
        return number_error(p, &t, kind, key);
    return fail(p, t.column, "expected an integer for '%s', found %s", key, quote(&t, q));
}

static bool name_syntax(const rti_token *t)
{
    size_t i;
    unsigned char c = (unsigned char)t->s[0];
    if (!rti_is_alpha(c) && c != '_')
        return false;
    for (i = 1; i < t->len; i++) {
        c = (unsigned char)t->s[i];
        if (!rti_is_alpha(c) && !rti_is_digit(c) && c != '_' && c != '-')
            return false;
    }
    return true;
}

static rt_status name_check(parser *p, const rti_token *t)
{
    char q[QUOTE_SIZE];
    if (name_syntax(t))
        return RT_OK;
    return fail(p, t->column,
                   "invalid material name %s (a name is a letter or '_' followed by letters, digits, '_' or '-')",
                   quote(t, q));
}

/* A file name: the next token, or from a '"' to the next '"' on the line. */
static rt_status path_parse(parser *p, const char *key, rti_value *v)
{
    rti_token t;
    const char *close;
    if (!peek(p, &t))
        return fail(p, v->key.column, "expected a file name for '%s', found end of line", key);
    if (t.s[0] != '"') {
        next_token(p, &v->tok[0]);
        return RT_OK;
    }
    close = memchr(t.s + 1, '"', (size_t)(p->end - t.s - 1));
    if (!close)
        return fail(p, t.column, "unterminated file name for '%s': no closing '\"' on the line", key);
    v->tok[0].s = t.s + 1;
    v->tok[0].len = (size_t)(close - t.s - 1);
    v->tok[0].column = t.column;
    p->cur = close + 1;
    if (p->cur < p->end && !rti_is_blank((unsigned char)*p->cur) && *p->cur != '#')
        return fail(p, column(p, p->cur), "expected a space after the file name of '%s'", key);
    if (v->tok[0].len == 0)
        return fail(p, t.column, "empty file name for '%s'", key);
    return RT_OK;
}

static rt_status value_parse(parser *p, const rti_key *key, rti_value *v)
{
    char q[QUOTE_SIZE], list[128];
    rti_token t;
    long i;
    switch (key->kind) {
    case RTI_VALUE_VEC3:
        return numbers_parse(p, key->name, 3, 3, v);
    case RTI_VALUE_IOR:
        return numbers_parse(p, key->name, 1, 3, v);
    case RTI_VALUE_REAL:
        return numbers_parse(p, key->name, 1, 1, v);
    case RTI_VALUE_INT:
        return int_parse(p, key->name, v);
    case RTI_VALUE_NAME:
        if (!next_token(p, &t))
            return fail(p, v->key.column, "expected a material name for '%s', found end of line",
                           key->name);
        v->tok[0] = v->tok[1] = v->tok[2] = t;
        return name_check(p, &t);
    case RTI_VALUE_WORD:
        words_join(key->words, " or ", list, sizeof list);
        if (!next_token(p, &t))
            return fail(p, v->key.column, "expected %s for '%s', found end of line", list, key->name);
        v->tok[0] = v->tok[1] = v->tok[2] = t;
        for (i = 0; key->words[i]; i++)
            if (token_is(&t, key->words[i])) {
                v->i = i;
                return RT_OK;
            }
        return fail(p, t.column, "expected %s for '%s', found %s", list, key->name, quote(&t, q));
    case RTI_VALUE_PATH:
        return path_parse(p, key->name, v);
    case RTI_VALUE_FLAG:
        v->tok[0] = v->tok[1] = v->tok[2] = v->key;
        return RT_OK;
    case RTI_VALUE_ROTATION: {
        rti_value angle = *v;
        rt_status st = numbers_parse(p, key->name, 3, 3, v);
        if (st == RT_OK)
            st = numbers_parse(p, key->name, 1, 1, &angle);
        v->w = angle.v.x;
        return st;
    }
    }
    return RT_ERR_PARSE;
}

/* Reads `key value...` pairs to the end of the line into vals[k] (one per
 * keys[k]) and checks that every required key was given. label names the
 * statement in messages; kw is its keyword. */
static rt_status keys_parse(parser *p, const char *label, const rti_token *kw, const rti_key *keys,
                               size_t nkeys, rti_value *vals)
{
    const char *names[RTI_KEYS_MAX + 1];
    const rti_key *last = NULL;
    rti_token t;
    size_t k;
    rt_status st;
    if (nkeys > RTI_KEYS_MAX) /* a table too long for the arrays here: never the input's fault */
        return fail(p, kw->column, "%s has more keys than RTI_KEYS_MAX", label);
    for (k = 0; k < nkeys; k++) {
        vals[k].set = false;
        names[k] = keys[k].name;
    }
    names[nkeys] = NULL;
    while (next_token(p, &t)) {
        char q[QUOTE_SIZE], list[128];
        rt_real x;
        for (k = 0; k < nkeys && !token_is(&t, keys[k].name); k++)
            ;
        if (k == nkeys) {
            quote(&t, q);
            if (last && number_scan(&t, &x) != RTI_NUMBER_NONE)
                return fail(p, t.column, "unexpected number %s after the value of '%s'", q, last->name);
            return fail(p, t.column, "unknown key %s in %s (expected %s)", q, label,
                           words_join(names, ", ", list, sizeof list));
        }
        if (vals[k].set)
            return fail(p, t.column, "duplicate key '%s' in %s (first at column %d)", keys[k].name,
                           label, vals[k].key.column);
        vals[k].set = true;
        vals[k].key = t;
        if ((st = value_parse(p, &keys[k], &vals[k])) != RT_OK)
            return st;
        last = &keys[k];
    }
    for (k = 0; k < nkeys; k++)
        if (keys[k].required && !vals[k].set)
            return fail(p, kw->column, "missing key '%s' in %s", keys[k].name, label);
    return RT_OK;
}

/* ---- checks on values ---- */

static const char *component_text(const rti_token *t, char *buf)
{
    size_t n = t->len < QUOTE_MAX ? t->len : QUOTE_MAX;
    memcpy(buf, t->s, n); /* a number: printable by construction */
    buf[n] = '\0';
    return buf;
}

/* A limit as %.3g writes it, without an exponent's '+' and leading zeros:
 * 1e-06 is 1e-6, 5.72e+307 is 5.72e307. */
static const char *limit_text(rt_real x, char *buf, size_t n)
{
    char raw[32], *e, *q;
    snprintf(raw, sizeof raw, "%.3g", (double)x);
    e = strchr(raw, 'e');
    if (e) {
        q = e + 1;
        if (*q == '+')
            memmove(q, q + 1, strlen(q));
        else if (*q == '-')
            q++;
        while (q[0] == '0' && q[1] != '\0')
            memmove(q, q + 1, strlen(q));
    }
    snprintf(buf, n, "%s", raw);
    return buf;
}

/* ---- refusals ---- */

/* The offending token of a refusal: the refused component of the value of
 * the key it names, or the keyword if no key has that name. */
static const rti_token *refused_token(const rti_refusal *why, const rti_key *keys, size_t n,
                                      const rti_value *v, const rti_token *kw)
{
    size_t k;
    for (k = 0; k < n; k++)
        if (v[k].set && strcmp(keys[k].name, why->field) == 0)
            return &v[k].tok[why->component];
    return kw;
}

/* The value of the key named `name` among keys, or NULL. */
static const rti_value *value_of(const char *name, const rti_key *keys, size_t n, const rti_value *v)
{
    size_t k;
    for (k = 0; k < n; k++)
        if (v[k].set && strcmp(keys[k].name, name) == 0)
            return &v[k];
    return NULL;
}

/* "image W x H is too large ...", quoting the two values as written. */
static rt_status image_too_large(parser *p, const rti_token *at, const rti_key *keys, size_t n,
                                 const rti_value *v)
{
    const rti_value *w = value_of("width", keys, n, v), *h = value_of("height", keys, n, v);
    char bw[QUOTE_SIZE], bh[QUOTE_SIZE];
    return fail(p, at->column, "image %s x %s is too large (at most %d per side and %ld pixels in all)",
                   w ? component_text(&w->tok[0], bw) : "?", h ? component_text(&h->tok[0], bh) : "?",
                   RT_IMAGE_MAX_SIDE, (long)RT_IMAGE_MAX_PIXELS);
}

/* The message for a value the scene refused, at its token. */
static rt_status refused(parser *p, const rti_refusal *why, const rti_key *keys, size_t n, const rti_value *v,
                         const rti_token *kw)
{
    const rti_token *t = refused_token(why, keys, n, v, kw);
    const char *every = why->vector ? " in every component" : "", *what = why->label;
    char b[QUOTE_SIZE], l[32], h[32], f[32];
    switch (why->rule) {
    case RTI_RULE_POSITIVE:
    case RTI_RULE_NONNEGATIVE:
        return fail(p, t->column, "%s must be %s%s, found %s", what, why->rule == RTI_RULE_POSITIVE ? "> 0" : ">= 0",
                       every, component_text(t, b));
    case RTI_RULE_RANGE:
        return fail(p, t->column, "%s must be in [%s, %s]%s%s, found %s", what, limit_text(why->lo, l, sizeof l),
                       limit_text(why->hi, h, sizeof h), every, why->note, component_text(t, b));
    case RTI_RULE_OPEN_RANGE:
        return fail(p, t->column, "%s must be in (%s, %s), found %s", what, limit_text(why->lo, l, sizeof l),
                       limit_text(why->hi, h, sizeof h), component_text(t, b));
    case RTI_RULE_INT_RANGE:
        return fail(p, t->column, "%s must be in %ld..%ld, found %s", what, (long)why->lo, (long)why->hi,
                       component_text(t, b));
    case RTI_RULE_AT_LEAST:
        return fail(p, t->column, "%s must be >= %ld, found %s", what, (long)why->lo, component_text(t, b));
    case RTI_RULE_NONZERO:
        return fail(p, t->column, "%s must not be zero-length", what);
    case RTI_RULE_DIFFERENT:
        return fail(p, t->column, "%s must differ from %s", what, why->note);
    case RTI_RULE_APART:
        return fail(p, t->column,
                       "%s and %s are too far apart or too close together: they must be %s to %s apart, found %s",
                       why->note, what, limit_text(why->lo, l, sizeof l), limit_text(why->hi, h, sizeof h),
                       limit_text(why->value, f, sizeof f));
    case RTI_RULE_PARALLEL:
        return fail(p, t->column, "%s is parallel to %s", what, why->note);
    case RTI_RULE_COLLINEAR:
        return fail(p, t->column, "%s lies on the line through %s: no area", what, why->note);
    case RTI_RULE_IMAGE_SIZE:
        return image_too_large(p, t, keys, n, v);
    case RTI_RULE_MATERIAL:
        return fail(p, t->column, "undefined material %s", quote(t, b));
    case RTI_RULE_FINITE:
        break;
    }
    return fail(p, t->column, "%s must be finite", what);
}

/* ---- material names ---- */

static uint32_t hash(const char *s, size_t n)
{
    uint32_t h = 2166136261u; /* FNV-1a */
    size_t i;
    for (i = 0; i < n; i++)
        h = (h ^ (unsigned char)s[i]) * 16777619u;
    return h;
}

static defined_name *names_slot(defined_name *table, size_t cap, const char *s, size_t n)
{
    size_t i = hash(s, n) & (cap - 1);
    while (table[i].s && !(table[i].len == n && memcmp(table[i].s, s, n) == 0))
        i = (i + 1) & (cap - 1);
    return &table[i];
}

static const defined_name *names_find(const parser *p, const rti_token *t)
{
    defined_name *slot;
    if (!p->names_cap)
        return NULL;
    slot = names_slot(p->names, p->names_cap, t->s, t->len);
    return slot->s ? slot : NULL;
}

/* Keeps the table at most half full, so probes stay short. */
static rt_status names_add(parser *p, const rti_token *t, uint32_t material)
{
    defined_name *slot;
    if ((p->names_count + 1) * 2 > p->names_cap) {
        size_t cap = p->names_cap ? p->names_cap * 2 : 16, i;
        defined_name *table;
        if (cap > SIZE_MAX / sizeof *table)
            return RT_ERR_NO_MEMORY;
        table = rti_mem_alloc(&p->alloc, cap * sizeof *table);
        if (!table)
            return RT_ERR_NO_MEMORY;
        for (i = 0; i < cap; i++)
            table[i].s = NULL;
        for (i = 0; i < p->names_cap; i++)
            if (p->names[i].s)
                *names_slot(table, cap, p->names[i].s, p->names[i].len) = p->names[i];
        rti_mem_free(&p->alloc, p->names, p->names_cap * sizeof *p->names);
        p->names = table;
        p->names_cap = cap;
    }
    slot = names_slot(p->names, p->names_cap, t->s, t->len);
    slot->s = t->s;
    slot->len = t->len;
    slot->material = material;
    slot->line = p->line;
    p->names_count++;
    return RT_OK;
}

/* ---- statements ---- */

static const char *const fresnel_words[] = {"schlick", "exact", NULL};
static const char *const encoding_words[] = {"srgb", "linear", NULL};

enum { CAMERA_EYE, CAMERA_LOOKAT, CAMERA_UP, CAMERA_FOV };
static const rti_key camera_keys[] = {{"eye", RTI_VALUE_VEC3, true, NULL},
                                        {"lookat", RTI_VALUE_VEC3, true, NULL},
                                        {"up", RTI_VALUE_VEC3, true, NULL},
                                        {"fov", RTI_VALUE_REAL, true, NULL}};

static rt_status statement_camera(parser *p, const rti_token *kw)
{
    rti_value v[4];
    rti_refusal why;
    rt_status st = keys_parse(p, "camera", kw, camera_keys, 4, v);
    if (st != RT_OK)
        return st;
    st = rti_camera_set(&p->job.camera, v[CAMERA_EYE].v, v[CAMERA_LOOKAT].v, v[CAMERA_UP].v,
                        v[CAMERA_FOV].v.x, &why);
    return st == RT_OK ? RT_OK : refused(p, &why, camera_keys, 4, v, kw);
}

enum { IMAGE_WIDTH, IMAGE_HEIGHT, IMAGE_ENCODING };
static const rti_key image_keys[] = {{"width", RTI_VALUE_INT, true, NULL},
                                       {"height", RTI_VALUE_INT, true, NULL},
                                       {"encoding", RTI_VALUE_WORD, false, encoding_words}};

/* An integer as the options hold it (the parser saturates at 1e9). */
static int to_int(long i)
{
    return i < INT_MIN ? INT_MIN : i > INT_MAX ? INT_MAX : (int)i;
}

static rt_status statement_image(parser *p, const rti_token *kw)
{
    rti_value v[3];
    rti_refusal why;
    rt_status st = keys_parse(p, "image", kw, image_keys, 3, v);
    if (st != RT_OK)
        return st;
    p->job.options.width = to_int(v[IMAGE_WIDTH].i);
    p->job.options.height = to_int(v[IMAGE_HEIGHT].i);
    if (rti_render_options_valid(&p->job.options, &why) != RT_OK)
        return refused(p, &why, image_keys, 3, v, kw);
    if (v[IMAGE_ENCODING].set)
        p->job.encoding = v[IMAGE_ENCODING].i == 0 ? RT_ENCODING_SRGB : RT_ENCODING_LINEAR;
    return RT_OK;
}

enum { RENDER_DEPTH, RENDER_SPP, RENDER_FRESNEL };
static const rti_key render_keys[] = {{"depth", RTI_VALUE_INT, false, NULL},
                                        {"spp", RTI_VALUE_INT, false, NULL},
                                        {"fresnel", RTI_VALUE_WORD, false, fresnel_words}};


static rt_status statement_render(parser *p, const rti_token *kw)
{
    rti_value v[3];
    rti_refusal why;
    rt_status st = keys_parse(p, "render", kw, render_keys, 3, v);
    if (st != RT_OK)
        return st;
    if (!v[RENDER_DEPTH].set && !v[RENDER_SPP].set && !v[RENDER_FRESNEL].set)
        return fail(p, kw->column, "render needs at least one of depth, spp, fresnel");
    if (v[RENDER_DEPTH].set)
        p->job.options.max_depth = to_int(v[RENDER_DEPTH].i);
    if (v[RENDER_SPP].set)
        p->job.options.spp = to_int(v[RENDER_SPP].i);
    if (v[RENDER_FRESNEL].set)
        p->job.options.fresnel = v[RENDER_FRESNEL].i == 0 ? RT_FRESNEL_SCHLICK : RT_FRESNEL_EXACT;
    if (rti_render_options_valid(&p->job.options, &why) != RT_OK)
        return refused(p, &why, render_keys, 3, v, kw);
    return RT_OK;
}

/* ambient R G B / background R G B */
static rt_status statement_colour(parser *p, const rti_token *kw, bool background)
{
    const char *what = background ? "background" : "ambient";
    char q[QUOTE_SIZE];
    rti_refusal why;
    rti_value v;
    rti_token t;
    rt_status st;
    memset(&v, 0, sizeof v);
    v.key = *kw;
    if ((st = numbers_parse(p, what, 3, 3, &v)) != RT_OK)
        return st;
    if (next_token(p, &t))
        return fail(p, t.column, "unexpected %s after the 3 numbers of '%s'", quote(&t, q), what);
    st = background ? rti_scene_set_background(p->scene, v.v, &why) : rti_scene_set_ambient(p->scene, v.v, &why);
    if (st == RT_ERR_INVALID_ARGUMENT) {
        rti_key key = {NULL, RTI_VALUE_VEC3, true, NULL};
        key.name = what;
        v.set = true;
        return refused(p, &why, &key, 1, &v, kw);
    }
    return added(p, st, kw, what);
}

enum { LIGHT_DIR, LIGHT_RADIANCE };
static const rti_key directional_keys[] = {{"direction", RTI_VALUE_VEC3, true, NULL},
                                             {"radiance", RTI_VALUE_VEC3, true, NULL}};
enum { LIGHT_POSITION, LIGHT_INTENSITY };
static const rti_key point_keys[] = {{"position", RTI_VALUE_VEC3, true, NULL},
                                       {"intensity", RTI_VALUE_VEC3, true, NULL}};

static rt_status statement_light(parser *p, const rti_token *kw)
{
    char q[QUOTE_SIZE];
    const rti_key *keys;
    rti_value v[2];
    rti_token type;
    rti_refusal why;
    rt_light light;
    rt_status st;
    if (!next_token(p, &type))
        return fail(p, kw->column, "expected a light type after 'light' (directional or point), found end of line");
    if (token_is(&type, "directional")) {
        keys = directional_keys;
        if ((st = keys_parse(p, "directional light", kw, keys, 2, v)) != RT_OK)
            return st;
        /* the direction as written: the scene checks and normalises it */
        memset(&light, 0, sizeof light);
        light.kind = RT_LIGHT_DIRECTIONAL;
        light.direction = v[LIGHT_DIR].v;
        light.radiance = v[LIGHT_RADIANCE].v;
    } else if (token_is(&type, "point")) {
        keys = point_keys;
        if ((st = keys_parse(p, "point light", kw, keys, 2, v)) != RT_OK)
            return st;
        light = rt_light_point(v[LIGHT_POSITION].v, v[LIGHT_INTENSITY].v);
    } else {
        return fail(p, type.column, "unknown light type %s (expected directional or point)",
                       quote(&type, q));
    }
    st = rti_scene_add_light(p->scene, light, &why);
    if (st == RT_ERR_INVALID_ARGUMENT)
        return refused(p, &why, keys, 2, v, kw);
    return added(p, st, kw, "light");
}

/* The material kinds' words, "a, b or c". */
static const char *material_words(char *buf, size_t n)
{
    const char *names[RT_MATERIAL_KIND_COUNT + 1];
    int k;
    for (k = 0; k < RT_MATERIAL_KIND_COUNT; k++)
        names[k] = rt_material_kind_name((rt_material_kind)k);
    names[RT_MATERIAL_KIND_COUNT] = NULL;
    return words_join(names, " or ", buf, n);
}

/* The kind's keys, the material they make, the scene's checks. */
static rt_status material_parse(parser *p, const rti_token *kw, const rti_token *kind, uint32_t *id)
{
    char q[QUOTE_SIZE], label[64], words[128];
    const rti_material_class *c;
    rti_value v[RTI_KEYS_MAX];
    rti_refusal why;
    rt_material m;
    rt_status st;
    int k;
    for (k = 0; k < RT_MATERIAL_KIND_COUNT && !token_is(kind, rt_material_kind_name((rt_material_kind)k)); k++)
        ;
    if (k == RT_MATERIAL_KIND_COUNT)
        return fail(p, kind->column, "unknown material kind %s (expected %s)", quote(kind, q),
                       material_words(words, sizeof words));
    c = &rti_material_classes[k];
    snprintf(label, sizeof label, "%s material", rt_material_kind_name((rt_material_kind)k));
    if ((st = keys_parse(p, label, kw, c->keys, c->n_keys, v)) != RT_OK)
        return st;
    m = c->from_values(v);
    st = rti_scene_add_material(p->scene, &m, id, &why);
    if (st == RT_ERR_INVALID_ARGUMENT)
        return refused(p, &why, c->keys, c->n_keys, v, kw);
    return added(p, st, kw, "material");
}

static rt_status statement_material(parser *p, const rti_token *kw)
{
    char q[QUOTE_SIZE];
    char words[128];
    rti_token name, kind;
    const defined_name *old;
    uint32_t id;
    rt_status st;
    if (!next_token(p, &name))
        return fail(p, kw->column, "expected a material name after 'material', found end of line");
    if ((st = name_check(p, &name)) != RT_OK)
        return st;
    if ((old = names_find(p, &name)) != NULL)
        return fail(p, name.column, "material %s already defined (line %d)", quote(&name, q), old->line);
    if (!next_token(p, &kind))
        return fail(p, name.column, "expected a material kind after %s (%s), found end of line",
                       quote(&name, q), material_words(words, sizeof words));
    if ((st = material_parse(p, kw, &kind, &id)) != RT_OK)
        return st;
    return names_add(p, &name, id) == RT_OK ? RT_OK : rti_out_of_memory(p->err);
}

/* A material name's value: the index of the material, or UINT32_MAX (which
 * the scene refuses) if no material has that name. */
static void material_resolve(const parser *p, rti_value *v)
{
    const defined_name *name = names_find(p, &v->tok[0]);
    v->id = name ? name->material : UINT32_MAX;
}

/* A shape statement: the kind's keys, then the scene's checks. */
static rt_status statement_shape(parser *p, const rti_token *kw, rt_shape_kind kind)
{
    const rti_shape_class *c = rti_shape_classes[kind];
    rti_value v[RTI_KEYS_MAX];
    rti_any_shape shape;
    rti_refusal why;
    rt_status st;
    size_t k;
    if ((st = keys_parse(p, c->name, kw, c->keys, c->n_keys, v)) != RT_OK)
        return st;
    for (k = 0; k < c->n_keys; k++)
        if (c->keys[k].kind == RTI_VALUE_NAME)
            material_resolve(p, &v[k]);
    memset(&shape, 0, sizeof shape); /* padding too: equal shapes compare equal */
    c->from_values(shape.bytes, v);
    p->objects++;
    st = rti_scene_add_shape(p->scene, kind, shape.bytes, &why);
    if (st == RT_ERR_INVALID_ARGUMENT)
        return refused(p, &why, c->keys, c->n_keys, v, kw);
    return added(p, st, kw, c->name);
}

enum { MESH_FILE, MESH_MATERIAL, MESH_SMOOTH, MESH_FLAT, MESH_SCALE, MESH_ROTATE, MESH_TRANSLATE };
static const rti_key mesh_keys[] = {{"file", RTI_VALUE_PATH, true, NULL},
                                    {"material", RTI_VALUE_NAME, true, NULL},
                                    {"smooth", RTI_VALUE_FLAG, false, NULL},
                                    {"flat", RTI_VALUE_FLAG, false, NULL},
                                    {"scale", RTI_VALUE_IOR, false, NULL},
                                    {"rotate", RTI_VALUE_ROTATION, false, NULL},
                                    {"translate", RTI_VALUE_VEC3, false, NULL}};
#define MESH_KEYS (sizeof mesh_keys / sizeof mesh_keys[0])
typedef char mesh_keys_fit[MESH_KEYS <= RTI_KEYS_MAX ? 1 : -1];

/* The model file named by tok, found from the scene's directory (the part
 * of its name up to the last '/') unless it starts with '/'. */
static bool mesh_path(const parser *p, const rti_token *tok, char *buf, size_t n)
{
    const char *slash = p->name && tok->s[0] != '/' ? strrchr(p->name, '/') : NULL;
    size_t dir = slash ? (size_t)(slash - p->name) + 1 : 0;
    if (dir + tok->len + 1 > n || memchr(tok->s, '\0', tok->len))
        return false;
    if (dir)
        memcpy(buf, p->name, dir);
    memcpy(buf + dir, tok->s, tok->len);
    buf[dir + tok->len] = '\0';
    return true;
}

/* The scene material of each of the mesh's groups of that name, or
 * UINT32_MAX; into an array of n_groups from the parser's allocator. */
static rt_status group_materials(parser *p, const rt_mesh *m, uint32_t **out)
{
    size_t g;
    *out = NULL;
    if (m->n_groups == 0)
        return RT_OK;
    *out = rti_mem_alloc(&p->alloc, m->n_groups * sizeof **out);
    if (!*out)
        return RT_ERR_NO_MEMORY;
    for (g = 0; g < m->n_groups; g++) {
        rti_token t;
        const defined_name *d;
        t.s = rt_mesh_group_name(m, g);
        t.len = strlen(t.s);
        t.column = 0;
        d = name_syntax(&t) ? names_find(p, &t) : NULL;
        (*out)[g] = d ? d->material : UINT32_MAX;
    }
    return RT_OK;
}

static rt_status statement_mesh(parser *p, const rti_token *kw)
{
    rti_value v[MESH_KEYS];
    rt_transform xf = rt_transform_identity();
    rt_load_options lo;
    rt_mesh m;
    rt_error merr;
    rti_refusal why;
    char path[1024], q[QUOTE_SIZE];
    uint32_t *groups;
    size_t face = 0;
    rt_status st;
    if ((st = keys_parse(p, "mesh", kw, mesh_keys, MESH_KEYS, v)) != RT_OK)
        return st;
    if (v[MESH_SMOOTH].set && v[MESH_FLAT].set) {
        int second = v[MESH_FLAT].key.column > v[MESH_SMOOTH].key.column ? MESH_FLAT : MESH_SMOOTH;
        int first = second == MESH_FLAT ? MESH_SMOOTH : MESH_FLAT;
        return fail(p, v[second].key.column, "'%s' after '%s' (at column %d): a mesh is one or the other",
                    mesh_keys[second].name, mesh_keys[first].name, v[first].key.column);
    }
    material_resolve(p, &v[MESH_MATERIAL]);
    if (v[MESH_MATERIAL].id == UINT32_MAX)
        return fail(p, v[MESH_MATERIAL].tok[0].column, "undefined material %s", quote(&v[MESH_MATERIAL].tok[0], q));
    if (v[MESH_SCALE].set) {
        xf.scale = v[MESH_SCALE].v;
        if (xf.scale.x == 0 || xf.scale.y == 0 || xf.scale.z == 0)
            return fail(p, v[MESH_SCALE].tok[0].column, "scale must not be 0");
    }
    if (v[MESH_ROTATE].set) {
        xf.axis = v[MESH_ROTATE].v;
        xf.angle_deg = v[MESH_ROTATE].w;
        if (rt_vec3_max_abs(xf.axis) == 0)
            return fail(p, v[MESH_ROTATE].tok[0].column, "rotate's axis must not be zero-length");
    }
    if (v[MESH_TRANSLATE].set)
        xf.translate = v[MESH_TRANSLATE].v;
    if (!mesh_path(p, &v[MESH_FILE].tok[0], path, sizeof path))
        return fail(p, v[MESH_FILE].tok[0].column, "file name too long or holding a NUL byte");
    memset(&lo, 0, sizeof lo);
    lo.alloc = &p->alloc;
    lo.max_bytes = p->max_bytes;
    lo.cancel = p->cancel;
    lo.cancel_ud = p->cancel_ud;
    st = rt_mesh_load(path, &lo, &m, &merr);
    if (st != RT_OK) {
        rt_mesh_free(&m);
        if (merr.line > 0) { /* the model file's own error, where it is */
            *p->err = merr;
            return st;
        }
        if (st == RT_ERR_NO_MEMORY || st == RT_ERR_CANCELLED) {
            *p->err = merr;
            return st;
        }
        return fail(p, v[MESH_FILE].tok[0].column, "%s: %s", quote(&v[MESH_FILE].tok[0], q), merr.message);
    }
    st = group_materials(p, &m, &groups);
    if (st == RT_OK)
        st = rti_scene_add_mesh(p->scene, &m, &xf, v[MESH_MATERIAL].id, groups,
                                v[MESH_SMOOTH].set ? RT_MESH_SHADING_SMOOTH
                                : v[MESH_FLAT].set ? RT_MESH_SHADING_FLAT
                                                   : RT_MESH_SHADING_FILE,
                                NULL, &face, &why);
    rti_mem_free(&p->alloc, groups, m.n_groups * sizeof *groups);
    if (st == RT_OK && m.n_faces > 0)
        p->objects++;
    rt_mesh_free(&m);
    if (st == RT_ERR_INVALID_ARGUMENT)
        return fail(p, kw->column, "face %lu of %s, once placed: %s is beyond the largest coordinate a face may have",
                    (unsigned long)face + 1, quote(&v[MESH_FILE].tok[0], q), why.field ? why.field : "a corner");
    return added(p, st, kw, "mesh");
}

/* Statements allowed once: the index into first_line, or -1. */
static int once_index(const rti_token *kw)
{
    static const char *const once[ONCE_COUNT] = {"camera", "image", "render", "ambient", "background"};
    int i;
    for (i = 0; i < ONCE_COUNT; i++)
        if (token_is(kw, once[i]))
            return i;
    return -1;
}

/* The shape keywords, "a, b or c". */
static const char *shape_words(char *buf, size_t n)
{
    const char *names[RT_SHAPE_KIND_COUNT + 1];
    int k;
    for (k = 0; k < RT_SHAPE_KIND_COUNT; k++)
        names[k] = rti_shape_classes[k]->name;
    names[RT_SHAPE_KIND_COUNT] = NULL;
    return words_join(names, " or ", buf, n);
}

/* Checks the line's bytes (outside its comment), then parses its statement. */
static rt_status line_parse(parser *p)
{
    char q[QUOTE_SIZE];
    char words[128];
    const char *c;
    rti_token kw;
    int once, k;
    for (c = p->cur; c < p->end && *c != '#'; c++) {
        unsigned char b = (unsigned char)*c;
        if ((b < 0x20 && !rti_is_blank(b)) || b == 0x7f)
            return fail(p, column(p, c), "unexpected control character \\x%02X (is this a text file?)", b);
    }
    if (!next_token(p, &kw))
        return RT_OK;
    once = once_index(&kw);
    if (once >= 0) {
        if (p->first_line[once])
            return fail(p, kw.column, "duplicate statement %s (first on line %d)", quote(&kw, q),
                           p->first_line[once]);
        p->first_line[once] = p->line;
    }
    switch (once) {
    case ONCE_CAMERA: return statement_camera(p, &kw);
    case ONCE_IMAGE: return statement_image(p, &kw);
    case ONCE_RENDER: return statement_render(p, &kw);
    case ONCE_AMBIENT: return statement_colour(p, &kw, false);
    case ONCE_BACKGROUND: return statement_colour(p, &kw, true);
    default: break;
    }
    if (token_is(&kw, "light"))
        return statement_light(p, &kw);
    if (token_is(&kw, "material"))
        return statement_material(p, &kw);
    if (token_is(&kw, "mesh"))
        return statement_mesh(p, &kw);
    for (k = 0; k < RT_SHAPE_KIND_COUNT; k++)
        if (token_is(&kw, rti_shape_classes[k]->name))
            return statement_shape(p, &kw, (rt_shape_kind)k);
    return fail(p, kw.column,
                   "unknown keyword %s (expected camera, image, render, ambient, background, light, material, mesh, %s)",
                   quote(&kw, q), shape_words(words, sizeof words));
}

static rt_status lines_parse(parser *p, const char *data, size_t size)
{
    size_t pos = 0;
    rt_status st;
    if (size >= 3 && memcmp(data, "\xEF\xBB\xBF", 3) == 0)
        pos = 3;
    while (pos < size) {
        const char *nl = memchr(data + pos, '\n', size - pos);
        size_t end = nl ? (size_t)(nl - data) : size;
        if (p->line < INT_MAX)
            p->line++;
        if (p->cancel && p->line % CANCEL_LINES == 0 && p->cancel(p->cancel_ud))
            return rti_cancelled(p->err);
        p->line_start = p->cur = data + pos;
        p->end = data + end;
        if ((st = line_parse(p)) != RT_OK)
            return st;
        pos = end + 1;
    }
    return RT_OK;
}

/* The whole-file checks, the render options and the commit. */
static rt_status parser_finish(parser *p)
{
    rt_status st;
    if (!p->objects)
    {
        char words[128];
        return fail_file(p, "no objects: the scene needs at least one %s", shape_words(words, sizeof words));
    }
    if (!p->first_line[ONCE_CAMERA])
        return fail_file(p, "no camera: the scene needs a camera statement");
    st = rt_render_options_check(&p->job.options);
    if (st != RT_OK)
        return fail_file(p, "invalid image or render settings (%s)", rt_status_string(st));
    st = rt_scene_commit_with(p->scene, p->cancel, p->cancel_ud);
    if (st == RT_ERR_NO_MEMORY)
        return rti_out_of_memory(p->err);
    if (st == RT_ERR_CANCELLED)
        return rti_cancelled(p->err);
    if (st != RT_OK)
        return fail_file(p, "the scene cannot be prepared for tracing (%s)", rt_status_string(st));
    return RT_OK;
}

/* rt_scene_parse_buffer with the allocator and cancel of opts (not NULL). */
static rt_status buffer_parse(const char *data, size_t size, const char *name, const rt_load_options *opts,
                                 rt_scene **out, rt_render_job *job, rt_error *err)
{
    rt_error scratch;
    parser p;
    rt_status st;
    int i;
    if (!err)
        err = &scratch;
    rti_error_init(err, name);
    if (!out)
        return RT_ERR_INVALID_ARGUMENT;
    *out = NULL;
    if (!data && size)
        return RT_ERR_INVALID_ARGUMENT;
    p.line_start = p.cur = p.end = NULL;
    p.line = 0;
    p.alloc = rti_allocator_resolve(opts->alloc);
    p.cancel = opts->cancel;
    p.cancel_ud = opts->cancel_ud;
    p.name = name;
    p.max_bytes = opts->max_bytes;
    p.err = err;
    for (i = 0; i < ONCE_COUNT; i++)
        p.first_line[i] = 0;
    p.names = NULL;
    p.names_cap = p.names_count = 0;
    p.objects = 0;
    if (rt_scene_create(&p.scene, &p.alloc) != RT_OK)
        return rti_out_of_memory(err);
    rt_render_job_default(&p.job);
    st = lines_parse(&p, data ? data : "", size);
    if (st == RT_OK)
        st = parser_finish(&p);
    rti_mem_free(&p.alloc, p.names, p.names_cap * sizeof *p.names);
    if (st != RT_OK) {
        rt_scene_destroy(p.scene);
        return st;
    }
    *out = p.scene;
    if (job)
        *job = p.job;
    return RT_OK;
}

rt_status rt_scene_parse_buffer(const char *data, size_t size, const char *name, const rt_allocator *alloc,
                                rt_scene **out, rt_render_job *job, rt_error *err)
{
    rt_load_options opts;
    memset(&opts, 0, sizeof opts);
    opts.alloc = alloc;
    return buffer_parse(data, size, name, &opts, out, job, err);
}

rt_status rt_scene_parse(const char *text, const char *name, rt_scene **out, rt_render_job *job, rt_error *err)
{
    if (!text) {
        if (err)
            rti_error_init(err, name);
        if (out)
            *out = NULL;
        return RT_ERR_INVALID_ARGUMENT;
    }
    return rt_scene_parse_buffer(text, strlen(text), name, NULL, out, job, err);
}

/* Reads a scene from the stream f, or from the file at path when f is NULL,
 * and parses it under name (rt_scene_load_with, rt_scene_load_stream). */
static rt_status scene_read(FILE *f, const char *path, const char *name, const rt_load_options *opts,
                            rt_scene **out, rt_render_job *job, rt_error *err)
{
    rt_load_options defaults;
    rti_file_limits lim;
    rt_allocator a;
    rt_error scratch;
    char *data = NULL;
    size_t len = 0, cap = 0;
    rt_status st;
    if (!opts) {
        memset(&defaults, 0, sizeof defaults);
        opts = &defaults;
    }
    a = rti_allocator_resolve(opts->alloc);
    if (!err)
        err = &scratch;
    rti_error_init(err, name);
    if (!out)
        return RT_ERR_INVALID_ARGUMENT;
    *out = NULL;
    if (!name || (!f && !path))
        return RT_ERR_INVALID_ARGUMENT;
    lim.max = opts->max_bytes ? opts->max_bytes : RT_SCENE_MAX_BYTES;
    lim.cancel = opts->cancel;
    lim.cancel_ud = opts->cancel_ud;
    if (f)
        st = rti_stream_read(f, &lim, &a, "a scene file", &data, &len, &cap, err);
    else
        st = rti_file_read(path, &lim, &a, "a scene file", &data, &len, &cap, err);
    if (st == RT_OK) {
        rt_load_options with_alloc = *opts;
        with_alloc.alloc = &a;
        st = buffer_parse(data, len, name, &with_alloc, out, job, err);
    }
    rti_mem_free(&a, data, cap);
    return st;
}

rt_status rt_scene_load_with(const char *path, const rt_load_options *opts, rt_scene **out, rt_render_job *job,
                             rt_error *err)
{
    return scene_read(NULL, path, path, opts, out, job, err);
}

rt_status rt_scene_load_stream(FILE *f, const char *name, const rt_load_options *opts, rt_scene **out,
                               rt_render_job *job, rt_error *err)
{
    if (!f) {
        if (err)
            rti_error_init(err, name);
        if (out)
            *out = NULL;
        return RT_ERR_INVALID_ARGUMENT;
    }
    return scene_read(f, NULL, name, opts, out, job, err);
}

rt_status rt_scene_load(const char *path, rt_scene **out, rt_render_job *job, rt_error *err)
{
    return rt_scene_load_with(path, NULL, out, job, err);
}

void rt_error_format(const rt_error *err, char *buf, size_t n)
{
    int file = (int)sizeof err->file, msg = (int)sizeof err->message;
    if (!buf || n == 0)
        return;
    if (!err)
        buf[0] = '\0';
    else if (err->line > 0 && err->column > 0)
        snprintf(buf, n, "%.*s:%d:%d: %.*s", file, err->file, err->line, err->column, msg, err->message);
    else if (err->line > 0)
        snprintf(buf, n, "%.*s:%d: %.*s", file, err->file, err->line, msg, err->message);
    else
        snprintf(buf, n, "%.*s: %.*s", file, err->file, msg, err->message);
}
