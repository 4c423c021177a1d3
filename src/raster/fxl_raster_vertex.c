/*
 * fxl_raster_vertex.c - the vertex pass, once per object and frame: every
 * vertex transformed to eye and clip space, classified against the clip
 * planes and projected; then (fxli_vertex_light, once the bins have marked
 * the vertices of the triangles a band draws) the marked ones lit with
 * Gouraud shading (fxl_shade_batch), or with flat and per-pixel shading
 * given their eye-space normals. Results go to the object's work array,
 * which the band loop reads. With FXL_VERTICES_BAND the same steps run per
 * triangle (fxli_tri_place, fxli_tri_shade) into three records of its own.
 */
#include "fxl_raster_internal.h"
#include "fxl_raster_xform.h"

/* Vertices lit per fxl_shade_batch call in the Gouraud vertex pass (stack:
 * 72 bytes a vertex). */
#define SHADE_BATCH 8

/* A separate4 back pair (primary, secondary rgb), copied. */
static void copy_back(uint16_t dst[2][3], uint16_t src[2][3])
{
    int k;

    for (k = 0; k < 3; k++) {
        dst[0][k] = src[0][k];
        dst[1][k] = src[1][k];
    }
}

/* A colour channel (Q16.16, 1.0 = 65536) to 0..65535. Written as two
 * assignments, which GCC makes one USAT on Cortex-M3/M4/M7 (the nested
 * conditional stayed two compares and branches). */
static uint16_t col16(fxl_fixed c)
{
    if (c < 0)
        c = 0;
    if (c > 65535)
        c = 65535;
    return (uint16_t)c;
}

/* Eye and clip position of mesh vertex i: fxl_mat4_apply_point() with the
 * modelview, then fxl_mat4_apply() with the projection at w = 1
 * (fxl_raster_xform.h: the same bits, the rows inline, and for a projection
 * of fxli_is_frustum() six products instead of twelve). At -Os the two
 * calls, as small as it gets. */
void fxli_eye_clip(const fxl_raster *r, const fxl_raster_object *o,
                   uint32_t i, fxl_vec3 *eye, fxl_fixed clip[4])
{
#ifdef __OPTIMIZE_SIZE__
    fxl_vec4 e4, c4;

    fxl_mat4_apply_point(&o->modelview, &o->mesh->positions[i], eye);
    e4.x = eye->x;
    e4.y = eye->y;
    e4.z = eye->z;
    e4.w = FXL_ONE;
    fxl_mat4_apply(&r->cfg.projection, &e4, &c4);
    clip[0] = c4.x;
    clip[1] = c4.y;
    clip[2] = c4.z;
    clip[3] = c4.w;
#else
    fxli_apply_point(&o->modelview, &o->mesh->positions[i], eye);
    if (fxli_is_frustum(&r->cfg.projection))
        fxli_clip_frustum(&r->cfg.projection, eye, clip);
    else
        fxli_clip_any(&r->cfg.projection, eye, clip);
#endif
}

/* Gouraud with separate specular: each vertex's primary and secondary
 * colours, kept apart (GL interpolates them apart and adds them per
 * fragment). col[0] and col[1] get the front primary and secondary colour;
 * with separate4 the back ones go to bk[j] (band-style records only),
 * batches of 4 so that the four colour sets fit the two arrays. */
