/*
 * test_oled.c - the SSD0323 (4-bit grey) and SSD0303/SSD1306 (mono, page
 * mode) command streams (drivers/ssd0323, drivers/ssd1306) through a
 * recording transport, and through small models of how QEMU's ssd0323 and
 * ssd0303 devices parse them (hw/display/ssd0323.c, ssd0303.c of QEMU 7.2:
 * which commands they know and how many parameter bytes each takes, where
 * data lands in their RAM).
 *
 * Recorder tokens: "C[15 00 3F]" one io->cmd call and its bytes, "D[..]"
 * one io->data call, "R0"/"R1" reset line, "B1" backlight, "W10" a wait
 * in microseconds; the whole sequence compares as one string.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "ssd0323/ssd0323.h"
#include "ssd1306/ssd1306.h"

/* what a failed transport call returns (test_rec.h) */
#define REC_FAIL (-7)
#include "test_rec.h"

static void bytes(rec *r, char kind, const uint8_t *b, size_t n)
{
    size_t i;

    add(r, kind == 'C' ? "C[" : "D[", 0);
    for (i = 0; i < n; i++)
        add(r, i + 1 < n ? "%02lX " : "%02lX", b[i]);
    add(r, "] ", 0);
}

static int rec_cmd(void *ctx, const uint8_t *b, size_t n)
{
    bytes(ctx, 'C', b, n);
    return step(ctx);
}

static int rec_data(void *ctx, const uint8_t *b, size_t n)
{
    bytes(ctx, 'D', b, n);
    return step(ctx);
}

/* ---------------------------------------------------------------- SSD0323 */

/* The init stream: SSD0323 datasheet "Command Table" codes (15h column
 * address, 75h row address, 81h contrast, 85h half current, A0h re-map,
 * A1h start line, A2h offset, A4h normal, A8h multiplex, B1h phase, B2h
 * row period, B3h clock, BFh VSL, BEh VCOMH, BCh pre-charge, B8h grey
 * table (8 bytes), ADh master configuration, AEh/AFh off/on), all with
 * D/C low; re-map 50h: horizontal increment (bit 2 clear), no nibble or
 * column remap (bits 0, 1 clear). */
#define SSD0323_INIT                                                          \
    "C[AE 15 00 3F 75 00 3F 81 40 85 A0 50 A1 00 A2 00 A4 A8 3F B1 22 B2 46 " \
    "B3 41 BF 0D BE 02 BC 10 B8 01 11 22 32 43 54 65 76 AD 03 AF]"

static void ssd0323_init_stream(void **state)
{
    rec r;
    panel_io io = io_for(&r, 1);

    (void)state;
    assert_int_equal(ssd0323_init(&io), 0);
    expect_log(&r, "R1 R0 W10 R1 W1000 " SSD0323_INIT " B1");
    io = io_for(&r, 0);
    assert_int_equal(ssd0323_init(&io), 0);
    expect_log(&r, SSD0323_INIT);
}

/* Set Column Address takes column BYTES (two pixels each), Set Row Address
 * rows, start and end inclusive. */
static void ssd0323_window_bytes(void **state)
{
    rec r;
    panel_io io = io_for(&r, 1);

    (void)state;
    assert_int_equal(ssd0323_window(&io, 0, 0, 127, 63), 0);
    expect_log(&r, "C[15 00 3F 75 00 3F]");
    io = io_for(&r, 1);
    assert_int_equal(ssd0323_window(&io, 2, 8, 9, 15), 0);
    expect_log(&r, "C[15 01 04 75 08 0F]");
    io = io_for(&r, 1);
    assert_int_equal(ssd0323_window(&io, 126, 79, 127, 79), 0);
    expect_log(&r, "C[15 3F 3F 75 4F 4F]");
    /* refused, nothing sent: odd x0 (half a byte), past the RAM, reversed */
    io = io_for(&r, 1);
    assert_int_equal(ssd0323_window(&io, 1, 0, 9, 0), -1);
    assert_int_equal(ssd0323_window(&io, 0, 0, 128, 0), -1);
    assert_int_equal(ssd0323_window(&io, 0, 0, 127, 80), -1);
    assert_int_equal(ssd0323_window(&io, 4, 0, 3, 0), -1);
    assert_int_equal(ssd0323_window(&io, 0, 5, 3, 4), -1);
    assert_int_equal(ssd0323_window(&io, -2, 0, 3, 0), -1);
    assert_int_equal(ssd0323_flush(&io, 0, 0, 127, 7, NULL), -1);
    assert_int_equal(r.len, 0);
}

