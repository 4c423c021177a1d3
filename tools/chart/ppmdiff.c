/* ppmdiff A.ppm REF.ppm: per-channel |A - REF| in 1/255 units over the
 * pixels where REF is not the background (REF's top-left pixel); prints
 * "max <m> p999 <p> pixels <n>". For tools/chart/frames.sh. */
#include <stdio.h>
#include <stdlib.h>

#include "io/ppm.h"

/* ppm_read, or exit 2 (its message names the file) */
static unsigned char *load(const char *path, int *w, int *h)
{
    ppm_image im;

    if (ppm_read(path, &im) != 0)
        exit(2);
    *w = im.w;
    *h = im.h;
    return im.px;
}

int main(int argc, char **argv)
{
    int w, h, w2, h2, i, c;
    long hist[256] = {0}, n = 0, k, acc = 0;
    unsigned char *a, *r;
    int mx = 0, p999 = 0;
    if (argc != 3) {
        fprintf(stderr, "usage: ppmdiff A.ppm REF.ppm\n");
        return 2;
    }
    a = load(argv[1], &w, &h);
    r = load(argv[2], &w2, &h2);
    if (w != w2 || h != h2) {
        fprintf(stderr, "ppmdiff: sizes differ\n");
        return 2;
    }
    for (i = 0; i < w * h; i++) {
        if (r[3 * i] == r[0] && r[3 * i + 1] == r[1] && r[3 * i + 2] == r[2])
            continue;
        for (c = 0; c < 3; c++) {
            int d = abs(a[3 * i + c] - r[3 * i + c]);
            hist[d]++;
            n++;
            if (d > mx)
                mx = d;
        }
    }
    for (k = 0; k < 256; k++) {
        acc += hist[k];
        if (acc >= n - n / 1000) {
            p999 = (int)k;
            break;
        }
    }
    printf("max %d p999 %d pixels %ld\n", mx, p999, n / 3);
    return 0;
}
