/*
 * test_lazy_light.c - FXL_VERTICES_FRAME lights only the vertices of the
 * triangles a band can draw (fxl_raster.c marks them while it bins the
 * triangles, fxli_vertex_light lights them; fxl_raster_vertex.c).
 *
 * After a frame each work record says whether it was lit: pad 1 lit, pad
 * 0 not (fxl_raster_internal.h: until a record is lit its colours keep
 * the vertex's eye position, fxli_work_eye). The tests read the records
 * (an internal layout, as this is a test of the library's insides) and
 * check, for every vertex, against what the test works out on its own:
 *   - the set of lit records is exactly the vertices of the triangles a
 *     band can draw (not all outside one clip plane; with cull, facing
 *     the viewer or crossing a plane), found from the records' outcodes
 *     and screen positions with the test's own orientation test;
 *   - a lit record's colours are fxl_shade()'s at fxl_mat4_apply_point()'s
 *     eye position and normal (Gouraud), or its eye normal (flat and
 *     per-pixel shading), bit for bit; an unlit one still holds its eye
 *     position (so it was not lit: lighting writes the colours);
 *   - the pixels equal FXL_VERTICES_BAND's (each triangle lights its own
 *     vertices there, fxli_tri_shade_band: another path to the same bits).
 * Frames: a front triangle whose three vertices are all shared with culled
 * triangles, a vertex only culled triangles use, a triangle outside the
 * left plane, a triangle crossing the near plane (its vertex behind the
 * eye lit: the clipped vertices take its colour), with and without bins
 * (none, too small before and after the first pass), cull on and off,
 * two-sided and separate specular, vertex colours, two objects with their
 * own programs (one drawn band-style), the torus of the bench frame, and
 * a mesh of 65,536 vertices (the largest index).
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
#include "test_view.h" /* perspective */

#define W 64
#define H 48
#define BH 16

/* ---- frames ------------------------------------------------------------ */

typedef struct {
    int w, h;
    uint8_t *rgb;
} frame;

static int collect(void *user, int x0, int y0, int x1, int y1, const void *px)
{
    frame *f = user;
    int y;

    (void)x1;
    (void)x0;
    for (y = y0; y <= y1; y++)
        memcpy(&f->rgb[3 * (size_t)y * f->w],
               (const uint8_t *)px + 3 * (size_t)(y - y0) * f->w, 3 * (size_t)f->w);
    return 0;
}

/* Bin memory for render(): none (0), all the frame can use (1), too small
 * for the starts (2: bins_build gives up before its first pass), room for
 * the starts and one entry (3: it gives up after the first pass). */
static int render_bins;

/* Renders the objects into f (allocated); returns fxl_raster_draw's value. */
static int render(const fxl_raster_config *c, const fxl_program *pg,
                  fxl_raster_object *objs, size_t n, frame *f)
{
    fxl_raster r;
    void *band = malloc(FXL_RASTER_BAND_BYTES(c->width, c->band_height, c->format));
    uint16_t *depth = malloc(FXL_RASTER_DEPTH_BYTES(c->width, c->band_height));
    size_t nb = FXL_RASTER_BANDS(c->height, c->band_height), k, tris = 0, bytes = 0;
    uint16_t *bins = NULL;
    int rc;

    assert_non_null(band);
    assert_non_null(depth);
    for (k = 0; k < n; k++)
        tris += objs[k].mesh->triangle_count;
    if (render_bins == 1)
        bytes = FXL_RASTER_BIN_BYTES(tris * nb + tris, nb);
    else if (render_bins == 2)
        bytes = 2;
    else if (render_bins == 3)
        bytes = 2 * (nb + 1) + 2;
    if (bytes > 0) {
        bins = malloc(bytes);
        assert_non_null(bins);
    }
    f->w = c->width;
    f->h = c->height;
    f->rgb = calloc((size_t)c->width * c->height, 3);
    assert_non_null(f->rgb);
    assert_int_equal(fxl_raster_init(&r, c, band, depth), FXL_OK);
    assert_int_equal(fxl_raster_set_bins(&r, bins, bytes), FXL_OK);
    rc = fxl_raster_draw(&r, pg, objs, n, collect, f);
    free(bins);
    free(band);
    free(depth);
    return rc;
}

