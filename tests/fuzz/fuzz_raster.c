/*
 * fuzz_raster.c - libFuzzer target 3: the band renderer (fxl_raster.h)
 * through its public API with fuzzer-chosen inputs.
 *
 * The input bytes choose a configuration (width, height, band height,
 * pixel format, shading, cull, dither, background; sometimes invalid
 * values), a projection (a perspective, or arbitrary Q16.16 entries, the
 * saturated extremes among them), one to three objects (modelview matrices
 * up to saturation; meshes of up to FZ_MAX_VERTS vertices with any
 * positions, normals and colours, and indices of which some may be out of
 * range; sometimes a NULL array or a vertex count of 0) and a lighting
 * state built with the setters and compiled. Every buffer is allocated at
 * exactly its documented size, so ASan reports any access outside it.
 * Checked, each failure an abort() (a libFuzzer finding):
 *   1. fxl_raster_init() returns the documented status (FXL_ERR_RANGE for
 *      a size or band height out of range, else FXL_ERR_ENUM for a format
 *      or shading mode) and leaves the renderer unchanged when it refuses;
 *   2. fxl_raster_draw() returns what fxl_raster.h documents: FXL_ERR_NULL
 *      or FXL_ERR_RANGE (a vertex count outside 1..65536, an index >=
 *      vertex_count) with no band flushed; else 0 with every band flushed
 *      once, top to bottom; or, when the callback stops the frame at band
 *      k (returning a nonzero value), exactly that value after k + 1
 *      flushes;
 *   3. every flushed band is the rectangle (0, y0) - (width - 1, y1) with
 *      y0 the line after the previous band, y1 = min(y0 + band_height,
 *      height) - 1, and the pixels pointer is the band buffer;
 *   4. the frame does not depend on the band height or on the previous
 *      contents of the work arrays and band buffers: drawn again as one
 *      band (work arrays and buffers pre-filled with another pattern), it
 *      is identical bit for bit;
 *   5. FXL_VERTICES_BAND (every work array NULL), with a vertex cache of
 *      0..16 entries (from the input's length: collisions), returns the
 *      same status after the same flushes and draws the same frame bit
 *      for bit.
 * No UB: the target is built with -fsanitize=fuzzer,address,undefined (and
 * replayed under `make sanitize`), so any UBSan or ASan report is a
 * finding.
 *
 * Build: make fuzz (clang), or linked with tests/fuzz/replay.c to replay a
 * corpus without libFuzzer (make test).
 */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fixlight/fixlight.h"
#include "fixlight/fxl_raster.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

#define FZ_MAX_VERTS 24
#define FZ_MAX_TRIS 24
#define FZ_MAX_OBJS 3
/* frames above this many pixels are made thin (fuzzing speed) */
#define FZ_MAX_PIXELS 16384

#define FAIL(...)                                                              \
    do {                                                                       \
        fprintf(stderr, "fuzz_raster: " __VA_ARGS__);                          \
        fprintf(stderr, "\n");                                                 \
        abort();                                                               \
    } while (0)

/* ---- reading the input -------------------------------------------------- */
typedef struct {
    const uint8_t *p;
    size_t n;
} input;

static uint8_t u8(input *in)
{
    uint8_t v;
    if (in->n == 0)
        return 0;
    v = *in->p++;
    in->n--;
    return v;
}

static uint32_t u16(input *in)
{
    uint32_t v = u8(in);
    return v | (uint32_t)u8(in) << 8;
}

static uint32_t u32(input *in)
{
    uint32_t v = u16(in);
    return v | u16(in) << 16;
}

static fxl_fixed any32(input *in)
{
    static const fxl_fixed special[8] = {
        FXL_FIXED_MIN, FXL_FIXED_MAX, -1, 1, FXL_FIXED_MIN + 1,
        FXL_FIXED_MAX - 1, FXL_ONE, -FXL_ONE
    };
    uint8_t k = u8(in);
    if (k < 64)
        return special[k & 7];
    return (fxl_fixed)u32(in);
}