/* A band is the window then all its bytes in one data call, as the
 * renderer holds them: (width + 1) / 2 bytes a row. */
static void ssd0323_flush_band(void **state)
{
    static uint8_t band[64 * 8];
    rec *r = malloc(sizeof *r);
    panel_io io;
    size_t i;
    char want[32];

    (void)state;
    assert_non_null(r);
    for (i = 0; i < sizeof band; i++)
        band[i] = (uint8_t)(i * 7u + 3u);
    io = io_for(r, 1);
    assert_int_equal(ssd0323_flush(&io, 0, 16, 127, 23, band), 0);
    assert_memory_equal(r->log, "C[15 00 3F 75 10 17] D[", 23);
    assert_int_equal(r->calls, 2);
    /* 512 bytes "XX " less the last space, "] " */
    assert_int_equal(r->len, 23 + 512 * 3 - 1 + 2);
    for (i = 0; i < sizeof band; i += 37) {
        snprintf(want, sizeof want, "%02X", band[i]);
        assert_memory_equal(r->log + 23 + 3 * i, want, 2);
    }
    /* an odd width: 5 pixels are 3 bytes a row (the last low nibble is
     * the band's padding) */
    io = io_for(r, 1);
    assert_int_equal(ssd0323_flush(&io, 0, 0, 4, 1, band), 0);
    snprintf(want, sizeof want, "D[%02X %02X %02X %02X %02X %02X]", band[0],
             band[1], band[2], band[3], band[4], band[5]);
    assert_non_null(strstr(r->log, want));
    assert_memory_equal(r->log, "C[15 00 02 75 00 01] ", 21);
    free(r);
}

static void ssd0323_errors_stop(void **state)
{
    static const uint8_t band[64] = {0};
    int at;

    (void)state;
    for (at = 1; at <= 4; at++) {
        rec r;
        panel_io io = io_for(&r, 1);

        r.fail_at = at; /* R1, R0, R1, the init command run */
        assert_int_equal(ssd0323_init(&io), -7);
        assert_int_equal(r.calls, at);
    }
    {
        rec r;
        panel_io io = io_for(&r, 0);

        r.fail_at = 1;
        assert_int_equal(ssd0323_flush(&io, 0, 0, 127, 0, band), -7);
        assert_int_equal(r.calls, 1); /* no data after the failed window */
    }
}

/* QEMU's ssd0323 (hw/display/ssd0323.c): the commands it knows and the
 * parameter bytes each takes; anything else it reports as unknown and then
 * parses the parameters as commands. Data goes to framebuffer[col + 64 row]
 * with the column, then row, wrapping inside the window. */
typedef struct {
    int cmd, have, need;
    int col, col0, col1, row, row0, row1, remap, unknown, dc;
    uint8_t fb[64 * 80];
} qemu_ssd0323;

static int ssd0323_params(int c)
{
    switch (c) {
    case 0x15: case 0x75: return 2;
    case 0x81: case 0xA0: case 0xA1: case 0xA2: case 0xA8: case 0xAD:
    case 0xB1: case 0xB2: case 0xB3: case 0xBC: case 0xBE: case 0xBF:
        return 1;
    case 0xB8: return 8;
    case 0x84: case 0x85: case 0x86: case 0xA4: case 0xA5: case 0xA6:
    case 0xA7: case 0xAE: case 0xAF: case 0xE3: return 0;
    default: return -1;
    }
}

