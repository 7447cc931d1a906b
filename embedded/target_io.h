/* What the on-target test needs from its platform: text output, exit
 * status and a stack high-water probe. target_mps2.c implements it on a
 * bare-metal Cortex-M (MPS2 board, semihosting), target_hosted.c on an
 * operating system (the host builds and the -m32 build). */
#ifndef CCS_TARGET_IO_H
#define CCS_TARGET_IO_H

#include <stddef.h>

/* Writes a NUL-terminated string to the console. */
void emb_write(const char *s);

/* Ends the program with status 0 (pass) or non-zero (fail). */
void emb_exit(int status);

/* Paints the unused stack below the caller's frame, calls fn(arg) and
 * returns the bytes of stack it used (its deepest write below the
 * caller's stack pointer); 0 where it cannot measure (hosted under a
 * sanitizer or valgrind). */
size_t emb_stack_used(void (*fn)(void *), void *arg);

/* Name of the platform for the report. */
extern const char emb_platform[];

#endif
