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
#define IO_MAXF 4
static FILE *io_files[IO_MAXF];
long io_file_open(const char *path)
{
    long k;
    for (k = 0; k < IO_MAXF; k++)
        if (!io_files[k]) {
            io_files[k] = fopen(path, "wb");
            return io_files[k] ? k : -1;
        }
    return -1;
}
int io_file_write(long fd, const void *data, size_t n)
{
    return fd >= 0 && fd < IO_MAXF && io_files[fd] && fwrite(data, 1, n, io_files[fd]) == n ? 0 : -1;
}
int io_file_close(long fd)
{
    int ok = fd >= 0 && fd < IO_MAXF && io_files[fd] && fclose(io_files[fd]) == 0;
    if (fd >= 0 && fd < IO_MAXF) io_files[fd] = NULL;
    return ok ? 0 : -1;
}
__attribute__((noinline)) void bench_mark(void) { __asm__ volatile(""); }
