/*
 * fxl_raster.c - the frame: checking the set-up, the vertex pass of each
 * object (fxl_raster_vertex.c), the triangles sorted into bins by band
 * (with the caller's bin memory; the vertices of those a band draws
 * marked, and lit: fxli_vertex_light), and the band loop that hands each
 * triangle touching a band to fxli_draw_triangle (fxl_raster_prim.c) and
 * the band to the flush callback.
 */
#include "fxl_raster_internal.h"
#include "fxl_format.h"
#include "../light/fxl_program.h"

/* The band loop's fixed-size cache (512 bytes of stack): the triangles of
 * all objects, in order, are cut into at most TRI_CHUNKS runs of equal
 * length, and each run keeps the screen rows of the triangles that a band
 * can draw (not all outside one plane, not culled), as 16-bit bounds in
 * whole 16ths of the 1/16-pixel coordinates (|y| < 2^19: below 2^15); a
 * band skips the runs it misses. */
#define TRI_CHUNKS 128

fxl_status fxl_raster_init(fxl_raster *r, const fxl_raster_config *cfg,
                           void *pixels, uint16_t *depth)
{
    const fxli_format *f;

    if (r == 0 || cfg == 0 || pixels == 0 || depth == 0)
        return FXL_ERR_NULL;
    if (cfg->width < 1 || cfg->width > FXL_RASTER_MAX_DIM ||
        cfg->height < 1 || cfg->height > FXL_RASTER_MAX_DIM ||
        cfg->band_height < 1 || cfg->band_height > cfg->height)
        return FXL_ERR_RANGE;
    /* MONO1: every band must start a page (8 lines), so that a flushed
     * band is whole pages; only the last band may be shorter. */
    if (cfg->format == FXL_PIXEL_MONO1 && cfg->band_height % 8 != 0 &&
        cfg->band_height != cfg->height)
        return FXL_ERR_RANGE;
    f = fxli_format_of(cfg->format);
    if (f == 0 ||
        (cfg->shading != FXL_SHADE_FLAT && cfg->shading != FXL_SHADE_GOURAUD &&
         cfg->shading != FXL_SHADE_PIXEL) ||
        (cfg->vertices != FXL_VERTICES_FRAME &&
         cfg->vertices != FXL_VERTICES_BAND))
        return FXL_ERR_ENUM;
    r->cfg = *cfg;
    r->pixels = pixels;
    r->bufs[0] = pixels;
    r->bufs[1] = 0;
    r->depth = depth;
    r->bins = 0;
    r->bin_bytes = 0;
    r->bins_needed = 0;
    r->vcache = 0;
    r->vcache_mask = 0;
    r->wait = 0;
    r->wait_user = 0;
    r->issued = 0;
    r->done = 0;
    r->cur = 0;
    /* rounded, not dithered: one colour for the whole band */
    f->pack(cfg->background.r, cfg->background.g, cfg->background.b, 0, 0, 0,
            r->bg);
    return FXL_OK;
}

fxl_status fxl_raster_set_vertex_cache(fxl_raster *r, void *cache,
                                       size_t bytes)
{
    size_t n = bytes / sizeof(fxl_raster_vcache_entry), p = 1;

    if (r == 0)
        return FXL_ERR_NULL;
    /* the largest power of two that fits, at most 2^16 (one an index) */
    while (p * 2 <= n && p < 65536u)
        p *= 2;
    r->vcache = cache != 0 && n > 0 ? (fxl_raster_vcache_entry *)cache : 0;
    r->vcache_mask = r->vcache != 0 ? (uint32_t)(p - 1) : 0;
    return FXL_OK;
}

size_t fxl_raster_bins_needed(const fxl_raster *r)
{
    return r != 0 ? r->bins_needed : 0;
}

fxl_status fxl_raster_set_bins(fxl_raster *r, uint16_t *bins, size_t bytes)
{
    if (r == 0)
        return FXL_ERR_NULL;
    r->bins = bytes > 0 ? bins : 0;
    r->bin_bytes = bins != 0 ? bytes : 0;
    return FXL_OK;
}

/* The triangles' row ranges, a run at a time. */
typedef struct {
    size_t run;             /* triangles a run (the last may be shorter) */
    int16_t lo[TRI_CHUNKS]; /* rows, 1/16 pixel >> 4; empty: lo > hi */
    int16_t hi[TRI_CHUNKS];
} tri_runs;

/* FXL_OK, or why the objects cannot be drawn by r (prog: the program of
 * those whose own is NULL). Not inline (nor bins_build): inlined into
 * fxl_raster_draw they shared its registers and spilled in the binning
 * loops (Cortex-M0+ frame: 10 k instructions, 23 k cycles more; M4: 7 k,
 * 12 k). band_bin stays inline: its own frame would sit on the deepest
 * stack path (+200 bytes, `make stack`) for no gain. */
