/*
 * test_osmesa.c - checks the OSMesa oracle (tests/osmesa_oracle.c) against
 * hand-computed values of docs/lighting.md, and asserts each documented
 * place where Mesa departs from the exact equation
 * (docs/osmesa-differences.md), so a Mesa upgrade that changes one of them
 * makes this test fail and the document gets revisited.
 *
 * Never passes silently: without OSMesa it FAILS and says what to install.
 */
#include <stdio.h>

#ifdef OSM_MISSING
int main(void)
{
    printf("FAIL: OSMesa headers/library not found: "
           "apt-get install libosmesa6-dev\n");
    return 1;
}
#else

#include <math.h>
#include <string.h>

#include "osmesa_oracle.h"

static int failures, checks;
static double tol = 2e-6;        /* float pipeline: ~1e-7 seen */
static double max_err;           /* over the "agrees with the spec" checks */
static const char *max_err_name = "-";

static void base(scene *sc)
{
    scene_defaults(sc);
    sc->model_ambient[0] = sc->model_ambient[1] = sc->model_ambient[2] = 0;
    sc->light[0].enabled = 1; /* directional from +z, white */
}

static void rgb(double *v, double r, double g, double b)
{
    v[0] = r; v[1] = g; v[2] = b;
}

static void shade(const scene *sc, double x, double y, double z, double nx,
                  double ny, double nz, const double *vcol, double f[4],
                  double b[4])
{
    scene_sample s;
    double fr[1][4], bk[1][4];
    int k;
    memset(&s, 0, sizeof s);
    s.pos[0] = x; s.pos[1] = y; s.pos[2] = z;
    s.normal[0] = nx; s.normal[1] = ny; s.normal[2] = nz;
    for (k = 0; k < 4; k++) s.color[k] = vcol ? vcol[k] : 1.0;
    if (osm_shade(sc, &s, 1, fr, bk) != 0) {
        printf("FAIL osm_shade returned an error\n");
        failures++;
    }
    for (k = 0; k < 4; k++) {
        f[k] = fr[0][k];
        if (b) b[k] = bk[0][k];
    }
}

static double diff4(const double a[4], const double b[4])
{
    double m = 0;
    int k;
    for (k = 0; k < 4; k++)
        if (fabs(a[k] - b[k]) > m || a[k] != a[k]) m = fabs(a[k] - b[k]);
    return m;
}

/* OSMesa must agree with the exact value. */
static void expect(const char *name, const double got[4], double r, double g,
                   double b, double a)
{
    double want[4] = { r, g, b, a };
    double e = diff4(got, want);
    checks++;
    if (e > max_err) { max_err = e; max_err_name = name; }
    if (!(e <= tol)) {
        failures++;
        printf("FAIL %-40s osmesa %.7f %.7f %.7f %.7f, exact %.7f %.7f %.7f "
               "%.7f\n", name, got[0], got[1], got[2], got[3], r, g, b, a);
    } else {
        printf("ok   %-40s %.7f %.7f %.7f %.7f (err %.1e)\n", name, got[0],
               got[1], got[2], got[3], e);
    }
}

/* A documented departure: OSMesa gives `mesa` (asserted) where the exact
 * equation gives `exact` (asserted to differ, so the finding is real). */
static void departs(const char *name, const double got[4], double mesa,
                    double exact)
{
    double m[4] = { mesa, mesa, mesa, 0 }, x[4] = { exact, exact, exact, 0 };
    double g[4] = { got[0], got[1], got[2], 0 };
    checks++;
    if (diff4(g, m) <= tol && diff4(m, x) > 10 * tol) {
        printf("ok   %-40s departs as documented: osmesa %.7f, exact %.7f\n",
               name, got[0], exact);
    } else {
        failures++;
        printf("FAIL %-40s documented departure changed: osmesa %.7f %.7f "
               "%.7f (documented %.7f), exact %.7f - update "
               "docs/osmesa-differences.md\n", name, got[0], got[1], got[2],
               mesa, exact);
    }
}

