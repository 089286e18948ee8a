/* Escaping for messages (see escape.h). */
#include <string.h>
#include "escape.h"

/* The length of the UTF-8 character of code point U+00A0 or above that
 * starts at p, or 0 if none does (a NUL ends every sequence). */
static size_t utf8_length(const unsigned char *p)
{
    unsigned long cp;
    size_t len, i;
    if (p[0] >= 0xC2 && p[0] <= 0xDF)
        len = 2, cp = p[0] & 0x1Fu;
    else if (p[0] >= 0xE0 && p[0] <= 0xEF)
        len = 3, cp = p[0] & 0x0Fu;
    else if (p[0] >= 0xF0 && p[0] <= 0xF4)
        len = 4, cp = p[0] & 0x07u;
    else
        return 0;
    for (i = 1; i < len; i++) {
        if ((p[i] & 0xC0) != 0x80)
            return 0;
        cp = cp << 6 | (p[i] & 0x3Fu);
    }
    if (cp < 0xA0 || (len == 3 && cp < 0x800) || (len == 4 && cp < 0x10000) ||
        (cp >= 0xD800 && cp <= 0xDFFF) || cp > 0x10FFFF)
        return 0;
    return len;
}

const char *rt_cli_escape(const char *s, char *buf, size_t n)
{
    static const char hex[] = "0123456789ABCDEF";
    const unsigned char *p = (const unsigned char *)s;
    size_t o = 0;
    if (n < 4) {
        if (n > 0)
            buf[0] = '\0';
        return buf;
    }
    while (*p) {
        size_t len = *p >= 0x20 && *p < 0x7f ? 1 : utf8_length(p);
        size_t out = len ? len : 4;
        /* room for this piece, and for "..." should anything follow it */
        if (o + out + (p[len ? len : 1] ? 3 : 0) > n - 1) {
            memcpy(buf + o, "...", 3);
            o += 3;
            break;
        }
        if (len) {
            memcpy(buf + o, p, len);
            p += len;
        } else {
            buf[o] = '\\';
            buf[o + 1] = 'x';
            buf[o + 2] = hex[*p >> 4];
            buf[o + 3] = hex[*p & 15];
            p++;
        }
        o += out;
    }
    buf[o] = '\0';
    return buf;
}
