/*
 * test_raster.c - the band renderer (fxl_raster.h): bands equal a whole
 * frame, near-plane clipping, the fill rule, culling and two-sided colours,
 * robustness (degenerate triangles, huge coordinates, zero normals), pixel
 * formats and dithering, the colour each shading mode gives at known
 * points compared with fxl_shade, objects with their own program in one
 * draw, bins (the same pixels with, without and with too small bin memory)
 * and the spans' line-to-line walk (the bounds of the per-line divides).
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "fixlight/fixlight.h"
#include "fixlight/fxl_raster.h"
#include "mesh/mesh.h"
#include "../../src/raster/fxl_raster_tri.h" /* fxli_walk, fxli_line_span */
#include "scene/render_setup.h"
#include "scene/scene_fxl.h"
#include "test_rng.h"
#include "test_tri.h" /* walk_tri, box_lines */
#include "test_view.h" /* perspective */

#define W 64
#define H 48

/* A whole frame assembled from the bands, RGB888 (RGB565 widened). */
typedef struct {
    int w, h, bands, next_y, bad_rect;
    fxl_pixel_format fmt;
    uint8_t *rgb;
} frame;

static int collect(void *user, int x0, int y0, int x1, int y1,
                   const void *px)
{
    frame *f = user;
    int x, y;

    if (x0 != 0 || x1 != f->w - 1 || y0 != f->next_y || y1 < y0 || y1 >= f->h)
        f->bad_rect = 1;
    f->next_y = y1 + 1;
    f->bands++;
    for (y = y0; y <= y1; y++)
        for (x = 0; x <= x1 - x0; x++) {
            uint8_t *d = &f->rgb[3 * ((size_t)y * f->w + x)];
            size_t i = (size_t)(y - y0) * (x1 - x0 + 1) + x;
            if (f->fmt == FXL_PIXEL_RGB888) {
                memcpy(d, (const uint8_t *)px + 3 * i, 3);
            } else {
                uint16_t p = ((const uint16_t *)px)[i];
                d[0] = (uint8_t)((p >> 11) << 3);
                d[1] = (uint8_t)(((p >> 5) & 63) << 2);
                d[2] = (uint8_t)((p & 31) << 3);
            }
        }
    return 0;
}

/* RASTER_DUMP=DIR writes each frame rendered as DIR/NNN.ppm (debugging) */
static void dump(const frame *f)
{
    static int n;
    const char *dir = getenv("RASTER_DUMP");
    char name[512];
    FILE *o;

    if (dir == NULL)
        return;
    snprintf(name, sizeof name, "%s/%03d.ppm", dir, n++);
    o = fopen(name, "wb");
    if (o == NULL)
        return;
    fprintf(o, "P6\n%d %d\n255\n", f->w, f->h);
    fwrite(f->rgb, 3, (size_t)f->w * f->h, o);
    fclose(o);
}

static fxl_program lit_program(int two_side, int local_viewer)
{
    fxl_state st;
    fxl_program pg;
    fxl_fixed pos[4] = {FXL_C(0.3), FXL_C(0.5), FXL_ONE, 0};
    fxl_fixed spec[4] = {FXL_C(0.5), FXL_C(0.5), FXL_C(0.5), FXL_ONE};
    fxl_fixed back[4] = {FXL_C(0.1), FXL_C(0.2), FXL_C(0.9), FXL_ONE};

    assert_int_equal(fxl_state_init(&st), FXL_OK);
    assert_int_equal(fxl_light_enable(&st, 0, 1), FXL_OK);
    assert_int_equal(fxl_lightv(&st, 0, FXL_POSITION, pos), FXL_OK);
    assert_int_equal(fxl_materialv(&st, FXL_FRONT, FXL_SPECULAR, spec), FXL_OK);
    assert_int_equal(fxl_materialf(&st, FXL_FRONT, FXL_SHININESS, FXL_INT(20)), FXL_OK);
    assert_int_equal(fxl_materialv(&st, FXL_BACK, FXL_DIFFUSE, back), FXL_OK);
    assert_int_equal(fxl_light_modeli(&st, FXL_LIGHT_MODEL_TWO_SIDE, two_side), FXL_OK);
    assert_int_equal(fxl_light_modeli(&st, FXL_LIGHT_MODEL_LOCAL_VIEWER, local_viewer), FXL_OK);
    assert_int_equal(fxl_compile(&st, &pg), FXL_OK);
    return pg;
}

static void base_config(fxl_raster_config *c, int w, int h, int bh)
{
    memset(c, 0, sizeof *c);
    c->width = w;
    c->height = h;
    c->band_height = bh;
    c->format = FXL_PIXEL_RGB888;
    c->shading = FXL_SHADE_GOURAUD;
    c->cull = 1;
    c->background.r = c->background.g = c->background.b = 0;
    fxl_mat4_identity(&c->projection);
}

/* Two tori over one mesh (hm, fm: made here): the first in front of the
 * camera, the second nearer and to the right, crossing the near plane and
 * the right and bottom edges; programs NULL and no work arrays. */
static void torus_pair(host_mesh *hm, fxl_mesh *fm, fxl_raster_object o[2])
{
    double mv[16];
    scene_render sr;
    int k;

    memset(hm, 0, sizeof *hm);
    assert_int_equal(mesh_torus(hm, 1.0, 0.4, 24, 12), 0);
    *fm = mesh_fxl(hm);
    memset(&sr, 0, sizeof sr);
    sr.eye[1] = 1.5;
    sr.eye[2] = 3.0;
    sr.up[1] = 1.0;
    memcpy(sr.model, (double[16]){1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}, sizeof sr.model);
    render_modelview_matrix(&sr, 0, 1, mv);
    memset(o, 0, 2 * sizeof *o);
    for (k = 0; k < 2; k++) {
        o[k].mesh = fm;
        render_mat_fxl(mv, &o[k].modelview);
    }
    o[1].modelview.m[0][3] += FXL_C(0.9);
    o[1].modelview.m[1][3] -= FXL_C(0.5);
    o[1].modelview.m[2][3] += FXL_C(2.2);
}

/* The torus_pair frames' configuration: band height bh, shading mode m
 * (Gouraud: RGB565 dithered), culling cull. */
static void pair_config(fxl_raster_config *c, int bh, int m, int cull)
{
    base_config(c, W, H, bh);
    c->shading = (fxl_shading)m;
    c->format = m == 1 ? FXL_PIXEL_RGB565 : FXL_PIXEL_RGB888;
    c->dither = m == 1;
    c->cull = cull;
    perspective(&c->projection, W, H, 45, 0.5, 20);
}

/* Bin memory render() gives the renderer (fxl_raster_set_bins), or none. */
static uint16_t *render_bins;
static size_t render_bin_bytes;
/* ... and vertex cache memory (fxl_raster_set_vertex_cache), or none */
static void *render_vcache;
static size_t render_vcache_bytes;
/* fxl_raster_bins_needed() after render()'s frame */
static size_t render_bins_needed;

/* Renders objects into f (allocated); returns fxl_raster_draw's value. */
static int render(const fxl_raster_config *c, const fxl_program *pg,
                  fxl_raster_object *objs, size_t n, frame *f)
{
    fxl_raster r;
    void *band = malloc(FXL_RASTER_BAND_BYTES(c->width, c->band_height, c->format));
    uint16_t *depth = malloc(FXL_RASTER_DEPTH_BYTES(c->width, c->band_height));
    int rc;

    assert_non_null(band);
    assert_non_null(depth);
    memset(f, 0, sizeof *f);
    f->w = c->width;
    f->h = c->height;
    f->fmt = c->format;
    f->rgb = calloc((size_t)c->width * c->height, 3);
    assert_non_null(f->rgb);
    assert_int_equal(fxl_raster_init(&r, c, band, depth), FXL_OK);
    assert_int_equal(fxl_raster_set_bins(&r, render_bins, render_bin_bytes), FXL_OK);
    assert_int_equal(fxl_raster_set_vertex_cache(&r, render_vcache, render_vcache_bytes), FXL_OK);
    assert_int_equal(fxl_raster_bins_needed(&r), 0); /* no frame yet */
    rc = fxl_raster_draw(&r, pg, objs, n, collect, f);
    render_bins_needed = fxl_raster_bins_needed(&r);
    dump(f);
    if (rc == 0) {
        assert_int_equal(f->bad_rect, 0);
        assert_int_equal(f->next_y, c->height);
    }
    free(band);
    free(depth);
    return rc;
}

static const uint8_t *px(const frame *f, int x, int y)
{
    return &f->rgb[3 * ((size_t)y * f->w + x)];
}

static int lit(const frame *f, int x, int y)
{
    const uint8_t *p = px(f, x, y);
    return p[0] | p[1] | p[2];
}

/* ---- bands ----------------------------------------------------------- */

static void test_bands_equal_whole_frame(void **state)
{
    static const fxl_shading modes[3] = {FXL_SHADE_FLAT, FXL_SHADE_GOURAUD, FXL_SHADE_PIXEL};
    static const int bh[] = {1, 7, 16, H};
    fxl_program pg = lit_program(1, 1);
    host_mesh hm;
    fxl_mesh fm;
    fxl_raster_object pair[2], o;
    int m, b;

    (void)state;
    torus_pair(&hm, &fm, pair); /* the first of the pair only */
    o = pair[0];
    o.work = malloc(hm.nv * sizeof *o.work);
    for (m = 0; m < 3; m++) {
        frame whole, f;
        fxl_raster_config c;
        base_config(&c, W, H, H);
        c.shading = modes[m];
        c.format = m == 1 ? FXL_PIXEL_RGB565 : FXL_PIXEL_RGB888;
        c.dither = m == 1;
        perspective(&c.projection, W, H, 45, 0.5, 20);
        assert_int_equal(render(&c, &pg, &o, 1, &whole), 0);
        assert_int_equal(whole.bands, 1);
        {
            int x, y, n = 0;
            for (y = 0; y < H; y++)
                for (x = 0; x < W; x++)
                    n += lit(&whole, x, y) != 0;
            assert_true(n > W * H / 5); /* the torus is there */
        }
        for (b = 0; b < 3; b++) {
            c.band_height = bh[b];
            assert_int_equal(render(&c, &pg, &o, 1, &f), 0);
            assert_int_equal(f.bands, (H + bh[b] - 1) / bh[b]);
            assert_memory_equal(f.rgb, whole.rgb, (size_t)W * H * 3);
            free(f.rgb);
        }
        free(whole.rgb);
    }
    free(o.work);
    mesh_free(&hm);
}

/* ---- clipping -------------------------------------------------------- */

static fxl_vec3 v3(double x, double y, double z)
{
    fxl_vec3 v;
    v.x = scene_fixed(x);
    v.y = scene_fixed(y);
    v.z = scene_fixed(z);
    return v;
}

/* fxli_clip_outcode against the planes as fxl_raster_internal.h states
 * them (z >= -w, z <= w, w >= 2^-10, |x|, |y| <= G w), on the planes'
 * boundaries, one step off them and at the Q16.16 extremes. */
