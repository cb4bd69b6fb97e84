/* The board support of the freestanding test on x86-64 Linux, in place of a controller's:
 * no libc, no crt. _start switches to a static stack (so that the test can paint and scan
 * all of it), runs fw_main and exits with its result; the console is the write system call. */
#include "fw_platform.h"

/* Bytes of the test's stack; the deepest entry point needs a few KB (docs/ffi.md). */
#define FW_STACK_BYTES 131072

unsigned char fw_stack[FW_STACK_BYTES] __attribute__((aligned(16)));
unsigned char *const fw_stack_lo = fw_stack;

static long fw_syscall3(long n, long a, long b, long c)
{
    long r;
    __asm__ volatile("syscall" : "=a"(r) : "a"(n), "D"(a), "S"(b), "d"(c) : "rcx", "r11", "memory");
    return r;
}

void fw_write(const char *s, size_t n)
{
    while (n > 0) {
        long w = fw_syscall3(1 /* write */, 1, (long)s, (long)n);
        if (w <= 0)
            return;
        s += w;
        n -= (size_t)w;
    }
}

/* The entry point: the stack pointer at the top of fw_stack (16-byte aligned before the
 * call, as the SysV ABI wants), then exit_group(fw_main()). */
__asm__(".text\n"
        ".globl _start\n"
        "_start:\n"
        "    lea fw_stack+131072(%rip), %rsp\n"
        "    xor %ebp, %ebp\n"
        "    call fw_main\n"
        "    mov %eax, %edi\n"
        "    mov $231, %eax\n"
        "    syscall\n"
        "    hlt\n");
