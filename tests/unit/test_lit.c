/*
 * test_lit.c - per-pixel shading's spans (src/raster/fxl_raster_span.c:
 * lit_span6, lit_span9) against the spans they replaced
 * (tests/unit/lit_ref_span.c, a copy of the library built with them:
 * mk/lit.mk). The same triangles are drawn both ways (tests/unit/tri_draw.h:
 * tri_draw_lib and tri_draw_copy, through fxli_raster_triangle) and the
 * shading of both (fxli_shade_batch_checked, fxl_shade_batch) is wrapped
 * (the link's --wrap) to record the position, normal and vertex colour
 * every lit pixel gets: the two records, the pixels and the depth must be the same, bit
 * for bit. Triangles small and large (edge functions beyond 32 bits),
 * with equal w (the affine weights) and w up to 64 times apart,
 * overlapping (hidden pixels), with and without vertex colours; varyings
 * inside vary_mix's narrow range (below 2^29), at its edge, beyond it and
 * at the ends of int32 (saturated points).
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "fixlight/fixlight.h"
#include "test_rng.h"
#include "tri_draw.h"

#define LD_W 80
#define LD_H 48

#define NTRI 60
#define MAXREC (LD_W * LD_H * NTRI)

/* what fxl_shade_batch was given, pixel by pixel: 9 values each */
typedef struct {
    int32_t *v;
    size_t n;
} record;

static record rec_on, rec_off;

static void rec_add(record *r, size_t count, const fxl_vec3 *p,
                    const fxl_vec3 *n, const fxl_color *vc)
{
    size_t i;

    for (i = 0; i < count && r->n < MAXREC; i++, r->n++) {
        int32_t *o = r->v + 9 * r->n;
        o[0] = p[i].x;
        o[1] = p[i].y;
        o[2] = p[i].z;
        o[3] = n[i].x;
        o[4] = n[i].y;
        o[5] = n[i].z;
        o[6] = vc ? vc[i].r : -1;
        o[7] = vc ? vc[i].g : -1;
        o[8] = vc ? vc[i].b : -1;
    }
}

/* fxl_shade_batch's parameters, for the two wraps (the link's --wrap:
 * __real_* is the function wrapped) */
#define SHADE_BATCH_PARAMS                                                 \
    const fxl_program *prog, size_t count, const fxl_vec3 *positions,      \
        const fxl_vec3 *normals, const fxl_color *vcolors, fxl_color *front, \
        fxl_color *back
void __real_fxli_shade_batch_checked(SHADE_BATCH_PARAMS);
fxl_status __real_litref_fxl_shade_batch(SHADE_BATCH_PARAMS);
void __wrap_fxli_shade_batch_checked(SHADE_BATCH_PARAMS);
fxl_status __wrap_litref_fxl_shade_batch(SHADE_BATCH_PARAMS);

/* the library's spans light their batches by fxli_shade_batch_checked
 * (fxl_shade_batch without the checks), the copy's by fxl_shade_batch */
void __wrap_fxli_shade_batch_checked(SHADE_BATCH_PARAMS)
{
    rec_add(&rec_on, count, positions, normals, vcolors);
    __real_fxli_shade_batch_checked(prog, count, positions, normals, vcolors, front, back);
}

fxl_status __wrap_litref_fxl_shade_batch(SHADE_BATCH_PARAMS)
{
    rec_add(&rec_off, count, positions, normals, vcolors);
    return __real_litref_fxl_shade_batch(prog, count, positions, normals,
                                         vcolors, front, back);
}

static uint32_t rng = 2463534242u;

static uint32_t next(void) { return rng_xs32(&rng); }

static int32_t span_rand(int32_t lo, int32_t hi)
{
    return (int32_t)(lo + (int64_t)(next() % (uint32_t)((int64_t)hi - lo + 1)));
}

/* A varying of kind `kind`: 0 narrow (below 2^29: eye coordinates and
 * normals of a scene), 1 at the edge of the narrow range, 2 beyond it, 3
 * any int32. */
static int32_t varying(int kind)
{
    switch (kind) {
    case 0:
        return span_rand(-(1 << 22), 1 << 22);
    case 1: {
        static const int32_t edge[4] = {(1 << 29) - 1, -(1 << 29),
                                        1 << 29, -(1 << 29) - 1};
        return (next() & 1) ? edge[next() & 3] : span_rand(-(1 << 29) + 1, (1 << 29) - 1);
    }
    case 2: {
        int32_t m = (1 << 29) + (int32_t)(next() % 0x60000000u);
        return (next() & 1) ? m : -m;
    }
    default:
        return (int32_t)(next() & 0x7fffffffu) - (int32_t)(next() & 1) * 0x7fffffff - (int32_t)(next() & 1);
    }
}

