/*
 * fxl_raster_internal.h - what the renderer's files share.
 *
 * Number formats:
 *   clip/eye coordinates     Q16.16 (fxl_fixed)
 *   screen x, y              integer 1/16 pixel ("Q.4"), pixel centre of
 *                            pixel (px, py) at (16 px + 8, 16 py + 8)
 *   depth                    0..65535 (window z of GL's [0, 1] range)
 *   barycentric weights      Q2.30
 *   perspective weights      Q2.30, w_min / w_i (1.0 for the nearest vertex)
 */
#ifndef FXL_RASTER_INTERNAL_H
#define FXL_RASTER_INTERNAL_H

#include "../common/fxl_internal.h"
#include "../light/fxl_program.h"
#include "fixlight/fxl_raster.h"

/* Varyings a clipped vertex carries: Gouraud 6 (front rgb, back rgb),
 * per-pixel 9 (eye xyz, normal xyz, vertex colour rgb). */
#define FXL_RV_MAX 9

/* Clip planes (outcode bits). The guard band keeps projected coordinates
 * within (FXL_GUARD + 1) * FXL_RASTER_MAX_DIM * 8 < 2^19 sixteenths of a
 * pixel, so edge functions (products of two such differences) stay below
 * 2^41. */
#define FXL_CLIP_NEAR 0x01u   /* z >= -w */
#define FXL_CLIP_FAR 0x02u    /* z <= w */
#define FXL_CLIP_W 0x04u      /* w >= FXL_W_MIN (also for odd projections) */
#define FXL_CLIP_LEFT 0x08u   /* x >= -G w */
#define FXL_CLIP_RIGHT 0x10u  /* x <= G w */
#define FXL_CLIP_BOTTOM 0x20u /* y >= -G w */
#define FXL_CLIP_TOP 0x40u    /* y <= G w */
#define FXL_CLIP_PLANES 7
#define FXL_GUARD 8
#define FXL_W_MIN 64 /* 2^-10 in Q16.16 */

/* A vertex in clip space with its varyings (clipping works on these). */
typedef struct {
    fxl_fixed clip[4];
    int32_t v[FXL_RV_MAX];
} fxl_cvert;

/* A projected vertex, ready for the rasteriser. */
typedef struct {
    int32_t x, y;   /* 1/16 pixel */
    int32_t z;      /* 0..65535 */
    fxl_fixed w;    /* clip w, > 0 */
    int32_t v[FXL_RV_MAX];
} fxl_svert;

/* What a triangle's pixels get. */
typedef struct {
    const fxl_raster *r;
    const fxl_program *prog;
    int y0, y1;               /* rows of the band, inclusive */
    int nv;                   /* varyings to interpolate */
    fxl_color flat[2];        /* FXL_SHADE_FLAT: front, back colour */
    int has_vcolor;           /* per-pixel: v[6..8] is a vertex colour */
    /* Gouraud with separate specular (FXL_PG_SEPARATE): the varyings are
     * the triangle's face's primary (v[0..2]) and secondary (v[3..5])
     * colours, added per pixel */
    int separate;
    /* ... and both faces drawn with different colours (two-sided program,
     * cull 0): four colours a vertex, more than a work record holds, so the
     * object is drawn as FXL_VERTICES_BAND draws (fxli_band_style), the
     * back pair in its records' fxli_bvert.back */
    int separate4;
    /* FXL_VERTICES_BAND: the current object's normal matrix (set with its
     * program), for the vertices each triangle places and lights itself */
    fxl_mat4 normal;
    /* FXL_VERTICES_BAND: the frame's objects (their numbers key the
     * vertex cache) and the vertex cache (r's, or 0 for none) */
    const fxl_raster_object *objects;
    const fxl_program *frame_prog; /* for objects whose program is NULL */
    fxl_raster_vcache_entry *vcache;
    uint32_t vcache_mask;
    /* The carry (fxl_raster_prim.c keeps it, in the bin memory past the
     * bins' entries: fxl_raster.c): a ring of cap slots of FXLI_CARRY_HALVES
     * 16-bit words each, a triangle's frame number and its plane's steps
     * (fxli_carry_put). From head on, `count` slots are live: the first
     * carry_in of them kept by the band before for this one (ascending
     * triangle numbers, the order the band draws in), then those this
     * band keeps for the next. cap 0: no slots (carry_on: counted all
     * the same). */
    int carry_on;
    uint16_t *carry;
    uint32_t carry_cap, carry_head, carry_count, carry_in;
    /* the number in the head slot while carry_in > 0, else 2^32 - 1: the
     * one test a triangle with nothing to read pays */
    uint32_t carry_next;
    /* the slots an unbounded ring would hold now (live), their most in
     * the frame (peak), the triangles this band would keep (band) */
    uint32_t carry_live, carry_peak, carry_band;
    uint32_t g; /* the frame number of the triangle being drawn */
} fxl_tri_ctx;