static FXLI_NOINLINE fxl_status check_objects(const fxl_raster *r, const fxl_program *prog,
                                const fxl_raster_object *objects,
                                size_t count)
{
    size_t o;

    for (o = 0; o < count; o++) {
        const fxl_mesh *m = objects[o].mesh;
        uint32_t i, n, last, bad = 0;
        if (m == 0 || m->positions == 0 ||
            (objects[o].work == 0 && r->cfg.vertices != FXL_VERTICES_BAND &&
             !fxli_separate4(r, objects[o].program ? objects[o].program : prog)) ||
            m->normals == 0 || (m->indices == 0 && m->triangle_count > 0))
            return FXL_ERR_NULL;
        if (m->vertex_count < 1 || m->vertex_count > 65536u)
            return FXL_ERR_RANGE;
        /* every index at most the last vertex's: last - index, both in
         * 0..65535, wraps to 2^32 - 65535 or more (the top bit set) for
         * an index past it, and the top bits are ORed (a subtraction and
         * an OR an index, four a trip, no branch: every frame checks
         * every index; the largest index by compares cost 4.1
         * instructions an index on Cortex-M0+, 4.8 on M4) */
        n = 3 * m->triangle_count;
        last = m->vertex_count - 1;
        for (i = 0; i + 4 <= n; i += 4)
            bad |= (last - m->indices[i]) | (last - m->indices[i + 1]) |
                   (last - m->indices[i + 2]) | (last - m->indices[i + 3]);
        for (; i < n; i++)
            bad |= last - m->indices[i];
        if (bad >> 31)
            return FXL_ERR_RANGE;
    }
    return FXL_OK;
}

/* What every triangle of the frame shares. */
static void frame_setup(fxl_tri_ctx *c, const fxl_raster *r,
                        const fxl_program *prog)
{
    c->r = r;
    c->prog = prog;
    c->nv = r->cfg.shading == FXL_SHADE_GOURAUD ? 6
            : r->cfg.shading == FXL_SHADE_PIXEL ? 9
                                                : 0;
    c->separate = r->cfg.shading == FXL_SHADE_GOURAUD &&
                  (prog->flags & FXL_PG_SEPARATE) != 0;
    c->separate4 = fxli_separate4(r, prog);
    c->has_vcolor = 0;
}

/* Object o's program into c (its own, or the frame's prog), with what
 * depends on it: before its vertex pass and before its triangles in each
 * band; drawn band-style (fxli_band_style) also its normal matrix (once per
 * object and band: the triangles light their own vertices). */
static void object_program(fxl_tri_ctx *c, const fxl_raster_object *o,
                           const fxl_program *prog)
{
    frame_setup(c, c->r, o->program ? o->program : prog);
    if (fxli_band_style(c, o))
        fxl_mat4_normal_matrix(&o->modelview, &c->normal);
}

/* Widens run q's rows by the triangle a b c (which a band can draw: not all
 * outside one plane, not culled; a clipped one: every row); returns
 * whether a band can draw it (band_may_draw's tests but the rows). */
static int run_add(const fxl_raster *r, tri_runs *tr, size_t q,
                    const fxl_raster_vertex *va, const fxl_raster_vertex *vb,
                    const fxl_raster_vertex *vc)
{
    unsigned o0 = va->out, o1 = vb->out, o2 = vc->out;
    int32_t ya = va->sy, yb = vb->sy, yc = vc->sy, mn, mx;

    if (o0 & o1 & o2)
        return 0;
    if ((o0 | o1 | o2) != 0) {
        tr->lo[q] = INT16_MIN;
        tr->hi[q] = INT16_MAX;
        return 1;
    }
    if (r->cfg.cull && !fxli_front(va, vb, vc))
        return 0;
    mn = ya < yb ? ya : yb;
    mn = mn < yc ? mn : yc;
    mx = ya > yb ? ya : yb;
    mx = mx > yc ? mx : yc;
    /* 16 lo <= mn, 16 hi >= mx */
    if ((mn >> 4) < tr->lo[q])
        tr->lo[q] = (int16_t)(mn >> 4);
    if ((mx >> 4) + 1 > tr->hi[q])
        tr->hi[q] = (int16_t)((mx >> 4) + 1);
    return 1;
}

/* The runs' row ranges over all objects' triangles, in order; the work
 * records of the triangles a band can draw marked (fxli_mark_drawn: a
 * superset of those band_object draws). */
