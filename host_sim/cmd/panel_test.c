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
#include "cmd/cli.h"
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

/* The command line: the panel's options, the pattern and the band. */
typedef struct {
    panel_opts o;
    const char *pat;
    long band;
} panel_test_opts;

/* Returned by panel_test_options when the pattern is to be drawn. */
#define PANEL_TEST_DRAW (-1)

/* One option with a value (a is the option, val its value). Returns 0 or
 * -1 (message printed). */
static int panel_test_option(const char *who, const char *a, const char *val,
                             panel_test_opts *t)
{
    panel_opts *o = &t->o;
    long v;

    if (strcmp(a, "--panel") == 0) o->panel = val;
    else if (strcmp(a, "--spi") == 0) o->spi_dev = val;
    else if (strcmp(a, "--gpiochip") == 0) o->gpiochip = val;
    else if (strcmp(a, "--pattern") == 0) t->pat = val;
    else if (strcmp(a, "--dc") == 0 || strcmp(a, "--reset") == 0 ||
             strcmp(a, "--backlight") == 0) {
        if (cli_int(who, a, val, a[2] == 'd' ? 0 : -1, 65535, &v) != 0)
            return -1;
        *(a[2] == 'd' ? &o->dc : a[2] == 'r' ? &o->reset : &o->backlight) = (int)v;
    } else if (strcmp(a, "--width") == 0 || strcmp(a, "--height") == 0) {
        if (cli_int(who, a, val, 1, 4096, &v) != 0)
            return -1;
        *(a[2] == 'w' ? &o->width : &o->height) = (int)v;
    } else if (strcmp(a, "--x-offset") == 0 || strcmp(a, "--y-offset") == 0) {
        if (cli_int(who, a, val, 0, 4096, &v) != 0)
            return -1;
        *(a[2] == 'x' ? &o->x_offset : &o->y_offset) = (int)v;
    } else if (strcmp(a, "--spi-mode") == 0) {
        if (cli_int(who, a, val, 0, 3, &v) != 0)
            return -1;
        o->spi_mode = (int)v;
    } else if (strcmp(a, "--band") == 0) {
        if (cli_int(who, a, val, 1, 4096, &t->band) != 0)
            return -1;
    } else if (strcmp(a, "--speed") == 0) {
        if (cli_int(who, a, val, 1000, 200000000, &v) != 0)
            return -1;
        o->speed_hz = (unsigned)v;
    } else {
        fprintf(stderr, "%s: unknown option '%s' (--help)\n", who, a);
        return -1;
    }
    return 0;
}

/* The command line into t, with the defaults of the header comment.
 * Returns PANEL_TEST_DRAW, or the exit status (0 after --help). */
static int panel_test_options(const char *prog, const char *who, int argc,
                              char **argv, panel_test_opts *t)
{
    int i;

    memset(t, 0, sizeof *t);
    t->pat = "bars";
    t->band = 16;
    t->o.spi_dev = "/dev/spidev0.0";
    t->o.gpiochip = "gpiochip0";
    t->o.dc = 25;
    t->o.reset = 27;
    t->o.backlight = 18;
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
            fprintf(stderr, "%s: %s needs a value\n", who, a);
            return 2;
        }
        i++;
        if (panel_test_option(who, a, val, t) != 0)
            return 2;
    }
    if (t->o.panel == NULL) {
        fprintf(stderr, "%s: --panel st7789|ili9341 is required\n", who);
        return 2;
    }
    if (strcmp(t->pat, "bars") != 0 && strcmp(t->pat, "gradient") != 0) {
        fprintf(stderr, "%s: unknown pattern '%s' (bars, gradient)\n", who, t->pat);
        return 2;
    }
    return PANEL_TEST_DRAW;
}

/* The pattern through panel_flush, band lines at a time, in buf (w * band
 * pixels). Returns 0, or 1 after a failed flush (message printed). */
static int draw_pattern(const char *who, panel *p, int gradient, int band,
                        uint16_t *buf, int *flushes)
{
    int w = panel_width(p), h = panel_height(p), y;

    for (y = 0; y < h; y += band) {
        int y1 = y + band - 1 < h ? y + band - 1 : h - 1, x, yy;

        for (yy = y; yy <= y1; yy++)
            for (x = 0; x < w; x++)
                buf[(size_t)(yy - y) * (size_t)w + (size_t)x] =
                    pattern_px(gradient, x, yy, w, h);
        (*flushes)++;
        if (panel_flush(p, 0, y, w - 1, y1, buf) != 0) {
            fprintf(stderr, "%s: %s\n", who, panel_error(p));
            return 1;
        }
    }
    return 0;
}

int panel_test_main(const char *prog, int argc, char **argv)
{
    panel_test_opts t;
    char err[400], who[256];
    panel *p;
    uint16_t *buf;
    int w, h, flushes = 0, rc;
    struct timespec t0, t1;

    snprintf(who, sizeof who, "%s panel-test", prog);
    rc = panel_test_options(prog, who, argc, argv, &t);
    if (rc != PANEL_TEST_DRAW)
        return rc;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    p = panel_open(&t.o, err, sizeof err);
    if (p == NULL) {
        fprintf(stderr, "%s: %s\n", who, err);
        return 2;
    }
    w = panel_width(p);
    h = panel_height(p);
    if (t.band > h)
        t.band = h;
    buf = malloc((size_t)w * (size_t)t.band * sizeof *buf);
    if (buf == NULL) {
        fprintf(stderr, "%s: out of memory\n", who);
        panel_close(p);
        return 2;
    }
    rc = draw_pattern(who, p, t.pat[0] == 'g', (int)t.band, buf, &flushes);
    clock_gettime(CLOCK_MONOTONIC, &t1);
    if (rc == 0)
        printf("panel-test: %s %dx%d %s: %d flushes of up to %ld lines, %ld pixel bytes, "
               "%.3f s including init\n", t.o.panel, w, h, t.pat, flushes, t.band, 2L * w * h,
               (double)(t1.tv_sec - t0.tv_sec) + (double)(t1.tv_nsec - t0.tv_nsec) * 1e-9);
    free(buf);
    panel_close(p);
    return rc;
}
