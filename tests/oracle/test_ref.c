/*
 * test_ref.c - sanity check of the double reference (tests/oracle/ref_lighting.c)
 * against cases worked out by hand from docs/lighting.md.
 *
 * Every expected number below is computed on paper from the equation, not
 * by running the reference; the comment next to each case shows the sum.
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>

#include <cmocka.h>

#include "oracle/ref_lighting.h"
#include "scene/scene.h"

#define EPS 1e-12

static void near(double got, double want, const char *what, int line)
{
    if (!(fabs(got - want) <= EPS)) {
        print_error("line %d: %s = %.15g, expected %.15g\n", line, what, got,
                    want);
        fail();
    }
}

#define NEAR(got, want) near((got), (want), #got, __LINE__)
#define NEAR4(v, r, g, b, a)    \
    do {                        \
        NEAR((v)[0], (r));      \
        NEAR((v)[1], (g));      \
        NEAR((v)[2], (b));      \
        NEAR((v)[3], (a));      \
    } while (0)

static void set4(double d[4], double a, double b, double c, double e)
{
    d[0] = a;
    d[1] = b;
    d[2] = c;
    d[3] = e;
}

static void set3(double d[3], double a, double b, double c)
{
    d[0] = a;
    d[1] = b;
    d[2] = c;
}

/* A dark scene: GL defaults but no ambient anywhere and no specular, one
 * enabled white light 0 (directional from +z). */
static void dark_scene(scene *sc)
{
    int f;
    scene_defaults(sc);
    set4(sc->model_ambient, 0, 0, 0, 1);
    for (f = 0; f < 2; f++) {
        set4(sc->material[f].ambient, 0, 0, 0, 1);
        set4(sc->material[f].diffuse, 0, 0, 0, 1);
        set4(sc->material[f].specular, 0, 0, 0, 1);
        set4(sc->material[f].emission, 0, 0, 0, 1);
    }
    sc->light[0].enabled = 1;
}

static const double ORIGIN[3] = { 0, 0, 0 };

/* Directional light from +z, normal 60 degrees off z: n.L = cos 60 = 0.5,
 * colour = 0.5 * d_cm * d_cl. */
static void test_diffuse_60(void **state)
{
    scene sc;
    double n[3], c[4];
    (void)state;
    dark_scene(&sc);
    set4(sc.material[0].diffuse, 0.8, 0.6, 0.4, 1.0);
    set3(n, sqrt(3.0) / 2.0, 0.0, 0.5);
    ref_shade(&sc, ORIGIN, n, NULL, c, NULL);
    NEAR4(c, 0.4, 0.3, 0.2, 1.0);
    /* the normal need not be unit: x10 gives the same */
    set3(n, 10.0 * sqrt(3.0) / 2.0, 0.0, 5.0);
    ref_shade(&sc, ORIGIN, n, NULL, c, NULL);
    NEAR4(c, 0.4, 0.3, 0.2, 1.0);
    /* light colour multiplies per channel */
    set4(sc.light[0].diffuse, 0.5, 1.0, 0.25, 1.0);
    ref_shade(&sc, ORIGIN, n, NULL, c, NULL);
    NEAR4(c, 0.2, 0.3, 0.05, 1.0);
}

/* Directional light from +x, infinite viewer: h = (1,0,0)+(0,0,1),
 * h_hat = (1,0,1)/sqrt2. Normal (0.6, 0, 0.8): n.L = 0.6,
 * n.h_hat = 1.4/sqrt2, squared = 1.96/2 = 0.98.
 * colour = 0.6 * 0.5 + 0.98 * 0.2 = 0.3 + 0.196 = 0.496. */
