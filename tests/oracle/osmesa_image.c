/*
 * osmesa_image.c - `osmesa_image SCENE FIXLIGHT.ppm OSMESA.ppm [options]`:
 * compares the frame `host_sim render` drew with the one `osmesa_render`
 * drew, pixel by pixel, with the pixels near the scene's
 * coverage discontinuities masked. Host code, needs no OSMesa itself.
 *
 * The edge mask (docs/osmesa-differences.md, "Whole-image comparison"):
 * the scene's mesh (host_sim/mesh/mesh.c) is projected with the double camera,
 * model and projection matrices both renderers get (render_setup.c). A
 * triangle edge is a DISCONTINUITY unless exactly two triangles share it
 * (so the same position, normal and colour on both sides)
 * and both face the same way on screen (the sign of det[x y w] of the clip
 * coordinates); vertices with identical position, normal and colour count
 * as one, so the seams and poles of generated meshes are not edges.
 * Discontinuities are silhouettes (front meets back, so
 * coverage or the lit side changes), open boundaries, crease and seam
 * edges with split vertices, and edge-on triangles. Where a triangle
 * crosses the near plane, the segment where the plane cuts it is one too.
 * Every discontinuity segment (clipped to the near plane) is masked with
 * a radius of R pixels (default 1): a pixel is masked when its centre is
 * at most R from the segment in window coordinates, i.e. a band 2R wide.
 * Edges shared by two triangles facing the same way are NOT masked: the
 * Gouraud colour is continuous across them, so which triangle a pixel on
 * the edge goes to changes its colour by well under 1/255.
 * Hidden discontinuities are masked too (no depth test for the mask).
 *
 * Statistics over the unmasked pixels (errors in 1/255, per channel
 * |fixlight - OSMesa|): max and 99.9th percentile of the per-pixel
 * largest channel error, mean absolute error over all channels, share of
 * pixels equal in all channels and per channel, and per-channel mean
 * signed error (the bias: a wrong light colour or a channel off by one
 * shows there even when every pixel is within 1/255).
 *
 * Options:
 *   --budget         exit 1 when a figure is over the budget (below)
 *   --diff OUT.ppm   write |difference| x AMP (clamped), masked pixels
 *                    without a difference in dark grey; with --budget
 *                    only written on failure (and its path printed)
 *   --amp N          amplification of the diff image (default 32)
 *   --mask-radius R  mask radius in pixels (default 1)
 *   --name NAME      the name on the result line (default: the scene)
 *   --html           also print the figures as one HTML caption line
 * Exit status: 0 ok, 1 over budget, 2 bad input.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "io/ppm.h"
#include "mesh/mesh.h"
#include "scene/render_setup.h"
#include "util/mat4d.h"
#include "scene/scene_parse.h"

/* The budget, in 1/255 (see docs/osmesa-differences.md for the figures it
 * was set from and the perturbations it must catch). */
#define BUDGET_MAX 3        /* largest channel error of any unmasked pixel */
#define BUDGET_P999 1       /* 99.9th percentile of it */
#define BUDGET_MEAN 0.10    /* mean absolute error, all channels */
#define BUDGET_EQUAL 0.90   /* share of pixels equal in all channels */
#define BUDGET_BIAS 0.05    /* |mean signed error| of each channel */

typedef struct {
    uint32_t a, b; /* a < b */
    int facing;    /* +1, -1 or 0 */
} edge;

static int edge_cmp(const void *x, const void *y)
{
    const edge *p = x, *q = y;
    if (p->a != q->a)
        return p->a < q->a ? -1 : 1;
    if (p->b != q->b)
        return p->b < q->b ? -1 : 1;
    return 0;
}

typedef struct {
    int w, h;
    double r;
    unsigned char *m; /* 1 = masked */
} mask;

/* clip-space point to window coordinates (x right, y down, pixel centres
 * at +0.5); w > 0 */
static void to_window(const mask *mk, const double c[4], double *x, double *y)
{
    *x = (c[0] / c[3] + 1.0) * 0.5 * mk->w;
    *y = (1.0 - c[1] / c[3]) * 0.5 * mk->h;
}