static void test_clip_outcode(void **state)
{
    static const int32_t vals[] = { INT32_MIN, INT32_MIN + 1, -65536 * 8 - 1, -65536 * 8,
                                    -65537, -65536, -65535, -513, -512, -511, -65, -64,
                                    -63, -1, 0, 1, 63, 64, 65, 511, 512, 513, 65535,
                                    65536, 65537, 65536 * 8, 65536 * 8 + 1, INT32_MAX - 1,
                                    INT32_MAX };
    size_t n = sizeof vals / sizeof vals[0], a, b, k;
    uint64_t seed = 12345;
    (void)state;
    for (k = 0; k < 200000; k++) {
        fxl_fixed c[4];
        int64_t x, y, z, w;
        unsigned want = 0;
        int j;
        for (j = 0; j < 4; j++) {
            uint64_t u = rng_lcg64(&seed);
            /* mostly values near the planes of the chosen w */
            c[j] = (u >> 40) & 1 ? vals[(u >> 8) % n] : (fxl_fixed)(int32_t)(u >> 16);
        }
        if (k < n * n) { /* every pair of the edge values as (x, w) and (z, w) */
            a = k / n;
            b = k % n;
            c[0] = vals[a];
            c[2] = vals[a];
            c[3] = vals[b];
            /* y on the guard planes (8 w), saturated to Q16.16 */
            {
                int64_t y8 = (int64_t)vals[b] * 8;
                c[1] = y8 > INT32_MAX ? INT32_MAX : y8 < INT32_MIN ? INT32_MIN : (fxl_fixed)y8;
            }
        }
        x = c[0]; y = c[1]; z = c[2]; w = c[3];
        if (z < -w) want |= FXL_CLIP_NEAR;
        if (z > w) want |= FXL_CLIP_FAR;
        if (w < FXL_W_MIN) want |= FXL_CLIP_W;
        if (x < -FXL_GUARD * w) want |= FXL_CLIP_LEFT;
        if (x > FXL_GUARD * w) want |= FXL_CLIP_RIGHT;
        if (y < -FXL_GUARD * w) want |= FXL_CLIP_BOTTOM;
        if (y > FXL_GUARD * w) want |= FXL_CLIP_TOP;
        if (fxli_clip_outcode(c) != want)
            fail_msg("outcode of (%ld, %ld, %ld, %ld): %#x, planes say %#x", (long)x,
                     (long)y, (long)z, (long)w, fxli_clip_outcode(c), want);
    }
}

static void test_near_plane_clip(void **state)
{
    /* A floor triangle at y = -1 from 3 units ahead to 2 units behind the
     * eye: only its front part is visible, running off the bottom of the
     * screen. Dropping it would leave the bottom empty; dividing by the
     * behind vertex's negative w would wrap pixels to the top. */
    fxl_vec3 pos[3], nrm[3];
    uint16_t idx[3] = {0, 1, 2};
    fxl_mesh m = {pos, nrm, NULL, idx, 3, 1};
    fxl_raster_vertex work[3];
    fxl_raster_object o = {0};
    fxl_raster_config c;
    fxl_program pg = lit_program(0, 0);
    frame f;
    int x, y, top = 0, bottom = 0;

    (void)state;
    pos[0] = v3(-1.5, -1, -3);
    pos[1] = v3(0, -1, 2);
    pos[2] = v3(1.5, -1, -3);
    nrm[0] = nrm[1] = nrm[2] = v3(0, 1, 0);
    o.mesh = &m;
    o.work = work;
    fxl_mat4_identity(&o.modelview);
    base_config(&c, W, H, 5);
    c.cull = 0;
    perspective(&c.projection, W, H, 60, 0.5, 20);
    assert_int_equal(render(&c, &pg, &o, 1, &f), 0);
    for (y = 0; y < H; y++)
        for (x = 0; x < W; x++) {
            if (!lit(&f, x, y))
                continue;
            if (y < H / 2)
                top++;
            else
                bottom++;
        }
    assert_int_equal(top, 0);                /* nothing wrapped */
    assert_true(lit(&f, W / 2, H - 1));      /* runs off the bottom */
    assert_true(lit(&f, W / 2, H - 8));      /* the far part (edge at y 38) */
    assert_false(lit(&f, W / 2, 36));        /* not beyond the far edge */
    assert_false(lit(&f, 2, H - 8));         /* nor the side edges */
    assert_true(bottom > W * H / 10);
    free(f.rgb);

    /* every vertex behind the eye: nothing at all */
    pos[0] = v3(-1, -1, 1);
    pos[1] = v3(0, -1, 2);
    pos[2] = v3(1, -1, 1);
    assert_int_equal(render(&c, &pg, &o, 1, &f), 0);
    for (y = 0; y < H; y++)
        for (x = 0; x < W; x++)
            assert_false(lit(&f, x, y));
    free(f.rgb);
}


/* The span's divide-free quotients (fxl_raster_div.h) against C's
 * division: fxli_seg_div (a segment's colour step) for every n in 2..64
 * and every |v| < 2^16 + 2^9; fxli_div32_16 with fxli_recip31 (fxli_vary_g on
 * cores without a divide) for every denominator in [2^15, 2^16) and
 * numerators t 2^15 + d / 2 with t at the ends, the middle and a stride
 * of 0..d (the host renders with the divide, so only this test and the
 * Cortex-M0+ frames check these quotients). */
static void test_span_divides(void **state)
{
    int32_t v;
    uint32_t d, t;
    int n;

    (void)state;
    for (n = 2; n <= 64; n++)
        for (v = -66047; v <= 66047; v++)
            if (fxli_seg_div(v, n) != v / n)
                fail_msg("fxli_seg_div(%d, %d) = %d, not %d", (int)v, n,
                         (int)fxli_seg_div(v, n), (int)(v / n));
    for (d = 32768; d < 65536; d++) {
        uint32_t r = fxli_recip31(d), rem;
        uint32_t ts[6];
        int k;

        ts[0] = 0;
        ts[1] = 1;
        ts[2] = d / 3;
        ts[3] = d / 2;
        ts[4] = d - 1;
        ts[5] = d;
        for (k = 0; k < 6; k++) {
            uint32_t m = (ts[k] << 15) + (d >> 1);
            if (fxli_div32_16(m, d, r, &rem) != m / d)
                fail_msg("fxli_div32_16(%u, %u) = %u, not %u", m, d,
                         fxli_div32_16(m, d, r, &rem), m / d);
        }
        for (t = d % 211; t <= d; t += 211) {
            uint32_t m = (t << 15) + (d >> 1);
            if (fxli_div32_16(m, d, r, &rem) != m / d)
                fail_msg("fxli_div32_16(%u, %u) = %u, not %u", m, d,
                         fxli_div32_16(m, d, r, &rem), m / d);
        }
    }
}
/* A deterministic 32-bit sequence for the quotient tests below. */
static uint32_t lcg_next(uint32_t *s)
{
    uint32_t v = rng_lcg(s);
    return v ^ (v >> 15);
}

static int64_t floor_div_ref(int64_t a, int64_t b)
{
    int64_t q = a / b;
    return (a % b != 0 && a < 0) ? q - 1 : q;
}

/* The set-up's divide-free quotients (fxl_raster_internal.h) against 64-bit
 * division: a g32 triangle's reciprocal (fxli_inva_g32: Newton steps, no
 * divide) and weight steps
 * trunc(-16 dy 2^30 / A) capped at 2^32 (fxli_step_g32) for areas at the
 * ends, near powers of two and spread over [1, 2^30), every |dy| < 2^15
 * on a stride and at the cap's edge; and the viewport transform
 * (fxli_project, 32-bit divides where the numerators fit) against its
 * 64-bit floor formula, inside and outside the near and far planes. The
 * host renders with the same code, so only this test checks them
 * against the exact values. */
static void test_setup_quotients(void **state)
{
    uint32_t seed = 12345u;
    int i;

    (void)state;
    {
        /* the reciprocal of every V = A 2^es on a stride (A = V, es = 0),
         * and the ends */
        uint32_t V;
        int es;
        for (V = 1u << 29; V < (1u << 30) && V >= (1u << 29); V += 4093u)
            if (fxli_inva_g32(V, &es) != (((uint64_t)1 << 61) - 1) / V || es != 0)
                fail_msg("fxli_inva_g32(%u) = %u, not %u", V, fxli_inva_g32(V, &es),
                         (uint32_t)((((uint64_t)1 << 61) - 1) / V));
        V = (1u << 30) - 1u;
        assert_int_equal(fxli_inva_g32(V, &es), (((uint64_t)1 << 61) - 1) / V);
    }
    for (i = 0; i < 60000; i++) {
        uint32_t A, inva, V;
        int es, k;
        int32_t dys[12];

        A = i < 30 ? 1u << i
            : i < 90 ? (1u << (i % 30)) + (uint32_t)(i / 30 % 2 ? 1 : -1)
            : i % 3 == 0 ? 1u + lcg_next(&seed) % 4096u
                         : 1u + lcg_next(&seed) % ((1u << 30) - 1u);
        if (A < 1 || A >= (1u << 30))
            continue;
        inva = fxli_inva_g32(A, &es);
        V = A << es;
        assert_true(V >= (1u << 29) && V < (1u << 30));
        assert_int_equal(inva, (((uint64_t)1 << 61) - 1) / V);
        dys[0] = 0;
        dys[1] = 1;
        dys[2] = -1;
        dys[3] = 32767;
        dys[4] = -32767;
        /* about the cap: |16 dy| 2^30 / A near 2^32 */
        dys[5] = (int32_t)(A / 4u < 32767u ? A / 4u : 32767u);
        dys[6] = -dys[5];
        dys[7] = dys[5] > 0 ? dys[5] - 1 : 0;
        dys[8] = (int32_t)(lcg_next(&seed) % 65535u) - 32767;
        dys[9] = (int32_t)(lcg_next(&seed) % 65535u) - 32767;
        dys[10] = (int32_t)(lcg_next(&seed) % 256u) - 128;
        dys[11] = (int32_t)(lcg_next(&seed) % (A / 4u + 2u < 32767u ? A / 4u + 2u : 32767u));
        for (k = 0; k < 12; k++) {
            int64_t want = (-16 * (int64_t)dys[k] * ((int64_t)1 << 30)) / (int64_t)A;
            int64_t got = fxli_step_g32(A, inva, es, dys[k]);
            if (want > ((int64_t)1 << 32))
                want = (int64_t)1 << 32;
            if (want < -((int64_t)1 << 32))
                want = -((int64_t)1 << 32);
            if (got != want)
                fail_msg("fxli_step_g32(A %u, dy %d) = %lld, not %lld", A,
                         (int)dys[k], (long long)got, (long long)want);
        }
    }
    {
        fxl_raster r;
        static const int dims[3][2] = {{240, 240}, {1, 4096}, {4096, 3}};
        int d;

        memset(&r, 0, sizeof r);
        for (d = 0; d < 3; d++) {
            r.cfg.width = dims[d][0];
            r.cfg.height = dims[d][1];
            for (i = 0; i < 200000; i++) {
                fxl_fixed c[4];
                int64_t w, hw = (int64_t)r.cfg.width * 8,
                           hh = (int64_t)r.cfg.height * 8, zq;
                int32_t x, y, z, wx, wy, wz;
                int scale = (int)(lcg_next(&seed) % 31u);
                int k;

                c[3] = (fxl_fixed)(lcg_next(&seed) >> (1 + scale));
                if (i % 97 == 0)
                    c[3] = -(fxl_fixed)(lcg_next(&seed) >> 2);
                w = c[3] > 0 ? c[3] : 1;
                for (k = 0; k < 3; k++) {
                    /* mostly inside (|c| <= w, the guard's 8 w for x, y),
                     * sometimes anything */
                    uint32_t u = lcg_next(&seed);
                    if (i % 5 == 0)
                        c[k] = (fxl_fixed)(int32_t)(u ^ 0x80000000u) ;
                    else
                        c[k] = (fxl_fixed)((int64_t)(u % (2u * (uint32_t)(w < 0x3fffffff ? w : 0x3fffffff) + 1u)) -
                                           (w < 0x3fffffff ? w : 0x3fffffff));
                }
                fxli_project(&r, c, &x, &y, &z);
                wx = (int32_t)(hw + floor_div_ref(2 * (int64_t)c[0] * hw + w, 2 * w));
                wy = (int32_t)(hh - floor_div_ref(2 * (int64_t)c[1] * hh + w, 2 * w));
                zq = floor_div_ref(((int64_t)c[2] + w) * 65535 + w, 2 * w);
                wz = (int32_t)(zq < 0 ? 0 : zq > 65535 ? 65535 : zq);
                if (x != wx || y != wy || z != wz)
                    fail_msg("fxli_project(%ld %ld %ld %ld) = %ld %ld %ld, not %ld %ld %ld",
                             (long)c[0], (long)c[1], (long)c[2], (long)c[3], (long)x,
                             (long)y, (long)z, (long)wx, (long)wy, (long)wz);
            }
        }
    }
}
/* ---- fill rule, culling, two sides ------------------------------------ */