static void config(fxl_raster_config *c, fxl_shading m, int cull)
{
    memset(c, 0, sizeof *c);
    c->width = W;
    c->height = H;
    c->band_height = BH;
    c->format = FXL_PIXEL_RGB888;
    c->shading = m;
    c->cull = cull;
    c->vertices = FXL_VERTICES_FRAME;
    perspective(&c->projection, W, H, 60, 0.5, 20);
}

/* Two programs: one light, specular; flags two_side, separate specular,
 * colour material (ambient and diffuse) as asked. */
static fxl_program program(int two_side, int separate, int cm, int red)
{
    fxl_state st;
    fxl_program pg;
    fxl_fixed pos[4] = {FXL_C(0.3), FXL_C(0.5), FXL_ONE, 0};
    fxl_fixed pos2[4] = {-FXL_C(0.5), FXL_C(0.8), FXL_ONE, FXL_ONE};
    fxl_fixed spec[4] = {FXL_C(0.5), FXL_C(0.5), FXL_C(0.5), FXL_ONE};
    fxl_fixed dif[4] = {FXL_C(0.9), FXL_C(0.15), FXL_C(0.1), FXL_ONE};
    fxl_fixed back[4] = {FXL_C(0.1), FXL_C(0.2), FXL_C(0.9), FXL_ONE};

    assert_int_equal(fxl_state_init(&st), FXL_OK);
    assert_int_equal(fxl_light_enable(&st, 0, 1), FXL_OK);
    assert_int_equal(fxl_lightv(&st, 0, FXL_POSITION, red ? pos2 : pos), FXL_OK);
    assert_int_equal(fxl_materialv(&st, FXL_FRONT, FXL_SPECULAR, spec), FXL_OK);
    assert_int_equal(fxl_materialf(&st, FXL_FRONT, FXL_SHININESS, FXL_INT(20)), FXL_OK);
    if (red)
        assert_int_equal(fxl_materialv(&st, FXL_FRONT, FXL_DIFFUSE, dif), FXL_OK);
    assert_int_equal(fxl_materialv(&st, FXL_BACK, FXL_DIFFUSE, back), FXL_OK);
    assert_int_equal(fxl_light_modeli(&st, FXL_LIGHT_MODEL_TWO_SIDE, two_side), FXL_OK);
    assert_int_equal(fxl_light_modeli(&st, FXL_LIGHT_MODEL_LOCAL_VIEWER, 1), FXL_OK);
    if (separate)
        assert_int_equal(fxl_light_modeli(&st, FXL_LIGHT_MODEL_COLOR_CONTROL,
                                          FXL_SEPARATE_SPECULAR_COLOR), FXL_OK);
    if (cm)
        assert_int_equal(fxl_color_material(&st, FXL_FRONT_AND_BACK,
                                            FXL_AMBIENT_AND_DIFFUSE), FXL_OK);
    assert_int_equal(fxl_compile(&st, &pg), FXL_OK);
    return pg;
}

/* ---- meshes made here -------------------------------------------------- */

typedef struct {
    fxl_vec3 *pos, *nrm;
    fxl_color *col;
    uint16_t *idx;
    uint32_t nv, nt, cap_v, cap_t;
} tmesh;

static fxl_fixed q16(double v)
{
    return (fxl_fixed)lround(v * 65536.0);
}

static uint32_t tm_vertex(tmesh *m, double x, double y, double z)
{
    if (m->nv == m->cap_v) {
        m->cap_v = m->cap_v ? 2 * m->cap_v : 16;
        m->pos = realloc(m->pos, m->cap_v * sizeof *m->pos);
        m->nrm = realloc(m->nrm, m->cap_v * sizeof *m->nrm);
        m->col = realloc(m->col, m->cap_v * sizeof *m->col);
        assert_non_null(m->pos);
        assert_non_null(m->nrm);
        assert_non_null(m->col);
    }
    m->pos[m->nv].x = q16(x);
    m->pos[m->nv].y = q16(y);
    m->pos[m->nv].z = q16(z);
    /* slightly tilted normals, so that vertices' colours differ */
    m->nrm[m->nv].x = q16(0.2 * x / (1.0 + fabs(x)));
    m->nrm[m->nv].y = q16(0.2 * y / (1.0 + fabs(y)));
    m->nrm[m->nv].z = q16(0.95);
    m->col[m->nv].r = (fxl_fixed)(m->nv * 977u % 65536u);
    m->col[m->nv].g = (fxl_fixed)(m->nv * 331u % 65536u);
    m->col[m->nv].b = FXL_C(0.5);
    m->col[m->nv].a = FXL_ONE;
    return m->nv++;
}

