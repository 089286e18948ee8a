/* A stateless 32-bit integer hash, shared by the sampler (jitter) and the
 * output writer (temporary names). */
#ifndef RT_HASH_INTERNAL_H
#define RT_HASH_INTERNAL_H

#include <stdint.h>
#include "hidden_internal.h"

RTI_HIDDEN_BEGIN

/* xorshift-multiply rounds: every input bit reaches every output bit. The
 * constants fix the sample positions, so changing them changes images. */
static inline uint32_t rti_hash32(uint32_t x)
{
    x ^= x >> 16;
    x *= 0x21f0aaadU;
    x ^= x >> 15;
    x *= 0x735a2d97U;
    x ^= x >> 15;
    return x & 0xffffffffU;
}

RTI_HIDDEN_END

#endif