static void test_fill_rule(void **state)
{
    /* A fan of 8 triangles around an off-grid centre covering a square,
     * plus the square's two halves: drawn one at a time, the coverage
     * counts add up to the union exactly (no pixel twice, none missed). */
    fxl_vec3 pos[10], nrm[10];
    uint16_t idx[3];
    fxl_mesh m = {pos, nrm, NULL, idx, 10, 1};
    fxl_raster_vertex work[10];
    fxl_raster_object o = {0};
    fxl_raster_config c;
    fxl_program pg = lit_program(0, 0);
    static const double ring[9][2] = {{-0.8, -0.7}, {0.1, -0.7}, {0.8, -0.7}, {0.8, 0.05},
                                      {0.8, 0.7},   {-0.1, 0.7}, {-0.8, 0.7}, {-0.8, 0.0},
                                      {-0.8, -0.7}};
    int k, x, y, total = 0, uni = 0;
    uint8_t cover[W * H];

    (void)state;
    memset(cover, 0, sizeof cover);
    pos[0] = v3(0.0137, -0.0291, -1);
    for (k = 0; k < 9; k++)
        pos[1 + k] = v3(ring[k][0], ring[k][1], -1);
    for (k = 0; k < 10; k++)
        nrm[k] = v3(0, 0, 1);
    o.mesh = &m;
    o.work = work;
    fxl_mat4_identity(&o.modelview);
    base_config(&c, W, H, 16);
    c.cull = 0;
    for (k = 0; k < 8; k++) {
        frame f;
        idx[0] = 0;
        idx[1] = (uint16_t)(1 + k);
        idx[2] = (uint16_t)(2 + k);
        assert_int_equal(render(&c, &pg, &o, 1, &f), 0);
        for (y = 0; y < H; y++)
            for (x = 0; x < W; x++)
                if (lit(&f, x, y)) {
                    total++;
                    cover[y * W + x]++;
                }
        free(f.rgb);
    }
    for (k = 0; k < W * H; k++) {
        assert_true(cover[k] <= 1);
        uni += cover[k] != 0;
    }
    assert_int_equal(total, uni);
    /* the square spans x in [-0.8, 0.8] -> pixel centres 7..56, y 8..40 */
    for (y = 8; y < 40; y++)
        for (x = 7; x < 57; x++)
            assert_int_equal(cover[y * W + x], 1);
}

static void test_cull_and_back_colour(void **state)
{
    fxl_vec3 pos[3], nrm[3];
    uint16_t idx[3] = {0, 2, 1}; /* clockwise on screen: a back face */
    fxl_mesh m = {pos, nrm, NULL, idx, 3, 1};
    fxl_raster_vertex work[3];
    fxl_raster_object o = {0};
    fxl_raster_config c;
    fxl_program pg = lit_program(1, 0);
    fxl_color fr, bk;
    fxl_vec3 n = v3(0, 0, 1), p = v3(0, 0, -1);
    frame f;

    (void)state;
    pos[0] = v3(-0.9, -0.9, -1);
    pos[1] = v3(0.9, -0.9, -1);
    pos[2] = v3(0, 0.9, -1);
    nrm[0] = nrm[1] = nrm[2] = n;
    o.mesh = &m;
    o.work = work;
    fxl_mat4_identity(&o.modelview);
    base_config(&c, W, H, 16);
    assert_int_equal(render(&c, &pg, &o, 1, &f), 0);
    assert_false(lit(&f, W / 2, H / 2)); /* culled */
    free(f.rgb);
    c.cull = 0;
    c.shading = FXL_SHADE_FLAT;
    assert_int_equal(render(&c, &pg, &o, 1, &f), 0);
    assert_int_equal(fxl_shade(&pg, &p, &n, NULL, &fr, &bk), FXL_OK);
    assert_int_equal(px(&f, W / 2, H / 2)[2], fxl_channel8(bk.b));
    assert_int_equal(px(&f, W / 2, H / 2)[0], fxl_channel8(bk.r));
    free(f.rgb);
    /* the same triangle wound counter-clockwise: the front colour */
    idx[1] = 1;
    idx[2] = 2;
    assert_int_equal(render(&c, &pg, &o, 1, &f), 0);
    assert_int_equal(px(&f, W / 2, H / 2)[0], fxl_channel8(fr.r));
    free(f.rgb);
}

/* ---- robustness ------------------------------------------------------- */

static void test_degenerate_huge_zero_normals(void **state)
{
    /* degenerate triangles (a repeated index, collinear points), vertices
     * at +-30000, zero normals, a triangle through the eye */
    fxl_vec3 pos[8], nrm[8];
    uint16_t idx[] = {0, 0, 1, 0, 1, 2, 3, 4, 5, 3, 5, 6, 0, 6, 7, 7, 7, 7, 1, 4, 6};
    fxl_mesh m = {pos, nrm, NULL, idx, 8, sizeof idx / sizeof idx[0] / 3};
    fxl_raster_vertex work[8];
    fxl_raster_object o = {0};
    fxl_raster_config c;
    fxl_program pg = lit_program(1, 1);
    int mode, cull;

    (void)state;
    pos[0] = v3(-1, -1, -3);
    pos[1] = v3(0, 0, -3);
    pos[2] = v3(1, 1, -3); /* collinear with 0 and 1 */
    pos[3] = v3(-30000, -30000, -30000);
    pos[4] = v3(30000, -30000, -2);
    pos[5] = v3(30000, 30000, 30000);
    pos[6] = v3(-30000, 30000, -1);
    pos[7] = v3(0, 0, 0); /* the eye itself */
    nrm[0] = v3(0, 0, 0);
    nrm[1] = v3(0, 0, 1);
    nrm[2] = v3(0, 0, 0);
    nrm[3] = v3(30000, 0, 0);
    nrm[4] = v3(0, 0, 0);
    nrm[5] = v3(0, -30000, 30000);
    nrm[6] = v3(0, 0, 0);
    nrm[7] = v3(0, 0, 0);
    o.mesh = &m;
    o.work = work;
    fxl_mat4_identity(&o.modelview);
    for (mode = 0; mode < 3; mode++)
        for (cull = 0; cull < 2; cull++) {
            frame f;
            base_config(&c, W, H, 3);
            c.shading = (fxl_shading)mode;
            c.cull = cull;
            perspective(&c.projection, W, H, 60, 0.01, 30000);
            assert_int_equal(render(&c, &pg, &o, 1, &f), 0);
            free(f.rgb);
            /* and with a huge model scale (saturating matrices) */
            o.modelview.m[0][0] = o.modelview.m[1][1] = o.modelview.m[2][2] = FXL_INT(30000);
            assert_int_equal(render(&c, &pg, &o, 1, &f), 0);
            free(f.rgb);
            fxl_mat4_identity(&o.modelview);
        }
}

static void test_bad_arguments(void **state)
{
    fxl_vec3 pos[3], nrm[3];
    uint16_t idx[3] = {0, 1, 3};
    fxl_mesh m = {pos, nrm, NULL, idx, 3, 1};
    fxl_raster_vertex work[3];
    fxl_raster_object o = {0};
    fxl_raster_config c;
    fxl_raster r;
    fxl_program pg = lit_program(0, 0);
    uint8_t band[W * 3];
    uint16_t depth[W];
    frame f;

    (void)state;
    memset(pos, 0, sizeof pos);
    memset(nrm, 0, sizeof nrm);
    memset(&f, 0, sizeof f);
    o.mesh = &m;
    o.work = work;
    fxl_mat4_identity(&o.modelview);
    base_config(&c, W, H, 1);
    assert_int_equal(fxl_raster_init(&r, &c, band, depth), FXL_OK);
    assert_int_equal(fxl_raster_draw(&r, &pg, &o, 1, collect, &f), FXL_ERR_RANGE);
    assert_int_equal(f.bands, 0);
    c.band_height = H + 1;
    assert_int_equal(fxl_raster_init(&r, &c, band, depth), FXL_ERR_RANGE);
    c.band_height = 1;
    c.width = FXL_RASTER_MAX_DIM + 1;
    assert_int_equal(fxl_raster_init(&r, &c, band, depth), FXL_ERR_RANGE);
    c.width = W;
    c.shading = (fxl_shading)7;
    assert_int_equal(fxl_raster_init(&r, &c, band, depth), FXL_ERR_ENUM);
    assert_int_equal(fxl_raster_init(&r, &c, NULL, depth), FXL_ERR_NULL);
}

/* fxl_raster_draw's index check (check_objects: an index past the last
 * vertex is FXL_ERR_RANGE, before anything is drawn), at every position
 * of the four-a-trip loop and its tail (5 triangles: 15 indices, three
 * trips and three more), with the index one past the last vertex and
 * 65,535, and the last vertex itself allowed; a mesh of 65,536 vertices
 * takes index 65,535. Fails (checked, by breaking fxl_raster.c) with the
 * last trip's fourth index or the tail left out, or the bound one
 * further. */
static void test_index_range(void **state)
{
    enum { NV = 4, NT = 5 };
    fxl_vec3 *pos = calloc(65536, sizeof *pos), *nrm = calloc(65536, sizeof *nrm);
    fxl_raster_vertex *work = malloc(65536 * sizeof *work);
    uint16_t idx[3 * NT];
    fxl_mesh m;
    fxl_raster_object o;
    fxl_raster_config c;
    fxl_program pg = lit_program(0, 0);
    frame f;
    int p, k, v;

    (void)state;
    assert_non_null(pos);
    assert_non_null(nrm);
    assert_non_null(work);
    memset(&m, 0, sizeof m);
    m.positions = pos;
    m.normals = nrm;
    m.indices = idx;
    m.vertex_count = NV;
    m.triangle_count = NT;
    memset(&o, 0, sizeof o);
    o.mesh = &m;
    o.work = work;
    fxl_mat4_identity(&o.modelview);
    base_config(&c, W, H, 16);
    for (p = 0; p < 3 * NT; p++)
        for (v = 0; v < 3; v++) {
            for (k = 0; k < 3 * NT; k++)
                idx[k] = (uint16_t)(k % NV);
            idx[p] = (uint16_t)(v == 0 ? NV - 1 : v == 1 ? NV : 65535);
            if (v == 0) {
                assert_int_equal(render(&c, &pg, &o, 1, &f), 0);
                free(f.rgb);
            } else {
                assert_int_equal(render(&c, &pg, &o, 1, &f), FXL_ERR_RANGE);
                assert_int_equal(f.bands, 0);
                free(f.rgb);
            }
        }
    m.vertex_count = 65536;
    idx[3 * NT - 1] = 65535;
    idx[0] = 65535;
    assert_int_equal(render(&c, &pg, &o, 1, &f), 0);
    free(f.rgb);
    free(pos);
    free(nrm);
    free(work);
}

static int stop_at_second(void *user, int x0, int y0, int x1, int y1, const void *p)
{
    int *n = user;
    (void)x0, (void)y0, (void)x1, (void)y1, (void)p;
    return ++*n == 2 ? 42 : 0;
}

