/*
 * fxl_raster.c - the frame: checking the set-up, the vertex pass, and the
 * band loop that clips, shades and rasterises each triangle touching a band
 * and hands the band to the flush callback.
 */
#include "fxl_raster_internal.h"
#include "../light/fxl_program.h"

/* Vertices lit per fxl_shade_batch call in the Gouraud vertex pass (stack:
 * 72 bytes a vertex). */
#define SHADE_BATCH 8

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
    if (r == 0 || cfg == 0 || pixels == 0 || depth == 0)
        return FXL_ERR_NULL;
    if (cfg->width < 1 || cfg->width > FXL_RASTER_MAX_DIM ||
        cfg->height < 1 || cfg->height > FXL_RASTER_MAX_DIM ||
        cfg->band_height < 1 || cfg->band_height > cfg->height)
        return FXL_ERR_RANGE;
    if ((cfg->format != FXL_PIXEL_RGB888 && cfg->format != FXL_PIXEL_RGB565) ||
        (cfg->shading != FXL_SHADE_FLAT && cfg->shading != FXL_SHADE_GOURAUD &&
         cfg->shading != FXL_SHADE_PIXEL))
        return FXL_ERR_ENUM;
    r->cfg = *cfg;
    r->pixels = pixels;
    r->depth = depth;
    r->bg565 = fxl_rgb565(cfg->background.r, cfg->background.g,
                          cfg->background.b, 0, 0, 0);
    r->bg888[0] = fxl_channel8(cfg->background.r);
    r->bg888[1] = fxl_channel8(cfg->background.g);
    r->bg888[2] = fxl_channel8(cfg->background.b);
    return FXL_OK;
}

/* An object with its derived per-frame matrix. */
typedef struct {
    const fxl_raster_object *o;
    fxl_mat4 normal;
} obj_ctx;

static uint16_t col16(fxl_fixed c)
{
    return (uint16_t)(c < 0 ? 0 : c > 65535 ? 65535 : c);
}

/* Two 16-bit values in one int32 without an implementation-defined
 * conversion: (hi - 32768) 2^16 + lo is in [-2^31, 2^31 - 1], and its two's
 * complement bits are hi ^ 0x8000 : lo. */
static fxl_fixed pack16(uint16_t lo, uint16_t hi)
{
    return ((int32_t)hi - 32768) * 65536 + (int32_t)lo;
}

static void unpack16(fxl_fixed v, uint16_t *lo, uint16_t *hi)
{
    *lo = (uint16_t)((uint32_t)v & 0xffffu);
    *hi = (uint16_t)(((uint32_t)v >> 16) ^ 0x8000u);
}

/* Eye position and clip position of mesh vertex i: the vertex pass's, and
 * recomputed (the same bits) where the work array does not keep it. */
static void eye_clip(const fxl_raster *r, const obj_ctx *oc, uint32_t i,
                     fxl_vec3 *eye, fxl_fixed clip[4])
{
    fxl_vec4 e4, c4;

    fxl_mat4_apply_point(&oc->o->modelview, &oc->o->mesh->positions[i], eye);
    e4.x = eye->x;
    e4.y = eye->y;
    e4.z = eye->z;
    e4.w = FXL_ONE;
    fxl_mat4_apply(&r->cfg.projection, &e4, &c4);
    clip[0] = c4.x;
    clip[1] = c4.y;
    clip[2] = c4.z;
    clip[3] = c4.w;
}

/* Gouraud with separate specular: each vertex's primary and secondary
 * colours, kept apart (GL interpolates them apart and adds them per
 * fragment). col[0] and col[1] get the front primary and secondary colour;
 * with separate4 the back ones go to clip[0..2] (after the outcode and the
 * projection are done with them), batches of 4 so that the four colour
 * sets fit the vertex pass's two arrays. */
