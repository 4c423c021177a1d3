#include "semihost.h"
void sh_putu64(uint64_t v)
{
    char b[24]; int i = 23; b[i] = 0;
    do { /* avoid 64-bit division helpers: repeated subtraction by powers of ten is overkill; use 32-bit halves */
        uint32_t hi = (uint32_t)(v >> 32), lo = (uint32_t)v, r;
        uint64_t q; /* long division by 10 using 32-bit ops */
        uint32_t qh = hi / 10u; r = hi % 10u;
        uint64_t t = ((uint64_t)r << 32) | lo;
        /* t < 10*2^32: split again */
        uint32_t th = (uint32_t)(t >> 16), tl = (uint32_t)t & 0xFFFFu;
        uint32_t q1 = th / 10u; r = th % 10u;
        uint32_t q0 = ((r << 16) | tl) / 10u; r = ((r << 16) | tl) % 10u;
        q = ((uint64_t)qh << 32) | (((uint64_t)q1 << 16) + q0);
        b[--i] = (char)('0' + r); v = q;
    } while (v && i > 0);
    sh_puts(&b[i]);
}
void sh_putu(uint32_t v) { sh_putu64(v); }
void sh_puti(int32_t v) { if (v < 0) { sh_puts("-"); sh_putu((uint32_t)(-(int64_t)v)); } else sh_putu((uint32_t)v); }
void sh_puthex(uint32_t v)
{
    char b[11]; b[0]='0'; b[1]='x'; b[10]=0;
    for (int i = 0; i < 8; i++) { uint32_t d = (v >> (28 - 4*i)) & 15u; b[2+i] = (char)(d < 10 ? '0'+d : 'a'+d-10); }
    sh_puts(b);
}

/* ---- mcu_io.h on the target ---- */
#include "mcu_io.h"
#define SYS_OPEN  0x01
#define SYS_CLOSE 0x02
#define SYS_WRITE 0x05
void io_puts(const char *s) { sh_puts(s); }
void io_putu(uint32_t v) { sh_putu(v); }
void io_puti(int32_t v) { sh_puti(v); }
void io_puthex(uint32_t v) { sh_puthex(v); }
long io_file_open(const char *path)
{
    volatile uintptr_t blk[3];  /* element stores: an initialiser becomes a memcpy call */
    size_t len = 0;
    uintptr_t fd;
    while (path[len]) len++;
    blk[0] = (uintptr_t)path; blk[1] = 4 + 1; /* mode "wb" */ blk[2] = len;
    fd = semihost_call(SYS_OPEN, (uintptr_t)blk);
    return fd == (uintptr_t)-1 ? -1 : (long)fd;
}
int io_file_write(long fd, const void *data, size_t n)
{
    volatile uintptr_t blk[3];
    blk[0] = (uintptr_t)fd; blk[1] = (uintptr_t)data; blk[2] = n;
    return semihost_call(SYS_WRITE, (uintptr_t)blk) == 0 ? 0 : -1;  /* returns bytes NOT written */
}
int io_file_close(long fd)
{
    volatile uintptr_t blk[1];
    blk[0] = (uintptr_t)fd;
    return semihost_call(SYS_CLOSE, (uintptr_t)blk) == 0 ? 0 : -1;
}
int io_write_file(const char *path, const void *data, size_t n)
{
    long fd = io_file_open(path);
    int bad;
    if (fd < 0) return -1;
    bad = io_file_write(fd, data, n);
    return io_file_close(fd) != 0 || bad ? -1 : 0;
}
__attribute__((noinline)) void bench_mark(void) { __asm__ volatile(""); }
