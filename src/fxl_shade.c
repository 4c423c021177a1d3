/*
 * fxl_shade.c - lighting vertices with a compiled program.
 *
 * Per vertex: the normal is normalised to Q2.30 (64-bit sum of squares, one
 * table + Newton reciprocal square root), then each light of the program
 * runs only the steps its flags ask for. A light's scalar factors (att*spot,
 * times n.L, times (n.h)^s) are Q2.30 mantissas sharing one exponent; each
 * colour channel is then one 64-bit multiply-accumulate per term, shifted
 * once into a Q32.32 accumulator. Clamping happens once, at the end, as GL
 * does.
 */
#include "fxl_internal.h"
#include "fxl_program.h"

/* Each light's contribution is limited to +-2^18 (Q32.32), so that eight of
 * them and the base can never overflow the accumulator; the final clamp to
 * [0, 1] makes the limit invisible. */
#define CONTRIB_MAX ((int64_t)1 << 50)

typedef struct {
    int64_t acc[2][FXL_ACC_COUNT][3]; /* [face][accumulator][r,g,b] Q32.32 */
} shade_acc;

/* acc += t * 2^-rs (rs may be negative: a large attenuation), saturated. */
static void add_shifted(int64_t *acc, int64_t t, int rs)
{
    int64_t v;
    if (rs >= 63)
        return;
    if (rs >= 0) {
        v = fxl_rshift_round64(t, rs);
    } else {
        int ls = -rs;
        int64_t lim = ls >= 50 ? 0 : CONTRIB_MAX >> ls;
        if (t > lim)
            v = CONTRIB_MAX;
        else if (t < -lim)
            v = -CONTRIB_MAX;
        else
            v = t * ((int64_t)1 << ls);
    }
    if (v > CONTRIB_MAX)
        v = CONTRIB_MAX;
    else if (v < -CONTRIB_MAX)
        v = -CONTRIB_MAX;
    *acc += v;
}

/* 1 / (k0 + k1 d + k2 d^2) as mantissa (Q2.30, in (2^29, 2^30]) and
 * exponent: att = *m * 2^(*e - 30). d = len->m * 2^len->e. */
static void attenuation(const fxl_fixed k[3], const fxl_ufloat *len, uint32_t *m, int *e)
{
    uint64_t mant[3];
    int ex[3], i, emax = -1000, sh;
    uint64_t sum = 0;
    uint32_t top;

    mant[0] = (uint32_t)k[0];
    ex[0] = -16;
    mant[1] = (uint64_t)(uint32_t)k[1] * len->m;
    ex[1] = len->e - 16;
    mant[2] = (uint64_t)(uint32_t)k[2] * (uint32_t)(((uint64_t)len->m * len->m) >> 32);
    ex[2] = 2 * len->e + 32 - 16;
    /* Normalise every term to bit 61 first, so that aligning them to the
     * largest exponent only drops bits of the smaller values. */
    for (i = 0; i < 3; i++) {
        if (!mant[i])
            continue;
        sh = fxl_clz64(mant[i]) - 2;
        mant[i] <<= sh;
        ex[i] -= sh;
        if (ex[i] > emax)
            emax = ex[i];
    }
    for (i = 0; i < 3; i++) {
        int d;
        if (!mant[i])
            continue;
        d = emax - ex[i];
        if (d < 64)
            sum += mant[i] >> d; /* each term < 2^62: the sum fits */
    }
    if (sum == 0) {
        /* k0 = 0 at distance 0: infinite attenuation, saturates */
        *m = 1u << 30;
        *e = 200;
        return;
    }
    /* sum * 2^emax = top * 2^(emax + sh), top in [2^31, 2^32) */
    sh = 32 - fxl_clz64(sum);
    top = sh >= 0 ? (uint32_t)(sum >> sh) : (uint32_t)(sum << -sh);
    /* 1/(top 2^(emax+sh)) = recip/2^31 * 2^-31 * 2^-(emax+sh) */
    *m = fxl_recip_norm(top) >> 1;
    *e = -(emax + sh) - 31;
}

/* One light's contribution to both faces. n: unit normal (Q2.30, or zero),
 * eye: unit vector to the eye (local viewer), v: vertex position. */