static void shade_separate(const fxl_tri_ctx *c, const fxl_program *prog,
                           fxl_raster_vertex *wk, uint32_t n,
                           const fxl_vec3 *pos, const fxl_vec3 *nrm,
                           const fxl_color *vc, fxl_color *front,
                           fxl_color *back)
{
    uint32_t j0, j, h = c->separate4 ? SHADE_BATCH / 2 : SHADE_BATCH;

    for (j0 = 0; j0 < n; j0 += h) {
        uint32_t k = n - j0 < h ? n - j0 : h;
        if (c->separate4)
            fxli_shade_batch_separate(prog, k, pos + j0, nrm + j0,
                                     vc ? vc + j0 : 0, front, front + h, back,
                                     back + h);
        else
            fxli_shade_batch_separate(prog, k, pos + j0, nrm + j0,
                                     vc ? vc + j0 : 0, front, back, 0, 0);
        for (j = 0; j < k; j++) {
            fxl_raster_vertex *v = &wk[j0 + j];
            const fxl_color *fs = c->separate4 ? &front[h + j] : &back[j];
            v->col[0][0] = col16(front[j].r);
            v->col[0][1] = col16(front[j].g);
            v->col[0][2] = col16(front[j].b);
            v->col[1][0] = col16(fs->r);
            v->col[1][1] = col16(fs->g);
            v->col[1][2] = col16(fs->b);
            if (c->separate4) {
                const fxl_color *bp = &back[j], *bs = &back[h + j];
                v->clip[0] = pack16(col16(bp->r), col16(bp->g));
                v->clip[1] = pack16(col16(bp->b), col16(bs->r));
                v->clip[2] = pack16(col16(bs->g), col16(bs->b));
            }
        }
    }
}

static void vertex_pass(const fxl_tri_ctx *c, const fxl_program *prog,
                        const obj_ctx *oc)
{
    const fxl_raster *r = c->r;
    const fxl_mesh *m = oc->o->mesh;
    fxl_raster_vertex *wk = oc->o->work;
    int gouraud = r->cfg.shading == FXL_SHADE_GOURAUD;
    uint32_t i, j;

    /* a batch at a time: every vertex transformed, classified and
     * projected, and with Gouraud lit (fxl_shade_batch) from the same eye
     * positions */
    for (i = 0; i < m->vertex_count; i += SHADE_BATCH) {
        fxl_vec3 pos[SHADE_BATCH], nrm[SHADE_BATCH];
        fxl_color front[SHADE_BATCH], back[SHADE_BATCH];
        uint32_t n = m->vertex_count - i < SHADE_BATCH ? m->vertex_count - i
                                                       : SHADE_BATCH;
        for (j = 0; j < n; j++) {
            fxl_raster_vertex *v = &wk[i + j];
            int32_t x, y, z;

            eye_clip(r, oc, i + j, &pos[j], v->clip);
            v->out = (uint8_t)fxli_clip_outcode(v->clip);
            v->pad = 0;
            v->sx = v->sy = 0;
            v->sz = 0;
            if (v->out == 0) {
                fxli_project(r, v->clip, &x, &y, &z);
                v->sx = x;
                v->sy = y;
                v->sz = (uint16_t)z;
            }
            if (gouraud)
                fxl_mat4_apply_point(&oc->normal, &m->normals[i + j], &nrm[j]);
        }
        if (!gouraud)
            continue;
        if (c->separate) {
            shade_separate(c, prog, &wk[i], n, pos, nrm,
                           m->colors ? &m->colors[i] : 0, front, back);
            continue;
        }
        fxl_shade_batch(prog, n, pos, nrm, m->colors ? &m->colors[i] : 0,
                        front, back);
        for (j = 0; j < n; j++) {
            fxl_raster_vertex *v = &wk[i + j];
            v->col[0][0] = col16(front[j].r);
            v->col[0][1] = col16(front[j].g);
            v->col[0][2] = col16(front[j].b);
            v->col[1][0] = col16(back[j].r);
            v->col[1][1] = col16(back[j].g);
            v->col[1][2] = col16(back[j].b);
        }
    }
}

static int64_t abs64(int64_t v)
{
    return v < 0 ? -v : v;
}

/* Shifts the three int64 values right until each is below 2^lim. */
static void fit3(int64_t v[3], int lim)
{
    int64_t mx = abs64(v[0]);

    if (abs64(v[1]) > mx)
        mx = abs64(v[1]);
    if (abs64(v[2]) > mx)
        mx = abs64(v[2]);
    while (mx >= ((int64_t)1 << lim)) {
        mx >>= 1;
        v[0] >>= 1;
        v[1] >>= 1;
        v[2] >>= 1;
    }
}

