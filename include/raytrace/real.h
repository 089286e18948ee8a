/* rt_real: the one floating-point type of the library.
 *
 * double by default; float when the library and its users are compiled with
 * -DRT_REAL_FLOAT (make REAL=float, and the raytrace.pc of such a build says so).
 * The rt_r* macros pick the libm function of the matching precision, and
 * RT_REAL_EPSILON is the type's machine epsilon, from which every tolerance in
 * the library and its tests is derived. */
#ifndef RAYTRACE_REAL_H
#define RAYTRACE_REAL_H

#include <float.h>
#include <math.h>

#ifdef __cplusplus
extern "C" {
#endif

#ifdef RT_REAL_FLOAT
typedef float rt_real;
#define RT_REAL_EPSILON FLT_EPSILON
#define RT_REAL_MAX FLT_MAX
#define RT_REAL_MIN FLT_MIN
#define RT_REAL_NAME "float"
#define rt_real_sqrt(x) sqrtf(x)
#define rt_real_fabs(x) fabsf(x)
#define rt_real_pow(x, y) powf(x, y)
#define rt_real_sin(x) sinf(x)
#define rt_real_cos(x) cosf(x)
#define rt_real_tan(x) tanf(x)
#define rt_real_floor(x) floorf(x)
#define rt_real_copysign(x, y) copysignf(x, y)
#else
typedef double rt_real;
#define RT_REAL_EPSILON DBL_EPSILON
#define RT_REAL_MAX DBL_MAX
#define RT_REAL_MIN DBL_MIN
#define RT_REAL_NAME "double"
#define rt_real_sqrt(x) sqrt(x)
#define rt_real_fabs(x) fabs(x)
#define rt_real_pow(x, y) pow(x, y)
#define rt_real_sin(x) sin(x)
#define rt_real_cos(x) cos(x)
#define rt_real_tan(x) tan(x)
#define rt_real_floor(x) floor(x)
#define rt_real_copysign(x, y) copysign(x, y)
#endif

#define RT_PI ((rt_real)3.14159265358979323846)
#define RT_INFINITY ((rt_real)HUGE_VAL)

/* True when x is neither NaN nor infinite (without relying on isfinite's
 * handling of excess precision). */
static inline int rt_real_is_finite(rt_real x)
{
    return x == x && x - x == 0;
}

#ifdef __cplusplus
}
#endif

#endif