static void test_flush_abort(void **state)
{
    fxl_vec3 pos[1] = {{0, 0, 0}}, nrm[1] = {{0, 0, FXL_ONE}};
    fxl_mesh m = {pos, nrm, NULL, NULL, 1, 0};
    fxl_raster_vertex work[1];
    fxl_raster_object o = {&m, {{{0}}}, work, NULL};
    fxl_raster_config c;
    fxl_raster r;
    fxl_program pg = lit_program(0, 0);
    uint8_t band[W * 3 * 4];
    uint16_t depth[W * 4];
    int n = 0;

    (void)state;
    base_config(&c, W, H, 4);
    assert_int_equal(fxl_raster_init(&r, &c, band, depth), FXL_OK);
    assert_int_equal(fxl_raster_draw(&r, &pg, &o, 1, stop_at_second, &n), 42);
    assert_int_equal(n, 2);
}

/* ---- pixel formats ---------------------------------------------------- */

static void test_rgb565_and_dither(void **state)
{
    int i, x, y;

    (void)state;
    /* rounding to nearest without dither */
    for (i = 0; i <= 65536; i += 97) {
        uint16_t p = fxl_rgb565(i, i, i, 0, 0, 0);
        int r = (int)floor(i * 31.0 / 65536.0 + 0.5), g = (int)floor(i * 63.0 / 65536.0 + 0.5);
        assert_int_equal(p >> 11, r);
        assert_int_equal((p >> 5) & 63, g);
        assert_int_equal(p & 31, r);
    }
    assert_int_equal(fxl_channel8(FXL_ONE), 255);
    assert_int_equal(fxl_channel8(-5), 0);
    assert_int_equal(fxl_channel8(FXL_HALF), 128);
    for (x = 0; x < 4; x++)
        for (y = 0; y < 4; y++) {
            assert_int_equal(fxl_rgb565(0, 0, 0, 1, x, y), 0);
            assert_int_equal(fxl_rgb565(FXL_ONE, FXL_ONE, FXL_ONE, 1, x, y), 0xffff);
            assert_int_equal(fxl_rgb565(FXL_INT(2), FXL_INT(2), FXL_INT(2), 1, x, y), 0xffff);
        }
    /* a gradient: each 4x4 tile's mean equals the value within 1/32 of a
     * 5-bit step, and each pixel is one of the two nearest levels */
    for (i = 0; i <= 65536; i += 331) {
        double sum = 0.0, want = i * 31.0 / 65536.0;
        for (y = 0; y < 4; y++)
            for (x = 0; x < 4; x++) {
                int r = fxl_rgb565(i, 0, 0, 1, x + 8, y + 4) >> 11;
                assert_true(r == (int)floor(want) || r == (int)ceil(want));
                sum += r;
            }
        assert_true(fabs(sum / 16.0 - want) <= 1.0 / 32.0 + 1e-9);
    }
}

/* ---- shading modes against fxl_shade ----------------------------------- */

/* Barycentric weights of pixel centre (px, py) in the triangle vx, vy
 * (NDC, identity projection: affine, no perspective factor). */
static void bary(const double vx[3], const double vy[3], int px_, int py_,
                 double l[3])
{
    double X = (px_ + 0.5) / W * 2 - 1, Y = 1 - (py_ + 0.5) / H * 2;
    double d = (vy[1] - vy[2]) * (vx[0] - vx[2]) + (vx[2] - vx[1]) * (vy[0] - vy[2]);

    l[0] = ((vy[1] - vy[2]) * (X - vx[2]) + (vx[2] - vx[1]) * (Y - vy[2])) / d;
    l[1] = ((vy[2] - vy[0]) * (X - vx[2]) + (vx[0] - vx[2]) * (Y - vy[2])) / d;
    l[2] = 1 - l[0] - l[1];
}

/* A triangle at z = -2 with an orthographic (identity) projection scaled so
 * that the pixel (px, py) centre is at eye x = (px + 0.5) / W * 2 - 1. */
static void test_shading_modes(void **state)
{
    fxl_vec3 pos[3], nrm[3];
    fxl_color col[3];
    uint16_t idx[3] = {0, 1, 2};
    fxl_mesh m = {pos, nrm, col, idx, 3, 1};
    fxl_raster_vertex work[3];
    fxl_raster_object o = {0};
    fxl_raster_config c;
    fxl_state st;
    fxl_program pg;
    fxl_fixed lp[4] = {FXL_C(0.5), FXL_C(0.5), FXL_INT(1), FXL_ONE};
    fxl_fixed spec[4] = {FXL_ONE, FXL_ONE, FXL_ONE, FXL_ONE};
    frame f;
    int k;
    /* pixel centres: vertices near pixel centres (4, 4), (59, 4), (31, 43) */
    double vx[3] = {-1 + 9.0 / W, -1 + 119.0 / W, -1 + 63.0 / W};
    double vy[3] = {1 - 9.0 / H, 1 - 9.0 / H, 1 - 87.0 / H};

    (void)state;
    assert_int_equal(fxl_state_init(&st), FXL_OK);
    assert_int_equal(fxl_light_enable(&st, 0, 1), FXL_OK);
    assert_int_equal(fxl_lightv(&st, 0, FXL_POSITION, lp), FXL_OK);
    assert_int_equal(fxl_materialv(&st, FXL_FRONT, FXL_SPECULAR, spec), FXL_OK);
    assert_int_equal(fxl_materialf(&st, FXL_FRONT, FXL_SHININESS, FXL_INT(10)), FXL_OK);
    assert_int_equal(fxl_color_material(&st, FXL_FRONT_AND_BACK, FXL_AMBIENT_AND_DIFFUSE), FXL_OK);
    assert_int_equal(fxl_light_modeli(&st, FXL_LIGHT_MODEL_LOCAL_VIEWER, 1), FXL_OK);
    assert_int_equal(fxl_compile(&st, &pg), FXL_OK);
    for (k = 0; k < 3; k++)
        pos[k] = v3(vx[k], vy[k], -2);
    /* y goes down on screen, so (0, 2, 1) is counter-clockwise: front */
    idx[1] = 2;
    idx[2] = 1;
    nrm[0] = v3(-0.3, 0.2, 1);
    nrm[1] = v3(0.4, 0.1, 1);
    nrm[2] = v3(0, -0.5, 1);
    col[0].r = FXL_ONE, col[0].g = FXL_C(0.2), col[0].b = FXL_C(0.2), col[0].a = FXL_ONE;
    col[1].r = FXL_C(0.2), col[1].g = FXL_ONE, col[1].b = FXL_C(0.2), col[1].a = FXL_ONE;
    col[2].r = FXL_C(0.2), col[2].g = FXL_C(0.2), col[2].b = FXL_ONE, col[2].a = FXL_ONE;
    o.mesh = &m;
    o.work = work;
    fxl_mat4_identity(&o.modelview);
    base_config(&c, W, H, 8);
    /* ortho: z in [-1, -3] -> keep w = 1, z_clip = z + 2 */
    c.projection.m[2][3] = FXL_INT(2);

    /* Gouraud: the vertices lit by fxl_shade, interpolated: at a pixel next
     * to a vertex nearly its colour, and inside the barycentric mix */
    c.shading = FXL_SHADE_GOURAUD;
    assert_int_equal(render(&c, &pg, &o, 1, &f), 0);
    {
        static const int pts[6][2] = {{5, 5}, {58, 5}, {31, 41}, {31, 17}, {20, 10}, {40, 12}};
        fxl_color vc[3];
        int q;
        for (k = 0; k < 3; k++)
            assert_int_equal(fxl_shade(&pg, &pos[k], &nrm[k], &col[k], &vc[k], NULL), FXL_OK);
        for (q = 0; q < 6; q++) {
            double l[3], e[3] = {0, 0, 0};
            const uint8_t *p = px(&f, pts[q][0], pts[q][1]);
            bary(vx, vy, pts[q][0], pts[q][1], l);
            for (k = 0; k < 3; k++) {
                e[0] += l[k] * vc[k].r / 65536.0;
                e[1] += l[k] * vc[k].g / 65536.0;
                e[2] += l[k] * vc[k].b / 65536.0;
            }
            for (k = 0; k < 3; k++)
                assert_true(fabs(p[k] - e[k] * 255.0) <= 1.0);
            if (q < 3) /* within a pixel of vertex q: close to its colour */
                assert_true(abs(p[0] - fxl_channel8(vc[q].r)) <= 12);
        }
    }
    free(f.rgb);

    /* flat: the centroid lit with the face normal, exactly */
    c.shading = FXL_SHADE_FLAT;
    assert_int_equal(render(&c, &pg, &o, 1, &f), 0);
    {
        fxl_color fr, mean;
        fxl_vec3 cen, fn = v3(0, 0, 1);
        const uint8_t *p = px(&f, 31, 17);
        cen.x = (pos[0].x + pos[1].x + pos[2].x) / 3;
        cen.y = (pos[0].y + pos[1].y + pos[2].y) / 3;
        cen.z = (pos[0].z + pos[1].z + pos[2].z) / 3;
        mean.r = (col[0].r + col[1].r + col[2].r) / 3;
        mean.g = (col[0].g + col[1].g + col[2].g) / 3;
        mean.b = (col[0].b + col[1].b + col[2].b) / 3;
        mean.a = FXL_ONE;
        assert_int_equal(fxl_shade(&pg, &cen, &fn, &mean, &fr, NULL), FXL_OK);
        assert_int_equal(p[0], fxl_channel8(fr.r));
        assert_int_equal(p[1], fxl_channel8(fr.g));
        assert_int_equal(p[2], fxl_channel8(fr.b));
        /* every covered pixel has that colour */
        assert_memory_equal(px(&f, 20, 10), p, 3);
    }
    free(f.rgb);

    /* per pixel: at a pixel, fxl_shade of the interpolated position, normal
     * and colour (barycentric weights of the pixel centre, computed here
     * in double: the projection is affine, so no perspective factor) */
    c.shading = FXL_SHADE_PIXEL;
    assert_int_equal(render(&c, &pg, &o, 1, &f), 0);
    {
        static const int pts[3][2] = {{31, 17}, {20, 10}, {40, 12}};
        int q;
        for (q = 0; q < 3; q++) {
            double l[3];
            fxl_vec3 P, N;
            fxl_color C, fr;
            double a[9] = {0};
            const uint8_t *p = px(&f, pts[q][0], pts[q][1]);
            bary(vx, vy, pts[q][0], pts[q][1], l);
            for (k = 0; k < 3; k++) {
                a[0] += l[k] * pos[k].x;
                a[1] += l[k] * pos[k].y;
                a[2] += l[k] * pos[k].z;
                a[3] += l[k] * nrm[k].x;
                a[4] += l[k] * nrm[k].y;
                a[5] += l[k] * nrm[k].z;
                a[6] += l[k] * col[k].r;
                a[7] += l[k] * col[k].g;
                a[8] += l[k] * col[k].b;
            }
            P.x = (fxl_fixed)lround(a[0]), P.y = (fxl_fixed)lround(a[1]), P.z = (fxl_fixed)lround(a[2]);
            N.x = (fxl_fixed)lround(a[3]), N.y = (fxl_fixed)lround(a[4]), N.z = (fxl_fixed)lround(a[5]);
            C.r = (fxl_fixed)lround(a[6]), C.g = (fxl_fixed)lround(a[7]), C.b = (fxl_fixed)lround(a[8]);
            C.a = FXL_ONE;
            assert_int_equal(fxl_shade(&pg, &P, &N, &C, &fr, NULL), FXL_OK);
            assert_true(abs(p[0] - fxl_channel8(fr.r)) <= 1);
            assert_true(abs(p[1] - fxl_channel8(fr.g)) <= 1);
            assert_true(abs(p[2] - fxl_channel8(fr.b)) <= 1);
        }
    }
    free(f.rgb);
}