static void shade_separate(const fxl_tri_ctx *c, fxl_raster_vertex *const *wp,
                           uint16_t (*bk)[2][3], uint32_t n,
                           const fxl_vec3 *pos, const fxl_vec3 *nrm,
                           const fxl_color *vc, fxl_color *front,
                           fxl_color *back)
{
    uint32_t j0, j, h = c->separate4 ? SHADE_BATCH / 2 : SHADE_BATCH;

    for (j0 = 0; j0 < n; j0 += h) {
        uint32_t k = n - j0 < h ? n - j0 : h;
        if (c->separate4)
            fxli_shade_batch_separate(c->prog, k, pos + j0, nrm + j0,
                                      vc ? vc + j0 : 0, front, front + h,
                                      back, back + h);
        else
            fxli_shade_batch_separate(c->prog, k, pos + j0, nrm + j0,
                                      vc ? vc + j0 : 0, front, back, 0, 0);
        for (j = 0; j < k; j++) {
            fxl_raster_vertex *v = wp[j0 + j];
            const fxl_color *fs = c->separate4 ? &front[h + j] : &back[j];
            v->col[0][0] = col16(front[j].r);
            v->col[0][1] = col16(front[j].g);
            v->col[0][2] = col16(front[j].b);
            v->col[1][0] = col16(fs->r);
            v->col[1][1] = col16(fs->g);
            v->col[1][2] = col16(fs->b);
            if (c->separate4) {
                const fxl_color *bp = &back[j], *bs = &back[h + j];
                uint16_t (*b)[3] = bk[j0 + j];
                b[0][0] = col16(bp->r);
                b[0][1] = col16(bp->g);
                b[0][2] = col16(bp->b);
                b[1][0] = col16(bs->r);
                b[1][1] = col16(bs->g);
                b[1][2] = col16(bs->b);
            }
        }
    }
}

/* Gouraud: the n records wp[0..n-1] lit at pos with normals nrm and vertex
 * colours vc (or none) (separate4: the back colours to bk). */
static void shade_gouraud(const fxl_tri_ctx *c, fxl_raster_vertex *const *wp,
                          uint16_t (*bk)[2][3], uint32_t n,
                          const fxl_vec3 *pos, const fxl_vec3 *nrm,
                          const fxl_color *vc)
{
    fxl_color front[SHADE_BATCH], back[SHADE_BATCH];
    uint32_t j;

    if (c->separate) {
        shade_separate(c, wp, bk, n, pos, nrm, vc, front, back);
        return;
    }
    if (!(c->prog->flags & FXL_PG_TWO_SIDE)) {
        /* one-sided: the back colour is the front one (fxl_shade_batch
         * would copy it into back[] a vertex), converted once */
        fxl_shade_batch(c->prog, n, pos, nrm, vc, front, 0);
        for (j = 0; j < n; j++) {
            fxl_raster_vertex *v = wp[j];
            uint16_t r = col16(front[j].r), g = col16(front[j].g),
                     b = col16(front[j].b);
            v->col[0][0] = r;
            v->col[0][1] = g;
            v->col[0][2] = b;
            v->col[1][0] = r;
            v->col[1][1] = g;
            v->col[1][2] = b;
        }
        return;
    }
    fxl_shade_batch(c->prog, n, pos, nrm, vc, front, back);
    for (j = 0; j < n; j++) {
        fxl_raster_vertex *v = wp[j];
        v->col[0][0] = col16(front[j].r);
        v->col[0][1] = col16(front[j].g);
        v->col[0][2] = col16(front[j].b);
        v->col[1][0] = col16(back[j].r);
        v->col[1][1] = col16(back[j].g);
        v->col[1][2] = col16(back[j].b);
    }
}

/* Outcode and (inside every plane) screen position into v from the clip
 * position. */
static FXLI_XF_INLINE void classify_vertex(const fxl_raster *r, const fxl_fixed clip[4],
                                           fxl_raster_vertex *v)
{
    int32_t z;
    unsigned o;

    if (!fxli_outcode32(clip, &o)) /* inline; the call for a huge |w| */
        o = fxli_clip_outcode(clip);
    v->out = (uint8_t)o;
    v->pad = 0;
    v->sx = v->sy = 0;
    v->w = clip[3];
    v->sz = 0;
    if (o == 0) {
        /* x and y straight into the record (through the stack and copied
         * cost 4 instructions a vertex) */
        fxli_project(r, clip, &v->sx, &v->sy, &z);
        v->sz = (uint16_t)z;
    }
}

/* Clip position, outcode and (inside every plane) screen position of mesh
 * vertex i into v; its eye position into eye. A call: inlined into the
 * vertex pass (its fallback) it cost 8 k instructions on the Cortex-M0+
 * frame in spills. */
