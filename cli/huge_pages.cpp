#include "huge_pages.h"

#include <cstdint>
#include <cstdlib>

#if defined(__linux__) && defined(__GLIBC__)
#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>
#define CCS_HUGE_PAGES 1
#endif

namespace ccs_cli {

namespace {
constexpr uintptr_t kHuge = uintptr_t(2) << 20;
}

void advise_huge_pages(void *p, size_t bytes)
{
#ifdef CCS_HUGE_PAGES
    const uintptr_t a = (reinterpret_cast<uintptr_t>(p) + kHuge - 1) & ~(kHuge - 1);
    const uintptr_t b = (reinterpret_cast<uintptr_t>(p) + bytes) & ~(kHuge - 1);
    if (b > a) madvise(reinterpret_cast<void *>(a), b - a, MADV_HUGEPAGE);
#else
    (void)p;
    (void)bytes;
#endif
}

void use_huge_page_heap()
{
#ifdef CCS_HUGE_PAGES
    const int pad = 64 << 20;
    if (!mallopt(M_MMAP_THRESHOLD, 32 << 20) || !mallopt(M_TRIM_THRESHOLD, 2 * pad) || !mallopt(M_TOP_PAD, pad))
        return;
    // Grow the heap now (a block and its release: the top stays, untrimmed)
    // and advise what it gained; later growth is advised by nobody, which
    // costs only speed.
    const uintptr_t top0 = reinterpret_cast<uintptr_t>(sbrk(0));
    void *volatile block = std::malloc(kHuge);  // volatile: not elided
    std::free(block);
    const uintptr_t top1 = reinterpret_cast<uintptr_t>(sbrk(0));
    if (top0 != uintptr_t(-1) && top1 > top0) advise_huge_pages(reinterpret_cast<void *>(top0), top1 - top0);
#endif
}

}  // namespace ccs_cli
