/*
 * panel_test.c - `host_sim panel-test`: opens the panel with the same
 * options `host_sim render` takes and draws a test pattern through
 * panel_flush, BAND lines at a time, the way the band renderer does.
 *
 *   host_sim panel-test --panel st7789|ili9341 [--spi DEV] [--gpiochip CHIP]
 *       [--dc N] [--reset N|-1] [--backlight N|-1] [--width W --height H]
 *       [--pattern bars|gradient] [--band LINES] [--speed HZ]
 *       [--x-offset N --y-offset N] [--spi-mode 0|3]
 * Defaults: /dev/spidev0.0, gpiochip0, DC 25, reset 27, backlight 18 (the
 * Raspberry Pi wiring of docs/panel.md), the controller's size, bars, 16.
 * Exit: 0 drawn, 1 a flush failed, 2 usage error or the panel could not be
 * opened (the message names what).
 *
 * bars: 8 vertical bars, bar = x * 8 / width: white, yellow, cyan, green,
 * magenta, red, blue, black. gradient: red rises with x, green with y, blue
 * falls with x.
 */
#include "cmd/panel_test.h"
#include "panel/panel.h"

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static const uint16_t bars[8] = {0xFFFF, 0xFFE0, 0x07FF, 0x07E0,
                                 0xF81F, 0xF800, 0x001F, 0x0000};

static uint16_t pattern_px(int gradient, int x, int y, int w, int h)
{
    unsigned r, g, b;

    if (!gradient)
        return bars[(long)x * 8 / w];
    r = w > 1 ? (unsigned)(x * 31 / (w - 1)) : 0;
    g = h > 1 ? (unsigned)(y * 63 / (h - 1)) : 0;
    b = 31 - r;
    return (uint16_t)(r << 11 | g << 5 | b);
}

static int int_arg(const char *prog, const char *opt, const char *s, long lo, long hi, long *out)
{
    char *end;
    long v = strtol(s, &end, 10);

    if (*s == '\0' || *end != '\0' || v < lo || v > hi) {
        fprintf(stderr, "%s panel-test: %s: bad value '%s' (%ld..%ld)\n", prog, opt, s, lo, hi);
        return -1;
    }
    *out = v;
    return 0;
}

int panel_test_main(const char *prog, int argc, char **argv)
{
    panel_opts o;
    const char *pat = "bars";
    long band = 16, v;
    char err[400];
    panel *p;
    uint16_t *buf;
    int i, w, h, y, flushes = 0, rc = 0;
    struct timespec t0, t1;

    memset(&o, 0, sizeof o);
    o.spi_dev = "/dev/spidev0.0";
    o.gpiochip = "gpiochip0";
    o.dc = 25;
    o.reset = 27;
    o.backlight = 18;
    for (i = 0; i < argc; i++) {
        const char *a = argv[i], *val = i + 1 < argc ? argv[i + 1] : NULL;

        if (strcmp(a, "-h") == 0 || strcmp(a, "--help") == 0) {
            printf("usage: %s panel-test --panel st7789|ili9341 [--spi DEV] [--gpiochip CHIP]\n"
                   "    [--dc N] [--reset N|-1] [--backlight N|-1] [--width W] [--height H]\n"
                   "    [--pattern bars|gradient] [--band LINES] [--speed HZ]"
                   " [--x-offset N] [--y-offset N] [--spi-mode 0|3]\n", prog);
            return 0;
        }
        if (val == NULL) {
            fprintf(stderr, "%s panel-test: %s needs a value\n", prog, a);
            return 2;
        }
        i++;
        if (strcmp(a, "--panel") == 0) o.panel = val;
        else if (strcmp(a, "--spi") == 0) o.spi_dev = val;
        else if (strcmp(a, "--gpiochip") == 0) o.gpiochip = val;
        else if (strcmp(a, "--pattern") == 0) pat = val;
        else if (strcmp(a, "--dc") == 0 || strcmp(a, "--reset") == 0 ||
                 strcmp(a, "--backlight") == 0) {
            if (int_arg(prog, a, val, a[2] == 'd' ? 0 : -1, 65535, &v) != 0)
                return 2;
            *(a[2] == 'd' ? &o.dc : a[2] == 'r' ? &o.reset : &o.backlight) = (int)v;
        } else if (strcmp(a, "--width") == 0 || strcmp(a, "--height") == 0) {
            if (int_arg(prog, a, val, 1, 4096, &v) != 0)
                return 2;
            *(a[2] == 'w' ? &o.width : &o.height) = (int)v;
        } else if (strcmp(a, "--x-offset") == 0 || strcmp(a, "--y-offset") == 0) {
            if (int_arg(prog, a, val, 0, 4096, &v) != 0)
                return 2;
            *(a[2] == 'x' ? &o.x_offset : &o.y_offset) = (int)v;
        } else if (strcmp(a, "--spi-mode") == 0) {
            if (int_arg(prog, a, val, 0, 3, &v) != 0)
                return 2;
            o.spi_mode = (int)v;
        } else if (strcmp(a, "--band") == 0) {
            if (int_arg(prog, a, val, 1, 4096, &band) != 0)
                return 2;
        } else if (strcmp(a, "--speed") == 0) {
            if (int_arg(prog, a, val, 1000, 200000000, &v) != 0)
                return 2;
            o.speed_hz = (unsigned)v;
        } else {
            fprintf(stderr, "%s panel-test: unknown option '%s' (--help)\n", prog, a);
            return 2;
        }
    }
    if (o.panel == NULL) {
        fprintf(stderr, "%s panel-test: --panel st7789|ili9341 is required\n", prog);
        return 2;
    }
    if (strcmp(pat, "bars") != 0 && strcmp(pat, "gradient") != 0) {
        fprintf(stderr, "%s panel-test: unknown pattern '%s' (bars, gradient)\n", prog, pat);
        return 2;
    }
    clock_gettime(CLOCK_MONOTONIC, &t0);
    p = panel_open(&o, err, sizeof err);
    if (p == NULL) {
        fprintf(stderr, "%s panel-test: %s\n", prog, err);
        return 2;
    }
    w = panel_width(p);
    h = panel_height(p);
    if (band > h)
        band = h;
    buf = malloc((size_t)w * (size_t)band * sizeof *buf);
    if (buf == NULL) {
        fprintf(stderr, "%s panel-test: out of memory\n", prog);
        panel_close(p);
        return 2;
    }
    for (y = 0; y < h && rc == 0; y += (int)band) {
        int y1 = y + (int)band - 1 < h ? y + (int)band - 1 : h - 1, x, yy;

        for (yy = y; yy <= y1; yy++)
            for (x = 0; x < w; x++)
                buf[(size_t)(yy - y) * (size_t)w + (size_t)x] =
                    pattern_px(pat[0] == 'g', x, yy, w, h);
        if (panel_flush(p, 0, y, w - 1, y1, buf) != 0) {
            fprintf(stderr, "%s panel-test: %s\n", prog, panel_error(p));
            rc = 1;
        }
        flushes++;
    }
    clock_gettime(CLOCK_MONOTONIC, &t1);
    if (rc == 0)
        printf("panel-test: %s %dx%d %s: %d flushes of up to %ld lines, %ld pixel bytes, "
               "%.3f s including init\n", o.panel, w, h, pat, flushes, band, 2L * w * h,
               (double)(t1.tv_sec - t0.tv_sec) + (double)(t1.tv_nsec - t0.tv_nsec) * 1e-9);
    free(buf);
    panel_close(p);
    return rc;
}
