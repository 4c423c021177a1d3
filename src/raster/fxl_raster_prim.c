/*
 * fxl_raster_prim.c - one triangle of a mesh in one band: its vertices
 * gathered from the work array (or clipped in clip space), its flat colour,
 * its facing, and the projected pieces handed to fxli_raster_triangle.
 */
#include "fxl_raster_internal.h"

int fxli_front_wide(int32_t p, int32_t q, int32_t r, int32_t s)
{
    return fxli_area2(p, q, r, s) < 0;
}

/* Shifts the three int64 values right until each is below 2^lim. */
static void fit3(int64_t v[3], int lim)
{
    int64_t mx = fxli_abs64(v[0]);

    if (fxli_abs64(v[1]) > mx)
        mx = fxli_abs64(v[1]);
    if (fxli_abs64(v[2]) > mx)
        mx = fxli_abs64(v[2]);
    while (mx >= ((int64_t)1 << lim)) {
        mx >>= 1;
        v[0] >>= 1;
        v[1] >>= 1;
        v[2] >>= 1;
    }
}

/* The geometric normal of the eye-space triangle p (below 2^30 each),
 * turned to agree with the sum of the vertex normals n; the normals' mean
 * where the triangle is degenerate in eye space. */
static void face_normal(const fxl_vec3 p[3], const fxl_vec3 n[3],
                        fxl_vec3 *fn)
{
    int64_t e1[3], e2[3], cr[3], ns[3], dot;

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
        cr[0] = ns[0];
        cr[1] = ns[1];
        cr[2] = ns[2];
        fit3(cr, 30);
    }
    fit3(ns, 30);
    dot = cr[0] * ns[0] + cr[1] * ns[1] + cr[2] * ns[2];
    fn->x = (fxl_fixed)(dot < 0 ? -cr[0] : cr[0]);
    fn->y = (fxl_fixed)(dot < 0 ? -cr[1] : cr[1]);
    fn->z = (fxl_fixed)(dot < 0 ? -cr[2] : cr[2]);
}

/* Flat shading: the triangle lit once at its centroid with its geometric
 * normal, turned to agree with the sum of its vertex normals (so a mesh
 * wound the other way round is still lit on the side its normals say). */
static void flat_colors(const fxl_tri_ctx *c, const fxl_raster_object *o,
                        const uint32_t idx[3],
                        const fxl_raster_vertex *const wv[3],
                        fxl_color out[2])
{
    const fxl_mesh *m = o->mesh;
    fxl_vec3 p[3], n[3], cen, fn;
    fxl_color vc;
    int k;

    for (k = 0; k < 3; k++) {
        fxl_mat4_apply_point(&o->modelview, &m->positions[idx[k]], &p[k]);
        fxli_work_normal(wv[k], &n[k]);
    }
    face_normal(p, n, &fn);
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
        /* separate4 objects are drawn band-style: w is a fxli_bvert's
         * first member */
        const fxli_bvert *b = (const fxli_bvert *)(const void *)w;
        for (k = 0; k < 3; k++) {
            v[k] = b->back[0][k];
            v[3 + k] = b->back[1][k];
        }
    }
}

/* Per-pixel shading's varyings of mesh vertex i (work record w): eye
 * position, eye normal, vertex colour. */
static void pixel_varyings(const fxl_raster_object *o, uint32_t i,
                           const fxl_raster_vertex *w, int32_t v[FXL_RV_MAX])
{
    const fxl_mesh *m = o->mesh;
    fxl_vec3 p, n;

    fxl_mat4_apply_point(&o->modelview, &m->positions[i], &p);
    fxli_work_normal(w, &n);
    v[0] = p.x;
    v[1] = p.y;
    v[2] = p.z;
    v[3] = n.x;
    v[4] = n.y;
    v[5] = n.z;
    if (m->colors) {
        v[6] = m->colors[i].r;
        v[7] = m->colors[i].g;
        v[8] = m->colors[i].b;
    }
}

/* The clip vertex of mesh vertex i (work record w) with the shading mode's
 * varyings (with separate4: face `back`'s colours). */