static void q23_byte(qemu_ssd0323 *q, uint8_t b)
{
    static int par[8];

    if (q->dc) {
        q->fb[q->col + q->row * 64] = b;
        if (++q->col > q->col1) {
            q->col = q->col0;
            if (++q->row > q->row1)
                q->row = q->row0;
        }
        return;
    }
    if (q->need == 0 && q->have == 0) {
        q->cmd = b;
        q->need = ssd0323_params(b);
        if (q->need < 0) {
            q->unknown++;
            q->need = 0;
            return;
        }
    } else
        par[q->have++] = b;
    if (q->have < q->need)
        return;
    if (q->cmd == 0x15) {
        q->col = q->col0 = par[0] % 64;
        q->col1 = par[1] % 64;
    } else if (q->cmd == 0x75) {
        q->row = q->row0 = par[0] % 80;
        q->row1 = par[1] % 80;
    } else if (q->cmd == 0xA0)
        q->remap = par[0];
    q->have = q->need = 0;
}

static int q23_cmd(void *ctx, const uint8_t *b, size_t n)
{
    qemu_ssd0323 *q = ctx;

    q->dc = 0;
    while (n--)
        q23_byte(q, *b++);
    return 0;
}

static int q23_data(void *ctx, const uint8_t *b, size_t n)
{
    qemu_ssd0323 *q = ctx;

    q->dc = 1;
    while (n--)
        q23_byte(q, *b++);
    return 0;
}

static void ssd0323_on_qemu_model(void **state)
{
    static qemu_ssd0323 q;
    static uint8_t band[64 * 8];
    panel_io io = {&q, q23_cmd, q23_data, NULL, NULL, NULL};
    int band_no, x, y;

    (void)state;
    memset(&q, 0, sizeof q);
    q.col1 = 63;
    q.row1 = 79;
    assert_int_equal(ssd0323_init(&io), 0);
    assert_int_equal(q.unknown, 0);
    assert_int_equal(q.need, 0); /* no command left half-parsed */
    assert_int_equal(q.remap & 0x04, 0); /* horizontal increment */
    /* 8 bands of 8 lines; band b's pixel (x, y) grey (x + 3 y + b) & 15 */
    for (band_no = 0; band_no < 8; band_no++) {
        for (y = 0; y < 8; y++)
            for (x = 0; x < 64; x++)
                band[y * 64 + x] =
                    (uint8_t)((((2 * x + 3 * y + band_no) & 15) << 4) |
                              ((2 * x + 1 + 3 * y + band_no) & 15));
        assert_int_equal(ssd0323_flush(&io, 0, 8 * band_no, 127,
                                       8 * band_no + 7, band), 0);
    }
    assert_int_equal(q.unknown, 0);
    /* QEMU draws panel pixel (x, y) from fb[x / 2 + 64 y], high nibble even x */
    for (y = 0; y < 64; y++)
        for (x = 0; x < 128; x++) {
            uint8_t b = q.fb[x / 2 + 64 * y];
            int g = x & 1 ? b & 15 : b >> 4;

            assert_int_equal(g, (x + 3 * (y & 7) + y / 8) & 15);
        }
}

/* ------------------------------------------------------- SSD0303/SSD1306 */

/* SSD0303 96x16 (lm3s811evb): AEh off, ADh 8Bh DC-DC on, A8h 0Fh 16-line
 * multiplex, D3h 00h offset, 40h start line, A1h segment remap, C8h COM
 * remap, A6h normal, A4h RAM, 81h 40h contrast, D5h 72h clock, D8h 00h
 * area colour off, D9h 22h pre-charge, AFh on. */
#define SSD0303_INIT \
    "C[AE AD 8B A8 0F D3 00 40 A1 C8 A6 A4 81 40 D5 72 D8 00 D9 22 AF]"
