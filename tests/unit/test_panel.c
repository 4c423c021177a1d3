/*
 * test_panel.c - the ST7789 / ILI9341 command streams (drivers/st77xx/
 * panel_st77xx.c) over the drivers' transport (drivers/panel_io.h) through a recording transport: every event becomes a
 * token, "C2A" a command byte (DC low), "D00" a data byte (DC high), "R0" /
 * "R1" the reset line, "B1" the backlight, "W120000" a wait in
 * microseconds, so a whole sequence compares as one string.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "st77xx/panel_st77xx.h"
#include "fixlight/fixlight.h"
#include "fixlight/fxl_raster.h"

/* what a failed transport call returns (test_rec.h) */
#define REC_FAIL (-5)
#include "test_rec.h"

static int rec_cmd(void *ctx, const uint8_t *b, size_t n)
{
    rec *r = ctx;
    size_t i;

    r->dc = 0;
    for (i = 0; i < n; i++)
        add(r, "C%02lX ", b[i]);
    return step(r);
}

static int rec_data(void *ctx, const uint8_t *b, size_t n)
{
    rec *r = ctx;
    size_t i;

    r->dc = 1;
    r->data_calls++;
    if (n > r->max_data)
        r->max_data = n;
    for (i = 0; i < n; i++)
        add(r, "D%02lX ", b[i]);
    return step(r);
}

#define RESET_PULSE "R1 W1000 R0 W20 R1 W120000 "

static void st7789_init_sequence(void **state)
{
    rec r;
    panel_io io = io_for(&r, 1);
    const st77xx_model *m = st77xx_find("st7789");

    (void)state;
    assert_non_null(m);
    assert_int_equal(m->default_width, 240);
    assert_int_equal(m->default_height, 240);
    assert_int_equal(st77xx_init(&io, m), 0);
    expect_log(&r, RESET_PULSE
               "C01 W150000 "        /* SWRESET */
               "C11 W120000 "        /* SLPOUT */
               "C3A D55 W10000 "     /* COLMOD 16 bit */
               "C36 D00 "            /* MADCTL */
               "C21 W10000 "         /* INVON */
               "C13 W10000 "         /* NORON */
               "C29 W10000 "         /* DISPON */
               "B1");
}

static void ili9341_init_sequence(void **state)
{
    rec r;
    panel_io io = io_for(&r, 1);
    const st77xx_model *m = st77xx_find("ili9341");

    (void)state;
    assert_non_null(m);
    assert_int_equal(m->default_width, 240);
    assert_int_equal(m->default_height, 320);
    assert_int_equal(st77xx_init(&io, m), 0);
    expect_log(&r, RESET_PULSE
               "C01 W150000 "
               "CCF D00 DC1 D30 "
               "CED D64 D03 D12 D81 "
               "CE8 D85 D00 D78 "
               "CCB D39 D2C D00 D34 D02 "
               "CF7 D20 "
               "CEA D00 D00 "
               "CC0 D23 "
               "CC1 D10 "
               "CC5 D3E D28 "
               "CC7 D86 "
               "C3A D55 "
               "C36 D48 "
               "CB1 D00 D1B "
               "CF2 D00 "
               "C26 D01 "
               "CE0 D0F D31 D2B D0C D0E D08 D4E DF1 D37 D07 D10 D03 D0E D09 D00 "
               "CE1 D00 D0E D14 D03 D11 D07 D31 DC1 D48 D08 D0F D0C D31 D36 D0F "
               "CB7 D07 "
               "CB6 D08 D82 D27 D00 "
               "C11 W120000 "
               "C13 "
               "C29 W100000 "
               "B1");
}

/* Reset pulse: high, then low for >= 10 us, then high, then >= 120 ms of
 * waiting before the first command; the backlight comes on only after the
 * last init command (DISPON), for both controllers. */
static void reset_and_backlight_order(void **state)
{
    static const char *names[] = {"st7789", "ili9341"};
    size_t k;

    (void)state;
    for (k = 0; k < 2; k++) {
        rec r;
        panel_io io = io_for(&r, 1);
        char *c, *b, *last29;
        unsigned long low_us = 0, wait_us = 0;

        assert_int_equal(st77xx_init(&io, st77xx_find(names[k])), 0);
        assert_int_equal(sscanf(r.log, "R1 W%*u R0 W%lu R1 W%lu C01", &low_us, &wait_us), 2);
        assert_true(low_us >= 10);
        assert_true(wait_us >= 120000);
        c = strstr(r.log, " C");
        assert_non_null(c);
        assert_null(strchr(c, 'R')); /* no reset activity after the first command */
        b = strstr(r.log, " B");
        last29 = strstr(r.log, "C29");
        assert_non_null(b);
        assert_non_null(last29);
        assert_true(b > last29);
        assert_string_equal(b, " B1 ");
        assert_null(strstr(last29 + 3, " C"));
    }
}