static void shade_light(const fxl_program *p, const fxl_program_light *pl,
                        const int32_t n[3], const int32_t eye[3],
                        const fxl_vec3 *v, shade_acc *a)
{
    unsigned fl = pl->flags, f, faces = (p->flags & FXL_PG_TWO_SIDE) ? 2 : 1;
    int32_t l[3];
    const int32_t *lp = pl->dir;
    uint32_t am = FXL_Q30_ONE; /* att * spot, Q2.30 mantissa */
    int ae = 0;                /* its exponent */
    int32_t ndl = 0;

    if (fl & FXL_PL_POSITIONAL) {
        int64_t d[3];
        fxl_ufloat len;
        d[0] = pl->pos[0] - (int64_t)v->x * 65536;
        d[1] = pl->pos[1] - (int64_t)v->y * 65536;
        d[2] = pl->pos[2] - (int64_t)v->z * 65536;
        fxl_normalize3(d, l, &len);
        lp = l;
        if (fl & FXL_PL_ATT) {
            len.e -= 32; /* d[] was Q32.32 */
            attenuation(pl->att, &len, &am, &ae);
        }
        if (fl & FXL_PL_SPOT) {
            /* cone test on the clamped cosine, as GL writes it */
            int32_t sd = -fxl_dot_q30(l, pl->spot_dir);
            if (sd < 0)
                sd = 0;
            if (sd < pl->spot_cos - FXL_SPOT_EDGE_TOL)
                return;
            if (fl & FXL_PL_SPOT_POW) {
                int32_t sp = fxl_pow_q30(sd, pl->spot_exp);
                am = (uint32_t)(((uint64_t)am * (uint32_t)sp) >> 30);
            }
        }
    }
    if (am == 0)
        return;
    if (fl & FXL_PL_ANY_DIFF_SPEC)
        ndl = fxl_dot_q30(n, lp);

    for (f = 0; f < faces; f++) {
        /* the back face is lit with -n */
        int32_t nl = f ? -ndl : ndl;
        int32_t k[3];
        int64_t t[FXL_ACC_COUNT][3];
        unsigned used = 0, term, c, g;

        k[0] = (int32_t)am;
        k[1] = k[2] = 0;
        if (nl > 0) {
            k[1] = fxl_mul_q30((int32_t)am, nl);
            if (fl & FXL_PL_TERM(f, 2)) {
                int32_t nh;
                if (fl & FXL_PL_HALF_CONST) {
                    nh = fxl_dot_q30(n, pl->half);
                } else {
                    int64_t h[3];
                    int32_t hu[3];
                    h[0] = (int64_t)lp[0] + (eye ? eye[0] : 0);
                    h[1] = (int64_t)lp[1] + (eye ? eye[1] : 0);
                    h[2] = (int64_t)lp[2] + (eye ? eye[2] : FXL_Q30_ONE);
                    fxl_normalize3(h, hu, 0);
                    nh = fxl_dot_q30(n, hu);
                }
                if (f)
                    nh = -nh;
                k[2] = fxl_mul_q30((int32_t)am, fxl_pow_q30(nh, p->shininess[f]));
            }
        }
        for (g = 0; g < FXL_ACC_COUNT; g++)
            t[g][0] = t[g][1] = t[g][2] = 0;
        for (term = 0; term < 3; term++) {
            const int32_t *col = pl->col[f][term];
            if (!k[term] || !(fl & FXL_PL_TERM(f, term)))
                continue;
            g = p->route[f][term];
            used |= 1u << g;
            for (c = 0; c < 3; c++)
                t[g][c] += (int64_t)k[term] * col[c];
        }
        for (g = 0; g < FXL_ACC_COUNT; g++) {
            if (!(used & (1u << g)))
                continue;
            for (c = 0; c < 3; c++)
                add_shifted(&a->acc[f][g][c], t[g][c], pl->cshift[f] - ae);
        }
    }
}

/* Q32.32 to Q16.16, clamped to [0, 1]. */
static fxl_fixed clamp_out(int64_t v)
{
    if (v <= 0)
        return 0;
    if (v >= ((int64_t)1 << 32))
        return FXL_ONE;
    return (fxl_fixed)fxl_rshift_round64(v, 16);
}

/* Q32.32 to Q16.16 saturated to the Q16.16 range (colour-material sums). */
static fxl_fixed sat_q16(int64_t v)
{
    v = fxl_rshift_round64(v, 16);
    return v > INT32_MAX ? INT32_MAX : v < INT32_MIN ? INT32_MIN : (fxl_fixed)v;
}