/* A cube of edge 30000 scaled by 2.5 around the eye
 * (eye coordinates saturate at +-32768), per-pixel shading, cull 0: the
 * per-pixel step of the eye position overflowed int32 (UBSan: `make
 * sanitize`), in every band height. */
static void test_saturated_eye_coordinates(void **state)
{
    host_mesh hm;
    fxl_mesh m;
    fxl_raster_object o = {0};
    fxl_raster_config c;
    fxl_program pg = lit_program(1, 1);
    int mode, bh, fmt;

    (void)state;
    memset(&hm, 0, sizeof hm);
    assert_int_equal(mesh_cube(&hm, 30000), 0);
    memset(&m, 0, sizeof m);
    m.positions = hm.pos;
    m.normals = hm.nrm;
    m.indices = hm.idx;
    m.vertex_count = hm.nv;
    m.triangle_count = hm.nt;
    o.mesh = &m;
    o.work = malloc(m.vertex_count * sizeof *o.work);
    assert_non_null(o.work);
    fxl_mat4_identity(&o.modelview);
    o.modelview.m[0][0] = o.modelview.m[1][1] = o.modelview.m[2][2] = FXL_C(2.5);
    o.modelview.m[2][3] = FXL_INT(-5);
    for (mode = 0; mode < 3; mode++)
        for (fmt = 0; fmt < 2; fmt++)
            for (bh = 1; bh <= H; bh += H - 1) {
                frame f;
                base_config(&c, W, H, bh);
                c.shading = (fxl_shading)mode;
                c.format = fmt ? FXL_PIXEL_RGB565 : FXL_PIXEL_RGB888;
                c.cull = 0;
                perspective(&c.projection, W, H, 40, 0.5, 100);
                assert_int_equal(render(&c, &pg, &o, 1, &f), 0);
                free(f.rgb);
            }
    free(o.work);
    mesh_free(&hm);
}

/* Gouraud with separate specular interpolates each
 * vertex's primary and secondary colour apart and adds them per pixel (GL
 * 2.1, 3.9), instead of interpolating the per-vertex sum min(1, P + S).
 * Emission 0.6 (the primary colour everywhere), a full specular at vertex
 * 0 only (normal along the half vector; the others' normals 60 degrees
 * off, 0.5^20 of it): at barycentric b0 the pixel is min(1, 0.6 + b0), where
 * the per-vertex sums would give 0.6 + 0.4 b0. The vertex colours P_k and
 * S_k come from fxl_shade of two programs with one term each. */
static void test_separate_specular(void **state)
{
    fxl_vec3 pos[3], nrm[3];
    uint16_t idx[3] = {0, 2, 1};
    fxl_mesh m = {pos, nrm, NULL, idx, 3, 1};
    fxl_raster_vertex work[3];
    fxl_raster_object o = {0};
    fxl_raster_config c;
    fxl_program pg, prim, sec;
    fxl_fixed zero[4] = {0, 0, 0, FXL_ONE}, emi[4] = {FXL_C(0.6), FXL_C(0.6), FXL_C(0.6), FXL_ONE};
    fxl_fixed one[4] = {FXL_ONE, FXL_ONE, FXL_ONE, FXL_ONE};
    double vx[3] = {-1 + 9.0 / W, -1 + 119.0 / W, -1 + 63.0 / W};
    double vy[3] = {1 - 9.0 / H, 1 - 9.0 / H, 1 - 87.0 / H};
    static const int pts[5][2] = {{31, 17}, {20, 10}, {40, 12}, {31, 30}, {12, 7}};
    int k, q, pass, fmt;
    fxl_color pc[3], sc[3];

    (void)state;
    for (pass = 0; pass < 3; pass++) {
        fxl_state st;
        assert_int_equal(fxl_state_init(&st), FXL_OK);
        assert_int_equal(fxl_light_enable(&st, 0, 1), FXL_OK);
        assert_int_equal(fxl_materialv(&st, FXL_FRONT_AND_BACK, FXL_AMBIENT, zero), FXL_OK);
        assert_int_equal(fxl_materialv(&st, FXL_FRONT_AND_BACK, FXL_DIFFUSE, zero), FXL_OK);
        assert_int_equal(fxl_materialf(&st, FXL_FRONT_AND_BACK, FXL_SHININESS, FXL_INT(20)), FXL_OK);
        if (pass != 2)
            assert_int_equal(fxl_materialv(&st, FXL_FRONT_AND_BACK, FXL_EMISSION, emi), FXL_OK);
        if (pass != 1)
            assert_int_equal(fxl_materialv(&st, FXL_FRONT_AND_BACK, FXL_SPECULAR, one), FXL_OK);
        if (pass == 0)
            assert_int_equal(fxl_light_modeli(&st, FXL_LIGHT_MODEL_COLOR_CONTROL,
                                              FXL_SEPARATE_SPECULAR_COLOR), FXL_OK);
        assert_int_equal(fxl_compile(&st, pass == 0 ? &pg : pass == 1 ? &prim : &sec), FXL_OK);
    }
    for (k = 0; k < 3; k++)
        pos[k] = v3(vx[k], vy[k], -2);
    nrm[0] = v3(0, 0, 1);
    nrm[1] = v3(0.866, 0, 0.5);
    nrm[2] = v3(0, -0.866, 0.5);
    for (k = 0; k < 3; k++) {
        assert_int_equal(fxl_shade(&prim, &pos[k], &nrm[k], NULL, &pc[k], NULL), FXL_OK);
        assert_int_equal(fxl_shade(&sec, &pos[k], &nrm[k], NULL, &sc[k], NULL), FXL_OK);
    }
    assert_true(sc[0].g > FXL_C(0.99) && sc[1].g < FXL_C(0.01) && sc[2].g < FXL_C(0.01));
    o.mesh = &m;
    o.work = work;
    fxl_mat4_identity(&o.modelview);
    for (fmt = 0; fmt < 2; fmt++) {
        frame f;
        base_config(&c, W, H, 8);
        c.projection.m[2][3] = FXL_INT(2);
        c.format = fmt ? FXL_PIXEL_RGB565 : FXL_PIXEL_RGB888;
        assert_int_equal(render(&c, &pg, &o, 1, &f), 0);
        double worst_old = 0;
        for (q = 0; q < 5; q++) {
            double l[3], e = 0, old = 0, ps = 0, ss = 0;
            const uint8_t *p = px(&f, pts[q][0], pts[q][1]);
            bary(vx, vy, pts[q][0], pts[q][1], l);
            for (k = 0; k < 3; k++) {
                double a = pc[k].g / 65536.0, b = sc[k].g / 65536.0;
                ps += l[k] * a;
                ss += l[k] * b;
                old += l[k] * (a + b > 1 ? 1 : a + b);
            }
            e = ps + ss > 1 ? 1 : ps + ss;
            /* RGB565 green: 6 bits, widened by the test's collect() */
            assert_true(fabs(p[1] - e * 255.0) <= (fmt ? 5.0 : 1.0));
            if (fabs(old - e) > worst_old)
                worst_old = fabs(old - e);
        }
        /* and the sums' interpolation is far off at these points */
        assert_true(worst_old * 255.0 >= 40.0);
        free(f.rgb);
    }
}

/* ---- bins and the span walk ------------------------------------------ */

/* The bin memory past the bytes given (give .. all - 1) as the test set it
 * (0xa5): the renderer wrote none of it. */
static void bins_canary(const uint16_t *bins, size_t give, size_t all)
{
    const unsigned char *b = (const unsigned char *)bins;
    size_t t;

    for (t = give; t < all; t++)
        if (b[t] != 0xa5)
            fail_msg("bin memory byte %lu written, past the %lu given", (unsigned long)t,
                     (unsigned long)give);
}

/* Bins change nothing: two tori (one crossing the near plane and the
 * frame's edges, so that some triangles are clipped and land in every
 * band) drawn with no bins, with bins for every pair, with exactly what
 * fxl_raster_bins_needed says (the pairs and a byte a triangle: the sort's
 * second pass from the first's codes), a byte less (the codes do not fit),
 * exactly the pairs, and one pair too few (drawn without them), in each
 * shading mode, format, culling and band height. With enough bins their
 * memory holds the sorted frame: each band's triangles ascending. The
 * renderer writes no byte of the memory past the bytes it was given
 * (fxl_raster_set_bins: a canary past every size, the exact need
 * included). Given exactly the need, the sort's codes fill the memory's
 * last byte a triangle: each a band pair or one of its marks, checked
 * wherever no carry slot can stand: every code in the flat and per-pixel
 * frames, in the Gouraud ones those past the whole slots that fit (whole
 * FXL_RASTER_CARRY_BYTES from the pairs' end, FXL_RASTER_BIN_BYTES(pairs,
 * bands); the ring goes round them all and overwrites the codes there once
 * the bins are sorted; the last band, keeping no slot for a band after
 * it, may still write one for a triangle whose rows go on below the
 * frame). Fails (checked, by breaking fxl_raster.c)
 * with the codes one byte further on, one slot more than fits, the codes
 * kept only with a byte more than the need. */