static void mask_window_segment(mask *mk, double x0, double y0, double x1,
                                double y1)
{
    double dx = x1 - x0, dy = y1 - y0, l2 = dx * dx + dy * dy;
    double lo_x = (x0 < x1 ? x0 : x1) - mk->r, hi_x = (x0 > x1 ? x0 : x1) + mk->r;
    double lo_y = (y0 < y1 ? y0 : y1) - mk->r, hi_y = (y0 > y1 ? y0 : y1) + mk->r;
    int i0, i1, j0, j1, i, j;

    /* a far off-screen segment: clamp the box first */
    if (hi_x < 0 || hi_y < 0 || lo_x > mk->w || lo_y > mk->h)
        return;
    i0 = lo_x < 0 ? 0 : (int)floor(lo_x);
    j0 = lo_y < 0 ? 0 : (int)floor(lo_y);
    i1 = hi_x > mk->w ? mk->w - 1 : (int)ceil(hi_x);
    j1 = hi_y > mk->h ? mk->h - 1 : (int)ceil(hi_y);
    if (i1 >= mk->w)
        i1 = mk->w - 1;
    if (j1 >= mk->h)
        j1 = mk->h - 1;
    for (j = j0; j <= j1; j++)
        for (i = i0; i <= i1; i++) {
            double px = i + 0.5 - x0, py = j + 0.5 - y0, t, ex, ey;
            t = l2 > 0 ? (px * dx + py * dy) / l2 : 0.0;
            t = t < 0 ? 0 : t > 1 ? 1 : t;
            ex = px - t * dx;
            ey = py - t * dy;
            if (ex * ex + ey * ey <= mk->r * mk->r)
                mk->m[(size_t)j * (size_t)mk->w + (size_t)i] = 1;
        }
}

/* a clip-space segment, clipped to the near plane (z >= -w) first, and to
 * w >= a small positive value */
static void mask_clip_segment(mask *mk, const double a[4], const double b[4])
{
    double p[4], q[4], da = a[2] + a[3], db = b[2] + b[3], x0, y0, x1, y1;
    int k;

    if (da < 0 && db < 0)
        return;
    memcpy(p, a, sizeof p);
    memcpy(q, b, sizeof q);
    if (da < 0 || db < 0) {
        double t = da / (da - db);
        double *o = da < 0 ? p : q;
        for (k = 0; k < 4; k++)
            o[k] = a[k] + t * (b[k] - a[k]);
    }
    if (p[3] <= 1e-9 || q[3] <= 1e-9)
        return;
    to_window(mk, p, &x0, &y0);
    to_window(mk, q, &x1, &y1);
    mask_window_segment(mk, x0, y0, x1, y1);
}

/* vertices with the same position, normal and colour are one vertex for
 * the edge test (seams and poles of generated meshes repeat vertices) */
static const host_mesh *canon_mesh;

static int vertex_cmp_idx(const void *x, const void *y)
{
    uint32_t a = *(const uint32_t *)x, b = *(const uint32_t *)y;
    const host_mesh *m = canon_mesh;
    int r = memcmp(&m->pos[a], &m->pos[b], sizeof m->pos[a]);
    if (r == 0)
        r = memcmp(&m->nrm[a], &m->nrm[b], sizeof m->nrm[a]);
    if (r == 0 && m->col)
        r = memcmp(&m->col[a], &m->col[b], sizeof m->col[a]);
    if (r == 0)
        r = a < b ? -1 : a > b;
    return r;
}

static int same_vertex(const host_mesh *m, uint32_t a, uint32_t b)
{
    return memcmp(&m->pos[a], &m->pos[b], sizeof m->pos[a]) == 0 &&
           memcmp(&m->nrm[a], &m->nrm[b], sizeof m->nrm[a]) == 0 &&
           (!m->col || memcmp(&m->col[a], &m->col[b], sizeof m->col[a]) == 0);
}