static void make_cvert(const fxl_tri_ctx *c, const fxl_raster_object *o,
                       uint32_t i, const fxl_raster_vertex *w, int back,
                       fxl_cvert *cv)
{
    const fxl_raster *r = c->r;
    fxl_vec3 e;
    int k;

    for (k = 0; k < FXL_RV_MAX; k++)
        cv->v[k] = 0;
    /* the work record keeps no clip position: transformed again, the
     * vertex pass's bits */
    fxli_eye_clip(r, o, i, &e, cv->clip);
    if (c->separate4) {
        separate4_colors(w, back, cv->v);
        return;
    }
    if (r->cfg.shading == FXL_SHADE_GOURAUD) {
        for (k = 0; k < 3; k++) {
            cv->v[k] = w->col[0][k];
            cv->v[3 + k] = w->col[1][k];
        }
    } else if (r->cfg.shading == FXL_SHADE_PIXEL) {
        pixel_varyings(o, i, w, cv->v);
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

/* A triangle inside every clip plane: the cached screen positions; the
 * varyings straight from the work array (Gouraud) or pixel_varyings.
 * Returns fxli_raster_triangle's FXLI_CARRY_* bits. */
static int draw_unclipped(const fxl_tri_ctx *c, const fxl_raster_object *o,
                           const uint32_t idx[3],
                           const fxl_raster_vertex *const wv[3])
{
    fxl_svert s[3];
    int k, j;

    if (!c->separate4 && !c->separate &&
        c->r->cfg.shading == FXL_SHADE_GOURAUD) {
        /* the common case: the positions, the colours read from the
         * work records themselves (fxli_raster_work) */
        for (k = 0; k < 3; k++) {
            const fxl_raster_vertex *v = wv[k];
            s[k].x = v->sx;
            s[k].y = v->sy;
            s[k].z = v->sz;
            s[k].w = v->w;
        }
        return fxli_raster_work(c, s, wv);
    }
    for (k = 0; k < 3; k++) {
        const fxl_raster_vertex *v = wv[k];
        s[k].x = v->sx;
        s[k].y = v->sy;
        s[k].z = v->sz;
        s[k].w = v->w;
        if (c->separate4) {
            separate4_colors(v, !fxli_front(wv[0], wv[1], wv[2]), s[k].v);
        } else if (c->r->cfg.shading == FXL_SHADE_GOURAUD) {
            for (j = 0; j < 3; j++) {
                s[k].v[j] = v->col[0][j];
                s[k].v[3 + j] = v->col[1][j];
            }
        } else if (c->r->cfg.shading == FXL_SHADE_PIXEL) {
            int32_t pv[FXL_RV_MAX];
            for (j = 0; j < FXL_RV_MAX; j++)
                pv[j] = 0;
            pixel_varyings(o, idx[k], v, pv);
            for (j = 0; j < c->nv; j++)
                s[k].v[j] = pv[j];
        }
    }
    return fxli_raster_triangle(c, &s[0], &s[1], &s[2]);
}

/* The triangle clipped against `planes` and projected into s (face `back`'s
 * colours with separate4); returns the polygon's vertex count. */
static int clip_project(const fxl_tri_ctx *c, const fxl_raster_object *o,
                        const uint32_t idx[3],
                        const fxl_raster_vertex *const wv[3], unsigned planes,
                        int back, fxl_svert s[3 + FXL_CLIP_PLANES])
{
    fxl_cvert poly[3 + FXL_CLIP_PLANES], tmp[3 + FXL_CLIP_PLANES];
    int k, n;

    for (k = 0; k < 3; k++)
        make_cvert(c, o, idx[k], wv[k], back, &poly[k]);
    n = fxli_clip_polygon(poly, 3, planes, c->nv, tmp);
    for (k = 0; k < n; k++)
        to_svert(c->r, &poly[k], c->nv, &s[k]);
    return n;
}

/* The carry's slot k. */
static uint16_t *carry_slot(const fxl_tri_ctx *c, uint32_t k)
{
    return c->carry + FXLI_CARRY_HALVES *
                          (k >= c->carry_cap ? k - c->carry_cap : k);
}

/* The carry of an unclipped Gouraud triangle (frame number c->g) when
 * the head slot's number is at most c->g (c->carry_next): the slot kept
 * for it by the band before, taken off the ring, or 0; c->carry_next
 * updated. The slots in from the band before are ascending, as the band
 * draws, so the triangle looks at the first one only: one of a smaller
 * number was not drawn in this band (never: the bands' tests agree;
 * dropped all the same), one of a larger number comes later. */
static FXLI_ALWAYS_INLINE const uint16_t *carry_take(fxl_tri_ctx *c)
{
    uint32_t h = c->carry_head, g = c->g;
    const uint16_t *slot = carry_slot(c, h), *got = 0;

    while (*slot < g) {
        h = h + 1 == c->carry_cap ? 0 : h + 1;
        c->carry_count--;
        if (--c->carry_in == 0)
            break;
        slot = carry_slot(c, h);
    }
    if (c->carry_in > 0 && *slot == g) {
        got = slot;
        h = h + 1 == c->carry_cap ? 0 : h + 1;
        c->carry_in--;
        c->carry_count--;
    }
    c->carry_head = h;
    c->carry_next = c->carry_in > 0 ? *carry_slot(c, h) : 0xffffffffu;
    return got;
}

/* After the triangle (more: fxli_raster_triangle's or fxli_raster_carried's
 * bits; slot its carry in, or 0: set up in full): kept for the next band
 * in the ring's tail, and an unbounded ring's count of slots. */
static FXLI_ALWAYS_INLINE void carry_keep(fxl_tri_ctx *c, const uint16_t *slot,
                                     int more)
{
    if (more & FXLI_CARRY_KEPT) {
        c->carry_count++; /* fxli_raster_triangle wrote the slot */
    } else if (slot != 0 && (more & FXLI_CARRY_ON)) {
        /* on to the next band: into the tail (free: the slot just taken
         * off the ring; the copy may be onto itself) */
        uint16_t *dst = carry_slot(c, c->carry_head + c->carry_count);
        int k;
        for (k = 0; k < FXLI_CARRY_HALVES; k++)
            dst[k] = slot[k];
        c->carry_count++;
    }
    /* the slots an unbounded ring would hold: this one's from the band
     * before freed, one for the next band taken */
    if (more & FXLI_CARRY_FROM)
        c->carry_live -= c->carry_live > 0;
    if (more & FXLI_CARRY_ON) {
        c->carry_band++;
        if (++c->carry_live > c->carry_peak)
            c->carry_peak = c->carry_live;
    }
}

void fxli_draw_triangle(fxl_tri_ctx *c, const fxl_raster_object *o,
                        const uint32_t idx[3],
                        const fxl_raster_vertex *const wv[3],
                        unsigned planes)
{
    fxl_svert s[3 + FXL_CLIP_PLANES];
    int k, n;

    if (c->r->cfg.shading == FXL_SHADE_FLAT)
        flat_colors(c, o, idx, wv, c->flat);
    if (planes == 0) {
        /* with the carry (fxl_raster.c): from the slot the band before
         * kept, or set up in full (and kept in a free slot when it takes
         * the plane and goes on into the next band) */
        /* each behind one test: most triangles read no slot and keep
         * nothing (as calls, the Cortex-M4 and M0+ frames took 29 k
         * and 30 k cycles more; inlined without the tests, 18 k each) */
        const uint16_t *slot = c->g >= c->carry_next ? carry_take(c) : 0;
        int more = slot != 0 ? fxli_raster_carried(c, wv, slot)
                             : draw_unclipped(c, o, idx, wv);
        if (more != 0 && c->carry_on)
            carry_keep(c, slot, more);
        return;
    }
    n = clip_project(c, o, idx, wv, planes, 0, s);
    /* back-facing with separate4: the same clip with the back colours (the
     * same geometry, so the same points) */
    if (c->separate4 && n >= 3 && polygon_back(s, n))
        n = clip_project(c, o, idx, wv, planes, 1, s);
    /* a convex polygon as a fan; facing is the same for every piece */
    for (k = 1; k + 1 < n; k++)
        fxli_raster_triangle(c, &s[0], &s[k], &s[k + 1]);
}