/* SSD1306 datasheet section 9 "Command Table" / the software init flow:
 * 20h 02h page addressing, A8h mux N-1, D3h offset, 40h start line, A1h,
 * C8h, DAh COM pins (12h: 64 lines, 02h: 32 lines), 81h 7Fh contrast, A4h,
 * A6h, D5h 80h clock, 8Dh 14h charge pump on, AFh on. */
#define SSD1306_INIT(mux, pins)                                               \
    "C[AE 20 02 A8 " mux " D3 00 40 A1 C8 DA " pins " 81 7F A4 A6 D5 80 "     \
    "8D 14 AF]"

static void ssd1306_init_streams(void **state)
{
    rec r;
    panel_io io = io_for(&r, 1);

    (void)state;
    assert_int_equal(ssd1306_init(&io, &ssd1306_ssd0303_96x16), 0);
    expect_log(&r, "R1 R0 W10 R1 W1000 " SSD0303_INIT " W100000 B1");
    io = io_for(&r, 0);
    assert_int_equal(ssd1306_init(&io, &ssd1306_128x64), 0);
    expect_log(&r, SSD1306_INIT("3F", "12") " W100000");
    io = io_for(&r, 0);
    assert_int_equal(ssd1306_init(&io, &ssd1306_128x32), 0);
    expect_log(&r, SSD1306_INIT("1F", "02") " W100000");
    io = io_for(&r, 0);
    assert_int_equal(ssd1306_init(&io, NULL), -1);
    assert_int_equal(r.len, 0);
}

/* Page addressing (datasheet section 10.1.3): B0h | page, then the start
 * column as 00h | low nibble and 10h | high nibble; the SSD0303 module's
 * panel column 0 is RAM column 36 = 24h. */
static void ssd1306_page_address(void **state)
{
    rec r;
    panel_io io = io_for(&r, 0);

    (void)state;
    assert_int_equal(ssd1306_page(&io, &ssd1306_ssd0303_96x16, 1, 0), 0);
    expect_log(&r, "C[B1 04 12]");
    io = io_for(&r, 0);
    assert_int_equal(ssd1306_page(&io, &ssd1306_ssd0303_96x16, 0, 95), 0);
    expect_log(&r, "C[B0 03 18]"); /* 36 + 95 = 131 = 83h */
    io = io_for(&r, 0);
    assert_int_equal(ssd1306_page(&io, &ssd1306_128x64, 7, 0x5A), 0);
    expect_log(&r, "C[B7 0A 15]");
    io = io_for(&r, 0);
    assert_int_equal(ssd1306_page(&io, &ssd1306_128x64, 8, 0), -1);
    assert_int_equal(ssd1306_page(&io, &ssd1306_128x64, 0, 128), -1);
    assert_int_equal(ssd1306_page(&io, &ssd1306_ssd0303_96x16, 0, 96), -1);
    assert_int_equal(r.len, 0);
}