/* A triangle's three work records: pointers into its object's work array
 * (FXL_VERTICES_FRAME), or into `own`, where FXL_VERTICES_BAND places (and
 * lights) the three vertices each time the triangle is looked at. The
 * same functions fill both, so both modes give the same bits. */
typedef struct {
    fxl_raster_vertex v;
    uint16_t back[2][3]; /* separate4: the back primary, secondary colour */
} fxli_bvert;

typedef struct {
    const fxl_raster_vertex *v[3]; /* ->own[k].v, or the work array's */
    fxli_bvert own[3];
} fxl_tri_work;
/* (Kept small: it is live below every triangle drawn, on the deepest
 * stack path. A lit record has pad = 1 (FXL_VERTICES_FRAME: from the mark
 * on, fxli_vertex_pass); FXL_VERTICES_BAND lights a triangle's records
 * with pad 0 before it is drawn, the eye positions lighting needs from the
 * vertex cache or transformed again, the same bits.) */

/* Outcode of a clip-space position. */
unsigned fxli_clip_outcode(const fxl_fixed c[4]);

/* fxli_clip_outcode's common case, inline (the vertex pass's, every
 * vertex): for |w| < INT32_MAX / FXL_GUARD (below 4096.0 for FXL_GUARD 8)
 * G w and -G w fit 32 bits, and each plane's test is the same comparison
 * in 32 bits (z + w < 0 as z < -w, G w - x < 0 as x > G w, and so on);
 * *out gets the outcode and 1 is returned. Else 0 (fxli_clip_outcode's
 * 64-bit tests). */
static FXLI_ALWAYS_INLINE int fxli_outcode32(const fxl_fixed c[4], unsigned *out)
{
    int32_t w = c[3], x = c[0], y = c[1], z = c[2], gw;
    unsigned o = 0;

    if (w >= INT32_MAX / FXL_GUARD || w <= -(INT32_MAX / FXL_GUARD))
        return 0;
    gw = FXL_GUARD * w;
    if (z < -w)
        o |= FXL_CLIP_NEAR;
    if (z > w)
        o |= FXL_CLIP_FAR;
    if (w < FXL_W_MIN)
        o |= FXL_CLIP_W;
    if (x < -gw)
        o |= FXL_CLIP_LEFT;
    if (x > gw)
        o |= FXL_CLIP_RIGHT;
    if (y < -gw)
        o |= FXL_CLIP_BOTTOM;
    if (y > gw)
        o |= FXL_CLIP_TOP;
    *out = o;
    return 1;
}

/* Clips the convex polygon poly[0..n-1] against the planes in `planes`
 * (in place; poly needs room for n + FXL_CLIP_PLANES vertices, tmp as
 * many). New vertices are interpolated from the inside vertex towards the
 * outside one, so two triangles sharing a clipped edge get the same point.
 * Returns the vertex count left (0 when nothing is inside). */
int fxli_clip_polygon(fxl_cvert *poly, int n, unsigned planes, int nv,
                     fxl_cvert *tmp);

/* Viewport transform of a clip position with w > 0: x, y in 1/16 pixel,
 * z 0..65535. Used for both cached and clipped vertices, so a vertex
 * projects to the same point whichever way it is reached. */
void fxli_project(const fxl_raster *r, const fxl_fixed c[4], int32_t *x,
                 int32_t *y, int32_t *z);

/* A carry slot: the triangle's frame number, then the plane's steps
 * pgx[3], pgy[3], pzx, pzy (the bases are found again from them:
 * fxli_plane_restore), each as two 16-bit halves (fxli_unpack16: the bin
 * memory is only aligned for uint16_t). 34 bytes: FXL_RASTER_CARRY_BYTES. */
