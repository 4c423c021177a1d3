/*
 * worst_search.c - a search for the largest error of the library against the
 * double reference (tests/oracle/ref_lighting.c), inside the budget domain
 * (tests/oracle/budget_domain.h, docs/fuzzing.md), per accuracy category of
 * tests/oracle/scene_gen.c and for "general" (the general shading path:
 * two-sided, colour material, separate specular, any attenuation).
 *
 * Random sampling (build/test_accuracy) measures the typical error; it
 * rarely lands where the error peaks. Here every input of a scene and one
 * sample is a coordinate (every colour channel of the model, both materials
 * and each enabled light, light positions and w, spot direction, exponent,
 * cutoff, the attenuation factors, shininess, the local-viewer flag, and
 * the vertex position, normal and colour), and a hill climb maximises
 * max_channel |fix - ref| * 255:
 *   - starts: the generator's samples of the category, the K worst first
 *     (and random ones of them on later restarts);
 *   - moves: one to three coordinates changed by a few Q16.16 steps, a
 *     relative or an absolute Gaussian step (scales 1e-6 .. 1), or a special
 *     value (0, 1, the range's ends, the flag's other value); a move is kept
 *     when the error does not decrease; a restart after `stall` moves
 *     without gain;
 *   - then coordinate descent: every coordinate in turn, +-2^j Q16.16 steps
 *     (j = 0..24), kept while the error grows.
 * Every candidate is rounded to the Q16.16 grid first (gen_q16, as
 * tests/oracle/accuracy.c's inputs are) so the library and the reference
 * light exactly the same numbers and the error is the computation's, and it
 * is rejected unless it is valid (GL ranges), in the budget domain, and
 * still in its category (the category's defining property: e.g. grazing
 * keeps |n.L0| <= 0.2, near_light keeps light 0 within 0.1 of the vertex;
 * see cat_ok()).
 *
 * Deterministic: a fixed seed and a fixed number of evaluations give the
 * same result every run (its own splitmix64; no clock unless --seconds).
 *
 * Usage:
 *   worst_search                      the bounded test of `make test`: replay
 *                                     tests/data/worst/ and a short search;
 *                                     exit 1 when any error > 1/255 (the
 *                                     budget) or > the category's bound
 *   worst_search --search [--seconds S | --evals N] [--seed N]
 *                [--category NAME]... [--write DIR] [--scale X]
 *                                     a longer search (make worst-search);
 *                                     --write DIR keeps each category's worst
 *                                     as DIR/NAME.scene + DIR/NAME.samples
 *                                     when it beats the file already there
 *   worst_search --replay DIR         replay DIR's NAME.scene/.samples only
 *   --bounds FILE                     the bound per category (default
 *                                     tests/data/error_bound.tab)
 *   --ratio                           climb error / the document's formula
 *                                     for the input instead of the error:
 *                                     a search against the per-input bound
 * The bound of docs/error-bound.md: every input evaluated (search and
 * replay) that meets the document's hypotheses H1-H6
 * (tests/oracle/error_bound.c) must stay under its category's bound; the
 * "in-hyp" column is the worst of those.
 * The regression files are ordinary scene and samples files
 * (docs/scene-format.md): `host_sim eval NAME.scene NAME.samples` lights them
 * too. A file whose first line is "# expect: over-budget" is a known library
 * finding kept as a regression: its error is reported, not failed.
 */
#include <dirent.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "fixlight/fixlight.h"
#include "oracle/budget_domain.h"
#include "oracle/error_bound.h"
#include "oracle/fxl_scene.h"
#include "oracle/ref_lighting.h"
#include "oracle/scene_gen.h"
#include "scene/scene.h"
#include "scene/scene_fxl.h"
#include "scene/scene_parse.h"

#define BUDGET 1.0 /* 1/255 units */
#define WORST_DIR "tests/data/worst"
#define NSTART 8   /* starting points kept per category */

/* ---- PRNG: splitmix64 (the generator's, its own state) ------------------ */
typedef struct {
    uint64_t s;
} rng;

