/* The library's shared internals (the rti_ tier) get hidden visibility
 * where the compiler has it: an internal header opens its declarations with
 * RTI_HIDDEN_BEGIN and closes them with RTI_HIDDEN_END, after its
 * #includes (a public header included inside would be hidden too). The
 * exported-symbol check (tools/check_exports.sh) then finds only the
 * public API with default visibility. RTI_INLINE marks the functions that
 * must be inlined. */
#ifndef RTI_HIDDEN_INTERNAL_H
#define RTI_HIDDEN_INTERNAL_H

/* a C library header first, so that its macros (__GLIBC__) are known below */
#include <limits.h>

#if defined(__GNUC__) && __GNUC__ >= 4 && !defined(__TINYC__) && !defined(_WIN32)
#define RTI_HIDDEN_BEGIN _Pragma("GCC visibility push(hidden)")
#define RTI_HIDDEN_END _Pragma("GCC visibility pop")
#else
#define RTI_HIDDEN_BEGIN
#define RTI_HIDDEN_END
#endif

/* For the small functions a vectorised loop calls: gcc and clang inline
 * them even when called from several places (else the loop stays scalar). */
#if defined(__GNUC__) && !defined(__TINYC__)
#define RTI_INLINE static inline __attribute__((always_inline))
#else
#define RTI_INLINE static inline
#endif

/* RTI_SIMD before a loop over lanes tells gcc and clang (with
 * -fopenmp-simd) to vectorise it: its iterations are independent. */
#if defined(__GNUC__) && !defined(__TINYC__)
#define RTI_SIMD _Pragma("omp simd")
/* the same for a loop that ors lanes' bits into the variable m */
#define RTI_SIMD_OR_M _Pragma("omp simd reduction(|:m)")
/* and one that adds them into m */
#define RTI_SIMD_SUM_M _Pragma("omp simd reduction(+:m)")
#else
#define RTI_SIMD
#define RTI_SIMD_OR_M
#define RTI_SIMD_SUM_M
#endif

/* RTI_LANES marks the loops over a batch's lanes. On x86-64 with gcc and
 * an ifunc-capable loader (glibc), each is also compiled for AVX2 and the
 * loader picks that copy on a processor that has it: 4 doubles a vector
 * instead of 2, with the same operations in the same order (no FMA:
 * -ffp-contract=off), so the same bits. RT_ISA_PORTABLE (make
 * ISA=portable) keeps the portable copy alone, as do other compilers
 * (clang 14 gives each copy's resolver external linkage, which the
 * exported-symbol check refuses). */
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(__TINYC__) && \
    defined(__linux__) && defined(__GLIBC__) && !defined(RT_ISA_PORTABLE)
#define RTI_LANES __attribute__((target_clones("avx2", "default")))
#else
#define RTI_LANES
#endif

#endif
