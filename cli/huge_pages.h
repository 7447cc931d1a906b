// Transparent huge pages for the tool's big arrays. A tessellation touches
// tens of megabytes once; at 4 KiB a page that is thousands of page faults
// (about 2 us each here, 8 % of the CPU time of a big run). Linux and glibc
// only; elsewhere, or where the kernel says no, nothing changes.
#ifndef CCS_CLI_HUGE_PAGES_H
#define CCS_CLI_HUGE_PAGES_H

#include <cstddef>

namespace ccs_cli {

// Makes this thread's malloc heap (the main one, when called from main's
// thread) grow in 64 MiB steps advised for huge pages, and keeps blocks up
// to 32 MiB (glibc's most) in it rather than in mappings of their own.
void use_huge_page_heap();

// Advises the 2 MiB-aligned part of [p, p + bytes) for huge pages.
void advise_huge_pages(void *p, size_t bytes);

}  // namespace ccs_cli

#endif