/* A coordinate: mostly small, sometimes huge or anything. */
static fxl_fixed coord(input *in)
{
    switch (u8(in) & 7) {
    case 0: return 0;
    case 1: case 2: return (fxl_fixed)(int16_t)u16(in) * 16;      /* +-8 */
    case 3: return (fxl_fixed)(int16_t)u16(in) * 65536 / 1024;    /* +-32 */
    case 4: return FXL_INT((int)(u8(in) % 21) - 10);
    case 5: return (fxl_fixed)(int16_t)u16(in) * 65536;           /* +-32768 */
    default: return any32(in);
    }
}

static fxl_fixed colour(input *in)
{
    switch (u8(in) & 7) {
    case 0: return 0;
    case 1: return FXL_ONE;
    case 2: case 3: case 4: return (fxl_fixed)(u16(in) % 65537u);
    case 5: return (fxl_fixed)(u32(in) % 327681u) - 131072; /* -2..3 */
    default: return any32(in);
    }
}

/* ---- the lighting program ---------------------------------------------- */
static void fuzz_program(input *in, fxl_program *pg)
{
    fxl_state st;
    unsigned i, nl = u8(in) % (FXL_MAX_LIGHTS + 1);
    fxl_fixed v[4];
    int k;

    fxl_state_init(&st);
    for (i = 0; i < nl; i++) {
        uint8_t what = u8(in);
        fxl_light_enable(&st, i, 1);
        for (k = 0; k < 4; k++)
            v[k] = coord(in);
        if (what & 1)
            v[3] = 0; /* directional */
        fxl_lightv(&st, i, FXL_POSITION, v);
        for (k = 0; k < 4; k++)
            v[k] = colour(in);
        fxl_lightv(&st, i, FXL_DIFFUSE, v);
        for (k = 0; k < 4; k++)
            v[k] = colour(in);
        fxl_lightv(&st, i, FXL_SPECULAR, v);
        if (what & 2) {
            for (k = 0; k < 4; k++)
                v[k] = colour(in);
            fxl_lightv(&st, i, FXL_AMBIENT, v);
        }
        if (what & 4) {
            for (k = 0; k < 4; k++)
                v[k] = coord(in);
            fxl_lightv(&st, i, FXL_SPOT_DIRECTION, v);
            fxl_lightf(&st, i, FXL_SPOT_CUTOFF,
                       (fxl_fixed)(u32(in) % (90u * 65536u + 1u)));
            fxl_lightf(&st, i, FXL_SPOT_EXPONENT,
                       (fxl_fixed)(u32(in) % (128u * 65536u + 1u)));
        }
        if (what & 8)
            fxl_light_attenuation(&st, i, (fxl_fixed)(u32(in) % (4u << 16)) + 1,
                                  (fxl_fixed)(u32(in) % (4u << 16)),
                                  (fxl_fixed)(u32(in) % (4u << 16)));
    }
    for (i = 0; i < 4; i++) {
        static const fxl_pname names[4] = { FXL_AMBIENT, FXL_DIFFUSE,
                                            FXL_SPECULAR, FXL_EMISSION };
        uint8_t f = u8(in);
        if (f & 1) {
            for (k = 0; k < 4; k++)
                v[k] = colour(in);
            fxl_materialv(&st, (fxl_face)(1 + (f >> 1) % 3), names[i], v);
        }
    }
    fxl_materialf(&st, FXL_FRONT_AND_BACK, FXL_SHININESS,
                  (fxl_fixed)(u32(in) % (128u * 65536u + 1u)));
    {
        uint8_t m = u8(in);
        fxl_light_modeli(&st, FXL_LIGHT_MODEL_TWO_SIDE, m & 1);
        fxl_light_modeli(&st, FXL_LIGHT_MODEL_LOCAL_VIEWER, (m >> 1) & 1);
        fxl_light_modeli(&st, FXL_LIGHT_MODEL_COLOR_CONTROL, (m >> 2) & 1);
        if (m & 8)
            fxl_color_material(&st, (fxl_face)(1 + (m >> 4) % 3),
                               (fxl_pname)(1 + (m >> 6) % 5));
        if (u8(in) & 1)
            fxl_normalize_enable(&st, 0);
    }
    if (fxl_compile(&st, pg) != FXL_OK)
        FAIL("fxl_compile of a state built by the setters failed");
}