static FXLI_NOINLINE void place_vertex(const fxl_raster *r, const fxl_raster_object *o,
                                       uint32_t i, fxl_raster_vertex *v, fxl_vec3 *eye)
{
    fxl_fixed clip[4];

    fxli_eye_clip(r, o, i, eye, clip);
    classify_vertex(r, clip, v);
}

#if !defined(__OPTIMIZE_SIZE__)
/* fxli_clip_frustum, a call (the rare vertex outside fxli_narrow_vec or
 * fxli_pre_vec) */
static FXLI_NOINLINE void clip_frustum_call(const fxl_mat4 *p, const fxl_vec3 *e,
                                            fxl_fixed clip[4])
{
    fxli_clip_frustum(p, e, clip);
}
#endif

/* ---- the frame's matrices, once per object ------------------------------
 * The vertex pass (every vertex: eye, clip, screen position) applies the
 * modelview and the projection, the light pass (the vertices of drawn
 * triangles: their normals, lit) the normal matrix; each chooses its rows
 * by tests of the matrices it applies (xf_setup). Every choice gives
 * fxl_mat4_apply_point()'s and fxl_mat4_apply()'s bits
 * (fxl_raster_xform.h): the choice is for speed only, so a vertex's eye
 * position and normal are the bits the one pass that did both gave. */
typedef struct {
    /* FXL_MUL64: entries within about +-64.0 (fxli_pre3x3_ok; the normal
     * matrix's are within 1.0): the rows of prescaled words (pre), else
     * within +-16384.0 the rows of small entries (small); without
     * FXL_MUL64 entries within about +-60.0 (fxli_narrow3x3): the rows in
     * 32-bit words (small); at -Os neither */
    int small;
#if !defined(__OPTIMIZE_SIZE__)
    /* gluPerspective's shape: three products of the six (fxli_is_persp) */
    int persp;
#endif
#if !FXL_MUL64 && !defined(__OPTIMIZE_SIZE__)
    /* the matrices split into halves (fxli_split3x3, fxli_split_frustum):
     * the 3x3 rows a pass applies (m3: the modelview in the vertex pass,
     * the normal matrix in the light pass; one field, so that both
     * passes find it at the frame's small offsets) and the projection
     * (the vertex pass) */
    fxli_split3x3 m3;
    fxli_split_frustum pr;
#elif !defined(__OPTIMIZE_SIZE__)
    int pre;
    /* prescaled (fxli_pre_3x3_of, fxli_pre_frustum_of), as above */
    fxli_pre3x3 m3;
    fxli_pre_frustum pr;
#endif
    /* the object's normal matrix (the light pass); last: on armv6-m the
     * vertex pass's rows (mv, pr) sit at the frame's small offsets, each
     * load one LDR from SP (first, behind it, GCC reached them with three
     * instructions more each) */
    fxl_mat4 normal;
} xf_mats;

/* Object o's matrices into s: for the light pass (light) its normal
 * matrix, tested and prescaled or split; for the vertex pass the
 * modelview and the projection. */