static void finish(const fxl_program *p, shade_acc *a, unsigned f,
                   const fxl_color *vc, fxl_color *out)
{
    static const fxl_color white = {FXL_ONE, FXL_ONE, FXL_ONE, FXL_ONE};
    fxl_fixed *o = &out->r;
    const fxl_fixed *vcc;
    unsigned c;

    if (!vc)
        vc = &white;
    vcc = &vc->r;
    for (c = 0; c < 3; c++) {
        int64_t prim = a->acc[f][FXL_ACC_PRIMARY][c];
        int64_t sec = a->acc[f][FXL_ACC_SECONDARY][c];
        if (p->flags & FXL_PG_CM) {
            prim += (int64_t)vcc[c] * sat_q16(a->acc[f][FXL_ACC_PRIMARY_VC][c]);
            sec += (int64_t)vcc[c] * sat_q16(a->acc[f][FXL_ACC_SECONDARY_VC][c]);
            if (p->flags & (f ? FXL_PG_CM_EMISSION_B : FXL_PG_CM_EMISSION_F))
                prim += (int64_t)vcc[c] * 65536;
        }
        if (p->flags & FXL_PG_SEPARATE) {
            fxl_fixed s = clamp_out(prim) + clamp_out(sec);
            o[c] = s > FXL_ONE ? FXL_ONE : s;
        } else {
            o[c] = clamp_out(prim);
        }
    }
    if (p->flags & (f ? FXL_PG_CM_ALPHA_B : FXL_PG_CM_ALPHA_F))
        out->a = vc->a < 0 ? 0 : vc->a > FXL_ONE ? FXL_ONE : vc->a;
    else
        out->a = p->alpha[f];
}

static void shade_vertex(const fxl_program *p, const fxl_vec3 *pos, const fxl_vec3 *nrm,
                         const fxl_color *vc, fxl_color *front, fxl_color *back)
{
    shade_acc a;
    int32_t n[3], eye[3];
    const int32_t *eyep = 0;
    unsigned i, f, g, c, faces = (p->flags & FXL_PG_TWO_SIDE) ? 2 : 1;
    int64_t nv[3];

    nv[0] = nrm->x;
    nv[1] = nrm->y;
    nv[2] = nrm->z;
    fxl_normalize3(nv, n, 0);
    if (p->flags & FXL_PG_LOCAL_VIEWER) {
        int64_t e[3];
        e[0] = -(int64_t)pos->x;
        e[1] = -(int64_t)pos->y;
        e[2] = -(int64_t)pos->z;
        fxl_normalize3(e, eye, 0);
        eyep = eye;
    }
    for (f = 0; f < faces; f++) {
        for (g = 0; g < FXL_ACC_COUNT; g++)
            for (c = 0; c < 3; c++)
                a.acc[f][g][c] = 0;
        for (c = 0; c < 3; c++) {
            a.acc[f][FXL_ACC_PRIMARY][c] = p->base[f][c];
            a.acc[f][FXL_ACC_PRIMARY_VC][c] = p->cm_base[f][c];
        }
    }
    for (i = 0; i < p->nlights; i++)
        shade_light(p, &p->light[i], n, eyep, pos, &a);
    finish(p, &a, 0, vc, front);
    if (back) {
        if (faces == 2)
            finish(p, &a, 1, vc, back);
        else
            *back = *front;
    }
}

fxl_status fxl_shade(const fxl_program *prog, const fxl_vec3 *position,
                     const fxl_vec3 *normal, const fxl_color *vcolor,
                     fxl_color *front, fxl_color *back)
{
    if (!prog || !normal || !front)
        return FXL_ERR_NULL;
    if (!position && (prog->flags & FXL_PG_NEED_POS))
        return FXL_ERR_NULL;
    shade_vertex(prog, position, normal, vcolor, front, back);
    return FXL_OK;
}

fxl_status fxl_shade_batch(const fxl_program *prog, size_t count,
                           const fxl_vec3 *positions, const fxl_vec3 *normals,
                           const fxl_color *vcolors, fxl_color *front,
                           fxl_color *back)
{
    size_t i;
    if (!prog || !normals || !front)
        return FXL_ERR_NULL;
    if (!positions && (prog->flags & FXL_PG_NEED_POS))
        return FXL_ERR_NULL;
    for (i = 0; i < count; i++)
        shade_vertex(prog, positions ? &positions[i] : 0, &normals[i],
                     vcolors ? &vcolors[i] : 0, &front[i], back ? &back[i] : 0);
    return FXL_OK;
}