static void runs_setup(const fxl_tri_ctx *c, const fxl_raster_object *objects,
                       size_t count, tri_runs *tr)
{
    const fxl_raster *r = c->r;
    size_t o, total = 0, g = 0;
    int k;

    for (o = 0; o < count; o++)
        total += objects[o].mesh->triangle_count;
    tr->run = total / TRI_CHUNKS + 1;
    for (k = 0; k < TRI_CHUNKS; k++) {
        tr->lo[k] = INT16_MAX;
        tr->hi[k] = INT16_MIN;
    }
    for (o = 0; o < count; o++) {
        const fxl_mesh *m = objects[o].mesh;
        const uint16_t *ix = m->indices;
        int bs = fxli_band_style(c, &objects[o]);
        uint32_t t;

        for (t = 0; t < m->triangle_count; t++, ix += 3, g++) {
            fxl_tri_work tw;
            fxli_tri_place(c, &objects[o], bs, ix, &tw);
            if (run_add(r, tr, g / tr->run, tw.v[0], tw.v[1], tw.v[2]) && !bs)
                fxli_mark_drawn(tw.v);
        }
    }
}

/* Whether the band's pixel-centre rows top..bot (1/16 pixel) can hold a
 * pixel of the triangle a b c; *planes gets the clip planes it crosses. */
static int band_may_draw(const fxl_raster *r, const fxl_raster_vertex *va,
                         const fxl_raster_vertex *vb,
                         const fxl_raster_vertex *vc, int32_t top,
                         int32_t bot, unsigned *planes)
{
    unsigned o0 = va->out, o1 = vb->out, o2 = vc->out;
    int32_t ya = va->sy, yb = vb->sy, yc = vc->sy;

    *planes = o0 | o1 | o2;
    if (o0 & o1 & o2)
        return 0; /* all outside one plane */
    if (*planes != 0)
        return 1;
    /* not clipped: reject a triangle outside the band or culled cheaply */
    if ((ya < top && yb < top && yc < top) ||
        (ya > bot && yb > bot && yc > bot))
        return 0;
    return !r->cfg.cull || fxli_front(va, vb, vc);
}

/* Object o's triangles in the band c->y0..c->y1; g counts the frame's
 * triangles (for the runs). */
static void band_object(fxl_tri_ctx *c, const fxl_raster_object *o,
                        const tri_runs *tr, size_t *g)
{
    const fxl_mesh *m = o->mesh;
    const uint16_t *ix = m->indices;
    /* rows of the band's first and last pixel centres, 1/16 pixel */
    int32_t top = 16 * (int32_t)c->y0 + 8, bot = 16 * (int32_t)c->y1 + 8;
    int bs = fxli_band_style(c, o);
    uint32_t t;

    c->has_vcolor = m->colors != 0;
    for (t = 0; t < m->triangle_count; t++, ix += 3, ++*g) {
        uint32_t idx[3];
        unsigned planes;
        fxl_tri_work tw;

        if (*g % tr->run == 0) {
            size_t q = *g / tr->run;
            if (16 * (int32_t)tr->lo[q] > bot || 16 * (int32_t)tr->hi[q] < top) {
                /* the run misses the band: to its end (or the object's) */
                size_t skip = tr->run - 1;
                if (skip > (size_t)(m->triangle_count - 1 - t))
                    skip = m->triangle_count - 1 - t;
                t += (uint32_t)skip;
                ix += 3 * skip;
                *g += skip;
                continue;
            }
        }
        fxli_tri_place(c, o, bs, ix, &tw);
        if (!band_may_draw(c->r, tw.v[0], tw.v[1], tw.v[2], top, bot,
                           &planes))
            continue;
        fxli_tri_shade(c, o, bs, ix, &tw);
        idx[0] = ix[0];
        idx[1] = ix[1];
        idx[2] = ix[2];
        c->g = (uint32_t)*g;
        fxli_draw_triangle(c, o, idx, tw.v, planes);
    }
}

/* ---- bins: the frame's triangles by band --------------------------------
 * Layout of the bin memory (16-bit words): start[0..nb] then the entries;
 * band b's triangles (frame-wide numbers, all objects in order) are
 * entry[start[b] .. start[b + 1] - 1], ascending, so a band draws the
 * triangles the walk over all of them (band_may_draw) would, in its
 * order. Built by a counting sort in two passes over the triangles; a
 * frame of more than 65,535 pairs or triangles, or bins too small, is drawn
 * without them. With room for a byte a triangle more (frames of at most
 * 127 bands: FXL_RASTER_BIN_BYTES(pairs + ceil(triangles / 2), nb), what
 * fxl_raster_bins_needed reports), the last `triangles` bytes of the
 * memory keep each triangle's bands from the first pass for the second
 * (tri_code), which then neither reads its vertices nor tests its facing
 * again; the bytes lie past the entries, so the second pass's writes
 * never reach them. */