/* Flat shading: the triangle lit once at its centroid with its geometric
 * normal, turned to agree with the sum of its vertex normals (so a mesh
 * wound the other way round is still lit on the side its normals say). */
static void flat_colors(const fxl_tri_ctx *c, const obj_ctx *oc,
                        const uint32_t idx[3], fxl_color out[2])
{
    const fxl_mesh *m = oc->o->mesh;
    fxl_vec3 p[3], n[3], cen, fn;
    fxl_color vc;
    int64_t e1[3], e2[3], cr[3], ns[3], dot;
    int k;

    for (k = 0; k < 3; k++) {
        fxl_mat4_apply_point(&oc->o->modelview, &m->positions[idx[k]], &p[k]);
        fxl_mat4_apply_point(&oc->normal, &m->normals[idx[k]], &n[k]);
    }
    e1[0] = (int64_t)p[1].x - p[0].x;
    e1[1] = (int64_t)p[1].y - p[0].y;
    e1[2] = (int64_t)p[1].z - p[0].z;
    e2[0] = (int64_t)p[2].x - p[0].x;
    e2[1] = (int64_t)p[2].y - p[0].y;
    e2[2] = (int64_t)p[2].z - p[0].z;
    fit3(e1, 30);
    fit3(e2, 30);
    cr[0] = e1[1] * e2[2] - e1[2] * e2[1];
    cr[1] = e1[2] * e2[0] - e1[0] * e2[2];
    cr[2] = e1[0] * e2[1] - e1[1] * e2[0];
    ns[0] = (int64_t)n[0].x + n[1].x + n[2].x;
    ns[1] = (int64_t)n[0].y + n[1].y + n[2].y;
    ns[2] = (int64_t)n[0].z + n[1].z + n[2].z;
    fit3(cr, 30);
    if (cr[0] == 0 && cr[1] == 0 && cr[2] == 0) {
        /* degenerate in eye space: the vertex normals' mean */
        cr[0] = ns[0];
        cr[1] = ns[1];
        cr[2] = ns[2];
        fit3(cr, 30);
    }
    fit3(ns, 30);
    dot = cr[0] * ns[0] + cr[1] * ns[1] + cr[2] * ns[2];
    if (dot < 0) {
        cr[0] = -cr[0];
        cr[1] = -cr[1];
        cr[2] = -cr[2];
    }
    fn.x = (fxl_fixed)cr[0];
    fn.y = (fxl_fixed)cr[1];
    fn.z = (fxl_fixed)cr[2];
    cen.x = (fxl_fixed)(((int64_t)p[0].x + p[1].x + p[2].x) / 3);
    cen.y = (fxl_fixed)(((int64_t)p[0].y + p[1].y + p[2].y) / 3);
    cen.z = (fxl_fixed)(((int64_t)p[0].z + p[1].z + p[2].z) / 3);
    if (m->colors) {
        const fxl_color *a = &m->colors[idx[0]], *b = &m->colors[idx[1]],
                        *d = &m->colors[idx[2]];
        vc.r = (fxl_fixed)(((int64_t)a->r + b->r + d->r) / 3);
        vc.g = (fxl_fixed)(((int64_t)a->g + b->g + d->g) / 3);
        vc.b = (fxl_fixed)(((int64_t)a->b + b->b + d->b) / 3);
        vc.a = (fxl_fixed)(((int64_t)a->a + b->a + d->a) / 3);
    }
    fxl_shade(c->prog, &cen, &fn, m->colors ? &vc : 0, &out[0], &out[1]);
}

/* The Gouraud colours of work vertex w for face `back` with separate4:
 * primary rgb, secondary rgb. */
static void separate4_colors(const fxl_raster_vertex *w, int back,
                             int32_t v[6])
{
    int k;

    if (!back) {
        for (k = 0; k < 3; k++) {
            v[k] = w->col[0][k];
            v[3 + k] = w->col[1][k];
        }
    } else {
        uint16_t u[6];
        for (k = 0; k < 3; k++)
            unpack16(w->clip[k], &u[2 * k], &u[2 * k + 1]);
        for (k = 0; k < 6; k++)
            v[k] = u[k];
    }
}

