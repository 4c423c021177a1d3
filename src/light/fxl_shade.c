/*
 * fxl_shade.c - lighting vertices with a compiled program.
 *
 * Per vertex the normal is normalised to Q2.30 (64-bit sum of squares, a
 * table + Newton reciprocal square root); then each light of the program
 * runs only the steps its flags ask for and yields up to three scalar
 * factors in Q2.30: k_a = att*spot, k_d = k_a*(n.L), k_s = k_a*(n.h)^s. Every
 * colour product of the scene shares one mantissa scale (set at compile
 * time), so each term of each channel is a single multiply-accumulate, and
 * each channel needs one shift and one clamp at the end, as GL clamps once.
 *
 * Two paths: shade_simple() for one-sided scenes without colour material or
 * separate specular and with colour values below 64 (three 32-bit sums of
 * high-word products: one SMULL each on Cortex-M4), and shade_vertex() for
 * everything else (64-bit accumulators per face and accumulator group, and
 * Q32.32 ones for lights whose attenuation exceeds 1). fxl_shade and
 * fxl_shade_batch make the same choice per vertex, so they agree bit for bit.
 */
#include "../common/fxl_internal.h"
#include "fxl_program.h"
#include "../common/fxl_vec.h"
#include "../common/fxl_pow_inline.h"

/* Accumulator of one light's term: k (Q2.30) times a colour mantissa. With
 * FXL_MUL64 the accumulators keep the full 62-bit products (scale
 * 2^(30 + mantissa bits)); without, each product is taken to 32 bits first
 * (scale 2^mantissa bits) from 16-bit pieces. */
#if FXL_MUL64
#define MAC(k, m) ((int64_t)(k) * (m))
#else
#define MAC(k, m) ((int64_t)fxli_mulhi(k, m))
#endif

/* A light whose attenuation exceeds 1 (k0 < 1 near the light) can give far
 * more than the accumulators' scale holds: its terms go to separate Q32.32
 * accumulators instead, each contribution limited to +-2^28 (Q32.32 2^60)
 * so that eight of them cannot overflow; the final clamp to [0, 1] makes
 * the limit invisible. */
#define CONTRIB_MAX ((int64_t)1 << 60)

typedef int64_t acc3[3];

typedef struct {
    acc3 acc[2][FXL_ACC_COUNT]; /* [face][group], scale 2^acc_frac */
    acc3 big[2][FXL_ACC_COUNT]; /* the same in Q32.32, for att > 1 */
    int any_big;
} shade_acc;

/* 1 / (k0 + k1 d + k2 d^2) as mantissa m (Q2.30, in (2^29, 2^30]) and
 * exponent e: att = m * 2^(e - 30), for d = len->m * 2^len->e (len->m in
 * [2^30, 2^31)). The k are normalised at compile time, so each term is a
 * 32-bit mantissa of 26 to 30 bits from one high-word product; they are
 * aligned to the largest exponent (the sum stays below 2^32) and the sum's
 * reciprocal comes from fxli_recip_norm. */
static void attenuation(const fxl_program_light *pl, const fxl_ufloat *len, uint32_t *m, int *e)
{
    uint32_t t[3], lm2, sum = 0, top;
    int ex[3], i, emax = -10000, sh;

    t[0] = (uint32_t)pl->att_m[0];
    ex[0] = pl->att_e[0];
    t[1] = fxli_umulhi((uint32_t)pl->att_m[1], len->m);    /* [2^27, 2^29) */
    ex[1] = pl->att_e[1] + len->e + 32;
    lm2 = fxli_umulhi(len->m, len->m);                     /* d^2 = lm2 2^(2e+32) */
    t[2] = fxli_umulhi((uint32_t)pl->att_m[2], lm2);       /* [2^25, 2^28) */
    ex[2] = pl->att_e[2] + 2 * len->e + 64;
    for (i = 0; i < 3; i++)
        if (t[i] && ex[i] > emax)
            emax = ex[i];
    for (i = 0; i < 3; i++)
        if (t[i] && emax - ex[i] < 32)
            sum += t[i] >> (emax - ex[i]);
    if (sum == 0) {
        /* k0 = 0 at distance 0: infinite attenuation, saturates */
        *m = 1u << 30;
        *e = 200;
        return;
    }
    /* sum 2^emax = top 2^(emax - sh), top in [2^31, 2^32) */
    sh = fxli_clz32(sum);
    top = sum << sh;
    *m = fxli_recip_norm(top) >> 1;
    *e = sh - emax - 31;
}

/* acc += k[t] * col[t] of one face for each term t present, each to the
 * accumulator its route names */
static inline void add_terms(acc3 *acc, const uint8_t *route, const int32_t k[3],
                             const int32_t (*col)[3], unsigned fl, unsigned f)
{
    if (fl & FXL_PL_TERM(f, 0)) {
        int64_t *a = acc[route[0]];
        a[0] += MAC(k[0], col[0][0]);
        a[1] += MAC(k[0], col[0][1]);
        a[2] += MAC(k[0], col[0][2]);
    }
    if (k[1] && (fl & FXL_PL_TERM(f, 1))) {
        int64_t *a = acc[route[1]];
        a[0] += MAC(k[1], col[1][0]);
        a[1] += MAC(k[1], col[1][1]);
        a[2] += MAC(k[1], col[1][2]);
    }
    if (k[2] && (fl & FXL_PL_TERM(f, 2))) {
        int64_t *a = acc[route[2]];
        a[0] += MAC(k[2], col[2][0]);
        a[1] += MAC(k[2], col[2][1]);
        a[2] += MAC(k[2], col[2][2]);
    }
}

/* The same for a light with attenuation above 1: its terms, times 2^e, go
 * to the Q32.32 accumulators `big`. */
static void add_terms_scaled(acc3 *big, const uint8_t *route, const int32_t k[3],
                             const int32_t (*col)[3], unsigned fl, unsigned f, int e,
                             int mant_bits)
{
    acc3 tmp[FXL_ACC_COUNT] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
    unsigned g, c, t;
    int sh = e + 32 - (mant_bits + 30); /* tmp * 2^sh is Q32.32 */
    /* Full 64-bit products here even without FXL_MUL64: the attenuation
     * multiplies their rounding too, and this path is rare (att > 1). */
    for (t = 0; t < 3; t++) {
        int64_t *a;
        if (!k[t] || !(fl & FXL_PL_TERM(f, t)))
            continue;
        a = tmp[route[t]];
        a[0] += (int64_t)k[t] * col[t][0];
        a[1] += (int64_t)k[t] * col[t][1];
        a[2] += (int64_t)k[t] * col[t][2];
    }
    for (g = 0; g < FXL_ACC_COUNT; g++)
        for (c = 0; c < 3; c++) {
            int64_t v = tmp[g][c], lim;
            if (v == 0)
                continue;
            if (sh <= 0) {
                v = sh <= -63 ? 0 : fxli_rshift_round64(v, -sh);
                v = v > CONTRIB_MAX ? CONTRIB_MAX : v < -CONTRIB_MAX ? -CONTRIB_MAX : v;
            } else {
                lim = sh >= 60 ? 0 : CONTRIB_MAX >> sh;
                v = v > lim ? CONTRIB_MAX : v < -lim ? -CONTRIB_MAX : v * ((int64_t)1 << sh);
            }
            big[g][c] += v;
        }
}

/* A positional light at vertex v: the unit vector to the light (Q2.30) and
 * att*spot = ka * 2^*ae (ka Q2.30). Returns 0 when the light adds nothing
 * (outside the cone, or attenuated below 2^-31). Returns ka. */