/* ---- matrices ----------------------------------------------------------- */
static void fuzz_matrix(input *in, fxl_mat4 *m, int projection)
{
    int i, j;
    uint8_t kind = u8(in) % 4;

    fxl_mat4_identity(m);
    if (kind == 0 && projection) {
        /* a perspective: f / aspect, f, (n + f) / (n - f), 2 n f / (n - f) */
        fxl_fixed f = (fxl_fixed)(u32(in) % (64u << 16)) + 1;
        m->m[0][0] = f;
        m->m[1][1] = (fxl_fixed)(u32(in) % (64u << 16)) + 1;
        m->m[2][2] = -(fxl_fixed)(u32(in) % (4u << 16)) - FXL_ONE;
        m->m[2][3] = -(fxl_fixed)(u32(in) % (64u << 16));
        m->m[3][2] = -FXL_ONE;
        m->m[3][3] = 0;
    } else if (kind == 1) {
        /* a scale (up to saturation), a translation */
        fxl_fixed s = any32(in);
        for (i = 0; i < 3; i++)
            m->m[i][i] = s;
        for (i = 0; i < 3; i++)
            m->m[i][3] = coord(in);
        if (projection) {
            m->m[3][2] = -FXL_ONE;
            m->m[3][3] = 0;
        }
    } else if (kind == 2) {
        for (i = 0; i < 4; i++)
            for (j = 0; j < 4; j++)
                m->m[i][j] = coord(in);
    } else {
        for (i = 0; i < 4; i++)
            for (j = 0; j < 4; j++)
                m->m[i][j] = any32(in);
    }
}

/* ---- meshes ------------------------------------------------------------- */
typedef struct {
    fxl_mesh mesh;
    fxl_vec3 *pos, *nrm;
    fxl_color *col;
    uint16_t *idx;
    fxl_raster_vertex *work;
    size_t work_n;
    int expect; /* the status this object makes fxl_raster_draw return */
} fz_object;

static void fuzz_mesh(input *in, fz_object *o)
{
    uint8_t flags = u8(in);
    uint32_t nv = 1 + u8(in) % FZ_MAX_VERTS, nt = u8(in) % (FZ_MAX_TRIS + 1);
    uint32_t i;

    memset(o, 0, sizeof *o);
    o->pos = malloc(nv * sizeof *o->pos);
    o->nrm = malloc(nv * sizeof *o->nrm);
    o->col = malloc(nv * sizeof *o->col);
    o->idx = malloc((3 * nt + 1) * sizeof *o->idx);
    o->work_n = nv;
    o->work = malloc(nv * sizeof *o->work);
    if (!o->pos || !o->nrm || !o->col || !o->idx || !o->work)
        FAIL("out of memory");
    for (i = 0; i < nv; i++) {
        o->pos[i].x = coord(in);
        o->pos[i].y = coord(in);
        o->pos[i].z = coord(in);
        if (flags & 0x40) {
            o->nrm[i] = o->pos[i]; /* a sphere-like normal */
        } else {
            o->nrm[i].x = coord(in);
            o->nrm[i].y = coord(in);
            o->nrm[i].z = coord(in);
        }
        o->col[i].r = colour(in);
        o->col[i].g = colour(in);
        o->col[i].b = colour(in);
        o->col[i].a = colour(in);
    }
    o->expect = 0;
    for (i = 0; i < 3 * nt; i++) {
        uint8_t k = u8(in);
        /* mostly in range; 1 in 64 out of range (the documented RANGE) */
        o->idx[i] = (uint16_t)(k < 252 ? k % nv : k == 252 ? nv : u16(in));
        if (o->idx[i] >= nv)
            o->expect = FXL_ERR_RANGE;
    }
    o->mesh.positions = o->pos;
    o->mesh.normals = o->nrm;
    o->mesh.colors = (flags & 1) ? o->col : NULL;
    o->mesh.indices = o->idx;
    o->mesh.vertex_count = nv;
    o->mesh.triangle_count = nt;
    /* rare bad arguments (precedence as documented per object: NULL, then
     * the vertex count, then the indices) */
    switch ((flags >> 1) & 31) {
    case 0:
        o->mesh.normals = NULL;
        o->expect = FXL_ERR_NULL;
        break;
    case 1:
        o->mesh.positions = NULL;
        o->expect = FXL_ERR_NULL;
        break;
    case 2:
        if (nt > 0) {
            o->mesh.indices = NULL;
            o->expect = FXL_ERR_NULL;
        }
        break;
    case 3:
        o->mesh.vertex_count = 0;
        o->expect = FXL_ERR_RANGE;
        break;
    case 4:
        o->mesh.vertex_count = 65537;
        o->expect = FXL_ERR_RANGE;
        break;
    default:
        break;
    }
}

