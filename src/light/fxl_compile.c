/*
 * fxl_compile.c - a lighting state to the smallest per-vertex program.
 *
 * Folded here, once per scene: every material x light colour product (exact
 * 64-bit products, saturated to the Q16.16 range), e_cm + a_cm*a_cs, a
 * constant attenuation 1/k0, unit light and spot directions, constant half
 * vectors, cos(cutoff). Lights that cannot contribute are dropped; each kept
 * light gets flags that select only the steps it needs.
 */
#include "../common/fxl_internal.h"
#include "fxl_program.h"

#define Q32_SAT (((int64_t)1 << 47) - 1) /* 32767.99999 in Q32.32 */

/* FXL_PG_CONFIG holds sizeof(fxl_program) in 12 bits */
typedef char fxl_assert_program_size[sizeof(fxl_program) < 4096 ? 1 : -1];

static int64_t sat_q32(int64_t v)
{
    return v > Q32_SAT ? Q32_SAT : v < -Q32_SAT ? -Q32_SAT : v;
}

/* a * b of two Q16.16 values as Q32.32, saturated to +-32768. */
static int64_t product_q32(fxl_fixed a, fxl_fixed b)
{
    return sat_q32((int64_t)a * b);
}

/* p / k (k != 0, Q16.16) for p in Q32.32, saturated: truncated toward
 * zero, in two steps so that no product exceeds 64 bits. */
static int64_t divide_q32(int64_t p, fxl_fixed k)
{
    int64_t q = p / k, r = p % k;
    if (q > ((int64_t)1 << 31)) q = (int64_t)1 << 31;
    if (q < -((int64_t)1 << 31)) q = -((int64_t)1 << 31);
    return sat_q32(q * 65536 + (r * 65536) / k);
}

/* v * f / 2^30 for |v| < 2^47 (Q32.32) and 0 <= f <= 2^30 (Q2.30),
 * truncated toward zero: split at bit 32 so no product exceeds 2^62. */
static int64_t scale_q30(int64_t v, int32_t f)
{
    uint64_t a = v < 0 ? (uint64_t)0 - (uint64_t)v : (uint64_t)v;
    uint64_t r = (((a >> 32) * (uint32_t)f) << 2) + (((a & 0xffffffffu) * (uint32_t)f) >> 30);
    return v < 0 ? -(int64_t)r : (int64_t)r;
}

static const fxl_fixed *color_ptr(const fxl_color *c)
{
    return &c->r;
}

/* Does face f take material colour `which` (FXL_AMBIENT...) from the vertex? */
static int from_vertex(const fxl_state *st, unsigned f, fxl_pname which)
{
    unsigned cm = st->color_material;
    if (cm == FXL_NONE || !(st->color_material_face & (1u << f)))
        return 0;
    if (cm == FXL_AMBIENT_AND_DIFFUSE)
        return which == FXL_AMBIENT || which == FXL_DIFFUSE;
    return cm == (unsigned)which;
}

static void unit_q30(fxl_fixed x, fxl_fixed y, fxl_fixed z, int32_t out[3])
{
    int64_t v[3];
    v[0] = x;
    v[1] = y;
    v[2] = z;
    /* computed once: correctly rounded (fxl_unit_round.c) */
    fxli_unit_round_q30(v, out);
}

/* One colour product of light l for face f, term t (0 ambient, 1 diffuse,
 * 2 specular), channel c, as Q32.32: material x light colour (or the light
 * colour alone when the vertex colour stands in for the material's), divided
 * by a constant attenuation k0 and scaled by a constant spot factor (Q2.30). */
static int64_t light_product(const fxl_state *st, const fxl_light *l, unsigned f,
                             unsigned t, unsigned c, fxl_fixed k0, int32_t spot)
{
    static const fxl_pname which[3] = {FXL_AMBIENT, FXL_DIFFUSE, FXL_SPECULAR};
    const fxl_material *m = &st->material[f];
    const fxl_color *mc = t == 0 ? &m->ambient : t == 1 ? &m->diffuse : &m->specular;
    const fxl_color *lc = t == 0 ? &l->ambient : t == 1 ? &l->diffuse : &l->specular;
    fxl_fixed lv = color_ptr(lc)[c];
    int64_t v = from_vertex(st, f, which[t]) ? (int64_t)lv * 65536 : product_q32(color_ptr(mc)[c], lv);
    if (k0 != FXL_ONE)
        v = divide_q32(v, k0);
    if (spot != FXL_Q30_ONE)
        v = scale_q30(v, spot);
    return v;
}