/* The clip vertex of mesh vertex i with the shading mode's varyings (with
 * separate4: face `back`'s colours). */
static void make_cvert(const fxl_tri_ctx *c, const obj_ctx *oc, uint32_t i,
                       int back, fxl_cvert *cv)
{
    const fxl_raster *r = c->r;
    const fxl_mesh *m = oc->o->mesh;
    const fxl_raster_vertex *w = &oc->o->work[i];
    int k;

    for (k = 0; k < FXL_RV_MAX; k++)
        cv->v[k] = 0;
    if (c->separate4) {
        fxl_vec3 e;
        eye_clip(r, oc, i, &e, cv->clip);
        separate4_colors(w, back, cv->v);
        return;
    }
    for (k = 0; k < 4; k++)
        cv->clip[k] = w->clip[k];
    if (r->cfg.shading == FXL_SHADE_GOURAUD) {
        for (k = 0; k < 3; k++) {
            cv->v[k] = w->col[0][k];
            cv->v[3 + k] = w->col[1][k];
        }
    } else if (r->cfg.shading == FXL_SHADE_PIXEL) {
        fxl_vec3 p, n;
        fxl_mat4_apply_point(&oc->o->modelview, &m->positions[i], &p);
        fxl_mat4_apply_point(&oc->normal, &m->normals[i], &n);
        cv->v[0] = p.x;
        cv->v[1] = p.y;
        cv->v[2] = p.z;
        cv->v[3] = n.x;
        cv->v[4] = n.y;
        cv->v[5] = n.z;
        if (m->colors) {
            cv->v[6] = m->colors[i].r;
            cv->v[7] = m->colors[i].g;
            cv->v[8] = m->colors[i].b;
        }
    }
}

static void to_svert(const fxl_raster *r, const fxl_cvert *cv, int nv,
                     fxl_svert *sv)
{
    int k;

    fxli_project(r, cv->clip, &sv->x, &sv->y, &sv->z);
    sv->w = cv->clip[3];
    for (k = 0; k < nv; k++)
        sv->v[k] = cv->v[k];
}

/* Whether the projected (unclipped) triangle a b c faces the viewer with a
 * nonzero area: the test fxli_raster_triangle culls with. */
static int front(const fxl_raster_vertex *a, const fxl_raster_vertex *b,
                 const fxl_raster_vertex *c)
{
    int64_t area = ((int64_t)b->sx - a->sx) * ((int64_t)c->sy - a->sy) -
                   ((int64_t)b->sy - a->sy) * ((int64_t)c->sx - a->sx);

    return area < 0;
}

/* Whether the projected convex polygon s[0..n-1] faces away (its doubled
 * area, a sum of products below 2^39 each, is positive: y grows downwards,
 * see fxli_raster_triangle). */
static int polygon_back(const fxl_svert *s, int n)
{
    int64_t area = 0;
    int k;

    for (k = 1; k + 1 < n; k++)
        area += ((int64_t)s[k].x - s[0].x) * ((int64_t)s[k + 1].y - s[0].y) -
                ((int64_t)s[k].y - s[0].y) * ((int64_t)s[k + 1].x - s[0].x);
    return area > 0;
}

/* A triangle that survived the band loop's trivial rejection: clipped if
 * needed, coloured, rasterised. */