static void test_specular_shininess_2(void **state)
{
    scene sc;
    double n[3], c[4];
    (void)state;
    dark_scene(&sc);
    set4(sc.light[0].position, 1, 0, 0, 0);
    set4(sc.material[0].diffuse, 0.5, 0.5, 0.5, 1.0);
    set4(sc.material[0].specular, 0.2, 0.2, 0.2, 1.0);
    sc.material[0].shininess = 2.0;
    set3(n, 0.6, 0.0, 0.8);
    ref_shade(&sc, ORIGIN, n, NULL, c, NULL);
    NEAR4(c, 0.496, 0.496, 0.496, 1.0);
    /* separate specular does not change an unclamped sum */
    sc.separate_specular = 1;
    ref_shade(&sc, ORIGIN, n, NULL, c, NULL);
    NEAR4(c, 0.496, 0.496, 0.496, 1.0);
}

/* f_i: no highlight unless n.L > 0, even where n.h_hat > 0. */
static void test_no_highlight_on_unlit_side(void **state)
{
    scene sc;
    double n[3], c[4];
    (void)state;
    dark_scene(&sc);
    set4(sc.light[0].position, 1, 0, 0, 0);
    set4(sc.material[0].specular, 1, 1, 1, 1);
    sc.material[0].shininess = 1.0;
    /* n.L = 0 exactly: n.h_hat = 1/sqrt2 but f = 0 */
    set3(n, 0, 0, 1);
    ref_shade(&sc, ORIGIN, n, NULL, c, NULL);
    NEAR4(c, 0, 0, 0, 1);
    /* n.L = -0.6 < 0, n.h_hat = 0.2/sqrt2 > 0: still no highlight */
    set3(n, -0.6, 0, 0.8);
    ref_shade(&sc, ORIGIN, n, NULL, c, NULL);
    NEAR4(c, 0, 0, 0, 1);
}

/* 0^0 = 1: n.L = 1/sqrt2 > 0 and n.h_hat = 0 exactly. */
static void test_zero_to_the_zero(void **state)
{
    scene sc;
    double n[3], c[4];
    (void)state;
    dark_scene(&sc);
    set4(sc.light[0].position, 1, 0, 0, 0);
    set4(sc.material[0].specular, 0.25, 0.25, 0.25, 1);
    set3(n, 1, 0, -1); /* h_hat = (1,0,1)/sqrt2: n.h_hat = 0 */
    sc.material[0].shininess = 0.0;
    ref_shade(&sc, ORIGIN, n, NULL, c, NULL);
    NEAR4(c, 0.25, 0.25, 0.25, 1);
    sc.material[0].shininess = 1.0;
    ref_shade(&sc, ORIGIN, n, NULL, c, NULL);
    NEAR4(c, 0, 0, 0, 1);
}

/* Local viewer: V = (-1,0,0), eye direction (1,0,0); light from +z.
 * h_hat = (1,0,1)/sqrt2; n = (0.6,0,0.8): n.h^2 = 0.98, n.L = 0.8.
 * Infinite viewer: h_hat = (0,0,1), n.h^2 = 0.64. */
static void test_local_viewer(void **state)
{
    scene sc;
    double n[3], v[3], c[4];
    (void)state;
    dark_scene(&sc);
    set4(sc.material[0].specular, 0.5, 0.5, 0.5, 1);
    sc.material[0].shininess = 2.0;
    set3(n, 0.6, 0, 0.8);
    set3(v, -1, 0, 0);
    ref_shade(&sc, v, n, NULL, c, NULL);
    NEAR4(c, 0.32, 0.32, 0.32, 1);
    sc.local_viewer = 1;
    ref_shade(&sc, v, n, NULL, c, NULL);
    NEAR4(c, 0.49, 0.49, 0.49, 1);
}

/* Positional light at distance 1 with k = (1,2,4): att = 1/7.
 * n.L = 1; colour = (0.35 * 1 + 1 * 0.7) / 7 = 0.05 + 0.1 = 0.15. */