static void tm_tri(tmesh *m, uint32_t a, uint32_t b, uint32_t c)
{
    if (m->nt == m->cap_t) {
        m->cap_t = m->cap_t ? 2 * m->cap_t : 16;
        m->idx = realloc(m->idx, 3 * m->cap_t * sizeof *m->idx);
        assert_non_null(m->idx);
    }
    m->idx[3 * m->nt] = (uint16_t)a;
    m->idx[3 * m->nt + 1] = (uint16_t)b;
    m->idx[3 * m->nt + 2] = (uint16_t)c;
    m->nt++;
}

static fxl_mesh tm_fxl(const tmesh *m, int colors)
{
    fxl_mesh f;

    memset(&f, 0, sizeof f);
    f.positions = m->pos;
    f.normals = m->nrm;
    f.colors = colors ? m->col : NULL;
    f.indices = m->idx;
    f.vertex_count = m->nv;
    f.triangle_count = m->nt;
    return f;
}

static void tm_free(tmesh *m)
{
    free(m->pos);
    free(m->nrm);
    free(m->col);
    free(m->idx);
    memset(m, 0, sizeof *m);
}

/* The culling mesh, at z = -3 in front of the eye (counter-clockwise seen
 * from the eye: front): T = 0 1 2 faces the viewer, and each of its edges
 * is shared with a back-facing triangle (0 1 3, 1 2 4, 2 0 5), so every
 * vertex of T is also a culled triangle's; vertex 6 only culled triangles
 * use (3 1 6); triangle 7 8 9 faces the viewer far outside the left plane
 * (beyond the guard band). With `clipped`, a triangle 0 10 1 whose vertex
 * 10 lies behind the eye (outside the near plane, w < 0): the band clips
 * it and interpolates its new vertices from vertex 10's colours. */
static void culling_mesh(tmesh *m, int clipped)
{
    memset(m, 0, sizeof *m);
    tm_vertex(m, -1, -1, -3);   /* 0 */
    tm_vertex(m, 1, -1, -3);    /* 1 */
    tm_vertex(m, 0, 1, -3);     /* 2 */
    tm_vertex(m, 0, -2, -3);    /* 3 */
    tm_vertex(m, 1.5, 0.5, -3); /* 4 */
    tm_vertex(m, -1.5, 0.5, -3); /* 5 */
    tm_vertex(m, 0.5, -2.5, -3); /* 6 */
    tm_vertex(m, -100, 0, -3);  /* 7 */
    tm_vertex(m, -99, 0, -3);   /* 8 */
    tm_vertex(m, -100, 1, -3);  /* 9 */
    tm_tri(m, 0, 1, 2);
    tm_tri(m, 0, 1, 3);
    tm_tri(m, 1, 2, 4);
    tm_tri(m, 2, 0, 5);
    tm_tri(m, 3, 1, 6);
    tm_tri(m, 7, 8, 9);
    if (clipped) {
        tm_vertex(m, 0.2, -1.5, 1.0); /* 10, behind the eye */
        tm_tri(m, 0, 10, 1);
    }
}

/* ---- what the test expects --------------------------------------------- */

/* v's 16-bit halves as the records keep a Q16.16 vector (the low half in
 * col[0][k], the high one with its top bit flipped in col[1][k]) */
static int holds_vec(const fxl_raster_vertex *w, const fxl_vec3 *v)
{
    const fxl_fixed c[3] = {v->x, v->y, v->z};
    int k;

    for (k = 0; k < 3; k++)
        if (w->col[0][k] != ((uint32_t)c[k] & 0xffffu) ||
            w->col[1][k] != ((((uint32_t)c[k] >> 16) ^ 0x8000u) & 0xffffu))
            return 0;
    return 1;
}

static uint16_t clamp16(fxl_fixed c)
{
    return (uint16_t)(c < 0 ? 0 : c > 65535 ? 65535 : c);
}

/* Whether the last render() drew from its bins (render_both finds it). */
static int frame_binned;

/* How many of the frame's bands (BH lines each) can draw triangle t of
 * object o (cull: whether the frame culls), from its records: none when
 * all three are outside one clip plane, every band when it crosses one;
 * else none when culled (with cull: the doubled area of its screen
 * positions, y down, is negative for a triangle counter-clockwise in GL's
 * window coordinates) and otherwise the bands whose pixel-centre rows
 * (16 y + 8 in 1/16 pixel) its rows do not all miss on one side. */