static uint64_t mag64(int64_t v)
{
    return v < 0 ? (uint64_t)0 - (uint64_t)v : (uint64_t)v;
}

static void keep_max(uint64_t *maxmag, int64_t v)
{
    if (mag64(v) > *maxmag)
        *maxmag = mag64(v);
}

/* ---- step 1: the scene-wide path flags ---------------------------------- */
static uint16_t scene_flags(const fxl_state *st)
{
    uint16_t flags = 0;
    if (st->two_side)
        flags |= FXL_PG_TWO_SIDE;
    if (st->local_viewer)
        flags |= FXL_PG_LOCAL_VIEWER | FXL_PG_NEED_POS;
    if (st->separate_specular)
        flags |= FXL_PG_SEPARATE;
    if (st->color_material != FXL_NONE)
        flags |= FXL_PG_CM;
    if (!st->normalize)
        flags |= FXL_PG_UNIT_NORMALS;
    return flags;
}

/* ---- step 2: the scene colour of each face ------------------------------ */
/* e_cm + a_cm*a_cs (less what the vertex colour gives) in Q32.32 into base,
 * a_cs where the vertex colour is the ambient into cm_base, the lit alpha,
 * shininess and the routing of each term to an accumulator; the largest
 * magnitude into *maxmag. */
static void fold_scene_colours(const fxl_state *st, fxl_program *prog,
                               int64_t base[2][3], int64_t cm_base[2][3],
                               uint64_t *maxmag)
{
    unsigned f, c;
    for (f = 0; f < 2; f++) {
        const fxl_material *m = &st->material[f];
        const fxl_fixed *e = color_ptr(&m->emission), *a = color_ptr(&m->ambient);
        const fxl_fixed *acs = color_ptr(&st->model_ambient);
        int amb_vc = from_vertex(st, f, FXL_AMBIENT);
        int em_vc = from_vertex(st, f, FXL_EMISSION);
        prog->shininess[f] = m->shininess;
        prog->alpha[f] = fxli_clamp01(m->diffuse.a);
        if (from_vertex(st, f, FXL_DIFFUSE))
            prog->flags |= f ? FXL_PG_CM_ALPHA_B : FXL_PG_CM_ALPHA_F;
        if (em_vc)
            prog->flags |= f ? FXL_PG_CM_EMISSION_B : FXL_PG_CM_EMISSION_F;
        for (c = 0; c < 3; c++) {
            int64_t b = em_vc ? 0 : (int64_t)e[c] * 65536;
            if (!amb_vc)
                b += product_q32(a[c], acs[c]);
            base[f][c] = sat_q32(b);
            cm_base[f][c] = amb_vc ? (int64_t)acs[c] * 65536 : 0;
            keep_max(maxmag, base[f][c]);
            keep_max(maxmag, cm_base[f][c]);
        }
        prog->route[f][0] = amb_vc ? FXL_ACC_PRIMARY_VC : FXL_ACC_PRIMARY;
        prog->route[f][1] = from_vertex(st, f, FXL_DIFFUSE) ? FXL_ACC_PRIMARY_VC : FXL_ACC_PRIMARY;
        prog->route[f][2] = (uint8_t)((from_vertex(st, f, FXL_SPECULAR) ? FXL_ACC_PRIMARY_VC : FXL_ACC_PRIMARY) +
                                      (st->separate_specular ? FXL_ACC_SECONDARY : 0));
    }
    prog->ngroups = st->color_material != FXL_NONE ? 4 : st->separate_specular ? 2 : 1;
}

/* ---- step 3: each light's geometry ---------------------------------------- */
/* k = m * 2^e with m in [2^29, 2^30): the per-vertex attenuation then needs
 * no normalisation of its terms. 0 stays 0. */
static void attenuation_mantissas(const fxl_light *l, fxl_program_light *pl)
{
    unsigned i;
    for (i = 0; i < 3; i++) {
        if (l->attenuation[i] == 0) {
            pl->att_m[i] = 0;
            pl->att_e[i] = 0;
        } else {
            int n = fxli_clz32((uint32_t)l->attenuation[i]) - 2;
            pl->att_m[i] = n >= 0 ? l->attenuation[i] * ((int32_t)1 << n) : l->attenuation[i] >> -n;
            pl->att_e[i] = (int8_t)(-16 - n);
        }
    }
}