static void test_bins_same_pixels(void **state)
{
    static const int bh[] = {1, 7, 16, H};
    fxl_program pg = lit_program(1, 1);
    host_mesh hm;
    fxl_mesh fm;
    fxl_raster_object o[2];
    int m, b, cull, k, codes_whole = 0;
    size_t codes_tail = 0;

    (void)state;
    torus_pair(&hm, &fm, o); /* programs NULL: the draw's */
    for (k = 0; k < 2; k++) {
        o[k].work = malloc(hm.nv * sizeof *o[k].work);
        assert_non_null(o[k].work);
    }
    for (m = 0; m < 3; m++)
        for (cull = 0; cull < 2; cull++)
            for (b = 0; b < 4; b++) {
                frame ref, f;
                fxl_raster_config c;
                size_t bands = FXL_RASTER_BANDS(H, bh[b]), all, pairs, q, need;
                uint16_t *bins;
                int v;

                pair_config(&c, bh[b], m, cull);
                render_bins = NULL;
                render_bin_bytes = 0;
                assert_int_equal(render(&c, &pg, o, 2, &ref), 0);
                /* every pair and a byte a triangle */
                all = FXL_RASTER_BIN_BYTES(2 * (size_t)hm.nt * bands + (size_t)hm.nt, bands);
                bins = malloc(all);
                assert_non_null(bins);
                render_bins = bins;
                render_bin_bytes = all;
                memset(bins, 0xa5, all);
                assert_int_equal(render(&c, &pg, o, 2, &f), 0);
                assert_memory_equal(f.rgb, ref.rgb, (size_t)W * H * 3);
                free(f.rgb);
                /* the bins: starts ascending from 0, each bin ascending */
                pairs = bins[bands];
                assert_true(pairs > 0 && bins[0] == 0);
                for (q = 0; q < bands; q++) {
                    size_t e;
                    assert_true(bins[q] <= bins[q + 1]);
                    for (e = bins[q] + 1; e < bins[q + 1]; e++)
                        assert_true(bins[bands + 1 + e - 1] < bins[bands + 1 + e]);
                }
                /* what the frame needs: the pairs and a byte a triangle
                 * (at most 127 bands: all of these), in whole pairs; in
                 * the Gouraud frames (m 1) perhaps more, the pairs and
                 * whole carry slots (test_carry_same_pixels) */
                need = FXL_RASTER_BIN_BYTES(pairs + (2 * (size_t)hm.nt + 1) / 2, bands);
                if (m == 1) {
                    assert_true(render_bins_needed >= need);
                    if (render_bins_needed > need)
                        assert_int_equal((render_bins_needed - FXL_RASTER_BIN_BYTES(pairs, bands)) %
                                             FXL_RASTER_CARRY_BYTES(1), 0);
                    need = render_bins_needed;
                } else {
                    assert_int_equal(render_bins_needed, need);
                }
                /* exactly that (the second pass from the first's codes:
                 * the memory's last bytes, each a band pair, every band,
                 * another range or none), one byte short (the codes do
                 * not fit: found again), then exactly the pairs and one
                 * pair short: the bytes needed are counted every time */
                for (v = 0; v < 4; v++) {
                    render_bin_bytes = v == 0   ? need
                                       : v == 1 ? need - 1
                                                : FXL_RASTER_BIN_BYTES(pairs - (size_t)(v - 2), bands);
                    memset(bins, 0xa5, all);
                    assert_int_equal(render(&c, &pg, o, 2, &f), 0);
                    assert_memory_equal(f.rgb, ref.rgb, (size_t)W * H * 3);
                    if (v != 3)
                        assert_int_equal(bins[bands], pairs);
                    bins_canary(bins, render_bin_bytes, all);
                    if (v == 0) {
                        /* the codes past the slots that fit (a Gouraud
                         * frame) */
                        size_t base = FXL_RASTER_BIN_BYTES(pairs, bands);
                        size_t slot_end = m == 1 ? base + FXL_RASTER_CARRY_BYTES(
                                                              (need - base) / FXL_RASTER_CARRY_BYTES(1))
                                                 : 0;
                        size_t t = need - 2 * (size_t)hm.nt, drawn = 0;
                        const unsigned char *cb = (const unsigned char *)bins;
                        if (slot_end == 0)
                            codes_whole++;
                        else
                            codes_tail += slot_end < need ? need - slot_end : 0;
                        for (t = t > slot_end ? t : slot_end; t < need; t++) {
                            if (!(cb[t] >= 0xfd || cb[t] < 2 * bands))
                                fail_msg("mode %d cull %d bands %d: code byte %lu of %lu is %d",
                                         m, cull, (int)bands, (unsigned long)t,
                                         (unsigned long)need, cb[t]);
                            drawn += cb[t] != 0xff;
                        }
                        if (slot_end == 0)
                            assert_true(drawn > 0);
                    }
                    assert_int_equal(render_bins_needed, need);
                    free(f.rgb);
                }
                /* room for the starts only (counted), one word less (not
                 * counted); and set_bins NULL */
                render_bin_bytes = FXL_RASTER_BIN_BYTES(0, bands);
                memset(bins, 0xa5, all);
                assert_int_equal(render(&c, &pg, o, 2, &f), 0);
                assert_int_equal(render_bins_needed, need);
                bins_canary(bins, render_bin_bytes, all);
                free(f.rgb);
                render_bin_bytes = FXL_RASTER_BIN_BYTES(0, bands) - 2;
                memset(bins, 0xa5, all);
                assert_int_equal(render(&c, &pg, o, 2, &f), 0);
                assert_memory_equal(f.rgb, ref.rgb, (size_t)W * H * 3);
                assert_int_equal(render_bins_needed, 0);
                bins_canary(bins, render_bin_bytes, all);
                free(f.rgb);
                render_bins = NULL;
                render_bin_bytes = 0;
                free(bins);
                free(ref.rgb);
            }
    /* the codes checked: every one in the flat and per-pixel frames (two
     * modes, two culls, four band heights), the last ones in the Gouraud
     * frames */
    printf("test_bins_same_pixels: every code checked in %d frames, %lu code bytes past the "
           "slots in the 8 Gouraud frames\n",
           codes_whole, (unsigned long)codes_tail);
    assert_int_equal(codes_whole, 2 * 2 * 4);
    assert_true(codes_tail > 0);
    assert_int_equal(fxl_raster_set_bins(NULL, NULL, 0), FXL_ERR_NULL);
    assert_int_equal(fxl_raster_bins_needed(NULL), 0);
    for (k = 0; k < 2; k++)
        free(o[k].work);
    mesh_free(&hm);
}

/* The carry (the bin memory past the pairs keeping plane triangles from
 * band to band, fxl_raster_set_bins) changes nothing: Gouraud frames (RGB565
 * dithered, the plane's format) of the torus pair (in perspective, one
 * crossing the near plane), and of a coarse torus in a parallel projection
 * (every triangle a plane one, most many lines high: each crosses many
 * band edges, kept from band to band to band) with a green copy two depth
 * units behind it, with bands of 1, 2, 5 and 16 lines (the ring of slots
 * wrapping many times), cull 0 and 1, drawn without bins (every triangle
 * set up in every band: the reference) and with bins whose memory past
 * the pairs holds exactly the slots the frame needs (what
 * fxl_raster_bins_needed reports, where the slots need more than the
 * sort's byte a triangle, as in every frame of the coarse torus), one slot
 * less, one byte less, one slot only and none: the same pixels, and the
 * same need counted each time. (A slot read back with its red step 4
 * units a pixel off, or either depth step one depth unit a pixel off,
 * changes the pixels: checked by breaking fxli_raster_carried.) */
/* A plain green program (no separate specular: its triangles may take the
 * plane) for test_carry_same_pixels's second torus. */
static fxl_program green_program(void)
{
    fxl_state st;
    fxl_program pg;
    fxl_fixed pos[4] = {FXL_C(0.3), FXL_C(0.5), FXL_ONE, 0};
    fxl_fixed dif[4] = {FXL_C(0.2), FXL_C(0.9), FXL_C(0.3), FXL_ONE};

    assert_int_equal(fxl_state_init(&st), FXL_OK);
    assert_int_equal(fxl_light_enable(&st, 0, 1), FXL_OK);
    assert_int_equal(fxl_lightv(&st, 0, FXL_POSITION, pos), FXL_OK);
    assert_int_equal(fxl_materialv(&st, FXL_FRONT_AND_BACK, FXL_DIFFUSE, dif), FXL_OK);
    assert_int_equal(fxl_compile(&st, &pg), FXL_OK);
    return pg;
}

/* The bins' facing test for frames of at most 131,071 pixels (width x
 * height: fxl_raster.c's front_small, the sign of the doubled area from
 * two 32-bit products, with no range test), at its ends: a triangle and
 * its reverse (the back one), both with two vertices on the guard band's
 * corners (x/w, y/w = +-8: screen differences of 128 width and 128 height
 * sixteenths, products up to 46,336^2 in 362 x 362, just below 2^31) and
 * a right angle there, drawn with cull 1 in 362 x 362 (the largest square
 * frame of the test), 363 x 362 and 362 x 363 (just past it: the
 * products would pass 2^31, fxli_front's wide products instead), with
 * and without bins: the same pixels, the front one drawn (about half the
 * frame lit), and in the bins only the front one, in every band. Fails
 * (checked, by breaking fxl_raster.c) with the bound 1,000 pixels larger
 * (a product wraps: the front one leaves the bins, the 363-wide frames'
 * pixels differ) or the facing test's sign turned (p q > r s). */
static void test_bins_front_bound(void **state)
{
    static const int dims[3][2] = {{362, 362}, {363, 362}, {362, 363}};
    fxl_program pg = green_program();
    static const fxl_vec3 pos[3] = {
        {-FXL_INT(8), -FXL_INT(8), 0}, {-FXL_INT(8), FXL_INT(8), 0}, {FXL_INT(8), -FXL_INT(8), 0}};
    static const fxl_vec3 nrm[3] = {{0, 0, FXL_ONE}, {0, 0, FXL_ONE}, {0, 0, FXL_ONE}};
    /* 0 1 2 clockwise on screen (culled), 0 2 1 counter-clockwise */
    static const uint16_t idx[6] = {0, 1, 2, 0, 2, 1};
    fxl_raster_vertex work[3];
    fxl_mesh m;
    fxl_raster_object o;
    int d;

    (void)state;
    memset(&m, 0, sizeof m);
    m.positions = pos;
    m.normals = nrm;
    m.indices = idx;
    m.vertex_count = 3;
    m.triangle_count = 2;
    memset(&o, 0, sizeof o);
    o.mesh = &m;
    o.work = work;
    fxl_mat4_identity(&o.modelview);
    for (d = 0; d < 3; d++) {
        fxl_raster_config c;
        frame ref, f;
        size_t bands, all;
        uint16_t *bins;
        int x, y, n = 0;

        base_config(&c, dims[d][0], dims[d][1], 16);
        bands = FXL_RASTER_BANDS(c.height, c.band_height);
        render_bins = NULL;
        render_bin_bytes = 0;
        assert_int_equal(render(&c, &pg, &o, 1, &ref), 0);
        for (y = 0; y < c.height; y++)
            for (x = 0; x < c.width; x++)
                n += lit(&ref, x, y) != 0;
        /* the front one: the frame's half below its diagonal */
        assert_true(n > c.width * c.height / 3 && n < 2 * c.width * c.height / 3);
        all = FXL_RASTER_BIN_BYTES(2 * bands + 2, bands);
        bins = malloc(all);
        assert_non_null(bins);
        render_bins = bins;
        render_bin_bytes = all;
        assert_int_equal(render(&c, &pg, &o, 1, &f), 0);
        assert_memory_equal(f.rgb, ref.rgb, (size_t)c.width * c.height * 3);
        /* the front one (number 1) in every band, the back one in none */
        assert_int_equal(bins[bands], bands);
        for (x = 0; x < (int)bands; x++)
            assert_int_equal(bins[bands + 1 + x], 1);
        render_bins = NULL;
        render_bin_bytes = 0;
        free(bins);
        free(f.rgb);
        free(ref.rgb);
    }
}

/* The carry's count (fxl_raster_bins_needed) leaves out what no band
 * reads: the slots a single band or a frame's last band would keep for
 * triangles going on below the frame's bottom. The coarse torus of
 * test_carry_same_pixels (parallel projection: every triangle a plane
 * one), a quarter of its size, across the bottom edge and wholly in the
 * last band (rows 40..47 of bands of 40 lines, or one band of 48), cull 0
 * and 1: the need is the sort's alone, the pairs and a byte a triangle
 * (the slots those triangles would take are more bytes: checked), and
 * the pixels are those drawn without bins. Fails (checked, by breaking
 * fxl_raster.c) with the last band keeping slots (counted), and so with
 * a single band's carry on as well (carry_setup's test: a single band is
 * also the last, the same rule). */
