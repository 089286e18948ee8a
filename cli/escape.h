/* Text from the command line or the file system, made safe to print.
 *
 * Option values and paths are the user's bytes: they may hold terminal
 * escape sequences or invalid UTF-8. Every message that echoes one passes it
 * through rt_cli_escape first, which is the library's rt_text_escape, the
 * rule the scene parser quotes its tokens by: printable ASCII and
 * well-formed UTF-8 characters from U+00A0 up are kept, every other byte
 * (controls, DEL, the C1 controls U+0080..U+009F, invalid, overlong or
 * surrogate sequences) is written as \xHH. */
#ifndef RT_CLI_ESCAPE_H
#define RT_CLI_ESCAPE_H

#include <stddef.h>

/* Room for a path or value as messages show it (longer ones end in "..."). */
#define RT_CLI_PATH_SHOWN 256

/* Writes s, escaped, into buf of size n (n >= 4) and returns buf. Text that
 * does not fit is cut at a character or escape and ends with "...". */
const char *rt_cli_escape(const char *s, char *buf, size_t n);

#endif