#if defined(__GNUC__) || defined(__clang__)
__attribute__((noinline)) /* kept out of the lean directional loop */
#endif
static int32_t positional(const fxl_program_light *pl, const fxl_vec3 *v, int32_t l[3],
                          int *ae, int exact)
{
    int32_t ka = FXL_Q30_ONE;
    unsigned fl = pl->flags;
    fxl_ufloat len;
    int64_t dx, dy, dz;
    if (fl & FXL_PL_POS_Q16) {
        /* the light sits on the Q16.16 grid: P - V in Q16.16, which fits
         * 32 bits unless the two are more than 32767 apart */
        dx = (pl->pos[0] >> 16) - v->x;
        dy = (pl->pos[1] >> 16) - v->y;
        dz = (pl->pos[2] >> 16) - v->z;
        if (dx == (int32_t)dx && dy == (int32_t)dy && dz == (int32_t)dz) {
            int32_t x = (int32_t)dx, y = (int32_t)dy, z = (int32_t)dz;
            FXL_OPAQUE(x); /* 32-bit from here on (one SMULL a square) */
            FXL_OPAQUE(y);
            FXL_OPAQUE(z);
            fxli_normalize_inline(x, y, z, l, &len);
            len.e -= 16;
            goto lit;
        }
    }
    {
        int64_t d[3];
        d[0] = pl->pos[0] - (int64_t)v->x * 65536;
        d[1] = pl->pos[1] - (int64_t)v->y * 65536;
        d[2] = pl->pos[2] - (int64_t)v->z * 65536;
        fxli_normalize3(d, l, &len);
        len.e -= 32; /* d[] was Q32.32 */
    }
lit:
    *ae = 0;
    if (fl & FXL_PL_ATT) {
        uint32_t am;
        int e;
        attenuation(pl, &len, &am, &e);
        if (e <= 0 && !exact) {
            ka = e <= -31 ? 0 : (int32_t)(am >> -e);
        } else {
            ka = (int32_t)am;
            *ae = e;
        }
    }
    if (fl & FXL_PL_SPOT) {
        /* cone test on the plain cosine (GL writes the clamped one, which at
         * cutoff 90 would light the half-space behind the spot: see
         * docs/lighting.md, section 5); clamped only for the power, where a
         * vertex on the spot's plane within the tolerance gets 0^e */
        int32_t sd = -fxli_dot_unit(l, pl->spot_dir);
        if (sd < pl->spot_cos - FXL_SPOT_EDGE_TOL)
            return 0;
        if (sd < 0)
            sd = 0;
        if (fl & FXL_PL_SPOT_POW)
            ka = fxli_mul_q30(ka, fxli_pow_q30(sd, pl->spot_exp));
    }
    return ka;
}

/* The normalisation in the shading functions. FXL_MUL64 0 (Cortex-M0+):
 * its body written into each function that normalises (the normal, the
 * eye and half vectors), not calls of the out-of-line copy of
 * fxli_normalize_inline that GCC makes there (a call, and its registers
 * saved, each time: about 25 instructions). FXL_MUL64 1 and -Os:
 * fxli_normalize_inline, as ever (its body there too, but GCC's inlining
 * of the rest of the file is best left as it was). The same bits. */
#if defined(__OPTIMIZE_SIZE__) || FXL_MUL64
#define NORMALIZE_HERE fxli_normalize_inline
#define NORMAL_INLINE inline
#else
#define NORMALIZE_HERE fxli_normalize_body
#define NORMAL_INLINE FXLI_ALWAYS_INLINE /* normal_q30_as: not a call either */
#endif

/* Q16.16 to Q2.30, limited to +-1 (a unit normal's components are): then
 * a dot product with a unit vector stays below sqrt(3), inside 32 bits,
 * whatever a caller passes. */
static inline int32_t q16_to_q30(fxl_fixed v)
{
    return v >= FXL_ONE ? FXL_Q30_ONE : v <= -FXL_ONE ? -FXL_Q30_ONE : v * (1 << 14);
}

/* The vertex normal as a Q2.30 unit vector: normalised, or (normalisation
 * off) taken as given. */
static NORMAL_INLINE void normal_q30_as(int unit, const fxl_vec3 *nrm, int32_t n[3])
{
    if (unit) {
        n[0] = q16_to_q30(nrm->x);
        n[1] = q16_to_q30(nrm->y);
        n[2] = q16_to_q30(nrm->z);
    } else {
        NORMALIZE_HERE(nrm->x, nrm->y, nrm->z, n, 0);
    }
}

static inline void normal_q30(const fxl_program *p, const fxl_vec3 *nrm, int32_t n[3])
{
    normal_q30_as((p->flags & FXL_PG_UNIT_NORMALS) != 0, nrm, n);
}

/* The unit vector from vertex v to the eye: -v/|v|. eye_vector_body:
 * inline in the att_spot kernel (-O2); eye_vector: the out-of-line copy
 * the other paths call. */
static FXLI_ALWAYS_INLINE void eye_vector_body(const fxl_vec3 *v, int32_t e[3])
{
    /* fxli_normalize_q16's body here (its bits), not a second call */
    NORMALIZE_HERE(v->x, v->y, v->z, e, 0);
    e[0] = -e[0];
    e[1] = -e[1];
    e[2] = -e[2];
}

#if defined(__GNUC__) || defined(__clang__)
__attribute__((noinline))
#endif
static void eye_vector(const fxl_vec3 *v, int32_t e[3])
{
    eye_vector_body(v, e);
}

/* n . h for the half vector of unit light vector l and the unit eye vector
 * (or +z for the infinite viewer when eye is NULL). h/2 = (l + eye)/2 has the
 * same direction and fits 32 bits. half_dot_body: inline in the att_spot
 * kernel (-O2), whose every vertex with a lit specular term pays it (the
 * call, its saved registers and the arguments' stores measured 2% of the
 * Cortex-M0+ per-pixel frame); half_dot: the one out-of-line copy the other
 * paths call. */
static FXLI_ALWAYS_INLINE int32_t half_dot_body(const int32_t n[3], const int32_t l[3],
                                               const int32_t *eye)
{
    int32_t hu[3], x, y, z;
    /* halves of unit vectors: |l/2 + eye/2| <= 1, no overflow */
    if (eye) {
        x = (l[0] >> 1) + (eye[0] >> 1);
        y = (l[1] >> 1) + (eye[1] >> 1);
        z = (l[2] >> 1) + (eye[2] >> 1);
    } else {
        x = l[0] >> 1;
        y = l[1] >> 1;
        z = (l[2] >> 1) + (FXL_Q30_ONE >> 1);
    }
    NORMALIZE_HERE(x, y, z, hu, 0);
    return fxli_dot_unit(n, hu);
}

/* half_dot_body for eh = eye / 2 taken once per vertex (each component
 * >> 1; (0, 0, 2^29) for the infinite viewer): the same sum, so the same
 * bits, without halving the eye vector again for every light. */
static FXLI_ALWAYS_INLINE int32_t half_dot_halved(const int32_t n[3], const int32_t l[3],
                                                 const int32_t eh[3])
{
    int32_t hu[3];
    NORMALIZE_HERE((l[0] >> 1) + eh[0], (l[1] >> 1) + eh[1], (l[2] >> 1) + eh[2], hu, 0);
    return fxli_dot_unit(n, hu);
}

#if defined(__GNUC__) || defined(__clang__)
__attribute__((noinline))
#endif
static int32_t half_dot(const int32_t n[3], const int32_t l[3], const int32_t *eye)
{
    return half_dot_body(n, l, eye);
}

/* One light's contribution to both faces. n: unit normal (Q2.30, or zero),
 * eye: unit vector to the eye (local viewer) or NULL, v: vertex position.
 * Inlined into shade_vertex's loop as before (accumulate() has two callers
 * since fxli_shade_batch_separate). */