static void test_carry_last_band(void **state)
{
    static const int bh[] = {40, H};
    fxl_program pg = lit_program(1, 1);
    host_mesh hm, chm;
    fxl_mesh fm, cfm;
    fxl_raster_object pair[2], o;
    int b, cull, i, j, checked = 0;

    (void)state;
    torus_pair(&hm, &fm, pair);
    memset(&chm, 0, sizeof chm);
    assert_int_equal(mesh_torus(&chm, 1.0, 0.4, 10, 4), 0);
    cfm = mesh_fxl(&chm);
    o = pair[0];
    o.mesh = &cfm;
    o.work = malloc(chm.nv * sizeof *o.work);
    assert_non_null(o.work);
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++)
            o.modelview.m[i][j] /= 4;
    o.modelview.m[0][3] = 0;
    o.modelview.m[1][3] = -FXL_C(1.2); /* eye y -1.2: the bottom edge */
    for (cull = 0; cull < 2; cull++)
        for (b = 0; b < 2; b++) {
            frame ref, f;
            fxl_raster_config c;
            size_t bands = FXL_RASTER_BANDS(H, bh[b]), tris = chm.nt, all, pairs;
            uint16_t *bins;
            int x, y, n = 0;

            pair_config(&c, bh[b], 1, cull);
            assert_int_equal(fxl_mat4_ortho(&c.projection, FXL_C(-1.6), FXL_C(1.6), FXL_C(-1.2),
                                            FXL_C(1.2), FXL_INT(1), FXL_INT(10)),
                             FXL_OK);
            render_bins = NULL;
            render_bin_bytes = 0;
            assert_int_equal(render(&c, &pg, &o, 1, &ref), 0);
            /* drawn: on the bottom line, none above row 40 */
            for (y = 0; y < H; y++)
                for (x = 0; x < W; x++)
                    if (lit(&ref, x, y)) {
                        assert_true(y >= 40);
                        n += y == H - 1;
                    }
            assert_true(n > 0);
            all = FXL_RASTER_BIN_BYTES(tris * bands + tris, bands) + FXL_RASTER_CARRY_BYTES(tris);
            bins = malloc(all);
            assert_non_null(bins);
            render_bins = bins;
            render_bin_bytes = all;
            assert_int_equal(render(&c, &pg, &o, 1, &f), 0);
            assert_memory_equal(f.rgb, ref.rgb, (size_t)W * H * 3);
            pairs = bins[bands];
            assert_int_equal(render_bins_needed,
                             FXL_RASTER_BIN_BYTES(pairs + (tris + 1) / 2, bands));
            /* the triangles across the bottom line: more bytes of slots
             * than the codes (were they counted, the need would show them) */
            {
                size_t t, across = 0;
                for (t = 0; t < tris; t++) {
                    int32_t ymin = INT32_MAX, ymax = INT32_MIN;
                    int k, out = 0;
                    for (k = 0; k < 3; k++) {
                        const fxl_raster_vertex *v = &o.work[cfm.indices[3 * t + k]];
                        out |= v->out;
                        ymin = v->sy < ymin ? v->sy : ymin;
                        ymax = v->sy > ymax ? v->sy : ymax;
                    }
                    /* rows: ceil((ymin - 8) / 16) <= H - 1 < floor((ymax - 8) / 16) */
                    if (!out && ymin <= 16 * (H - 1) + 8 && ymax >= 16 * H + 8)
                        across++;
                }
                if (FXL_RASTER_CARRY_BYTES(across / (cull ? 2 : 1)) > (tris + 1) / 2 * 2)
                    checked++;
            }
            render_bins = NULL;
            render_bin_bytes = 0;
            free(bins);
            free(f.rgb);
            free(ref.rgb);
        }
    assert_int_equal(checked, 4);
    free(o.work);
    mesh_free(&hm);
    mesh_free(&chm);
}

static void test_carry_same_pixels(void **state)
{
    static const int bh[] = {1, 2, 5, 16};
    fxl_program pg = lit_program(1, 1), green = green_program();
    host_mesh hm;
    fxl_mesh fm;
    fxl_raster_object o[2];
    host_mesh chm;
    fxl_mesh cfm;
    fxl_raster_vertex *cwork[2];
    int scene, b, cull, k, wider = 0;

    (void)state;
    torus_pair(&hm, &fm, o);
    /* a coarse torus: 80 triangles, most many lines high */
    memset(&chm, 0, sizeof chm);
    assert_int_equal(mesh_torus(&chm, 1.0, 0.4, 10, 4), 0);
    cfm = mesh_fxl(&chm);
    for (k = 0; k < 2; k++) {
        cwork[k] = malloc(chm.nv * sizeof *cwork[k]);
        assert_non_null(cwork[k]);
    }
    for (k = 0; k < 2; k++) {
        o[k].work = malloc(hm.nv * sizeof *o[k].work);
        assert_non_null(o[k].work);
    }
    for (scene = 0; scene < 2; scene++)
        for (cull = 0; cull < 2; cull++)
            for (b = 0; b < 4; b++) {
                frame ref, f;
                fxl_raster_config c;
                fxl_raster_object big[2];
                fxl_raster_object *objs = scene == 0 ? o : big;
                size_t n = 2, tris = scene == 0 ? 2 * (size_t)hm.nt : 2 * (size_t)chm.nt;
                size_t bands = FXL_RASTER_BANDS(H, bh[b]), all, pairs, need, slots, base;
                uint16_t *bins;
                int v, i, j;

                pair_config(&c, bh[b], 1, cull);
                /* the coarse torus in a parallel projection (w 1: every
                 * triangle takes the plane) filling the frame, and again
                 * in green two depth units behind it, turned a little:
                 * where they cross the depth test decides by a unit */
                for (i = 0; i < 2; i++) {
                    big[i] = o[0];
                    big[i].mesh = &cfm;
                    big[i].work = cwork[i];
                }
                big[1].program = &green;
                for (j = 0; j < 3; j++)
                    big[1].modelview.m[0][j] += big[1].modelview.m[1][j] / 64;
                big[1].modelview.m[2][3] -= FXL_C(0.00028);
                if (scene == 1)
                    assert_int_equal(fxl_mat4_ortho(&c.projection, FXL_C(-1.6), FXL_C(1.6),
                                                    FXL_C(-1.2), FXL_C(1.2), FXL_INT(1), FXL_INT(10)),
                                     FXL_OK);
                render_bins = NULL;
                render_bin_bytes = 0;
                assert_int_equal(render(&c, &pg, objs, n, &ref), 0);
                assert_int_equal(render_bins_needed, 0);
                /* every pair, a byte a triangle and a slot a triangle */
                all = FXL_RASTER_BIN_BYTES(tris * bands + tris, bands) + FXL_RASTER_CARRY_BYTES(tris);
                bins = malloc(all);
                assert_non_null(bins);
                render_bins = bins;
                render_bin_bytes = all;
                memset(bins, 0xa5, all);
                assert_int_equal(render(&c, &pg, objs, n, &f), 0);
                assert_memory_equal(f.rgb, ref.rgb, (size_t)W * H * 3);
                free(f.rgb);
                pairs = bins[bands];
                need = render_bins_needed;
                base = FXL_RASTER_BIN_BYTES(pairs, bands);
                /* at least the sort's codes; more only in whole slots */
                assert_true(need >= FXL_RASTER_BIN_BYTES(pairs + (tris + 1) / 2, bands));
                slots = (need - base) / FXL_RASTER_CARRY_BYTES(1);
                if (need > FXL_RASTER_BIN_BYTES(pairs + (tris + 1) / 2, bands)) {
                    assert_int_equal(need, base + FXL_RASTER_CARRY_BYTES(slots));
                    wider++;
                }
                for (v = 0; v < 6; v++) {
                    size_t give = v == 0   ? need
                                  : v == 1 ? base + FXL_RASTER_CARRY_BYTES(slots) /* the slots alone */
                                  : v == 2 ? base + FXL_RASTER_CARRY_BYTES(slots > 0 ? slots - 1 : 0)
                                  : v == 3 ? need - 1
                                  : v == 4 ? base + FXL_RASTER_CARRY_BYTES(1)
                                           : base;
                    render_bin_bytes = give;
                    memset(bins, 0x5a, all);
                    assert_int_equal(render(&c, &pg, objs, n, &f), 0);
                    assert_memory_equal(f.rgb, ref.rgb, (size_t)W * H * 3);
                    assert_int_equal(render_bins_needed, need);
                    assert_int_equal(bins[bands], pairs);
                    free(f.rgb);
                }
                render_bins = NULL;
                render_bin_bytes = 0;
                free(bins);
                free(ref.rgb);
            }
    /* the slots needed more than the codes in some frames (all the 1-line
     * ones): the exact size was the carry's. Without the plane
     * (FXL_RASTER_AFFINE 0) no triangle is carried: the codes' size. */
#if FXL_RASTER_AFFINE > 0
    assert_true(wider >= 4);
#else
    assert_int_equal(wider, 0);
#endif
    for (k = 0; k < 2; k++) {
        free(o[k].work);
        free(cwork[k]);
    }
    mesh_free(&hm);
    mesh_free(&chm);
}

/* FXL_VERTICES_BAND (no work array) draws what FXL_VERTICES_FRAME does,
 * bit for bit: every shading mode, cull 0 and 1, with and without bins,
 * thin and thick bands, a second object crossing the near plane and the
 * frame's edges with a program of its own (separate specular, two-sided:
 * the back colours packed into the work record; colour material from the
 * mesh's colours). */
static void test_band_vertices(void **state)
{
    static const int bh[] = {1, 16};
    fxl_program pg = lit_program(1, 1), pg2;
    host_mesh hm;
    fxl_mesh fm;
    fxl_color *cols;
    fxl_raster_object o[2];
    fxl_state st;
    uint32_t i;
    int m, b, cull, bins, k, vc;

    (void)state;
    torus_pair(&hm, &fm, o);
    cols = malloc(hm.nv * sizeof *cols);
    assert_non_null(cols);
    for (i = 0; i < hm.nv; i++) {
        cols[i].r = (fxl_fixed)(i * 977u % 65536u);
        cols[i].g = (fxl_fixed)(i * 331u % 65536u);
        cols[i].b = FXL_C(0.5);
        cols[i].a = FXL_ONE;
    }
    fm.colors = cols;
    assert_int_equal(fxl_state_init(&st), FXL_OK);
    assert_int_equal(fxl_light_enable(&st, 0, 1), FXL_OK);
    assert_int_equal(fxl_materialv(&st, FXL_FRONT_AND_BACK, FXL_SPECULAR,
                                   (fxl_fixed[4]){FXL_ONE, FXL_ONE, FXL_ONE, FXL_ONE}), FXL_OK);
    assert_int_equal(fxl_materialf(&st, FXL_FRONT_AND_BACK, FXL_SHININESS, FXL_INT(12)), FXL_OK);
    assert_int_equal(fxl_color_material(&st, FXL_FRONT_AND_BACK, FXL_AMBIENT_AND_DIFFUSE), FXL_OK);
    assert_int_equal(fxl_light_modeli(&st, FXL_LIGHT_MODEL_TWO_SIDE, 1), FXL_OK);
    assert_int_equal(fxl_light_modeli(&st, FXL_LIGHT_MODEL_COLOR_CONTROL,
                                      FXL_SEPARATE_SPECULAR_COLOR), FXL_OK);
    assert_int_equal(fxl_compile(&st, &pg2), FXL_OK);
    o[1].program = &pg2;
    for (m = 0; m < 3; m++)
        for (cull = 0; cull < 2; cull++)
            for (b = 0; b < 2; b++)
                for (bins = 0; bins < 2; bins++) {
                    frame ref, f;
                    fxl_raster_config c;
                    size_t bands = FXL_RASTER_BANDS(H, bh[b]);
                    size_t all = FXL_RASTER_BIN_BYTES(2 * (size_t)hm.nt * bands, bands);
                    uint16_t *bm = bins ? malloc(all) : NULL;

                    pair_config(&c, bh[b], m, cull);
                    render_bins = bm;
                    render_bin_bytes = bins ? all : 0;
                    for (k = 0; k < 2; k++) {
                        o[k].work = malloc(hm.nv * sizeof *o[k].work);
                        assert_non_null(o[k].work);
                    }
                    assert_int_equal(render(&c, &pg, o, 2, &ref), 0);
                    for (k = 0; k < 2; k++) {
                        free(o[k].work);
                        o[k].work = NULL;
                    }
                    /* a work array NULL is refused in frame mode only */
                    {
                        fxl_raster r;
                        uint8_t band[W * 3], dummy;
                        uint16_t depth[W];
                        fxl_raster_config c1 = c;
                        c1.band_height = 1;
                        assert_int_equal(fxl_raster_init(&r, &c1, band, depth), FXL_OK);
                        assert_int_equal(fxl_raster_draw(&r, &pg, o, 2, collect, &dummy),
                                         FXL_ERR_NULL);
                    }
                    c.vertices = FXL_VERTICES_BAND;
                    /* without a vertex cache, and with caches of 1, 4 (7
                     * entries' bytes: a power of two is used), 16 and
                     * 1024 entries (collisions, and none), the memory
                     * pre-filled with a pattern */
                    for (vc = 0; vc < 5; vc++) {
                        static const size_t ents[5] = {0, 1, 7, 16, 1024};
                        size_t vb = FXL_RASTER_VCACHE_BYTES(ents[vc]);
                        render_vcache = vb ? malloc(vb) : NULL;
                        render_vcache_bytes = vb;
                        if (vb)
                            memset(render_vcache, 0x3c + vc, vb);
                        assert_int_equal(render(&c, &pg, o, 2, &f), 0);
                        assert_memory_equal(f.rgb, ref.rgb, (size_t)W * H * 3);
                        free(render_vcache);
                        render_vcache = NULL;
                        render_vcache_bytes = 0;
                        if (vc < 4)
                            free(f.rgb);
                    }
                    /* and not a blank frame */
                    {
                        size_t q, on = 0;
                        for (q = 0; q < (size_t)W * H * 3; q++)
                            on += ref.rgb[q] != 0;
                        assert_true(on > (size_t)W * H / 2);
                    }
                    free(f.rgb);
                    free(ref.rgb);
                    free(bm);
                    render_bins = NULL;
                    render_bin_bytes = 0;
                }
    {
        /* a mode that is no mode */
        fxl_raster_config c;
        fxl_raster r;
        uint8_t band[W * 3];
        uint16_t depth[W];
        base_config(&c, W, H, 1);
        c.vertices = (fxl_vertex_mode)2;
        assert_int_equal(fxl_raster_init(&r, &c, band, depth), FXL_ERR_ENUM);
        assert_int_equal(fxl_raster_set_vertex_cache(NULL, band, sizeof band), FXL_ERR_NULL);
    }
    free(cols);
    mesh_free(&hm);
}