static int bands_of(const fxl_raster_object *o, uint32_t t, int cull)
{
    const uint16_t *ix = &o->mesh->indices[3 * (size_t)t];
    const fxl_raster_vertex *a = &o->work[ix[0]], *b = &o->work[ix[1]],
                            *c = &o->work[ix[2]];
    int64_t area;
    int y0, n = 0;

    if (a->out & b->out & c->out)
        return 0;
    if (a->out | b->out | c->out)
        return (H + BH - 1) / BH;
    area = ((int64_t)b->sx - a->sx) * ((int64_t)c->sy - a->sy) -
           ((int64_t)b->sy - a->sy) * ((int64_t)c->sx - a->sx);
    if (cull && area >= 0)
        return 0;
    for (y0 = 0; y0 < H; y0 += BH) {
        int32_t top = 16 * y0 + 8, bot = 16 * (y0 + BH - 1 < H - 1 ? y0 + BH - 1 : H - 1) + 8;
        if (!(a->sy < top && b->sy < top && c->sy < top) &&
            !(a->sy > bot && b->sy > bot && c->sy > bot))
            n++;
    }
    return n;
}

/* Whether the frame marks triangle t of object o for lighting: drawn from
 * its bins, a triangle some band draws (bands_of); without them, every
 * triangle not all outside one plane and not culled (the bands then
 * test its rows themselves: a superset). */
static int drawable(const fxl_raster_object *o, uint32_t t, int cull)
{
    const uint16_t *ix = &o->mesh->indices[3 * (size_t)t];
    const fxl_raster_vertex *a = &o->work[ix[0]], *b = &o->work[ix[1]],
                            *c = &o->work[ix[2]];
    int64_t area;

    if (frame_binned)
        return bands_of(o, t, cull) > 0;
    if (a->out & b->out & c->out)
        return 0;
    if (a->out | b->out | c->out)
        return 1;
    area = ((int64_t)b->sx - a->sx) * ((int64_t)c->sy - a->sy) -
           ((int64_t)b->sy - a->sy) * ((int64_t)c->sx - a->sx);
    return !cull || area < 0;
}

/* Checks object o's records after a frame (program pg, separate specular
 * or not, shading m, cull); returns how many were lit. Gouraud without
 * separate specular: the lit colours are fxl_shade()'s front and back
 * colours, clamped. */
static uint32_t check_records(const fxl_raster_object *o, const fxl_program *pg,
                              int separate, fxl_shading m, int cull)
{
    const fxl_mesh *me = o->mesh;
    unsigned char *want = calloc(me->vertex_count, 1);
    fxl_mat4 nm;
    uint32_t i, t, lit = 0;

    assert_non_null(want);
    for (t = 0; t < me->triangle_count; t++)
        if (drawable(o, t, cull)) {
            want[me->indices[3 * t]] = 1;
            want[me->indices[3 * t + 1]] = 1;
            want[me->indices[3 * t + 2]] = 1;
        }
    fxl_mat4_normal_matrix(&o->modelview, &nm);
    for (i = 0; i < me->vertex_count; i++) {
        const fxl_raster_vertex *w = &o->work[i];
        fxl_vec3 eye, n;
        fxl_color f, b;
        fxl_mat4_apply_point(&o->modelview, &me->positions[i], &eye);
        fxl_mat4_apply_point(&nm, &me->normals[i], &n);
        if (w->pad != want[i]) {
            for (t = 0; t < me->triangle_count; t++) {
                const uint16_t *ix = &me->indices[3 * (size_t)t];
                int k;
                if (ix[0] != i && ix[1] != i && ix[2] != i)
                    continue;
                fprintf(stderr, "tri %u:", (unsigned)t);
                for (k = 0; k < 3; k++)
                    fprintf(stderr, " [%u out %u sx %d sy %d pad %u]", ix[k], o->work[ix[k]].out,
                            (int)o->work[ix[k]].sx, (int)o->work[ix[k]].sy, o->work[ix[k]].pad);
                fprintf(stderr, "\n");
            }
            fail_msg("vertex %u: pad %u, want %u", (unsigned)i, w->pad, want[i]);
        }
        if (!want[i]) {
            /* not lit: still its eye position */
            assert_true(holds_vec(w, &eye));
            continue;
        }
        lit++;
        if (m != FXL_SHADE_GOURAUD) {
            assert_true(holds_vec(w, &n));
            continue;
        }
        if (separate)
            continue; /* primary and secondary: the pixels check them */
        assert_int_equal(fxl_shade(pg, &eye, &n, me->colors ? &me->colors[i] : NULL,
                                   &f, &b), FXL_OK);
        if (w->col[0][0] != clamp16(f.r) || w->col[0][1] != clamp16(f.g) ||
            w->col[0][2] != clamp16(f.b) || w->col[1][0] != clamp16(b.r) ||
            w->col[1][1] != clamp16(b.g) || w->col[1][2] != clamp16(b.b))
            fail_msg("vertex %u: colours %u %u %u / %u %u %u, fxl_shade's %u %u %u / "
                     "%u %u %u", (unsigned)i, w->col[0][0], w->col[0][1], w->col[0][2],
                     w->col[1][0], w->col[1][1], w->col[1][2], clamp16(f.r),
                     clamp16(f.g), clamp16(f.b), clamp16(b.r), clamp16(b.g),
                     clamp16(b.b));
    }
    free(want);
    return lit;
}

