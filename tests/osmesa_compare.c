/*
 * osmesa_compare.c - three-way comparison over every category of
 * tests/scene_gen.c: fixlight (scene_to_fxl -> fxl_compile -> fxl_shade),
 * OSMesa (tests/osmesa_oracle.c) and the double reference (ref_shade).
 *
 * Per category and pair, over every channel (R G B A front; back too with
 * two-sided lighting), in units of 1/255:
 *   max, p99.9 of |a - b| * 255, and % equal after 8-bit rounding
 *   (round(255 a) == round(255 b)).
 * Budget: in every category where OSMesa itself is within 1/255 of the
 * reference (max), fixlight vs OSMesa must have max <= 1.5 and >= 99 %
 * equal. Categories where OSMesa departs from the reference (see
 * docs/osmesa-differences.md) are reported, not judged.
 * Exit status 1 when over budget, 2 on usage or OSMesa error.
 *
 * Usage: test_osmesa_compare [--scale X] [--seed N] [--category NAME]...
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fixlight/fixlight.h"
#include "osmesa_oracle.h"
#include "ref_lighting.h"
#include "scene_fxl.h"
#include "scene_gen.h"

#define BUDGET_OSM_REF 1.0   /* OSMesa must be this close to judge */
#define BUDGET_MAX 1.5
#define BUDGET_EQUAL 99.0

enum { P_FIX_OSM, P_OSM_REF, P_FIX_REF, NPAIR };
static const char *pair_name[NPAIR] = {
    "fixlight vs OSMesa", "OSMesa vs reference", "fixlight vs reference"
};

typedef struct {
    float *err;
    size_t n, cap, equal;
    double max;
    double worst_pos[3], worst_nrm[3], worst_a, worst_b;
} pstat;

typedef struct {
    pstat p[NPAIR];
    size_t samples, setup_errors, osm_errors, excluded;
} cstat;

/* Known Mesa departure D7 (docs/osmesa-differences.md): colour material on
 * the back face only, with two-sided lighting, corrupts the back colour.
 * Such scenes are counted, not compared. */
static int known_departure(const scene *sc)
{
    return sc->two_side && sc->color_material != SCENE_CM_NONE &&
           sc->color_material != SCENE_CM_EMISSION &&
           sc->color_material_face == 2;
}

static int push(pstat *p, double a, double b, const scene_sample *s)
{
    double e = fabs(a - b) * 255.0;
    if (p->n == p->cap) {
        size_t nc = p->cap ? 2 * p->cap : 65536;
        float *ne = realloc(p->err, nc * sizeof *ne);
        if (!ne) return -1;
        p->err = ne;
        p->cap = nc;
    }
    if (!(e == e)) e = 255.0; /* NaN: count as the worst */
    p->err[p->n++] = (float)e;
    if (lround(a * 255.0) == lround(b * 255.0)) p->equal++;
    if (e > p->max) {
        p->max = e;
        memcpy(p->worst_pos, s->pos, sizeof p->worst_pos);
        memcpy(p->worst_nrm, s->normal, sizeof p->worst_nrm);
        p->worst_a = a;
        p->worst_b = b;
    }
    return 0;
}

static void each_scene(const scene *sc, const scene_sample *s, size_t n,
                       void *ctx)
{
    cstat *st = ctx;
    fxl_state fs;
    fxl_program prog;
    double (*of)[4] = malloc(n * sizeof *of), (*ob)[4] = malloc(n * sizeof *ob);
    size_t i;
    int k, nch = sc->two_side ? 8 : 4;

    if (known_departure(sc)) { st->excluded += n; free(of); free(ob); return; }
    if (!of || !ob) { free(of); free(ob); st->osm_errors += n; return; }
    if (scene_to_fxl(sc, &fs) != FXL_OK || fxl_compile(&fs, &prog) != FXL_OK) {
        st->setup_errors++;
        free(of); free(ob);
        return;
    }
    if (osm_shade(sc, s, n, of, ob) != 0) {
        st->osm_errors += n;
        free(of); free(ob);
        return;
    }
    for (i = 0; i < n; i++) {
        fxl_vec3 p, nn;
        fxl_color vc, f, b;
        double fx[8], rf[8], os[8];
        p.x = scene_fixed(s[i].pos[0]);
        p.y = scene_fixed(s[i].pos[1]);
        p.z = scene_fixed(s[i].pos[2]);
        nn.x = scene_fixed(s[i].normal[0]);
        nn.y = scene_fixed(s[i].normal[1]);
        nn.z = scene_fixed(s[i].normal[2]);
        vc.r = scene_fixed(s[i].color[0]);
        vc.g = scene_fixed(s[i].color[1]);
        vc.b = scene_fixed(s[i].color[2]);
        vc.a = scene_fixed(s[i].color[3]);
        if (fxl_shade(&prog, &p, &nn, &vc, &f, &b) != FXL_OK) {
            st->setup_errors++;
            continue;
        }
        fx[0] = f.r / 65536.0; fx[1] = f.g / 65536.0;
        fx[2] = f.b / 65536.0; fx[3] = f.a / 65536.0;
        fx[4] = b.r / 65536.0; fx[5] = b.g / 65536.0;
        fx[6] = b.b / 65536.0; fx[7] = b.a / 65536.0;
        ref_shade(sc, s[i].pos, s[i].normal, s[i].color, rf, rf + 4);
        for (k = 0; k < 4; k++) { os[k] = of[i][k]; os[4 + k] = ob[i][k]; }
        for (k = 0; k < nch; k++) {
            if (push(&st->p[P_FIX_OSM], fx[k], os[k], &s[i]) ||
                push(&st->p[P_OSM_REF], os[k], rf[k], &s[i]) ||
                push(&st->p[P_FIX_REF], fx[k], rf[k], &s[i])) {
                fprintf(stderr, "out of memory\n");
                exit(2);
            }
        }
        st->samples++;
    }
    free(of);
    free(ob);
}

