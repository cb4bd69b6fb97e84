/* The hosted twin of fw_start_x86_64_linux.c: the same test under libc, linked against the
 * std build of the library. Its checksum must equal the freestanding one (run.sh), and it
 * also checks every exported machine-data initialiser against rho3_md_load_toml. */
#include <unistd.h>

#include "fw_platform.h"

unsigned char *const fw_stack_lo = NULL;

void fw_write(const char *s, size_t n)
{
    while (n > 0) {
        ssize_t w = write(1, s, n);
        if (w <= 0)
            return;
        s += w;
        n -= (size_t)w;
    }
}

int main(void)
{
    return fw_main();
}