static void make_tris(fxl_svert (*t)[3], int n, int kind)
{
    int i, k, j;

    for (i = 0; i < n; i++) {
        int big = (next() % 8) == 0, affine = (next() % 4) == 0;
        int32_t cx = span_rand(0, LD_W * 16), cy = span_rand(0, LD_H * 16);
        int32_t r = big ? 1 << 18 : span_rand(8, 16 * 24);
        for (k = 0; k < 3; k++) {
            fxl_svert *v = &t[i][k];
            v->x = cx + span_rand(-r, r);
            v->y = cy + span_rand(-r, r);
            v->z = span_rand(0, 65535);
            /* w from 1/4 to 16 (Q16.16) */
            v->w = affine ? 65536 : span_rand(1 << 14, 1 << 20);
            for (j = 0; j < 9; j++)
                v->v[j] = varying(kind == 4 ? (int)(next() % 4) : kind);
        }
    }
}

static fxl_program program(void)
{
    fxl_state st;
    fxl_program pg;
    fxl_fixed pos[4] = {FXL_C(0.3), FXL_C(0.5), FXL_ONE, FXL_ONE};
    fxl_fixed spec[4] = {FXL_C(0.5), FXL_C(0.5), FXL_C(0.5), FXL_ONE};

    assert_int_equal(fxl_state_init(&st), FXL_OK);
    assert_int_equal(fxl_light_enable(&st, 0, 1), FXL_OK);
    assert_int_equal(fxl_lightv(&st, 0, FXL_POSITION, pos), FXL_OK);
    assert_int_equal(fxl_materialv(&st, FXL_FRONT_AND_BACK, FXL_SPECULAR, spec), FXL_OK);
    assert_int_equal(fxl_materialf(&st, FXL_FRONT_AND_BACK, FXL_SHININESS, FXL_INT(20)), FXL_OK);
    assert_int_equal(fxl_light_modeli(&st, FXL_LIGHT_MODEL_LOCAL_VIEWER, 1), FXL_OK);
    assert_int_equal(fxl_compile(&st, &pg), FXL_OK);
    return pg;
}

static void same_varyings(void **state)
{
    static fxl_svert t[NTRI][3];
    static uint8_t pon[LD_W * LD_H * 3], poff[LD_W * LD_H * 3];
    static uint16_t don[LD_W * LD_H], doff[LD_W * LD_H];
    fxl_program pg = program();
    int round, kind, vcolor;
    size_t lit = 0;

    (void)state;
    rec_on.v = malloc(sizeof(int32_t) * 9 * MAXREC);
    rec_off.v = malloc(sizeof(int32_t) * 9 * MAXREC);
    assert_non_null(rec_on.v);
    assert_non_null(rec_off.v);
    for (round = 0; round < 40; round++)
        for (kind = 0; kind <= 4; kind++)
            for (vcolor = 0; vcolor < 2; vcolor++) {
                int n = 1 + (int)(next() % NTRI);
                /* one band of LD_W x LD_H RGB888, lit per pixel by pg,
                 * vertex colours (v[6..8]) read when vcolor */
                const tri_frame f = {LD_W, LD_H, FXL_PIXEL_RGB888, FXL_SHADE_PIXEL,
                                     0, &pg, 9, vcolor};
                int m, k;

                make_tris(t, n, kind);
                for (m = 0; m < n && !vcolor; m++)
                    for (k = 0; k < 3; k++)
                        t[m][k].v[6] = t[m][k].v[7] = t[m][k].v[8] = 0;
                rec_on.n = rec_off.n = 0;
                tri_draw_lib(&f, (const fxl_svert(*)[3])t, n, pon, don);
                tri_draw_copy(&f, (const fxl_svert(*)[3])t, n, poff, doff);
                assert_true(rec_on.n < MAXREC);
                assert_int_equal(rec_on.n, rec_off.n);
                if (memcmp(rec_on.v, rec_off.v, sizeof(int32_t) * 9 * rec_on.n) != 0) {
                    size_t i;
                    int j;
                    for (i = 0; i < rec_on.n; i++)
                        for (j = 0; j < 9; j++)
                            if (rec_on.v[9 * i + j] != rec_off.v[9 * i + j]) {
                                printf("round %d kind %d vcolor %d: pixel %u varying %d is %d, was %d\n",
                                       round, kind, vcolor, (unsigned)i, j,
                                       (int)rec_on.v[9 * i + j], (int)rec_off.v[9 * i + j]);
                                fail();
                            }
                }
                assert_memory_equal(pon, poff, sizeof pon);
                assert_memory_equal(don, doff, sizeof don);
                lit += rec_on.n;
            }
    /* the frames were not empty */
    printf("%u pixels lit, the same varyings\n", (unsigned)lit);
    assert_true(lit > 100000);
    free(rec_on.v);
    free(rec_off.v);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(same_varyings),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
