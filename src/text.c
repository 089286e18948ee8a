/* What the library's text readers share: numbers, errors, whole files. */
#include <errno.h>
#include <locale.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "alloc_internal.h"
#include "file_internal.h"
#include "text_internal.h"

#define READ_CHUNK 4096

bool rti_equal_nocase(const char *s, size_t n, const char *lit)
{
    size_t i;
    if (strlen(lit) != n)
        return false;
    for (i = 0; i < n; i++) {
        unsigned char c = (unsigned char)s[i];
        if (c >= 'A' && c <= 'Z')
            c = (unsigned char)(c - 'A' + 'a');
        if (c != (unsigned char)lit[i])
            return false;
    }
    return true;
}

/* ---- numbers ---- */

/* [+-]? (inf | infinity | nan | nan(...)), any case: what strtod reads as
 * non-finite. */
static bool is_nonfinite_word(const char *s, size_t n)
{
    if (n && (*s == '+' || *s == '-')) {
        s++;
        n--;
    }
    if (rti_equal_nocase(s, n, "inf") || rti_equal_nocase(s, n, "infinity") || rti_equal_nocase(s, n, "nan"))
        return true;
    return n >= 5 && rti_equal_nocase(s, 4, "nan(") && s[n - 1] == ')';
}

size_t rti_skip_digits(const char *s, size_t i, size_t n, bool hex)
{
    while (i < n && (hex ? rti_is_hex((unsigned char)s[i]) : rti_is_digit((unsigned char)s[i])))
        i++;
    return i;
}

/* True if s[0..n) is exactly a C floating constant or integer, optionally
 * signed: so strtod is only ever asked about text it reads to the end. */
static bool number_syntax(const char *s, size_t n)
{
    size_t i = 0, j, digits;
    bool hex;
    char exp;
    if (i < n && (s[i] == '+' || s[i] == '-'))
        i++;
    hex = i + 1 < n && s[i] == '0' && (s[i + 1] == 'x' || s[i + 1] == 'X');
    if (hex)
        i += 2;
    j = rti_skip_digits(s, i, n, hex);
    digits = j - i;
    i = j;
    if (i < n && s[i] == '.') {
        j = rti_skip_digits(s, i + 1, n, hex);
        digits += j - i - 1;
        i = j;
    }
    if (digits == 0)
        return false;
    exp = hex ? 'p' : 'e';
    if (i < n && (s[i] == exp || s[i] == exp - 'a' + 'A')) {
        i++;
        if (i < n && (s[i] == '+' || s[i] == '-'))
            i++;
        j = rti_skip_digits(s, i, n, false);
        if (j == i)
            return false;
        i = j;
    }
    return i == n;
}

/* strtod sees a NUL-terminated copy whose syntax was checked first, with
 * '.' replaced by the locale's decimal point (strtod follows LC_NUMERIC;
 * the formats do not). */
rti_number rti_number_scan(const char *s, size_t n, rt_real *out)
{
    char buf[RTI_NUMBER_MAX + 1];
    char *end, *dot;
    const char *point;
    unsigned char c0 = n ? (unsigned char)s[0] : 0;
    double d;
    if (is_nonfinite_word(s, n))
        return RTI_NUMBER_NONFINITE;
    if (!rti_is_digit(c0) && c0 != '+' && c0 != '-' && c0 != '.')
        return RTI_NUMBER_NONE;
    if (n > RTI_NUMBER_MAX || !number_syntax(s, n))
        return RTI_NUMBER_MALFORMED;
    memcpy(buf, s, n);
    buf[n] = '\0';
    point = localeconv()->decimal_point;
    if (point && point[0] && point[0] != '.' && !point[1] && (dot = strchr(buf, '.')) != NULL)
        *dot = point[0];
    d = strtod(buf, &end);
    if (end != buf + n)
        return RTI_NUMBER_MALFORMED;
    if (!(fabs(d) <= (double)RT_REAL_MAX))
        return RTI_NUMBER_RANGE;
    *out = (rt_real)d;
    return RTI_NUMBER_OK;
}

/* ---- errors ---- */

void rti_error_init(rt_error *err, const char *name)
{
    size_t i;
    if (!name)
        name = "<input>";
    for (i = 0; i + 1 < sizeof err->file && name[i]; i++)
        err->file[i] = name[i];
    err->file[i] = '\0';
    err->line = 0;
    err->column = 0;
    err->message[0] = '\0';
}

void rti_error_vset(rt_error *err, int line, int column, const char *fmt, va_list ap)
{
    err->line = line;
    err->column = column;
    vsnprintf(err->message, sizeof err->message, fmt, ap);
}

rt_status rti_error_at(rt_error *err, int line, int column, rt_status st, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    rti_error_vset(err, line, column, fmt, ap);
    va_end(ap);
    return st;
}

rt_status rti_out_of_memory(rt_error *err)
{
    return rti_error_at(err, 0, 0, RT_ERR_NO_MEMORY, "out of memory");
}

rt_status rti_cancelled(rt_error *err)
{
    return rti_error_at(err, 0, 0, RT_ERR_CANCELLED, "cancelled");
}

/* ---- files ---- */

rt_status rti_stream_read(FILE *f, const rti_file_limits *lim, const rt_allocator *a, const char *what,
                          char **data, size_t *len, size_t *cap, rt_error *err)
{
    size_t max = lim->max;
    for (;;) {
        size_t n;
        if (*len == *cap) {
            size_t new_cap = *cap ? (*cap <= max / 2 ? *cap * 2 : max + 1) : READ_CHUNK;
            char *p = new_cap > *cap ? a->fn(a->ud, *data, *cap, new_cap) : NULL;
            if (!p)
                return rti_out_of_memory(err);
            *data = p;
            *cap = new_cap;
        }
        if (lim->cancel && lim->cancel(lim->cancel_ud))
            return rti_cancelled(err);
        errno = 0;
        n = fread(*data + *len, 1, *cap - *len, f);
        *len += n;
        if (*len > max)
            return rti_error_at(err, 0, 0, RT_ERR_INPUT_TOO_LARGE, "larger than the limit of %lu bytes for %s",
                                (unsigned long)max, what);
        if (ferror(f)) {
#ifdef EINTR
            /* a signal interrupted a read that waited (a pipe, a terminal):
             * the loop asks cancel, then reads on */
            if (errno == EINTR) {
                clearerr(f);
                continue;
            }
#endif
            return rti_error_at(err, 0, 0, RT_ERR_IO, "cannot read: %s", errno ? strerror(errno) : "read error");
        }
        if (feof(f))
            return RT_OK;
    }
}

rt_status rti_file_read(const char *path, const rti_file_limits *lim, const rt_allocator *a, const char *what,
                        char **data, size_t *len, size_t *cap, rt_error *err)
{
    rt_status st;
    FILE *f;
    *data = NULL;
    *len = *cap = 0;
    errno = 0;
    f = rt_file_open(path, "rb");
    if (!f)
        return rti_error_at(err, 0, 0, RT_ERR_IO, "cannot open: %s", errno ? strerror(errno) : "unknown error");
    st = rti_stream_read(f, lim, a, what, data, len, cap, err);
    fclose(f); /* read-only: nothing to lose if closing fails */
    return st;
}
