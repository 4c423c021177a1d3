/*
 * test_osmesa.c - checks the OSMesa oracle (tests/oracle/osmesa_oracle.c) against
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

#include "oracle/osmesa_oracle.h"
#include "oracle/ref_lighting.h"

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


static void sample_at(scene_sample *s, const double V[3], const double n[3])
{
    int k;
    memset(s, 0, sizeof *s);
    for (k = 0; k < 3; k++) { s->pos[k] = V[k]; s->normal[k] = n[k]; }
    for (k = 0; k < 4; k++) s->color[k] = 1.0;
}

static double diff8(const double a[8], const double b[8], int n)
{
    double m = 0;
    int k;
    for (k = 0; k < n; k++)
        if (fabs(a[k] - b[k]) > m || a[k] != a[k]) m = fabs(a[k] - b[k]);
    return m;
}

/* OSMesa lights sample s of scene sc; osm[8] = front, back. */
static void shade_sample(const scene *sc, const scene_sample *s,
                         double osm[8])
{
    double fr[1][4], bk[1][4];
    int k;
    if (osm_shade(sc, s, 1, fr, bk) != 0) {
        printf("FAIL osm_shade returned an error\n");
        failures++;
    }
    for (k = 0; k < 4; k++) { osm[k] = fr[0][k]; osm[4 + k] = bk[0][k]; }
}

/* OSMesa must agree with the double reference (tests/oracle/ref_lighting.c). */
static void expect_ref(const char *name, const scene *sc, const double V[3],
                       const double n[3])
{
    scene_sample s;
    double osm[8], rf[8], e;
    sample_at(&s, V, n);
    shade_sample(sc, &s, osm);
    ref_shade(sc, s.pos, s.normal, s.color, rf, rf + 4);
    e = diff8(osm, rf, sc->two_side ? 8 : 4);
    checks++;
    if (e > max_err) { max_err = e; max_err_name = name; }
    if (!(e <= tol)) {
        failures++;
        printf("FAIL %-40s osmesa %.7f %.7f %.7f, reference %.7f %.7f %.7f\n",
               name, osm[0], osm[1], osm[2], rf[0], rf[1], rf[2]);
    } else {
        printf("ok   %-40s %.7f %.7f %.7f = reference (err %.1e)\n", name,
               osm[0], osm[1], osm[2], e);
    }
}

/* A documented departure on a whole scene: OSMesa must equal the reference
 * on `model` (sc with the departure applied: what Mesa computes) and the
 * exact reference on sc must differ by more than `min_gap` (/255). */
static void departs_model(const char *name, const scene *sc,
                          const scene *model, const double V[3],
                          const double n[3], double min_gap)
{
    scene_sample s;
    double osm[8], rf[8], md[8], e, gap;
    int nch = sc->two_side ? 8 : 4;
    sample_at(&s, V, n);
    shade_sample(sc, &s, osm);
    ref_shade(sc, s.pos, s.normal, s.color, rf, rf + 4);
    ref_shade(model, s.pos, s.normal, s.color, md, md + 4);
    e = diff8(osm, md, nch);
    gap = diff8(rf, md, nch) * 255;
    checks++;
    if (e <= 1e-5 && gap > min_gap) {
        printf("ok   %-40s departs as documented: osmesa %.6f %.6f %.6f "
               "(Mesa model, err %.1e), exact %.6f %.6f %.6f (%.1f/255)\n",
               name, osm[0], osm[1], osm[2], e, rf[0], rf[1], rf[2], gap);
    } else {
        failures++;
        printf("FAIL %-40s documented departure changed: osmesa %.6f %.6f "
               "%.6f, Mesa model %.6f %.6f %.6f, exact %.6f %.6f %.6f - "
               "update docs/osmesa-differences.md\n", name, osm[0], osm[1],
               osm[2], md[0], md[1], md[2], rf[0], rf[1], rf[2]);
    }
}

static void set_light(scene_light *l, const double pos[4], const double a[3],
                      const double d[3], const double sp[3],
                      const double sd[3], double se, double sc,
                      const double att[3])
{
    int k;
    l->enabled = 1;
    for (k = 0; k < 4; k++) l->position[k] = pos[k];
    for (k = 0; k < 3; k++) {
        l->ambient[k] = a[k]; l->diffuse[k] = d[k]; l->specular[k] = sp[k];
        l->spot_direction[k] = sd[k]; l->attenuation[k] = att[k];
    }
    l->spot_exponent = se;
    l->spot_cutoff = sc;
}