/* Renders objs in frame mode (work arrays allocated here, pre-filled with
 * a pattern) and in band mode; the pixels must agree and not be blank.
 * Returns the frame-mode frame's lit pixels' count; the work arrays stay
 * for check_records (freed by free_work). */
static size_t render_both(fxl_raster_config *c, const fxl_program *pg,
                          fxl_raster_object *objs, size_t n, const int *band_style)
{
    frame ff, fb;
    size_t k, on = 0;

    for (k = 0; k < n; k++) {
        if (band_style != NULL && band_style[k]) {
            objs[k].work = NULL; /* drawn band-style: no work array */
            continue;
        }
        objs[k].work = malloc(objs[k].mesh->vertex_count * sizeof *objs[k].work);
        assert_non_null(objs[k].work);
        memset(objs[k].work, 0x5a, objs[k].mesh->vertex_count * sizeof *objs[k].work);
    }
    c->vertices = FXL_VERTICES_FRAME;
    assert_int_equal(render(c, pg, objs, n, &ff), 0);
    {
        /* drawn from its bins: with room for them (render_bins 1) and at
         * most 65,535 triangles and (triangle, band) pairs
         * (fxl_raster.c's bins_build; the pairs of a band-style object
         * are not counted: its mesh is small here) */
        size_t tris = 0, pairs = 0;
        uint32_t t;
        for (k = 0; k < n; k++) {
            tris += objs[k].mesh->triangle_count;
            if (objs[k].work != NULL)
                for (t = 0; t < objs[k].mesh->triangle_count; t++)
                    pairs += (size_t)bands_of(&objs[k], t, c->cull);
        }
        frame_binned = render_bins == 1 && tris <= 65535u && pairs <= 65535u;
    }
    c->vertices = FXL_VERTICES_BAND;
    assert_int_equal(render(c, pg, objs, n, &fb), 0);
    c->vertices = FXL_VERTICES_FRAME;
    assert_memory_equal(ff.rgb, fb.rgb, (size_t)c->width * c->height * 3);
    for (k = 0; k < (size_t)c->width * c->height; k++)
        on += (ff.rgb[3 * k] | ff.rgb[3 * k + 1] | ff.rgb[3 * k + 2]) != 0;
    free(ff.rgb);
    free(fb.rgb);
    assert_true(on > 0);
    return on;
}

static void free_work(fxl_raster_object *objs, size_t n)
{
    size_t k;

    for (k = 0; k < n; k++) {
        free(objs[k].work);
        objs[k].work = NULL;
    }
}

/* ---- the tests --------------------------------------------------------- */

/* The culling mesh in each shading mode, with cull on and off, with each
 * kind of bin memory, one-sided and two-sided, with and without vertex
 * colours and separate specular: exactly the drawn triangles' vertices
 * lit, with fxl_shade's colours (T's three, all shared with culled
 * triangles; not 6, nor 7..9 outside the left plane, with cull). */
