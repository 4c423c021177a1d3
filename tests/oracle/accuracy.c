/*
 * accuracy.c - the accuracy budget: the library against the double
 * reference (tests/oracle/ref_lighting.c) over every category of tests/oracle/scene_gen.c.
 *
 * For each category every sample is lit by both (scene_to_fxl ->
 * fxl_compile -> fxl_shade; ref_shade) and every channel (R G B A, front,
 * and back when two-sided) is compared in units of 1/255:
 *   max      largest |fix - ref| * 255
 *   p99.9    99.9th percentile of the same
 *   % equal  share of channels where round(255 fix) == round(255 ref)
 * Budget, every category: max <= 1.0, p99.9 <= 0.5, % equal >= 99.5.
 * Exit status 1 when any category is over budget, 2 on a usage error.
 *
 * Usage: test_accuracy [--category NAME]... [--verbose] [--markdown FILE]
 *                      [--scale X] [--seed N] [--list] [--no-normalize]
 * --no-normalize lights with normalisation off (fxl_normalize_enable(st, 0):
 * the method that trusts the normals to be unit; make chart measures it),
 * every sample's normal made unit first (on the Q16.16 grid) for both.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "fixlight/fixlight.h"
#include "oracle/ref_lighting.h"
#include "scene/scene.h"
#include "scene/scene_fxl.h"
#include "oracle/scene_gen.h"
#include "oracle/fxl_scene.h"

#define BUDGET_MAX 1.0
#define BUDGET_P999 0.5
#define BUDGET_EQUAL 99.5

typedef struct {
    /* every channel's error, 1/255 units */
    float *err;
    size_t nerr, cap;
    size_t samples, channels, equal;
    size_t setup_errors, shade_errors;
    /* the worst channel seen */
    double max;
    int have_worst;
    int worst_channel; /* 0..3 front RGBA, 4..7 back RGBA */
    scene worst_scene;
    scene_sample worst_sample;
    double worst_fix[8], worst_ref[8];
    int verbose;
} stats;

static const char *const CHANNEL_NAMES[8] = {
    "front R", "front G", "front B", "front A",
    "back R", "back G", "back B", "back A"
};

static int no_normalize; /* --no-normalize */

/* The sample as lit: as generated, or with --no-normalize its normal made
 * unit length (in double, then rounded to the Q16.16 grid; a zero normal
 * stays zero), the only normals that method is meant for. */
static const scene_sample *use_sample(const scene_sample *s, scene_sample *tmp)
{
    double l;
    int k;

    if (!no_normalize)
        return s;
    *tmp = *s;
    l = sqrt(s->normal[0] * s->normal[0] + s->normal[1] * s->normal[1] +
             s->normal[2] * s->normal[2]);
    for (k = 0; k < 3; k++)
        tmp->normal[k] = l > 0.0 ? gen_q16(s->normal[k] / l) : 0.0;
    return tmp;
}

static void push_err(stats *st, double e)
{
    if (st->nerr == st->cap) {
        size_t cap = st->cap ? st->cap * 2 : 65536;
        float *p = realloc(st->err, cap * sizeof *p);
        if (p == NULL) {
            fprintf(stderr, "test_accuracy: out of memory\n");
            exit(2);
        }
        st->err = p;
        st->cap = cap;
    }
    st->err[st->nerr++] = (float)e;
}

/* Lights one sample with the library and the reference: fix[8], ref[8]
 * (front RGBA, back RGBA). Returns 0 when the library reported an error. */
static int shade_both(const scene *sc, const scene_sample *s, double fix[8],
                      double ref[8])
{
    fxl_state fs;
    fxl_program prog;
    fxl_vec3 p, nn;
    fxl_color vc, f, b;
    scene_sample unit;

    s = use_sample(s, &unit);
    if (scene_to_fxl(sc, &fs) != FXL_OK ||
        (no_normalize && fxl_normalize_enable(&fs, 0) != FXL_OK) ||
        fxl_compile(&fs, &prog) != FXL_OK)
        return 0;
    scene_sample_fxl(s, &p, &nn, &vc);
    if (fxl_shade(&prog, &p, &nn, &vc, &f, &b) != FXL_OK)
        return 0;
    ref_shade(sc, s->pos, s->normal, s->color, ref, ref + 4);
    fix[0] = f.r / 65536.0;
    fix[1] = f.g / 65536.0;
    fix[2] = f.b / 65536.0;
    fix[3] = f.a / 65536.0;
    fix[4] = b.r / 65536.0;
    fix[5] = b.g / 65536.0;
    fix[6] = b.b / 65536.0;
    fix[7] = b.a / 65536.0;
    return 1;
}