/* A positional light: x/w y/w z/w, the attenuation path (or a constant k0
 * to fold into the colours), the spot cone. */
static void positional_light(const fxl_light *l, fxl_program_light *pl, fxl_fixed *k0)
{
    const fxl_fixed *pv = &l->position.x;
    unsigned i;
    pl->flags |= FXL_PL_POSITIONAL;
    for (i = 0; i < 3; i++) /* x / w in Q32.32, saturated to the Q16.16 range */
        pl->pos[i] = divide_q32((int64_t)pv[i] * 65536, l->position.w);
    if (((pl->pos[0] | pl->pos[1] | pl->pos[2]) & 0xffff) == 0)
        pl->flags |= FXL_PL_POS_Q16;
    if (l->attenuation[1] != 0 || l->attenuation[2] != 0)
        pl->flags |= FXL_PL_ATT;
    else
        *k0 = l->attenuation[0]; /* constant: folded into the colours */
    if (l->spot_cutoff != FXL_INT(180)) {
        pl->flags |= FXL_PL_SPOT;
        if (l->spot_exponent != 0)
            pl->flags |= FXL_PL_SPOT_POW;
        unit_q30(l->spot_direction.x, l->spot_direction.y, l->spot_direction.z,
                 pl->spot_dir);
        pl->spot_cos = fxli_cos_deg_q30(l->spot_cutoff);
    }
}

/* A directional light has no attenuation, and its spot factor, if any, is
 * the same for every vertex: it goes to *spot, to be folded into the
 * colours. Returns 0 if the spot points away (the light never contributes). */
static int directional_light(const fxl_state *st, const fxl_light *l,
                             fxl_program_light *pl, int32_t *spot)
{
    unit_q30(l->position.x, l->position.y, l->position.z, pl->dir);
    if (l->spot_cutoff != FXL_INT(180)) {
        int32_t sdir[3], sd;
        unit_q30(l->spot_direction.x, l->spot_direction.y, l->spot_direction.z, sdir);
        /* the cone test on the plain cosine, as fxl_shade's positional
         * one (docs/lighting.md, section 5) */
        sd = -fxli_dot_q30(pl->dir, sdir);
        if (sd < fxli_cos_deg_q30(l->spot_cutoff) - FXL_SPOT_EDGE_TOL)
            return 0;
        if (sd < 0)
            sd = 0;
        *spot = fxli_pow_q30(sd, l->spot_exponent);
    }
    if (!st->local_viewer) {
        int64_t h[3];
        h[0] = pl->dir[0];
        h[1] = pl->dir[1];
        h[2] = (int64_t)pl->dir[2] + FXL_Q30_ONE;
        fxli_unit_round_q30(h, pl->half); /* |h_i| <= 2^31 */
        pl->flags |= FXL_PL_HALF_CONST;
    }
    return 1;
}

/* The geometry of a light: its path flags, unit vectors, cosine. Returns 0
 * if the light can never contribute (a directional spot pointing away);
 * *k0 and *spot get the constant factors folded into its colours. */
static int compile_light(const fxl_state *st, const fxl_light *l, fxl_program_light *pl,
                         fxl_fixed *k0, int32_t *spot)
{
    unsigned i;

    pl->flags = 0;
    for (i = 0; i < 3; i++) {
        pl->dir[i] = pl->half[i] = pl->spot_dir[i] = 0;
        pl->pos[i] = 0;
    }
    attenuation_mantissas(l, pl);
    pl->spot_cos = 0;
    pl->spot_exp = l->spot_exponent;
    *k0 = FXL_ONE;
    *spot = FXL_Q30_ONE;
    if (l->position.w != 0) {
        positional_light(l, pl, k0);
        return 1;
    }
    return directional_light(st, l, pl, spot);
}

/* What pass 1 keeps of each light for pass 2: its state and the constant
 * factors folded into its colours. */
typedef struct {
    const fxl_light *src;
    fxl_fixed k0;
    int32_t spot;
} folded_light;

/* Pass 1: the geometry of every enabled light that can contribute, in
 * prog->light[0..n-1], and the largest of its colour products into
 * *maxmag. Returns n. */