int main(void)
{
    char drv[256], err[256];
    scene sc;
    double f[4], b[4];
    const double d60 = 3.14159265358979323846 / 3.0;
    const double vc[4] = { 0.25, 0.5, 0.75, 0.6 };

    if (osm_init(drv, sizeof drv, err, sizeof err) != 0) {
        printf("FAIL: cannot create an OSMesa context: %s\n"
               "      (apt-get install libosmesa6-dev)\n", err);
        return 1;
    }
    printf("driver: %s\n", drv);
    if (!osm_float_buffer()) {
        tol = 0.5 / 255 + 1e-6;
        printf("note: 8-bit colour buffer, tolerance 0.5/255\n");
    }

    /* ---- agreement with the equation ---------------------------------- */
    base(&sc);
    rgb(sc.material[0].diffuse, 1, 1, 1);
    shade(&sc, 0, 0, -1, sin(d60), 0, cos(d60), NULL, f, NULL);
    expect("diffuse, normal at 60 deg -> 0.5", f, 0.5, 0.5, 0.5, 1);
    shade(&sc, 0, 0, -1, 2 * sin(d60), 0, 2 * cos(d60), NULL, f, NULL);
    expect("diffuse, non-unit normal (GL_NORMALIZE)", f, 0.5, 0.5, 0.5, 1);

    base(&sc);
    sc.light[0].enabled = 0;
    rgb(sc.model_ambient, 0.2, 0.4, 0.6);
    rgb(sc.material[0].ambient, 0.5, 0.5, 0.5);
    rgb(sc.material[0].emission, 0.1, 0.05, 0);
    sc.material[0].diffuse[3] = 0.7;
    shade(&sc, 0, 0, -1, 0, 0, 1, NULL, f, NULL);
    expect("emission + global ambient, no light", f, 0.2, 0.25, 0.3, 0.7);
    sc.light[0].enabled = 1;
    rgb(sc.light[0].ambient, 0.4, 0.2, 0);
    shade(&sc, 0, 0, -1, 0, 0, -1, NULL, f, NULL);
    expect("+ light ambient, unlit side", f, 0.4, 0.35, 0.3, 0.7);

    base(&sc);
    rgb(sc.material[0].diffuse, 0, 0, 0);
    rgb(sc.material[0].specular, 1, 1, 1);
    sc.material[0].shininess = 10;
    sc.light[0].position[0] = sin(d60);
    sc.light[0].position[2] = cos(d60);
    /* h = normalize(L + z) is at 30 deg; n = z: (cos 30)^10 = 0.75^5 */
    shade(&sc, 0, 0, -1, 0, 0, 1, NULL, f, NULL);
    expect("specular s=10, n.h = cos 30", f, 0.2373046875, 0.2373046875,
           0.2373046875, 1);
    sc.material[0].shininess = 128;
    shade(&sc, 0, 0, -1, sin(d60 / 2), 0,
          cos(d60 / 2), NULL, f, NULL);
    expect("specular s=128, n = h", f, 1, 1, 1, 1);
    base(&sc);
    rgb(sc.material[0].diffuse, 0, 0, 0);
    rgb(sc.material[0].specular, 1, 1, 1);
    {
        static const double s[] = { 128, 100, 64, 2.7, 0.5 };
        int i;
        for (i = 0; i < 5; i++) {
            char nm[64];
            double want = pow(0.99, s[i]);
            sc.material[0].shininess = s[i];
            snprintf(nm, sizeof nm, "specular power 0.99^%g", s[i]);
            shade(&sc, 0, 0, -1, sqrt(1 - 0.99 * 0.99), 0, 0.99, NULL, f,
                  NULL);
            expect(nm, f, want, want, want, 1);
        }
    }
    sc.material[0].shininess = 10;
    shade(&sc, 0, 0, -1, 1, 0, -0.2, NULL, f, NULL);
    expect("specular, light behind surface (f=0)", f, 0, 0, 0, 1);

    base(&sc);
    rgb(sc.material[0].diffuse, 1, 1, 1);
    sc.light[0].position[2] = 0;
    sc.light[0].position[3] = 1;
    sc.light[0].attenuation[0] = 1;
    sc.light[0].attenuation[1] = 0.5;
    sc.light[0].attenuation[2] = 0.25;
    shade(&sc, 0, 0, -2, 0, 0, 1, NULL, f, NULL);
    expect("attenuation 1/(1 + .5*2 + .25*4)", f, 1.0 / 3, 1.0 / 3, 1.0 / 3,
           1);
    sc.light[0].position[0] = 2; /* (2,0,0,2) is the point (1,0,0) */
    sc.light[0].position[3] = 2;
    shade(&sc, -1, 0, 0, 1, 0, 0, NULL, f, NULL);
    expect("positional light w = 2 (divided by w)", f, 1.0 / 3, 1.0 / 3,
           1.0 / 3, 1);

    base(&sc);
    rgb(sc.material[0].diffuse, 1, 1, 1);
    sc.light[0].position[2] = 0;
    sc.light[0].position[3] = 1;
    sc.light[0].spot_cutoff = 45;
    sc.light[0].spot_exponent = 4;
    shade(&sc, tan(d60 / 2), 0, -1, -sin(d60 / 2), 0, cos(d60 / 2), NULL, f,
          NULL);
    expect("spot exponent 4 at 30 deg: cos^4 = .5625", f, 0.5625, 0.5625,
           0.5625, 1);
    sc.light[0].spot_exponent = 17.3;
    {
        double w = pow(cos(d60 / 2), 17.3);
        shade(&sc, tan(d60 / 2), 0, -1, -sin(d60 / 2), 0, cos(d60 / 2), NULL,
              f, NULL);
        expect("spot exponent 17.3 (fractional)", f, w, w, w, 1);
    }
    shade(&sc, tan(50 * d60 / 60), 0, -1, 0, 0, 1, NULL, f, NULL);
    expect("spot, outside the 45 deg cone", f, 0, 0, 0, 1);

    base(&sc);
    rgb(sc.material[0].diffuse, 0, 0, 0);
    rgb(sc.material[0].specular, 1, 1, 1);
    sc.material[0].shininess = 10;
    sc.local_viewer = 1;
    /* L = z, VE = (-1,0,1)/sqrt2: h at -22.5 deg; n = z */
    shade(&sc, 1, 0, -1, 0, 0, 1, NULL, f, NULL);
    expect("local viewer: (cos 22.5)^10", f, 0.4530576408488159,
           0.4530576408488159, 0.4530576408488159, 1);
    sc.local_viewer = 0;
    shade(&sc, 1, 0, -1, 0, 0, 1, NULL, f, NULL);
    expect("infinite viewer, same sample: 1", f, 1, 1, 1, 1);

    base(&sc);
    sc.two_side = 1;
    rgb(sc.material[0].diffuse, 1, 1, 1);
    rgb(sc.material[1].diffuse, 0.2, 0.4, 0.6);
    sc.material[1].diffuse[3] = 0.5;
    shade(&sc, 0, 0, -1, 0, 0, -1, NULL, f, b);
    expect("two-sided: front (unlit)", f, 0, 0, 0, 1);
    expect("two-sided: back colour, back material", b, 0.2, 0.4, 0.6, 0.5);
    shade(&sc, 0, 0, -1, -sin(d60), 0, -cos(d60), NULL, f, b);
    expect("two-sided: back at 60 deg", b, 0.1, 0.2, 0.3, 0.5);
    rgb(sc.material[1].specular, 1, 1, 1);
    sc.material[1].shininess = 10;
    sc.material[0].shininess = 50;
    rgb(sc.material[1].diffuse, 0, 0, 0);
    sc.light[0].position[0] = sin(d60);
    sc.light[0].position[2] = cos(d60);
    shade(&sc, 0, 0, -1, 0, 0, -1, NULL, f, b);
    expect("two-sided: back specular, back shininess", b, 0.2373046875,
           0.2373046875, 0.2373046875, 0.5);

    base(&sc);
    sc.separate_specular = 1;
    rgb(sc.material[0].emission, -0.5, -0.5, -0.5);
    rgb(sc.material[0].diffuse, 0.3, 0.3, 0.3);
    rgb(sc.material[0].specular, 0.4, 0.4, 0.4);
    shade(&sc, 0, 0, -1, 0, 0, 1, NULL, f, NULL);
    expect("separate: clamp(-.2) + clamp(.4)", f, 0.4, 0.4, 0.4, 1);
    sc.separate_specular = 0;
    shade(&sc, 0, 0, -1, 0, 0, 1, NULL, f, NULL);
    expect("single colour, same: clamp(.2)", f, 0.2, 0.2, 0.2, 1);
    sc.separate_specular = 1;
    rgb(sc.material[0].emission, 0, 0, 0);
    rgb(sc.material[0].diffuse, 0.7, 0.7, 0.7);
    rgb(sc.material[0].specular, 0.6, 0.1, 0);
    shade(&sc, 0, 0, -1, 0, 0, 1, NULL, f, NULL);
    expect("separate: sum clamped", f, 1, 0.8, 0.7, 1);

    base(&sc);
    rgb(sc.model_ambient, 0.4, 0.4, 0.4);
    rgb(sc.material[0].diffuse, 0.5, 0.5, 0.5);
    sc.color_material = SCENE_CM_AMBIENT;
    sc.color_material_face = 3;
    shade(&sc, 0, 0, -1, 0, 0, 1, vc, f, NULL);
    expect("colour material ambient", f, 0.6, 0.7, 0.8, 1);
    sc.color_material = SCENE_CM_DIFFUSE;
    rgb(sc.model_ambient, 0, 0, 0);
    shade(&sc, 0, 0, -1, 0, 0, 1, vc, f, NULL);
    expect("colour material diffuse (alpha = vertex)", f, 0.25, 0.5, 0.75,
           0.6);
    sc.color_material = SCENE_CM_SPECULAR;
    rgb(sc.material[0].diffuse, 0, 0, 0);
    shade(&sc, 0, 0, -1, 0, 0, 1, vc, f, NULL);
    expect("colour material specular", f, 0.25, 0.5, 0.75, 1);
    sc.color_material = SCENE_CM_EMISSION;
    shade(&sc, 0, 0, -1, 0, 0, -1, vc, f, NULL);
    expect("colour material emission", f, 0.25, 0.5, 0.75, 1);
    sc.color_material = SCENE_CM_AMBIENT_AND_DIFFUSE;
    rgb(sc.model_ambient, 0.4, 0.4, 0.4);
    shade(&sc, 0, 0, -1, 0, 0, 1, vc, f, NULL);
    expect("colour material ambient_and_diffuse", f, 0.35, 0.7, 1, 0.6);
    sc.two_side = 1;
    sc.color_material = SCENE_CM_DIFFUSE;
    sc.color_material_face = 2;
    rgb(sc.model_ambient, 0, 0, 0);
    rgb(sc.material[0].diffuse, 1, 1, 1);
    rgb(sc.material[1].diffuse, 1, 1, 1);
    shade(&sc, 0, 0, -1, 0, 0, 1, vc, f, b);
    expect("colour material back only: front", f, 1, 1, 1, 1);
    /* D7: colour material on the BACK face only (any mode but emission):
     * Mesa 22.3 corrupts the back scene colour's G and B (they saturate);
     * R and alpha are right. Exact back: (0.25, 0.5, 0.75, 0.6). */
    shade(&sc, 0, 0, -1, 0, 0, -1, vc, f, b);
    checks++;
    if (fabs(b[0] - 0.25) <= tol && fabs(b[1] - 1) <= tol &&
        fabs(b[2] - 1) <= tol && fabs(b[3] - 0.6) <= tol) {
        printf("ok   %-40s departs as documented: osmesa %.7f %.7f %.7f, "
               "exact 0.25 0.5 0.75\n", "D7 colour material back only",
               b[0], b[1], b[2]);
    } else {
        failures++;
        printf("FAIL %-40s documented departure changed: osmesa %.7f %.7f "
               "%.7f %.7f (documented 0.25 1 1 0.6, exact 0.25 0.5 0.75 "
               "0.6) - update docs/osmesa-differences.md\n",
               "D7 colour material back only", b[0], b[1], b[2], b[3]);
    }
    shade(&sc, 0, 0, -1, 0, 0, 1, vc, f, b);
    checks++;
    if (fabs(b[0]) <= tol && fabs(b[1] - 1) <= tol && fabs(b[2] - 1) <= tol) {
        printf("ok   %-40s departs as documented: osmesa %.7f %.7f %.7f, "
               "exact 0 0 0\n", "D7 ... back unlit", b[0], b[1], b[2]);
    } else {
        failures++;
        printf("FAIL %-40s documented departure changed: osmesa %.7f %.7f "
               "%.7f (documented 0 1 1, exact 0 0 0)\n", "D7 ... back unlit",
               b[0], b[1], b[2]);
    }
    sc.color_material = SCENE_CM_EMISSION;
    shade(&sc, 0, 0, -1, 0, 0, 1, vc, f, b);
    expect("colour material back only, emission: ok", b, 0.25, 0.5, 0.75, 1);

    /* corner cases where Mesa agrees with the reference convention */
    base(&sc);
    rgb(sc.material[0].emission, 0.1, 0.1, 0.1);
    rgb(sc.light[0].ambient, 0.25, 0.25, 0.25);
    rgb(sc.material[0].specular, 0.5, 0.5, 0.5);
    sc.material[0].shininess = 5;
    shade(&sc, 0, 0, -1, 0, 0, 0, NULL, f, NULL);
    expect("zero normal: emission + light ambient", f, 0.15, 0.15, 0.15, 1);
    base(&sc);
    sc.light[0].position[0] = 1;
    sc.light[0].position[2] = -3;
    sc.light[0].position[3] = 1;
    rgb(sc.light[0].ambient, 0.25, 0.25, 0.25);
    shade(&sc, 1, 0, -3, 0, 0, 1, NULL, f, NULL);
    expect("vertex on light, att 1 0 0: ambient only", f, 0.05, 0.05, 0.05,
           1);

    /* ---- documented departures (docs/osmesa-differences.md) ----------- */
    /* D1: shininess 0 with an attenuated / spot light: Mesa's LIT gets
     * n.VP as exponent, specular = (n.VP)^(n.VP) instead of 1 */
    base(&sc);
    rgb(sc.material[0].diffuse, 0, 0, 0);
    rgb(sc.material[0].specular, 0.5, 0.5, 0.5);
    sc.light[0].position[2] = 0;
    sc.light[0].position[3] = 1;
    sc.light[0].attenuation[0] = 2;
    shade(&sc, 0, 0, -2, sin(d60), 0, cos(d60), NULL, f, NULL);
    departs("D1 shininess 0, k0=2: .5^.5*.25", f, 0.1767766952966369, 0.25);
    base(&sc);
    rgb(sc.material[0].diffuse, 0, 0, 0);
    rgb(sc.material[0].specular, 0.5, 0.5, 0.5);
    sc.light[0].spot_cutoff = 90;
    shade(&sc, 0, 0, -1, sin(d60), 0, cos(d60), NULL, f, NULL);
    departs("D1 shininess 0, directional spot", f, 0.3535533905932738, 0.5);

    /* D2: the cone test is strict (dot > cos cutoff) */
    base(&sc);
    sc.light[0].position[2] = 0;
    sc.light[0].position[3] = 1;
    sc.light[0].spot_cutoff = 0;
    shade(&sc, 0, 0, -1, 0, 0, 1, NULL, f, NULL);
    departs("D2 cutoff 0, vertex on the axis", f, 0, 0.8);

    /* D3: cutoff 90, exponent 0: the spec lights the whole half-space
     * behind the spot (clamped dot 0 >= cos 90 = 0, 0^0 = 1), Mesa not */
    sc.light[0].spot_cutoff = 90;
    shade(&sc, 1, 0, 0, -1, 0, 0, NULL, f, NULL);
    departs("D3 cutoff 90, e=0, vertex in the plane", f, 0, 0.8);
    shade(&sc, 0, 0, 1, 0, 0, -1, NULL, f, NULL);
    departs("D3 cutoff 90, e=0, vertex behind", f, 0, 0.8);
    sc.light[0].spot_exponent = 2;
    shade(&sc, 0, 0, 1, 0, 0, -1, NULL, f, NULL);
    expect("cutoff 90, e=2, vertex behind: 0 (agrees)", f, 0, 0, 0, 1);

    /* D4: 0^0 = 0 in llvmpipe's pow, reached when the LIT path runs with
     * shininess 0 (two-sided with a non-zero back shininess) and n.h <= 0 */
    base(&sc);
    sc.two_side = 1;
    sc.material[1].shininess = 10;
    rgb(sc.material[0].diffuse, 0, 0, 0);
    rgb(sc.material[0].specular, 0.5, 0.5, 0.5);
    sc.light[0].position[0] = 1;
    sc.light[0].position[2] = 0;
    shade(&sc, 0, 0, -1, 1, 0, -1.5, NULL, f, b);
    departs("D4 front s=0 (back s=10), n.h<0: 0^0", f, 0, 0.5);

    /* D5: local viewer, vertex at the eye: normalize(0) is NaN in Mesa;
     * the specular term is lost (the reference takes VE = 0, h = VP) */
    base(&sc);
    sc.local_viewer = 1;
    sc.material[0].shininess = 10;
    rgb(sc.material[0].specular, 0.1, 0.1, 0.1);
    shade(&sc, 0, 0, 0, 0, 0, 1, NULL, f, NULL);
    departs("D5 local viewer, vertex at the eye", f, 0.8, 0.9);

    /* D6: vertex exactly on an attenuated positional light: NaN/inf in
     * Mesa saturates every channel (the reference: ambient only) */
    base(&sc);
    sc.light[0].position[0] = 1;
    sc.light[0].position[2] = 0;
    sc.light[0].position[3] = 1;
    sc.light[0].attenuation[1] = 1;
    rgb(sc.light[0].ambient, 0.25, 0.25, 0.25);
    shade(&sc, 1, 0, 0, 0, 0, 1, NULL, f, NULL);
    departs("D6 vertex on light, k1=1", f, 1, 0.05);

    printf("driver: %s\n", drv);
    printf("%d checks, %d failed; max error where OSMesa should agree: "
           "%.2e (%s) = %.5f/255\n", checks, failures, max_err, max_err_name,
           max_err * 255);
    if (failures) {
        printf("FAIL\n");
        return 1;
    }
    printf("PASS\n");
    return 0;
}
#endif
