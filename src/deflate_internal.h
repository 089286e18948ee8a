/* A zlib stream (RFC 1950) of deflate data (RFC 1951), compressed as it is
 * written, in bounded memory: LZ77 over a 32 KiB window with hash chains
 * and lazy matching, each block coded with dynamic Huffman codes, the fixed
 * codes or stored, whichever is smallest. The compressed bytes go to a sink
 * in pieces of at most RTI_DEFLATE_OUT bytes (the PNG writer makes each an
 * IDAT chunk). */
#ifndef RTI_DEFLATE_INTERNAL_H
#define RTI_DEFLATE_INTERNAL_H

#include <stddef.h>
#include <stdint.h>
#include "raytrace/alloc.h"
#include "raytrace/status.h"
#include "hidden_internal.h"

RTI_HIDDEN_BEGIN

/* The most bytes one sink call receives. */
#define RTI_DEFLATE_OUT 65536

/* Receives n (1 .. RTI_DEFLATE_OUT) compressed bytes; a status other than
 * RT_OK stops the stream and is what its later calls return. */
typedef rt_status (*rti_deflate_sink)(void *ud, const unsigned char *data, size_t n);

typedef struct rti_deflate rti_deflate;

/* A new stream into sink, its memory (some 450 KiB, whatever is written)
 * from alloc. RT_ERR_NO_MEMORY if it cannot be had. */
rt_status rti_deflate_open(rti_deflate **out, const rt_allocator *alloc, rti_deflate_sink sink, void *ud);

/* Appends n bytes of data; the sink is called whenever a piece is full. */
rt_status rti_deflate_write(rti_deflate *z, const unsigned char *data, size_t n);

/* Ends the stream: the last block, the Adler-32 trailer, the last piece. */
rt_status rti_deflate_finish(rti_deflate *z);

/* Frees the stream (finished or not; NULL is ignored). */
void rti_deflate_close(rti_deflate *z);

/* The Adler-32 checksum of n more bytes after adler (1 for none). */
uint32_t rti_adler32(uint32_t adler, const unsigned char *p, size_t n);

RTI_HIDDEN_END

#endif