#define FXLI_CARRY_WORDS 8
#define FXLI_CARRY_HALVES (1 + 2 * FXLI_CARRY_WORDS)

/* fxli_raster_triangle's result bits, for the carry (fxl_raster_prim.c):
 * KEPT it took the ring's free slot after the live ones (c->carry_head +
 * c->carry_count; a fxli_draw_triangle of an unclipped triangle, with the
 * carry, whose rows go on below the band) for number c->g and its plane
 * steps; FROM a plane triangle whose
 * rows begin above the band (the band before kept it, given a slot); ON
 * a plane triangle whose rows go on below the band (kept, given a slot). */
#define FXLI_CARRY_KEPT 1
#define FXLI_CARRY_FROM 2
#define FXLI_CARRY_ON 4

/* Rasterises one projected triangle into the band (culling, fill rule,
 * depth test, shading); returns FXLI_CARRY_* bits (0 unless it took the
 * colour plane). */
int fxli_raster_triangle(const fxl_tri_ctx *t, const fxl_svert *a,
                         const fxl_svert *b, const fxl_svert *c);

/* fxli_raster_triangle of an unclipped Gouraud triangle without separate
 * specular (not separate4) whose work records are wv, s[k] holding wv[k]'s
 * position (x, y, z, w) only: the face's colours are read from the records,
 * and put into s[k].v[0..5] only where a span reads them there (a
 * triangle beyond g32). The same bits as fxli_raster_triangle of the
 * vertices with their colours (fxl_raster_setup.c). */
int fxli_raster_work(const fxl_tri_ctx *c, fxl_svert s[3],
                     const fxl_raster_vertex *const wv[3]);

/* A plane triangle's steps from a carry slot's halves h (after its
 * number: pgx[3], pgy[3], pzx, pzy, each fxli_unpack16's two halves, as
 * fxli_plane_setup found them) and its bases (pb, pz0) from them, its
 * vertices and gc0: the values fxli_plane_setup gives, bit for bit
 * (fxl_raster_plane.c). */
struct fxl_tri;
void fxli_plane_restore(struct fxl_tri *t, const uint16_t *h);

/* An unclipped plane triangle, work records wv, kept by the band before
 * in carry slot `slot`: oriented and its rows and edges found again (a
 * handful of operations), its plane's values from the slot's steps
 * (fxli_plane_restore), and drawn as fxli_raster_triangle draws it, bit
 * for bit. Returns FXLI_CARRY_FROM, with FXLI_CARRY_ON when its rows go on
 * below the band. */
int fxli_raster_carried(const fxl_tri_ctx *c,
                        const fxl_raster_vertex *const wv[3],
                        const uint16_t *slot);

/* Fills the band (rows y0..y1) with the background and the far depth. */
void fxli_clear_band(const fxl_raster *r, int y0, int y1);

/* Eye position and clip position of mesh vertex i of object o: the vertex
 * pass's, and recomputed (the same bits) for a triangle that is clipped
 * (fxl_raster_vertex.c). */
void fxli_eye_clip(const fxl_raster *r, const fxl_raster_object *o,
                   uint32_t i, fxl_vec3 *eye, fxl_fixed clip[4]);

/* FXL_VERTICES_FRAME, in three steps (fxl_raster_vertex.c, fxl_raster.c):
 * the vertex pass of object o places every vertex into its work record
 * (clip position, outcode, screen position; pad 0: not lit); the bins'
 * first pass (or without bins the runs' pass) marks the records of the
 * vertices of every triangle a band may draw (fxli_mark_drawn: pad 1);
 * then fxli_vertex_light gives the marked records what a triangle reads
 * besides: Gouraud the lit colours (fxl_shade_batch, a batch of marked
 * vertices a call, from the eye positions the vertex pass kept in the
 * records, fxli_work_eye, and their normals, transformed with the rows the
 * vertex pass chose: the same bits), flat and per-pixel the eye normals.
 * A vertex that only culled triangles, or triangles outside one plane,
 * use is never lit. */
