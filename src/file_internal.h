/* File names in UTF-8: rt_file_open (raytrace/file.h), used by every reader
 * and writer of a named file, and on Windows the name's UTF-16 form. */
#ifndef RTI_FILE_INTERNAL_H
#define RTI_FILE_INTERNAL_H

#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>
#include "hidden_internal.h"
#include "raytrace/file.h"

RTI_HIDDEN_BEGIN

#ifdef _WIN32
#include <wchar.h>
/* path (UTF-8) as UTF-16 in w, n units; false if it is not UTF-8 or does
 * not fit. */
bool rti_path_wide(const char *path, wchar_t *w, size_t n);
#endif

RTI_HIDDEN_END

#endif
