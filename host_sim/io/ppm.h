/*
 * ppm.h - binary PPM (P6, maxval 255, RGB888, top row first): the image
 * files `host_sim render` writes and the comparison tools read back.
 */
#ifndef HOST_IO_PPM_H
#define HOST_IO_PPM_H

#include <stdio.h>

#define PPM_MAX_SIDE 4096 /* larger images are refused by ppm_read */

typedef struct {
    int w, h;
    unsigned char *px; /* 3 * w * h bytes, R G B, top row first; free() it */
} ppm_image;

/* The header of a w x h image; the 3 * w * h pixel bytes follow it. */
void ppm_write_header(FILE *f, int w, int h);

/* Reads path into im. Returns 0, or -1 with a message on stderr naming
 * the file ("PATH: not a binary PPM (P6, maxval 255)", "PATH: short
 * file", or why it cannot be opened); im->px is then NULL. */
int ppm_read(const char *path, ppm_image *im);

/* Writes a w x h image (px as in ppm_image) to path. Returns 0, or -1
 * with a message on stderr naming the file. */
int ppm_write(const char *path, int w, int h, const unsigned char *px);

#endif