static void ssd1306_flush_band(void **state)
{
    static uint8_t band[2 * 96];
    rec *r = malloc(sizeof *r);
    panel_io io;
    size_t i;
    char *d1;

    (void)state;
    assert_non_null(r);
    for (i = 0; i < sizeof band; i++)
        band[i] = (uint8_t)(i * 5u + 1u);
    io = io_for(r, 0);
    /* the whole 96x16 screen as one band: two pages */
    assert_int_equal(ssd1306_flush(&io, &ssd1306_ssd0303_96x16, 0, 0, 95, 15, band), 0);
    assert_int_equal(r->calls, 4);
    assert_memory_equal(r->log, "C[B0 04 12] D[01 06 0B ", 23);
    d1 = strstr(r->log, "C[B1 04 12] D[");
    assert_non_null(d1);
    assert_int_equal(d1 - r->log, 11 + 1 + 2 + 96 * 3 - 1 + 2);
    assert_memory_equal(d1 + 14, "E1 E6", 5); /* band[96] = 481 & 255 */
    /* a last band of 5 lines (56..60 of 64): one page */
    io = io_for(r, 0);
    assert_int_equal(ssd1306_flush(&io, &ssd1306_128x64, 0, 56, 1, 60, band), 0);
    expect_log(r, "C[B7 00 10] D[01 06]");
    /* refused, nothing sent: y0 inside a page, past the panel, no pixels */
    io = io_for(r, 0);
    assert_int_equal(ssd1306_flush(&io, &ssd1306_128x64, 0, 4, 127, 11, band), -1);
    assert_int_equal(ssd1306_flush(&io, &ssd1306_ssd0303_96x16, 0, 8, 95, 16, band), -1);
    assert_int_equal(ssd1306_flush(&io, &ssd1306_ssd0303_96x16, 0, 0, 96, 7, band), -1);
    assert_int_equal(ssd1306_flush(&io, &ssd1306_ssd0303_96x16, 0, 0, 95, 7, NULL), -1);
    assert_int_equal(ssd1306_flush(&io, NULL, 0, 0, 95, 7, band), -1);
    assert_int_equal(r->len, 0);
    /* a failing transport stops the band */
    io = io_for(r, 0);
    r->fail_at = 2;
    assert_int_equal(ssd1306_flush(&io, &ssd1306_ssd0303_96x16, 0, 0, 95, 15, band), -7);
    assert_int_equal(r->calls, 2);
    free(r);
}

/* QEMU 7.2's ssd0303 (hw/display/ssd0303.c) behind an I2C transport as
 * the lm3s811evb firmware builds it (examples/firmware/lm3s811_sphere/
 * i2c0_panel_io.c): each command byte its own transaction START 0x80 c
 * STOP, a data call one transaction 0x40 + the bytes. The model: after
 * 0x80 the rest of the transaction is commands (7.2 does not go back to
 * expecting a control byte: a second 0x80 in the same transaction is an
 * unknown command, seen on QEMU 7.2 by H3b); a parameter (81h's, A8h's ...)
 * is skipped as the next command byte; after 0x40 data to
 * fb[col + 132 page] until STOP. */
typedef struct {
    int mode; /* 0 idle, 1 cmd, 2 data */
    int skip, col, page, unknown, bad_control, one_transaction;
    uint8_t fb[132 * 8];
} qemu_ssd0303;

static void q03_byte(qemu_ssd0303 *q, uint8_t b)
{
    if (q->mode == 0) {
        if (b == 0x80)
            q->mode = 1;
        else if (b == 0x40)
            q->mode = 2;
        else
            q->bad_control++;
        return;
    }
    if (q->mode == 2) {
        if (q->col < 132)
            q->fb[q->col++ + q->page * 132] = b;
        return;
    }
    if (q->skip) {
        q->skip = 0;
        return;
    }
    if (b <= 0x0F)
        q->col = (q->col & 0xF0) | (b & 0x0F);
    else if (b <= 0x20)
        q->col = (q->col & 0x0F) | ((b & 0x0F) << 4);
    else if ((b >= 0x40 && b <= 0x7F) || b == 0xA0 || b == 0xA1 ||
             (b >= 0xA4 && b <= 0xA7) || b == 0xAE || b == 0xAF ||
             (b >= 0xC0 && b <= 0xC8) || b == 0xE3)
        ;
    else if (b >= 0xB0 && b <= 0xBF)
        q->page = b & 7;
    else if (b == 0x81 || b == 0xA8 || b == 0xAD || b == 0xD3 || b == 0xD5 ||
             b == 0xD8 || b == 0xD9 || b == 0xDA || b == 0xDB)
        q->skip = 1;
    else
        q->unknown++;
}

static int q03_cmd(void *ctx, const uint8_t *b, size_t n)
{
    qemu_ssd0303 *q = ctx;

    while (n--) {
        q03_byte(q, 0x80);
        q03_byte(q, *b++);
        if (!q->one_transaction)
            q->mode = 0; /* STOP after each command byte */
    }
    q->mode = 0; /* STOP */
    return 0;
}

