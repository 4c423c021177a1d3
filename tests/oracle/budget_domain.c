/*
 * budget_domain.c - the inputs where the double reference is a fair
 * yardstick for the 1/255 accuracy budget (see budget_domain.h). Shared by
 * tests/fuzz/fuzz_light.c and tests/oracle/worst_search.c. Host code only.
 */
#include <math.h>

#include "oracle/budget_domain.h"
#include "oracle/ref_lighting.h"

static double dot3(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static double norm3(double v[3])
{
    double len = sqrt(dot3(v, v));
    int k;
    for (k = 0; k < 3; k++)
        v[k] = len > 0.0 ? v[k] / len : 0.0;
    return len;
}

static double amax3(const double v[4])
{
    double m = fabs(v[0]);
    if (fabs(v[1]) > m) m = fabs(v[1]);
    if (fabs(v[2]) > m) m = fabs(v[2]);
    return m;
}

/* The compile step keeps every colour product and base colour of a program
 * at one fixed-point scale, 2^-mant_bits, set by the largest of them
 * (src/light/fxl_compile.c: mant_bits = 60 - bitlen of the largest Q32.32
 * magnitude, at most 32): each product is rounded to within half a step.
 * A light whose attenuation varies multiplies its products, and so their
 * rounding, by its attenuation att at the vertex. Where 3 products' half
 * steps times att exceed half a display step, the rounding alone can break
 * the budget: README (number formats) documents this limit, and it is
 * excluded here. (Upper bounds of each magnitude are used, so the scale
 * estimated here is never finer than the library's.) */
static int scale_ok(const scene *sc, int f, double ma, double md, double ms,
                    double me, const double pos[3], const char **why)
{
    double maxmag = me + ma * amax3(sc->model_ambient), q;
    int i, mant_bits;

    for (i = 0; i < SCENE_MAX_LIGHTS; i++) {
        const scene_light *l = &sc->light[i];
        double p[3] = { ma * amax3(l->ambient), md * amax3(l->diffuse), ms * amax3(l->specular) };
        int k;
        if (!l->enabled)
            continue;
        for (k = 0; k < 3; k++)
            if (p[k] > maxmag)
                maxmag = p[k];
    }
    if (maxmag <= 0.0)
        return 1;
    mant_bits = 60 - ((int)floor(log2(maxmag * 4294967296.0)) + 1);
    if (mant_bits > 32)
        mant_bits = 32;
    q = ldexp(1.0, -mant_bits);
    for (i = 0; i < SCENE_MAX_LIGHTS; i++) {
        const scene_light *l = &sc->light[i];
        double v[3], d, att;
        int k;
        if (!l->enabled || l->position[3] == 0.0 ||
            (l->attenuation[1] == 0.0 && l->attenuation[2] == 0.0))
            continue; /* constant attenuation: folded into the products */
        for (k = 0; k < 3; k++)
            v[k] = l->position[k] / l->position[3] - pos[k];
        d = sqrt(dot3(v, v));
        att = 1.0 / (l->attenuation[0] + l->attenuation[1] * d + l->attenuation[2] * d * d);
        if (!(att * 3.0 * q / 2.0 <= 0.5 / 255.0)) {
            *why = "attenuation x the program's colour scale step beyond half a display step";
            return 0;
        }
    }
    (void)f;
    return 1;
}

/* How much rounding the input of a power can cost: x^p's largest change
 * (x clamped at 0, as the equation clamps n.h and the spot cosine) when x
 * moves by delta either way. For p >= 1 this is at most 2 p delta; for
 * p < 1 it is unbounded in slope at 0, about delta^p within delta of 0. */
static double power_swing(double x, double p, double delta)
{
    double hi = fabs(x) + delta, lo = fabs(x) - delta;
    if (p == 0.0)
        return 0.0; /* x^0 = 1 everywhere the term is on */
    return pow(hi, p) - (lo > 0.0 ? pow(lo, p) : 0.0);
}

int in_budget_domain(const scene *sc, const double pos[3],
                            const double nrm[3], const double vc[4],
                            const char **why)
{
    double n[3] = { nrm[0], nrm[1], nrm[2] }, eye[3];
    double mag[2] = { 0.0, 0.0 };
    double fa[2], fd[2], fs[2]; /* per face: the ambient, diffuse and
                                   specular colour the lights multiply */
    int zero_normal = norm3(n) == 0.0;
    int i, f;

    if (sc->local_viewer) {
        eye[0] = -pos[0];
        eye[1] = -pos[1];
        eye[2] = -pos[2];
        norm3(eye);
    } else {
        eye[0] = eye[1] = 0.0;
        eye[2] = 1.0;
    }
    for (f = 0; f < 2; f++) {
        const scene_material *m = &sc->material[f];
        int cm = sc->color_material != SCENE_CM_NONE &&
                 ((sc->color_material_face >> f) & 1);
        double vm = amax3(vc);
        double ma = cm && (sc->color_material == SCENE_CM_AMBIENT ||
                           sc->color_material == SCENE_CM_AMBIENT_AND_DIFFUSE)
                        ? vm : amax3(m->ambient);
        double md = cm && (sc->color_material == SCENE_CM_DIFFUSE ||
                           sc->color_material == SCENE_CM_AMBIENT_AND_DIFFUSE)
                        ? vm : amax3(m->diffuse);
        double ms = cm && sc->color_material == SCENE_CM_SPECULAR ? vm
                                                                  : amax3(m->specular);
        double me = cm && sc->color_material == SCENE_CM_EMISSION ? vm
                                                                  : amax3(m->emission);
        fa[f] = ma;
        fd[f] = md;
        fs[f] = ms;
        mag[f] = me + ma * amax3(sc->model_ambient);
        for (i = 0; i < SCENE_MAX_LIGHTS; i++) {
            const scene_light *l = &sc->light[i];
            double att = 1.0;
            if (!l->enabled)
                continue;
            if (l->position[3] != 0.0) {
                double v[3], d, den;
                int k;
                for (k = 0; k < 3; k++) {
                    double q = l->position[k] / l->position[3];
                    if (!(fabs(q) < 32767.0)) {
                        *why = "light position x/w beyond Q16.16";
                        return 0;
                    }
                    v[k] = q - pos[k];
                }
                d = sqrt(dot3(v, v));
                den = l->attenuation[0] + l->attenuation[1] * d +
                      l->attenuation[2] * d * d;
                if (!(den > 0.0)) {
                    *why = "infinite attenuation";
                    return 0;
                }
                att = 1.0 / den;
            }
            mag[f] += att * (ma * amax3(l->ambient) + md * amax3(l->diffuse) +
                             ms * amax3(l->specular));
            {
                /* the library folds each material x light product (the
                 * light colour alone where the vertex colour stands in for
                 * the material's), divided by a constant k0, at compile
                 * time and saturates it at +-32767 (documented) */
                int cma = cm && (sc->color_material == SCENE_CM_AMBIENT ||
                                 sc->color_material == SCENE_CM_AMBIENT_AND_DIFFUSE);
                int cmd = cm && (sc->color_material == SCENE_CM_DIFFUSE ||
                                 sc->color_material == SCENE_CM_AMBIENT_AND_DIFFUSE);
                int cms = cm && sc->color_material == SCENE_CM_SPECULAR;
                double k0 = l->position[3] != 0.0 && l->attenuation[1] == 0.0 &&
                                    l->attenuation[2] == 0.0
                                ? l->attenuation[0] : 1.0;
                double pa = (cma ? 1.0 : amax3(m->ambient)) * amax3(l->ambient) / k0;
                double pd = (cmd ? 1.0 : amax3(m->diffuse)) * amax3(l->diffuse) / k0;
                double ps = (cms ? 1.0 : amax3(m->specular)) * amax3(l->specular) / k0;
                if (!(pa < 32767.0 && pd < 32767.0 && ps < 32767.0)) {
                    *why = "a colour product beyond +-32767 (saturates, documented)";
                    return 0;
                }
            }
        }
        if (!scale_ok(sc, f, ma, md, ms, me, pos, why))
            return 0;
        if (!(mag[f] <= BUDGET_MAGNITUDE)) {
            *why = "sum of |terms| beyond BUDGET_MAGNITUDE";
            return 0;
        }
    }
    for (i = 0; i < SCENE_MAX_LIGHTS; i++) {
        const scene_light *l = &sc->light[i];
        double L[3], h[3], hlen, d;
        int k;
        if (!l->enabled)
            continue;
        if (l->position[3] == 0.0) {
            for (k = 0; k < 3; k++)
                L[k] = l->position[k];
        } else {
            for (k = 0; k < 3; k++)
                L[k] = l->position[k] / l->position[3] - pos[k];
        }
        if (norm3(L) == 0.0)
            continue; /* L = 0: no edge */
        if (!zero_normal && fabs(dot3(n, L)) < BUDGET_EDGE_MARGIN) {
            *why = "n.L within 1e-6 of 0";
            return 0;
        }
        if (l->spot_cutoff != 180.0) {
            double s[3] = { l->spot_direction[0], l->spot_direction[1],
                            l->spot_direction[2] };
            double c;
            norm3(s);
            c = -dot3(L, s);
            if (fabs(c - ref_cos_deg(l->spot_cutoff)) < BUDGET_EDGE_MARGIN) {
                *why = "spot cone edge within 1e-6";
                return 0;
            }
        }
        for (k = 0; k < 3; k++)
            h[k] = L[k] + eye[k];
        hlen = sqrt(dot3(h, h));
        if (!zero_normal && hlen < BUDGET_EDGE_MARGIN) {
            *why = "half vector of length < 1e-6";
            return 0;
        }
        if (zero_normal)
            continue;
        /* Conditioning of the powers: the library's n.h and spot cosine
         * are dot products of Q2.30 unit vectors, each off by up to about
         * BUDGET_UNIT_ERR; the half vector's direction error is that
         * divided by |L + eye| (the sum cancels as the light nears the
         * direction opposite the eye: docs/error-bound.md H1). Where that
         * input error alone moves a power term by more than
         * BUDGET_SWING of a display step (x^p for p < 1 near x = 0: H2,
         * or any p with a half vector that cancels), no rounding to the
         * formats can meet the budget and the double reference is no
         * yardstick. (Fuzz finding nh-cancel-shininess-0.22: |L + eye| =
         * 4.9e-5, shininess 0.216, exact n.h -2.4e-5: library 28/255 off.) */
        {
            double att = 1.0, lm[2] = { 0.0, 0.0 }, sm[2] = { 0.0, 0.0 };
            double nh = dot3(n, h) / hlen;
            double d_nh = BUDGET_UNIT_ERR / hlen + BUDGET_UNIT_ERR;
            if (l->position[3] != 0.0) {
                double v[3];
                for (k = 0; k < 3; k++)
                    v[k] = l->position[k] / l->position[3] - pos[k];
                d = sqrt(dot3(v, v));
                att = 1.0 / (l->attenuation[0] + l->attenuation[1] * d +
                             l->attenuation[2] * d * d);
            }
            for (f = 0; f < 2; f++) {
                lm[f] = att * (fa[f] * amax3(l->ambient) + fd[f] * amax3(l->diffuse) +
                               fs[f] * amax3(l->specular));
                sm[f] = att * fs[f] * amax3(l->specular);
            }
            if (sm[0] < sm[1])
                sm[0] = sm[1];
            if (lm[0] < lm[1])
                lm[0] = lm[1];
            if (sm[0] * power_swing(nh, sc->material[0].shininess, d_nh) > BUDGET_SWING / 255.0 ||
                sm[0] * power_swing(nh, sc->material[1].shininess, d_nh) > BUDGET_SWING / 255.0) {
                *why = "n.h within its rounding of where (n.h)^shininess is ill-conditioned";
                return 0;
            }
            if (l->spot_cutoff != 180.0) {
                double s[3] = { l->spot_direction[0], l->spot_direction[1],
                                l->spot_direction[2] };
                norm3(s);
                if (lm[0] * power_swing(-dot3(L, s), l->spot_exponent,
                                        2.0 * BUDGET_UNIT_ERR) > BUDGET_SWING / 255.0) {
                    *why = "spot cosine within its rounding of where cos^exponent is ill-conditioned";
                    return 0;
                }
            }
        }
    }
    return 1;
}