/* A build with FXL_MAX_LIGHTS < 8 (make variants) has no slot for lights
 * FXL_MAX_LIGHTS..7: they are disabled for the library and the reference
 * alike, so both still light the same scene. No-op in a default build. */
static const scene *fit_lights(const scene *sc, scene *tmp)
{
    int i, unfit = 0;

    for (i = FXL_MAX_LIGHTS; i < SCENE_MAX_LIGHTS; i++)
        unfit |= sc->light[i].enabled;
    if (!unfit)
        return sc;
    *tmp = *sc;
    for (i = FXL_MAX_LIGHTS; i < SCENE_MAX_LIGHTS; i++)
        tmp->light[i].enabled = 0;
    return tmp;
}

static void each_scene(const scene *sc, const scene_sample *s, size_t n,
                       void *ctx)
{
    stats *st = ctx;
    fxl_state fs;
    fxl_program prog;
    size_t i;
    int nch = sc->two_side ? 8 : 4;
    scene fitted;

    sc = fit_lights(sc, &fitted);

    if (scene_to_fxl(sc, &fs) != FXL_OK ||
        (no_normalize && fxl_normalize_enable(&fs, 0) != FXL_OK) ||
        fxl_compile(&fs, &prog) != FXL_OK) {
        st->setup_errors++;
        return;
    }
    for (i = 0; i < n; i++) {
        fxl_vec3 p, nn;
        fxl_color vc, f, b;
        double ref[8], fix[8];
        int k;
        scene_sample unit;
        const scene_sample *si = use_sample(&s[i], &unit);

        scene_sample_fxl(si, &p, &nn, &vc);
        if (fxl_shade(&prog, &p, &nn, &vc, &f, &b) != FXL_OK) {
            st->shade_errors++;
            continue;
        }
        ref_shade(sc, si->pos, si->normal, si->color, ref, ref + 4);
        fix[0] = f.r / 65536.0;
        fix[1] = f.g / 65536.0;
        fix[2] = f.b / 65536.0;
        fix[3] = f.a / 65536.0;
        fix[4] = b.r / 65536.0;
        fix[5] = b.g / 65536.0;
        fix[6] = b.b / 65536.0;
        fix[7] = b.a / 65536.0;

        st->samples++;
        for (k = 0; k < nch; k++) {
            double e = fabs(fix[k] - ref[k]) * 255.0;
            if (!(e == e)) /* NaN in the reference: count as a huge error */
                e = 1e9;
            push_err(st, e);
            st->channels++;
            if (round(255.0 * fix[k]) == round(255.0 * ref[k]))
                st->equal++;
            if (!st->have_worst || e > st->max) {
                st->have_worst = 1;
                st->max = e;
                st->worst_channel = k;
                st->worst_scene = *sc;
                st->worst_sample = *si;
                memcpy(st->worst_fix, fix, sizeof fix);
                memcpy(st->worst_ref, ref, sizeof ref);
                if (!sc->two_side) {
                    memcpy(st->worst_fix + 4, fix, 4 * sizeof *fix);
                    memcpy(st->worst_ref + 4, ref, 4 * sizeof *ref);
                }
            }
        }
    }
}

static int cmp_float(const void *a, const void *b)
{
    float x = *(const float *)a, y = *(const float *)b;
    return (x > y) - (x < y);
}

/* ---- printing a scene in scene-file syntax ----------------------------- */

