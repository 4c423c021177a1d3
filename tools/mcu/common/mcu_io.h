/*
 * mcu_io.h - the few output calls the self-test and bench programs make, so
 * the same source runs on the host (io_host.c: stdio) and on an emulated
 * core (semihost.c: ARM/RISC-V semihosting under QEMU).
 */
#ifndef MCU_IO_H
#define MCU_IO_H
#include <stddef.h>
#include <stdint.h>
void io_puts(const char *s);
void io_putu(uint32_t v);
void io_puti(int32_t v);
void io_puthex(uint32_t v);
/* Writes n bytes to file `path` on the host (semihosting SYS_OPEN/WRITE).
 * Returns 0 or -1. */
int io_write_file(const char *path, const void *data, size_t n);
/* The same in pieces (a frame written band by band): io_file_open returns a
 * handle >= 0 or -1; io_file_write / io_file_close return 0 or -1. */
long io_file_open(const char *path);
int io_file_write(long fd, const void *data, size_t n);
int io_file_close(long fd);
/* Marker for the instruction-count plugin / callgrind --dump-before:
 * the count between two calls is the region's. */
void bench_mark(void);
#endif
