/* float_tuned.c - see float_tuned.h. */
#include <stdint.h>
#include <string.h>
#include "float_tuned.h"

/* cos(deg) in double by its Taylor series on [0, 90] (setup only; IEEE
 * double everywhere, so every core folds the same float). cos(90) is 0 and
 * 180 (no cone) is never used. */
static float cos_deg(float deg)
{
    double x, x2, term = 1.0, sum = 1.0;
    int k;
    if (deg == 90.0f)
        return 0.0f;
    x = deg * (3.14159265358979323846 / 180.0);
    x2 = x * x;
    for (k = 1; k <= 14; k++) {
        term *= -x2 / ((2 * k - 1) * (2 * k));
        sum += term;
    }
    return (float)sum;
}

static float q16(fxl_fixed v) { return (float)v / 65536.0f; }

void tnd_setup(tnd_scene *s, const fxl_state *st)
{
    int i, j = 0, c, fc;
    flt_setup(&s->f, st);
    /* flt_setup keeps, in order, the enabled lights with a non-zero colour
     * product: find each one's light to fold its cos(cutoff) here */
    for (i = 0; i < FXL_MAX_LIGHTS && j < s->f.nlights; i++) {
        const fxl_light *L = &st->light[i];
        float any = 0.0f;
        if (!L->enabled)
            continue;
        for (fc = 0; fc < 2; fc++)
            for (c = 0; c < 3; c++) {
                const fxl_material *m = &st->material[fc];
                any += q16((&m->ambient.r)[c]) * q16((&L->ambient.r)[c]) != 0.0f ||
                       q16((&m->diffuse.r)[c]) * q16((&L->diffuse.r)[c]) != 0.0f ||
                       q16((&m->specular.r)[c]) * q16((&L->specular.r)[c]) != 0.0f;
            }
        if (any == 0.0f)
            continue;
        if (s->f.l[j].spot)
            s->f.l[j].spot_cos = cos_deg(q16(L->spot_cutoff));
        s->amb[j] = 0;
        for (fc = 0; fc < 2; fc++)
            for (c = 0; c < 3; c++)
                if (s->f.l[j].amb[fc][c] != 0.0f)
                    s->amb[j] = 1;
        j++;
    }
}

/* x^y = 2^(y log2 x). log2 x = e + log2 m, m in [sqrt(1/2), sqrt(2)) so
 * that x near 1 (a highlight's peak) keeps full relative precision;
 * log2 m = u L(u), u = m - 1; then t = y log2 x = i + f, f in [0, 1),
 * 2^t = E(f) * 2^i with 2^i made in the exponent bits. L (degree 8) and
 * E (degree 5) are Remez fits of the relative error (`pow_fit.py 8 5`:
 * 2.6e-8 and 7.5e-8 in exact arithmetic); the float rounding of log2 x and
 * of t = y log2 x adds about 2^-24 |t| ln 2 relative, which grows with |t|
 * but only where the result is small (t = -8: the result is 1/256).
 * bench_accuracy.c measures it as compiled. */
static inline __attribute__((always_inline)) float pow_poly(float x, float y)
{
    uint32_t b, mb, adj;
    int32_t e, i;
    float m, u, lg, t, f, ef, sc;
    memcpy(&b, &x, 4);
    mb = b & 0x7fffffu;
    adj = mb > 0x3504f3u;          /* mantissa above sqrt(2): halve it */
    e = (int32_t)(b >> 23) - 127 + (int32_t)adj;
    b = mb | ((127u - adj) << 23);
    memcpy(&m, &b, 4);
    u = m - 1.0f;
    lg = 1.4426950036525477f + u * (-0.72134734680340318f + u * (0.4809106429176262f +
         u * (-0.36070368275273645f + u * (0.2879162488217083f + u * (-0.23894482343641249f +
         u * (0.21571560236941845f + u * (-0.20726973056130868f + u * 0.12583700796173919f)))))));
    t = y * ((float)e + u * lg);
    if (t < -126.0f)
        return 0.0f;
    if (t > 127.0f)     /* not reached for x <= 1 */
        t = 127.0f;
    i = (int32_t)t;     /* toward zero */
    f = t - (float)i;
    if (f < 0.0f) {     /* floor: f in [0, 1) */
        f += 1.0f;
        i -= 1;
    }
    ef = 0.99999992506358781f + f * (0.69315307320262609f + f * (0.24015361702112634f +
         f * (0.055826318116233502f + f * (0.0089893400235819074f + f * 0.001877576700019989f))));
    b = (uint32_t)(i + 127) << 23; /* i >= -127: 2^-127 comes out as 0 */
    memcpy(&sc, &b, 4);
    return ef * sc;
}

float tnd_pow(float x, float y) { return pow_poly(x, y); }

static float clamp01(float v) { return v < 0.0f ? 0.0f : v > 1.0f ? 1.0f : v; }

/* n.h, h the unit half vector of L and V */
static inline __attribute__((always_inline)) float
half_dot(const flt_scene *s, const flt_light *L, float nx, float ny, float nz, float lx, float ly, float lz,
         float vx, float vy, float vz, float ndl)
{
    float h2;
    if (!L->positional && !s->local_viewer)
        return nx * L->half[0] + ny * L->half[1] + nz * L->half[2];
    h2 = 2.0f + 2.0f * (lx * vx + ly * vy + lz * vz); /* |L + V|^2 for unit L, V */
    return h2 > 0.0f ? (ndl + (nx * vx + ny * vy + nz * vz)) / __builtin_sqrtf(h2) : 0.0f;
}

/* One vertex, one-sided (two = 0) or two-sided: always inlined into the two
 * callers so that each is compiled for its case (no per-light face loop in
 * the one-sided one). */