static void init_without_lines(void **state)
{
    rec r;
    panel_io io = io_for(&r, 0);

    (void)state;
    assert_int_equal(st77xx_init(&io, st77xx_find("st7789")), 0);
    expect_log(&r, "C01 W150000 C11 W120000 C3A D55 W10000 C36 D00 C21 W10000 "
                   "C13 W10000 C29 W10000");
}

static void address_window(void **state)
{
    rec r;
    panel_io io = io_for(&r, 1);

    (void)state;
    /* big-endian 16-bit start and end, inclusive */
    assert_int_equal(st77xx_window(&io, 10, 20, 249, 300), 0);
    expect_log(&r, "C2A D00 D0A D00 DF9 C2B D00 D14 D01 D2C C2C");
    io = io_for(&r, 1);
    assert_int_equal(st77xx_window(&io, 0, 0, 3, 1), 0);
    expect_log(&r, "C2A D00 D00 D00 D03 C2B D00 D00 D00 D01 C2C");
    io = io_for(&r, 1);
    assert_int_equal(st77xx_window(&io, 0x1234, 0x0102, 0xABCD, 0xFFFF), 0);
    expect_log(&r, "C2A D12 D34 DAB DCD C2B D01 D02 DFF DFF C2C");
    /* nonsense windows are refused without a byte sent */
    io = io_for(&r, 1);
    assert_int_not_equal(st77xx_window(&io, 5, 0, 4, 0), 0);
    assert_int_not_equal(st77xx_window(&io, -1, 0, 4, 0), 0);
    assert_int_not_equal(st77xx_window(&io, 0, 0, 0x10000, 0), 0);
    assert_int_equal(r.len, 0);
}

static void pixel_byte_order(void **state)
{
    rec r;
    panel_io io = io_for(&r, 1);
    const uint16_t px[] = {0xF800, 0x07E0, 0x001F, 0x1234, 0xFFFF, 0x0000};

    (void)state;
    assert_int_equal(st77xx_pixels(&io, px, 6), 0);
    expect_log(&r, "DF8 D00 D07 DE0 D00 D1F D12 D34 DFF DFF D00 D00");
    assert_int_equal(r.dc, 1);
}

/* A whole flush, as panel_flush does it: window then pixels. A 4x2 frame of
 * the panel-test "bars" pattern (the VM test's frame). */
static void small_frame(void **state)
{
    rec r;
    panel_io io = io_for(&r, 1);
    const uint16_t px[8] = {0xFFFF, 0x07FF, 0xF81F, 0x001F, 0xFFFF, 0x07FF, 0xF81F, 0x001F};

    (void)state;
    assert_int_equal(st77xx_window(&io, 0, 0, 3, 1), 0);
    assert_int_equal(st77xx_pixels(&io, px, 8), 0);
    expect_log(&r, "C2A D00 D00 D00 D03 C2B D00 D00 D00 D01 C2C "
                   "DFF DFF D07 DFF DF8 D1F D00 D1F DFF DFF D07 DFF DF8 D1F D00 D1F");
}

/* st77xx_flush, the one call of a firmware's flush callback: the window,
 * then the pixels high byte first on the wire (COLMOD 55h, "16-bit/pixel"
 * data format) whether the band holds native uint16_t RGB565
 * (FXL_PIXEL_RGB565, converted) or bytes already swapped
 * (FXL_PIXEL_RGB565_SWAP, sent as they are, in one data call). */
static void flush_native_and_swapped(void **state)
{
    static const char *want = "C2A D00 D01 D00 D02 C2B D00 D03 D00 D03 C2C "
                              "D12 D34 DF8 D00";
    const uint16_t native[2] = {0x1234, 0xF800};
    const uint8_t swapped[4] = {0x12, 0x34, 0xF8, 0x00};
    rec r;
    panel_io io = io_for(&r, 1);

    (void)state;
    assert_int_equal(st77xx_flush(&io, 1, 3, 2, 3, native, 0), 0);
    expect_log(&r, want);
    io = io_for(&r, 1);
    assert_int_equal(st77xx_flush(&io, 1, 3, 2, 3, swapped, 1), 0);
    expect_log(&r, want);
    assert_int_equal(r.data_calls, 3); /* CASET, RASET params, one pixel run */
    io = io_for(&r, 1);
    assert_int_not_equal(st77xx_flush(&io, 1, 3, 2, 3, NULL, 1), 0);
    assert_int_not_equal(st77xx_flush(&io, 2, 3, 1, 3, swapped, 1), 0);
    assert_int_equal(r.len, 0);
}