#if defined(__GNUC__) || defined(__clang__)
__attribute__((always_inline))
#endif
static inline void shade_light(const fxl_program *p, const fxl_program_light *pl,
                        const int32_t n[3], const int32_t *eye, const fxl_vec3 *v,
                        shade_acc *a)
{
    unsigned fl = pl->flags, f, faces = (p->flags & FXL_PG_TWO_SIDE) ? 2 : 1;
    int32_t l[3], ka = FXL_Q30_ONE, ndl = 0;
    const int32_t *lp = pl->dir;
    int ae = 0; /* att*spot = ka * 2^ae */

    if (fl & FXL_PL_POSITIONAL) {
        /* with colour material a vertex colour of any size multiplies the
         * light's terms: keep att's mantissa whole (exponent in ae) */
        ka = positional(pl, v, l, &ae, (p->flags & FXL_PG_CM) != 0);
        if (!ka)
            return;
        lp = l;
    }
    if (fl & FXL_PL_ANY_DIFF_SPEC)
        ndl = fxli_dot_unit(n, lp);

    for (f = 0; f < faces; f++) {
        int32_t nl = f ? -ndl : ndl; /* the back face is lit with -n */
        int32_t k[3];
        k[0] = ka;
        k[1] = k[2] = 0;
        if (nl > 0) {
            k[1] = fxli_mul_q30(ka, nl);
            if (fl & FXL_PL_TERM(f, 2)) {
                int32_t nh;
                nh = (fl & FXL_PL_HALF_CONST) ? fxli_dot_unit(n, pl->half)
                                              : half_dot(n, lp, eye);
                k[2] = fxli_mul_q30(ka, fxli_pow_q30(f ? -nh : nh, p->shininess[f]));
            }
        }
        if (ae == 0) {
            add_terms(a->acc[f], p->route[f], k, pl->col[f], fl, f);
        } else {
            if (!a->any_big) {
                unsigned g, c;
                for (g = 0; g < FXL_ACC_COUNT; g++)
                    for (c = 0; c < 3; c++)
                        a->big[0][g][c] = a->big[1][g][c] = 0;
                a->any_big = 1;
            }
            add_terms_scaled(a->big[f], p->route[f], k, pl->col[f], fl, f, ae, p->mant_bits);
        }
    }
}

/* An accumulator as Q32.32 (saturated to +-2^62). */
static int64_t acc_q32(int64_t v, int frac)
{
    if (frac >= 32)
        return fxli_rshift_round64(v, frac - 32);
    if (v > ((int64_t)1 << 62) >> (32 - frac))
        return (int64_t)1 << 62;
    if (v < -(((int64_t)1 << 62) >> (32 - frac)))
        return -((int64_t)1 << 62);
    return v * ((int64_t)1 << (32 - frac));
}

/* Q32.32 to Q16.16, clamped to [0, 1]. */
static fxl_fixed clamp_out(int64_t v)
{
    if (v <= 0)
        return 0;
    if (v >= ((int64_t)1 << 32))
        return FXL_ONE;
    return (fxl_fixed)fxli_rshift_round64(v, 16);
}

/* v (Q32.32, a colour-material light sum, |v| <= 2^62) times a vertex
 * colour channel c (Q16.16), as Q32.32 limited to +-2^60 (+-2^28: the sum
 * it joins cannot overflow, and the final clamp hides the limit). A large v
 * (a near light's attenuation reaches thousands) is shifted down to 31 bits
 * first, keeping 31 significant bits; a small one keeps them all. */
static int64_t mul_vc(int64_t v, fxl_fixed c)
{
    const int64_t lim = (int64_t)1 << 60;
    uint64_t a = v < 0 ? (uint64_t)0 - (uint64_t)v : (uint64_t)v;
    int s = a >> 31 ? 33 - fxli_clz64(a) : 0; /* |v >> s| < 2^31 */
    int64_t p = (v >> s) * c;                /* |p| < 2^62 */
    if (s <= 16)
        return fxli_rshift_round64(p, 16 - s);
    if (p > (lim >> (s - 16)))
        return lim;
    if (p < -(lim >> (s - 16)))
        return -lim;
    return p * ((int64_t)1 << (s - 16));
}

/* The general path's common case (one accumulator group, colours below
 * 1024, no attenuation above 1 at this vertex): Q16.16 is the high word of
 * acc >> (frac - 48), a 32-bit shift after one 64-bit rounding add. */
static inline void finish_simple(const fxl_program *p, acc3 *acc, unsigned f,
                                 fxl_color *out)
{
    int sh = p->acc_frac - 48;
    int64_t rnd = (int64_t)1 << (p->acc_frac - 17);
    int32_t r = (int32_t)((acc[FXL_ACC_PRIMARY][0] + rnd) >> 32) >> sh;
    int32_t g = (int32_t)((acc[FXL_ACC_PRIMARY][1] + rnd) >> 32) >> sh;
    int32_t b = (int32_t)((acc[FXL_ACC_PRIMARY][2] + rnd) >> 32) >> sh;
    out->r = r < 0 ? 0 : r > FXL_ONE ? FXL_ONE : r;
    out->g = g < 0 ? 0 : g > FXL_ONE ? FXL_ONE : g;
    out->b = b < 0 ? 0 : b > FXL_ONE ? FXL_ONE : b;
    out->a = p->alpha[f];
}

static void finish(const fxl_program *p, shade_acc *a, unsigned f, const fxl_color *vc,
                   fxl_color *out)
{
    acc3 *acc = a->acc[f];
    static const fxl_color white = {FXL_ONE, FXL_ONE, FXL_ONE, FXL_ONE};
    fxl_fixed *o = &out->r;
    const fxl_fixed *vcc;
    int frac = p->acc_frac;
    unsigned c, fl = p->flags;

    if (a->any_big) {
        unsigned g;
        /* fold the large contributions in: everything in Q32.32 */
        for (g = 0; g < p->ngroups; g++)
            for (c = 0; c < 3; c++) {
                int64_t v = acc_q32(acc[g][c], frac) + a->big[f][g][c];
                acc[g][c] = v;
            }
        frac = 32;
    }
    if (!(fl & (FXL_PG_CM | FXL_PG_SEPARATE))) {
        o[0] = clamp_out(acc_q32(acc[FXL_ACC_PRIMARY][0], frac));
        o[1] = clamp_out(acc_q32(acc[FXL_ACC_PRIMARY][1], frac));
        o[2] = clamp_out(acc_q32(acc[FXL_ACC_PRIMARY][2], frac));
        out->a = p->alpha[f];
        return;
    }
    if (!vc)
        vc = &white;
    vcc = &vc->r;
    for (c = 0; c < 3; c++) {
        int64_t prim = acc_q32(acc[FXL_ACC_PRIMARY][c], frac);
        int64_t sec = fl & FXL_PG_SEPARATE ? acc_q32(acc[FXL_ACC_SECONDARY][c], frac) : 0;
        if (fl & FXL_PG_CM) {
            prim += mul_vc(acc_q32(acc[FXL_ACC_PRIMARY_VC][c], frac), vcc[c]);
            sec += mul_vc(acc_q32(acc[FXL_ACC_SECONDARY_VC][c], frac), vcc[c]);
            if (fl & (f ? FXL_PG_CM_EMISSION_B : FXL_PG_CM_EMISSION_F))
                prim += (int64_t)vcc[c] * 65536;
        }
        if (fl & FXL_PG_SEPARATE) {
            fxl_fixed pc = clamp_out(prim), sc = clamp_out(sec);
            fxl_fixed s = pc + sc;
            o[c] = s > FXL_ONE ? FXL_ONE : s;
            /* both kept (Q16.16 in [0, 1]) for fxli_shade_batch_separate */
            acc[FXL_ACC_PRIMARY][c] = pc;
            acc[FXL_ACC_SECONDARY][c] = sc;
        } else {
            o[c] = clamp_out(prim);
        }
    }
    if (fl & (f ? FXL_PG_CM_ALPHA_B : FXL_PG_CM_ALPHA_F))
        out->a = vc->a < 0 ? 0 : vc->a > FXL_ONE ? FXL_ONE : vc->a;
    else
        out->a = p->alpha[f];
}

