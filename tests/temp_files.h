/* temp_files.h: a test program's scratch files, named
 * "$BUILD/<TEMP_FILE_PREFIX>_<name>" (the current directory without BUILD).
 * Define TEMP_FILE_PREFIX before including it. */
#ifndef RT_TEST_TEMP_FILES_H
#define RT_TEST_TEMP_FILES_H

#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>

/* The path of scratch file name, in one of four rotating buffers (so a
 * call may hold up to four at once). */
static inline const char *temp_path(const char *name)
{
    static char buf[4][512];
    static int next;
    const char *dir = getenv("BUILD");
    char *p = buf[next++ % 4];
    sprintf(p, "%.400s/%s_%.64s", dir && *dir ? dir : ".", TEMP_FILE_PREFIX, name);
    return p;
}

static inline bool file_exists(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (f)
        fclose(f);
    return f != NULL;
}

#endif