static void print_worst(FILE *o, const char *name, const stats *st)
{
    const scene_sample *s = &st->worst_sample;
    const double *f = st->worst_fix, *r = st->worst_ref;

    if (!st->have_worst)
        return;
    fprintf(o, "--- worst sample of %s: %.4f/255 on %s\n", name, st->max,
            CHANNEL_NAMES[st->worst_channel]);
    scene_print(o, &st->worst_scene);
    /* the samples-file line (a vertex colour only with colour material) */
    fprintf(o, "# sample: X Y Z NX NY NZ%s\n",
            st->worst_scene.color_material != SCENE_CM_NONE ? " R G B A" : "");
    fprintf(o, "# %.17g %.17g %.17g %.17g %.17g %.17g", s->pos[0], s->pos[1],
            s->pos[2], s->normal[0], s->normal[1], s->normal[2]);
    if (st->worst_scene.color_material != SCENE_CM_NONE)
        fprintf(o, " %.17g %.17g %.17g %.17g", s->color[0], s->color[1],
                s->color[2], s->color[3]);
    fprintf(o, "\n");
    fprintf(o, "# front fix %.6f %.6f %.6f %.6f  ref %.6f %.6f %.6f %.6f\n",
            f[0], f[1], f[2], f[3], r[0], r[1], r[2], r[3]);
    if (st->worst_scene.two_side)
        fprintf(o, "# back  fix %.6f %.6f %.6f %.6f  ref %.6f %.6f %.6f %.6f\n",
                f[4], f[5], f[6], f[7], r[4], r[5], r[6], r[7]);
    {
        /* each light alone (and none), to see which one differs */
        int li, face = st->worst_channel >= 4 ? 4 : 0;
        for (li = -1; li < SCENE_MAX_LIGHTS; li++) {
            scene one = st->worst_scene;
            double fx[8], rf[8];
            int j;
            if (li >= 0 && !one.light[li].enabled)
                continue;
            for (j = 0; j < SCENE_MAX_LIGHTS; j++)
                if (j != li)
                    one.light[j].enabled = 0;
            if (!shade_both(&one, s, fx, rf))
                continue;
            if (li < 0)
                fprintf(o, "# no light:  ");
            else
                fprintf(o, "# light %d alone:", li);
            fprintf(o, " fix %.6f %.6f %.6f %.6f  ref %.6f %.6f %.6f %.6f"
                       "  (%s)\n", fx[face], fx[face + 1], fx[face + 2],
                    fx[face + 3], rf[face], rf[face + 1], rf[face + 2],
                    rf[face + 3], face ? "back" : "front");
        }
    }
    {
        /* the unclamped reference, for the face of the worst channel */
        double pr[4], se[4];
        int face = st->worst_channel >= 4 ? 1 : 0;
        ref_light_face(&st->worst_scene, face, s->pos, s->normal, s->color,
                       pr, se);
        fprintf(o, "# unclamped ref (%s) primary %.9g %.9g %.9g %.9g"
                   "  secondary %.9g %.9g %.9g\n",
                face ? "back" : "front", pr[0], pr[1], pr[2], pr[3], se[0],
                se[1], se[2]);
    }
}

/* ---- main ----------------------------------------------------------------- */
typedef struct {
    const char *name;
    size_t samples, channels;
    double max, p999, equal_pct;
    int ok;
    size_t setup_errors, shade_errors;
} row;

static void usage(void)
{
    fprintf(stderr,
            "usage: test_accuracy [--category NAME]... [--verbose] "
            "[--markdown FILE] [--scale X] [--seed N] [--list] [--no-normalize]\n");
    exit(2);
}

