/* rt_status: what a fallible library call returns, and rt_error: where a
 * problem in a scene file was found.
 *
 * The library never prints and never exits; it returns one of these codes and
 * the caller decides what to say. rt_status_string names each code. */
#ifndef RAYTRACE_STATUS_H
#define RAYTRACE_STATUS_H

#include "api.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum rt_status {
    RT_OK = 0,
    RT_ERR_NO_MEMORY,        /* an allocation failed; nothing was changed */
    RT_ERR_INVALID_ARGUMENT, /* NaN/Inf, zero-length vector, radius <= 0, ... */
    RT_ERR_TOO_LARGE,        /* a size does not fit the library's limits */
    RT_ERR_NOT_COMMITTED,    /* the scene changed since rt_scene_commit */
    RT_ERR_IO,               /* a file could not be opened, read or written */
    RT_ERR_FORMAT,           /* an image file is malformed or unsupported */
    RT_ERR_PARSE,            /* a scene file is malformed (see rt_error) */
    RT_ERR_CANCELLED,        /* a cancel or progress callback asked to stop */
    RT_ERR_INPUT_TOO_LARGE   /* an input is longer than the caller's byte limit */
} rt_status;

/* Asked by long calls (rendering, reading and committing a scene) every few
 * milliseconds of work: a non-zero return stops the call, which then returns
 * RT_ERR_CANCELLED and leaves nothing half-made. It must not call back into
 * the library on the object being worked on. */
typedef int (*rt_cancel_fn)(void *ud);

/* A short, static English description of st; never NULL. */
RT_API const char *rt_status_string(rt_status st);

/* Where a scene-file problem is and what it is. line and column count from 1
 * (0 when the problem belongs to the whole file, as with "no objects");
 * file is the name the caller gave, truncated to fit. */
typedef struct rt_error {
    char file[256];
    int line;
    int column;
    char message[256];
} rt_error;

#ifdef __cplusplus
}
#endif

#endif
