/* ppmdiff A.ppm REF.ppm: per-channel |A - REF| in 1/255 units over the
 * pixels where REF is not the background (REF's top-left pixel); prints
 * "max <m> p999 <p> pixels <n>". For tools/chart/frames.sh. */
#include <stdio.h>
#include <stdlib.h>

static unsigned char *load(const char *path, int *w, int *h)
{
    FILE *f = fopen(path, "rb");
    unsigned char *p;
    int mx;
    if (!f || fscanf(f, "P6 %d %d %d", w, h, &mx) != 3 || fgetc(f) == EOF) {
        fprintf(stderr, "ppmdiff: cannot read %s\n", path);
        exit(2);
    }
    p = malloc((size_t)*w * (size_t)*h * 3);
    if (!p || fread(p, 3, (size_t)*w * (size_t)*h, f) != (size_t)*w * (size_t)*h) {
        fprintf(stderr, "ppmdiff: short %s\n", path);
        exit(2);
    }
    fclose(f);
    return p;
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