static int build_mask(const scene *sc, const host_mesh *hm, mask *mk)
{
    uint32_t *order, *canon;
    double proj[16], mv[16], pm[16];
    double (*clip)[4];
    edge *e;
    uint32_t v, t, n = 0, i;
    int k;

    render_projection_matrix(&sc->render, proj);
    render_modelview_matrix(&sc->render, 0, 1, mv);
    mat4d_mul(proj, mv, pm);
    clip = malloc(sizeof *clip * (hm->nv ? hm->nv : 1));
    e = malloc(sizeof *e * 3 * (hm->nt ? hm->nt : 1));
    order = malloc(sizeof *order * (hm->nv ? hm->nv : 1));
    canon = malloc(sizeof *canon * (hm->nv ? hm->nv : 1));
    if (!clip || !e || !order || !canon) {
        free(clip);
        free(e);
        free(order);
        free(canon);
        return -1;
    }
    for (v = 0; v < hm->nv; v++)
        order[v] = v;
    canon_mesh = hm;
    qsort(order, hm->nv, sizeof *order, vertex_cmp_idx);
    for (v = 0; v < hm->nv; v++)
        canon[order[v]] = v > 0 && same_vertex(hm, order[v - 1], order[v])
                              ? canon[order[v - 1]]
                              : order[v];
    for (v = 0; v < hm->nv; v++) {
        double o[4] = { hm->pos[v].x / 65536.0, hm->pos[v].y / 65536.0,
                        hm->pos[v].z / 65536.0, 1.0 };
        for (k = 0; k < 4; k++)
            clip[v][k] = pm[4 * k] * o[0] + pm[4 * k + 1] * o[1] +
                         pm[4 * k + 2] * o[2] + pm[4 * k + 3] * o[3];
    }
    for (t = 0; t < hm->nt; t++) {
        const uint16_t *ix = hm->idx + 3 * t;
        const double *c0 = clip[ix[0]], *c1 = clip[ix[1]], *c2 = clip[ix[2]];
        /* det [x y w]: the sign of the window-space area (counter-clockwise
         * in GL's y-up window = +1) for vertices in front of the eye */
        double det = c0[0] * (c1[1] * c2[3] - c2[1] * c1[3]) -
                     c1[0] * (c0[1] * c2[3] - c2[1] * c0[3]) +
                     c2[0] * (c0[1] * c1[3] - c1[1] * c0[3]);
        int facing = det > 0 ? 1 : det < 0 ? -1 : 0;
        double d[3];
        for (k = 0; k < 3; k++) {
            uint32_t a = canon[ix[k]], b = canon[ix[(k + 1) % 3]];
            e[n].a = a < b ? a : b;
            e[n].b = a < b ? b : a;
            e[n].facing = facing;
            n++;
        }
        /* the near plane's cut through the triangle */
        for (k = 0; k < 3; k++)
            d[k] = clip[ix[k]][2] + clip[ix[k]][3];
        if ((d[0] < 0 || d[1] < 0 || d[2] < 0) &&
            (d[0] > 0 || d[1] > 0 || d[2] > 0)) {
            double cut[2][4];
            int m = 0, j;
            for (k = 0; k < 3 && m < 2; k++) {
                const double *a = clip[ix[k]], *b = clip[ix[(k + 1) % 3]];
                double da = d[k], db = d[(k + 1) % 3];
                if ((da < 0) != (db < 0)) {
                    double s = da / (da - db);
                    for (j = 0; j < 4; j++)
                        cut[m][j] = a[j] + s * (b[j] - a[j]);
                    cut[m][2] = -cut[m][3] + 1e-12; /* on the plane */
                    m++;
                }
            }
            if (m == 2)
                mask_clip_segment(mk, cut[0], cut[1]);
        }
    }
    qsort(e, n, sizeof *e, edge_cmp);
    for (i = 0; i < n;) {
        uint32_t j = i + 1;
        int cont;
        while (j < n && edge_cmp(&e[i], &e[j]) == 0)
            j++;
        cont = j - i == 2 && e[i].facing != 0 && e[i].facing == e[i + 1].facing;
        if (!cont)
            mask_clip_segment(mk, clip[e[i].a], clip[e[i].b]);
        i = j;
    }
    free(clip);
    free(e);
    free(order);
    free(canon);
    return 0;
}