static unsigned compile_lights(const fxl_state *st, fxl_program *prog,
                               folded_light *fl, uint64_t *maxmag)
{
    unsigned i, f, t, c, n = 0;
    for (i = 0; i < FXL_MAX_LIGHTS; i++) {
        const fxl_light *l = &st->light[i];
        if (!l->enabled || !compile_light(st, l, &prog->light[n], &fl[n].k0, &fl[n].spot))
            continue;
        fl[n].src = l;
        for (f = 0; f < 2; f++)
            for (t = 0; t < 3; t++)
                for (c = 0; c < 3; c++)
                    keep_max(maxmag, light_product(st, l, f, t, c, fl[n].k0, fl[n].spot));
        n++;
    }
    return n;
}

/* ---- step 4: the one mantissa scale, and the paths it allows ------------- */
/* a Q32.32 value in accumulator scale: v * 2^(frac - 32) */
static int64_t to_acc(int64_t v, int frac)
{
    return frac >= 32 ? v * ((int64_t)1 << (frac - 32)) : fxli_rshift_round64(v, 32 - frac);
}

/* mantissa = Q32.32 value * 2^(mant_bits - 32), below 2^28 in magnitude,
 * so that 3 terms of 8 lights and the base fit the 64-bit accumulators
 * (k * mantissa < 2^58), and k * mantissa / 2^32 summed fits 32 bits.
 * Sets the scale, the accumulator scale, the scene colour in it, and the
 * shortcut paths the scale allows. */
static void choose_scale(const fxl_state *st, fxl_program *prog, uint64_t maxmag,
                         int64_t base[2][3], int64_t cm_base[2][3])
{
    unsigned f, c;
    int mant_bits = 60 - fxli_bitlen64(maxmag);
    if (mant_bits > 32)
        mant_bits = 32;
    prog->mant_bits = (int8_t)mant_bits;
    prog->acc_frac = (int8_t)(mant_bits + (FXL_MUL64 ? 30 : -2));
    for (c = 0; c < 3; c++)
        prog->base32[c] = (int32_t)fxli_rshift_round64(base[0][c], 34 - mant_bits);
    if (prog->ngroups == 1 && prog->acc_frac >= 48)
        prog->flags |= FXL_PG_SIMPLE_OUT;
    /* 32-bit accumulators at 2^(mant_bits - 2) keep 4 bits below Q16.16
     * (so truncated products cost under 0.001/255) when every colour value
     * is below 64 */
    if (prog->ngroups == 1 && !st->two_side && mant_bits >= 22)
        prog->flags |= FXL_PG_SIMPLE;
    for (f = 0; f < 2; f++)
        for (c = 0; c < 3; c++) {
            prog->base[f][c] = to_acc(base[f][c], prog->acc_frac);
            prog->cm_base[f][c] = to_acc(cm_base[f][c], prog->acc_frac);
        }
}

/* ---- step 5: each light's colours in that scale --------------------------- */
/* Pass 2: the mantissas of the n lights of pass 1; a light whose every one
 * is zero is dropped (the others move down). Sets prog->nlights. */
static void fold_light_colours(const fxl_state *st, fxl_program *prog,
                               const folded_light *fl, unsigned n)
{
    unsigned i, f, t, c, kept = 0;
    int mant_bits = prog->mant_bits;
    for (i = 0; i < n; i++) {
        fxl_program_light *pl = &prog->light[kept];
        if (kept != i)
            *pl = prog->light[i];
        for (f = 0; f < 2; f++)
            for (t = 0; t < 3; t++) {
                int nonzero = 0;
                for (c = 0; c < 3; c++) {
                    int64_t v = light_product(st, fl[i].src, f, t, c, fl[i].k0, fl[i].spot);
                    int32_t mant = (int32_t)fxli_rshift_round64(v, 32 - mant_bits);
                    pl->col[f][t][c] = mant;
                    nonzero |= mant != 0;
                }
                if (nonzero)
                    pl->flags |= FXL_PL_TERM(f, t);
            }
        if (!(pl->flags & (FXL_PL_TERM(0, 0) | FXL_PL_TERM(0, 1) | FXL_PL_TERM(0, 2) |
                           FXL_PL_TERM(1, 0) | FXL_PL_TERM(1, 1) | FXL_PL_TERM(1, 2))))
            continue;
        if (pl->flags & FXL_PL_POSITIONAL)
            prog->flags |= FXL_PG_NEED_POS;
        kept++;
    }
    prog->nlights = (uint8_t)kept;
}