static void test_attenuation(void **state)
{
    scene sc;
    double n[3], c[4];
    (void)state;
    dark_scene(&sc);
    set4(sc.light[0].position, 0, 0, 1, 1);
    set4(sc.light[0].ambient, 0.35, 0.35, 0.35, 1);
    set4(sc.material[0].ambient, 1, 1, 1, 1);
    set4(sc.material[0].diffuse, 0.7, 0.7, 0.7, 1);
    sc.light[0].attenuation[0] = 1;
    sc.light[0].attenuation[1] = 2;
    sc.light[0].attenuation[2] = 4;
    set3(n, 0, 0, 1);
    ref_shade(&sc, ORIGIN, n, NULL, c, NULL);
    NEAR4(c, 0.15, 0.15, 0.15, 1);
    /* same point written with w = 2 */
    set4(sc.light[0].position, 0, 0, 2, 2);
    ref_shade(&sc, ORIGIN, n, NULL, c, NULL);
    NEAR4(c, 0.15, 0.15, 0.15, 1);
    /* distance 2: 1/(1 + 4 + 16) = 1/21; 1.05/21 = 0.05 */
    set4(sc.light[0].position, 0, 0, 2, 1);
    ref_shade(&sc, ORIGIN, n, NULL, c, NULL);
    NEAR4(c, 0.05, 0.05, 0.05, 1);
    /* a directional light is never attenuated */
    set4(sc.light[0].position, 0, 0, 2, 0);
    ref_shade(&sc, ORIGIN, n, NULL, c, NULL);
    NEAR4(c, 1.0, 1.0, 1.0, 1); /* 0.35 + 0.7 = 1.05, clamped */
}

/* Vertex on a positional light with k0 = 0: att = +inf, clamp by sign. */
static void test_on_the_light(void **state)
{
    scene sc;
    double n[3], c[4];
    (void)state;
    dark_scene(&sc);
    set4(sc.material[0].emission, 0.25, 0.25, 0.25, 1);
    set4(sc.material[0].ambient, 1, 1, 1, 1);
    set4(sc.material[0].diffuse, 1, 1, 1, 1);
    set4(sc.light[0].position, 0, 0, 0, 1);
    sc.light[0].attenuation[0] = 0;
    sc.light[0].attenuation[1] = 1;
    set4(sc.light[0].ambient, 0.5, -0.5, 0.0, 1);
    set3(n, 0, 0, 1);
    /* L = 0: no diffuse; ambient +inf / -inf / 0 -> 1, 0, 0.25 */
    ref_shade(&sc, ORIGIN, n, NULL, c, NULL);
    NEAR4(c, 1.0, 0.0, 0.25, 1);
}

/* Spot light at the origin pointing down -z (direction not unit), vertex
 * at (1, 0, -sqrt3): 2 away, 30 degrees off the axis, cos = sqrt3/2;
 * exponent 3 -> (sqrt3/2)^3 = 3 sqrt3 / 8. The normal faces the light. */
static void test_spot(void **state)
{
    scene sc;
    double n[3], v[3], c[4];
    double s3 = sqrt(3.0);
    double want = 3.0 * s3 / 8.0;
    (void)state;
    dark_scene(&sc);
    set4(sc.material[0].diffuse, 1, 1, 1, 1);
    set4(sc.light[0].position, 0, 0, 0, 1);
    set3(sc.light[0].spot_direction, 0, 0, -5);
    sc.light[0].spot_exponent = 3;
    sc.light[0].spot_cutoff = 45;
    set3(v, 1, 0, -s3);
    set3(n, -1, 0, s3);
    ref_shade(&sc, v, n, NULL, c, NULL);
    NEAR4(c, want, want, want, 1);
    /* outside a 20 degree cone: 0 */
    sc.light[0].spot_cutoff = 20;
    ref_shade(&sc, v, n, NULL, c, NULL);
    NEAR4(c, 0, 0, 0, 1);
    /* on the axis: 1^3 = 1 for any cutoff */
    set3(v, 0, 0, -2);
    set3(n, 0, 0, 1);
    ref_shade(&sc, v, n, NULL, c, NULL);
    NEAR4(c, 1, 1, 1, 1);
    /* cutoff 180: no spot, spot = 1 off the axis too */
    sc.light[0].spot_cutoff = 180;
    set3(v, 1, 0, -s3);
    set3(n, -1, 0, s3);
    ref_shade(&sc, v, n, NULL, c, NULL);
    NEAR4(c, 1, 1, 1, 1);
}

