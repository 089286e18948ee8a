/* The library's shared internals (the rti_ tier) get hidden visibility
 * where the compiler has it: an internal header opens its declarations with
 * RTI_HIDDEN_BEGIN and closes them with RTI_HIDDEN_END, after its
 * #includes (a public header included inside would be hidden too). The
 * exported-symbol check (tools/check_exports.sh) then finds only the
 * public API with default visibility. RTI_INLINE marks the functions that
 * must be inlined. */
#ifndef RTI_HIDDEN_INTERNAL_H
#define RTI_HIDDEN_INTERNAL_H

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

#endif
