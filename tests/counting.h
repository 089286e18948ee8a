/* counting.h: an allocator for the tests that counts what is live and can
 * fail its k-th request, so a test can fail every allocation of a call in
 * turn and check that each failure is reported and leaks nothing. */
#ifndef RT_TEST_COUNTING_H
#define RT_TEST_COUNTING_H

#include <stdlib.h>
#include <string.h>
#include "raytrace/alloc.h"

typedef struct counting {
    long allocations; /* calls that asked for memory */
    long fail_at;     /* fail the fail_at-th such call (0: never) */
    long blocks;      /* live blocks */
    long long bytes;  /* live bytes, by the sizes the library states */
    long long most;   /* the most bytes live at once */
} counting;

static void *counting_alloc(void *ud, void *ptr, size_t old_size, size_t new_size)
{
    counting *c = ud;
    void *p;
    if (new_size == 0) {
        if (ptr) {
            c->blocks--;
            c->bytes -= (long long)old_size;
            free(ptr);
        }
        return NULL;
    }
    if (++c->allocations == c->fail_at)
        return NULL;
    p = realloc(ptr, new_size);
    if (!p)
        return NULL;
    if (!ptr)
        c->blocks++;
    c->bytes += (long long)new_size - (long long)(ptr ? old_size : 0);
    c->most = c->bytes > c->most ? c->bytes : c->most;
    return p;
}

static rt_allocator counting_allocator(counting *c)
{
    rt_allocator a;
    memset(c, 0, sizeof *c);
    a.fn = counting_alloc;
    a.ud = c;
    return a;
}

#endif