/* Lights whose att*spot varies per vertex; every other light's is 1. */
#define FXL_PL_VARIES (FXL_PL_ATT | FXL_PL_SPOT)

/* The common program (one face, one accumulator group, colour values below
 * 64): each light's terms go straight into three 32-bit accumulators at
 * 2^(mant_bits - 2) (mant_bits >= 22: 4 bits finer than Q16.16), one high-
 * word multiply each (k * col < 2^58, so 25 terms stay below 2^31). They
 * start from base32, which already holds the ambient term of every light
 * whose att*spot is 1 (fxl_compile.c, fold_batch_constants). Returns 0, having
 * written nothing, if a light's attenuation exceeds 1 at this vertex (the
 * general path handles that). */
#if defined(__GNUC__) || defined(__clang__)
__attribute__((noinline)) /* its own registers: the three sums stay in them */
#endif
static int shade_simple(const fxl_program *p, const fxl_vec3 *pos, const fxl_vec3 *nrm,
                        fxl_color *out)
{
    int32_t ar = p->base32[0], ag = p->base32[1], ab = p->base32[2];
    int32_t n[3], eyev[3];
    const int32_t *eye = 0;
    int sh = p->mant_bits - 18; /* 2^(mant_bits - 2) to Q16.16 */
    unsigned i;

    normal_q30(p, nrm, n);
    if (p->flags & FXL_PG_LOCAL_VIEWER) {
        eye_vector(pos, eyev);
        eye = eyev;
    }
    for (i = 0; i < p->nlights; i++) {
        const fxl_program_light *pl = &p->light[i];
        unsigned fl = pl->flags;
        const int32_t *lp = pl->dir;
        int32_t l[3], ka = FXL_Q30_ONE, k;
        int ae;
        if (fl & FXL_PL_POSITIONAL) {
            ka = positional(pl, pos, l, &ae, 0);
            if (!ka)
                continue;
            if (ae)
                return 0;
            lp = l;
        }
        if ((fl & FXL_PL_TERM(0, 0)) && (fl & FXL_PL_VARIES)) { /* else in base32 */
            ar += fxli_mulhi(ka, pl->col[0][0][0]);
            ag += fxli_mulhi(ka, pl->col[0][0][1]);
            ab += fxli_mulhi(ka, pl->col[0][0][2]);
        }
        if (fl & (FXL_PL_TERM(0, 1) | FXL_PL_TERM(0, 2))) {
            int32_t ndl = fxli_dot_unit(n, lp);
            if (ndl <= 0)
                continue;
            if (fl & FXL_PL_TERM(0, 1)) {
                k = ka == FXL_Q30_ONE ? ndl : fxli_mul_q30(ka, ndl);
                ar += fxli_mulhi(k, pl->col[0][1][0]);
                ag += fxli_mulhi(k, pl->col[0][1][1]);
                ab += fxli_mulhi(k, pl->col[0][1][2]);
            }
            if (fl & FXL_PL_TERM(0, 2)) {
                int32_t nh = (fl & FXL_PL_HALF_CONST) ? fxli_dot_unit(n, pl->half)
                                                      : half_dot(n, lp, eye);
                k = fxli_pow_q30(nh, p->shininess[0]);
                if (ka != FXL_Q30_ONE)
                    k = fxli_mul_q30(ka, k);
                ar += fxli_mulhi(k, pl->col[0][2][0]);
                ag += fxli_mulhi(k, pl->col[0][2][1]);
                ab += fxli_mulhi(k, pl->col[0][2][2]);
            }
        }
    }
    if (sh > 0) {
        ar = (ar + ((int32_t)1 << (sh - 1))) >> sh;
        ag = (ag + ((int32_t)1 << (sh - 1))) >> sh;
        ab = (ab + ((int32_t)1 << (sh - 1))) >> sh;
    }
    out->r = ar < 0 ? 0 : ar > FXL_ONE ? FXL_ONE : ar;
    out->g = ag < 0 ? 0 : ag > FXL_ONE ? FXL_ONE : ag;
    out->b = ab < 0 ? 0 : ab > FXL_ONE ? FXL_ONE : ab;
    out->a = p->alpha[0];
    return 1;
}

/* The light sums of one vertex, both faces (shade_vertex's first half;
 * inlined into each caller, so shade_vertex's code is as before). */
#if defined(__GNUC__) || defined(__clang__)
__attribute__((always_inline))
#endif
static inline void accumulate(const fxl_program *p, const fxl_vec3 *pos,
                              const fxl_vec3 *nrm, shade_acc *a)
{
    int32_t n[3], eye[3];
    const int32_t *eyep = 0;
    unsigned i, f, g, faces = (p->flags & FXL_PG_TWO_SIDE) ? 2 : 1;

    normal_q30(p, nrm, n);
    if (p->flags & FXL_PG_LOCAL_VIEWER) {
        eye_vector(pos, eye);
        eyep = eye;
    }
    a->any_big = 0;
    for (f = 0; f < faces; f++) {
        acc3 *acc = a->acc[f];
        acc[FXL_ACC_PRIMARY][0] = p->base[f][0];
        acc[FXL_ACC_PRIMARY][1] = p->base[f][1];
        acc[FXL_ACC_PRIMARY][2] = p->base[f][2];
        for (g = 1; g < p->ngroups; g++)
            acc[g][0] = acc[g][1] = acc[g][2] = 0;
        if (p->ngroups > FXL_ACC_PRIMARY_VC) {
            acc[FXL_ACC_PRIMARY_VC][0] = p->cm_base[f][0];
            acc[FXL_ACC_PRIMARY_VC][1] = p->cm_base[f][1];
            acc[FXL_ACC_PRIMARY_VC][2] = p->cm_base[f][2];
        }
    }
    for (i = 0; i < p->nlights; i++)
        shade_light(p, &p->light[i], n, eyep, pos, a);
}

static void shade_vertex(const fxl_program *p, const fxl_vec3 *pos, const fxl_vec3 *nrm,
                         const fxl_color *vc, fxl_color *front, fxl_color *back)
{
    shade_acc a;
    unsigned faces = (p->flags & FXL_PG_TWO_SIDE) ? 2 : 1;

    accumulate(p, pos, nrm, &a);
    if (!a.any_big && (p->flags & FXL_PG_SIMPLE_OUT)) {
        finish_simple(p, a.acc[0], 0, front);
        if (back && faces == 2)
            finish_simple(p, a.acc[1], 1, back);
    } else {
        finish(p, &a, 0, vc, front);
        if (back && faces == 2)
            finish(p, &a, 1, vc, back);
    }
    if (back && faces == 1)
        *back = *front;
}

/* One vertex, by the lean path when the program allows it. */
static inline void light_vertex(const fxl_program *p, const fxl_vec3 *pos,
                                const fxl_vec3 *nrm, const fxl_color *vc, fxl_color *front,
                                fxl_color *back)
{
    if ((p->flags & FXL_PG_SIMPLE) && shade_simple(p, pos, nrm, front)) {
        if (back)
            *back = *front;
        return;
    }
    shade_vertex(p, pos, nrm, vc, front, back);
}

/* ---- the kernels (fxl_program.h, FXL_KERNEL_*) -----------------------------
 * Each kernel lights a whole batch; its entry (fxl_shade_batch_<kernel>,
 * or fxl_shade_batch's switch) has checked the arguments. The specialised
 * ones are shade_simple() with what the scene cannot have taken out and
 * the per-light constants taken out of the vertex loop: the same products
 * and roundings in the same order, and sums of the same exact 32-bit terms
 * (no partial sum of at most 25 terms below 2^26 can overflow, so their
 * order does not matter), hence the same bits. A term whose mantissas are
 * all zero adds fxli_mulhi(k, 0) = 0, so adding it is the same as skipping
 * it. Each kernel is its own function (FXLI_NOINLINE: its own section
 * with -ffunction-sections), so that a firmware calling only the entries
 * its programs name links only those kernels (--gc-sections). */