static void free_mesh(fz_object *o)
{
    free(o->pos);
    free(o->nrm);
    free(o->col);
    free(o->idx);
    free(o->work);
}

/* ---- the flush callback ------------------------------------------------- */
typedef struct {
    const fxl_raster_config *cfg;
    const void *band;
    uint8_t *frame; /* the whole frame, 3 bytes a pixel */
    int next_y, flushes, stop_at, stop_value;
} sink;

static int fz_flush(void *user, int x0, int y0, int x1, int y1,
                    const void *pixels)
{
    sink *s = user;
    const fxl_raster_config *c = s->cfg;
    int want_y1 = y0 + c->band_height - 1, x, y;

    if (want_y1 > c->height - 1)
        want_y1 = c->height - 1;
    if (x0 != 0 || x1 != c->width - 1 || y0 != s->next_y || y1 != want_y1)
        FAIL("band %d flushed as (%d,%d)-(%d,%d), want (0,%d)-(%d,%d)",
             s->flushes, x0, y0, x1, y1, s->next_y, c->width - 1, want_y1);
    if (pixels != s->band)
        FAIL("band %d: pixels is not the band buffer", s->flushes);
    for (y = y0; y <= y1; y++)
        for (x = 0; x < c->width; x++) {
            size_t i = (size_t)(y - y0) * (size_t)c->width + (size_t)x;
            uint8_t *d = &s->frame[3 * ((size_t)y * (size_t)c->width + (size_t)x)];
            const uint8_t *b = pixels;
            size_t k = (size_t)(y - y0);

            if (c->format == FXL_PIXEL_RGB565) {
                uint16_t p = ((const uint16_t *)pixels)[i];
                d[0] = (uint8_t)(p >> 8);
                d[1] = (uint8_t)p;
                d[2] = 0;
            } else if (c->format == FXL_PIXEL_RGB565_SWAP) {
                d[0] = b[2 * i];
                d[1] = b[2 * i + 1];
                d[2] = 0;
            } else if (c->format == FXL_PIXEL_GRAY4) {
                /* rows of (width + 1) / 2 bytes, high nibble the even x */
                uint8_t v = b[k * (((size_t)c->width + 1) / 2) + (size_t)x / 2];
                d[0] = (uint8_t)(x & 1 ? v & 15 : v >> 4);
                d[1] = d[2] = 0;
            } else if (c->format == FXL_PIXEL_MONO1) {
                /* pages of width bytes, bit (y & 7); bands start a page */
                d[0] = (uint8_t)((b[(k / 8) * (size_t)c->width + (size_t)x] >> (y & 7)) & 1);
                d[1] = d[2] = 0;
            } else {
                memcpy(d, (const uint8_t *)pixels + 3 * i, 3);
            }
        }
    s->next_y = y1 + 1;
    if (s->flushes++ == s->stop_at)
        return s->stop_value;
    return 0;
}