static int cmp_float(const void *a, const void *b)
{
    float x = *(const float *)a, y = *(const float *)b;
    return (x > y) - (x < y);
}

static double p999(pstat *p)
{
    size_t idx;
    if (!p->n) return 0;
    qsort(p->err, p->n, sizeof *p->err, cmp_float);
    idx = (size_t)ceil(0.999 * (double)p->n);
    if (idx > 0) idx--;
    return p->err[idx];
}

int main(int argc, char **argv)
{
    char drv[256], err[256];
    double scale = 1.0;
    uint64_t seed = 0;
    int only[64], nonly = 0, c, i, fails = 0, judged = 0;
    int ncat = gen_category_count();

    for (i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--scale") == 0 && i + 1 < argc) {
            scale = atof(argv[++i]);
        } else if (strcmp(argv[i], "--seed") == 0 && i + 1 < argc) {
            seed = strtoull(argv[++i], NULL, 0);
        } else if (strcmp(argv[i], "--category") == 0 && i + 1 < argc &&
                   nonly < 64) {
            only[nonly] = gen_category_find(argv[++i]);
            if (only[nonly] < 0) {
                fprintf(stderr, "unknown category %s\n", argv[i]);
                return 2;
            }
            nonly++;
        } else {
            fprintf(stderr, "usage: %s [--scale X] [--seed N] "
                    "[--category NAME]...\n", argv[0]);
            return 2;
        }
    }
    if (!(scale > 0)) scale = 1.0;
    if (osm_init(drv, sizeof drv, err, sizeof err) != 0) {
        printf("FAIL: %s\n", err);
        return 2;
    }
    printf("OSMesa: %s\n", drv);
    printf("budget where OSMesa vs reference max <= %.1f/255: fixlight vs "
           "OSMesa max <= %.1f/255, >= %.1f %% equal (8-bit)\n\n",
           BUDGET_OSM_REF, BUDGET_MAX, BUDGET_EQUAL);

    for (c = 0; c < ncat; c++) {
        cstat st;
        int j, sel = nonly == 0, ok;
        double mx[NPAIR], pp[NPAIR], eq[NPAIR];
        for (j = 0; j < nonly; j++) sel |= only[j] == c;
        if (!sel) continue;
        memset(&st, 0, sizeof st);
        gen_category(c, seed, scale, each_scene, &st);
        printf("== %s: %s\n   %zu samples", gen_category_name(c),
               gen_category_description(c), st.samples);
        if (st.setup_errors || st.osm_errors)
            printf(", %zu fixlight errors, %zu OSMesa errors",
                   st.setup_errors, st.osm_errors);
        if (st.excluded)
            printf(", %zu excluded (known Mesa departure D7)", st.excluded);
        printf("\n   %-24s %8s %8s %9s\n", "pair", "max", "p99.9",
               "% equal");
        for (j = 0; j < NPAIR; j++) {
            pstat *p = &st.p[j];
            mx[j] = p->max;
            pp[j] = p999(p);
            eq[j] = p->n ? 100.0 * (double)p->equal / (double)p->n : 100.0;
            printf("   %-24s %8.3f %8.3f %9.3f\n", pair_name[j], mx[j], pp[j],
                   eq[j]);
        }
        if (st.osm_errors) {
            printf("   FAIL: OSMesa errors\n");
            fails++;
        } else if (mx[P_OSM_REF] <= BUDGET_OSM_REF) {
            judged++;
            ok = mx[P_FIX_OSM] <= BUDGET_MAX && eq[P_FIX_OSM] >= BUDGET_EQUAL;
            printf("   budget: %s\n", ok ? "ok" : "FAIL");
            if (!ok) {
                pstat *p = &st.p[P_FIX_OSM];
                printf("   worst fixlight vs OSMesa: V %g %g %g n %g %g %g: "
                       "%.6f vs %.6f\n", p->worst_pos[0], p->worst_pos[1],
                       p->worst_pos[2], p->worst_nrm[0], p->worst_nrm[1],
                       p->worst_nrm[2], p->worst_a, p->worst_b);
                fails++;
            }
        } else {
            pstat *p = &st.p[P_OSM_REF];
            printf("   budget not applied: OSMesa is %.2f/255 off the "
                   "reference (worst: V %g %g %g n %g %g %g: OSMesa %.6f, "
                   "reference %.6f; see docs/osmesa-differences.md)\n",
                   mx[P_OSM_REF], p->worst_pos[0], p->worst_pos[1],
                   p->worst_pos[2], p->worst_nrm[0], p->worst_nrm[1],
                   p->worst_nrm[2], p->worst_a, p->worst_b);
        }
        for (j = 0; j < NPAIR; j++) free(st.p[j].err);
    }
    printf("\n%d categories judged, %d over budget: %s\n", judged, fails,
           fails ? "FAIL" : "PASS");
    osm_shutdown();
    return fails ? 1 : 0;
}