/* s += k * col (Q2.30 times three mantissas: high words, as shade_simple) */
static FXLI_ALWAYS_INLINE void mac3(int32_t s[3], int32_t k, const int32_t col[3])
{
#if FXL_MUL64
    /* a plain 32-bit k: GCC would keep the sign word of the rounded 64-bit
     * product k often is (fxli_mul_q30) and multiply 64 x 32 (without
     * FXL_MUL64 it only costs moves) */
    FXL_OPAQUE(k);
#endif
    s[0] += fxli_mulhi(k, col[0]);
    s[1] += fxli_mulhi(k, col[1]);
    s[2] += fxli_mulhi(k, col[2]);
}

/* A sum shifted to Q16.16, clamped to [0, 1]: one unsigned compare for
 * the usual value inside (a negative one is above FXL_ONE unsigned). */
static FXLI_ALWAYS_INLINE fxl_fixed clamp_simple(int32_t s, int sh)
{
    int32_t r = s >> sh;
    if ((uint32_t)r > (uint32_t)FXL_ONE)
        r = r < 0 ? 0 : FXL_ONE;
    return r;
}

/* The three 32-bit sums of shade_simple() to Q16.16 colour, into front[v]
 * (and back[v]: one-sided, the same colour). The sums started from
 * batch_setup.s0, which holds shade_simple()'s rounding term too
 * (batch_begin), so each is shifted as it is. */
static FXLI_ALWAYS_INLINE void store_simple(const int32_t s[3], int sh, fxl_fixed alpha,
                                            fxl_color *front, fxl_color *back, size_t v)
{
    front[v].r = clamp_simple(s[0], sh);
    front[v].g = clamp_simple(s[1], sh);
    front[v].b = clamp_simple(s[2], sh);
    front[v].a = alpha;
    if (back)
        back[v] = front[v];
}

/* The sums every vertex starts from: base32, which holds the ambient term
 * of each light whose att*spot is 1 everywhere (fxl_compile.c,
 * fold_batch_constants: col >> 2 = fxli_mulhi(2^30, col), as shade_simple()
 * would add it per vertex). */
static FXLI_ALWAYS_INLINE void simple_start(const fxl_program *p, int32_t s[3])
{
    s[0] = p->base32[0];
    s[1] = p->base32[1];
    s[2] = p->base32[2];
}

/* shade_simple()'s final shift: sh = mant_bits - 18 (> 0 for every
 * compiled FXL_PG_SIMPLE program; none when it is not, as there) */
static void simple_shift(const fxl_program *p, int *sh, int32_t *rnd)
{
    int s = p->mant_bits - 18;
    *sh = s > 0 ? s : 0;
    *rnd = s > 0 ? (int32_t)1 << (s - 1) : 0;
}

/* What every vertex of a one-sided batch shares (each kernel's set-up) */
typedef struct {
    int32_t s0[3];      /* simple_start() plus simple_shift()'s rnd */
    int sh;             /* simple_shift() */
    int unit, local;    /* FXL_PG_UNIT_NORMALS, FXL_PG_LOCAL_VIEWER */
    fxl_fixed shin, alpha;
    int32_t pow_cut;    /* p->pow_cut, fxli_pow_zero_cut(shin) (fxl_compile.c):
                         * x^shin = 0 at or below */
} batch_setup;

static FXLI_ALWAYS_INLINE void batch_begin(const fxl_program *p, batch_setup *b)
{
    int32_t rnd;
    simple_start(p, b->s0);
    simple_shift(p, &b->sh, &rnd);
    /* shade_simple()'s (sum + rnd) >> sh with rnd added first: the same
     * integer sums, as none can overflow (each term and base32 are below
     * 2^26 in magnitude, at most 25 of them: below 25 2^26 + rnd, rnd <=
     * 2^13, far inside 2^31; fxl_compile.c, fold_batch_constants), and
     * per vertex three additions and the loads of rnd fewer */
    b->s0[0] += rnd;
    b->s0[1] += rnd;
    b->s0[2] += rnd;
    b->unit = (p->flags & FXL_PG_UNIT_NORMALS) != 0;
    b->local = (p->flags & FXL_PG_LOCAL_VIEWER) != 0;
    b->shin = p->shininess[0];
    b->alpha = p->alpha[0];
    b->pow_cut = p->pow_cut;
}

/* A vertex's start: the sums from s0, the unit normal, and the unit eye
 * vector into eyev (returned; NULL for the infinite viewer); eye_inline:
 * eye_vector's body here, not the call. */
static FXLI_ALWAYS_INLINE const int32_t *vertex_begin(const batch_setup *b,
                                                      const fxl_vec3 *pos,
                                                      const fxl_vec3 *nrm, int32_t s[3],
                                                      int32_t n[3], int32_t eyev[3],
                                                      int eye_inline)
{
    s[0] = b->s0[0];
    s[1] = b->s0[1];
    s[2] = b->s0[2];
    normal_q30_as(b->unit, nrm, n);
    if (!b->local)
        return 0;
    if (eye_inline)
        eye_vector_body(pos, eyev);
    else
        eye_vector(pos, eyev);
    return eyev;
}

/* One light's diffuse and specular terms for the unit light vector lp,
 * ndl = n.lp (fxli_dot_unit), att*spot ka (Q2.30, FXL_Q30_ONE when 1), as
 * shade_simple() adds them.
 * pow_inline: the power and the half vector's n.h inline, for a program's
 * one exponent shin > 0 (the same bits as fxli_pow_q30 and half_dot,
 * without the calls; the att_spot kernel at -O2), and eye is then the
 * halved eye vector of half_dot_halved (never NULL). */
/* The layout hints of light_terms' specular path: measured on Cortex-M4
 * (the per-pixel frame: 0.77 M cycles fewer); on Cortex-M0+ (FXL_MUL64 0)
 * they cost cycles in the Gouraud frame, so none there. */
#if FXL_MUL64
#define SPEC_LIKELY FXLI_LIKELY
#define SPEC_UNLIKELY FXLI_UNLIKELY
#else
#define SPEC_LIKELY(c) ((c) != 0)
#define SPEC_UNLIKELY(c) ((c) != 0)
#endif

static FXLI_ALWAYS_INLINE void light_terms(int32_t s[3], const fxl_program_light *pl,
                                           const int32_t n[3], const int32_t *lp,
                                           const int32_t *eye, int32_t ka, int32_t ndl,
                                           fxl_fixed shin, int32_t pow_cut, int pow_inline)
{
    unsigned fl = pl->flags;
    int32_t k;
    if (ndl <= 0)
        return;
    if (fl & FXL_PL_TERM(0, 1))
        mac3(s, ka == FXL_Q30_ONE ? ndl : fxli_mul_q30(ka, ndl), pl->col[0][1]);
    if (fl & FXL_PL_TERM(0, 2)) {
        /* the local viewer's half vector laid out as the usual case (the
         * att_spot kernel's other lights, directional with a constant
         * half vector, are the cheap case) */
        int32_t nh = SPEC_UNLIKELY(fl & FXL_PL_HALF_CONST) ? fxli_dot_unit(n, pl->half)
                     : pow_inline ? half_dot_halved(n, lp, eye)
                                  : half_dot(n, lp, eye);
        if (nh <= pow_cut)
            return; /* x^s = 0: k = 0 would add nothing (mac3 of 0) */
        if (pow_inline)
            k = SPEC_LIKELY(shin > 0) ? fxli_pow_pos_inline(nh, shin) : FXL_Q30_ONE;
        else
            k = fxli_pow_q30(nh, shin); /* a call: flash before speed here */
        if (ka != FXL_Q30_ONE)
            k = fxli_mul_q30(ka, k);
        mac3(s, k, pl->col[0][2]);
    }
}

/* Directional lights, infinite viewer, one face: n.L and n.h with the
 * light's constant direction and half vector. spec: some light has a
 * specular term (the power, x^s for the program's one s, inline). */