/* Cutoff exactly 90: the cone test is on the plain dot product (fixlight's
 * departure from GL's clamped one, docs/lighting.md section 5). A vertex
 * behind the spot's plane (cos -1) is outside: dark whatever the exponent.
 * One on the plane (cos 0 >= cos 90 = 0) is inside: spot = 0^e, 1 for
 * e = 0, else 0. Colour = spot * (a_cm a_cli 0.5 + n.L d_cm 0.3). */
static void test_spot_cutoff_90(void **state)
{
    scene sc;
    double n[3], v[3], c[4];
    (void)state;
    dark_scene(&sc);
    set4(sc.material[0].ambient, 1, 1, 1, 1);
    set4(sc.material[0].diffuse, 0.3, 0.3, 0.3, 1);
    set4(sc.light[0].ambient, 0.5, 0.5, 0.5, 1);
    set4(sc.light[0].position, 0, 0, 0, 1);
    set3(sc.light[0].spot_direction, 0, 0, -1);
    sc.light[0].spot_cutoff = 90;
    sc.light[0].spot_exponent = 0;
    set3(v, 0, 0, 2); /* behind, facing the light */
    set3(n, 0, 0, -1);
    ref_shade(&sc, v, n, NULL, c, NULL);
    NEAR4(c, 0, 0, 0, 1);
    set3(v, 2, 0, 0); /* on the plane, facing the light */
    set3(n, -1, 0, 0);
    ref_shade(&sc, v, n, NULL, c, NULL);
    NEAR4(c, 0.8, 0.8, 0.8, 1);
    sc.light[0].spot_exponent = 3;
    ref_shade(&sc, v, n, NULL, c, NULL);
    NEAR4(c, 0, 0, 0, 1);
    set3(v, 0, 0, 2);
    set3(n, 0, 0, -1);
    ref_shade(&sc, v, n, NULL, c, NULL);
    NEAR4(c, 0, 0, 0, 1);
}

/* A vertex behind a cutoff-90 spot's plane: light at (10, 0, -5), spot direction +x, exponent 0;
 * the vertex (0, 0, -5) is 10 behind the spot's plane, its normal toward
 * the light. Cutoff 90 and 89.99 both leave it dark (GL's clamped test
 * would light it at 90: 0.8); in front, on the axis, it gets d_cm 0.8. */
static void test_spot_cutoff_90_behind(void **state)
{
    static const double cutoffs[2] = { 90, 89.99 };
    scene sc;
    double n[3], v[3], c[4];
    int i;
    (void)state;
    dark_scene(&sc);
    set4(sc.material[0].diffuse, 0.8, 0.8, 0.8, 1);
    set4(sc.light[0].position, 10, 0, -5, 1);
    set3(sc.light[0].spot_direction, 1, 0, 0);
    sc.light[0].spot_exponent = 0;
    for (i = 0; i < 2; i++) {
        sc.light[0].spot_cutoff = cutoffs[i];
        set3(v, 0, 0, -5);
        set3(n, 1, 0, 0);
        ref_shade(&sc, v, n, NULL, c, NULL);
        NEAR4(c, 0, 0, 0, 1);
        set3(v, 20, 0, -5);
        set3(n, -1, 0, 0);
        ref_shade(&sc, v, n, NULL, c, NULL);
        NEAR4(c, 0.8, 0.8, 0.8, 1);
    }
}

/* A directional spot: light from +z travels along -z; spot axis (1,0,-1)
 * is 45 degrees off: cos = 1/sqrt2. Cutoff 60, exponent 2 -> 0.5;
 * cutoff 30 -> 0. */