void fxli_vertex_pass(const fxl_tri_ctx *c, const fxl_raster_object *o);
void fxli_vertex_light(const fxl_tri_ctx *c, const fxl_raster_object *o);

/* Marks a placed triangle's records wv (fxli_tri_place's tw.v; not
 * band-style) for fxli_vertex_light. They are its object's work array,
 * which is not const (fxl_raster_object.work): only the pointers at hand
 * are. (A band-style triangle's are its fxl_tri_work's own copies: marking
 * them cost the band frame 45 k cycles on Cortex-M0+ for nothing.)
 * Through the pointers fxli_tri_place found: on Cortex-M0+ the
 * records' addresses found again from the indices cost 16 k instructions
 * more on the bench frame (about 14 a marked triangle). */
static FXLI_ALWAYS_INLINE void fxli_mark_drawn(const fxl_raster_vertex *const wv[3])
{
    ((fxl_raster_vertex *)wv[0])->pad = 1;
    ((fxl_raster_vertex *)wv[1])->pad = 1;
    ((fxl_raster_vertex *)wv[2])->pad = 1;
}

/* FXL_VERTICES_BAND: the three vertices of the triangle with mesh indices
 * ix of object o placed into tw->own (clip position, outcode, screen
 * position), tw->v pointing at them; then (fxli_tri_shade_band) what
 * FXL_VERTICES_FRAME's fxli_vertex_light adds: Gouraud the lit colours,
 * flat and per-pixel the eye normals (fxl_raster_vertex.c). */
void fxli_tri_place_band(const fxl_tri_ctx *c, const fxl_raster_object *o,
                         const uint16_t ix[3], fxl_tri_work *tw);
void fxli_tri_shade_band(const fxl_tri_ctx *c, const fxl_raster_object *o,
                         const uint16_t ix[3], fxl_tri_work *tw);

/* The work records of the triangle with mesh indices ix of object o into
 * tw->v: its work array's (FXL_VERTICES_FRAME: inline, the frame mode's
 * band loop pays nothing for the other mode), or placed into tw->own when
 * band_style (fxli_band_style(c, o), found once per object). */
/* Whether separate specular with both faces lit apart (four colours a
 * vertex) applies to prog in r's frame. */
static inline int fxli_separate4(const fxl_raster *r, const fxl_program *prog)
{
    return r->cfg.shading == FXL_SHADE_GOURAUD && !r->cfg.cull &&
           (prog->flags & (FXL_PG_SEPARATE | FXL_PG_TWO_SIDE)) ==
               (FXL_PG_SEPARATE | FXL_PG_TWO_SIDE);
}

/* Whether object o's triangles place their own vertices: FXL_VERTICES_BAND,
 * or an object whose records would need four colours (separate4). */
static inline int fxli_band_style(const fxl_tri_ctx *c,
                                  const fxl_raster_object *o)
{
    return c->r->cfg.vertices == FXL_VERTICES_BAND ||
           fxli_separate4(c->r, o->program ? o->program : c->frame_prog);
}

static inline void fxli_tri_place(const fxl_tri_ctx *c,
                                  const fxl_raster_object *o, int band_style,
                                  const uint16_t ix[3], fxl_tri_work *tw)
{
    if (band_style) {
        fxli_tri_place_band(c, o, ix, tw);
        return;
    }
    tw->v[0] = &o->work[ix[0]];
    tw->v[1] = &o->work[ix[1]];
    tw->v[2] = &o->work[ix[2]];
}

/* Before a placed triangle is drawn: lit (FXL_VERTICES_BAND; nothing to
 * do in FXL_VERTICES_FRAME, where fxli_vertex_light lit it). */
static inline void fxli_tri_shade(const fxl_tri_ctx *c,
                                  const fxl_raster_object *o, int band_style,
                                  const uint16_t ix[3], fxl_tri_work *tw)
{
    if (band_style)
        fxli_tri_shade_band(c, o, ix, tw);
}

/* a b exactly, 64 bits, for two int32 values: one SMULL where the core has
 * it (FXL_MUL64), else fxli_umul_wide's four 16x16-bit products (no
 * 64-bit multiply call on armv6-m). */