/* End to end: a lit quad rendered by the library in FXL_PIXEL_RGB565_SWAP,
 * each band flushed with st77xx_flush(swapped); the recorded SPI bytes
 * equal the window commands and, after each RAMWR, the same frame rendered
 * in FXL_PIXEL_RGB565 with each pixel's uint16_t value high byte first
 * (COLMOD 55h, "16-bit/pixel": R4..R0 G5..G3, then G2..G0 B4..B0). */
static int wire_flush(void *user, int x0, int y0, int x1, int y1,
                      const void *px)
{
    /* the recorder, appended to band after band */
    panel_io io = {user, rec_cmd, rec_data, NULL, NULL, rec_delay};

    return st77xx_flush(&io, x0, y0, x1, y1, px, 1);
}

static int native_flush(void *user, int x0, int y0, int x1, int y1,
                        const void *px)
{
    uint16_t *frame = user;

    (void)x0;
    memcpy(frame + 16 * y0, px, (size_t)(x1 + 1) * (size_t)(y1 - y0 + 1) * 2);
    return 0;
}

static void draw_quad(fxl_pixel_format fmt, fxl_flush_fn flush, void *user)
{
    static const fxl_vec3 pos[4] = {{-FXL_C(0.9), -FXL_C(0.8), 0},
                                    {FXL_C(0.9), -FXL_C(0.9), 0},
                                    {FXL_C(0.8), FXL_C(0.9), 0},
                                    {-FXL_C(0.9), FXL_C(0.7), 0}};
    static const fxl_vec3 nrm[4] = {{-FXL_C(0.6), 0, FXL_C(0.8)},
                                    {FXL_C(0.6), 0, FXL_C(0.8)},
                                    {0, FXL_C(0.6), FXL_C(0.8)},
                                    {0, 0, FXL_ONE}};
    static const uint16_t idx[6] = {0, 1, 2, 0, 2, 3};
    static uint16_t band[16 * 5];
    static uint16_t depth[16 * 5];
    fxl_raster_vertex work[4];
    fxl_mesh m = {pos, nrm, NULL, idx, 4, 2};
    fxl_raster_object o;
    fxl_raster_config c;
    fxl_raster r;
    fxl_state st;
    fxl_program pg;

    assert_int_equal(FXL_RASTER_BAND_BYTES(16, 5, fmt), sizeof band);
    assert_int_equal(fxl_state_init(&st), FXL_OK);
    assert_int_equal(fxl_light_enable(&st, 0, 1), FXL_OK);
    assert_int_equal(fxl_compile(&st, &pg), FXL_OK);
    memset(&c, 0, sizeof c);
    c.width = 16;
    c.height = 12;
    c.band_height = 5;
    c.format = fmt;
    c.shading = FXL_SHADE_GOURAUD;
    c.dither = 1;
    c.background.r = FXL_C(0.1);
    c.background.b = FXL_C(0.7);
    fxl_mat4_identity(&c.projection);
    memset(&o, 0, sizeof o); /* program 0: the draw call's */
    o.mesh = &m;
    o.work = work;
    fxl_mat4_identity(&o.modelview);
    assert_int_equal(fxl_raster_init(&r, &c, band, depth), FXL_OK);
    assert_int_equal(fxl_raster_draw(&r, &pg, &o, 1, flush, user), 0);
}

static void rgb565_swap_on_the_wire(void **state)
{
    rec *sw = malloc(sizeof *sw);
    uint16_t frame[16 * 12];
    char *want = malloc(16384);
    size_t len = 0, i, differ = 0;
    int b, y, x;

    (void)state;
    assert_non_null(sw);
    assert_non_null(want);
    draw_quad(FXL_PIXEL_RGB565, native_flush, frame);
    for (i = 1; i < 16 * 12; i++)
        differ += frame[i] != frame[0];
    assert_true(differ > 50); /* a picture, not the background */
    io_for(sw, 0);
    draw_quad(FXL_PIXEL_RGB565_SWAP, wire_flush, sw);
    /* 3 bands (5, 5, 2 lines): window, RAMWR, pixels high byte first */
    for (b = 0; b < 3; b++) {
        int y0 = 5 * b, y1 = b == 2 ? 11 : y0 + 4;

        len += (size_t)snprintf(want + len, 16384 - len,
                                "C2A D00 D00 D00 D0F C2B D00 D%02X D00 D%02X C2C ",
                                (unsigned)y0, (unsigned)y1);
        for (y = y0; y <= y1; y++)
            for (x = 0; x < 16; x++)
                len += (size_t)snprintf(want + len, 16384 - len, "D%02X D%02X ",
                                        (unsigned)(frame[16 * y + x] >> 8),
                                        (unsigned)(frame[16 * y + x] & 0xFF));
    }
    want[--len] = '\0';
    expect_log(sw, want);
    assert_int_equal(sw->data_calls, 3 * 3); /* CASET, RASET, one pixel run a band */
    free(want);
    free(sw);
}