/* A triangle's bands as one byte: none 0xff; b0 .. b1 with b1 - b0 <= 1
 * (nearly every triangle of a frame of bands taller than its triangles)
 * 2 b0 + (b1 - b0), at most 2 * 126 = 0xfc for 127 bands; every band
 * (a clipped triangle) 0xfd; any other range 0xfe: found again. */
#define TRI_NONE 0xffu
#define TRI_ALL 0xfdu
#define TRI_OTHER 0xfeu
#define TRI_CODE_BANDS 127

static unsigned tri_code(int has, int b0, int b1, int nb)
{
    if (!has)
        return TRI_NONE;
    if (b1 - b0 <= 1)
        return 2u * (unsigned)b0 + (unsigned)(b1 - b0);
    return b0 == 0 && b1 == nb - 1 ? TRI_ALL : TRI_OTHER;
}

/* floor(a / b), b > 0 */
static int32_t floor_div(int32_t a, int32_t b)
{
    int32_t q = a / b;
    return (a % b != 0 && a < 0) ? q - 1 : q;
}

/* floor(a / (16 band_height)) for |a| < 2^20: a shift when the band
 * height is a power of two (sh >= 0: 16 band_height = 2^sh; an
 * arithmetic shift is the floor), else floor_div. Cortex-M0+ has no
 * divide instruction: two calls a triangle in each of the bins' passes. */
static int32_t band_div(int32_t a, int32_t B16, int sh)
{
    return sh >= 0 ? a >> sh : floor_div(a, B16);
}

/* Whether every two unclipped vertices of r's frames are near enough for
 * front_small. An unclipped vertex has -G w <= x <= G w (its outcode), so
 * fxli_project's floor((2 hw x + w) / 2w) is in [-G hw, G hw] and sx in
 * [hw - G hw, hw + G hw] (hw = 8 width): two differ by at most 2 G hw =
 * 16 G width = 128 width sixteenths (FXL_GUARD 8), their sy by 128
 * height. A product of an x and a y difference is then at most
 * (16 G)^2 width height, below 2^31 for width height <= 131,071 (362 x
 * 362: 46,336^2 < 2^31; 240 x 240: 57,600). */
#define FRONT_SMALL_AREA                                                   \
    ((uint32_t)INT32_MAX / ((uint32_t)(16 * FXL_GUARD) * (16 * FXL_GUARD)))

static int front_small_ok(const fxl_raster *r)
{
    return (uint32_t)r->cfg.width * (uint32_t)r->cfg.height <= FRONT_SMALL_AREA;
}

/* fxli_front(a, b, c) for an unclipped triangle of a frame of
 * front_small_ok: the products of its differences fit int32 (above), so
 * p q < r s is the sign of the doubled area exactly, two 32-bit multiplies
 * and no range test (Cortex-M0+: fxli_front's test of the four
 * differences is about 12 instructions; Cortex-M4: two SMULLs and a
 * 64-bit compare). */
static FXLI_ALWAYS_INLINE int front_small(const fxl_raster_vertex *a,
                                          const fxl_raster_vertex *b,
                                          const fxl_raster_vertex *c)
{
    int32_t p = b->sx - a->sx, q = c->sy - a->sy, r = b->sy - a->sy,
            s = c->sx - a->sx;

    return p * q < r * s;
}

/* tri_bands_cull's cull: none (r->cfg.cull 0), fxli_front, front_small */
#define CULL_NONE 0
#define CULL_ANY 1
#define CULL_SMALL 2

/* The bands *b0..*b1 (of nb, band_height lines each) in which band_may_draw
 * draws the triangle a b c; returns 0 for none. A band's pixel-centre rows
 * are top = 16 y0 + 8 .. bot = 16 y1 + 8 (1/16 pixel); an unclipped
 * triangle is in it unless all its y are above top or below bot. sh: as
 * band_div. Inline in both passes of bins_build (a call with its
 * arguments on the stack cost a sixth of it). */