static void xf_setup(const fxl_raster *r, const fxl_raster_object *o, int light,
                     xf_mats *s)
{
    int frustum = fxli_is_frustum(&r->cfg.projection);

    if (light)
        fxl_mat4_normal_matrix(&o->modelview, &s->normal);
#if defined(__OPTIMIZE_SIZE__)
    /* -Os: the calls only (one copy of the arithmetic) */
    s->small = 0;
    (void)frustum;
#elif !FXL_MUL64
    /* without FXL_MUL64 the rows of small entries are the general rows (no
     * gain); the rows in 32-bit words are (place_vertex_narrow) */
    s->persp = fxli_is_persp(&r->cfg.projection);
    if (light) {
        s->small = fxli_narrow3x3(&s->normal);
        if (s->small)
            fxli_split_3x3(&s->normal, &s->m3);
        return;
    }
    s->small = frustum && fxli_narrow_frustum(&r->cfg.projection) &&
               fxli_narrow3x3(&o->modelview);
    if (s->small) {
        fxli_split_3x3(&o->modelview, &s->m3);
        fxli_split_frustum_of(&r->cfg.projection, &s->pr);
    }
#else
    s->persp = fxli_is_persp(&r->cfg.projection);
    if (light) {
        s->pre = fxli_pre3x3_ok(&s->normal);
        if (s->pre)
            fxli_pre_3x3_of(&s->normal, &s->m3);
        s->small = !s->pre && fxli_small3x3(&s->normal);
        return;
    }
    s->pre = frustum && fxli_pre_frustum_ok(&r->cfg.projection) &&
             fxli_pre3x3_ok(&o->modelview);
    if (s->pre) {
        fxli_pre_3x3_of(&o->modelview, &s->m3);
        fxli_pre_frustum_of(&r->cfg.projection, &s->pr);
    }
    s->small = !s->pre && frustum && fxli_small_frustum(&r->cfg.projection) &&
               fxli_small3x3(&o->modelview);
#endif
}

#if FXL_MUL64 && !defined(__OPTIMIZE_SIZE__)
/* s->pre: the eye position and (xf_normal_pre) the normal of mesh vertex
 * i, fxl_raster_xform.h's rows of prescaled words for each input vector
 * within fxli_pre_vec, the general rows (a call) for the others */
static FXLI_XF_INLINE void xf_eye_pre(const fxl_raster_object *o, const xf_mats *s,
                                      uint32_t i, fxl_vec3 *eye)
{
    const fxl_vec3 *p = &o->mesh->positions[i];

    if (fxli_pre_vec(p))
        fxli_apply_point_pre(&s->m3, p, eye);
    else
        fxl_mat4_apply_point(&o->modelview, p, eye);
}

static FXLI_XF_INLINE void xf_normal_pre(const fxl_raster_object *o, const xf_mats *s,
                                         uint32_t i, fxl_vec3 *nrm)
{
    const fxl_vec3 *n = &o->mesh->normals[i];

    if (fxli_pre_vec(n))
        fxli_apply_point_pre(&s->m3, n, nrm);
    else
        fxl_mat4_apply_point(&s->normal, n, nrm);
}

/* place_vertex for s->pre */
static FXLI_XF_INLINE void place_vertex_pre(const fxl_raster *r, const fxl_raster_object *o,
                                            const xf_mats *s, uint32_t i,
                                            fxl_raster_vertex *v)
{
    fxl_fixed clip[4];
    fxl_vec3 eye;

    xf_eye_pre(o, s, i, &eye);
    fxli_work_set_eye(v, &eye);
    if (fxli_pre_vec(&eye) && s->persp)
        fxli_clip_persp_pre(&s->pr, &eye, clip);
    else if (fxli_pre_vec(&eye))
        fxli_clip_frustum_pre(&s->pr, &eye, clip);
    else
        clip_frustum_call(&r->cfg.projection, &eye, clip);
    classify_vertex(r, clip, v);
}

/* place_vertex for s->small: the rows of small entries, inline */
static FXLI_XF_INLINE void place_vertex_small(const fxl_raster *r,
                                              const fxl_raster_object *o, uint32_t i,
                                              fxl_raster_vertex *v)
{
    fxl_fixed clip[4];
    fxl_vec3 eye;

    fxli_apply_point_small(&o->modelview, &o->mesh->positions[i], &eye);
    fxli_work_set_eye(v, &eye);
    fxli_clip_frustum_small(&r->cfg.projection, &eye, clip);
    classify_vertex(r, clip, v);
}
#endif

#if !FXL_MUL64 && !defined(__OPTIMIZE_SIZE__)
/* s->small without FXL_MUL64 (armv6-m): the eye position and
 * (xf_normal_narrow) the normal of mesh vertex i, fxl_raster_xform.h's
 * rows in 32-bit words for each input vector within fxli_narrow_vec, the
 * general rows (a call) for the others */