static void test_culled_neighbours(void **state)
{
    static const fxl_shading modes[3] = {FXL_SHADE_GOURAUD, FXL_SHADE_FLAT, FXL_SHADE_PIXEL};
    tmesh tm;
    int mi, cull, bins, two, sep, vc;

    (void)state;
    culling_mesh(&tm, 0);
    for (mi = 0; mi < 3; mi++)
        for (cull = 0; cull < 2; cull++)
            for (bins = 0; bins < 4; bins++)
                for (two = 0; two < 2; two++)
                    for (sep = 0; sep < 2; sep++)
                        for (vc = 0; vc < 2; vc++) {
                            fxl_program pg = program(two, sep, vc, 0);
                            fxl_mesh fm = tm_fxl(&tm, vc);
                            fxl_raster_object o;
                            fxl_raster_config c;
                            uint32_t lit;
                            int bs = sep && two && !cull && mi == 0; /* separate4 */

                            memset(&o, 0, sizeof o);
                            o.mesh = &fm;
                            fxl_mat4_identity(&o.modelview);
                            config(&c, modes[mi], cull);
                            render_bins = bins;
                            render_both(&c, &pg, &o, 1, &bs);
                            if (bs)
                                continue; /* no records */
                            lit = check_records(&o, &pg, sep, modes[mi], cull);
                            /* the test's own view of the mesh: T's three
                             * lit, with cull only those; without it also
                             * the culled triangles' 3..6; never 7..9 */
                            assert_int_equal(o.work[0].pad & o.work[1].pad & o.work[2].pad, 1);
                            assert_int_equal(lit, cull ? 3 : 7);
                            free_work(&o, 1);
                        }
    render_bins = 0;
    tm_free(&tm);
}

/* A triangle crossing the near plane, its vertex 10 behind the eye and in
 * no other triangle: lit (the clipped vertices are interpolated from its
 * colours), with and without bins, cull on and off, Gouraud and the
 * others. */
static void test_clipped_lit(void **state)
{
    static const fxl_shading modes[3] = {FXL_SHADE_GOURAUD, FXL_SHADE_FLAT, FXL_SHADE_PIXEL};
    fxl_program pg = program(1, 0, 0, 0);
    tmesh tm;
    fxl_mesh fm;
    int mi, cull, bins;

    (void)state;
    culling_mesh(&tm, 1);
    fm = tm_fxl(&tm, 0);
    for (mi = 0; mi < 3; mi++)
        for (cull = 0; cull < 2; cull++)
            for (bins = 0; bins < 4; bins++) {
                fxl_raster_object o;
                fxl_raster_config c;

                memset(&o, 0, sizeof o);
                o.mesh = &fm;
                fxl_mat4_identity(&o.modelview);
                config(&c, modes[mi], cull);
                render_bins = bins;
                render_both(&c, &pg, &o, 1, NULL);
                /* vertex 10 is outside the near plane: the triangle is
                 * clipped, not culled */
                assert_true((o.work[10].out & 1u) != 0);
                assert_int_equal(o.work[10].pad, 1);
                assert_int_equal(check_records(&o, &pg, 0, modes[mi], cull), cull ? 4 : 8);
                free_work(&o, 1);
            }
    render_bins = 0;
    tm_free(&tm);
}

/* Two objects with their own programs, moved apart; with cull 0 and a
 * two-sided separate-specular program the second is drawn band-style (no
 * records) while the first is lit lazily; and the bench frame's torus
 * (48 x 24): fewer than all of its vertices lit, every lit one right. */
