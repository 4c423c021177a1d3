/* mcu_io.h on the host: stdio. */
#include <stdio.h>
#include "mcu_io.h"
void io_puts(const char *s) { fputs(s, stdout); }
void io_putu(uint32_t v) { printf("%lu", (unsigned long)v); }
void io_puti(int32_t v) { printf("%ld", (long)v); }
void io_puthex(uint32_t v) { printf("0x%08lx", (unsigned long)v); }
int io_write_file(const char *path, const void *data, size_t n)
{
    FILE *f = fopen(path, "wb");
    int ok = f && fwrite(data, 1, n, f) == n;
    if (f && fclose(f) != 0) ok = 0;
    return ok ? 0 : -1;
}
__attribute__((noinline)) void bench_mark(void) { __asm__ volatile(""); }
