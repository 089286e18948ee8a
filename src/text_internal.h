/* What the library's text readers share (scene files, scene_file.c; model
 * files, mesh_obj.c): byte classes, numbers read the same whatever the
 * locale, errors at a line and column, and reading a whole file under a
 * size limit. */
#ifndef RTI_TEXT_INTERNAL_H
#define RTI_TEXT_INTERNAL_H

#include <stdarg.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>
#include "raytrace/alloc.h"
#include "raytrace/real.h"
#include "raytrace/status.h"
#include "hidden_internal.h"

RTI_HIDDEN_BEGIN

/* Space, tab, CR, VT and FF: what separates tokens on a line. */
RTI_INLINE bool rti_is_blank(unsigned char c)
{
    return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

RTI_INLINE bool rti_is_digit(unsigned char c)
{
    return c >= '0' && c <= '9';
}

RTI_INLINE bool rti_is_hex(unsigned char c)
{
    return rti_is_digit(c) || (c >= 'a' && c <= 'f') || (c >= 'A' && c <= 'F');
}

RTI_INLINE bool rti_is_alpha(unsigned char c)
{
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z');
}

/* The end of the run of decimal (or hexadecimal) digits of s[0..n) from i. */
size_t rti_skip_digits(const char *s, size_t i, size_t n, bool hex);

/* s[0..n) equals the lowercase lit, ignoring the case of s. */
bool rti_equal_nocase(const char *s, size_t n, const char *lit);

/* The longest number token read. */
#define RTI_NUMBER_MAX 256

typedef enum rti_number {
    RTI_NUMBER_OK,
    RTI_NUMBER_NONE,      /* not a number at all: a word */
    RTI_NUMBER_MALFORMED,
    RTI_NUMBER_NONFINITE,
    RTI_NUMBER_RANGE      /* beyond RT_REAL_MAX */
} rti_number;

/* Reads s[0..n) as a C decimal or hexadecimal floating constant or integer,
 * optionally signed, into *out: the same value in any locale. */
rti_number rti_number_scan(const char *s, size_t n, rt_real *out);

/* err names the input (NULL: "<input>"), at no line, with no message. */
void rti_error_init(rt_error *err, const char *name);

/* Sets err's line, column and message. */
void rti_error_vset(rt_error *err, int line, int column, const char *fmt, va_list ap);

/* The same, returning st. */
rt_status rti_error_at(rt_error *err, int line, int column, rt_status st, const char *fmt, ...)
#if defined(__GNUC__) || defined(__clang__)
    __attribute__((format(printf, 5, 6)))
#endif
    ;

rt_status rti_out_of_memory(rt_error *err);
rt_status rti_cancelled(rt_error *err);

/* How a whole file is read: at most max bytes, asking cancel (may be NULL)
 * between chunks. */
typedef struct rti_file_limits {
    size_t max;
    rt_cancel_fn cancel;
    void *cancel_ud;
} rti_file_limits;

/* Reads the file at path whole into *data (*len bytes in a block of *cap,
 * from a; the caller frees it), refusing a file over the limit as soon as it
 * is: RT_ERR_IO (it cannot be opened or read), RT_ERR_INPUT_TOO_LARGE (err
 * says "larger than the limit of N bytes for WHAT"), RT_ERR_CANCELLED,
 * RT_ERR_NO_MEMORY; err's name is left as the caller set it. */
rt_status rti_file_read(const char *path, const rti_file_limits *lim, const rt_allocator *a, const char *what,
                        char **data, size_t *len, size_t *cap, rt_error *err);

/* The same from an open stream, read to its end (RT_ERR_IO if reading
 * fails); the stream is left open. */
rt_status rti_stream_read(FILE *f, const rti_file_limits *lim, const rt_allocator *a, const char *what,
                          char **data, size_t *len, size_t *cap, rt_error *err);

RTI_HIDDEN_END

#endif