static void test_directional_spot(void **state)
{
    scene sc;
    double n[3], c[4];
    (void)state;
    dark_scene(&sc);
    set4(sc.material[0].diffuse, 1, 1, 1, 1);
    set3(sc.light[0].spot_direction, 1, 0, -1);
    sc.light[0].spot_exponent = 2;
    sc.light[0].spot_cutoff = 60;
    set3(n, 0, 0, 1);
    ref_shade(&sc, ORIGIN, n, NULL, c, NULL);
    NEAR4(c, 0.5, 0.5, 0.5, 1);
    sc.light[0].spot_cutoff = 30;
    ref_shade(&sc, ORIGIN, n, NULL, c, NULL);
    NEAR4(c, 0, 0, 0, 1);
}

/* n = L = h_hat = +z: diffuse d_cm, specular s_cm.
 * d_cm = (-0.5, 0.2, 0.5), s_cm = (0.3, 0.3, 0.9):
 * single:   clamp(d + s)        = (clamp(-0.2), 0.5, clamp(1.4)) = (0, 0.5, 1)
 * separate: clamp(clamp(d) + clamp(s)) = (0 + 0.3, 0.2 + 0.3, clamp(1.4))
 *                                      = (0.3, 0.5, 1) */
static void test_separate_specular(void **state)
{
    scene sc;
    double n[3], c[4], p[4], s[4];
    (void)state;
    dark_scene(&sc);
    set4(sc.material[0].diffuse, -0.5, 0.2, 0.5, 0.75);
    set4(sc.material[0].specular, 0.3, 0.3, 0.9, 1);
    sc.material[0].shininess = 7;
    set3(n, 0, 0, 1);
    ref_shade(&sc, ORIGIN, n, NULL, c, NULL);
    NEAR4(c, 0, 0.5, 1, 0.75);
    sc.separate_specular = 1;
    ref_shade(&sc, ORIGIN, n, NULL, c, NULL);
    NEAR4(c, 0.3, 0.5, 1, 0.75);
    /* the unclamped parts */
    ref_light_face(&sc, 0, ORIGIN, n, NULL, p, s);
    NEAR4(p, -0.5, 0.2, 0.5, 0.75);
    NEAR4(s, 0.3, 0.3, 0.9, 0);
    /* a secondary above 1 saturates the sum */
    set4(sc.material[0].specular, 2, 2, 2, 1);
    ref_shade(&sc, ORIGIN, n, NULL, c, NULL);
    NEAR4(c, 1, 1, 1, 0.75);
}

/* Two-sided: light from +z, normal +z. Front lit by the diffuse light;
 * back (normal -z) gets only e_b + a_b * (a_cs + a_cl):
 * (0.1,0.2,0.3) + 0.5 * (0.2 + 0.2) = (0.3, 0.4, 0.5), alpha = d_b alpha. */
static void test_two_sided(void **state)
{
    scene sc;
    double n[3], f[4], b[4];
    (void)state;
    dark_scene(&sc);
    set4(sc.model_ambient, 0.2, 0.2, 0.2, 1);
    set4(sc.light[0].ambient, 0.2, 0.2, 0.2, 1);
    set4(sc.material[0].diffuse, 0.6, 0.5, 0.4, 1);
    set4(sc.material[1].diffuse, 0.9, 0.9, 0.9, 0.25);
    set4(sc.material[1].ambient, 0.5, 0.5, 0.5, 1);
    set4(sc.material[1].emission, 0.1, 0.2, 0.3, 1);
    set3(n, 0, 0, 1);
    /* one-sided: back is the front colour */
    ref_shade(&sc, ORIGIN, n, NULL, f, b);
    NEAR4(f, 0.6, 0.5, 0.4, 1);
    NEAR4(b, 0.6, 0.5, 0.4, 1);
    sc.two_side = 1;
    ref_shade(&sc, ORIGIN, n, NULL, f, b);
    NEAR4(f, 0.6, 0.5, 0.4, 1);
    NEAR4(b, 0.3, 0.4, 0.5, 0.25);
    /* light from -z: now the back is lit: 0.3 + 0.9 -> clamp 1 */
    set4(sc.light[0].position, 0, 0, -1, 0);
    ref_shade(&sc, ORIGIN, n, NULL, f, b);
    NEAR4(f, 0, 0, 0, 1);
    NEAR4(b, 1, 1, 1, 0.25);
}