static void draw_triangle(fxl_tri_ctx *c, const obj_ctx *oc,
                          const uint32_t idx[3], unsigned o0, unsigned o1,
                          unsigned o2)
{
    const fxl_raster *r = c->r;
    const fxl_raster_vertex *w = oc->o->work;
    fxl_cvert poly[3 + FXL_CLIP_PLANES], tmp[3 + FXL_CLIP_PLANES];
    fxl_svert s[3 + FXL_CLIP_PLANES];
    int k, n;

    if (r->cfg.shading == FXL_SHADE_FLAT)
        flat_colors(c, oc, idx, c->flat);
    if ((o0 | o1 | o2) == 0) {
        /* not clipped: the cached screen positions; the varyings straight
         * from the work array (Gouraud) or make_cvert (per pixel) */
        for (k = 0; k < 3; k++) {
            const fxl_raster_vertex *v = &w[idx[k]];
            int j;
            s[k].x = v->sx;
            s[k].y = v->sy;
            s[k].z = v->sz;
            s[k].w = v->clip[3];
            if (c->separate4) {
                separate4_colors(v, !front(&w[idx[0]], &w[idx[1]], &w[idx[2]]),
                                 s[k].v);
            } else if (r->cfg.shading == FXL_SHADE_GOURAUD) {
                for (j = 0; j < 3; j++) {
                    s[k].v[j] = v->col[0][j];
                    s[k].v[3 + j] = v->col[1][j];
                }
            } else if (r->cfg.shading == FXL_SHADE_PIXEL) {
                make_cvert(c, oc, idx[k], 0, &poly[k]);
                for (j = 0; j < c->nv; j++)
                    s[k].v[j] = poly[k].v[j];
            }
        }
        fxli_raster_triangle(c, &s[0], &s[1], &s[2]);
        return;
    }
    for (k = 0; k < 3; k++)
        make_cvert(c, oc, idx[k], 0, &poly[k]);
    n = fxli_clip_polygon(poly, 3, o0 | o1 | o2, c->nv, tmp);
    for (k = 0; k < n; k++)
        to_svert(r, &poly[k], c->nv, &s[k]);
    if (c->separate4 && n >= 3 && polygon_back(s, n)) {
        /* back-facing: the same clip with the back colours (the same
         * geometry, so the same points) */
        for (k = 0; k < 3; k++)
            make_cvert(c, oc, idx[k], 1, &poly[k]);
        n = fxli_clip_polygon(poly, 3, o0 | o1 | o2, c->nv, tmp);
        for (k = 0; k < n; k++)
            to_svert(r, &poly[k], c->nv, &s[k]);
    }
    /* a convex polygon as a fan; facing is the same for every piece */
    for (k = 1; k + 1 < n; k++)
        fxli_raster_triangle(c, &s[0], &s[k], &s[k + 1]);
}

