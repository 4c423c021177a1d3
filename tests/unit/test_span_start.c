/*
 * test_span_start.c - the start of an RGB565 Gouraud span whose depth needs
 * no clamp (span_start_safe, src/raster/fxl_format_rgb565.c) against the
 * general start (span_start: fxli_mul_us64's exact products) and against
 * the depth accumulator in 64-bit arithmetic here, built with FXL_MUL64 0
 * (the Cortex-M0+ arithmetic, where span_start_safe composes its products
 * from 32-bit ones). The file is included, so that its static functions
 * are reachable; linked with build/host-mul32's library for the rest.
 * Edge values e1, e2 in [0, area] (e1 + e2 <= area) for areas in
 * [2^29, 2^30), the depths of the three vertices in [1, 65534] (what
 * fxli_depth_safe lets through), at the ends of those ranges (|dz| =
 * 65533, q1 + q2 = 2^30, each q's low 15 bits all ones or zero) and at
 * random. Fails on a split of q at another bit (q >> 16 and q & 0xffff:
 * the low products leave 32 bits), a dropped low product, the high sum's
 * weight 2^14 or 2^16.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include "../../src/raster/fxl_format_rgb565.c"
#include "test_rng.h"

#if FXL_MUL64
#error "test_span_start: build with -DFXL_MUL64=0"
#endif

static uint32_t rng = 2024u;

/* t and g of a triangle whose edge values at pixel (0, 0) are e1, e2,
 * area a (es 0: a in [2^29, 2^30)), depths z0, z0 + dz1, z0 + dz2 */
static void make(fxl_tri *t, fxl_svert v[3], g565 *g, int32_t a, int32_t e1,
                 int32_t e2, int32_t z0, int32_t dz1, int32_t dz2)
{
    int k;

    memset(t, 0, sizeof *t);
    memset(g, 0, sizeof *g);
    for (k = 0; k < 3; k++) {
        memset(&v[k], 0, sizeof v[k]);
        t->v[k] = &v[k];
    }
    v[0].z = z0;
    v[1].z = z0 + dz1;
    v[2].z = z0 + dz2;
    t->area = a;
    t->es = 0;
    t->inva = (uint32_t)((((uint64_t)1 << 61) - 1) / (uint64_t)a);
    /* e = dx (Y - ay) - dy (X - ax) at Y = 8 (line 0): dx 1, dy 0 */
    t->e[1].dx = 1;
    t->e[1].ay = 8 - e1;
    t->e[2].dx = 1;
    t->e[2].ay = 8 - e2;
    t->g32 = 1;
    g->t = t;
    g->za = z0;
    g->dz1 = dz1;
    g->dz2 = dz2;
}

static void check(int32_t a, int32_t e1, int32_t e2, int32_t z0, int32_t z1,
                  int32_t z2)
{
    fxl_tri t;
    fxl_svert v[3];
    g565 g;
    int32_t f1, f2, h1, h2, q1, q2;
    uint64_t safe, gen, ref;

    make(&t, v, &g, a, e1, e2, z0, z1 - z0, z2 - z0);
    safe = span_start_safe(&g, 0, 0, &f1, &f2);
    gen = span_start(&g, 0, 0, &h1, &h2);
    q1 = fxli_weight_g32(&t, e1);
    q2 = fxli_weight_g32(&t, e2);
    ref = (uint64_t)((int64_t)z0 * ((int64_t)1 << 30) +
                     (int64_t)q1 * (z1 - z0) + (int64_t)q2 * (z2 - z0))
          << 2;
    assert_int_equal(f1, e1);
    assert_int_equal(f2, e2);
    assert_int_equal(h1, e1);
    assert_int_equal(h2, e2);
    if (safe != gen || safe != ref)
        fail_msg("a %ld e %ld %ld z %ld %ld %ld q %ld %ld: safe %llx gen "
                 "%llx ref %llx",
                 (long)a, (long)e1, (long)e2, (long)z0, (long)z1, (long)z2,
                 (long)q1, (long)q2, (unsigned long long)safe,
                 (unsigned long long)gen, (unsigned long long)ref);
}

/* a depth: the ends of [1, 65534] or at random */
static int32_t depth(void)
{
    uint32_t r = rng_xs32(&rng);

    switch (r & 3u) {
    case 0:
        return 1;
    case 1:
        return 65534;
    default:
        return 1 + (int32_t)((r >> 2) % 65534u);
    }
}

/* e1, e2 for area a whose weights' low 15 bits are near all ones or
 * zero, or whose sum is the area, or at random */
static void edges(int32_t a, int32_t *e1, int32_t *e2)
{
    uint32_t r = rng_xs32(&rng);
    int32_t x = (int32_t)(rng_xs32(&rng) % (uint32_t)(a + 1)), y;

    switch (r & 3u) {
    case 0: /* the sum the area: q1 + q2 at 2^30 */
        y = a - x;
        break;
    case 1: { /* q1 near k 2^15 - 1: e = q a / 2^30 */
        uint32_t q = ((rng_xs32(&rng) % 32768u) << 15) | 0x7fffu;
        x = (int32_t)(((uint64_t)q * (uint64_t)a) >> 30);
        x += (int32_t)(r >> 8 & 3u);
        x = x > a ? a : x;
        y = a - x;
        break;
    }
    case 2:
        y = (int32_t)(rng_xs32(&rng) % (uint32_t)(a - x + 1));
        break;
    default:
        x = a;
        y = 0;
        break;
    }
    if (r & 4u) {
        *e1 = x;
        *e2 = y;
    } else {
        *e1 = y;
        *e2 = x;
    }
}

static void ends(void **state)
{
    const int32_t as[] = {1 << 29, (1 << 29) + 12345, (1 << 30) - 1};
    size_t i;

    (void)state;
    for (i = 0; i < sizeof as / sizeof as[0]; i++) {
        int32_t a = as[i];

        /* |dz| = 65533 both ways, q1 + q2 = 2^30 */
        check(a, a, 0, 1, 65534, 1);
        check(a, 0, a, 1, 1, 65534);
        check(a, a, 0, 65534, 1, 65534);
        check(a, a / 2, a - a / 2, 1, 65534, 65534);
        check(a, a / 2, a - a / 2, 65534, 1, 1);
        check(a, a / 2, a - a / 2, 65534, 1, 65534);
        check(a, 0, 0, 65534, 1, 1);
        check(a, 0, 0, 1, 65534, 65534);
        check(a, 1, a - 1, 65534, 1, 1);
    }
}

static void random_starts(void **state)
{
    int i;

    (void)state;
    for (i = 0; i < 200000; i++) {
        int32_t a = (int32_t)((1u << 29) + rng_xs32(&rng) % (1u << 29)), e1,
                e2;

        if (i & 1)
            a = (i & 2) ? (1 << 30) - 1 : 1 << 29;
        edges(a, &e1, &e2);
        check(a, e1, e2, depth(), depth(), depth());
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(ends),
        cmocka_unit_test(random_starts),
    };

    return cmocka_run_group_tests(tests, NULL, NULL);
}
