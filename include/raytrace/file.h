/* Opening a file by its UTF-8 name, as the library does for every file it
 * reads or writes: fopen, or on Windows _wfopen of the name in UTF-16 (the C
 * runtime's fopen takes names in the ANSI code page, which cannot hold
 * every name). A program that passes the library UTF-8 names opens its own
 * files the same way with rt_file_open. */
#ifndef RAYTRACE_FILE_H
#define RAYTRACE_FILE_H

#include <stdio.h>
#include "api.h"

#ifdef __cplusplus
extern "C" {
#endif

/* fopen(path, mode) by UTF-8 name; NULL with errno set on failure (EINVAL
 * on Windows for a name that is not UTF-8). */
RT_API FILE *rt_file_open(const char *path, const char *mode);

#ifdef __cplusplus
}
#endif

#endif
