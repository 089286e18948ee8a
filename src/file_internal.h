/* Opening a file by its UTF-8 name: fopen, or on Windows _wfopen of the
 * name in UTF-16 (the C runtime's fopen takes names in the ANSI code page,
 * so a name outside it would not open). Used by every reader and writer of
 * a named file. */
#ifndef RTI_FILE_INTERNAL_H
#define RTI_FILE_INTERNAL_H

#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>
#include "hidden_internal.h"

RTI_HIDDEN_BEGIN

/* fopen(path, mode), by UTF-8 name; NULL with errno set on failure (EINVAL
 * for a name that is not UTF-8 on Windows). */
FILE *rti_file_open(const char *path, const char *mode);

#ifdef _WIN32
#include <wchar.h>
/* path (UTF-8) as UTF-16 in w, n units; false if it is not UTF-8 or does
 * not fit. */
bool rti_path_wide(const char *path, wchar_t *w, size_t n);
#endif

RTI_HIDDEN_END

#endif
