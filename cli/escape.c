/* Escaping for messages (see escape.h): the library's rule, for C strings. */
#include <string.h>
#include "raytrace.h"
#include "escape.h"

const char *rt_cli_escape(const char *s, char *buf, size_t n)
{
    return rt_text_escape(s, strlen(s), buf, n);
}
