/*
 * test_rec.h - a recording panel transport (drivers/panel_io.h) for the
 * driver tests (test_panel, test_oled): every call becomes a token appended
 * to one log string ("R0"/"R1" the reset line, "B1" the backlight, "W10" a
 * wait in microseconds, each followed by a space), so that a whole command
 * sequence compares as one string (expect_log). The includer defines
 * rec_cmd and rec_data (the tokens of its bus's command and data calls,
 * through add and step) and, before including this after cmocka.h,
 * REC_FAIL: what the fail_at-th call returns, a code the drivers must pass
 * on unchanged.
 */
#ifndef TEST_REC_H
#define TEST_REC_H

#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "panel_io.h"

#ifndef REC_FAIL
#error "define REC_FAIL (a failed transport call's return value) first"
#endif

typedef struct {
    char log[65536];
    size_t len;
    int calls, fail_at; /* fail the fail_at-th call (1-based), 0 = never */
    size_t max_data;    /* largest single data call (rec_data's to keep) */
    size_t data_calls;
    int dc;             /* the DC level the transport would have set (-1:
                           none yet; rec_cmd's and rec_data's to keep) */
} rec;

static int rec_cmd(void *ctx, const uint8_t *b, size_t n);
static int rec_data(void *ctx, const uint8_t *b, size_t n);

/* appends fmt with v (one unsigned long) to the log; fails the test when
 * the log is full */
static void add(rec *r, const char *fmt, unsigned long v)
{
    int n = snprintf(r->log + r->len, sizeof r->log - r->len, fmt, v);

    assert_true(n > 0 && (size_t)n < sizeof r->log - r->len);
    r->len += (size_t)n;
}

/* counts a transport call: REC_FAIL on the fail_at-th, else 0 */
static int step(rec *r)
{
    return ++r->calls == r->fail_at ? REC_FAIL : 0;
}

static int rec_reset(void *ctx, int level)
{
    add(ctx, "R%lu ", (unsigned long)level);
    return step(ctx);
}

static int rec_bl(void *ctx, int on)
{
    add(ctx, "B%lu ", (unsigned long)on);
    return step(ctx);
}

static void rec_delay(void *ctx, unsigned long us)
{
    add(ctx, "W%lu ", us);
}

/* r cleared, and a transport recording into it: with_lines 0, no reset
 * or backlight line (NULL, as a board without them passes) */
static panel_io io_for(rec *r, int with_lines)
{
    panel_io io;

    memset(r, 0, sizeof *r);
    r->dc = -1;
    io.ctx = r;
    io.cmd = rec_cmd;
    io.data = rec_data;
    io.reset = with_lines ? rec_reset : NULL;
    io.backlight = with_lines ? rec_bl : NULL;
    io.delay_us = rec_delay;
    return io;
}

/* the log (its last space dropped) is want, else the test fails, showing
 * both */
static void expect_log(rec *r, const char *want)
{
    if (r->len > 0 && r->log[r->len - 1] == ' ')
        r->log[--r->len] = '\0';
    if (strcmp(r->log, want) != 0) {
        print_error("got:  %s\nwant: %s\n", r->log, want);
        fail();
    }
}

#endif