static FXLI_ALWAYS_INLINE int tri_bands_cull(const fxl_raster *r, const fxl_raster_vertex *va,
                     const fxl_raster_vertex *vb, const fxl_raster_vertex *vc,
                     int nb, int sh, int cull, int *b0, int *b1)
{
    unsigned o0 = va->out, o1 = vb->out, o2 = vc->out;
    int32_t ya = va->sy, yb = vb->sy, yc = vc->sy, mn, mx, B16, lo, hi;

    if (o0 & o1 & o2)
        return 0;
    if ((o0 | o1 | o2) != 0) {
        *b0 = 0; /* clipped: every band, as band_may_draw */
        *b1 = nb - 1;
        return 1;
    }
    if (cull == CULL_SMALL ? !front_small(va, vb, vc)
                           : cull == CULL_ANY && !fxli_front(va, vb, vc))
        return 0;
    mn = ya < yb ? ya : yb;
    mn = mn < yc ? mn : yc;
    mx = ya > yb ? ya : yb;
    mx = mx > yc ? mx : yc;
    /* |y| < 2^19, 16 band_height <= 2^16 */
    B16 = 16 * (int32_t)r->cfg.band_height;
    /* the last band with top <= mx, the first with bot >= mn (the last
     * band's bot is the frame's last line) */
    hi = band_div(mx - 8, B16, sh);
    lo = -band_div(-(mn - 8 - 16 * ((int32_t)r->cfg.band_height - 1)), B16,
                   sh);
    if (hi > nb - 1)
        hi = nb - 1;
    if (lo < 0)
        lo = 0;
    if (lo >= nb - 1) {
        if (mn > 16 * ((int32_t)r->cfg.height - 1) + 8)
            return 0;
        lo = nb - 1;
    }
    if (lo > hi)
        return 0;
    *b0 = (int)lo;
    *b1 = (int)hi;
    return 1;
}

static int cull_mode(const fxl_raster *r)
{
    return !r->cfg.cull ? CULL_NONE : front_small_ok(r) ? CULL_SMALL : CULL_ANY;
}

/* tri_bands_cull with r's cull */
static FXLI_ALWAYS_INLINE int tri_bands(const fxl_raster *r, const fxl_raster_vertex *va,
                     const fxl_raster_vertex *vb, const fxl_raster_vertex *vc,
                     int nb, int sh, int *b0, int *b1)
{
    return tri_bands_cull(r, va, vb, vc, nb, sh, r->cfg.cull ? CULL_ANY : CULL_NONE,
                          b0, b1);
}

/* Pass 1 of bins_build over the triangles of object o, not band-style, whose
 * first frame number is g (code: as bins_build's), with cull a constant
 * where it is inlined: each cull mode its own loop, the work array's
 * records found from the indices directly. */
static FXLI_ALWAYS_INLINE void pass1_object(const fxl_raster *r,
                                            const fxl_raster_object *o,
                                            uint16_t *start, unsigned char *code,
                                            int nb, int sh, int cull)
{
    const fxl_mesh *m = o->mesh;
    const uint16_t *ix = m->indices, *end = ix + 3 * (size_t)m->triangle_count;
    fxl_raster_vertex *wk = o->work;
    int b, b0 = 0, b1 = 0;

    for (; ix != end; ix += 3) {
        fxl_raster_vertex *va = &wk[ix[0]], *vb = &wk[ix[1]], *vc = &wk[ix[2]];
        int has = tri_bands_cull(r, va, vb, vc, nb, sh, cull, &b0, &b1);
        if (has) {
            for (b = b0; b <= b1; b++)
                start[b]++;
            va->pad = 1; /* its vertices to be lit (fxli_mark_drawn) */
            vb->pad = 1;
            vc->pad = 1;
        }
        if (code != 0)
            *code++ = (unsigned char)tri_code(has, b0, b1, nb);
    }
}

/* Sorts the frame's triangles into r's bins (nb bands); returns 0 (bins
 * unused) when they do not fit. Pass 1, when it runs, marks the work
 * records of the triangles a band draws (fxli_mark_drawn), which are then
 * the triangles band_bin draws. *needed gets the bytes the frame's bins
 * take (FXL_RASTER_BIN_BYTES of its pairs, and with at most 127 bands a
 * byte a triangle, rounded up to pairs: the faster second pass) and
 * *npairs its pairs once pass 1 has counted them, else *needed 0. */
