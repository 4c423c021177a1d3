/*
 * rgb565.h - RGB565 pixels widened to RGB888 for a PPM file: the one
 * expansion `host_sim render` and the firmware frame program
 * (tools/mcu/frame.c) both use, so that their files of the same frame are
 * byte for byte the same. Header only, C99, integer only (it is compiled
 * into the core images too).
 */
#ifndef HOST_IO_RGB565_H
#define HOST_IO_RGB565_H

#include <stddef.h>
#include <stdint.h>

/* n native-endian RGB565 pixels to 3 * n bytes R, G, B. Bit replication
 * (the top bits repeated into the low ones): 31 -> 255 and 0 -> 0 exactly,
 * every other level within 1 of round(v * 255 / 31) (v * 255 / 63 for
 * green's 6 bits), without a division. */
static inline void rgb565_to_rgb888(const uint16_t *src, size_t n,
                                    unsigned char *dst)
{
    size_t x;

    for (x = 0; x < n; x++) {
        unsigned r5 = (unsigned)src[x] >> 11, g6 = ((unsigned)src[x] >> 5) & 63u,
                 b5 = (unsigned)src[x] & 31u;
        dst[3 * x] = (unsigned char)(r5 << 3 | r5 >> 2);
        dst[3 * x + 1] = (unsigned char)(g6 << 2 | g6 >> 4);
        dst[3 * x + 2] = (unsigned char)(b5 << 3 | b5 >> 2);
    }
}

#endif