static FXLI_XF_INLINE void xf_eye_narrow(const fxl_raster_object *o, const xf_mats *s,
                                         uint32_t i, fxl_vec3 *eye)
{
    const fxl_vec3 *p = &o->mesh->positions[i];

    if (fxli_narrow_vec(p))
        fxli_apply_point_split(&s->m3, p, eye);
    else
        fxl_mat4_apply_point(&o->modelview, p, eye);
}

static FXLI_XF_INLINE void xf_normal_narrow(const fxl_raster_object *o,
                                            const xf_mats *s, uint32_t i,
                                            fxl_vec3 *nrm)
{
    const fxl_vec3 *n = &o->mesh->normals[i];

    if (fxli_narrow_vec(n))
        fxli_apply_point_split(&s->m3, n, nrm);
    else
        fxl_mat4_apply_point(&s->normal, n, nrm);
}

/* place_vertex for s->small without FXL_MUL64 */
static FXLI_XF_INLINE void place_vertex_narrow(const fxl_raster *r,
                                               const fxl_raster_object *o,
                                               const xf_mats *s, uint32_t i,
                                               fxl_raster_vertex *v)
{
    fxl_fixed clip[4];
    fxl_vec3 eye;

    xf_eye_narrow(o, s, i, &eye);
    fxli_work_set_eye(v, &eye);
    if (fxli_narrow_vec(&eye) && s->persp)
        fxli_clip_persp_split(&s->pr, &eye, clip);
    else if (fxli_narrow_vec(&eye))
        fxli_clip_frustum_split(&s->pr, &eye, clip);
    else
        clip_frustum_call(&r->cfg.projection, &eye, clip);
    classify_vertex(r, clip, v);
}
#endif

/* ---- band style without FXL_MUL64: each vector checks its matrix -------
 * fxli_tri_place_band and fxli_tri_shade_band place and light a
 * triangle's vertices that the cache misses, with no per-frame state of
 * their own (fxl_tri_ctx): on armv6-m each vector tests and splits the
 * matrix it is applied with (fxli_narrow3x3_quick, fxli_narrow_frustum:
 * about 100 instructions) and takes the rows in 32-bit words, the same
 * bits as the general rows, which cost about 850 instructions a vertex on
 * Cortex-M0+ (fxli_smul_wide's 64-bit products). With FXL_MUL64 the
 * general rows are cheap (SMLAL) and the tests would cost more than they
 * save (measured: +630 k instructions on the Cortex-M4 band frame). */
#if !FXL_MUL64 && !defined(__OPTIMIZE_SIZE__)
/* fxl_mat4_apply_point(m, p, out) */
static void apply_point_band(const fxl_mat4 *m, const fxl_vec3 *p, fxl_vec3 *out)
{
    if (fxli_narrow_vec(p) && fxli_narrow3x3_quick(m)) {
        fxli_apply_point_narrow(m, p, out);
        return;
    }
    fxl_mat4_apply_point(m, p, out);
}

/* place_vertex(r, o, i, v, eye) */
static void place_vertex_band(const fxl_raster *r, const fxl_raster_object *o, uint32_t i,
                              fxl_raster_vertex *v, fxl_vec3 *eye)
{
    const fxl_mat4 *pr = &r->cfg.projection;
    fxl_fixed clip[4];

    apply_point_band(&o->modelview, &o->mesh->positions[i], eye);
    if (fxli_narrow_vec(eye) && fxli_is_frustum(pr) && fxli_narrow_frustum(pr)) {
        fxli_split_frustum f;
        fxli_split_frustum_of(pr, &f);
        if (fxli_is_persp(pr))
            fxli_clip_persp_split(&f, eye, clip);
        else
            fxli_clip_frustum_split(&f, eye, clip);
    } else if (fxli_is_frustum(pr)) {
        clip_frustum_call(pr, eye, clip);
    } else {
        fxli_clip_any(pr, eye, clip);
    }
    classify_vertex(r, clip, v);
}
#else
#define apply_point_band fxl_mat4_apply_point
#define place_vertex_band place_vertex
#endif