static FXLI_NOINLINE int bins_build(const fxl_tri_ctx *c, const fxl_raster_object *objects,
                      size_t count, int nb, size_t *needed, size_t *npairs)
{
    const fxl_raster *r = c->r;
    uint16_t *start = r->bins, *entry;
    unsigned char *code = 0; /* the triangles' tri_code, or none kept */
    size_t o, total = 0, pairs = 0, g;
    int b, b0 = 0, b1 = 0, sh = -1;

    *needed = 0;
    /* 16 band_height a power of two: band_div's shift */
    if ((r->cfg.band_height & (r->cfg.band_height - 1)) == 0)
        for (sh = 4; (1 << sh) < 16 * r->cfg.band_height; sh++)
            ;
    if (start == 0 || r->bin_bytes / 2 < (size_t)nb + 1)
        return 0;
    for (o = 0; o < count; o++)
        total += objects[o].mesh->triangle_count;
    if (total > 65535u)
        return 0;
    /* the codes in the memory's last `total` bytes, past the starts */
    if (nb <= TRI_CODE_BANDS && r->bin_bytes - 2 * ((size_t)nb + 1) >= total)
        code = (unsigned char *)(void *)start + (r->bin_bytes - total);
    /* pass 1: each band's count (at most 65,535: fits) */
    for (b = 0; b <= nb; b++)
        start[b] = 0;
    for (o = 0, g = 0; o < count; o++) {
        const fxl_mesh *m = objects[o].mesh;
        const uint16_t *ix = m->indices;
        int bs = fxli_band_style(c, &objects[o]);
        uint32_t t;

        if (!bs) {
            /* the work array's records (nearly every frame) */
            unsigned char *cg = code != 0 ? code + g : 0;
            int cm = cull_mode(r);
#ifdef __OPTIMIZE_SIZE__
            /* one loop, the mode tested a triangle (-Os: each loop is
             * about 400 B on Cortex-M0+) */
            pass1_object(r, &objects[o], start, cg, nb, sh, cm);
#else
            if (cm == CULL_SMALL)
                pass1_object(r, &objects[o], start, cg, nb, sh, CULL_SMALL);
            else if (cm == CULL_ANY)
                pass1_object(r, &objects[o], start, cg, nb, sh, CULL_ANY);
            else
                pass1_object(r, &objects[o], start, cg, nb, sh, CULL_NONE);
#endif
            g += m->triangle_count;
            continue;
        }
        for (t = 0; t < m->triangle_count; t++, ix += 3, g++) {
            fxl_tri_work tw;
            int has;
            fxli_tri_place(c, &objects[o], bs, ix, &tw);
            has = tri_bands(r, tw.v[0], tw.v[1], tw.v[2], nb, sh, &b0, &b1);
            if (has) {
                for (b = b0; b <= b1; b++)
                    start[b]++;
                if (!bs) /* its vertices to be lit */
                    fxli_mark_drawn(tw.v);
            }
            if (code != 0)
                code[g] = (unsigned char)tri_code(has, b0, b1, nb);
        }
    }
    for (b = 0; b < nb; b++)
        pairs += start[b];
    *npairs = pairs;
    *needed = FXL_RASTER_BIN_BYTES(
        pairs + (nb <= TRI_CODE_BANDS ? (total + 1) / 2 : 0), nb);
    if (pairs > 65535u || r->bin_bytes / 2 - ((size_t)nb + 1) < pairs)
        return 0;
    /* the codes only where the entries end before them */
    if (code != 0 && r->bin_bytes - 2 * ((size_t)nb + 1 + pairs) < total)
        code = 0;
    /* each band's end; pass 2, the triangles backwards, moves each end down
     * to the band's start and leaves each bin ascending */
    for (b = 1; b < nb; b++)
        start[b] = (uint16_t)(start[b] + start[b - 1]);
    start[nb] = (uint16_t)pairs;
    entry = start + nb + 1;
    for (o = count; o-- > 0;) {
        const fxl_mesh *m = objects[o].mesh;
        int bs = fxli_band_style(c, &objects[o]);
        uint32_t t;

        total -= m->triangle_count; /* the object's first frame number */
        for (t = m->triangle_count; t-- > 0;) {
            unsigned k = code != 0 ? code[total + t] : TRI_OTHER;
            if (k == TRI_NONE)
                continue;
            if (k < TRI_ALL) {
                b0 = (int)(k >> 1);
                b1 = b0 + (int)(k & 1u);
            } else if (k == TRI_ALL) {
                b0 = 0;
                b1 = nb - 1;
            } else {
                const uint16_t *ix = m->indices + 3 * (size_t)t;
                fxl_tri_work tw;
                fxli_tri_place(c, &objects[o], bs, ix, &tw);
                if (!tri_bands(r, tw.v[0], tw.v[1], tw.v[2], nb, sh, &b0, &b1))
                    continue;
            }
            for (b = b0; b <= b1; b++)
                entry[--start[b]] = (uint16_t)(total + t);
        }
    }
    return 1;
}

/* Band c->y0..c->y1 (number b) from its bin; each object's triangles
 * with its program (object_program), as band_object. */