static inline int64_t fxli_smul_wide(int32_t a, int32_t b)
{
#if FXL_MUL64
    return (int64_t)a * b;
#else
    uint32_t ua = a < 0 ? 0u - (uint32_t)a : (uint32_t)a;
    uint32_t ub = b < 0 ? 0u - (uint32_t)b : (uint32_t)b;
    uint64_t p = fxli_umul_wide(ua, ub); /* at most 2^62 */
    return (a < 0) != (b < 0) ? -(int64_t)p : (int64_t)p;
#endif
}

/* The doubled signed area p q - r s of a projected triangle from its
 * coordinate differences (each below 2^20: |coordinates| < 2^19), exactly.
 * Without FXL_MUL64 (Cortex-M0+: fxli_smul_wide is four 16 x 16-bit
 * products with the signs fixed up), differences in [-2^14, 2^14) (a
 * triangle below 1024 pixels a side: nearly all) take two 32-bit
 * multiplies: each product at most 2^28, their difference below 2^29. */
static inline int64_t fxli_area2(int32_t p, int32_t q, int32_t r, int32_t s)
{
#if !FXL_MUL64
    if ((((uint32_t)p + 16384u) | ((uint32_t)q + 16384u) |
         ((uint32_t)r + 16384u) | ((uint32_t)s + 16384u)) < 32768u)
        return p * q - r * s;
#endif
    return fxli_smul_wide(p, q) - fxli_smul_wide(r, s);
}

/* fxli_area2(p, q, r, s) < 0, a call (fxl_raster_prim.c): fxli_front's
 * rare case beyond the 32-bit products, kept out of the loops it is
 * inlined into. */
int fxli_front_wide(int32_t p, int32_t q, int32_t r, int32_t s);

/* Whether the projected (unclipped) triangle a b c faces the viewer with a
 * nonzero area: the test fxli_raster_triangle culls with. Inline: the bins' two passes test every triangle of the frame (on
 * Cortex-M0+ the call, with its arguments on the stack, cost half the
 * test). Without FXL_MUL64 the 32-bit case of fxli_area2 inline, as
 * p q < r s (each product at most 2^28: exact), the rest a call. */
static FXLI_ALWAYS_INLINE int fxli_front(const fxl_raster_vertex *a,
                                         const fxl_raster_vertex *b,
                                         const fxl_raster_vertex *c)
{
    /* unclipped: |coordinates| < 2^19, the differences fit int32 */
    int32_t p = b->sx - a->sx, q = c->sy - a->sy, r = b->sy - a->sy,
            s = c->sx - a->sx;

#if !FXL_MUL64
    if ((((uint32_t)p + 16384u) | ((uint32_t)q + 16384u) |
         ((uint32_t)r + 16384u) | ((uint32_t)s + 16384u)) < 32768u)
        return p * q < r * s;
    return fxli_front_wide(p, q, r, s);
#else
    return fxli_area2(p, q, r, s) < 0;
#endif
}

/* Triangle idx of object o, with its work records wv (fxli_tri_place,
 * fxli_tri_shade), in the band c->y0..c->y1, crossing the clip planes
 * `planes` (0: inside all): clipped, coloured, rasterised
 * (fxl_raster_prim.c). */
void fxli_draw_triangle(fxl_tri_ctx *c, const fxl_raster_object *o,
                        const uint32_t idx[3],
                        const fxl_raster_vertex *const wv[3],
                        unsigned planes);

/* Two 16-bit values in one int32 without an implementation-defined
 * conversion: (hi - 32768) 2^16 + lo is in [-2^31, 2^31 - 1], and its two's
 * complement bits are hi ^ 0x8000 : lo. */
static inline fxl_fixed fxli_pack16(uint16_t lo, uint16_t hi)
{
    return ((int32_t)hi - 32768) * 65536 + (int32_t)lo;
}

static inline void fxli_unpack16(fxl_fixed v, uint16_t *lo, uint16_t *hi)
{
    *lo = (uint16_t)((uint32_t)v & 0xffffu);
    *hi = (uint16_t)(((uint32_t)v >> 16) ^ 0x8000u);
}

/* Flat and per-pixel shading: fxli_vertex_light keeps a vertex's eye-space
 * normal (Q16.16) in its work entry's unused colours, col[0][k] and
 * col[1][k] the halves of component k (fxli_pack16). */