/* The vertex cache entry of key `key` (index ix of object number on),
 * direct-mapped: consecutive indices to consecutive entries, each object
 * at its own offset. */
static fxl_raster_vcache_entry *vcache_slot(const fxl_tri_ctx *c,
                                            uint32_t on, uint32_t ix)
{
    return &c->vcache[(ix + on * 40503u) & c->vcache_mask];
}

void fxli_tri_place_band(const fxl_tri_ctx *c, const fxl_raster_object *o,
                         const uint16_t ix[3], fxl_tri_work *tw)
{
    const fxl_raster *r = c->r;
    /* key: object number << 16 | index (the cache is off for a frame of
     * 65,535 objects or more, fxl_raster_draw: 0xffffffff is empty) */
    uint32_t on = (uint32_t)(o - c->objects);
    int k;

    for (k = 0; k < 3; k++) {
        fxl_vec3 eye;
        tw->v[k] = &tw->own[k].v;
        if (c->vcache != 0) {
            uint32_t key = on << 16 | ix[k];
            fxl_raster_vcache_entry *e = vcache_slot(c, on, ix[k]);
            if (e->key == key) {
                tw->own[k].v = e->v; /* pad: lit or not */
                copy_back(tw->own[k].back, e->back);
                continue;
            }
            place_vertex_band(r, o, ix[k], &tw->own[k].v, &eye);
            e->v = tw->own[k].v;
            e->eye = eye;
            e->key = key;
            continue;
        }
        place_vertex_band(r, o, ix[k], &tw->own[k].v, &eye); /* pad 0: not lit */
    }
}

void fxli_tri_shade_band(const fxl_tri_ctx *c, const fxl_raster_object *o,
                         const uint16_t ix[3], fxl_tri_work *tw)
{
    const fxl_raster *r = c->r;
    const fxl_mesh *m = o->mesh;
    uint32_t on = (uint32_t)(o - c->objects);
    fxl_raster_vertex wk[3], *wp[3] = {&wk[0], &wk[1], &wk[2]};
    uint16_t bk[3][2][3];
    fxl_vec3 nrm[3], eye[3];
    fxl_color vc[3];
    int k, n = 0, at[3];

    /* the vertices not lit yet (pad 0), gathered (a batch of n), with
     * their eye positions: the cache's, or transformed again as
     * fxli_eye_clip did (apply_point_band: the same bits) */
    for (k = 0; k < 3; k++) {
        const fxl_raster_vcache_entry *e =
            c->vcache != 0 ? vcache_slot(c, on, ix[k]) : 0;
        if (tw->own[k].v.pad)
            continue;
        at[n] = k;
        wk[n] = tw->own[k].v;
        if (e != 0 && e->key == (on << 16 | ix[k]))
            eye[n] = e->eye;
        else
            apply_point_band(&o->modelview, &m->positions[ix[k]], &eye[n]);
        apply_point_band(&c->normal, &m->normals[ix[k]], &nrm[n]);
        if (m->colors)
            vc[n] = m->colors[ix[k]];
        n++;
    }
    if (n == 0)
        return;
    if (r->cfg.shading == FXL_SHADE_GOURAUD)
        shade_gouraud(c, wp, bk, (uint32_t)n, eye, nrm, m->colors ? vc : 0);
    else
        for (k = 0; k < n; k++)
            fxli_work_set_normal(&wk[k], &nrm[k]);
    for (k = 0; k < n; k++) {
        int j = at[k];
        wk[k].pad = 1;
        tw->own[j].v = wk[k];
        if (c->separate4)
            copy_back(tw->own[j].back, bk[k]);
        if (c->vcache != 0) {
            /* kept lit, unless another vertex took the entry meanwhile */
            fxl_raster_vcache_entry *e = vcache_slot(c, on, ix[j]);
            if (e->key == (on << 16 | ix[j])) {
                e->v = wk[k];
                copy_back(e->back, tw->own[j].back);
            }
        }
    }
}