static FXLI_ALWAYS_INLINE void dir_kernel(const fxl_program *p, size_t count,
                                          const fxl_vec3 *nrm, fxl_color *front,
                                          fxl_color *back, int spec)
{
    const fxl_program_light *lt = p->light, *end = p->light + p->nlights;
    batch_setup b;
    size_t v;

    batch_begin(p, &b);
    b.local = 0; /* so it is (the kernel's condition), known to the compiler */
    for (v = 0; v < count; v++) {
        const fxl_program_light *pl;
        int32_t n[3], s[3];
        (void)vertex_begin(&b, 0, &nrm[v], s, n, 0, 0);
        for (pl = lt; pl < end; pl++) {
            int32_t ndl = fxli_dot_unit(n, pl->dir);
            if (ndl <= 0)
                continue;
            mac3(s, ndl, pl->col[0][1]);
            if (spec && (pl->flags & FXL_PL_TERM(0, 2))) {
                int32_t nh = fxli_dot_unit(n, pl->half);
                if (nh <= b.pow_cut)
                    continue; /* x^s = 0: its terms add nothing */
#ifdef __OPTIMIZE_SIZE__
                mac3(s, fxli_pow_q30(nh, b.shin), pl->col[0][2]); /* -Os: one copy */
#else
                mac3(s, b.shin > 0 ? fxli_pow_pos_inline(nh, b.shin) : FXL_Q30_ONE,
                     pl->col[0][2]);
#endif
            }
        }
        store_simple(s, b.sh, b.alpha, front, back, v);
    }
}

/* Every kernel's parameters: fxl_shade_batch's, checked. */
#define KERNEL_PARAMS                                                          \
    const fxl_program *p, size_t count, const fxl_vec3 *pos, const fxl_vec3 *nrm, \
        const fxl_color *vc, fxl_color *front, fxl_color *back

static FXLI_NOINLINE void kernel_dir(KERNEL_PARAMS)
{
    (void)pos;
    (void)vc;
    dir_kernel(p, count, nrm, front, back, 0);
}

static FXLI_NOINLINE void kernel_dir_spec(KERNEL_PARAMS)
{
    (void)pos;
    (void)vc;
    dir_kernel(p, count, nrm, front, back, 1);
}

/* The attenuation/spot kernel's inline light steps (-O2; at -Os it calls
 * positional() instead, and clang would warn of them unused). */
#ifndef __OPTIMIZE_SIZE__
/* p - v in 32 bits for a light coordinate p on the Q16.16 grid (pos >> 16)
 * and a vertex coordinate v: 0 when the difference does not fit (the two
 * more than 32767 apart: positional() takes the 64-bit path then). The
 * subtraction is done unsigned (no signed overflow); it overflowed iff p
 * and v differ in sign and the result's sign is not p's. */
static FXLI_ALWAYS_INLINE int sub_fits(int32_t p, int32_t v, int32_t *d)
{
#if defined(__GNUC__) && __GNUC__ >= 5 || defined(__clang__)
    /* the same test from the flags of one SUBS (signed overflow: V) */
    return !__builtin_sub_overflow(p, v, d);
#else
    uint32_t r = (uint32_t)p - (uint32_t)v;
    *d = (int32_t)r;
    return ((((uint32_t)p ^ (uint32_t)v) & ((uint32_t)p ^ r)) >> 31) == 0;
#endif
}

/* The unit vector l (Q2.30) from vertex v to the light and the distance
 * len, as positional() computes them (the same paths, hence the same
 * bits): 32-bit P - V for a light on the Q16.16 grid when it fits, else
 * the 64-bit difference. */
static FXLI_ALWAYS_INLINE void light_vector(const fxl_program_light *pl, const fxl_vec3 *v,
                                            int32_t l[3], fxl_ufloat *len)
{
    int32_t x, y, z;
    /* FXL_MUL64 (Cortex-M3 and up): the tests joined by && (a SUBS and a
     * branch each; with & GCC gathered the three V flags in IT blocks);
     * without (Cortex-M0+, no IT blocks): by &, measured the cheaper there */
#if FXL_MUL64
#define SUB_FITS_AND &&
#else
#define SUB_FITS_AND &
#endif
    if ((pl->flags & FXL_PL_POS_Q16) &&
        sub_fits((int32_t)(pl->pos[0] >> 16), v->x, &x) SUB_FITS_AND
        sub_fits((int32_t)(pl->pos[1] >> 16), v->y, &y) SUB_FITS_AND
        sub_fits((int32_t)(pl->pos[2] >> 16), v->z, &z)) {
#undef SUB_FITS_AND
        FXL_OPAQUE(x); /* 32-bit from here on (one SMULL a square) */
        FXL_OPAQUE(y);
        FXL_OPAQUE(z);
        fxli_normalize_body(x, y, z, l, len); /* inline: no call per light */
        len->e -= 16;
    } else {
        int64_t d[3];
        d[0] = pl->pos[0] - (int64_t)v->x * 65536;
        d[1] = pl->pos[1] - (int64_t)v->y * 65536;
        d[2] = pl->pos[2] - (int64_t)v->z * 65536;
        fxli_normalize3(d, l, len);
        len->e -= 32; /* d[] was Q32.32 */
    }
}

/* attenuation() with its loops written out: the same terms, exponents,
 * alignment and sum (a term is used iff it is nonzero, as there), the
 * reciprocal inline. */
static FXLI_ALWAYS_INLINE void attenuation_unrolled(const fxl_program_light *pl,
                                                    const fxl_ufloat *len, uint32_t *m,
                                                    int *e)
{
    uint32_t t0 = (uint32_t)pl->att_m[0], t1 = 0, t2 = 0, sum = 0, top;
    int e0 = pl->att_e[0], e1 = pl->att_e[1] + len->e + 32;
    int e2 = pl->att_e[2] + 2 * len->e + 64, emax = -10000, sh;
    if (t0 && pl->att_m[1] && pl->att_m[2] && len->m) {
        /* All three k nonzero (the usual light) and a nonzero distance
         * (len->m in [2^30, 2^31)): every term is nonzero (att_m[i] in
         * [2^29, 2^30): t1 >= 2^27, t2 >= 2^25), so the tests of the
         * general case below are known; the largest term is added
         * unshifted, so the sum is nonzero too. The same sum. */
        int d;
        t1 = fxli_umulhi((uint32_t)pl->att_m[1], len->m);
        t2 = fxli_umulhi((uint32_t)pl->att_m[2], fxli_umulhi(len->m, len->m));
        emax = e0 > e1 ? e0 : e1;
        emax = emax > e2 ? emax : e2;
        d = emax - e0;
        sum = d < 32 ? t0 >> d : 0;
        d = emax - e1;
        sum += d < 32 ? t1 >> d : 0;
        d = emax - e2;
        sum += d < 32 ? t2 >> d : 0;
        sh = fxli_clz32(sum);
        top = sum << sh;
        *m = fxli_recip_inline(top) >> 1;
        *e = sh - emax - 31;
        return;
    }
    if (pl->att_m[1])
        t1 = fxli_umulhi((uint32_t)pl->att_m[1], len->m);
    if (pl->att_m[2])
        t2 = fxli_umulhi((uint32_t)pl->att_m[2], fxli_umulhi(len->m, len->m));
    if (t0)
        emax = e0;
    if (t1 && e1 > emax)
        emax = e1;
    if (t2 && e2 > emax)
        emax = e2;
    if (t0 && emax - e0 < 32)
        sum += t0 >> (emax - e0);
    if (t1 && emax - e1 < 32)
        sum += t1 >> (emax - e1);
    if (t2 && emax - e2 < 32)
        sum += t2 >> (emax - e2);
    if (sum == 0) {
        *m = 1u << 30; /* k0 = 0 at distance 0: infinite, saturates */
        *e = 200;
        return;
    }
    sh = fxli_clz32(sum);
    top = sum << sh;
    *m = fxli_recip_inline(top) >> 1;
    *e = sh - emax - 31;
}
#endif