static inline __attribute__((always_inline)) void
shade(const tnd_scene *S, const float p[3], const float n_in[3], float front[4], float back[4], const int two)
{
    const flt_scene *s = &S->f;
    float nx = n_in[0], ny = n_in[1], nz = n_in[2], vx = 0.0f, vy = 0.0f, vz = 1.0f;
    float r0 = s->base[0][0], g0 = s->base[0][1], b0 = s->base[0][2], sr0 = 0.0f, sg0 = 0.0f, sb0 = 0.0f;
    float r1 = 0.0f, g1 = 0.0f, b1 = 0.0f, sr1 = 0.0f, sg1 = 0.0f, sb1 = 0.0f;
    float nl = nx * nx + ny * ny + nz * nz;
    int i;
    if (nl > 0.0f) {
        float inv = 1.0f / __builtin_sqrtf(nl);
        nx *= inv; ny *= inv; nz *= inv;
    }
    if (s->local_viewer) {
        float vl = p[0] * p[0] + p[1] * p[1] + p[2] * p[2];
        float inv = vl > 0.0f ? -1.0f / __builtin_sqrtf(vl) : 0.0f;
        vx = p[0] * inv; vy = p[1] * inv; vz = p[2] * inv;
    }
    if (two) {
        r1 = s->base[1][0]; g1 = s->base[1][1]; b1 = s->base[1][2];
    }
    for (i = 0; i < s->nlights; i++) {
        const flt_light *L = &s->l[i];
        float lx, ly, lz, att = L->inv_k0, ndl, ndh = 0.0f;
        if (L->positional) {
            float d2, d;
            lx = L->pos[0] - p[0]; ly = L->pos[1] - p[1]; lz = L->pos[2] - p[2];
            d2 = lx * lx + ly * ly + lz * lz;
            d = __builtin_sqrtf(d2);
            if (d > 0.0f) {
                float inv;
                if (L->att) { /* one divide: r = 1/(d q) gives 1/d = r q and 1/q = r d */
                    float q = L->k[0] + L->k[1] * d + L->k[2] * d2, rq = 1.0f / (d * q);
                    inv = rq * q;
                    att = rq * d;
                } else {
                    inv = 1.0f / d;
                }
                lx *= inv; ly *= inv; lz *= inv;
            } else if (L->att) {
                att = 1.0f / L->k[0];
            }
        } else {
            lx = L->pos[0]; ly = L->pos[1]; lz = L->pos[2];
        }
        if (L->spot) {
            float sc = -(lx * L->spot_dir[0] + ly * L->spot_dir[1] + lz * L->spot_dir[2]);
            if (sc < L->spot_cos)
                continue;
            if (L->spot_pow)
                att *= sc > 0.0f ? pow_poly(sc, L->spot_exp) : 0.0f;
        }
        if (S->amb[i]) {
            r0 += att * L->amb[0][0]; g0 += att * L->amb[0][1]; b0 += att * L->amb[0][2];
            if (two) {
                r1 += att * L->amb[1][0]; g1 += att * L->amb[1][1]; b1 += att * L->amb[1][2];
            }
        }
        ndl = nx * lx + ny * ly + nz * lz;
        if (ndl > 0.0f) {
            float ad = att * ndl;
            r0 += ad * L->dif[0][0]; g0 += ad * L->dif[0][1]; b0 += ad * L->dif[0][2];
            if (L->spec) {
                float sp;
                ndh = half_dot(s, L, nx, ny, nz, lx, ly, lz, vx, vy, vz, ndl);
                sp = ndh > 0.0f ? pow_poly(ndh, s->shin[0]) : s->shin[0] == 0.0f ? 1.0f : 0.0f;
                sp *= att;
                sr0 += sp * L->spe[0][0]; sg0 += sp * L->spe[0][1]; sb0 += sp * L->spe[0][2];
            }
        } else if (two && ndl < 0.0f) { /* the back face: -n */
            float ad = -att * ndl;
            r1 += ad * L->dif[1][0]; g1 += ad * L->dif[1][1]; b1 += ad * L->dif[1][2];
            if (L->spec) {
                float sp;
                ndh = half_dot(s, L, nx, ny, nz, lx, ly, lz, vx, vy, vz, ndl);
                sp = ndh < 0.0f ? pow_poly(-ndh, s->shin[1]) : s->shin[1] == 0.0f ? 1.0f : 0.0f;
                sp *= att;
                sr1 += sp * L->spe[1][0]; sg1 += sp * L->spe[1][1]; sb1 += sp * L->spe[1][2];
            }
        }
    }
    if (s->separate) {
        front[0] = clamp01(clamp01(r0) + clamp01(sr0)); front[1] = clamp01(clamp01(g0) + clamp01(sg0));
        front[2] = clamp01(clamp01(b0) + clamp01(sb0));
    } else {
        front[0] = clamp01(r0 + sr0); front[1] = clamp01(g0 + sg0); front[2] = clamp01(b0 + sb0);
    }
    front[3] = s->alpha[0];
    if (two) {
        if (s->separate) {
            back[0] = clamp01(clamp01(r1) + clamp01(sr1)); back[1] = clamp01(clamp01(g1) + clamp01(sg1));
            back[2] = clamp01(clamp01(b1) + clamp01(sb1));
        } else {
            back[0] = clamp01(r1 + sr1); back[1] = clamp01(g1 + sg1); back[2] = clamp01(b1 + sb1);
        }
        back[3] = s->alpha[1];
    }
}

void tnd_shade(const tnd_scene *s, const float p[3], const float n[3], float front[4], float back[4])
{
    if (s->f.two_side)
        shade(s, p, n, front, back, 1);
    else
        shade(s, p, n, front, back, 0);
}