/* Colour material. n = L = h_hat = +z, shininess 10 (1^10 = 1).
 * c = e + a * (a_cs + a_cl) + d + s with a_cs = 0.2, a_cl = 0.1:
 * e = (0.01, 0.02, 0.03), a = 0.1, d = 0.2 (alpha 0.9), s = 0.05,
 * vertex colour v = (0.4, 0.3, 0.2, 0.6). */
static void cm_scene(scene *sc)
{
    dark_scene(sc);
    set4(sc->model_ambient, 0.2, 0.2, 0.2, 1);
    set4(sc->light[0].ambient, 0.1, 0.1, 0.1, 1);
    set4(sc->material[0].emission, 0.01, 0.02, 0.03, 1);
    set4(sc->material[0].ambient, 0.1, 0.1, 0.1, 1);
    set4(sc->material[0].diffuse, 0.2, 0.2, 0.2, 0.9);
    set4(sc->material[0].specular, 0.05, 0.05, 0.05, 1);
    sc->material[0].shininess = 10;
    sc->material[1] = sc->material[0];
}

static void test_color_material(void **state)
{
    static const double v[4] = { 0.4, 0.3, 0.2, 0.6 };
    static const double n[3] = { 0, 0, 1 };
    scene sc;
    double c[4], b[4];
    (void)state;
    cm_scene(&sc);
    /* none: 0.01 + 0.03 + 0.2 + 0.05 = 0.29; 0.30; 0.31 */
    ref_shade(&sc, ORIGIN, n, v, c, NULL);
    NEAR4(c, 0.29, 0.30, 0.31, 0.9);
    sc.color_material_face = 3;
    /* ambient: e + v*0.3 + 0.25 */
    sc.color_material = SCENE_CM_AMBIENT;
    ref_shade(&sc, ORIGIN, n, v, c, NULL);
    NEAR4(c, 0.38, 0.36, 0.34, 0.9);
    /* diffuse: e + 0.03 + v + 0.05, alpha from v */
    sc.color_material = SCENE_CM_DIFFUSE;
    ref_shade(&sc, ORIGIN, n, v, c, NULL);
    NEAR4(c, 0.49, 0.40, 0.31, 0.6);
    /* specular: e + 0.03 + 0.2 + v */
    sc.color_material = SCENE_CM_SPECULAR;
    ref_shade(&sc, ORIGIN, n, v, c, NULL);
    NEAR4(c, 0.64, 0.55, 0.46, 0.9);
    /* emission: v + 0.03 + 0.2 + 0.05 */
    sc.color_material = SCENE_CM_EMISSION;
    ref_shade(&sc, ORIGIN, n, v, c, NULL);
    NEAR4(c, 0.68, 0.58, 0.48, 0.9);
    /* ambient and diffuse: e + v*0.3 + v + 0.05, alpha from v */
    sc.color_material = SCENE_CM_AMBIENT_AND_DIFFUSE;
    ref_shade(&sc, ORIGIN, n, v, c, NULL);
    NEAR4(c, 0.58, 0.46, 0.34, 0.6);

    /* faces: two-sided, the back (normal -z) is unlit: e + a * 0.3 */
    sc.two_side = 1;
    sc.color_material = SCENE_CM_AMBIENT;
    sc.color_material_face = 1; /* front only */
    ref_shade(&sc, ORIGIN, n, v, c, b);
    NEAR4(c, 0.38, 0.36, 0.34, 0.9);
    NEAR4(b, 0.04, 0.05, 0.06, 0.9);
    sc.color_material_face = 2; /* back only */
    ref_shade(&sc, ORIGIN, n, v, c, b);
    NEAR4(c, 0.29, 0.30, 0.31, 0.9);
    NEAR4(b, 0.13, 0.11, 0.09, 0.9);
    sc.color_material = SCENE_CM_DIFFUSE;
    sc.color_material_face = 3; /* both: alpha from v on both faces */
    ref_shade(&sc, ORIGIN, n, v, c, b);
    NEAR4(c, 0.49, 0.40, 0.31, 0.6);
    NEAR4(b, 0.04, 0.05, 0.06, 0.6);
}