/* att 0: positional lights without attenuation or spot cone (att*spot =
 * 1), and directional ones, local or infinite viewer, one face: the light
 * vector from positional() (a call: flash before speed here), the power
 * from fxli_pow_q30.
 * att 1: lights with attenuation or a spot cone (and any others), local or
 * infinite viewer, one face: shade_simple() with each light's steps
 * chosen by its flags, positional() and attenuation() inline and the
 * constant ambient terms summed once per batch. It stops at a vertex
 * where a light's attenuation exceeds 1, which shade_simple() leaves to
 * shade_vertex() (its partial sums dropped), and returns its index; the
 * caller lights it with shade_vertex() and resumes, so that the kernel's
 * frame is not on the stack below shade_vertex's.
 * Lights vertices v0..count-1; returns count when it has lit them all. */
/* the att_spot kernel's steps inline (-O2), else calls */
#ifdef __OPTIMIZE_SIZE__
#define ATT_INLINE(att) 0
#else
#define ATT_INLINE(att) (att)
#endif

static FXLI_ALWAYS_INLINE size_t local_kernel(const fxl_program *p, size_t v0, size_t count,
                                              const fxl_vec3 *pos, const fxl_vec3 *nrm,
                                              fxl_color *front, fxl_color *back, int att)
{
    const fxl_program_light *lt = p->light, *end = p->light + p->nlights;
    batch_setup b;
    size_t v;

    batch_begin(p, &b);
    for (v = v0; v < count; v++) {
        const fxl_program_light *pl;
        int32_t n[3], eyev[3], s[3];
        const int32_t *eye = vertex_begin(&b, &pos[v], &nrm[v], s, n, eyev, ATT_INLINE(att));
#ifndef __OPTIMIZE_SIZE__
        int32_t eh[3]; /* eye / 2 for half_dot_halved, once for all the lights */
        if (att) {
            eh[0] = eye ? eye[0] >> 1 : 0;
            eh[1] = eye ? eye[1] >> 1 : 0;
            eh[2] = eye ? eye[2] >> 1 : FXL_Q30_ONE >> 1;
        }
#endif
        for (pl = lt; pl < end; pl++) {
            unsigned fl = pl->flags;
            const int32_t *lp = pl->dir;
            int32_t l[3], ka = FXL_Q30_ONE;
            if (!(fl & (FXL_PL_TERM(0, 1) | FXL_PL_TERM(0, 2))) && !(att && (fl & FXL_PL_VARIES)))
                continue; /* its constant ambient term is in s0 */
            if (!att) {
                if (fl & FXL_PL_POSITIONAL) {
                    int ae;
                    /* no attenuation or cone: returns 1 (Q2.30), ae 0 */
                    (void)positional(pl, &pos[v], l, &ae, 0);
                    lp = l;
                }
                light_terms(s, pl, n, lp, eye, FXL_Q30_ONE, fxli_dot_unit(n, lp), b.shin,
                            b.pow_cut, 0);
                continue;
            }
#ifdef __OPTIMIZE_SIZE__
            /* -Os: positional() as shade_simple() calls it (one copy of
             * the light's steps in the image) */
            if (fl & FXL_PL_POSITIONAL) {
                int ae;
                ka = positional(pl, &pos[v], l, &ae, 0);
                if (!ka)
                    continue;
                if (ae)
                    return v;
                lp = l;
                if ((fl & FXL_PL_VARIES) && (fl & FXL_PL_TERM(0, 0)))
                    mac3(s, ka, pl->col[0][0]);
            }
            light_terms(s, pl, n, lp, eye, ka, fxli_dot_unit(n, lp), b.shin, b.pow_cut, 0);
#else
            int32_t ndl;
            if (fl & FXL_PL_POSITIONAL) {
                fxl_ufloat len;
                int32_t sd = 0;
                int ae = 0;
                light_vector(pl, &pos[v], l, &len);
                lp = l;
                ndl = fxli_dot_unit(n, l);
                /* facing away and no ambient term: the light adds nothing
                 * whatever att*spot is, so neither the cone nor the
                 * attenuation is needed, unless the attenuation could
                 * exceed 1 (then shade_simple() leaves the vertex to
                 * shade_vertex(), and so must this). It cannot when the
                 * light has none, or k0 >= 1 (k0 = att_m[0] 2^att_e[0] with
                 * att_m[0] in [2^29, 2^30): att_e[0] >= -29): the aligned
                 * sum of the terms floors k0 to a multiple of 2^emax, and 1
                 * is one (or emax > 0 and the sum is above 1 anyway), so
                 * the sum is at least 1, top 2^(emax - sh) >= 1 with
                 * top < 2^32, and e = sh - emax - 31 <= 0. */
                if (ndl <= 0 && !(fl & FXL_PL_TERM(0, 0)) &&
                    (!(fl & FXL_PL_ATT) || (pl->att_m[0] && pl->att_e[0] >= -29)))
                    continue;
                if (fl & FXL_PL_SPOT) {
                    /* positional()'s cone test, before the attenuation: a
                     * vertex outside adds nothing either way */
                    sd = -fxli_dot_unit(l, pl->spot_dir);
                    if (sd < pl->spot_cos - FXL_SPOT_EDGE_TOL)
                        continue;
                    if (sd < 0)
                        sd = 0;
                }
                if (fl & FXL_PL_ATT) {
                    uint32_t am;
                    int e;
                    attenuation_unrolled(pl, &len, &am, &e);
                    if (e <= 0)
                        ka = e <= -31 ? 0 : (int32_t)(am >> -e);
                    else {
                        ka = (int32_t)am;
                        ae = e;
                    }
                }
                if (fl & FXL_PL_SPOT_POW) /* fxli_pow_q30's bits, without the call */
                    ka = fxli_mul_q30(ka, pl->spot_exp > 0
                                              ? fxli_pow_pos_inline(sd, pl->spot_exp)
                                              : FXL_Q30_ONE);
                if (!ka)
                    continue;
                if (ae)
                    return v; /* att > 1 here: shade_vertex */
                if ((fl & FXL_PL_VARIES) && (fl & FXL_PL_TERM(0, 0)))
                    mac3(s, ka, pl->col[0][0]);
            } else {
                ndl = fxli_dot_unit(n, lp);
            }
            light_terms(s, pl, n, lp, eh, ka, ndl, b.shin, b.pow_cut, 1);
#endif
        }
        store_simple(s, b.sh, b.alpha, front, back, v);
    }
    return count;
}

static FXLI_NOINLINE void kernel_point(KERNEL_PARAMS)
{
    (void)vc;
    (void)local_kernel(p, 0, count, pos, nrm, front, back, 0);
}

/* att_spot's vertices from v0 on, up to the first one for shade_vertex */
static FXLI_NOINLINE size_t att_spot_run(const fxl_program *p, size_t v0, size_t count,
                                         const fxl_vec3 *pos, const fxl_vec3 *nrm,
                                         fxl_color *front, fxl_color *back)
{
    return local_kernel(p, v0, count, pos, nrm, front, back, 1);
}

static FXLI_NOINLINE void kernel_att_spot(KERNEL_PARAMS)
{
    size_t v = 0;
    while ((v = att_spot_run(p, v, count, pos, nrm, front, back)) < count) {
        shade_vertex(p, &pos[v], &nrm[v], vc ? &vc[v] : 0, &front[v], back ? &back[v] : 0);
        v++;
    }
}

/* Any program: shade_simple() where it applies, else shade_vertex(). */
static FXLI_NOINLINE void kernel_general(KERNEL_PARAMS)
{
    size_t i;
    for (i = 0; i < count; i++)
        light_vertex(p, pos ? &pos[i] : 0, &nrm[i], vc ? &vc[i] : 0, &front[i],
                     back ? &back[i] : 0);
}

