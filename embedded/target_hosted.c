/* Platform layer of the on-target test on an operating system (host
 * builds, the -m32 build): stdio, exit(), and the stack probe on a window
 * of the process stack below the caller (faulted in first). */
#include "target_io.h"

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define PROBE_BYTES (48 * 1024)
#define PATTERN 0x5aa5c33cu

const char emb_platform[] = "hosted";

void emb_write(const char *s) { fputs(s, stdout); fflush(stdout); }

void emb_exit(int status) { exit(status); }

/* Makes the stack pages below the caller resident (a deep frame touching
 * every page), so that painting below the stack pointer stays inside the
 * mapped stack. */
static __attribute__((noinline)) void touch_stack(void)
{
    volatile unsigned char buf[PROBE_BYTES + 8192];
    for (size_t i = 0; i < sizeof buf; i += 256) buf[i] = 0;
}

static __attribute__((noinline)) uintptr_t stack_pointer(void)
{
    return (uintptr_t)__builtin_frame_address(0);
}

static __attribute__((noinline)) void paint(uint32_t *lo, uint32_t *hi)
{
    for (volatile uint32_t *p = lo; p < hi; ++p) *p = PATTERN;
}

/* Painting below the stack pointer is what memcheck and ASan rightly
 * report: under them (tools/ci-hardening.sh) the probe is skipped. */
#if defined(__SANITIZE_ADDRESS__)
#  define EMB_SANITIZED 1
#elif defined(__has_feature)
#  if __has_feature(address_sanitizer) || __has_feature(memory_sanitizer)
#    define EMB_SANITIZED 1
#  endif
#endif
#ifndef EMB_SANITIZED
#  define EMB_SANITIZED 0
#endif

size_t emb_stack_used(void (*fn)(void *), void *arg)
{
    if (EMB_SANITIZED || getenv("CCS_UNDER_VALGRIND")) {
        fn(arg);
        return 0;
    }
    touch_stack();
    /* The probe window: PROBE_BYTES below this frame, past a margin for
     * paint()'s own frame. */
    uintptr_t sp = stack_pointer() & ~(uintptr_t)15;
    uint32_t *hi = (uint32_t *)(sp - 512), *lo = (uint32_t *)(sp - 512 - PROBE_BYTES);
    paint(lo, hi);
    fn(arg);
    uint32_t *p = lo;
    while (p < hi && *p == PATTERN) ++p;
    return (size_t)(sp - (uintptr_t)p);
}
