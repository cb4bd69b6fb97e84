/* What the freestanding test needs from its platform: the firmware's board support, here
 * x86-64 Linux without libc (fw_start_x86_64_linux.c) or a hosted twin (fw_host.c). */
#ifndef FW_PLATFORM_H
#define FW_PLATFORM_H

#include <stddef.h>
#include <stdint.h>

/* Writes n bytes to the console. */
void fw_write(const char *s, size_t n);

/* The test itself: 0 when every check passed. The platform calls it and exits with it. */
int fw_main(void);

/* The stack the test runs on, lowest address first, or NULL (hosted: not measured). */
extern unsigned char *const fw_stack_lo;

/* The current stack pointer into v (uintptr_t). */
#if defined(__x86_64__)
#define FW_SP(v) __asm__ volatile("mov %%rsp, %0" : "=r"(v))
#else
#error "fw_platform.h: FW_SP for this architecture"
#endif

#endif