int fxl_raster_draw(const fxl_raster *r, const fxl_program *prog,
                    const fxl_raster_object *objects, size_t count,
                    fxl_flush_fn flush, void *user)
{
    fxl_tri_ctx c;
    size_t o, total, run, g;
    int y0, k;
    int16_t rlo[TRI_CHUNKS], rhi[TRI_CHUNKS];

    if (r == 0 || prog == 0 || flush == 0 || (objects == 0 && count > 0))
        return FXL_ERR_NULL;
    for (o = 0; o < count; o++) {
        const fxl_mesh *m = objects[o].mesh;
        uint32_t i;
        if (m == 0 || objects[o].work == 0 || m->positions == 0 ||
            m->normals == 0 || (m->indices == 0 && m->triangle_count > 0))
            return FXL_ERR_NULL;
        if (m->vertex_count < 1 || m->vertex_count > 65536u)
            return FXL_ERR_RANGE;
        for (i = 0; i < 3 * m->triangle_count; i++)
            if (m->indices[i] >= m->vertex_count)
                return FXL_ERR_RANGE;
    }
    /* fxl_shade* would refuse it and leave the colours unwritten */
    if (!fxli_program_ok(prog))
        return FXL_ERR_PROGRAM;

    c.r = r;
    c.prog = prog;
    c.nv = r->cfg.shading == FXL_SHADE_GOURAUD ? 6
           : r->cfg.shading == FXL_SHADE_PIXEL ? 9
                                               : 0;
    c.separate = r->cfg.shading == FXL_SHADE_GOURAUD &&
                 (prog->flags & FXL_PG_SEPARATE) != 0;
    c.separate4 = c.separate && (prog->flags & FXL_PG_TWO_SIDE) != 0 &&
                  !r->cfg.cull;
    for (o = 0; o < count; o++) {
        obj_ctx oc;
        oc.o = &objects[o];
        fxl_mat4_normal_matrix(&objects[o].modelview, &oc.normal);
        vertex_pass(&c, prog, &oc);
    }

    /* the runs' row ranges (empty: lo > hi; a clipped triangle: every row) */
    total = 0;
    for (o = 0; o < count; o++)
        total += objects[o].mesh->triangle_count;
    run = total / TRI_CHUNKS + 1;
    for (k = 0; k < TRI_CHUNKS; k++) {
        rlo[k] = INT16_MAX;
        rhi[k] = INT16_MIN;
    }
    g = 0;
    for (o = 0; o < count; o++) {
        const fxl_mesh *m = objects[o].mesh;
        const uint16_t *ix = m->indices;
        const fxl_raster_vertex *w = objects[o].work;
        uint32_t t;

        for (t = 0; t < m->triangle_count; t++, ix += 3, g++) {
            const fxl_raster_vertex *va = &w[ix[0]], *vb = &w[ix[1]],
                                    *vc = &w[ix[2]];
            unsigned o0 = va->out, o1 = vb->out, o2 = vc->out;
            size_t q = g / run;
            int32_t ya = va->sy, yb = vb->sy, yc = vc->sy, mn, mx;

            if (o0 & o1 & o2)
                continue;
            if ((o0 | o1 | o2) != 0) {
                rlo[q] = INT16_MIN;
                rhi[q] = INT16_MAX;
                continue;
            }
            if (r->cfg.cull && !front(va, vb, vc))
                continue;
            mn = ya < yb ? ya : yb;
            mn = mn < yc ? mn : yc;
            mx = ya > yb ? ya : yb;
            mx = mx > yc ? mx : yc;
            /* 16 lo <= mn, 16 hi >= mx */
            if ((mn >> 4) < rlo[q])
                rlo[q] = (int16_t)(mn >> 4);
            if ((mx >> 4) + 1 > rhi[q])
                rhi[q] = (int16_t)((mx >> 4) + 1);
        }
    }

    for (y0 = 0; y0 < r->cfg.height; y0 += r->cfg.band_height) {
        int y1 = y0 + r->cfg.band_height - 1, rc;
        /* rows of the band's first and last pixel centres, 1/16 pixel */
        int32_t top = 16 * (int32_t)y0 + 8, bot;

        if (y1 > r->cfg.height - 1)
            y1 = r->cfg.height - 1;
        bot = 16 * (int32_t)y1 + 8;
        c.y0 = y0;
        c.y1 = y1;
        fxli_clear_band(r, y0, y1);
        g = 0;
        for (o = 0; o < count; o++) {
            const fxl_mesh *m = objects[o].mesh;
            obj_ctx oc;
            uint32_t t;
            const uint16_t *ix = m->indices;
            const fxl_raster_vertex *w = objects[o].work;

            oc.o = &objects[o];
            fxl_mat4_normal_matrix(&objects[o].modelview, &oc.normal);
            c.has_vcolor = m->colors != 0;
            for (t = 0; t < m->triangle_count; t++, ix += 3, g++) {
                const fxl_raster_vertex *va, *vb, *vc;
                unsigned o0, o1, o2;
                uint32_t idx[3];

                if (g % run == 0) {
                    size_t q = g / run;
                    if (16 * (int32_t)rlo[q] > bot ||
                        16 * (int32_t)rhi[q] < top) {
                        /* the run misses the band: to its end (or the
                         * object's) */
                        size_t skip = run - 1;
                        if (skip > (size_t)(m->triangle_count - 1 - t))
                            skip = m->triangle_count - 1 - t;
                        t += (uint32_t)skip;
                        ix += 3 * skip;
                        g += skip;
                        continue;
                    }
                }
                va = &w[ix[0]];
                vb = &w[ix[1]];
                vc = &w[ix[2]];
                o0 = va->out;
                o1 = vb->out;
                o2 = vc->out;
                if (o0 & o1 & o2)
                    continue; /* all outside one plane */
                if ((o0 | o1 | o2) == 0) {
                    /* not clipped: reject a triangle outside the band or
                     * culled cheaply */
                    int32_t ya = va->sy, yb = vb->sy, yc = vc->sy;
                    if ((ya < top && yb < top && yc < top) ||
                        (ya > bot && yb > bot && yc > bot))
                        continue;
                    if (r->cfg.cull && !front(va, vb, vc))
                        continue;
                }
                idx[0] = ix[0];
                idx[1] = ix[1];
                idx[2] = ix[2];
                draw_triangle(&c, &oc, idx, o0, o1, o2);
            }
        }
        rc = flush(user, 0, y0, r->cfg.width - 1, y1, r->pixels);
        if (rc != 0)
            return rc;
    }
    return 0;
}