static unsigned long stat_frames, stat_refused, stat_stopped, stat_bands;
/* check 5's vertex cache entries (0: none) */
static size_t vcache_entries;

/* Draws the frame with band height bh; returns fxl_raster_draw's value and
 * checks the flushes (checks 2 and 3). */
static int draw(const fxl_raster_config *cfg0, int bh, uint8_t fill,
                const fxl_program *pg, fxl_raster_object *objs0, size_t n,
                fz_object *fo, int expect, int stop_at, int stop_value,
                uint8_t *frame)
{
    fxl_raster_config cfg = *cfg0;
    fxl_raster_object objs[FZ_MAX_OBJS];
    fxl_raster r;
    void *vcache = NULL;
    size_t bb, db, i;
    void *band;
    uint16_t *depth;
    sink s;
    int rc, nbands;

    cfg.band_height = bh;
    bb = FXL_RASTER_BAND_BYTES(cfg.width, bh, cfg.format);
    db = FXL_RASTER_DEPTH_BYTES(cfg.width, bh);
    band = malloc(bb);
    depth = malloc(db);
    if (!band || !depth)
        FAIL("out of memory");
    memset(band, fill, bb);
    memset(depth, fill, db);
    for (i = 0; i < n; i++) {
        memset(fo[i].work, fill, fo[i].work_n * sizeof *fo[i].work);
        objs[i] = objs0[i];
        /* band mode must not read (or need) a work array */
        if (cfg.vertices == FXL_VERTICES_BAND)
            objs[i].work = NULL;
    }
    if (fxl_raster_init(&r, &cfg, band, depth) != FXL_OK)
        FAIL("fxl_raster_init refused a valid configuration");
    if (cfg.vertices == FXL_VERTICES_BAND && vcache_entries > 0) {
        vcache = malloc(FXL_RASTER_VCACHE_BYTES(vcache_entries));
        if (!vcache)
            FAIL("out of memory");
        memset(vcache, fill, FXL_RASTER_VCACHE_BYTES(vcache_entries));
        if (fxl_raster_set_vertex_cache(&r, vcache, FXL_RASTER_VCACHE_BYTES(vcache_entries)) != FXL_OK)
            FAIL("fxl_raster_set_vertex_cache refused");
    }
    s.cfg = &cfg;
    s.band = band;
    s.frame = frame;
    s.next_y = 0;
    s.flushes = 0;
    s.stop_at = stop_at;
    s.stop_value = stop_value;
    rc = fxl_raster_draw(&r, pg, objs, n, fz_flush, &s);
    nbands = (cfg.height + bh - 1) / bh;
    if (expect != 0) {
        if (rc != expect || s.flushes != 0)
            FAIL("draw returned %d after %d flushes, want %d before any", rc,
                 s.flushes, expect);
    } else if (stop_at >= 0 && stop_at < nbands) {
        if (rc != stop_value || s.flushes != stop_at + 1)
            FAIL("flush stopped band %d with %d: draw returned %d after %d "
                 "flushes", stop_at, stop_value, rc, s.flushes);
    } else if (rc != 0 || s.flushes != nbands || s.next_y != cfg.height) {
        FAIL("draw returned %d after %d flushes (to line %d), want 0 after "
             "%d", rc, s.flushes, s.next_y, nbands);
    }
    stat_bands += (unsigned long)s.flushes;
    free(vcache);
    free(band);
    free(depth);
    return rc;
}

