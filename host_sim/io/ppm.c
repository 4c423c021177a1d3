/* ppm.c - binary PPM files (ppm.h). */
#include <stdio.h>
#include <stdlib.h>

#include "io/ppm.h"

void ppm_write_header(FILE *f, int w, int h)
{
    fprintf(f, "P6\n%d %d\n255\n", w, h);
}

int ppm_read(const char *path, ppm_image *im)
{
    FILE *f = fopen(path, "rb");
    int maxv;
    size_t n;

    im->px = NULL;
    if (!f) {
        perror(path);
        return -1;
    }
    if (fscanf(f, "P6 %d %d %d", &im->w, &im->h, &maxv) != 3 || maxv != 255 ||
        im->w <= 0 || im->h <= 0 || im->w > PPM_MAX_SIDE || im->h > PPM_MAX_SIDE) {
        fprintf(stderr, "%s: not a binary PPM (P6, maxval 255)\n", path);
        fclose(f);
        return -1;
    }
    (void)fgetc(f); /* the one whitespace after maxval */
    n = (size_t)im->w * (size_t)im->h * 3;
    im->px = malloc(n);
    if (!im->px || fread(im->px, 1, n, f) != n) {
        fprintf(stderr, "%s: short file\n", path);
        free(im->px);
        im->px = NULL;
        fclose(f);
        return -1;
    }
    fclose(f);
    return 0;
}

int ppm_write(const char *path, int w, int h, const unsigned char *px)
{
    FILE *f = fopen(path, "wb");
    size_t n = (size_t)w * (size_t)h * 3;

    if (!f) {
        perror(path);
        return -1;
    }
    ppm_write_header(f, w, h);
    if (fwrite(px, 1, n, f) != n) {
        perror(path);
        fclose(f);
        return -1;
    }
    if (fclose(f) != 0) {
        perror(path);
        return -1;
    }
    return 0;
}