static void test_objects_and_torus(void **state)
{
    fxl_program pa = program(0, 0, 0, 0), pb = program(1, 0, 1, 1),
                p4 = program(1, 1, 0, 1);
    host_mesh hm;
    tmesh tm;
    fxl_mesh fm, ft;
    fxl_raster_object o[2];
    fxl_raster_config c;
    int cull, bins;
    uint32_t lit;

    (void)state;
    culling_mesh(&tm, 1);
    fm = tm_fxl(&tm, 1);
    for (cull = 0; cull < 2; cull++)
        for (bins = 0; bins < 4; bins++) {
            int k, bs[2] = {0, 0};
            for (k = 0; k < 3; k++) {
                memset(o, 0, sizeof o);
                o[0].mesh = o[1].mesh = &fm;
                fxl_mat4_identity(&o[0].modelview);
                fxl_mat4_identity(&o[1].modelview);
                o[0].modelview.m[0][3] = -FXL_C(1.2);
                o[1].modelview.m[0][3] = FXL_C(1.3);
                o[1].modelview.m[2][3] = -FXL_C(1.0);
                o[1].program = k == 0 ? &pb : k == 1 ? NULL : &p4;
                bs[1] = k == 2 && !cull;
                config(&c, FXL_SHADE_GOURAUD, cull);
                render_bins = bins;
                render_both(&c, &pa, o, 2, bs);
                check_records(&o[0], &pa, 0, FXL_SHADE_GOURAUD, cull);
                if (!bs[1])
                    check_records(&o[1], o[1].program ? o[1].program : &pa, k == 2,
                                  FXL_SHADE_GOURAUD, cull);
                free_work(o, 2);
            }
        }
    tm_free(&tm);

    /* the torus as the bench frame shows it (frame240.scene: 60 degrees
     * about x, 4 units away) */
    memset(&hm, 0, sizeof hm);
    assert_int_equal(mesh_torus(&hm, 1.0, 0.4, 48, 24), 0);
    ft = mesh_fxl(&hm);
    memset(o, 0, sizeof o);
    o[0].mesh = &ft;
    assert_int_equal(fxl_mat4_rotate(&o[0].modelview, FXL_INT(60), FXL_ONE, 0, 0), FXL_OK);
    o[0].modelview.m[2][3] = -FXL_INT(4);
    for (bins = 0; bins < 2; bins++) {
        config(&c, FXL_SHADE_GOURAUD, 1);
        perspective(&c.projection, W, H, 40, 0.5, 50);
        render_bins = bins;
        render_both(&c, &pa, o, 1, NULL);
        lit = check_records(&o[0], &pa, 0, FXL_SHADE_GOURAUD, 1);
        print_message("torus: %u of %u vertices lit\n", (unsigned)lit, (unsigned)ft.vertex_count);
        assert_true(lit > ft.vertex_count / 3 && lit < ft.vertex_count * 9 / 10);
        free_work(o, 1);
    }
    render_bins = 0;
    mesh_free(&hm);
}

/* A grid of 256 x 256 = 65,536 vertices over the view, each cell's first
 * triangle facing the viewer and its second away, listed from the last
 * cell back: with all 130,050 triangles (more than the bins take: drawn
 * without) and with the first 65,535 (binned), the vertices up to index
 * 65,535 lit exactly as the drawn triangles need. */
static void test_large_mesh(void **state)
{
    fxl_program pg = program(0, 0, 0, 0);
    tmesh tm;
    fxl_mesh fm;
    fxl_raster_object o;
    fxl_raster_config c;
    int x, y, part;

    (void)state;
    memset(&tm, 0, sizeof tm);
    for (y = 0; y < 256; y++)
        for (x = 0; x < 256; x++)
            /* wider than the view (x), within its rows (y): the bins
             * and the runs draw (and so mark) the same triangles */
            tm_vertex(&tm, -2.5 + 5.0 * x / 255, -1.5 + 3.0 * y / 255, -3);
    for (y = 254; y >= 0; y--)
        for (x = 254; x >= 0; x--) {
            uint32_t a = (uint32_t)(256 * y + x);
            tm_tri(&tm, a, a + 1, a + 256);       /* front */
            tm_tri(&tm, a + 1, a + 256, a + 257); /* back (clockwise) */
        }
    assert_int_equal(tm.nv, 65536);
    for (part = 0; part < 2; part++) {
        fm = tm_fxl(&tm, 0);
        if (part == 1)
            fm.triangle_count = 65535;
        memset(&o, 0, sizeof o);
        o.mesh = &fm;
        fxl_mat4_identity(&o.modelview);
        config(&c, FXL_SHADE_GOURAUD, 1);
        render_bins = 1;
        render_both(&c, &pg, &o, 1, NULL);
        check_records(&o, &pg, 0, FXL_SHADE_GOURAUD, 1);
        /* the last vertex is only in back-facing triangles; its neighbour
         * 65,534 is in a front one (the whole mesh) */
        assert_int_equal(o.work[65535].pad, 0);
        if (part == 0)
            assert_int_equal(o.work[65534].pad, 1);
        free_work(&o, 1);
    }
    render_bins = 0;
    tm_free(&tm);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_culled_neighbours),
        cmocka_unit_test(test_clipped_lit),
        cmocka_unit_test(test_objects_and_torus),
        cmocka_unit_test(test_large_mesh),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