/* ---- step 5b: the one-sided kernels' per-batch constants ----------------- */
/* Computed once here rather than at every fxl_shade_batch call (the
 * per-pixel renderer makes a call per few pixels):
 * - base32 also takes the ambient term of each kept light whose att*spot is
 *   1 at every vertex (no FXL_PL_ATT, no FXL_PL_SPOT): fxli_mulhi(2^30, col),
 *   which is col >> 2 exactly in both FXL_MUL64 builds (the low half of
 *   2^30 is 0; 2^14 (c_hi 2^16 + c_lo) / 2^16 rounds down to c >> 2), the
 *   term shade_simple() and the kernels would add per vertex. Each term and
 *   base32 are below 2^26 in magnitude (|col| < 2^28, base below 2^28 at
 *   2^mant_bits), so with at most 8 lights the sum, like every partial sum
 *   of the 32-bit accumulators (at most 25 such terms), fits 32 bits and
 *   the order of the additions does not change it.
 * - pow_cut = fxli_pow_zero_cut(shininess[0]): fxli_pow_q30(x, shininess[0])
 *   is 0 for every x <= pow_cut (INT32_MIN for shininess <= 0), so the
 *   kernels skip a specular term there. Front face only: the kernels that
 *   read it are one-sided. */
static void fold_batch_constants(fxl_program *prog)
{
    unsigned i, c;
    for (i = 0; i < prog->nlights; i++) {
        const fxl_program_light *pl = &prog->light[i];
        if ((pl->flags & FXL_PL_TERM(0, 0)) && !(pl->flags & (FXL_PL_ATT | FXL_PL_SPOT)))
            for (c = 0; c < 3; c++)
                prog->base32[c] += pl->col[0][0][c] >> 2;
    }
    prog->pow_cut = fxli_pow_zero_cut(prog->shininess[0]);
}

/* ---- step 6: the shading kernel for what the scene has ------------------- */
/* The most specialised kernel (fxl_program.h) whose conditions the kept
 * lights meet; each gives the general kernel's bits, only faster. */
static unsigned choose_kernel(const fxl_program *prog)
{
    unsigned i, any_pos = 0, any_spec = 0;
    if (!(prog->flags & FXL_PG_SIMPLE))
        return FXL_KERNEL_GENERAL;
    for (i = 0; i < prog->nlights; i++) {
        unsigned fl = prog->light[i].flags;
        if (fl & (FXL_PL_ATT | FXL_PL_SPOT))
            return FXL_KERNEL_ATT_SPOT; /* att*spot varies per vertex */
        if (fl & FXL_PL_POSITIONAL)
            any_pos = 1;
        if (fl & FXL_PL_TERM(0, 2))
            any_spec = 1;
    }
    if (any_pos || (prog->flags & FXL_PG_LOCAL_VIEWER))
        return FXL_KERNEL_POINT;
    return any_spec ? FXL_KERNEL_DIR_SPEC : FXL_KERNEL_DIR;
}

fxl_status fxl_compile(const fxl_state *st, fxl_program *prog)
{
    /* initialised only to silence gcc's -Wmaybe-uninitialized (a false
     * positive with FXL_MAX_LIGHTS=1 FXL_MUL64=0: make variants, all-min) */
    folded_light fl[FXL_MAX_LIGHTS] = {{0, 0, 0}};
    int64_t base[2][3], cm_base[2][3];
    uint64_t maxmag = 0;
    unsigned n;

    if (!st || !prog)
        return FXL_ERR_NULL;
    prog->flags = scene_flags(st);
    fold_scene_colours(st, prog, base, cm_base, &maxmag);
    n = compile_lights(st, prog, fl, &maxmag);
    choose_scale(st, prog, maxmag, base, cm_base);
    fold_light_colours(st, prog, fl, n);
    fold_batch_constants(prog);
    prog->flags |= (uint16_t)(choose_kernel(prog) << FXL_PG_KERNEL_SHIFT);
    /* last: the mark of this build (fxl_program.h) */
    prog->magic = FXL_PROGRAM_MAGIC;
    return FXL_OK;
}

int fxl_program_needs_position(const fxl_program *prog)
{
    return prog && fxli_program_ok(prog) && (prog->flags & FXL_PG_NEED_POS) != 0;
}
