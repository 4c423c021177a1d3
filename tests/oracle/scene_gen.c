/*
 * scene_gen.c - deterministic random scenes per accuracy category.
 * See scene_gen.h for the contract.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fixlight/fxl_params.h"
#include "oracle/scene_gen.h"
#include "scene/scene_params.h"

static const double PI = 3.14159265358979323846;

/* ---- PRNG: splitmix64 -------------------------------------------------- */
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

/* uniform in [0, 1) */
static double u01(rng *r)
{
    return (double)(rng_next(r) >> 11) * (1.0 / 9007199254740992.0);
}

static double urange(rng *r, double lo, double hi)
{
    return lo + (hi - lo) * u01(r);
}

/* log-uniform in [lo, hi], lo > 0 */
static double ulog(rng *r, double lo, double hi)
{
    return exp(urange(r, log(lo), log(hi)));
}

static int uint_below(rng *r, int n)
{
    return (int)(u01(r) * n);
}

static int chance(rng *r, double p)
{
    return u01(r) < p;
}

/* ---- small vector helpers --------------------------------------------- */
static double dot3(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static void normalize3(double v[3])
{
    double len = sqrt(dot3(v, v));
    if (len > 0.0) {
        v[0] /= len;
        v[1] /= len;
        v[2] /= len;
    }
}

static void cross3(const double a[3], const double b[3], double out[3])
{
    out[0] = a[1] * b[2] - a[2] * b[1];
    out[1] = a[2] * b[0] - a[0] * b[2];
    out[2] = a[0] * b[1] - a[1] * b[0];
}

/* uniform on the unit sphere */
static void rand_unit(rng *r, double v[3])
{
    double z = urange(r, -1.0, 1.0);
    double t = urange(r, 0.0, 2.0 * PI);
    double s = sqrt(1.0 - z * z);
    v[0] = s * cos(t);
    v[1] = s * sin(t);
    v[2] = z;
}

/* a unit vector perpendicular to unit vector a, uniformly around it */
static void rand_perp(rng *r, const double a[3], double out[3])
{
    double t[3], b[3], c[3];
    double ang = urange(r, 0.0, 2.0 * PI);
    int k;

    if (fabs(a[0]) < 0.6) {
        t[0] = 1.0; t[1] = 0.0; t[2] = 0.0;
    } else {
        t[0] = 0.0; t[1] = 1.0; t[2] = 0.0;
    }
    cross3(a, t, b);
    normalize3(b);
    cross3(a, b, c);
    for (k = 0; k < 3; k++)
        out[k] = cos(ang) * b[k] + sin(ang) * c[k];
}

/* unit vector at angle theta (radians) from unit vector a */
static void rand_at_angle(rng *r, const double a[3], double theta, double out[3])
{
    double p[3];
    int k;
    rand_perp(r, a, p);
    for (k = 0; k < 3; k++)
        out[k] = cos(theta) * a[k] + sin(theta) * p[k];
}

static void set4(double d[4], double a, double b, double c, double e)
{
    d[0] = a;
    d[1] = b;
    d[2] = c;
    d[3] = e;
}

static void set_att(scene_light *l, double k0, double k1, double k2)
{
    l->attenuation[0] = k0;
    l->attenuation[1] = k1;
    l->attenuation[2] = k2;
}

static void rand_color(rng *r, double c[4], double lo, double hi, double alo,
                       double ahi)
{
    c[0] = urange(r, lo, hi);
    c[1] = urange(r, lo, hi);
    c[2] = urange(r, lo, hi);
    c[3] = urange(r, alo, ahi);
}

static void rand_box(rng *r, double v[3], const double centre[3], double half)
{
    int k;
    for (k = 0; k < 3; k++)
        v[k] = centre[k] + urange(r, -half, half);
}

/* ---- quantisation ------------------------------------------------------ */
double gen_q16(double x)
{
    double q = round(x * 65536.0);
    if (q > 2147483647.0)
        q = 2147483647.0;
    if (q < -2147483648.0)
        q = -2147483648.0;
    return q / 65536.0;
}

static void q16v(double *v, int n)
{
    int i;
    for (i = 0; i < n; i++)
        v[i] = gen_q16(v[i]);
}

/* Row p's values v (on the grid) kept in the row's range
 * (fixlight/fxl_params.h), so that the library accepts the scene: a value
 * beyond a limit is put on it (the limits are whole numbers, so on the
 * grid), all-zero factors get a smallest k0. */
static void keep_in_range(const scene_param *p, double *v)
{
    int i, n = scene_param_count(p), zero = 1;

    for (i = 0; i < n; i++) {
        int span = p->range == FXL_PR_SPAN || (p->range == FXL_PR_SPAN_OR && v[i] != p->also);
        if (span && v[i] > p->hi)
            v[i] = p->hi;
        if (span && v[i] < p->lo)
            v[i] = p->lo;
        zero &= v[i] == 0.0;
    }
    if (p->range == FXL_PR_FACTORS && zero)
        v[0] = 1.0 / 65536.0;
}

/* every fixed-point row of table t in the scene struct at base onto the
 * Q16.16 grid and into its range (the model's int rows are left as they
 * are) */
static void quantise_rows(const scene_param_table *t, void *base)
{
    size_t j;
    for (j = 0; j < t->n; j++) {
        double *v = scene_param_doubles(base, &t->row[j]);
        if (v == NULL)
            continue;
        q16v(v, scene_param_count(&t->row[j]));
        keep_in_range(&t->row[j], v);
    }
}

void gen_quantise_scene(scene *sc)
{
    int i;
    quantise_rows(&scene_model_params, sc);
    for (i = 0; i < 2; i++)
        quantise_rows(&scene_material_params, &sc->material[i]);
    for (i = 0; i < SCENE_MAX_LIGHTS; i++)
        quantise_rows(&scene_light_params, &sc->light[i]);
}

void gen_quantise_sample(scene_sample *s)
{
    q16v(s->pos, 3);
    q16v(s->normal, 3);
    q16v(s->color, 4);
}

/* ---- building blocks ---------------------------------------------------- */

/* Where typical vertices live: in front of the eye. */
static const double CENTRE[3] = { 0.0, 0.0, -5.0 };

/* The light's position as a point (w != 0), in double. */
static void light_point(const scene_light *l, double p[3])
{
    int k;
    for (k = 0; k < 3; k++)
        p[k] = l->position[k] / l->position[3];
}

/* Unit vector from V to the light, as the reference computes it; 0 if V is
 * on the light. Returns the distance (0 for directional lights). */
static double light_dir(const scene_light *l, const double V[3], double L[3])
{
    int k;
    if (l->position[3] == 0.0) {
        for (k = 0; k < 3; k++)
            L[k] = l->position[k];
        normalize3(L);
        return 0.0;
    } else {
        double p[3], d;
        light_point(l, p);
        for (k = 0; k < 3; k++)
            L[k] = p[k] - V[k];
        d = sqrt(dot3(L, L));
        normalize3(L);
        return d;
    }
}

static void rand_material(rng *r, scene_material *m, double lo, double hi)
{
    rand_color(r, m->ambient, lo, hi, 0.0, 1.0);
    rand_color(r, m->diffuse, lo, hi, 0.0, 1.0);
    rand_color(r, m->specular, lo, hi, 0.0, 1.0);
    rand_color(r, m->emission, lo, lo + (hi - lo) * 0.3, 0.0, 1.0);
    switch (uint_below(r, 4)) {
    case 0: m->shininess = urange(r, 0.0, 10.0); break;
    case 1: m->shininess = urange(r, 0.0, 128.0); break;
    case 2: m->shininess = (double)(1 + uint_below(r, 128)); break;
    default: m->shininess = urange(r, 10.0, 60.0); break;
    }
}

static double rand_spot_exponent(rng *r)
{
    switch (uint_below(r, 4)) {
    case 0: return 0.0;
    case 1: return urange(r, 0.0, 4.0);
    case 2: return urange(r, 0.0, 128.0);
    default: return (double)uint_below(r, 129);
    }
}

enum { LT_DIR, LT_POS, LT_SPOT, LT_DIRSPOT };

/* A light of the given type with colours in [lo, hi], aimed at the region
 * around CENTRE. */
static void rand_light(rng *r, scene_light *l, int type, double lo, double hi)
{
    double u[3], p[3];
    int k;

    l->enabled = 1;
    rand_color(r, l->ambient, lo, lo + (hi - lo) * 0.3, 0.0, 1.0);
    rand_color(r, l->diffuse, lo, hi, 0.0, 1.0);
    rand_color(r, l->specular, lo, hi, 0.0, 1.0);

    if (type == LT_DIR || type == LT_DIRSPOT) {
        rand_unit(r, u);
        if (u[2] < 0.0 && chance(r, 0.7))
            u[2] = -u[2]; /* mostly from the viewer's side */
        double len = urange(r, 0.5, 3.0);
        set4(l->position, u[0] * len, u[1] * len, u[2] * len, 0.0);
    } else {
        static const double ws[] = { 1.0, 1.0, 1.0, 1.0, 2.0, 0.5, -1.0, 4.0 };
        double w = ws[uint_below(r, 8)];
        rand_box(r, p, CENTRE, 9.0);
        set4(l->position, p[0] * w, p[1] * w, p[2] * w, w);
    }

    if (type == LT_DIR || type == LT_DIRSPOT || chance(r, 0.35)) {
        set_att(l, 1.0, 0.0, 0.0);
    } else {
        l->attenuation[0] = urange(r, 0.2, 1.0);
        l->attenuation[1] = chance(r, 0.5) ? urange(r, 0.0, 0.3) : 0.0;
        l->attenuation[2] = chance(r, 0.5) ? urange(r, 0.0, 0.1) : 0.0;
    }

    if (type == LT_SPOT || type == LT_DIRSPOT) {
        double target[3], s[3];
        rand_box(r, target, CENTRE, 3.0);
        if (type == LT_SPOT) {
            light_point(l, p);
            for (k = 0; k < 3; k++)
                s[k] = target[k] - p[k];
        } else {
            /* a directional spot: axis near the light's direction of travel */
            double a[3] = { -l->position[0], -l->position[1], -l->position[2] };
            normalize3(a);
            rand_at_angle(r, a, urange(r, 0.0, 0.8), s);
        }
        normalize3(s);
        {
            double len = urange(r, 0.3, 3.0);
            for (k = 0; k < 3; k++)
                l->spot_direction[k] = s[k] * len;
        }
        l->spot_exponent = rand_spot_exponent(r);
        l->spot_cutoff = chance(r, 0.1) ? 90.0 : urange(r, 5.0, 90.0);
    } else {
        l->spot_direction[0] = 0.0;
        l->spot_direction[1] = 0.0;
        l->spot_direction[2] = -1.0;
        l->spot_exponent = 0.0;
        l->spot_cutoff = 180.0;
    }
}

static int rand_light_type(rng *r)
{
    double x = u01(r);
    if (x < 0.3)
        return LT_DIR;
    if (x < 0.65)
        return LT_POS;
    if (x < 0.95)
        return LT_SPOT;
    return LT_DIRSPOT;
}

/* Scene-wide things of a "typical" scene. */
static void rand_model(rng *r, scene *sc, double lo, double hi)
{
    rand_color(r, sc->model_ambient, lo, lo + (hi - lo) * 0.3, 0.0, 1.0);
    sc->local_viewer = chance(r, 0.5);
}

static void rand_normal(rng *r, double n[3], double lo, double hi)
{
    double len = urange(r, lo, hi);
    int k;
    rand_unit(r, n);
    for (k = 0; k < 3; k++)
        n[k] *= len;
}

/* Distance kept from the equation's two discontinuities, in cosine: the
 * spot cone edge (cos to the axis == cos(cutoff)) and the lit/unlit edge
 * of f_i (n . L == 0). Next to an edge, the side a sample falls on is
 * decided by the last bits of a cosine, and a wrong side costs a whole
 * term; the edges themselves are unit tests, not accuracy samples. */
#define EDGE_MARGIN 1e-6

/* True when the (quantised) sample is fit for the accuracy budget: not on
 * a positional light whose attenuation has k0 = 0 (infinite att), and at
 * least EDGE_MARGIN away from every light's cone edge and n.L = 0 edge. */
static int sample_ok(const scene *sc, const scene_sample *s)
{
    double n[3] = { s->normal[0], s->normal[1], s->normal[2] };
    int zero_normal = n[0] == 0.0 && n[1] == 0.0 && n[2] == 0.0;
    int i;

    normalize3(n);
    for (i = 0; i < SCENE_MAX_LIGHTS; i++) {
        const scene_light *l = &sc->light[i];
        double L[3], d;
        if (!l->enabled)
            continue;
        d = light_dir(l, s->pos, L);
        if (l->position[3] != 0.0 && d == 0.0) {
            if (l->attenuation[0] == 0.0)
                return 0;
            continue; /* L = 0: no edge to keep away from */
        }
        if (!zero_normal && fabs(dot3(n, L)) < EDGE_MARGIN)
            return 0;
        if (l->spot_cutoff != 180.0) {
            double a[3] = { l->spot_direction[0], l->spot_direction[1],
                            l->spot_direction[2] };
            double cc = sin((90.0 - l->spot_cutoff) * (PI / 180.0));
            normalize3(a);
            if (fabs(-dot3(L, a) - cc) < EDGE_MARGIN)
                return 0;
        }
    }
    return 1;
}

static void white(double c[4])
{
    set4(c, 1.0, 1.0, 1.0, 1.0);
}

/* ---- the categories ---------------------------------------------------- */
/* Each builds one scene (already holding GL's defaults) and n samples. The
 * driver quantises the scene before samples are built, so that samples that
 * aim at a feature of the scene (a cone edge, a half vector) aim at the
 * values the library will see. */
typedef void (*scene_builder)(rng *r, scene *sc);
typedef int (*sample_builder)(rng *r, const scene *sc, scene_sample *s);

/* nmin..nmax random lights in the slots from `first` on */
static void typical_lights(rng *r, scene *sc, int first, int nmin, int nmax,
                           double lo, double hi)
{
    int n = nmin + uint_below(r, nmax - nmin + 1), i;
    for (i = first; i < first + n && i < SCENE_MAX_LIGHTS; i++)
        rand_light(r, &sc->light[i], rand_light_type(r), lo, hi);
}

static int sample_typical(rng *r, const scene *sc, scene_sample *s)
{
    (void)sc;
    rand_box(r, s->pos, CENTRE, 4.0);
    rand_normal(r, s->normal, 0.5, 2.0);
    white(s->color);
    return 1;
}

/* typical */
static void scene_typical(rng *r, scene *sc)
{
    rand_model(r, sc, 0.0, 1.0);
    rand_material(r, &sc->material[0], 0.0, 1.0);
    sc->material[1] = sc->material[0];
    typical_lights(r, sc, 0, 1, 8, 0.0, 1.0);
}

/* grazing: n . L near 0 for light 0, both signs, |n.L| >= 1e-6 */
static void scene_grazing(rng *r, scene *sc)
{
    rand_model(r, sc, 0.0, 0.3);
    rand_material(r, &sc->material[0], 0.0, 1.0);
    rand_color(r, sc->material[0].specular, 0.5, 1.0, 0.0, 1.0);
    sc->material[0].shininess = chance(r, 0.5) ? urange(r, 0.0, 20.0)
                                               : urange(r, 0.0, 128.0);
    sc->material[1] = sc->material[0];
    rand_light(r, &sc->light[0], chance(r, 0.5) ? LT_DIR : LT_POS, 0.0, 1.0);
    rand_color(r, sc->light[0].specular, 0.5, 1.0, 0.0, 1.0);
    if (chance(r, 0.3))
        rand_light(r, &sc->light[1], rand_light_type(r), 0.0, 1.0);
}

static int sample_grazing(rng *r, const scene *sc, scene_sample *s)
{
    double L[3], p[3], t, len, n[3];
    int k;

    rand_box(r, s->pos, CENTRE, 4.0);
    white(s->color);
    light_dir(&sc->light[0], s->pos, L);
    t = ulog(r, 1e-6, 0.1) * (chance(r, 0.5) ? 1.0 : -1.0);
    rand_perp(r, L, p);
    len = ulog(r, 0.5, 200.0);
    for (k = 0; k < 3; k++)
        s->normal[k] = (t * L[k] + sqrt(1.0 - t * t) * p[k]) * len;
    gen_quantise_sample(s);
    /* after rounding: still grazing, but not exactly on the edge */
    for (k = 0; k < 3; k++)
        n[k] = s->normal[k];
    normalize3(n);
    light_dir(&sc->light[0], s->pos, L);
    t = dot3(n, L);
    return fabs(t) >= EDGE_MARGIN && fabs(t) <= 0.2;
}

/* high_shininess: shininess 64..128, n near the half vector of light 0 */
static void scene_high_shininess(rng *r, scene *sc)
{
    rand_model(r, sc, 0.0, 0.3);
    rand_material(r, &sc->material[0], 0.0, 0.5);
    rand_color(r, sc->material[0].specular, 0.5, 1.0, 0.0, 1.0);
    sc->material[0].shininess =
        chance(r, 0.3) ? (double)(64 + uint_below(r, 65)) : urange(r, 64.0, 128.0);
    sc->material[1] = sc->material[0];
    rand_light(r, &sc->light[0], chance(r, 0.5) ? LT_DIR : LT_POS, 0.0, 1.0);
    rand_color(r, sc->light[0].specular, 0.6, 1.0, 0.0, 1.0);
    typical_lights(r, sc, 1, 0, 2, 0.0, 1.0); /* light 0 stays the aimed one */
}

static void half_vector(const scene *sc, const scene_light *l,
                        const double V[3], double h[3])
{
    double L[3], e[3];
    int k;
    light_dir(l, V, L);
    if (sc->local_viewer) {
        for (k = 0; k < 3; k++)
            e[k] = -V[k];
        normalize3(e);
    } else {
        e[0] = 0.0; e[1] = 0.0; e[2] = 1.0;
    }
    for (k = 0; k < 3; k++)
        h[k] = L[k] + e[k];
    normalize3(h);
}

static int sample_high_shininess(rng *r, const scene *sc, scene_sample *s)
{
    double h[3], len;
    int k;
    rand_box(r, s->pos, CENTRE, 4.0);
    white(s->color);
    half_vector(sc, &sc->light[0], s->pos, h);
    rand_at_angle(r, h, 0.3 * pow(u01(r), 1.5), s->normal);
    len = urange(r, 0.5, 2.0);
    for (k = 0; k < 3; k++)
        s->normal[k] *= len;
    return 1;
}

/* low_shininess: shininess 0 .. 2 (0, 0.15, 0.5, 1 and random) */
static void scene_low_shininess(rng *r, scene *sc)
{
    static const double fixed[] = { 0.0, 0.15, 0.5, 1.0, 2.0 };
    scene_high_shininess(r, sc);
    sc->material[0].shininess = chance(r, 0.5) ? fixed[uint_below(r, 5)]
                                               : urange(r, 0.0, 2.0);
    sc->material[1] = sc->material[0];
}

static int sample_low_shininess(rng *r, const scene *sc, scene_sample *s)
{
    double h[3], len;
    int k;
    rand_box(r, s->pos, CENTRE, 4.0);
    white(s->color);
    half_vector(sc, &sc->light[0], s->pos, h);
    /* n . h spread over [0, 1], with extra weight near 0 */
    rand_at_angle(r, h, chance(r, 0.3) ? urange(r, 1.3, 0.5 * PI)
                                       : urange(r, 0.0, 0.5 * PI), s->normal);
    len = urange(r, 0.5, 2.0);
    for (k = 0; k < 3; k++)
        s->normal[k] *= len;
    return 1;
}

/* spot_edge: samples near the cone edge of spot light 0 */
static void scene_spot_edge(rng *r, scene *sc)
{
    double p[3], s[3];
    int k;
    rand_model(r, sc, 0.0, 0.3);
    rand_material(r, &sc->material[0], 0.0, 1.0);
    sc->material[1] = sc->material[0];
    rand_light(r, &sc->light[0], LT_SPOT, 0.3, 1.0);
    scene_light *l = &sc->light[0];
    /* aim from a light some distance away */
    rand_unit(r, s);
    for (k = 0; k < 3; k++)
        p[k] = CENTRE[k] - s[k] * urange(r, 2.0, 15.0);
    set4(l->position, p[0], p[1], p[2], 1.0);
    {
        double len = urange(r, 0.3, 3.0);
        for (k = 0; k < 3; k++)
            l->spot_direction[k] = s[k] * len;
    }
    switch (uint_below(r, 5)) {
    case 0: l->spot_cutoff = urange(r, 0.5, 5.0); break;
    case 1: l->spot_cutoff = 90.0; break;
    case 2: l->spot_cutoff = urange(r, 80.0, 90.0); break;
    default: l->spot_cutoff = urange(r, 0.5, 90.0); break;
    }
    switch (uint_below(r, 4)) {
    case 0: l->spot_exponent = 0.0; break;
    case 1: l->spot_exponent = urange(r, 0.0, 2.0); break;
    case 2: l->spot_exponent = urange(r, 64.0, 128.0); break;
    default: l->spot_exponent = urange(r, 0.0, 128.0); break;
    }
    if (chance(r, 0.5)) {
        set_att(l, 1.0, 0.0, 0.0);
    }
    if (chance(r, 0.3))
        rand_light(r, &sc->light[1], rand_light_type(r), 0.0, 1.0);
}

static int sample_spot_edge(rng *r, const scene *sc, scene_sample *s)
{
    const scene_light *l = &sc->light[0];
    double p[3], axis[3], dir[3], L[3], cc, c, theta, dist;
    int k;

    light_point(l, p);
    for (k = 0; k < 3; k++)
        axis[k] = l->spot_direction[k];
    normalize3(axis);
    cc = sin((90.0 - l->spot_cutoff) * (PI / 180.0)); /* as the reference */
    /* cos(angle) = cos(cutoff) + delta, delta log-uniform, both signs */
    {
        double hi = 1.0 - cc < 0.03 ? 1.0 - cc : 0.03;
        if (hi > 2e-6 && chance(r, 0.5))
            c = cc + ulog(r, 1e-6, hi);
        else
            c = cc - ulog(r, 1e-6, 0.03);
    }
    theta = acos(c);
    rand_at_angle(r, axis, theta, dir);
    dist = urange(r, 0.5, 20.0);
    for (k = 0; k < 3; k++)
        s->pos[k] = p[k] + dir[k] * dist;
    /* lit from the front mostly */
    for (k = 0; k < 3; k++)
        s->normal[k] = -dir[k];
    {
        double j[3];
        rand_unit(r, j);
        for (k = 0; k < 3; k++)
            s->normal[k] += 0.8 * j[k];
    }
    white(s->color);
    gen_quantise_sample(s);
    /* the raw cosine of the quantised sample, at least 1e-6 from the edge */
    light_dir(l, s->pos, L);
    c = -dot3(L, axis);
    return fabs(c - cc) >= EDGE_MARGIN && fabs(c - cc) <= 0.1;
}

/* far_bright: distant lights (10..30000), colours up to 1000, quadratic
 * attenuation so that att * colour ~ 0.1 .. 2 */
static void scene_far_bright(rng *r, scene *sc)
{
    int n = 1 + uint_below(r, 3), i, k;
    rand_model(r, sc, 0.0, 0.3);
    rand_material(r, &sc->material[0], 0.0, 1.0);
    sc->material[1] = sc->material[0];
    for (i = 0; i < n; i++) {
        scene_light *l = &sc->light[i];
        double u[3], p[3], d, t, c, k2, k0;
        rand_light(r, l, chance(r, 0.8) ? LT_POS : LT_SPOT, 0.0, 1.0);
        rand_unit(r, u);
        d = ulog(r, 10.0, 30000.0);
        for (k = 0; k < 3; k++)
            p[k] = CENTRE[k] + u[k] * d;
        for (k = 0; k < 3; k++)
            if (fabs(p[k]) > 30000.0)
                p[k] = p[k] > 0 ? 30000.0 : -30000.0;
        set4(l->position, p[0], p[1], p[2], 1.0);
        if (l->spot_cutoff != 180.0) {
            for (k = 0; k < 3; k++)
                l->spot_direction[k] = CENTRE[k] - p[k];
            normalize3(l->spot_direction);
            l->spot_cutoff = urange(r, 1.0, 90.0);
        }
        t = urange(r, 0.1, 2.0);
        c = ulog(r, 1.0, 1000.0);
        k0 = chance(r, 0.5) ? 0.0 : 1.0;
        /* c / (k0 + k2 d^2) = t */
        k2 = (c / t - k0) / (d * d);
        if (k2 < 1.0 / 65536.0)
            k2 = 1.0 / 65536.0;
        k2 = gen_q16(k2);
        c = t * (k0 + k2 * d * d);
        if (c > 1000.0)
            c = 1000.0;
        set_att(l, k0, chance(r, 0.3) ? uint_below(r, 8) / 65536.0 : 0.0, k2);
        for (k = 0; k < 3; k++) {
            l->diffuse[k] = c * urange(r, 0.3, 1.0);
            l->specular[k] = c * urange(r, 0.0, 1.0);
            l->ambient[k] = c * urange(r, 0.0, 0.1);
        }
    }
}

static int sample_far_bright(rng *r, const scene *sc, scene_sample *s)
{
    rand_box(r, s->pos, CENTRE, 2.0);
    rand_normal(r, s->normal, 0.5, 2.0);
    white(s->color);
    (void)sc;
    return 1;
}

/* near_light: a vertex 0.001 .. 0.1 from positional light 0, k0 small */
static void scene_near_light(rng *r, scene *sc)
{
    scene_light *l;
    double p[3];
    rand_model(r, sc, 0.0, 0.3);
    rand_material(r, &sc->material[0], 0.0, 1.0);
    sc->material[1] = sc->material[0];
    rand_light(r, &sc->light[0], chance(r, 0.8) ? LT_POS : LT_SPOT, 0.0, 1.0);
    l = &sc->light[0];
    rand_box(r, p, CENTRE, 4.0);
    set4(l->position, p[0], p[1], p[2], 1.0);
    l->attenuation[0] = chance(r, 0.3) ? 0.0 : ulog(r, 1e-4, 0.01);
    l->attenuation[1] = chance(r, 0.3) ? 0.0 : urange(r, 0.0, 2.0);
    l->attenuation[2] = chance(r, 0.3) ? 0.0 : urange(r, 0.0, 20.0);
    if (l->attenuation[1] < 1e-3 && l->attenuation[2] < 1e-3)
        l->attenuation[2] = urange(r, 1.0, 20.0);
    if (chance(r, 0.5)) {
        /* dim colours so att * colour is not always saturated */
        double sc_ = ulog(r, 1e-5, 1e-2);
        int k;
        for (k = 0; k < 3; k++) {
            l->ambient[k] *= sc_;
            l->diffuse[k] *= sc_;
            l->specular[k] *= sc_;
        }
    }
    if (chance(r, 0.2)) {
        int k;
        for (k = 0; k < 3; k++)
            l->diffuse[k] = -l->diffuse[k];
    }
    if (l->spot_cutoff != 180.0)
        l->spot_cutoff = urange(r, 30.0, 90.0);
    if (chance(r, 0.3))
        rand_light(r, &sc->light[1], rand_light_type(r), 0.0, 1.0);
}

static int sample_near_light(rng *r, const scene *sc, scene_sample *s)
{
    double p[3], u[3], d, L[3];
    int k;
    light_point(&sc->light[0], p);
    rand_unit(r, u);
    d = ulog(r, 0.001, 0.1);
    for (k = 0; k < 3; k++)
        s->pos[k] = p[k] + u[k] * d;
    rand_normal(r, s->normal, 0.5, 2.0);
    white(s->color);
    gen_quantise_sample(s);
    return light_dir(&sc->light[0], s->pos, L) >= 0.0009;
}

/* zero_normal */
static void scene_zero_normal(rng *r, scene *sc)
{
    int i;
    scene_typical(r, sc);
    for (i = 0; i < SCENE_MAX_LIGHTS; i++)
        if (sc->light[i].enabled)
            rand_color(r, sc->light[i].ambient, 0.0, 0.6, 0.0, 1.0);
    sc->two_side = chance(r, 0.3);
    if (sc->two_side)
        rand_material(r, &sc->material[1], 0.0, 1.0);
}

static int sample_zero_normal(rng *r, const scene *sc, scene_sample *s)
{
    sample_typical(r, sc, s);
    s->normal[0] = s->normal[1] = s->normal[2] = 0.0;
    return 1;
}

/* wide_colours: every colour in -2 .. 3 */
static void scene_wide_colours(rng *r, scene *sc)
{
    rand_model(r, sc, -2.0, 3.0);
    rand_material(r, &sc->material[0], -2.0, 3.0);
    sc->material[0].diffuse[3] = urange(r, -2.0, 3.0);
    sc->material[1] = sc->material[0];
    typical_lights(r, sc, 0, 1, 4, -2.0, 3.0);
    if (chance(r, 0.3)) {
        sc->color_material = SCENE_CM_AMBIENT + uint_below(r, 5);
        sc->color_material_face = 3;
    }
}

static int sample_wide_colours(rng *r, const scene *sc, scene_sample *s)
{
    sample_typical(r, sc, s);
    rand_color(r, s->color, -2.0, 3.0, -2.0, 3.0);
    return 1;
}

/* two_sided */
static void scene_two_sided(rng *r, scene *sc)
{
    scene_typical(r, sc);
    sc->two_side = 1;
    rand_material(r, &sc->material[1], 0.0, 1.0);
    if (chance(r, 0.2))
        sc->separate_specular = 1;
}

/* separate_specular */
static void scene_separate(rng *r, scene *sc)
{
    scene_typical(r, sc);
    sc->separate_specular = 1;
    rand_color(r, sc->material[0].specular, 0.3, 1.5, 0.0, 1.0);
    if (chance(r, 0.3))
        rand_color(r, sc->material[0].diffuse, 0.5, 2.0, 0.0, 1.0);
    if (chance(r, 0.2))
        rand_color(r, sc->material[0].specular, -1.0, 2.0, 0.0, 1.0);
    sc->material[1] = sc->material[0];
    if (chance(r, 0.3)) {
        sc->two_side = 1;
        rand_material(r, &sc->material[1], 0.0, 1.0);
    }
}

/* color_material: each mode and face, random vertex colours */
static void scene_color_material(rng *r, scene *sc)
{
    scene_typical(r, sc);
    sc->color_material = SCENE_CM_AMBIENT + uint_below(r, 5);
    sc->color_material_face = 1 + uint_below(r, 3);
    sc->two_side = chance(r, 0.6);
    if (sc->two_side)
        rand_material(r, &sc->material[1], 0.0, 1.0);
    if (chance(r, 0.3))
        sc->separate_specular = 1;
}

static int sample_color_material(rng *r, const scene *sc, scene_sample *s)
{
    sample_typical(r, sc, s);
    if (chance(r, 0.8))
        rand_color(r, s->color, 0.0, 1.0, 0.0, 1.0);
    else
        rand_color(r, s->color, -0.5, 1.5, -0.5, 1.5);
    return 1;
}

/* huge_coords: positions and lights up to +-30000 */
static void scene_huge(rng *r, scene *sc)
{
    int n = 1 + uint_below(r, 4), i, k;
    rand_model(r, sc, 0.0, 1.0);
    rand_material(r, &sc->material[0], 0.0, 1.0);
    sc->material[1] = sc->material[0];
    for (i = 0; i < n; i++) {
        scene_light *l = &sc->light[i];
        int type = rand_light_type(r);
        rand_light(r, l, type, 0.0, 1.0);
        if (l->position[3] != 0.0) {
            double p[3];
            for (k = 0; k < 3; k++)
                p[k] = urange(r, -30000.0, 30000.0);
            set4(l->position, p[0], p[1], p[2], 1.0);
            switch (uint_below(r, 3)) {
            case 0: set_att(l, 1.0, 0.0, 0.0); break;
            case 1: {
                double k0 = urange(r, 0.0, 1.0);
                set_att(l, k0, ulog(r, 1.0 / 65536.0, 1e-3), 0.0);
                break;
            }
            default:
                set_att(l, 1.0, 0.0, (1 + uint_below(r, 4)) / 65536.0);
                break;
            }
            if (l->attenuation[2] > 0.0) {
                /* brighter so the far light still shows */
                for (k = 0; k < 3; k++) {
                    l->diffuse[k] *= 500.0;
                    l->specular[k] *= 500.0;
                }
            }
            if (l->spot_cutoff != 180.0) {
                double target[3];
                for (k = 0; k < 3; k++)
                    target[k] = urange(r, -20000.0, 20000.0);
                for (k = 0; k < 3; k++)
                    l->spot_direction[k] = target[k] - p[k];
                normalize3(l->spot_direction);
                l->spot_cutoff = urange(r, 20.0, 90.0);
            }
        }
    }
}

static int sample_huge(rng *r, const scene *sc, scene_sample *s)
{
    int k;
    (void)sc;
    for (k = 0; k < 3; k++)
        s->pos[k] = chance(r, 0.2) ? urange(r, -100.0, 100.0)
                                   : urange(r, -30000.0, 30000.0);
    rand_normal(r, s->normal, 0.5, 2.0);
    white(s->color);
    return 1;
}

/* ---- the table ---------------------------------------------------------- */
typedef struct {
    const char *name;
    const char *description;
    scene_builder build_scene;
    sample_builder build_sample;
    int scenes;
    int samples_per_scene;
} category;

static const category CATS[] = {
    { "typical", "1-8 directional/positional/spot lights, local and infinite viewer, materials in [0,1]",
      scene_typical, sample_typical, 120, 300 },
    { "grazing", "n.L of light 0 within +-1e-6..0.1 of 0, strong specular",
      scene_grazing, sample_grazing, 120, 300 },
    { "high_shininess", "shininess 64..128, n near the half vector",
      scene_high_shininess, sample_high_shininess, 120, 300 },
    { "low_shininess", "shininess 0..2 (0, 0.15, 0.5, 1, 2, random)",
      scene_low_shininess, sample_low_shininess, 120, 300 },
    { "spot_edge", "cos to the spot axis within 1e-6..0.03 of cos(cutoff), cutoff 0.5..90, exponent 0..128",
      scene_spot_edge, sample_spot_edge, 150, 300 },
    { "far_bright", "lights 10..30000 away, colours up to 1000, quadratic attenuation",
      scene_far_bright, sample_far_bright, 120, 300 },
    { "near_light", "vertex 0.001..0.1 from a positional light, k0 small or 0",
      scene_near_light, sample_near_light, 120, 300 },
    { "zero_normal", "zero normals (emission, ambient terms only)",
      scene_zero_normal, sample_zero_normal, 80, 300 },
    { "wide_colours", "every colour in -2..3",
      scene_wide_colours, sample_wide_colours, 120, 300 },
    { "two_sided", "two-sided lighting, distinct back material",
      scene_two_sided, sample_typical, 100, 300 },
    { "separate_specular", "separate specular colour, strong specular",
      scene_separate, sample_typical, 100, 300 },
    { "color_material", "each colour-material mode and face, random vertex colours",
      scene_color_material, sample_color_material, 150, 300 },
    { "huge_coords", "vertices and lights up to +-30000",
      scene_huge, sample_huge, 120, 300 },
};

#define NCATS ((int)(sizeof CATS / sizeof CATS[0]))

int gen_category_count(void)
{
    return NCATS;
}

const char *gen_category_name(int c)
{
    return c >= 0 && c < NCATS ? CATS[c].name : NULL;
}

const char *gen_category_description(int c)
{
    return c >= 0 && c < NCATS ? CATS[c].description : NULL;
}

int gen_category_find(const char *name)
{
    int c;
    for (c = 0; c < NCATS; c++)
        if (strcmp(CATS[c].name, name) == 0)
            return c;
    return -1;
}

size_t gen_category(int c, uint64_t seed, double scale, gen_scene_fn fn,
                    void *ctx)
{
    const category *cat;
    rng r;
    int nscenes, i;
    size_t total = 0, ns;
    scene_sample *samples;

    if (c < 0 || c >= NCATS || fn == NULL)
        return 0;
    cat = &CATS[c];
    if (seed == 0)
        seed = 0x5eed0000ull + (uint64_t)c * 0x10001ull;
    r.s = seed;
    rng_next(&r);
    nscenes = (int)(cat->scenes * scale + 0.5);
    if (nscenes < 1)
        nscenes = 1;
    ns = (size_t)cat->samples_per_scene;
    samples = malloc(ns * sizeof *samples);
    if (samples == NULL)
        return 0;

    for (i = 0; i < nscenes; i++) {
        scene sc;
        size_t j;
        scene_defaults(&sc);
        cat->build_scene(&r, &sc);
        gen_quantise_scene(&sc);
        for (j = 0; j < ns; j++) {
            int tries = 0, ok;
            do {
                ok = cat->build_sample(&r, &sc, &samples[j]);
                gen_quantise_sample(&samples[j]);
                ok = ok && sample_ok(&sc, &samples[j]);
            } while (!ok && ++tries < 1000);
            while (!ok && ++tries < 3000) {
                /* the aimed sample keeps failing: one nowhere special */
                sample_typical(&r, &sc, &samples[j]);
                gen_quantise_sample(&samples[j]);
                ok = sample_ok(&sc, &samples[j]);
            }
        }
        fn(&sc, samples, ns, ctx);
        total += ns;
    }
    free(samples);
    return total;
}