static uint64_t rng_next(rng *r)
{
    uint64_t z = (r->s += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
}

static double u01(rng *r)
{
    return (double)(rng_next(r) >> 11) * (1.0 / 9007199254740992.0);
}

static int below(rng *r, int n)
{
    return (int)(u01(r) * n);
}

static double gauss(rng *r)
{
    double u = u01(r), v = u01(r);
    if (u < 1e-300)
        u = 1e-300;
    return sqrt(-2.0 * log(u)) * cos(6.283185307179586 * v);
}

/* ---- a point of the search: one scene and one sample --------------------- */
typedef struct {
    scene sc;
    scene_sample s;
} point;

enum {
    K_COLOUR, K_POS, K_W, K_DIR, K_EXP, K_CUTOFF, K_ATT, K_SHINE,
    K_VPOS, K_NORMAL, K_VCOLOUR, K_FLAG
};

typedef struct {
    size_t off; /* byte offset of the double (or int for K_FLAG) in point */
    int kind;
} coord;

#define MAX_COORDS 400

typedef struct {
    coord c[MAX_COORDS];
    int n;
} coords;

static void add(coords *cs, const point *p, const void *field, int kind)
{
    if (cs->n < MAX_COORDS) {
        cs->c[cs->n].off = (size_t)((const char *)field - (const char *)p);
        cs->c[cs->n].kind = kind;
        cs->n++;
    }
}

static void add_n(coords *cs, const point *p, const double *v, int n, int kind)
{
    int k;
    for (k = 0; k < n; k++)
        add(cs, p, &v[k], kind);
}

/* Every input that matters for p: the enabled lights, the back material
 * only when two-sided, the vertex colour only with colour material, the
 * normal only when not a zero_normal sample. Alpha: only the diffuse
 * material's (the lit alpha). */
static void list_coords(const point *p, int keep_zero_normal, coords *cs)
{
    const scene *sc = &p->sc;
    int i, f;
    cs->n = 0;
    add_n(cs, p, sc->model_ambient, 3, K_COLOUR);
    add(cs, p, &sc->local_viewer, K_FLAG);
    for (f = 0; f < (sc->two_side ? 2 : 1); f++) {
        const scene_material *m = &sc->material[f];
        add_n(cs, p, m->ambient, 3, K_COLOUR);
        add_n(cs, p, m->diffuse, 4, K_COLOUR);
        add_n(cs, p, m->specular, 3, K_COLOUR);
        add_n(cs, p, m->emission, 3, K_COLOUR);
        add(cs, p, &m->shininess, K_SHINE);
    }
    for (i = 0; i < SCENE_MAX_LIGHTS; i++) {
        const scene_light *l = &sc->light[i];
        if (!l->enabled)
            continue;
        add_n(cs, p, l->ambient, 3, K_COLOUR);
        add_n(cs, p, l->diffuse, 3, K_COLOUR);
        add_n(cs, p, l->specular, 3, K_COLOUR);
        add_n(cs, p, l->position, 3, K_POS);
        add(cs, p, &l->position[3], K_W);
        add_n(cs, p, l->spot_direction, 3, K_DIR);
        add(cs, p, &l->spot_exponent, K_EXP);
        add(cs, p, &l->spot_cutoff, K_CUTOFF);
        add_n(cs, p, l->attenuation, 3, K_ATT);
    }
    add_n(cs, p, p->s.pos, 3, K_VPOS);
    if (!keep_zero_normal)
        add_n(cs, p, p->s.normal, 3, K_NORMAL);
    if (sc->color_material != SCENE_CM_NONE)
        add_n(cs, p, p->s.color, 4, K_VCOLOUR);
}

static double *dfield(point *p, const coord *c)
{
    return (double *)(void *)((char *)p + c->off);
}

/* ---- the categories' defining properties --------------------------------- */
static double dot3(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static double unit3(const double v[3], double out[3])
{
    double len = sqrt(dot3(v, v));
    int k;
    for (k = 0; k < 3; k++)
        out[k] = len > 0.0 ? v[k] / len : 0.0;
    return len;
}

/* unit vector to light l from V (the reference's L) and the distance (0 for
 * a directional light) */
static double to_light(const scene_light *l, const double V[3], double L[3])
{
    double v[3];
    int k;
    if (l->position[3] == 0.0) {
        unit3(l->position, L);
        return 0.0;
    }
    for (k = 0; k < 3; k++)
        v[k] = l->position[k] / l->position[3] - V[k];
    return unit3(v, L);
}

static int colours_within(const point *p, double lo, double hi)
{
    const scene *sc = &p->sc;
    const double *v[5];
    int i, f, j, k;
    for (k = 0; k < 3; k++)
        if (sc->model_ambient[k] < lo || sc->model_ambient[k] > hi)
            return 0;
    for (f = 0; f < 2; f++) {
        const scene_material *m = &sc->material[f];
        v[0] = m->ambient; v[1] = m->diffuse; v[2] = m->specular; v[3] = m->emission;
        for (j = 0; j < 4; j++)
            for (k = 0; k < 3; k++)
                if (v[j][k] < lo || v[j][k] > hi)
                    return 0;
    }
    for (i = 0; i < SCENE_MAX_LIGHTS; i++) {
        const scene_light *l = &sc->light[i];
        if (!l->enabled)
            continue;
        v[0] = l->ambient; v[1] = l->diffuse; v[2] = l->specular;
        for (j = 0; j < 3; j++)
            for (k = 0; k < 3; k++)
                if (v[j][k] < lo || v[j][k] > hi)
                    return 0;
    }
    return 1;
}

/* Search categories: the generator's, then "general". */
#define NGEN 13
static const char *const CAT_NAMES[] = {
    "typical", "grazing", "high_shininess", "low_shininess", "spot_edge",
    "far_bright", "near_light", "zero_normal", "wide_colours", "two_sided",
    "separate_specular", "color_material", "huge_coords", "general"
};
#define NCAT ((int)(sizeof CAT_NAMES / sizeof CAT_NAMES[0]))

static int cat_find(const char *name)
{
    int c;
    for (c = 0; c < NCAT; c++)
        if (strcmp(CAT_NAMES[c], name) == 0)
            return c;
    return -1;
}

/* 1 when p still has the property that defines category c (as its
 * generator in tests/oracle/scene_gen.c makes it). */
static int cat_ok(int c, const point *p)
{
    const scene *sc = &p->sc;
    const scene_light *l0 = &sc->light[0];
    double L[3], n[3], d;
    int i;
    const char *name = CAT_NAMES[c];

    if (strcmp(name, "typical") == 0)
        return colours_within(p, 0.0, 1.0);
    if (strcmp(name, "grazing") == 0) {
        if (!l0->enabled || unit3(p->s.normal, n) == 0.0)
            return 0;
        to_light(l0, p->s.pos, L);
        return fabs(dot3(n, L)) <= 0.2;
    }
    if (strcmp(name, "high_shininess") == 0)
        return sc->material[0].shininess >= 64.0 &&
               (!sc->two_side || sc->material[1].shininess >= 64.0);
    if (strcmp(name, "low_shininess") == 0)
        return sc->material[0].shininess <= 2.0 &&
               (!sc->two_side || sc->material[1].shininess <= 2.0);
    if (strcmp(name, "spot_edge") == 0) {
        double s[3];
        if (!l0->enabled || l0->spot_cutoff == 180.0)
            return 0;
        to_light(l0, p->s.pos, L);
        unit3(l0->spot_direction, s);
        return fabs(-dot3(L, s) - ref_cos_deg(l0->spot_cutoff)) <= 0.1;
    }
    if (strcmp(name, "far_bright") == 0) {
        int far = 0;
        for (i = 0; i < SCENE_MAX_LIGHTS; i++) {
            if (!sc->light[i].enabled || sc->light[i].position[3] == 0.0)
                continue;
            if (to_light(&sc->light[i], p->s.pos, L) < 10.0)
                return 0;
            far = 1;
        }
        return far;
    }
    if (strcmp(name, "near_light") == 0) {
        if (!l0->enabled || l0->position[3] == 0.0)
            return 0;
        d = to_light(l0, p->s.pos, L);
        return d > 0.0 && d <= 0.1;
    }
    if (strcmp(name, "zero_normal") == 0)
        return p->s.normal[0] == 0.0 && p->s.normal[1] == 0.0 &&
               p->s.normal[2] == 0.0;
    if (strcmp(name, "wide_colours") == 0)
        return colours_within(p, -2.0, 3.0);
    if (strcmp(name, "two_sided") == 0)
        return sc->two_side;
    if (strcmp(name, "separate_specular") == 0)
        return sc->separate_specular;
    if (strcmp(name, "color_material") == 0)
        return sc->color_material != SCENE_CM_NONE;
    if (strcmp(name, "general") == 0)
        return sc->two_side && sc->separate_specular &&
               sc->color_material != SCENE_CM_NONE;
    return 1; /* huge_coords: anything */
}

/* ---- the error ------------------------------------------------------------ */
typedef struct {
    double err;       /* max over channels, 1/255; -1 outside the domain */
    int channel;      /* 0..3 front RGBA, 4..7 back RGBA */
    double fix[8], ref[8];
    const char *why;  /* why outside */
    int hyp;          /* meets docs/error-bound.md's hypotheses H1-H6 */
    const char *hyp_why;
    double bound_at;  /* the document's formula for this input (1/255), if hyp */
    double score;     /* what the climb maximises: err, or with --ratio
                       * err / bound_at (-1 outside the hypotheses) */
} result;

static int objective_ratio; /* --ratio */

/* per category: the worst error among the evaluated inputs that meet the
 * bound's hypotheses (the search climbs the budget's error; the bound is
 * checked on every input it evaluates on the way) */
static double hyp_worst[NCAT];
/* ... the largest err / bound_at (above 1: the per-input bound fails), and
 * the largest bound_at (above the category's bound: its supremum is wrong) */
static double ratio_worst[NCAT], bound_at_max[NCAT];
static int per_input_fails;

/* Set while a replay file marked "# expect: in-budget" is evaluated: its
 * samples are checked against the budget although the budget domain
 * leaves them out (a regression the library meets exactly where the
 * domain does not promise it). */
static int replay_past_domain;

static unsigned long long n_evals;

static int gl_valid(const scene *sc)
{
    int i, f;
    for (f = 0; f < 2; f++)
        if (!(sc->material[f].shininess >= 0.0 && sc->material[f].shininess <= 128.0))
            return 0;
    for (i = 0; i < SCENE_MAX_LIGHTS; i++) {
        const scene_light *l = &sc->light[i];
        if (!l->enabled)
            continue;
        if (l->enabled && i >= FXL_MAX_LIGHTS)
            return 0;
        if (!(l->spot_exponent >= 0.0 && l->spot_exponent <= 128.0))
            return 0;
        if (!((l->spot_cutoff >= 0.0 && l->spot_cutoff <= 90.0) ||
              l->spot_cutoff == 180.0))
            return 0;
        if (l->attenuation[0] < 0.0 || l->attenuation[1] < 0.0 ||
            l->attenuation[2] < 0.0 ||
            (l->attenuation[0] == 0.0 && l->attenuation[1] == 0.0 &&
             l->attenuation[2] == 0.0))
            return 0;
    }
    return 1;
}

/* The library and the reference on p (its numbers on the Q16.16 grid
 * already); c < 0: no category property. */
static void evaluate(const point *p, int c, result *r)
{
    fxl_state fs;
    fxl_program prog;
    fxl_vec3 pos, nrm;
    fxl_color vc, f, b;
    int k, nch = p->sc.two_side ? 8 : 4;

    n_evals++;
    r->err = -1.0;
    r->score = -1.0;
    r->why = "";
    r->hyp = 0;
    r->hyp_why = "";
    if (!gl_valid(&p->sc)) {
        r->why = "outside a GL range";
        return;
    }
    if (!replay_past_domain &&
        !in_budget_domain(&p->sc, p->s.pos, p->s.normal, p->s.color, &r->why))
        return;
    if (c >= 0 && !cat_ok(c, p)) {
        r->why = "outside its category";
        return;
    }
    if (scene_to_fxl(&p->sc, &fs) != FXL_OK || fxl_compile(&fs, &prog) != FXL_OK) {
        r->why = "scene_to_fxl/fxl_compile failed";
        r->err = r->score = 1e9; /* a valid scene must compile: report it */
        return;
    }
    scene_sample_fxl(&p->s, &pos, &nrm, &vc);
    if (fxl_shade(&prog, &pos, &nrm, &vc, &f, &b) != FXL_OK) {
        r->why = "fxl_shade failed";
        r->err = r->score = 1e9;
        return;
    }
    ref_shade(&p->sc, p->s.pos, p->s.normal, p->s.color, r->ref, r->ref + 4);
    r->fix[0] = f.r / 65536.0; r->fix[1] = f.g / 65536.0;
    r->fix[2] = f.b / 65536.0; r->fix[3] = f.a / 65536.0;
    r->fix[4] = b.r / 65536.0; r->fix[5] = b.g / 65536.0;
    r->fix[6] = b.b / 65536.0; r->fix[7] = b.a / 65536.0;
    r->err = 0.0;
    r->channel = 0;
    for (k = 0; k < nch; k++) {
        double e = fabs(r->fix[k] - r->ref[k]) * 255.0;
        if (!(e == e))
            e = 1e9;
        if (e > r->err) {
            r->err = e;
            r->channel = k;
        }
    }
    r->hyp = error_bound_hypotheses(&p->sc, p->s.pos, p->s.normal, p->s.color,
                                    prog.mant_bits, &r->hyp_why);
    r->bound_at = r->hyp ? error_bound_at(&p->sc, p->s.pos, p->s.normal, p->s.color,
                                          prog.mant_bits)
                         : 0.0;
    if (r->hyp && r->err > r->bound_at) {
        /* every evaluation, the replays' too; main() fails on any */
        if (per_input_fails++ < 3) {
            printf("  OVER THE PER-INPUT BOUND of docs/error-bound.md: %.4f/255 > %.4f/255\n",
                   r->err, r->bound_at);
            scene_print(stdout, &p->sc);
            printf("# sample: %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g\n",
                   p->s.pos[0], p->s.pos[1], p->s.pos[2], p->s.normal[0],
                   p->s.normal[1], p->s.normal[2], p->s.color[0], p->s.color[1],
                   p->s.color[2], p->s.color[3]);
        }
    }
    r->score = !objective_ratio ? r->err
               : r->hyp && r->bound_at > 0.0 ? r->err / r->bound_at : -1.0;
    if (c >= 0 && r->hyp) {
        if (r->err > hyp_worst[c])
            hyp_worst[c] = r->err;
        if (r->bound_at > 0.0 && r->err / r->bound_at > ratio_worst[c])
            ratio_worst[c] = r->err / r->bound_at;
        if (r->bound_at > bound_at_max[c])
            bound_at_max[c] = r->bound_at;
    }
}

/* ---- moves ------------------------------------------------------------------ */
static double clampd(double x, double lo, double hi)
{
    return x < lo ? lo : x > hi ? hi : x;
}

#define QMAX 32767.0

static double new_value(rng *r, int kind, double x)
{
    double u = u01(r), y;
    double scale = kind == K_POS || kind == K_VPOS ? 10.0 : kind == K_EXP ||
                   kind == K_SHINE ? 16.0 : kind == K_CUTOFF ? 10.0 : 1.0;

    if (kind == K_CUTOFF && x == 180.0)
        return u < 0.5 ? 90.0 * u01(r) : u < 0.75 ? 90.0 : 180.0;
    if (u < 0.35) {
        /* a few Q16.16 steps */
        double k = (double)((1 + below(r, 3)) << below(r, 13));
        y = x + (u01(r) < 0.5 ? -k : k) / 65536.0;
    } else if (u < 0.65) {
        y = x == 0.0 ? gauss(r) * scale * pow(10.0, -6.0 * u01(r))
                     : x * (1.0 + gauss(r) * pow(10.0, -6.0 * u01(r)));
    } else if (u < 0.9) {
        y = x + gauss(r) * scale * pow(10.0, -5.0 * u01(r));
    } else {
        switch (below(r, 6)) {
        case 0: y = 0.0; break;
        case 1: y = 1.0; break;
        case 2: y = -x; break;
        case 3: y = 1.0 / 65536.0; break;
        case 4: y = x * 2.0; break;
        default: y = x * 0.5; break;
        }
        if (kind == K_CUTOFF && below(r, 2))
            y = below(r, 2) ? 180.0 : 90.0;
        if ((kind == K_EXP || kind == K_SHINE) && below(r, 2))
            y = below(r, 2) ? 128.0 : 1.0 / 256.0;
    }
    switch (kind) {
    case K_EXP: case K_SHINE: y = clampd(y, 0.0, 128.0); break;
    case K_CUTOFF: y = y == 180.0 ? y : clampd(y, 0.0, 90.0); break;
    case K_ATT: y = clampd(y, 0.0, QMAX); break;
    default: y = clampd(y, -QMAX, QMAX); break;
    }
    return gen_q16(y);
}

static void mutate(rng *r, point *p, const coords *cs)
{
    int m = u01(r) < 0.7 ? 1 : 2 + below(r, 2), j;
    for (j = 0; j < m; j++) {
        const coord *c = &cs->c[below(r, cs->n)];
        if (c->kind == K_FLAG) {
            int *v = (int *)(void *)((char *)p + c->off);
            *v = !*v;
        } else {
            double *v = dfield(p, c);
            *v = new_value(r, c->kind, *v);
        }
    }
}

/* ---- starting points: the generator's samples ----------------------------- */
typedef struct {
    int cat;            /* search category */
    int general;        /* make the flags of the general path */
    rng r;
    point top[NSTART];  /* worst in-domain samples, largest first */
    double top_err[NSTART];
    int ntop;
    double random_max;  /* over every sample, as test_accuracy */
    double random_dom;  /* over the samples in the budget domain */
    size_t samples, in_domain;
} starts;

static void keep_start(starts *st, const point *p, double e)
{
    int i, j;
    for (i = 0; i < st->ntop && st->top_err[i] >= e; i++)
        ;
    if (i >= NSTART)
        return;
    j = st->ntop < NSTART ? st->ntop : NSTART - 1;
    for (; j > i; j--) {
        st->top[j] = st->top[j - 1];
        st->top_err[j] = st->top_err[j - 1];
    }
    st->top[i] = *p;
    st->top_err[i] = e;
    if (st->ntop < NSTART)
        st->ntop++;
}

/* The general path from any generated point: two-sided (the back material
 * the front one when the scene was one-sided), separate specular, colour
 * material (a random mode and face when there was none, a random vertex
 * colour in [-1, 2]). */
static void make_general(rng *r, point *p)
{
    int k;
    if (!p->sc.two_side)
        p->sc.material[1] = p->sc.material[0];
    p->sc.two_side = 1;
    p->sc.separate_specular = 1;
    if (p->sc.color_material == SCENE_CM_NONE) {
        p->sc.color_material = 1 + below(r, 5);
        p->sc.color_material_face = 1 + below(r, 3);
        for (k = 0; k < 4; k++)
            p->s.color[k] = gen_q16(-1.0 + 3.0 * u01(r));
    }
}

static void each_scene(const scene *sc, const scene_sample *s, size_t n, void *ctx)
{
    starts *st = ctx;
    size_t i;
    int j;
    for (i = 0; i < n; i++) {
        point p;
        result all, dom;
        p.sc = *sc;
        p.s = s[i];
        for (j = FXL_MAX_LIGHTS; j < SCENE_MAX_LIGHTS; j++)
            p.sc.light[j].enabled = 0;
        if (st->general)
            make_general(&st->r, &p);
        st->samples++;
        if (!st->general) {
            /* random sampling's max, as test_accuracy measures it */
            fxl_state fs;
            fxl_program prog;
            fxl_vec3 pos, nrm;
            fxl_color vc, f, b;
            double ref[8], fix[8];
            int k, nch = p.sc.two_side ? 8 : 4;
            if (scene_to_fxl(&p.sc, &fs) == FXL_OK && fxl_compile(&fs, &prog) == FXL_OK) {
                scene_sample_fxl(&p.s, &pos, &nrm, &vc);
                fxl_shade(&prog, &pos, &nrm, &vc, &f, &b);
                ref_shade(&p.sc, p.s.pos, p.s.normal, p.s.color, ref, ref + 4);
                fix[0] = f.r / 65536.0; fix[1] = f.g / 65536.0;
                fix[2] = f.b / 65536.0; fix[3] = f.a / 65536.0;
                fix[4] = b.r / 65536.0; fix[5] = b.g / 65536.0;
                fix[6] = b.b / 65536.0; fix[7] = b.a / 65536.0;
                for (k = 0; k < nch; k++) {
                    double e = fabs(fix[k] - ref[k]) * 255.0;
                    if (e > st->random_max)
                        st->random_max = e;
                }
            }
        }
        evaluate(&p, st->cat, &dom);
        (void)all;
        if (dom.err < 0.0 || dom.score < 0.0)
            continue;
        st->in_domain++;
        if (dom.err > st->random_dom)
            st->random_dom = dom.err;
        keep_start(st, &p, dom.score);
    }
}

static void gather_starts(starts *st, int c, double scale, uint64_t seed)
{
    memset(st, 0, sizeof *st);
    st->cat = c;
    st->r.s = seed ^ (0xabcdef12345ull * (uint64_t)(c + 1));
    if (c < NGEN) {
        gen_category(gen_category_find(CAT_NAMES[c]), 0, scale, each_scene, st);
    } else {
        /* general: from the categories whose inputs are extreme */
        static const char *const from[] = { "color_material", "near_light",
                                            "far_bright", "two_sided",
                                            "separate_specular" };
        size_t i;
        st->general = 1;
        for (i = 0; i < sizeof from / sizeof from[0]; i++)
            gen_category(gen_category_find(from[i]), 0, scale, each_scene, st);
    }
}

/* ---- the climb ------------------------------------------------------------------ */
typedef struct {
    point best;
    result best_r;
    int have;
    unsigned long long evals;
} found;

static void consider(found *fd, const point *p, const result *r)
{
    if (r->score >= 0.0 && (!fd->have || r->score > fd->best_r.score)) {
        fd->best = *p;
        fd->best_r = *r;
        fd->have = 1;
    }
}

/* coordinate descent on cur (error *e): each coordinate +-2^j steps */
static void polish(point *cur, result *cr, int c, int keep_zero_normal,
                   unsigned long long limit)
{
    coords cs;
    int improved = 1, rounds = 0;
    list_coords(cur, keep_zero_normal, &cs);
    while (improved && rounds++ < 4 && n_evals < limit) {
        int i;
        improved = 0;
        for (i = 0; i < cs.n && n_evals < limit; i++) {
            int j, sgn;
            if (cs.c[i].kind == K_FLAG)
                continue;
            for (j = 0; j <= 24 && n_evals < limit; j++) {
                for (sgn = -1; sgn <= 1; sgn += 2) {
                    point q = *cur;
                    result qr;
                    double *v = dfield(&q, &cs.c[i]);
                    double old = *v;
                    *v = gen_q16(old + sgn * ldexp(1.0, j - 16));
                    if (*v == old)
                        continue;
                    evaluate(&q, c, &qr);
                    if (qr.score > cr->score) {
                        *cur = q;
                        *cr = qr;
                        improved = 1;
                    }
                }
            }
        }
    }
}

/* A search of category c: `evals` evaluations (or until `deadline`, a
 * clock() value, when nonzero). */
static void search(int c, const starts *st, uint64_t seed, unsigned long long evals,
                   clock_t deadline, found *fd)
{
    rng r;
    unsigned long long start = n_evals, limit = n_evals + evals;
    int restart = 0;
    int zero_normal = strcmp(CAT_NAMES[c], "zero_normal") == 0;

    memset(fd, 0, sizeof *fd);
    r.s = seed * 0x2545f4914f6cdd1dull + (uint64_t)c;
    if (st->ntop == 0)
        return;
    for (; deadline ? clock() < deadline : n_evals < limit; restart++) {
        point cur = st->top[restart < st->ntop ? restart : below(&r, st->ntop)];
        result cr;
        coords cs;
        int stall = 0;
        unsigned long long rlimit = deadline ? n_evals + 200000 : limit;
        evaluate(&cur, c, &cr);
        if (cr.score < 0.0)
            continue;
        /* restarts from the best found, half the time after the first round */
        if (restart >= st->ntop && fd->have && below(&r, 2)) {
            cur = fd->best;
            cr = fd->best_r;
        }
        while (stall < 3000 && n_evals < rlimit) {
            point q = cur;
            result qr;
            list_coords(&q, zero_normal, &cs);
            mutate(&r, &q, &cs);
            evaluate(&q, c, &qr);
            if (qr.score > cr.score) {
                cur = q;
                cr = qr;
                stall = 0;
            } else {
                if (qr.score == cr.score && qr.score >= 0.0) {
                    cur = q; /* drift on a plateau */
                    cr = qr;
                }
                stall++;
            }
            if (deadline && (n_evals & 1023) == 0 && clock() >= deadline)
                break;
        }
        polish(&cur, &cr, c, zero_normal, deadline ? n_evals + 20000 : limit);
        consider(fd, &cur, &cr);
        if (!deadline && n_evals >= limit)
            break;
    }
    fd->evals = n_evals - start;
}

/* ---- regression files ----------------------------------------------------------- */
static const char *const CHANNEL[8] = { "front R", "front G", "front B", "front A",
                                        "back R", "back G", "back B", "back A" };

static void print_sample(FILE *o, const point *p)
{
    fprintf(o, "%.17g %.17g %.17g %.17g %.17g %.17g", p->s.pos[0], p->s.pos[1],
            p->s.pos[2], p->s.normal[0], p->s.normal[1], p->s.normal[2]);
    if (p->sc.color_material != SCENE_CM_NONE)
        fprintf(o, " %.17g %.17g %.17g %.17g", p->s.color[0], p->s.color[1],
                p->s.color[2], p->s.color[3]);
    fprintf(o, "\n");
}

static void print_result(FILE *o, const char *prefix, const result *r)
{
    fprintf(o, "%s%.4f/255 on %s: library %.6f, reference %.6f\n", prefix,
            r->err, CHANNEL[r->channel], r->fix[r->channel], r->ref[r->channel]);
}

static int write_files(const char *dir, const char *name, const point *p,
                       const result *r, const char *how)
{
    char path[1024];
    FILE *o;
    snprintf(path, sizeof path, "%s/%s.scene", dir, name);
    if ((o = fopen(path, "w")) == NULL) {
        perror(path);
        return -1;
    }
    fprintf(o, "# worst input found by tests/oracle/worst_search.c for \"%s\" (%s)\n",
            name, how);
    print_result(o, "# ", r);
    fprintf(o, "# replayed by build/test_worst; also: host_sim eval %s.scene %s.samples\n",
            name, name);
    scene_print(o, &p->sc);
    fclose(o);
    snprintf(path, sizeof path, "%s/%s.samples", dir, name);
    if ((o = fopen(path, "w")) == NULL) {
        perror(path);
        return -1;
    }
    fprintf(o, "# X Y Z NX NY NZ%s\n",
            p->sc.color_material != SCENE_CM_NONE ? " R G B A" : "");
    print_sample(o, p);
    fclose(o);
    {
        /* the files must give back exactly this input */
        scene back;
        scene_sample *s = NULL;
        size_t n = 0;
        char err[SCENE_ERR_LEN], spath[1024];
        point q;
        result qr;
        snprintf(spath, sizeof spath, "%s/%s.scene", dir, name);
        if (scene_load(spath, &back, err, sizeof err) != 0 ||
            samples_load(path, &back, &s, &n, err, sizeof err) != 0 || n != 1) {
            fprintf(stderr, "worst_search: reading back %s: %s\n", spath, err);
            free(s);
            return -1;
        }
        q.sc = back;
        q.s = s[0];
        free(s);
        evaluate(&q, -1, &qr);
        if (qr.err != r->err || memcmp(qr.fix, r->fix, sizeof qr.fix) != 0) {
            fprintf(stderr, "worst_search: %s does not reproduce the input: "
                            "%.6f/255 read back, %.6f/255 found\n", spath, qr.err, r->err);
            return -1;
        }
    }
    return 0;
}

/* The largest error over the file's samples (-1 when it cannot be read;
 * *outside: samples outside the budget domain). */
static double replay_one(const char *dir, const char *name, int verbose,
                         int *expect_fail, int *outside, double *hyp_w)
{
    char spath[1024], mpath[1024], err[SCENE_ERR_LEN], line[256];
    scene sc;
    scene_sample *s = NULL;
    size_t n = 0, i;
    double worst = 0.0;
    FILE *f;

    *expect_fail = 0;
    *outside = 0;
    if (hyp_w)
        *hyp_w = -1.0; /* no sample meets the hypotheses */
    snprintf(spath, sizeof spath, "%s/%s.scene", dir, name);
    snprintf(mpath, sizeof mpath, "%s/%s.samples", dir, name);
    if ((f = fopen(spath, "r")) != NULL) {
        if (fgets(line, sizeof line, f)) {
            if (strncmp(line, "# expect: over-budget", 21) == 0)
                *expect_fail = 1;
            else if (strncmp(line, "# expect: outside-domain", 24) == 0)
                *expect_fail = 2; /* a documented limit: must stay outside */
            else if (strncmp(line, "# expect: in-budget", 19) == 0)
                *expect_fail = 3; /* checked past the domain */
        }
        fclose(f);
    }
    if (scene_load(spath, &sc, err, sizeof err) != 0 ||
        samples_load(mpath, &sc, &s, &n, err, sizeof err) != 0) {
        fprintf(stderr, "worst_search: %s\n", err);
        return -1.0;
    }
    for (i = 0; i < n; i++) {
        point p;
        result r;
        p.sc = sc;
        p.s = s[i];
        replay_past_domain = *expect_fail == 3;
        evaluate(&p, -1, &r);
        replay_past_domain = 0;
        if (r.err < 0.0) {
            if (*expect_fail != 2)
                fprintf(stderr, "worst_search: %s sample %zu is outside the budget "
                                "domain (%s)\n", mpath, i + 1, r.why);
            else if (verbose)
                printf("    outside the domain as documented: %s\n", r.why);
            (*outside)++;
            continue;
        }
        if (verbose) {
            print_result(stdout, "    ", &r);
            if (!r.hyp)
                printf("    (outside the bound's hypotheses: %s)\n", r.hyp_why);
        }
        if (r.err > worst)
            worst = r.err;
        if (hyp_w && r.hyp && r.err > *hyp_w)
            *hyp_w = r.err;
    }
    free(s);
    return worst;
}

/* ---- bounds (docs/error-bound.md) ---------------------------------------------- */
/* The bound per category in 1/255 from docs/error-bound.md, as
 * tests/data/error_bound.tab holds it (load_bounds()); every input the
 * search or a replay evaluates that meets the document's hypotheses must
 * stay under it. */
static double bounds[NCAT];

static int load_bounds(const char *path)
{
    int c;
    for (c = 0; c < NCAT; c++)
        if (error_bound_lookup(path, CAT_NAMES[c], &bounds[c]) != 0)
            return -1;
    return 0;
}

static double cat_bound(int c)
{
    return bounds[c];
}

/* ---- main ------------------------------------------------------------------------- */
static void usage(void)
{
    fprintf(stderr, "usage: worst_search [--search] [--seconds S | --evals N] [--seed N]\n"
                    "                    [--category NAME]... [--write DIR] [--scale X]\n"
                    "                    [--replay DIR] [--bounds FILE] [--ratio] [--verbose]\n");
    exit(2);
}

static int cmp_str(const void *a, const void *b)
{
    return strcmp(*(const char *const *)a, *(const char *const *)b);
}

/* replays every NAME.scene of dir; returns the number of failures */
static int replay_dir(const char *dir, int verbose, double *worst_by_cat)
{
    DIR *d = opendir(dir);
    struct dirent *e;
    char *names[256];
    int n = 0, i, fails = 0;
    if (d == NULL) {
        perror(dir);
        return 1;
    }
    while ((e = readdir(d)) != NULL && n < 256) {
        size_t len = strlen(e->d_name);
        if (len > 6 && strcmp(e->d_name + len - 6, ".scene") == 0) {
            names[n] = malloc(len - 5);
            memcpy(names[n], e->d_name, len - 6);
            names[n][len - 6] = '\0';
            n++;
        }
    }
    closedir(d);
    qsort(names, (size_t)n, sizeof *names, cmp_str);
    printf("replay of %s (%d files):\n", dir, n);
    for (i = 0; i < n; i++) {
        int xf, outside, c = cat_find(names[i]);
        double hw;
        double w = replay_one(dir, names[i], verbose, &xf, &outside, &hw);
        double bound = c >= 0 ? cat_bound(c) : 0.0;
        const char *verdict = "ok";
        if (xf == 2) {
            /* a documented limit of the domain: every sample outside it */
            verdict = w == 0.0 && outside > 0 ? "ok (outside the domain: a documented limit)"
                                              : "FAIL: marked outside-domain but inside it now";
            fails += !(w == 0.0 && outside > 0);
        } else if (w < 0.0 || outside) {
            verdict = "FAIL (unreadable or outside the domain)";
            fails++;
        } else if (w > BUDGET) {
            verdict = xf == 1 ? "over budget (expected: a library finding)" : "FAIL: over budget";
            fails += xf != 1;
        } else if (bound > 0.0 && hw > bound) {
            verdict = "FAIL: over the bound of docs/error-bound.md";
            fails++;
        } else if (xf == 1) {
            verdict = "FAIL: marked over-budget but within it now (remove the mark)";
            fails++;
        }
        if (c >= 0 && worst_by_cat && w > worst_by_cat[c])
            worst_by_cat[c] = w;
        printf("  %-20s %8.4f/255  %s\n", names[i], w, verdict);
        free(names[i]);
    }
    return fails;
}

int main(int argc, char **argv)
{
    int want[NCAT], any = 0, do_search = 0, only_replay = 0, verbose = 0, i, c;
    int fails = 0;
    const char *write_dir = NULL, *replay = WORST_DIR, *bound_tab = ERROR_BOUND_TAB;
    double seconds = 0.0, scale = -1.0;
    unsigned long long evals = 0;
    uint64_t seed = 1;
    double file_worst[NCAT];
    clock_t t0 = clock();

    memset(want, 0, sizeof want);
    for (c = 0; c < NCAT; c++)
        file_worst[c] = 0.0;
    for (i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--search") == 0) {
            do_search = 1;
        } else if (strcmp(argv[i], "--seconds") == 0 && i + 1 < argc) {
            seconds = atof(argv[++i]);
        } else if (strcmp(argv[i], "--evals") == 0 && i + 1 < argc) {
            evals = strtoull(argv[++i], NULL, 0);
        } else if (strcmp(argv[i], "--seed") == 0 && i + 1 < argc) {
            seed = strtoull(argv[++i], NULL, 0);
        } else if (strcmp(argv[i], "--scale") == 0 && i + 1 < argc) {
            scale = atof(argv[++i]);
        } else if (strcmp(argv[i], "--write") == 0 && i + 1 < argc) {
            write_dir = argv[++i];
        } else if (strcmp(argv[i], "--replay") == 0 && i + 1 < argc) {
            replay = argv[++i];
            only_replay = 1;
        } else if (strcmp(argv[i], "--category") == 0 && i + 1 < argc) {
            c = cat_find(argv[++i]);
            if (c < 0) {
                fprintf(stderr, "worst_search: unknown category '%s'\n", argv[i]);
                return 2;
            }
            want[c] = 1;
            any = 1;
        } else if (strcmp(argv[i], "--ratio") == 0) {
            objective_ratio = 1;
        } else if (strcmp(argv[i], "--bounds") == 0 && i + 1 < argc) {
            bound_tab = argv[++i];
        } else if (strcmp(argv[i], "--verbose") == 0) {
            verbose = 1;
        } else {
            usage();
        }
    }
    if (NGEN != gen_category_count()) {
        fprintf(stderr, "worst_search: scene_gen has %d categories, this file "
                        "knows %d: add the new one to CAT_NAMES and cat_ok()\n",
                gen_category_count(), NGEN);
        return 2;
    }
    for (c = 0; c < NGEN; c++)
        if (strcmp(gen_category_name(c), CAT_NAMES[c]) != 0) {
            fprintf(stderr, "worst_search: category %d is '%s' in scene_gen, "
                            "'%s' here\n", c, gen_category_name(c), CAT_NAMES[c]);
            return 2;
        }

    if (load_bounds(bound_tab) != 0)
        return 2;
    if (!do_search || write_dir == NULL) {
        fails += replay_dir(replay, verbose, file_worst);
        if (only_replay)
            return fails || per_input_fails ? 1 : 0;
    }
    if (!do_search) {
        /* the bounded test: fixed seed, fixed evaluation count */
        if (evals == 0)
            evals = 25000;
        if (scale < 0.0)
            scale = 0.05;
    } else {
        if (evals == 0 && seconds == 0.0)
            seconds = 60.0;
        if (scale < 0.0)
            scale = 1.0;
    }

    printf("search: %s, seed %llu, generator scale %g (budget %.1f/255)\n",
           seconds > 0.0 ? "timed" : "fixed evaluations", (unsigned long long)seed,
           scale, BUDGET);
    printf("errors in 1/255: random = max over the generator's samples (as "
           "test_accuracy), rnd-dom = over those in the budget domain, search = "
           "the search's worst, in-hyp = the worst of every evaluated input that "
           "meets docs/error-bound.md's hypotheses, bound = its bound (%s), "
           "use = the largest error / the document's formula for that input, "
           "B max = that formula's largest value\n",
           bound_tab);
    printf("%-18s %9s %9s %9s %9s %10s %9s %7s %7s  %s\n", "category", "random", "rnd-dom",
           "search", "in-hyp", "evals", "bound", "use", "B max", "result");
    for (c = 0; c < NCAT; c++) {
        starts st;
        found fd;
        clock_t deadline = 0;
        double bound = cat_bound(c);
        const char *verdict;
        int ncat = 0, k;
        if (any && !want[c])
            continue;
        for (k = 0; k < NCAT; k++)
            ncat += !any || want[k];
        gather_starts(&st, c, scale, seed);
        if (seconds > 0.0)
            deadline = clock() + (clock_t)(seconds / ncat * CLOCKS_PER_SEC);
        search(c, &st, seed, evals, deadline, &fd);
        if (!fd.have) {
            printf("%-18s no starting point in the budget domain\n", CAT_NAMES[c]);
            fails++;
            continue;
        }
        verdict = "ok";
        if (fd.best_r.err > BUDGET) {
            verdict = "OVER BUDGET";
            fails++;
        } else if (hyp_worst[c] > bound) {
            verdict = "OVER THE BOUND of docs/error-bound.md";
            fails++;
        } else if (ratio_worst[c] > 1.0) {
            verdict = "OVER THE PER-INPUT BOUND of docs/error-bound.md";
            fails++;
        } else if (bound_at_max[c] > bound) {
            verdict = "FAIL: the per-input formula exceeds the category's bound";
            fails++;
        }
        {
            char rnd[32];
            snprintf(rnd, sizeof rnd, "%.4f", st.random_max);
            printf("%-18s %9s %9.4f %9.4f %9.4f %10llu %9.2f %7.4f %7.3f  %s\n", CAT_NAMES[c],
                   c < NGEN ? rnd : "-", st.random_dom, fd.best_r.err, hyp_worst[c],
                   fd.evals, bound, ratio_worst[c], bound_at_max[c], verdict);
        }
        if (verbose || fd.best_r.err > BUDGET) {
            print_result(stdout, "  worst: ", &fd.best_r);
            scene_print(stdout, &fd.best.sc);
            printf("# sample: ");
            print_sample(stdout, &fd.best);
        }
        if (write_dir != NULL) {
            int xf = 0, outside = 0;
            char how[128], path[1024];
            double old = -1.0;
            FILE *ex;
            snprintf(path, sizeof path, "%s/%s.scene", write_dir, CAT_NAMES[c]);
            if ((ex = fopen(path, "r")) != NULL) {
                fclose(ex);
                old = replay_one(write_dir, CAT_NAMES[c], 0, &xf, &outside, NULL);
            }
            snprintf(how, sizeof how, "seed %llu, %llu evaluations",
                     (unsigned long long)seed, fd.evals);
            if (old < 0.0 || outside || fd.best_r.err > old) {
                if (write_dir && write_files(write_dir, CAT_NAMES[c], &fd.best,
                                             &fd.best_r, how) == 0)
                    printf("  written: %s/%s.scene (was %.4f)\n", write_dir,
                           CAT_NAMES[c], old);
            }
        }
        fflush(stdout);
    }
    printf("%llu evaluations, %.1f s\n", n_evals,
           (double)(clock() - t0) / CLOCKS_PER_SEC);
    if (per_input_fails) {
        printf("worst_search: %d inputs over the per-input bound of docs/error-bound.md\n",
               per_input_fails);
        fails++;
    }
    if (fails)
        printf("worst_search: %d FAILED\n", fails);
    return fails ? 1 : 0;
}