static inline void fxli_work_set_normal(fxl_raster_vertex *w,
                                        const fxl_vec3 *n)
{
    fxli_unpack16(n->x, &w->col[0][0], &w->col[1][0]);
    fxli_unpack16(n->y, &w->col[0][1], &w->col[1][1]);
    fxli_unpack16(n->z, &w->col[0][2], &w->col[1][2]);
}

static inline void fxli_work_normal(const fxl_raster_vertex *w, fxl_vec3 *n)
{
    n->x = fxli_pack16(w->col[0][0], w->col[1][0]);
    n->y = fxli_pack16(w->col[0][1], w->col[1][1]);
    n->z = fxli_pack16(w->col[0][2], w->col[1][2]);
}

/* FXL_VERTICES_FRAME: from the vertex pass until it is lit
 * (fxli_vertex_light) a record's colours keep its eye position (Q16.16),
 * in the same halves: lighting needs it, and transforming it again cost
 * about 190 instructions a vertex on Cortex-M0+. */
static inline void fxli_work_set_eye(fxl_raster_vertex *w, const fxl_vec3 *e)
{
    fxli_work_set_normal(w, e);
}

static inline void fxli_work_eye(const fxl_raster_vertex *w, fxl_vec3 *e)
{
    fxli_work_normal(w, e);
}

/* (u1 2^32 + u0) / v for u1 < v, exactly, with 32-bit divides
 * (fxl_raster_span.c). */
uint32_t fxli_divlu(uint32_t u1, uint32_t u0, uint32_t v);

/* A g32 triangle's (fxl_raster_tri.h) area A, 1 <= A < 2^30 (the doubled
 * area is at most its box's, below 2^15 each way), scaled by 2^es into
 * [2^29, 2^30) (*es), and its reciprocal floor((2^61 - 1) / (A 2^es)): the
 * triangle's inva, exactly, without a divide (fxl_raster_setup.c). */
uint32_t fxli_inva_g32(uint32_t A, int *es);

/* The per-pixel step of the weight of an edge of a g32 triangle (area A,
 * inva and es from fxli_inva_g32) whose dy is given (|dy| < 2^15):
 * trunc(-16 dy 2^30 / A), capped to [-2^32, 2^32] (a needle's). No
 * divide: the quotient q = |16 dy| 2^30 / A from the reciprocal, q' =
 * (|16 dy| 2^es inva) >> 31 (|16 dy| < 4 A when not capped, so |16 dy|
 * 2^es < 2^32). inva <= 2^61 / (A 2^es) and the shift truncates, so q' <=
 * floor(q); the reciprocal's error (below 1) costs below |16 dy| 2^(es -
 * 31) < 4 A 2^es / 2^31 < 2, so q' is at most 3 below, and the
 * remainder's correction makes it exact. The remainder u - q' A of u =
 * |16 dy| 2^30 is in [0, 4 A), below 2^32: its low word, from 32-bit
 * products. */
static inline int64_t fxli_step_g32(uint32_t A, uint32_t inva, int es,
                                    int32_t dy)
{
    uint32_t m = 16u * (uint32_t)(dy < 0 ? -dy : dy), q, r;

    if ((m >> 2) >= A) /* the quotient is 2^32 or more: the cap */
        return dy > 0 ? -((int64_t)1 << 32) : ((int64_t)1 << 32);
    q = (uint32_t)(fxli_umul_wide(m << es, inva) >> 31);
    r = (m << 30) - q * A;
    while (r >= A) {
        r -= A;
        q++;
    }
    return dy > 0 ? -(int64_t)q : (int64_t)q;
}

/* floor(a / b) and ceil(a / b), b > 0. */
static inline int64_t fxli_floor_div(int64_t a, int64_t b)
{
    int64_t q = a / b;
    return (a % b != 0 && a < 0) ? q - 1 : q;
}

static inline int64_t fxli_ceil_div(int64_t a, int64_t b)
{
    int64_t q = a / b;
    return (a % b != 0 && a > 0) ? q + 1 : q;
}

static inline int32_t fxli_sat32(int64_t v)
{
    return v > INT32_MAX ? INT32_MAX : v < INT32_MIN ? INT32_MIN : (int32_t)v;
}

#endif