/* Large runs go out in chunks of at most 4096 bytes, in order. */
static void pixel_chunks(void **state)
{
    static uint16_t px[5000];
    rec *r = malloc(sizeof *r);
    panel_io io;
    size_t i;
    char tok[8];

    (void)state;
    assert_non_null(r);
    for (i = 0; i < 5000; i++)
        px[i] = (uint16_t)(i * 13u);
    io = io_for(r, 1);
    assert_int_equal(st77xx_pixels(&io, px, 3000), 0); /* 6000 bytes = 24000 chars */
    assert_int_equal(r->data_calls, 2);
    assert_int_equal(r->max_data, 4096);
    assert_int_equal(r->len, 6000u * 4u);
    snprintf(tok, sizeof tok, "D%02X D%02X", px[2999] >> 8, px[2999] & 0xFF);
    assert_memory_equal(r->log + r->len - 8, tok, 7);
    snprintf(tok, sizeof tok, "D%02X D%02X", px[2048] >> 8, px[2048] & 0xFF);
    assert_memory_equal(r->log + 2048 * 8, tok, 7); /* first byte of the second chunk */
    free(r);
}

static void errors_stop_the_sequence(void **state)
{
    int at;

    (void)state;
    for (at = 1; at <= 12; at++) {
        rec r;
        panel_io io = io_for(&r, 1);

        r.fail_at = at;
        assert_int_equal(st77xx_init(&io, st77xx_find("ili9341")), -5);
        assert_int_equal(r.calls, at); /* nothing after the failing call */
    }
    {
        rec r;
        panel_io io = io_for(&r, 1);

        r.fail_at = 2; /* CASET's parameters */
        assert_int_equal(st77xx_window(&io, 0, 0, 1, 1), -5);
        assert_int_equal(r.calls, 2);
    }
}

/* The fault/signal exit state: backlight off, DISPOFF, SLPIN, 5 ms; every
 * step tried even after a failing one, the first error returned. */
static void shutdown_sequence(void **state)
{
    int at;

    (void)state;
    {
        rec r;
        panel_io io = io_for(&r, 1);

        assert_int_equal(st77xx_shutdown(&io), 0);
        expect_log(&r, "B0 C28 C10 W5000");
    }
    {
        rec r;
        panel_io io = io_for(&r, 0);

        assert_int_equal(st77xx_shutdown(&io), 0);
        expect_log(&r, "C28 C10 W5000");
    }
    for (at = 1; at <= 3; at++) {
        rec r;
        panel_io io = io_for(&r, 1);

        r.fail_at = at;
        assert_int_equal(st77xx_shutdown(&io), -5);
        assert_int_equal(r.calls, 3); /* the other steps still tried */
        expect_log(&r, "B0 C28 C10 W5000");
    }
}

static void model_lookup(void **state)
{
    (void)state;
    assert_non_null(st77xx_find("st7789"));
    assert_non_null(st77xx_find("ili9341"));
    assert_null(st77xx_find("ST7789"));
    assert_null(st77xx_find("st7735"));
    assert_null(st77xx_find(""));
    assert_null(st77xx_find(NULL));
    assert_int_equal(st77xx_find("st7789")->madctl, 0x00);
    assert_int_equal(st77xx_find("ili9341")->madctl, 0x48);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(st7789_init_sequence),
        cmocka_unit_test(ili9341_init_sequence),
        cmocka_unit_test(reset_and_backlight_order),
        cmocka_unit_test(init_without_lines),
        cmocka_unit_test(address_window),
        cmocka_unit_test(pixel_byte_order),
        cmocka_unit_test(small_frame),
        cmocka_unit_test(pixel_chunks),
        cmocka_unit_test(flush_native_and_swapped),
        cmocka_unit_test(rgb565_swap_on_the_wire),
        cmocka_unit_test(errors_stop_the_sequence),
        cmocka_unit_test(shutdown_sequence),
        cmocka_unit_test(model_lookup),
    };

    return cmocka_run_group_tests(tests, NULL, NULL);
}