static void band_bin(fxl_tri_ctx *c, const fxl_raster_object *objects,
                     const fxl_program *prog, int nb, int b)
{
    const uint16_t *start = c->r->bins, *entry = start + nb + 1;
    const fxl_raster_object *o = objects;
    uint32_t base = 0; /* frame number of o's first triangle */
    unsigned k;
    int bs;

    object_program(c, o, prog);
    c->has_vcolor = o->mesh->colors != 0;
    bs = fxli_band_style(c, o);
    for (k = start[b]; k < start[b + 1]; k++) {
        uint32_t g = entry[k], idx[3];
        const uint16_t *ix;
        fxl_tri_work tw;

        while (g - base >= o->mesh->triangle_count) {
            base += o->mesh->triangle_count;
            o++;
            object_program(c, o, prog);
            c->has_vcolor = o->mesh->colors != 0;
            bs = fxli_band_style(c, o);
        }
        ix = o->mesh->indices + 3 * (size_t)(g - base);
        idx[0] = ix[0];
        idx[1] = ix[1];
        idx[2] = ix[2];
        c->g = g;
        if (!bs) {
            /* the work array's records (fxli_tri_place's, without the
             * copy into tw) */
            const fxl_raster_vertex *wv[3];
            wv[0] = &o->work[idx[0]];
            wv[1] = &o->work[idx[1]];
            wv[2] = &o->work[idx[2]];
            fxli_draw_triangle(c, o, idx, wv,
                               (unsigned)(wv[0]->out | wv[1]->out | wv[2]->out));
            continue;
        }
        fxli_tri_place(c, o, bs, ix, &tw);
        fxli_tri_shade(c, o, bs, ix, &tw);
        fxli_draw_triangle(c, o, idx, tw.v,
                           (unsigned)(tw.v[0]->out | tw.v[1]->out |
                                      tw.v[2]->out));
    }
}

/* The frame's carry (fxl_raster_prim.c's ring), emptied. Counted (the
 * slots an unbounded ring would hold, for fxl_raster_bins_needed) in a
 * Gouraud frame of more than one band whose bins' need is counted (needed
 * > 0; the last band keeps nothing: carry_band); kept, drawn from
 * its bins, in the bin memory past the bins' entries (its last bytes kept
 * the sort's codes, unread once the bins are built): as many whole slots
 * as it holds (cap; 0: none). */
static void carry_setup(fxl_tri_ctx *c, int binned, int nb, size_t needed)
{
    const fxl_raster *r = c->r;

    c->carry = 0;
    c->carry_cap = 0;
    c->carry_head = c->carry_count = c->carry_in = 0;
    c->carry_next = 0xffffffffu;
    c->carry_live = c->carry_peak = c->carry_band = 0;
    c->g = 0;
    /* needed > 0: at most 65,535 triangles (the slots' 16-bit numbers);
     * one band: no band after it to read a slot */
    c->carry_on = FXL_RASTER_AFFINE && needed > 0 && nb > 1 &&
                  r->cfg.shading == FXL_SHADE_GOURAUD;
    if (c->carry_on && binned) {
        /* the entries end at start[nb] (the pairs) */
        size_t used = (size_t)nb + 1 + r->bins[nb];
        c->carry = r->bins + used;
        c->carry_cap = (uint32_t)((r->bin_bytes / 2 - used) / FXLI_CARRY_HALVES);
    }
}

/* A new band: the slots the band before kept for it are the ring's (the
 * ones it was given by the band before that and left unread are
 * dropped: never, as the bands' tests agree); so are an unbounded ring's. */
static void carry_band(fxl_tri_ctx *c, int last)
{
    uint32_t h = c->carry_head + c->carry_in;

    if (!c->carry_on)
        return;
    /* the last band reads the slots kept for it (carry_next) and keeps
     * none: no band reads them (counted, a frame crossing the bottom
     * edge overstated its need) */
    if (last)
        c->carry_on = 0;
    c->carry_head = h >= c->carry_cap ? h - c->carry_cap : h;
    c->carry_count -= c->carry_in;
    c->carry_in = c->carry_count;
    c->carry_next = c->carry_in > 0 ? c->carry[FXLI_CARRY_HALVES * c->carry_head]
                                    : 0xffffffffu;
    c->carry_live = c->carry_band;
    c->carry_band = 0;
}

fxl_status fxl_raster_set_second_buffer(fxl_raster *r, void *pixels2,
                                        fxl_wait_fn wait, void *wait_user)
{
    if (r == 0 || pixels2 == 0)
        return FXL_ERR_NULL;
    if (fxl_raster_flush_busy(r) || pixels2 == r->bufs[0])
        return FXL_ERR_RANGE;
    r->bufs[1] = pixels2;
    r->wait = wait;
    r->wait_user = wait_user;
    return FXL_OK;
}

void fxl_raster_flush_done(fxl_raster *r)
{
    /* the only writer of done; issued - done is 0 or 1 (unsigned: the
     * counters may wrap) */
    if (r != 0 && r->done != r->issued)
        r->done = r->done + 1u;
}

int fxl_raster_flush_busy(const fxl_raster *r)
{
    return r != 0 && r->done != r->issued;
}