/* The walk gives fxli_line_span's spans on every line of the box, for
 * random triangles small and large (g32 and not), thin and with horizontal
 * edges, in frames 1..4096 wide. */
static void test_span_walk(void **state)
{
    uint32_t seed = 12345;
    long lines = 0, dda = 0;
    int n;

    (void)state;
    for (n = 0; n < 20000; n++) {
        fxl_tri t;
        fxl_svert sv[3];
        fxli_walk w;
        int32_t x[3], y[3];
        int k, py, py0, py1, width, lo, hi, lo2, hi2, r1, r2;
        int32_t span = n % 4 == 0 ? 16 * 4096 : n % 4 == 1 ? 16 * 300 : n % 4 == 2 ? 16 * 20 : 16 * 3;

        for (k = 0; k < 3; k++) {
            x[k] = (int32_t)((rng_ansi(&seed) >> 8) % (uint32_t)(2 * span)) - span / 2;
            y[k] = (int32_t)((rng_ansi(&seed) >> 8) % (uint32_t)(2 * span)) - span / 2;
        }
        if (n % 7 == 0)
            y[1] = y[0]; /* a horizontal edge */
        if (n % 11 == 0)
            x[2] = x[0]; /* a vertical one */
        if (!walk_tri(&t, sv, x, y))
            continue;
        width = 1 + (int)((rng_ansi(&seed) >> 8) % 4096u);
        box_lines(y, &py0, &py1);
        fxli_walk_init(&w, &t, py0, width);
        dda += t.g32;
        for (py = py0; py <= py1; py++) {
            r1 = fxli_line_span(&t, py, width, &lo, &hi);
            r2 = fxli_walk_line(&w, &lo2, &hi2);
            assert_int_equal(r1, r2);
            if (r1) {
                assert_int_equal(lo, lo2);
                assert_int_equal(hi, hi2);
            }
            lines++;
        }
    }
    /* both kinds were walked, and many lines */
    assert_true(dda > 5000 && dda < 19000 && lines > 1000000);
}

static void test_matrices(void **state)
{
    fxl_mat4 a, b, n;
    fxl_vec4 v = {FXL_INT(1), FXL_INT(2), FXL_INT(3), FXL_ONE}, out;
    fxl_vec3 nv = {0, FXL_ONE, 0}, nout;

    (void)state;
    fxl_mat4_identity(&a);
    a.m[0][3] = FXL_INT(5);     /* translate x by 5 */
    a.m[1][1] = FXL_INT(2);     /* scale y by 2 */
    fxl_mat4_apply(&a, &v, &out);
    assert_int_equal(out.x, FXL_INT(6));
    assert_int_equal(out.y, FXL_INT(4));
    assert_int_equal(out.w, FXL_ONE);
    fxl_mat4_mul(&b, &a, &a);
    assert_int_equal(b.m[0][3], FXL_INT(10));
    assert_int_equal(b.m[1][1], FXL_INT(4));
    /* saturation, not wrap-around */
    a.m[0][0] = FXL_INT(30000);
    fxl_mat4_mul(&b, &a, &a);
    assert_int_equal(b.m[0][0], FXL_FIXED_MAX);
    /* normals under a non-uniform scale: the inverse transpose */
    fxl_mat4_identity(&a);
    a.m[0][0] = FXL_INT(4);
    fxl_mat4_normal_matrix(&a, &n);
    nv.x = FXL_ONE;
    nv.y = FXL_ONE;
    nv.z = 0;
    fxl_mat4_apply_point(&n, &nv, &nout);
    /* (1, 1, 0) -> direction (1/4, 1, 0) */
    assert_true(llabs((long long)nout.y - 4LL * nout.x) <= 4);
    /* a mirror keeps normals pointing outwards */
    fxl_mat4_identity(&a);
    a.m[0][0] = -FXL_ONE;
    fxl_mat4_normal_matrix(&a, &n);
    assert_true(n.m[0][0] < 0 && n.m[1][1] > 0 && n.m[2][2] > 0);
}

/* ---- objects with their own program ------------------------------------ */

static fxl_program red_program(void)
{
    fxl_state st;
    fxl_program pg;
    fxl_fixed pos[4] = {-FXL_C(0.5), FXL_C(0.8), FXL_ONE, 0};
    fxl_fixed dif[4] = {FXL_C(0.9), FXL_C(0.15), FXL_C(0.1), FXL_ONE};
    fxl_fixed spec[4] = {FXL_ONE, FXL_ONE, FXL_C(0.8), FXL_ONE};

    assert_int_equal(fxl_state_init(&st), FXL_OK);
    assert_int_equal(fxl_light_enable(&st, 0, 1), FXL_OK);
    assert_int_equal(fxl_lightv(&st, 0, FXL_POSITION, pos), FXL_OK);
    assert_int_equal(fxl_materialv(&st, FXL_FRONT_AND_BACK, FXL_DIFFUSE, dif), FXL_OK);
    assert_int_equal(fxl_materialv(&st, FXL_FRONT_AND_BACK, FXL_SPECULAR, spec), FXL_OK);
    assert_int_equal(fxl_materialf(&st, FXL_FRONT_AND_BACK, FXL_SHININESS, FXL_INT(60)), FXL_OK);
    assert_int_equal(fxl_light_modeli(&st, FXL_LIGHT_MODEL_COLOR_CONTROL, FXL_SEPARATE_SPECULAR_COLOR), FXL_OK);
    assert_int_equal(fxl_compile(&st, &pg), FXL_OK);
    return pg;
}

/* Two tori side by side in one fxl_raster_draw, the left one lit by the
 * frame's program (its `program` NULL), the right one by its own: the frame
 * must equal the two objects drawn alone, each with its program, composed
 * (they do not overlap on screen), in every shading mode. */
static void test_object_programs(void **state)
{
    static const fxl_shading modes[3] = {FXL_SHADE_FLAT, FXL_SHADE_GOURAUD, FXL_SHADE_PIXEL};
    fxl_program pa = lit_program(1, 0), pb = red_program(), bad;
    host_mesh hm;
    fxl_mesh fm;
    fxl_raster_object o[2];
    int m, k;

    (void)state;
    memset(&hm, 0, sizeof hm);
    memset(o, 0, sizeof o);
    assert_int_equal(mesh_torus(&hm, 1.0, 0.4, 24, 12), 0);
    fm = mesh_fxl(&hm);
    for (k = 0; k < 2; k++) {
        o[k].mesh = &fm;
        o[k].work = malloc(hm.nv * sizeof *o[k].work);
        assert_non_null(o[k].work);
        assert_int_equal(fxl_mat4_rotate(&o[k].modelview, FXL_INT(50), FXL_ONE, 0, 0), FXL_OK);
        o[k].modelview.m[0][3] = k ? FXL_C(1.5) : -FXL_C(1.5);
        o[k].modelview.m[2][3] = -FXL_INT(6);
    }
    o[1].program = &pb;
    for (m = 0; m < 3; m++) {
        frame both, fa, fb, fb_a;
        fxl_raster_config c;
        fxl_raster_object alone = o[1];
        size_t i, na = 0, nb = 0, differ = 0;

        base_config(&c, W, H, 7);
        c.shading = modes[m];
        c.format = m == 1 ? FXL_PIXEL_RGB565 : FXL_PIXEL_RGB888;
        c.dither = m == 1;
        assert_int_equal(fxl_mat4_perspective(&c.projection, FXL_INT(40), FXL_C(64.0 / 48), FXL_C(0.5), FXL_INT(20)), FXL_OK);
        assert_int_equal(render(&c, &pa, o, 2, &both), 0);
        assert_int_equal(render(&c, &pa, &o[0], 1, &fa), 0);
        alone.program = NULL;
        assert_int_equal(render(&c, &pb, &alone, 1, &fb), 0);
        assert_int_equal(render(&c, &pa, &alone, 1, &fb_a), 0);
        for (i = 0; i < (size_t)W * H; i++) {
            const uint8_t *a = &fa.rgb[3 * i], *b = &fb.rgb[3 * i];
            int la = a[0] | a[1] | a[2], lb = b[0] | b[1] | b[2];
            assert_false(la && lb); /* no overlap: composing is exact */
            na += la != 0;
            nb += lb != 0;
            assert_memory_equal(&both.rgb[3 * i], la ? a : b, 3);
            differ += memcmp(&fb.rgb[3 * i], &fb_a.rgb[3 * i], 3) != 0;
        }
        /* both objects are on screen, and the right one's program shows */
        assert_true(na > 100 && nb > 100);
        assert_true(differ > nb / 2);
        free(both.rgb);
        free(fa.rgb);
        free(fb.rgb);
        free(fb_a.rgb);
    }
    /* an object's program that fxl_compile did not make: refused before
     * any band */
    memset(&bad, 0x5a, sizeof bad);
    o[1].program = &bad;
    {
        frame f;
        fxl_raster_config c;
        base_config(&c, W, H, 7);
        assert_int_equal(render(&c, &pa, o, 2, &f), FXL_ERR_PROGRAM);
        assert_int_equal(f.bands, 0);
        free(f.rgb);
    }
    for (k = 0; k < 2; k++)
        free(o[k].work);
    mesh_free(&hm);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_matrices),
        cmocka_unit_test(test_bands_equal_whole_frame),
        cmocka_unit_test(test_near_plane_clip),
        cmocka_unit_test(test_clip_outcode),
        cmocka_unit_test(test_fill_rule),
        cmocka_unit_test(test_span_divides),
        cmocka_unit_test(test_cull_and_back_colour),
        cmocka_unit_test(test_degenerate_huge_zero_normals),
        cmocka_unit_test(test_bad_arguments),
        cmocka_unit_test(test_index_range),
        cmocka_unit_test(test_flush_abort),
        cmocka_unit_test(test_rgb565_and_dither),
        cmocka_unit_test(test_shading_modes),
        cmocka_unit_test(test_saturated_eye_coordinates),
        cmocka_unit_test(test_separate_specular),
        cmocka_unit_test(test_object_programs),
        cmocka_unit_test(test_bins_same_pixels),
        cmocka_unit_test(test_bins_front_bound),
        cmocka_unit_test(test_carry_same_pixels),
        cmocka_unit_test(test_carry_last_band),
        cmocka_unit_test(test_band_vertices),
        cmocka_unit_test(test_span_walk),
        cmocka_unit_test(test_setup_quotients),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