void fxli_vertex_pass(const fxl_tri_ctx *c, const fxl_raster_object *o)
{
    const fxl_raster *r = c->r;
    const fxl_mesh *m = o->mesh;
    fxl_raster_vertex *wk = o->work;
    xf_mats s;
    uint32_t i;

    /* every vertex transformed, classified and projected, its eye
     * position kept in the record's colours until it is lit (pad 0: not
     * lit; the bins mark the ones a drawn triangle uses, fxli_vertex_light
     * lights them); no normal yet */
    xf_setup(r, o, 0, &s);
    for (i = 0; i < m->vertex_count; i++) {
#if FXL_MUL64 && !defined(__OPTIMIZE_SIZE__)
        if (s.pre) {
            place_vertex_pre(r, o, &s, i, &wk[i]);
            continue;
        }
        if (s.small) {
            place_vertex_small(r, o, i, &wk[i]);
            continue;
        }
#elif !defined(__OPTIMIZE_SIZE__)
        if (s.small) {
            place_vertex_narrow(r, o, &s, i, &wk[i]);
            continue;
        }
#endif
        {
            fxl_vec3 eye;
            place_vertex(r, o, i, &wk[i], &eye);
            fxli_work_set_eye(&wk[i], &eye);
        }
    }
}

/* The eye normal of mesh vertex i of object o: the rows xf_setup chose
 * for the normal matrix, fxl_mat4_apply_point()'s bits. */
static FXLI_XF_INLINE void xf_normal(const fxl_raster_object *o, const xf_mats *s,
                                     uint32_t i, fxl_vec3 *nrm)
{
#if FXL_MUL64 && !defined(__OPTIMIZE_SIZE__)
    if (s->pre) {
        xf_normal_pre(o, s, i, nrm);
        return;
    }
    if (s->small) {
        fxli_apply_point_small(&s->normal, &o->mesh->normals[i], nrm);
        return;
    }
#elif !defined(__OPTIMIZE_SIZE__)
    if (s->small) {
        xf_normal_narrow(o, s, i, nrm);
        return;
    }
#endif
    fxl_mat4_apply_point(&s->normal, &o->mesh->normals[i], nrm);
}

void fxli_vertex_light(const fxl_tri_ctx *c, const fxl_raster_object *o)
{
    const fxl_raster *r = c->r;
    const fxl_mesh *m = o->mesh;
    fxl_raster_vertex *wk = o->work;
    int gouraud = r->cfg.shading == FXL_SHADE_GOURAUD;
    fxl_raster_vertex *wp[SHADE_BATCH];
    fxl_vec3 pos[SHADE_BATCH], nrm[SHADE_BATCH];
    fxl_color vc[SHADE_BATCH];
    xf_mats s;
    uint32_t i, n = 0;

    xf_setup(r, o, 1, &s);
    /* the marked records (pad 1) in index order, SHADE_BATCH to a
     * fxl_shade_batch call (its set-up shared), with the eye positions the
     * vertex pass kept in them and their normals; flat and per-pixel
     * shading keep the normal only (lit per triangle, per pixel) */
    for (i = 0; i < m->vertex_count; i++) {
        if (!wk[i].pad)
            continue;
        xf_normal(o, &s, i, &nrm[n]);
        if (!gouraud) {
            fxli_work_set_normal(&wk[i], &nrm[n]);
            continue;
        }
        fxli_work_eye(&wk[i], &pos[n]);
        wp[n] = &wk[i];
        if (m->colors)
            vc[n] = m->colors[i];
        if (++n == SHADE_BATCH) { /* never separate4 (drawn band-style) */
            shade_gouraud(c, wp, 0, n, pos, nrm, m->colors ? vc : 0);
            n = 0;
        }
    }
    if (n > 0)
        shade_gouraud(c, wp, 0, n, pos, nrm, m->colors ? vc : 0);
}
