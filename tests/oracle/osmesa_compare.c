/*
 * osmesa_compare.c - three-way comparison over every category of
 * tests/oracle/scene_gen.c: fixlight (scene_to_fxl -> fxl_compile -> fxl_shade),
 * OSMesa (tests/oracle/osmesa_oracle.c) and the double reference (ref_shade).
 *
 * Per category and pair, over every channel (R G B A front; back too with
 * two-sided lighting), in units of 1/255:
 *   max, p99.9 of |a - b| * 255, and % equal after 8-bit rounding
 *   (round(255 a) == round(255 b)).
 *
 * Samples that hit a documented Mesa departure (docs/osmesa-differences.md,
 * D1 D4 D7) are detected by a precise predicate (mesa_departures()) and
 * left out of all three statistics; they are counted per departure. Each
 * excluded sample must still be EXPLAINED: the reference evaluated on a
 * "Mesa model" of the scene (the departure applied: its specular colour
 * scaled by (n.VP)^(n.VP) for D1, zeroed for D4)
 * must match OSMesa within 1/255, else the departure has changed and the
 * run fails.
 *
 * Budget, in EVERY category: OSMesa vs reference max <= 1/255 on the
 * remaining samples (else an undocumented departure: FAIL), and fixlight
 * vs OSMesa max <= 1.5/255 and >= 99 % equal after 8-bit rounding.
 * Exit status 1 when over budget, 2 on usage or OSMesa error.
 *
 * Usage: test_osmesa_compare [--scale X] [--seed N] [--category NAME]...
 *            [--perturb-red X] [--perturb-light X] [--verbose]
 *   --perturb-red X    adds X/255 to fixlight's red output (front and back)
 *   --perturb-light X  adds X to light 0's diffuse and specular red in the
 *                      scene given to fixlight only (a wrong light colour)
 *   Both exist to prove the comparison can fail (tests/oracle/test_osmesa_perturb.sh).
 *
 * Never passes silently: built without OSMesa (-DOSM_MISSING) it FAILS and
 * says what to install.
 */
#include <stdio.h>

#ifdef OSM_MISSING
int main(void)
{
    printf("FAIL: cannot use OSMesa: headers/library not found when "
           "building: apt-get install libosmesa6-dev\n");
    return 2;
}
#else

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fixlight/fixlight.h"
#include "oracle/osmesa_oracle.h"
#include "oracle/ref_lighting.h"
#include "scene/scene_fxl.h"
#include "util/clamp.h"
#include "oracle/scene_gen.h"

#define BUDGET_OSM_REF 1.0   /* OSMesa must be this close to the reference */
#define BUDGET_MAX 1.5
#define BUDGET_EQUAL 99.0
#define BUDGET_MODEL 1.0     /* excluded samples: OSMesa vs the Mesa model */

enum { P_FIX_OSM, P_OSM_REF, P_FIX_REF, NPAIR };
static const char *pair_name[NPAIR] = {
    "fixlight vs OSMesa", "OSMesa vs reference", "fixlight vs reference"
};

/* Documented departures a generated sample can hit (bit numbers). */
enum { X_D1, X_D4, X_D7, NX };
static const char *x_name[NX] = {
    "D1 shininess 0 + attenuated/spot light: specular (n.VP)^(n.VP)",
    "D4 0^0 = 0: shininess-0 face, n.h <= 0 (two-sided)",
    "D7 colour material on the back face only (whole scene)"
};

typedef struct {
    float *err;
    size_t n, cap, equal;
    double max;
    double worst_pos[3], worst_nrm[3], worst_a, worst_b;
} pstat;

typedef struct {
    pstat p[NPAIR];
    size_t samples, setup_errors, osm_errors;
    size_t excluded[NX], excluded_samples;
    double model_max;             /* excluded: OSMesa vs the Mesa model */
    double model_pos[3], model_nrm[3], model_osm, model_ref;
} cstat;

static double perturb_red, perturb_light;
static int verbose;

/* D7 (docs/osmesa-differences.md): colour material on the back face only,
 * with two-sided lighting, corrupts the back colour. Whole scene. */
static int d7_scene(const scene *sc)
{
    return sc->two_side && sc->color_material != SCENE_CM_NONE &&
           sc->color_material != SCENE_CM_EMISSION &&
           sc->color_material_face == 2;
}