int main(int argc, char **argv)
{
    int ncat = gen_category_count();
    int *want = calloc((size_t)ncat, sizeof *want);
    int any_selected = 0, verbose = 0, i, c, failed = 0;
    const char *markdown = NULL;
    double scale = 1.0;
    uint64_t seed = 0;
    row *rows = calloc((size_t)ncat, sizeof *rows);
    int nrows = 0;
    clock_t t0 = clock();

    if (want == NULL || rows == NULL)
        return 2;
    for (i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--category") == 0 && i + 1 < argc) {
            c = gen_category_find(argv[++i]);
            if (c < 0) {
                fprintf(stderr, "test_accuracy: unknown category '%s' "
                                "(--list shows them)\n", argv[i]);
                return 2;
            }
            want[c] = 1;
            any_selected = 1;
        } else if (strcmp(argv[i], "--no-normalize") == 0) {
            no_normalize = 1;
        } else if (strcmp(argv[i], "--verbose") == 0) {
            verbose = 1;
        } else if (strcmp(argv[i], "--markdown") == 0 && i + 1 < argc) {
            markdown = argv[++i];
        } else if (strcmp(argv[i], "--scale") == 0 && i + 1 < argc) {
            scale = atof(argv[++i]);
            if (!(scale > 0.0))
                usage();
        } else if (strcmp(argv[i], "--seed") == 0 && i + 1 < argc) {
            seed = strtoull(argv[++i], NULL, 0);
        } else if (strcmp(argv[i], "--list") == 0) {
            for (c = 0; c < ncat; c++)
                printf("%-18s %s\n", gen_category_name(c),
                       gen_category_description(c));
            return 0;
        } else {
            usage();
        }
    }

    printf("accuracy budget: max <= %.1f, p99.9 <= %.1f, equal >= %.1f%% "
           "(units of 1/255)\n", BUDGET_MAX, BUDGET_P999, BUDGET_EQUAL);
    printf("%-18s %8s %9s %8s %8s %8s  %s\n", "category", "samples",
           "channels", "max", "p99.9", "%equal", "result");

    for (c = 0; c < ncat; c++) {
        stats st;
        row *rw;
        if (any_selected && !want[c])
            continue;
        memset(&st, 0, sizeof st);
        st.verbose = verbose;
        gen_category(c, seed, scale, each_scene, &st);

        rw = &rows[nrows++];
        rw->name = gen_category_name(c);
        rw->samples = st.samples;
        rw->channels = st.channels;
        rw->max = st.max;
        rw->setup_errors = st.setup_errors;
        rw->shade_errors = st.shade_errors;
        if (st.nerr > 0) {
            size_t idx = (size_t)ceil(0.999 * (double)st.nerr);
            qsort(st.err, st.nerr, sizeof *st.err, cmp_float);
            if (idx < 1)
                idx = 1;
            rw->p999 = st.err[idx - 1];
            rw->equal_pct = 100.0 * (double)st.equal / (double)st.channels;
        }
        rw->ok = st.nerr > 0 && st.setup_errors == 0 && st.shade_errors == 0 &&
                 rw->max <= BUDGET_MAX && rw->p999 <= BUDGET_P999 &&
                 rw->equal_pct >= BUDGET_EQUAL;
        printf("%-18s %8zu %9zu %8.4f %8.4f %8.3f  %s\n", rw->name,
               rw->samples, rw->channels, rw->max, rw->p999, rw->equal_pct,
               rw->ok ? "ok" : "OVER BUDGET");
        if (!rw->ok) {
            failed = 1;
            if (st.setup_errors)
                printf("  %zu scenes failed scene_to_fxl/fxl_compile\n",
                       st.setup_errors);
            if (st.shade_errors)
                printf("  %zu samples failed fxl_shade\n", st.shade_errors);
            if (rw->max > BUDGET_MAX)
                printf("  max %.4f > %.1f\n", rw->max, BUDGET_MAX);
            if (rw->p999 > BUDGET_P999)
                printf("  p99.9 %.4f > %.1f\n", rw->p999, BUDGET_P999);
            if (rw->equal_pct < BUDGET_EQUAL)
                printf("  equal %.3f%% < %.1f%%\n", rw->equal_pct,
                       BUDGET_EQUAL);
        }
        if (verbose) {
            static const double edges[] = { 0.01, 0.05, 0.1, 0.25, 0.5, 1.0 };
            size_t j, cnt[7] = { 0 };
            int b;
            printf("  %s\n  error histogram:", gen_category_description(c));
            for (j = 0; j < st.nerr; j++) {
                for (b = 0; b < 6 && st.err[j] > edges[b]; b++)
                    ;
                cnt[b]++;
            }
            for (b = 0; b < 7; b++)
                printf(" %s%.2f:%zu", b < 6 ? "<=" : ">",
                       edges[b < 6 ? b : 5], cnt[b]);
            printf("\n");
        }
        /* the worst sample, to debug from: always when over budget */
        if (st.have_worst && (verbose || !rw->ok))
            print_worst(stdout, rw->name, &st);
        free(st.err);
    }

    printf("time %.1f s\n", (double)(clock() - t0) / CLOCKS_PER_SEC);

    if (markdown != NULL) {
        FILE *o = fopen(markdown, "w");
        if (o == NULL) {
            perror(markdown);
            return 2;
        }
        fprintf(o, "| category | samples | channels | max error (1/255) | "
                   "p99.9 (1/255) | equal after 8-bit rounding | budget |\n");
        fprintf(o, "|---|---:|---:|---:|---:|---:|---|\n");
        for (i = 0; i < nrows; i++)
            fprintf(o, "| %s | %zu | %zu | %.4f | %.4f | %.3f %% | %s |\n",
                    rows[i].name, rows[i].samples, rows[i].channels,
                    rows[i].max, rows[i].p999, rows[i].equal_pct,
                    rows[i].ok ? "ok" : "**over**");
        fprintf(o, "\nBudget per category: max <= %.1f/255, p99.9 <= %.1f/255, "
                   ">= %.1f %% of channels equal after rounding to 8 bits.\n",
                BUDGET_MAX, BUDGET_P999, BUDGET_EQUAL);
        fclose(o);
    }

    if (failed)
        printf("test_accuracy: OVER BUDGET\n");
    free(rows);
    free(want);
    return failed ? 1 : 0;
}
