/* The arena over caller memory every build uses: persistent data from the
 * front, scratch from the back, 8-byte aligned. A split arena (fbase set)
 * takes its front from a region of its own: a topology is laid out in the
 * caller's topology block while its scratch comes from another. */
#include "ccs_internal.h"

#define ALIGN8(x) (((x) + 7u) & ~(size_t)7u)

void *ccs__front(ccs_arena *a, size_t bytes)
{
    bytes = ALIGN8(bytes);
    size_t room = a->fbase ? a->fcap - a->front : a->cap - a->front - a->back;
    if (a->failed || bytes > room) { a->failed = 1; return NULL; }
    void *p = (a->fbase ? a->fbase : a->base) + a->front;
    a->front += bytes;
    return p;
}

void *ccs__back(ccs_arena *a, size_t bytes)
{
    bytes = ALIGN8(bytes);
    size_t room = a->fbase ? a->cap - a->back : a->cap - a->front - a->back;
    if (a->failed || bytes > room) { a->failed = 1; return NULL; }
    a->back += bytes;
    return a->base + a->cap - a->back;
}