int main(int argc, char **argv)
{
    char err[SCENE_ERR_LEN + SCENE_PATH_LEN];
    const char *scene_path = NULL, *pa = NULL, *pb = NULL, *diff = NULL,
               *name = NULL;
    int budget = 0, html = 0, amp = 32, i, c, over = 0;
    double radius = 1.0;
    scene sc;
    host_mesh hm;
    ppm_image A, B;
    mask mk;
    unsigned long hist[256] = { 0 }, chan_eq[3] = { 0 };
    unsigned long npx, nmasked = 0, nused = 0, neq = 0, masked_diff = 0;
    double sum_abs = 0.0, bias[3] = { 0, 0, 0 }, mean, p_eq;
    int maxe = 0, p999 = 0;
    size_t p;
    char why[256] = "";

    for (i = 1; i < argc; i++) {
        const char *a = argv[i];
        if (strcmp(a, "--budget") == 0)
            budget = 1;
        else if (strcmp(a, "--html") == 0)
            html = 1;
        else if (strcmp(a, "--diff") == 0 && i + 1 < argc)
            diff = argv[++i];
        else if (strcmp(a, "--name") == 0 && i + 1 < argc)
            name = argv[++i];
        else if (strcmp(a, "--amp") == 0 && i + 1 < argc)
            amp = atoi(argv[++i]);
        else if (strcmp(a, "--mask-radius") == 0 && i + 1 < argc)
            radius = atof(argv[++i]);
        else if (a[0] != '-' && !scene_path)
            scene_path = a;
        else if (a[0] != '-' && !pa)
            pa = a;
        else if (a[0] != '-' && !pb)
            pb = a;
        else
            pb = NULL, i = argc;
    }
    if (!scene_path || !pa || !pb || amp < 1 || radius < 0) {
        fprintf(stderr, "usage: %s SCENE FIXLIGHT.ppm OSMESA.ppm [--budget] "
                "[--diff OUT.ppm] [--amp N] [--mask-radius R] [--name NAME] "
                "[--html]\n", argv[0]);
        return 2;
    }
    if (!name)
        name = scene_path;
    memset(&hm, 0, sizeof hm);
    if (scene_load(scene_path, &sc, err, sizeof err) != 0 ||
        mesh_from_scene(&sc, &hm, err, sizeof err) != 0) {
        fprintf(stderr, "%s\n", err);
        return 2;
    }
    if (ppm_read(pa, &A) != 0 || ppm_read(pb, &B) != 0)
        return 2;
    if (A.w != B.w || A.h != B.h || A.w != sc.render.width ||
        A.h != sc.render.height) {
        fprintf(stderr, "%s: sizes differ: %s %dx%d, %s %dx%d, scene %dx%d\n",
                argv[0], pa, A.w, A.h, pb, B.w, B.h, sc.render.width,
                sc.render.height);
        return 2;
    }
    mk.w = A.w;
    mk.h = A.h;
    mk.r = radius;
    npx = (unsigned long)A.w * (unsigned long)A.h;
    mk.m = calloc(npx, 1);
    if (!mk.m || build_mask(&sc, &hm, &mk) != 0) {
        fprintf(stderr, "%s: out of memory\n", argv[0]);
        return 2;
    }
    for (p = 0; p < npx; p++) {
        int e = 0, d[3];
        for (c = 0; c < 3; c++) {
            d[c] = (int)A.px[3 * p + c] - (int)B.px[3 * p + c];
            if (abs(d[c]) > e)
                e = abs(d[c]);
        }
        if (mk.m[p]) {
            nmasked++;
            masked_diff += e != 0;
            continue;
        }
        nused++;
        hist[e]++;
        neq += e == 0;
        if (e > maxe)
            maxe = e;
        for (c = 0; c < 3; c++) {
            sum_abs += abs(d[c]);
            bias[c] += d[c];
            chan_eq[c] += d[c] == 0;
        }
    }
    if (nused == 0) {
        fprintf(stderr, "%s: every pixel is masked\n", name);
        return 2;
    }
    {
        unsigned long acc = 0, need = (unsigned long)ceil(0.999 * (double)nused);
        for (p999 = 0; p999 < 256; p999++) {
            acc += hist[p999];
            if (acc >= need)
                break;
        }
    }
    mean = sum_abs / (3.0 * (double)nused);
    p_eq = (double)neq / (double)nused;
    for (c = 0; c < 3; c++)
        bias[c] /= (double)nused;

    if (maxe > BUDGET_MAX)
        snprintf(why + strlen(why), sizeof why - strlen(why), " max %d > %d;", maxe, BUDGET_MAX);
    if (p999 > BUDGET_P999)
        snprintf(why + strlen(why), sizeof why - strlen(why), " p99.9 %d > %d;", p999, BUDGET_P999);
    if (mean > BUDGET_MEAN)
        snprintf(why + strlen(why), sizeof why - strlen(why), " mean %.3f > %.2f;", mean, BUDGET_MEAN);
    if (p_eq < BUDGET_EQUAL)
        snprintf(why + strlen(why), sizeof why - strlen(why), " equal %.2f %% < %.0f %%;",
                 100.0 * p_eq, 100.0 * BUDGET_EQUAL);
    for (c = 0; c < 3; c++)
        if (fabs(bias[c]) > BUDGET_BIAS)
            snprintf(why + strlen(why), sizeof why - strlen(why), " bias %c %+.3f > %.2f;",
                     "RGB"[c], bias[c], BUDGET_BIAS);
    over = why[0] != '\0';

    printf("%-18s %dx%d masked %lu px (%.2f %%, %lu of them differ) | "
           "unmasked %lu px: max %d p99.9 %d mean %.4f equal %.2f %% "
           "(R %.2f G %.2f B %.2f) bias R %+.4f G %+.4f B %+.4f | %s%s\n",
           name, A.w, A.h, nmasked, 100.0 * (double)nmasked / (double)npx,
           masked_diff, nused, maxe, p999, mean, 100.0 * p_eq,
           100.0 * (double)chan_eq[0] / (double)nused,
           100.0 * (double)chan_eq[1] / (double)nused,
           100.0 * (double)chan_eq[2] / (double)nused, bias[0], bias[1],
           bias[2], over ? "OVER BUDGET:" : "ok", over ? why : "");
    if (html)
        printf("HTML %dx%d; edge mask %lu px (%.2f %%); unmasked: max %d/255, "
               "p99.9 %d/255, mean |error| %.4f/255, %.2f %% of pixels "
               "equal; bias R %+.4f G %+.4f B %+.4f\n",
               A.w, A.h, nmasked, 100.0 * (double)nmasked / (double)npx, maxe,
               p999, mean, 100.0 * p_eq, bias[0], bias[1], bias[2]);
    if (diff && (!budget || over)) {
        unsigned char *dp = malloc(npx * 3);
        if (!dp)
            return 2;
        for (p = 0; p < npx; p++) {
            int any = 0;
            for (c = 0; c < 3; c++) {
                int d = abs((int)A.px[3 * p + c] - (int)B.px[3 * p + c]) * amp;
                dp[3 * p + c] = (unsigned char)(d > 255 ? 255 : d);
                any |= d;
            }
            if (!any && mk.m[p])
                dp[3 * p] = dp[3 * p + 1] = dp[3 * p + 2] = 48;
        }
        if (ppm_write(diff, A.w, A.h, dp) != 0)
            return 2;
        if (budget)
            printf("   diff image (|fixlight - OSMesa| x %d, edge mask dark "
                   "grey): %s\n", amp, diff);
        free(dp);
    }
    mesh_free(&hm);
    free(mk.m);
    free(A.px);
    free(B.px);
    return budget && over ? 1 : 0;
}
