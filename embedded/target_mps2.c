/* Platform layer of the on-target test on a bare-metal Cortex-M: the
 * vector table, reset handler (data, bss, FPU enable), ARM semihosting
 * (SYS_WRITE0, SYS_EXIT) for output and exit status under
 * qemu-system-arm -semihosting, and the stack probe over the linker
 * script's stack region (mps2.ld). Boards: QEMU's MPS2 AN386 (Cortex-M4F)
 * and AN500 (Cortex-M7); nothing here is board-specific beyond the memory
 * map in mps2.ld. */
#include "target_io.h"

#include <stdint.h>
#include <string.h>

#define PATTERN 0x5aa5c33cu

extern uint32_t _sidata[], _sdata[], _edata[], _sbss[], _ebss[];
extern uint32_t __stack_limit[], __stack_top[];

int main(void);
void Reset_Handler(void);
void Fault_Handler(void);

#if defined(__ARM_FP)
const char emb_platform[] = "Cortex-M, FPU on";
#else
const char emb_platform[] = "Cortex-M, no FPU";
#endif

/* Semihosting: operation in r0, argument in r1, BKPT 0xAB on M profile. */
static int semihost(int op, const void *arg)
{
    register int r0 __asm__("r0") = op;
    register const void *r1 __asm__("r1") = arg;
    __asm__ volatile("bkpt 0xab" : "+r"(r0) : "r"(r1) : "memory");
    return r0;
}

#define SYS_WRITE0 0x04
#define SYS_EXIT 0x18
#define ADP_Stopped_ApplicationExit 0x20026
#define ADP_Stopped_RunTimeErrorUnknown 0x20023

void emb_write(const char *s) { semihost(SYS_WRITE0, s); }

void emb_exit(int status)
{
    /* 32-bit semihosting passes only the reason: QEMU exits 0 for
     * ApplicationExit and 1 for anything else. */
    semihost(SYS_EXIT, (const void *)(uintptr_t)(status == 0 ? ADP_Stopped_ApplicationExit
                                                              : ADP_Stopped_RunTimeErrorUnknown));
    for (;;) {}
}

size_t emb_stack_used(void (*fn)(void *), void *arg)
{
    uint32_t sp;
    __asm__ volatile("mov %0, sp" : "=r"(sp));
    /* Everything below this frame, less a margin for the loop itself. */
    uint32_t *hi = (uint32_t *)((sp - 64) & ~3u);
    for (volatile uint32_t *p = __stack_limit; p < hi; ++p) *p = PATTERN;
    fn(arg);
    uint32_t *p = __stack_limit;
    while (p < hi && *p == PATTERN) ++p;
    return (size_t)(sp - (uint32_t)(uintptr_t)p);
}

void Reset_Handler(void)
{
#if defined(__ARM_FP)
    /* CPACR: full access to CP10 and CP11 (the FPU) before any FP
     * instruction. */
    *(volatile uint32_t *)0xE000ED88u |= 0xFu << 20;
    __asm__ volatile("dsb\n\tisb" ::: "memory");
#endif
    for (uint32_t *s = _sidata, *d = _sdata; d < _edata;) *d++ = *s++;
    for (uint32_t *d = _sbss; d < _ebss;) *d++ = 0;
    emb_exit(main());
}

void Fault_Handler(void)
{
    emb_write("FAIL: fault exception\n");
    emb_exit(1);
}

/* Initial stack pointer, reset, NMI, HardFault, MemManage, BusFault,
 * UsageFault. */
__attribute__((section(".vectors"), used)) void (*const emb_vectors[])(void) = {
    (void (*)(void))(uintptr_t)__stack_top, Reset_Handler, Fault_Handler, Fault_Handler,
    Fault_Handler, Fault_Handler, Fault_Handler,
};
