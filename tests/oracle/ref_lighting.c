/*
 * ref_lighting.c - double-precision reference of docs/lighting.md.
 * See ref_lighting.h for the conventions on degenerate inputs.
 *
 * It reads the scene's fields by name and does not walk the table of
 * parameters (fixlight/fxl_params.h), on purpose: it is the yardstick the
 * library, its table and the scene conversion are measured against, and a
 * reference that took its facts (which parameters there are, their
 * fields, counts and defaults) from that table would follow a wrong row
 * instead of catching it. An independent check cannot take its facts from
 * what it checks; a new parameter is written into it from the equation.
 */
#include <math.h>
#include <stddef.h>
#include <string.h>

#include "oracle/ref_lighting.h"
#include "util/clamp.h"

static const double PI = 3.14159265358979323846;

static double dot3(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/* out = v / |v|; the zero vector stays zero. out may alias v. */
static void normalize3(const double v[3], double out[3])
{
    double len = sqrt(dot3(v, v));
    int i;

    for (i = 0; i < 3; i++)
        out[i] = len > 0.0 ? v[i] / len : 0.0;
}

/* x^e for x >= 0, with x^0 = 1 (also 0^0). */
static double powz(double x, double e)
{
    if (e == 0.0)
        return 1.0;
    if (x <= 0.0)
        return 0.0;
    return pow(x, e);
}

/* att * v when att may be +infinity: the sign of v decides. */
static double scale_att(double att, double v)
{
    if (isinf(att))
        return v > 0.0 ? INFINITY : (v < 0.0 ? -INFINITY : 0.0);
    return att * v;
}

double ref_cos_deg(double deg)
{
    /* cos(x) = sin(90 - x): sin(0) is exactly 0, sin(+-pi/2) exactly +-1. */
    return sin((90.0 - deg) * (PI / 180.0));
}

void ref_light_face(const scene *sc, int face, const double pos[3],
                    const double normal[3], const double vcolor[4],
                    double primary[4], double secondary[4])
{
    static const double white[4] = { 1.0, 1.0, 1.0, 1.0 };
    scene_material m = sc->material[face];
    double n[3], eye[3];
    int i, k;
    int separate = sc->separate_specular != 0;

    if (vcolor == NULL)
        vcolor = white;

    /* Colour material: the vertex colour stands in for one material colour. */
    if (sc->color_material != SCENE_CM_NONE &&
        ((sc->color_material_face >> face) & 1)) {
        switch (sc->color_material) {
        case SCENE_CM_AMBIENT:
            memcpy(m.ambient, vcolor, sizeof m.ambient);
            break;
        case SCENE_CM_DIFFUSE:
            memcpy(m.diffuse, vcolor, sizeof m.diffuse);
            break;
        case SCENE_CM_SPECULAR:
            memcpy(m.specular, vcolor, sizeof m.specular);
            break;
        case SCENE_CM_EMISSION:
            memcpy(m.emission, vcolor, sizeof m.emission);
            break;
        case SCENE_CM_AMBIENT_AND_DIFFUSE:
            memcpy(m.ambient, vcolor, sizeof m.ambient);
            memcpy(m.diffuse, vcolor, sizeof m.diffuse);
            break;
        default:
            break;
        }
    }

    /* Unit normal of this face (zero stays zero). */
    normalize3(normal, n);
    if (face == 1)
        for (k = 0; k < 3; k++)
            n[k] = -n[k];

    /* Unit vector from the vertex to the eye (local viewer) or +z. */
    if (sc->local_viewer) {
        double toeye[3] = { -pos[0], -pos[1], -pos[2] };
        normalize3(toeye, eye);
    } else {
        eye[0] = 0.0;
        eye[1] = 0.0;
        eye[2] = 1.0;
    }

    /* e_cm + a_cm * a_cs */
    for (k = 0; k < 3; k++) {
        primary[k] = m.emission[k] + m.ambient[k] * sc->model_ambient[k];
        secondary[k] = 0.0;
    }

    for (i = 0; i < SCENE_MAX_LIGHTS; i++) {
        const scene_light *l = &sc->light[i];
        double L[3], h[3], hn[3];
        double att, spot, ndotl, diff, f, spec;

        if (!l->enabled)
            continue;

        /* Direction to the light and attenuation. */
        if (l->position[3] == 0.0) {
            normalize3(l->position, L);
            att = 1.0;
        } else {
            double w = l->position[3];
            double v[3], d, den;
            for (k = 0; k < 3; k++)
                v[k] = l->position[k] / w - pos[k];
            d = sqrt(dot3(v, v));
            normalize3(v, L);
            den = l->attenuation[0] + l->attenuation[1] * d +
                  l->attenuation[2] * d * d;
            att = den == 0.0 ? INFINITY : 1.0 / den;
        }

        /* Spot. */
        if (l->spot_cutoff == 180.0) {
            spot = 1.0;
        } else {
            double s[3], c;
            double negL[3] = { -L[0], -L[1], -L[2] };
            normalize3(l->spot_direction, s);
            /* the cone test on the plain dot product, not the clamped one
             * GL writes (docs/lighting.md, section 5): at cutoff 90 the
             * half-space behind the spot's plane stays dark. Inside the cone
             * c >= cos(cutoff) >= 0, so c needs no clamp for the power. */
            c = dot3(negL, s);
            spot = c >= ref_cos_deg(l->spot_cutoff)
                       ? powz(c, l->spot_exponent) : 0.0;
        }

        /* Diffuse and specular factors. */
        ndotl = dot3(n, L);
        diff = ndotl > 0.0 ? ndotl : 0.0;
        f = ndotl > 0.0 ? 1.0 : 0.0;
        for (k = 0; k < 3; k++)
            h[k] = L[k] + eye[k];
        normalize3(h, hn);
        {
            double ndoth = dot3(n, hn);
            if (ndoth < 0.0)
                ndoth = 0.0;
            spec = f != 0.0 ? powz(ndoth, m.shininess) : 0.0;
        }

        for (k = 0; k < 3; k++) {
            double amb = m.ambient[k] * l->ambient[k];
            double dif = diff * (m.diffuse[k] * l->diffuse[k]);
            double spc = spec * (m.specular[k] * l->specular[k]);
            if (separate) {
                primary[k] += scale_att(att, spot * (amb + dif));
                secondary[k] += scale_att(att, spot * spc);
            } else {
                primary[k] += scale_att(att, spot * (amb + dif + spc));
            }
        }
    }

    primary[3] = clamp01(m.diffuse[3]);
    secondary[3] = 0.0;
}

static void display(const scene *sc, int face, const double pos[3],
                    const double normal[3], const double vcolor[4],
                    double out[4])
{
    double p[4], s[4];
    int k;

    ref_light_face(sc, face, pos, normal, vcolor, p, s);
    for (k = 0; k < 4; k++) {
        if (sc->separate_specular)
            out[k] = clamp01(clamp01(p[k]) + clamp01(s[k]));
        else
            out[k] = clamp01(p[k]);
    }
}

void ref_shade(const scene *sc, const double pos[3], const double normal[3],
               const double vcolor[4], double front[4], double back[4])
{
    display(sc, 0, pos, normal, vcolor, front);
    if (back == NULL)
        return;
    if (sc->two_side)
        display(sc, 1, pos, normal, vcolor, back);
    else
        memcpy(back, front, 4 * sizeof *back);
}