/* ---- the target ----------------------------------------------------------- */
static void check_init(input *in)
{
    /* invalid configurations: the documented status, r unchanged */
    fxl_raster_config c;
    fxl_raster r, r0;
    uint16_t px[4], dp[4];
    int want;

    memset(&c, 0, sizeof c);
    c.width = (int)(int32_t)u32(in);
    c.height = (int)(int32_t)u32(in);
    c.band_height = (int)(int32_t)u32(in);
    c.format = (fxl_pixel_format)(u8(in) % 7); /* 5, 6: no format */
    c.shading = (fxl_shading)(u8(in) % 4);
    c.vertices = (fxl_vertex_mode)(u8(in) % 4); /* 2, 3: no mode */
    fxl_mat4_identity(&c.projection);
    if (c.width >= 1 && c.width <= FXL_RASTER_MAX_DIM && c.height >= 1 &&
        c.height <= FXL_RASTER_MAX_DIM && c.band_height >= 1 &&
        c.band_height <= c.height &&
        /* MONO1: every band starts a page */
        (c.format != FXL_PIXEL_MONO1 || c.band_height % 8 == 0 ||
         c.band_height == c.height))
        want = (int)c.format <= (int)FXL_PIXEL_MONO1 && c.shading <= FXL_SHADE_PIXEL &&
                       c.vertices <= FXL_VERTICES_BAND
                   ? FXL_OK
                   : FXL_ERR_ENUM;
    else
        want = FXL_ERR_RANGE;
    memset(&r, 0x5c, sizeof r);
    memcpy(&r0, &r, sizeof r);
    if (fxl_raster_init(&r, &c, px, dp) != want)
        FAIL("fxl_raster_init(%d x %d, band %d, format %d, shading %d, "
             "vertices %d) != %d", c.width, c.height, c.band_height,
             (int)c.format, (int)c.shading, (int)c.vertices, want);
    if (want != FXL_OK && memcmp(&r, &r0, sizeof r) != 0)
        FAIL("a refused fxl_raster_init changed the renderer");
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    input in = { data, size };
    fxl_raster_config cfg;
    fxl_program pg;
    fz_object fo[FZ_MAX_OBJS];
    fxl_raster_object objs[FZ_MAX_OBJS];
    size_t n, i;
    uint8_t mode = u8(&in), *f1, *f2, *f3;
    int expect = 0, stop_at = -1, stop_value = 0, nbands, rc;
    size_t frame_bytes;

    if (mode == 0xff) {
        check_init(&in);
        return 0;
    }
    memset(&cfg, 0, sizeof cfg);
    memset(objs, 0, sizeof objs); /* every object lit by pg (program NULL) */
    switch (mode & 3) {
    case 0: /* a tiny frame */
        cfg.width = 1 + u8(&in) % 8;
        cfg.height = 1 + u8(&in) % 8;
        break;
    case 3: /* a thin frame at the size limit */
        if (u8(&in) & 1) {
            cfg.width = FXL_RASTER_MAX_DIM;
            cfg.height = 1 + u8(&in) % 3;
        } else {
            cfg.width = 1 + u8(&in) % 3;
            cfg.height = FXL_RASTER_MAX_DIM;
        }
        break;
    default:
        cfg.width = 1 + u8(&in) % 128;
        cfg.height = 1 + u8(&in) % 128;
        break;
    }
    cfg.band_height = 1 + (int)(u16(&in) % (uint32_t)cfg.height);
    cfg.format = (mode & 4) ? FXL_PIXEL_RGB565 : FXL_PIXEL_RGB888;
    if (mode & 0x80) {
        /* the panel formats (mode bit 7 was unused: older inputs keep
         * their meaning); MONO1 takes band heights of whole pages */
        static const fxl_pixel_format panel_formats[3] = {
            FXL_PIXEL_RGB565_SWAP, FXL_PIXEL_GRAY4, FXL_PIXEL_MONO1};
        cfg.format = panel_formats[(((mode >> 2) & 1) | ((mode & 1) << 1)) % 3];
        if (cfg.format == FXL_PIXEL_MONO1 && cfg.band_height % 8 != 0) {
            cfg.band_height = (cfg.band_height + 7) / 8 * 8;
            if (cfg.band_height > cfg.height)
                cfg.band_height = cfg.height;
        }
    }
    cfg.shading = (fxl_shading)(((mode >> 3) & 3) % 3);
    cfg.cull = (mode >> 5) & 1;
    cfg.dither = (mode >> 6) & 1;
    cfg.background.r = any32(&in);
    cfg.background.g = colour(&in);
    cfg.background.b = colour(&in);
    fuzz_matrix(&in, &cfg.projection, 1);
    fuzz_program(&in, &pg);
    n = 1 + u8(&in) % FZ_MAX_OBJS;
    for (i = 0; i < n; i++) {
        fuzz_mesh(&in, &fo[i]);
        fuzz_matrix(&in, &objs[i].modelview, 0);
        objs[i].mesh = &fo[i].mesh;
        objs[i].work = fo[i].work;
        if (expect == 0)
            expect = fo[i].expect;
    }
    if (u8(&in) < 16) {
        /* the callback ends the frame at some band */
        stop_at = u8(&in) % 8;
        stop_value = (u8(&in) & 1) ? 1 + u8(&in) : -1 - (int)u8(&in);
    }

    frame_bytes = 3 * (size_t)cfg.width * (size_t)cfg.height;
    f1 = malloc(frame_bytes);
    f2 = malloc(frame_bytes);
    f3 = malloc(frame_bytes);
    if (!f1 || !f2 || !f3)
        FAIL("out of memory");
    memset(f1, 0x11, frame_bytes);
    memset(f2, 0x22, frame_bytes);
    memset(f3, 0x33, frame_bytes);
    rc = draw(&cfg, cfg.band_height, 0x00, &pg, objs, n, fo, expect, stop_at,
              stop_value, f1);
    if ((size_t)cfg.width * (size_t)cfg.height <= FZ_MAX_PIXELS ||
        cfg.band_height == cfg.height) {
        /* check 5: the same with FXL_VERTICES_BAND (draw checks the
         * status and the flushes; the bands flushed before a stop are
         * compared too) */
        fxl_raster_config cb = cfg;
        size_t lines, k;
        cb.vertices = FXL_VERTICES_BAND;
        vcache_entries = size % 17;
        draw(&cb, cfg.band_height, 0x5a, &pg, objs, n, fo, expect, stop_at,
             stop_value, f3);
        lines = expect != 0 ? 0
                : rc != 0 ? (size_t)(stop_at + 1) * (size_t)cfg.band_height
                          : (size_t)cfg.height;
        if (lines > (size_t)cfg.height)
            lines = (size_t)cfg.height;
        if (memcmp(f1, f3, 3 * (size_t)cfg.width * lines) != 0) {
            for (k = 0; f1[k] == f3[k]; k++)
                ;
            FAIL("FXL_VERTICES_BAND draws another frame (first at pixel "
                 "%zu, %zu)", (k / 3) % (size_t)cfg.width,
                 (k / 3) / (size_t)cfg.width);
        }
    }
    nbands = (cfg.height + cfg.band_height - 1) / cfg.band_height;
    stat_frames++;
    if (expect != 0) {
        stat_refused++;
    } else if (rc != 0) {
        stat_stopped++;
    } else if ((size_t)cfg.width * (size_t)cfg.height <= FZ_MAX_PIXELS ||
               cfg.band_height == cfg.height) {
        /* check 4: once more as one band, other fill patterns */
        if (cfg.band_height != cfg.height || nbands != 1) {
            draw(&cfg, cfg.height, 0xff, &pg, objs, n, fo, 0, -1, 0, f2);
            if (memcmp(f1, f2, frame_bytes) != 0) {
                size_t k;
                for (k = 0; k < frame_bytes && f1[k] == f2[k]; k++)
                    ;
                FAIL("band height %d and %d give different frames (first at "
                     "pixel %zu, %zu)", cfg.band_height, cfg.height,
                     (k / 3) % (size_t)cfg.width, (k / 3) / (size_t)cfg.width);
            }
        }
    }
    free(f1);
    free(f2);
    free(f3);
    for (i = 0; i < n; i++)
        free_mesh(&fo[i]);
    return 0;
}

void fuzz_target_summary(FILE *o);
void fuzz_target_summary(FILE *o)
{
    fprintf(o, "fuzz_raster: %lu frames (%lu refused as documented, %lu "
               "stopped by the callback), %lu bands flushed\n",
            stat_frames, stat_refused, stat_stopped, stat_bands);
}