/* ---- the entries ----------------------------------------------------------- */

/* fxl_shade_batch's checks, once per call, not per vertex (one copy for
 * every entry) */
static fxl_status batch_ok(const fxl_program *prog,
                                              const fxl_vec3 *positions,
                                              const fxl_vec3 *normals, const fxl_color *front)
{
    if (!prog || !normals || !front)
        return FXL_ERR_NULL;
    if (!fxli_program_ok(prog))
        return FXL_ERR_PROGRAM;
    if (!positions && (prog->flags & FXL_PG_NEED_POS))
        return FXL_ERR_NULL;
    return FXL_OK;
}

/* The same for an entry of one kernel: also FXL_ERR_PROGRAM for a program
 * that names another kernel (that kernel would not light it right). */
static FXLI_ALWAYS_INLINE fxl_status kernel_ok(const fxl_program *prog, unsigned kernel,
                                               const fxl_vec3 *positions,
                                               const fxl_vec3 *normals,
                                               const fxl_color *front)
{
    fxl_status st = batch_ok(prog, positions, normals, front);
    if (st == FXL_OK && FXL_PG_KERNEL(prog->flags) != kernel)
        st = FXL_ERR_PROGRAM;
    return st;
}

fxl_status fxl_shade(const fxl_program *prog, const fxl_vec3 *position,
                     const fxl_vec3 *normal, const fxl_color *vcolor,
                     fxl_color *front, fxl_color *back)
{
    return fxl_shade_batch(prog, 1, position, normal, vcolor, front, back);
}

/* The program's kernel (fxl_shade_batch and fxli_shade_batch_checked,
 * each its own copy: no call more for fxl_shade_batch) */
static FXLI_ALWAYS_INLINE void dispatch(const fxl_program *prog, size_t count,
                                        const fxl_vec3 *positions, const fxl_vec3 *normals,
                                        const fxl_color *vcolors, fxl_color *front,
                                        fxl_color *back)
{
    /* direct calls, not a table of pointers: the stack analysis (make
     * stack) follows them */
    switch (FXL_PG_KERNEL(prog->flags)) {
    case FXL_KERNEL_DIR:
        kernel_dir(prog, count, positions, normals, vcolors, front, back);
        break;
    case FXL_KERNEL_DIR_SPEC:
        kernel_dir_spec(prog, count, positions, normals, vcolors, front, back);
        break;
    case FXL_KERNEL_POINT:
        kernel_point(prog, count, positions, normals, vcolors, front, back);
        break;
    case FXL_KERNEL_ATT_SPOT:
        kernel_att_spot(prog, count, positions, normals, vcolors, front, back);
        break;
    default: /* FXL_KERNEL_GENERAL (fxli_program_ok: nothing else) */
        kernel_general(prog, count, positions, normals, vcolors, front, back);
        break;
    }
}

fxl_status fxl_shade_batch(const fxl_program *prog, size_t count,
                           const fxl_vec3 *positions, const fxl_vec3 *normals,
                           const fxl_color *vcolors, fxl_color *front,
                           fxl_color *back)
{
    fxl_status st = batch_ok(prog, positions, normals, front);
    if (st != FXL_OK)
        return st;
    dispatch(prog, count, positions, normals, vcolors, front, back);
    return FXL_OK;
}

void fxli_shade_batch_checked(const fxl_program *prog, size_t count,
                              const fxl_vec3 *positions, const fxl_vec3 *normals,
                              const fxl_color *vcolors, fxl_color *front, fxl_color *back)
{
    dispatch(prog, count, positions, normals, vcolors, front, back);
}

/* An entry of one kernel: kernel_ok's checks, then the kernel (a
 * constant k: the call is direct once this is inlined). */
static FXLI_ALWAYS_INLINE fxl_status run_kernel(void (*k)(KERNEL_PARAMS), unsigned kernel,
                                                KERNEL_PARAMS)
{
    fxl_status st = kernel == FXL_KERNEL_GENERAL ? batch_ok(p, pos, nrm, front)
                                                 : kernel_ok(p, kernel, pos, nrm, front);
    if (st == FXL_OK)
        k(p, count, pos, nrm, vc, front, back);
    return st;
}

/* any program: the general kernel gives every kernel's bits */
fxl_status fxl_shade_batch_general(KERNEL_PARAMS)
{
    return run_kernel(kernel_general, FXL_KERNEL_GENERAL, p, count, pos, nrm, vc, front, back);
}

fxl_status fxl_shade_batch_dir(KERNEL_PARAMS)
{
    return run_kernel(kernel_dir, FXL_KERNEL_DIR, p, count, pos, nrm, vc, front, back);
}

fxl_status fxl_shade_batch_dir_spec(KERNEL_PARAMS)
{
    return run_kernel(kernel_dir_spec, FXL_KERNEL_DIR_SPEC, p, count, pos, nrm, vc, front, back);
}

fxl_status fxl_shade_batch_point(KERNEL_PARAMS)
{
    return run_kernel(kernel_point, FXL_KERNEL_POINT, p, count, pos, nrm, vc, front, back);
}

fxl_status fxl_shade_batch_att_spot(KERNEL_PARAMS)
{
    return run_kernel(kernel_att_spot, FXL_KERNEL_ATT_SPOT, p, count, pos, nrm, vc, front, back);
}

fxl_status fxli_shade_batch_separate(const fxl_program *prog, size_t count,
                                    const fxl_vec3 *positions, const fxl_vec3 *normals,
                                    const fxl_color *vcolors, fxl_color *front,
                                    fxl_color *front_sec, fxl_color *back,
                                    fxl_color *back_sec)
{
    size_t i;
    unsigned f, c, faces;
    if (!prog || !normals || !front || !front_sec || !back != !back_sec)
        return FXL_ERR_NULL;
    if (!fxli_program_ok(prog))
        return FXL_ERR_PROGRAM;
    if (!positions && (prog->flags & FXL_PG_NEED_POS))
        return FXL_ERR_NULL;
    if (!(prog->flags & FXL_PG_SEPARATE))
        return FXL_ERR_ENUM;
    /* separate specular: never the simple paths (two accumulator groups),
     * always finish(), which leaves each face's clamped primary and
     * secondary colours in its accumulators */
    faces = (prog->flags & FXL_PG_TWO_SIDE) ? 2 : 1;
    for (i = 0; i < count; i++) {
        shade_acc a;
        fxl_color *pr[2], *se[2];
        pr[0] = &front[i];
        se[0] = &front_sec[i];
        pr[1] = back ? &back[i] : 0;
        se[1] = back ? &back_sec[i] : 0;
        accumulate(prog, positions ? &positions[i] : 0, &normals[i], &a);
        for (f = 0; f < faces && pr[f]; f++) {
            fxl_fixed *po = &pr[f]->r, *so = &se[f]->r;
            finish(prog, &a, f, vcolors ? &vcolors[i] : 0, pr[f]);
            for (c = 0; c < 3; c++) {
                po[c] = (fxl_fixed)a.acc[f][FXL_ACC_PRIMARY][c];
                so[c] = (fxl_fixed)a.acc[f][FXL_ACC_SECONDARY][c];
            }
            se[f]->a = 0;
        }
        if (back && faces == 1) {
            *pr[1] = *pr[0];
            *se[1] = *se[0];
        }
    }
    return FXL_OK;
}

const char *fxl_program_kernel_name(const fxl_program *prog)
{
    /* indexed by FXL_KERNEL_* (fxl_program.h) */
    static const char *const names[FXL_KERNEL_COUNT] = {"general", "dir", "dir_spec",
                                                        "point", "att_spot"};
    /* no check of the mark: host_sim compile names the kernel of a
     * program compiled for another FXL_MUL64 setting (the same indices) */
    if (!prog || FXL_PG_KERNEL(prog->flags) >= FXL_KERNEL_COUNT)
        return 0;
    return names[FXL_PG_KERNEL(prog->flags)];
}