static void set_mat(scene_material *m, const double a[3], const double d[4],
                    const double s[3], const double e[3], double sh)
{
    int k;
    for (k = 0; k < 3; k++) {
        m->ambient[k] = a[k]; m->diffuse[k] = d[k]; m->specular[k] = s[k];
        m->emission[k] = e[k];
    }
    m->diffuse[3] = d[3];
    m->shininess = sh;
}

/* unit vector at `t` (cosine) from unit u, in the plane of u and w */
static void at_cos(const double u[3], const double w[3], double t,
                   double out[3])
{
    double p[3], d = u[0] * w[0] + u[1] * w[1] + u[2] * w[2], l;
    int k;
    for (k = 0; k < 3; k++) p[k] = w[k] - d * u[k];
    l = sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    for (k = 0; k < 3; k++)
        out[k] = t * u[k] + sqrt(1 - t * t) * p[k] / l;
}

/* The edges and the worst samples of test_osmesa_compare's grazing,
 * low_shininess and spot_edge categories (docs/osmesa-differences.md,
 * "What the large differences were"). */
static void edge_and_worst_cases(void)
{
    static const double zero3[3] = { 0, 0, 0 }, one3[3] = { 1, 1, 1 };
    static const double att1[3] = { 1, 0, 0 };
    scene sc, m;
    double V[3], n[3], L[3], ax[3], w[3] = { 0.3, -0.8, 0.1 };
    int k;

    /* f_i edge, general direction, strong specular: n.L = +-1e-6 is
     * decided as the spec says (float inputs are ~1e-7 exact) */
    base(&sc);
    L[0] = 1 / sqrt(14.0); L[1] = 2 / sqrt(14.0); L[2] = -3 / sqrt(14.0);
    for (k = 0; k < 3; k++) sc.light[0].position[k] = L[k];
    rgb(sc.material[0].diffuse, 0, 0, 0);
    rgb(sc.material[0].specular, 1, 1, 1);
    sc.material[0].shininess = 1;
    sc.local_viewer = 1;
    V[0] = 0.5; V[1] = -0.25; V[2] = -3;
    {
        /* n in the plane of L and the half vector: n.h ~ 0.8 */
        double h[3], e = sqrt(V[0] * V[0] + V[1] * V[1] + V[2] * V[2]);
        for (k = 0; k < 3; k++) h[k] = L[k] - V[k] / e;
        at_cos(L, h, 1e-6, n);
        expect_ref("f edge n.L = +1e-6: highlight (agrees)", &sc, V, n);
        at_cos(L, h, -1e-6, n);
    }
    expect_ref("f edge n.L = -1e-6: none (agrees)", &sc, V, n);

    /* cone edge +-1e-6 in cosine, cutoff 30, general axis */
    base(&sc);
    sc.light[0].position[0] = 1; sc.light[0].position[1] = 2;
    sc.light[0].position[2] = -1; sc.light[0].position[3] = 1;
    ax[0] = 0.36; ax[1] = -0.48; ax[2] = -0.8;
    for (k = 0; k < 3; k++) sc.light[0].spot_direction[k] = ax[k];
    sc.light[0].spot_cutoff = 30;
    sc.light[0].spot_exponent = 3;
    {
        double c = ref_cos_deg(30), d[3];
        at_cos(ax, w, c + 1e-6, d);
        for (k = 0; k < 3; k++) {
            V[k] = sc.light[0].position[k] + 4 * d[k];
            n[k] = -d[k];
        }
        expect_ref("cone edge cos + 1e-6: lit (agrees)", &sc, V, n);
        at_cos(ax, w, c - 1e-6, d);
        for (k = 0; k < 3; k++) {
            V[k] = sc.light[0].position[k] + 4 * d[k];
            n[k] = -d[k];
        }
        expect_ref("cone edge cos - 1e-6: unlit (agrees)", &sc, V, n);
        /* cutoff 90, exponent 0: just inside and just outside agree (the
         * cone test on the plain dot product, as Mesa: once D3) */
        sc.light[0].spot_cutoff = 90;
        sc.light[0].spot_exponent = 0;
        at_cos(ax, w, 1e-6, d);
        for (k = 0; k < 3; k++) {
            V[k] = sc.light[0].position[k] + 4 * d[k];
            n[k] = -d[k];
        }
        expect_ref("cutoff 90, e=0, cos = +1e-6: lit (agrees)", &sc, V, n);
        at_cos(ax, w, -1e-6, d);
        for (k = 0; k < 3; k++) {
            V[k] = sc.light[0].position[k] + 4 * d[k];
            n[k] = -d[k];
        }
        expect_ref("cutoff 90, e=0, cos = -1e-6: unlit (agrees)", &sc, V, n);
    }
    /* behind the cutoff-90 plane the whole light term is 0, ambient
     * included, in both */
    rgb(sc.light[0].ambient, 0.25, 0.5, 0.75);
    rgb(sc.material[0].ambient, 1, 1, 1);
    V[0] = 1; V[1] = 2; V[2] = 5; /* behind the spot plane */
    n[0] = 0; n[1] = 0; n[2] = -1;
    expect_ref("cutoff 90 behind: no light ambient (agrees)", &sc, V, n);

    /* D1's largest effect: n.VP = 1/e, (1/e)^(1/e) = 0.6922 */
    base(&sc);
    rgb(sc.material[0].diffuse, 0, 0, 0);
    rgb(sc.material[0].specular, 1, 1, 1);
    sc.light[0].position[2] = 0;
    sc.light[0].position[3] = 1;
    sc.light[0].attenuation[0] = 2;
    V[0] = 0; V[1] = 0; V[2] = -1;
    n[0] = sqrt(1 - exp(-2.0)); n[1] = 0; n[2] = exp(-1.0);
    m = sc;
    for (k = 0; k < 3; k++) m.light[0].specular[k] *= pow(exp(-1.0),
                                                          exp(-1.0));
    departs_model("D1 n.VP = 1/e: 0.5 * 0.6922", &sc, &m, V, n, 30);
    /* attenuation on a DIRECTIONAL light is ignored by Mesa (as by the
     * spec): no attenuated LIT path, no D1 */
    base(&sc);
    rgb(sc.material[0].diffuse, 0, 0, 0);
    rgb(sc.material[0].specular, 0.5, 0.5, 0.5);
    sc.light[0].attenuation[0] = 2;
    sc.light[0].attenuation[2] = 1;
    V[0] = 0; V[1] = 0; V[2] = -1;
    n[0] = sqrt(0.75); n[1] = 0; n[2] = 0.5;
    expect_ref("shininess 0, directional light, k0=2: ok", &sc, V, n);

    /* grazing's worst sample (196.5/255 before the cone test took the plain
     * dot product): not its grazing light 0 but light 1, a positional
     * (w = 0.5) cutoff-90 exponent-0 spot with the vertex 0.25 behind its
     * plane. It was D3; now the reference leaves it dark too. */
    {
        static const double p0[4] = { -3.64099121, 3.02198792, 0.453659058,
                                      -1 };
        static const double p1[4] = { 0.0219573975, -0.374160767,
                                      -3.0279541, 0.5 };
        static const double a0[3] = { 0.166473, 0.0264435, 0.0433807 };
        static const double d0[3] = { 0.7043, 0.686768, 0.130188 };
        static const double s0[3] = { 0.690994, 0.644791, 0.910385 };
        static const double a1[3] = { 0.209198, 0.161453, 0.00590515 };
        static const double d1[3] = { 0.824188, 0.134796, 0.412262 };
        static const double s1[3] = { 0.955902, 0.900513, 0.636002 };
        static const double sd0[3] = { 0, 0, -1 };
        static const double sd1[3] = { 0.943862915, -0.393753052,
                                       2.43688965 };
        static const double att_1[3] = { 0.423462, 0, 0 };
        static const double ma[3] = { 0.256729, 0.0709991, 0.757034 };
        static const double md[4] = { 0.470978, 0.280548, 0.798798,
                                      0.254257 };
        static const double ms[3] = { 0.855103, 0.737686, 0.789062 };
        static const double me[3] = { 0.260834, 0.227264, 0.296738 };
        static const double gV[3] = { 1.10475159, -1.19673157, -6.93678284 };
        static const double gn[3] = { -2.38578796, 0.211807251, 0.991455078 };
        scene_defaults(&sc);
        rgb(sc.model_ambient, 0.0270081, 0.00308228, 0.0543823);
        sc.local_viewer = 1;
        set_mat(&sc.material[0], ma, md, ms, me, 2.73698425);
        sc.material[1] = sc.material[0];
        set_light(&sc.light[0], p0, a0, d0, s0, sd0, 0, 180, att1);
        set_light(&sc.light[1], p1, a1, d1, s1, sd1, 0, 90, att_1);
        expect_ref("grazing worst (was D3): agrees", &sc, gV, gn);
    }
    /* low_shininess's worst sample (51.7/255): shininess 0, light 0
     * positional with k0 = 0.563, k2 = 0.036, n.VP = 0.590:
     * D1, specular x 0.590^0.590 = 0.732 */
    {
        static const double p0[4] = { 0.551147461, 4.29161072, -3.49253845,
                                      1 };
        static const double p1[4] = { 1.98928833, -1.52941895, 9.45275879,
                                      -1 };
        static const double p2[4] = { 0.286743164, -1.42059326, 0.324676514,
                                      0 };
        static const double a0[3] = { 0.228989, 0.0837708, 0.215851 };
        static const double d0[3] = { 0.405136, 0.681549, 0.515366 };
        static const double s0[3] = { 0.648361, 0.765747, 0.614288 };
        static const double a1[3] = { 0.224014, 0.0276947, 0.0121918 };
        static const double d1[3] = { 0.114944, 0.544098, 0.0229797 };
        static const double s1[3] = { 0.766388, 0.716019, 0.249695 };
        static const double a2[3] = { 0.103134, 0.266525, 0.00538635 };
        static const double d2[3] = { 0.903854, 0.179153, 0.0349121 };
        static const double s2[3] = { 0.416809, 0.89856, 0.113327 };
        static const double sd0[3] = { 0, 0, -1 };
        static const double sd1[3] = { -0.0207519531, -1.23855591,
                                       1.55262756 };
        static const double att0[3] = { 0.563324, 0, 0.0359039 };
        static const double att_1[3] = { 0.489044, 0, 0 };
        static const double ma[3] = { 0.455963, 0.0169373, 0.287399 };
        static const double md[4] = { 0.390472, 0.296936, 0.480774,
                                      0.821884 };
        static const double ms[3] = { 0.703247, 0.911606, 0.857513 };
        static const double me[3] = { 0.024292, 0.0917816, 0.124298 };
        static const double lV[3] = { 0.458023071, 1.53549194, -1.95469666 };
        static const double ln[3] = { -0.256393433, 0.887893677,
                                      0.369659424 };
        double x = 0, Lv[3], len = 0, nl = 0;
        scene_defaults(&sc);
        rgb(sc.model_ambient, 0.0775452, 0.0436554, 0.0603027);
        set_mat(&sc.material[0], ma, md, ms, me, 0);
        sc.material[1] = sc.material[0];
        set_light(&sc.light[0], p0, a0, d0, s0, sd0, 0, 180, att0);
        set_light(&sc.light[1], p1, a1, d1, s1, sd1, 0, 12.700531, att_1);
        set_light(&sc.light[2], p2, a2, d2, s2, sd0, 0, 180, att1);
        for (k = 0; k < 3; k++) {
            Lv[k] = p0[k] - lV[k];
            len += Lv[k] * Lv[k];
            nl += ln[k] * ln[k];
        }
        for (k = 0; k < 3; k++) x += Lv[k] * ln[k];
        x /= sqrt(len * nl);
        m = sc;
        for (k = 0; k < 3; k++) m.light[0].specular[k] *= pow(x, x);
        departs_model("low_shininess worst: D1 (light 0)", &sc, &m, lV, ln,
                      50);
    }
    /* spot_edge's worst sample (203.1/255 before the cone test took the
     * plain dot product): cutoff 90, exponent 0, the vertex 2.5e-5 (in
     * cosine) outside the cone. It was D3; now it agrees. */
    {
        static const double p0[4] = { -11.7048798, -1.18240356, -7.82003784,
                                      1 };
        static const double p1[4] = { -0.420288086, 0.485153198, 0.33416748,
                                      0 };
        static const double a0[3] = { 0.444611, 0.302063, 0.359238 };
        static const double d0[3] = { 0.375397, 0.431396, 0.879562 };
        static const double s0[3] = { 0.856461, 0.402283, 0.692429 };
        static const double a1[3] = { 0.245255, 0.0331573, 0.160553 };
        static const double d1[3] = { 0.901184, 0.41156, 0.261566 };
        static const double s1[3] = { 0.115967, 0.433685, 0.762894 };
        static const double sd0[3] = { 0.891448975, 0.168106079,
                                       0.368133545 };
        static const double sd1[3] = { 0, 0, -1 };
        static const double att0[3] = { 0.306686, 0, 0 };
        static const double ma[3] = { 0.542633, 0.128754, 0.957031 };
        static const double md[4] = { 0.438675, 0.202225, 0.740463,
                                      0.084991 };
        static const double ms[3] = { 0.464081, 0.0071106, 0.493683 };
        static const double me[3] = { 0.0566711, 0.1577, 0.0826111 };
        static const double sV[3] = { -18.6971741, -0.752624512, 8.9145813 };
        static const double sn[3] = { 0.110229492, -0.414505005,
                                      -0.280929565 };
        scene_defaults(&sc);
        rgb(sc.model_ambient, 0.0256348, 0.0184937, 0.0254517);
        sc.local_viewer = 1;
        set_mat(&sc.material[0], ma, md, ms, me, 106.381897);
        sc.material[1] = sc.material[0];
        set_light(&sc.light[0], p0, a0, d0, s0, sd0, 0, 90, att0);
        set_light(&sc.light[1], p1, a1, d1, s1, sd1, 0, 180, att1);
        expect_ref("spot_edge worst (was D3): agrees", &sc, sV, sn);
    }
    (void)zero3;
    (void)one3;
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
     * Mesa 22.3 corrupts the back colour's G and B; R and alpha are right.
     * What G and B become differs between machines (both saturated to 1 on
     * one llvmpipe build, both 0 on another, Mesa 22.3.6 both), so the
     * check is that R and alpha are exact and G, B are not: a Mesa that
     * fixes the bug fails it. Exact back: (0.25, 0.5, 0.75, 0.6). */
    shade(&sc, 0, 0, -1, 0, 0, -1, vc, f, b);
    checks++;
    if (fabs(b[0] - 0.25) <= tol && fabs(b[3] - 0.6) <= tol &&
        fabs(b[1] - 0.5) > 0.01 && fabs(b[2] - 0.75) > 0.01) {
        printf("ok   %-40s departs as documented: osmesa %.7f %.7f %.7f, "
               "exact 0.25 0.5 0.75\n", "D7 colour material back only",
               b[0], b[1], b[2]);
    } else {
        failures++;
        printf("FAIL %-40s documented departure changed: osmesa %.7f %.7f "
               "%.7f %.7f (documented R 0.25, A 0.6, G and B wrong; exact "
               "0.25 0.5 0.75 0.6) - update docs/osmesa-differences.md\n",
               "D7 colour material back only", b[0], b[1], b[2], b[3]);
    }
    /* unlit back (vertex facing away from the light): exact 0 0 0; Mesa's
     * G and B are whatever the corrupted scene colour gives (1 1 on one
     * machine, 0 0 on another), so only R is asserted */
    shade(&sc, 0, 0, -1, 0, 0, 1, vc, f, b);
    checks++;
    if (fabs(b[0]) <= tol) {
        printf("ok   %-40s R as documented: osmesa %.7f %.7f %.7f, "
               "exact 0 0 0\n", "D7 ... back unlit", b[0], b[1], b[2]);
    } else {
        failures++;
        printf("FAIL %-40s documented departure changed: osmesa %.7f %.7f "
               "%.7f (documented R 0, exact 0 0 0)\n", "D7 ... back unlit",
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

    /* cutoff 90, exponent 0: a vertex in the spot's plane is on the cone's
     * boundary (cos 0 = cos 90): D2 again. One behind it is dark in Mesa and
     * in fixlight's reference (the cone test on the plain dot product;
     * GL's clamped one would light it: 0.8, once D3). */
    sc.light[0].spot_cutoff = 90;
    shade(&sc, 1, 0, 0, -1, 0, 0, NULL, f, NULL);
    departs("D2 cutoff 90, e=0, vertex in the plane", f, 0, 0.8);
    shade(&sc, 0, 0, 1, 0, 0, -1, NULL, f, NULL);
    expect("cutoff 90, e=0, vertex behind: 0 (agrees)", f, 0, 0, 0, 1);
    /* a vertex behind a cutoff-90 spot's plane: light (10,0,-5), spot +x, vertex 10 behind */
    sc.light[0].position[0] = 10;
    sc.light[0].position[2] = -5;
    sc.light[0].spot_direction[0] = 1;
    sc.light[0].spot_direction[2] = 0;
    shade(&sc, 0, 0, -5, 1, 0, 0, NULL, f, NULL);
    expect("cutoff 90, light (10,0,-5), V (0,0,-5): 0", f, 0, 0, 0, 1);
    sc.light[0].spot_direction[0] = 0;
    sc.light[0].spot_direction[2] = -1;
    sc.light[0].position[0] = 0;
    sc.light[0].position[2] = 0;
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
    /* the same on the back face (front s = 10, back s = 0) */
    base(&sc);
    sc.two_side = 1;
    sc.material[0].shininess = 10;
    rgb(sc.material[1].diffuse, 0, 0, 0);
    rgb(sc.material[1].specular, 0.5, 0.5, 0.5);
    sc.light[0].position[0] = 1;
    sc.light[0].position[2] = 0;
    shade(&sc, 0, 0, -1, -1, 0, 1.5, NULL, f, b);
    departs("D4 back s=0 (front s=10), n.h<0: 0^0", b, 0, 0.5);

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

    /* ---- edges, and the worst samples of the random comparison -------- */
    edge_and_worst_cases();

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