static double dot3(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static double norm3(double v[3])
{
    double l = sqrt(dot3(v, v));
    int k;
    for (k = 0; k < 3; k++) v[k] = l > 0 ? v[k] / l : 0.0;
    return l;
}

/* The specular colour material s_cm of `face` (the vertex colour when
 * colour material replaces it) times light l's s_cli: nonzero anywhere? */
static int spec_product(const scene *sc, int face, const scene_light *l,
                        const double vcol[4])
{
    const double *s = sc->material[face].specular;
    int k;
    if (sc->color_material == SCENE_CM_SPECULAR &&
        ((sc->color_material_face >> face) & 1))
        s = vcol;
    for (k = 0; k < 3; k++)
        if (s[k] * l->specular[k] != 0.0) return 1;
    return 0;
}

/*
 * Which documented Mesa departures sample s of scene sc is subject to
 * (bit mask of 1 << X_*), and *m = the Mesa model of the scene for this
 * sample: sc with each departure applied, so that ref_shade(m, s) is what
 * Mesa computes (up to float rounding). Mesa's conditions
 * (src/mesa/main/ffvertex_prog.c, Mesa 22.3):
 *   shininess_is_zero = front shininess == 0 and (one-sided or back
 *       shininess == 0)                             (make_state_key)
 *   light i takes the "attenuated" LIT path when it is a spot
 *       (cutoff != 180) or attenuated (k != 1 0 0) and positional (w != 0)
 *   D1: shininess_is_zero, attenuated path, face's n.VP > 0: specular
 *       factor (n.VP)^(n.VP) (LIT of the replicated dots) instead of 1
 *   (D3, a cutoff-90 spot lighting the half-space behind it, is gone: the
 *       reference's cone test takes the plain dot product, as Mesa's does;
 *       a vertex exactly on the plane is D2, which scene_gen's 1e-6 margin
 *       never generates)
 *   D4: not shininess_is_zero, the face's shininess 0, n.VP > 0,
 *       n.h <= 0: llvmpipe pow(0, 0) = 0, specular lost
 * A bit is set only when the departure changes the sample's displayed
 * colour (the model and the exact reference differ).
 */
static unsigned mesa_departures(const scene *sc, const scene_sample *s,
                                scene *m)
{
    double n[3] = { s->normal[0], s->normal[1], s->normal[2] }, eye[3];
    int zero_front = (float)sc->material[0].shininess == 0.0f;
    int zero_back = (float)sc->material[1].shininess == 0.0f;
    int shin_zero = zero_front && (!sc->two_side || zero_back);
    int nfaces = sc->two_side ? 2 : 1, i, k, f;
    unsigned mask = 0, bit;

    *m = *sc;
    norm3(n);
    if (sc->local_viewer) {
        for (k = 0; k < 3; k++) eye[k] = -s->pos[k];
        norm3(eye);
    } else {
        eye[0] = 0; eye[1] = 0; eye[2] = 1;
    }
    for (i = 0; i < SCENE_MAX_LIGHTS; i++) {
        const scene_light *l = &sc->light[i];
        double L[3], sd[3], c = 1.0;
        int spot = l->spot_cutoff != 180.0, positional = l->position[3] != 0;
        int attenuated = (float)l->attenuation[0] != 1.0f ||
                         (float)l->attenuation[1] != 0.0f ||
                         (float)l->attenuation[2] != 0.0f;
        if (!l->enabled) continue;
        for (k = 0; k < 3; k++)
            L[k] = positional ? l->position[k] / l->position[3] - s->pos[k]
                              : l->position[k];
        if (norm3(L) == 0.0) continue; /* on the light: D5/D6 territory */
        if (spot) {
            for (k = 0; k < 3; k++) sd[k] = l->spot_direction[k];
            norm3(sd);
            c = -dot3(L, sd);
            if (c < ref_cos_deg(l->spot_cutoff) ||
                (c <= 0.0 && l->spot_exponent > 0.0))
                continue; /* the spot gives 0 in both: no departure */
        }
        for (f = 0; f < nfaces; f++) {
            double nf[3], x, h[3];
            for (k = 0; k < 3; k++) nf[k] = f ? -n[k] : n[k];
            x = dot3(nf, L);
            if (!(x > 0.0) || !spec_product(sc, f, l, s->color)) continue;
            if (shin_zero && (spot || (attenuated && positional))) {
                double p = pow(x, x);                          /* D1 */
                for (k = 0; k < 3; k++) m->light[i].specular[k] *= p;
                if (p != 1.0) mask |= 1u << X_D1;
            } else if (!shin_zero &&
                       (float)sc->material[f].shininess == 0.0f) {
                for (k = 0; k < 3; k++) h[k] = L[k] + eye[k];
                norm3(h);
                if (dot3(nf, h) <= 0.0) {                      /* D4 */
                    for (k = 0; k < 3; k++) m->light[i].specular[k] = 0;
                    mask |= 1u << X_D4;
                }
            }
        }
    }
    if (mask) {
        /* keep only the departures that change the displayed colour */
        double a[8], b[8];
        ref_shade(sc, s->pos, s->normal, s->color, a, a + 4);
        ref_shade(m, s->pos, s->normal, s->color, b, b + 4);
        for (k = 0, bit = 0; k < 8; k++)
            if (fabs(a[k] - b[k]) > 1e-12) bit = 1;
        if (!bit) mask = 0;
    }
    return mask;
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
    scene fsc = *sc, model;
    double (*of)[4], (*ob)[4];
    size_t i;
    int k, nch = sc->two_side ? 8 : 4;

    if (d7_scene(sc)) {
        st->excluded[X_D7] += n;
        st->excluded_samples += n;
        return;
    }
    of = malloc(n * sizeof *of);
    ob = malloc(n * sizeof *ob);
    if (!of || !ob) { free(of); free(ob); st->osm_errors += n; return; }
    if (perturb_light != 0.0) {
        /* a wrong light colour, seen by fixlight only */
        fsc.light[0].diffuse[0] += perturb_light;
        fsc.light[0].specular[0] += perturb_light;
    }
    if (scene_to_fxl(&fsc, &fs) != FXL_OK ||
        fxl_compile(&fs, &prog) != FXL_OK) {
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
        unsigned dep;
        for (k = 0; k < 4; k++) { os[k] = of[i][k]; os[4 + k] = ob[i][k]; }
        dep = mesa_departures(sc, &s[i], &model);
        if (dep) {
            /* excluded, but it must be explained by the Mesa model */
            double md[8];
            ref_shade(&model, s[i].pos, s[i].normal, s[i].color, md, md + 4);
            for (k = 0; k < NX; k++)
                if (dep & (1u << k)) st->excluded[k]++;
            st->excluded_samples++;
            for (k = 0; k < nch; k++) {
                double e = fabs(os[k] - md[k]) * 255.0;
                if (!(e <= st->model_max)) {
                    st->model_max = e == e ? e : 255.0;
                    memcpy(st->model_pos, s[i].pos, sizeof st->model_pos);
                    memcpy(st->model_nrm, s[i].normal, sizeof st->model_nrm);
                    st->model_osm = os[k];
                    st->model_ref = md[k];
                }
            }
            continue;
        }
        scene_sample_fxl(&s[i], &p, &nn, &vc);
        if (fxl_shade(&prog, &p, &nn, &vc, &f, &b) != FXL_OK) {
            st->setup_errors++;
            continue;
        }
        fx[0] = f.r / 65536.0; fx[1] = f.g / 65536.0;
        fx[2] = f.b / 65536.0; fx[3] = f.a / 65536.0;
        fx[4] = b.r / 65536.0; fx[5] = b.g / 65536.0;
        fx[6] = b.b / 65536.0; fx[7] = b.a / 65536.0;
        if (perturb_red != 0.0) {
            fx[0] = clamp01(fx[0] + perturb_red / 255.0);
            fx[4] = clamp01(fx[4] + perturb_red / 255.0);
        }
        ref_shade(sc, s[i].pos, s[i].normal, s[i].color, rf, rf + 4);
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

static void worst(const char *what, const pstat *p)
{
    printf("   worst %s: V %.9g %.9g %.9g n %.9g %.9g %.9g: %.6f vs %.6f\n",
           what, p->worst_pos[0], p->worst_pos[1], p->worst_pos[2],
           p->worst_nrm[0], p->worst_nrm[1], p->worst_nrm[2], p->worst_a,
           p->worst_b);
}

int main(int argc, char **argv)
{
    char drv[256], err[256];
    double scale = 1.0;
    uint64_t seed = 0;
    int only[64], nonly = 0, c, i, fails = 0, judged = 0;
    int ncat = gen_category_count();
    size_t total_excl[NX] = { 0 };

    for (i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--scale") == 0 && i + 1 < argc) {
            scale = atof(argv[++i]);
        } else if (strcmp(argv[i], "--seed") == 0 && i + 1 < argc) {
            seed = strtoull(argv[++i], NULL, 0);
        } else if (strcmp(argv[i], "--perturb-red") == 0 && i + 1 < argc) {
            perturb_red = atof(argv[++i]);
        } else if (strcmp(argv[i], "--perturb-light") == 0 && i + 1 < argc) {
            perturb_light = atof(argv[++i]);
        } else if (strcmp(argv[i], "--verbose") == 0) {
            verbose = 1;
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
                    "[--category NAME]... [--perturb-red X] "
                    "[--perturb-light X] [--verbose]\n", argv[0]);
            return 2;
        }
    }
    if (!(scale > 0)) scale = 1.0;
    if (osm_init(drv, sizeof drv, err, sizeof err) != 0) {
        printf("FAIL: cannot use OSMesa: %s\n"
               "      (install it: apt-get install libosmesa6-dev)\n", err);
        return 2;
    }
    printf("OSMesa: %s\n", drv);
    if (!osm_float_buffer()) {
        printf("FAIL: OSMesa gave no GL_FLOAT colour buffer; the comparison "
               "needs one\n");
        return 2;
    }
    if (perturb_red != 0.0 || perturb_light != 0.0)
        printf("PERTURBED (this run must fail): fixlight red output + "
               "%g/255, light 0 red + %g in fixlight's scene\n",
               perturb_red, perturb_light);
    printf("budget in every category: OSMesa vs reference max <= %.1f/255 "
           "and fixlight vs OSMesa max <= %.1f/255, >= %.1f %% equal "
           "(8-bit),\nover the samples that hit no documented Mesa "
           "departure; those are excluded, counted, and must match the "
           "Mesa model of the departure within %.1f/255\n\n",
           BUDGET_OSM_REF, BUDGET_MAX, BUDGET_EQUAL, BUDGET_MODEL);

    for (c = 0; c < ncat; c++) {
        cstat st;
        int j, sel = nonly == 0, ok = 1;
        double mx[NPAIR], pp[NPAIR], eq[NPAIR];
        for (j = 0; j < nonly; j++) sel |= only[j] == c;
        if (!sel) continue;
        memset(&st, 0, sizeof st);
        gen_category(c, seed, scale, each_scene, &st);
        printf("== %s: %s\n   %zu samples compared", gen_category_name(c),
               gen_category_description(c), st.samples);
        if (st.setup_errors || st.osm_errors)
            printf(", %zu fixlight errors, %zu OSMesa errors",
                   st.setup_errors, st.osm_errors);
        printf(", %zu excluded\n", st.excluded_samples);
        for (j = 0; j < NX; j++) {
            if (!st.excluded[j]) continue;
            printf("     excluded %6zu  %s\n", st.excluded[j], x_name[j]);
            total_excl[j] += st.excluded[j];
        }
        if (st.excluded_samples > st.excluded[X_D7])
            printf("     excluded samples vs the Mesa model: max %.4f/255\n",
                   st.model_max);
        printf("   %-24s %8s %8s %9s\n", "pair", "max", "p99.9",
               "% equal");
        for (j = 0; j < NPAIR; j++) {
            pstat *p = &st.p[j];
            mx[j] = p->max;
            pp[j] = p999(p);
            eq[j] = p->n ? 100.0 * (double)p->equal / (double)p->n : 100.0;
            printf("   %-24s %8.3f %8.3f %9.3f\n", pair_name[j], mx[j], pp[j],
                   eq[j]);
        }
        if (st.osm_errors || st.setup_errors) {
            printf("   FAIL: %s errors\n", st.osm_errors ? "OSMesa"
                                                         : "fixlight");
            ok = 0;
        }
        if (!st.samples) {
            printf("   FAIL: no sample compared\n");
            ok = 0;
        }
        if (!(mx[P_OSM_REF] <= BUDGET_OSM_REF)) {
            printf("   FAIL: OSMesa is %.3f/255 off the reference on a "
                   "sample no documented departure explains; find out why "
                   "and document it (docs/osmesa-differences.md)\n",
                   mx[P_OSM_REF]);
            worst("OSMesa vs reference", &st.p[P_OSM_REF]);
            ok = 0;
        }
        if (!(st.model_max <= BUDGET_MODEL)) {
            printf("   FAIL: an excluded sample is %.3f/255 off the Mesa "
                   "model of its departure (V %.9g %.9g %.9g n %.9g %.9g "
                   "%.9g: OSMesa %.6f, model %.6f): the documented "
                   "departure changed\n", st.model_max, st.model_pos[0],
                   st.model_pos[1], st.model_pos[2], st.model_nrm[0],
                   st.model_nrm[1], st.model_nrm[2], st.model_osm,
                   st.model_ref);
            ok = 0;
        }
        if (!(mx[P_FIX_OSM] <= BUDGET_MAX && eq[P_FIX_OSM] >= BUDGET_EQUAL)) {
            printf("   FAIL: fixlight vs OSMesa over budget\n");
            worst("fixlight vs OSMesa", &st.p[P_FIX_OSM]);
            ok = 0;
        } else if (verbose) {
            worst("fixlight vs OSMesa", &st.p[P_FIX_OSM]);
            worst("OSMesa vs reference", &st.p[P_OSM_REF]);
        }
        judged++;
        printf("   budget: %s\n", ok ? "ok" : "FAIL");
        if (!ok) fails++;
        for (j = 0; j < NPAIR; j++) free(st.p[j].err);
    }
    printf("\nexcluded in all:");
    for (i = 0; i < NX; i++)
        printf(" %s %zu%s", i == X_D1 ? "D1" : i == X_D4 ? "D4" : "D7", total_excl[i], i + 1 < NX ? "," : "");
    printf("\n%d categories judged, %d over budget: %s\n", judged, fails,
           fails ? "FAIL" : "PASS");
    osm_shutdown();
    return fails ? 1 : 0;
}
#endif