/* Zero normal: no diffuse, no specular, only e + a * (a_cs + a_cl). */
static void test_zero_normal(void **state)
{
    static const double n[3] = { 0, 0, 0 };
    scene sc;
    double c[4];
    (void)state;
    cm_scene(&sc);
    sc.material[0].shininess = 0; /* even with 0^0 there is no highlight */
    ref_shade(&sc, ORIGIN, n, NULL, c, NULL);
    NEAR4(c, 0.04, 0.05, 0.06, 0.9);
}

/* No light enabled: emission + a_cm * a_cs; alpha clamped. */
static void test_no_lights_and_alpha_clamp(void **state)
{
    static const double n[3] = { 0, 0, 1 };
    scene sc;
    double c[4];
    (void)state;
    cm_scene(&sc);
    sc.light[0].enabled = 0;
    set4(sc.material[0].diffuse, 0.2, 0.2, 0.2, 1.5);
    ref_shade(&sc, ORIGIN, n, NULL, c, NULL);
    NEAR4(c, 0.03, 0.04, 0.05, 1.0);
    set4(sc.material[0].diffuse, 0.2, 0.2, 0.2, -0.5);
    ref_shade(&sc, ORIGIN, n, NULL, c, NULL);
    NEAR4(c, 0.03, 0.04, 0.05, 0.0);
}

/* Several lights add up: two directional lights from +z and +x, normal
 * (0.6, 0, 0.8): 0.8 * 0.5 + 0.6 * 0.25 = 0.55 (diffuse only). */
static void test_two_lights(void **state)
{
    static const double n[3] = { 0.6, 0, 0.8 };
    scene sc;
    double c[4];
    (void)state;
    dark_scene(&sc);
    set4(sc.material[0].diffuse, 1, 1, 1, 1);
    set4(sc.light[0].diffuse, 0.5, 0.5, 0.5, 1);
    sc.light[3].enabled = 1;
    set4(sc.light[3].position, 1, 0, 0, 0);
    set4(sc.light[3].diffuse, 0.25, 0.25, 0.25, 1);
    ref_shade(&sc, ORIGIN, n, NULL, c, NULL);
    NEAR4(c, 0.55, 0.55, 0.55, 1);
}

static void test_cos_deg(void **state)
{
    (void)state;
    assert_true(ref_cos_deg(90.0) == 0.0);
    assert_true(ref_cos_deg(0.0) == 1.0);
    assert_true(ref_cos_deg(180.0) == -1.0);
    NEAR(ref_cos_deg(60.0), 0.5);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_diffuse_60),
        cmocka_unit_test(test_specular_shininess_2),
        cmocka_unit_test(test_no_highlight_on_unlit_side),
        cmocka_unit_test(test_zero_to_the_zero),
        cmocka_unit_test(test_local_viewer),
        cmocka_unit_test(test_attenuation),
        cmocka_unit_test(test_on_the_light),
        cmocka_unit_test(test_spot),
        cmocka_unit_test(test_spot_cutoff_90),
        cmocka_unit_test(test_spot_cutoff_90_behind),
        cmocka_unit_test(test_directional_spot),
        cmocka_unit_test(test_separate_specular),
        cmocka_unit_test(test_two_sided),
        cmocka_unit_test(test_color_material),
        cmocka_unit_test(test_zero_normal),
        cmocka_unit_test(test_no_lights_and_alpha_clamp),
        cmocka_unit_test(test_two_lights),
        cmocka_unit_test(test_cos_deg),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