void fxl_raster_flush_wait(const fxl_raster *r)
{
    if (r == 0)
        return;
    while (r->done != r->issued)
        if (r->wait)
            r->wait(r->wait_user);
}

/* Hands the finished band y0..y1 to flush: directly in one-buffer mode; in
 * two-buffer mode after the previous band's transfer has ended, and the
 * next band goes to the other buffer (free: its transfer ended before this
 * one was started). */
static int band_out(fxl_raster *r, int y0, int y1, fxl_flush_fn flush,
                    void *user)
{
    int rc;

    if (r->bufs[1] == 0)
        return flush(user, 0, y0, r->cfg.width - 1, y1, r->pixels);
    fxl_raster_flush_wait(r);
    r->issued++;
    rc = flush(user, 0, y0, r->cfg.width - 1, y1, r->pixels);
    if (rc != 0) {
        r->issued--; /* no transfer was started */
        return rc;
    }
    r->cur ^= 1u;
    r->pixels = r->bufs[r->cur];
    return 0;
}

int fxl_raster_draw(fxl_raster *r, const fxl_program *prog,
                    const fxl_raster_object *objects, size_t count,
                    fxl_flush_fn flush, void *user)
{
    fxl_tri_ctx c;
    tri_runs tr;
    size_t o, pairs = 0;
    int y0, b, nb, binned, carry;
    fxl_status st;

    if (r == 0 || prog == 0 || flush == 0 || (objects == 0 && count > 0))
        return FXL_ERR_NULL;
    st = check_objects(r, prog, objects, count);
    if (st != FXL_OK)
        return st;
    /* fxl_shade* would refuse it and leave the colours unwritten */
    if (!fxli_program_ok(prog))
        return FXL_ERR_PROGRAM;
    for (o = 0; o < count; o++)
        if (objects[o].program && !fxli_program_ok(objects[o].program))
            return FXL_ERR_PROGRAM;
    frame_setup(&c, r, prog);
    c.objects = objects;
    c.frame_prog = prog;
    c.vcache = 0;
    c.vcache_mask = 0;
    for (o = 0; o < count; o++) {
        /* band-style objects have no vertex pass */
        if (fxli_band_style(&c, &objects[o]))
            continue;
        object_program(&c, &objects[o], prog);
        fxli_vertex_pass(&c, &objects[o]);
    }
    if (r->vcache != 0 && count < 65535u) {
        /* the vertex cache, emptied (its keys hold object numbers below
         * 65,535: a frame of more objects is drawn without it) */
        uint32_t k;
        c.vcache = r->vcache;
        c.vcache_mask = r->vcache_mask;
        for (k = 0; k <= c.vcache_mask; k++)
            c.vcache[k].key = 0xffffffffu;
    }
    nb = (int)FXL_RASTER_BANDS(r->cfg.height, r->cfg.band_height);
    binned = bins_build(&c, objects, count, nb, &r->bins_needed, &pairs);
    carry_setup(&c, binned, nb, r->bins_needed);
    carry = c.carry_on; /* (off in the last band) */
    tr.run = 1;
    if (!binned)
        runs_setup(&c, objects, count, &tr);
    /* the marked vertices lit (bins_build's pass 1 marked them, or
     * runs_setup when the frame has no bins), before any band draws */
    for (o = 0; o < count; o++) {
        if (fxli_band_style(&c, &objects[o]))
            continue;
        object_program(&c, &objects[o], prog);
        fxli_vertex_light(&c, &objects[o]);
    }

    for (y0 = 0, b = 0; y0 < r->cfg.height; y0 += r->cfg.band_height, b++) {
        size_t g = 0;
        int rc;

        c.y0 = y0;
        c.y1 = y0 + r->cfg.band_height - 1;
        if (c.y1 > r->cfg.height - 1)
            c.y1 = r->cfg.height - 1;
        fxli_clear_band(r, c.y0, c.y1);
        carry_band(&c, b == nb - 1);
        if (binned && count > 0) {
            band_bin(&c, objects, prog, nb, b);
        } else {
            for (o = 0; o < count; o++) {
                object_program(&c, &objects[o], prog);
                band_object(&c, &objects[o], &tr, &g);
            }
        }
        rc = band_out(r, c.y0, c.y1, flush, user);
        if (rc != 0)
            return rc;
    }
    if (carry) {
        /* the bins' need with the slots the carry needed */
        size_t cn = FXL_RASTER_BIN_BYTES(pairs, nb) +
                    FXL_RASTER_CARRY_BYTES(c.carry_peak);
        if (cn > r->bins_needed)
            r->bins_needed = cn;
    }
    return 0;
}
