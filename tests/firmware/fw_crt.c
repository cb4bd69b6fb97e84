/* The C runtime the firmware supplies: exactly the symbols docs/ffi.md ("Firmware") lists,
 * nothing more (run.sh checks both). Compiled with -fno-builtin
 * -fno-tree-loop-distribute-patterns so that gcc does not turn these loops into calls to
 * themselves. A real firmware uses its own (newlib, picolibc, the vendor's). */
#include <stddef.h>

void *memcpy(void *restrict d, const void *restrict s, size_t n)
{
    unsigned char *dp = d;
    const unsigned char *sp = s;
    while (n--)
        *dp++ = *sp++;
    return d;
}

void *memset(void *d, int c, size_t n)
{
    unsigned char *dp = d;
    while (n--)
        *dp++ = (unsigned char)c;
    return d;
}

int memcmp(const void *a, const void *b, size_t n)
{
    const unsigned char *x = a, *y = b;
    for (; n > 0; n--, x++, y++)
        if (*x != *y)
            return *x < *y ? -1 : 1;
    return 0;
}

/* bcmp: memcmp's equality-only form, which LLVM calls for `==` on byte slices. */
int bcmp(const void *a, const void *b, size_t n)
{
    return memcmp(a, b, n);
}
