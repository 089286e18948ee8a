/* RT_API: the mark of every function the library exports.
 *
 * The library is compiled with -fvisibility=hidden where the compiler has
 * it (gcc and clang on ELF targets), so that a shared libraytrace.so
 * exports the functions declared RT_API in these headers and nothing else:
 * the internal tier stays internal, calls inside the library bind directly
 * and the symbol table is the API (tools/check_shared.sh checks this with
 * nm -D). Elsewhere RT_API is empty and every external symbol is visible,
 * as in any static library. */
#ifndef RAYTRACE_API_H
#define RAYTRACE_API_H

#if defined(__GNUC__) && __GNUC__ >= 4 && !defined(__TINYC__) && !defined(_WIN32)
#define RT_API __attribute__((visibility("default")))
#else
#define RT_API
#endif

#endif
