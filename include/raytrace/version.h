/* The version of the headers and of the library, given once here: the three
 * numbers below. Everything else (RT_VERSION_STRING, RT_VERSION_NUMBER,
 * rt_version(), `raytrace-cli --version`, raytrace.pc) is made from them. */
#ifndef RAYTRACE_VERSION_H
#define RAYTRACE_VERSION_H

#include "api.h"

#define RT_VERSION_MAJOR 0
#define RT_VERSION_MINOR 1
#define RT_VERSION_PATCH 0

/* MAJOR * 10000 + MINOR * 100 + PATCH, for comparisons in the preprocessor
 * (#if RT_VERSION_NUMBER >= 100). */
#define RT_VERSION_NUMBER (RT_VERSION_MAJOR * 10000 + RT_VERSION_MINOR * 100 + RT_VERSION_PATCH)

/* "MAJOR.MINOR.PATCH"; RT_VERSION is the same (its first name). */
#define RT_VERSION_TEXT_(a, b, c) #a "." #b "." #c
#define RT_VERSION_TEXT(a, b, c) RT_VERSION_TEXT_(a, b, c)
#define RT_VERSION_STRING RT_VERSION_TEXT(RT_VERSION_MAJOR, RT_VERSION_MINOR, RT_VERSION_PATCH)
#define RT_VERSION RT_VERSION_STRING

#ifdef __cplusplus
extern "C" {
#endif

/* The library's own RT_VERSION_STRING and RT_VERSION_NUMBER, those it was
 * built with: a program linked to another build than its headers' can tell
 * (rt_version_number() != RT_VERSION_NUMBER). */
RT_API const char *rt_version(void);
RT_API int rt_version_number(void);

#ifdef __cplusplus
}
#endif

#endif