static int q03_data(void *ctx, const uint8_t *b, size_t n)
{
    qemu_ssd0303 *q = ctx;

    q03_byte(q, 0x40);
    while (n--)
        q03_byte(q, *b++);
    q->mode = 0; /* STOP */
    return 0;
}

static void ssd0303_on_qemu_model(void **state)
{
    static qemu_ssd0303 q;
    static uint8_t band[96];
    panel_io io = {&q, q03_cmd, q03_data, NULL, NULL, NULL};
    int x, y;

    (void)state;
    memset(&q, 0, sizeof q);
    assert_int_equal(ssd1306_init(&io, &ssd1306_ssd0303_96x16), 0);
    assert_int_equal(q.unknown, 0);
    assert_int_equal(q.skip, 0);
    /* two bands of 8 lines: pixel (x, y) lit when (x ^ y) % 3 == 0 */
    for (y = 0; y < 16; y += 8) {
        for (x = 0; x < 96; x++) {
            int k;

            band[x] = 0;
            for (k = 0; k < 8; k++)
                band[x] |= (uint8_t)((((x ^ (y + k)) % 3) == 0) << k);
        }
        assert_int_equal(ssd1306_flush(&io, &ssd1306_ssd0303_96x16, 0, y, 95,
                                       y + 7, band), 0);
    }
    assert_int_equal(q.unknown + q.bad_control, 0);
    /* QEMU shows line y of column x from bit y & 7 of fb[36 + x + 132 (y >> 3)] */
    for (y = 0; y < 16; y++)
        for (x = 0; x < 96; x++)
            assert_int_equal((q.fb[36 + x + 132 * (y >> 3)] >> (y & 7)) & 1,
                             ((x ^ y) % 3) == 0);
}

/* Why the transport must STOP after each command byte on QEMU 7.2: the
 * same init as one transaction of 0x80 c pairs makes the model take the
 * second 0x80 as an (unknown) command. */
static void ssd0303_one_transaction_fails_on_qemu72(void **state)
{
    static qemu_ssd0303 q;
    panel_io io = {&q, q03_cmd, q03_data, NULL, NULL, NULL};

    (void)state;
    memset(&q, 0, sizeof q);
    q.one_transaction = 1;
    assert_int_equal(ssd1306_init(&io, &ssd1306_ssd0303_96x16), 0);
    assert_true(q.unknown > 0);
}

static void ssd1306_lookup(void **state)
{
    (void)state;
    assert_ptr_equal(ssd1306_find("ssd0303-96x16"), &ssd1306_ssd0303_96x16);
    assert_ptr_equal(ssd1306_find("ssd1306-128x64"), &ssd1306_128x64);
    assert_ptr_equal(ssd1306_find("ssd1306-128x32"), &ssd1306_128x32);
    assert_null(ssd1306_find("ssd1306"));
    assert_null(ssd1306_find(NULL));
    assert_int_equal(ssd1306_ssd0303_96x16.col_offset, 36);
    assert_int_equal(ssd1306_128x64.col_offset, 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(ssd0323_init_stream),
        cmocka_unit_test(ssd0323_window_bytes),
        cmocka_unit_test(ssd0323_flush_band),
        cmocka_unit_test(ssd0323_errors_stop),
        cmocka_unit_test(ssd0323_on_qemu_model),
        cmocka_unit_test(ssd1306_init_streams),
        cmocka_unit_test(ssd1306_page_address),
        cmocka_unit_test(ssd1306_flush_band),
        cmocka_unit_test(ssd0303_on_qemu_model),
        cmocka_unit_test(ssd0303_one_transaction_fails_on_qemu72),
        cmocka_unit_test(ssd1306_lookup),
    };

    return cmocka_run_group_tests(tests, NULL, NULL);
}
