/*
 * fxl_program.h - the bits of a compiled program (shared by compile and
 * shade; not part of the public API).
 */
#ifndef FXL_PROGRAM_H
#define FXL_PROGRAM_H

#include <stdint.h>
#include "fixlight/fxl_light.h"

/* fxl_program.magic, the validity mark fxl_compile writes and fxl_shade,
 * fxl_shade_batch and fxl_raster_draw check once per call: a constant mixed
 * with every build option that changes a program's layout or the meaning
 * of its bits (light slots, FXL_MUL64's accumulator scale, and the options
 * host_sim compile's output also pins: rounding, Newton steps, power table
 * sizes) and with sizeof(fxl_program). The options are packed into disjoint
 * bit fields (FXL_PG_CONFIG is one-to-one on the valid builds) and the
 * multiply by an odd constant is one-to-one modulo 2^32, so two builds that
 * differ in any of them never share a mark. Bump FXL_PG_LAYOUT_VERSION
 * when a field's meaning changes without a size change. The mark is neither
 * 0 nor 0xffffffff (tests/unit/test_state.c): zeroed or erased-flash memory is
 * never taken for a program. */
/* 2: base32 holds the constant ambient terms, pow_cut added (in padding) */
#define FXL_PG_LAYOUT_VERSION 2u
#define FXL_PG_CONFIG                                                          \
    ((uint32_t)(FXL_MAX_LIGHTS - 1) | (uint32_t)FXL_MUL64 << 3 |                \
     (uint32_t)FXL_ROUND << 4 | (uint32_t)(FXL_RSQRT_STEPS - 1) << 5 |         \
     (uint32_t)(FXL_POW_LOG_BITS - 3) << 6 | (uint32_t)(FXL_POW_EXP_BITS - 3) << 9 | \
     (uint32_t)sizeof(fxl_program) << 12 | FXL_PG_LAYOUT_VERSION << 24)
#define FXL_PROGRAM_MAGIC ((uint32_t)0x46584c50u ^ (FXL_PG_CONFIG * 0x9e3779b1u))

/* Invariants of the per-batch fields fxl_compile sets (fold_batch_constants)
 * and the one-sided kernels read instead of computing them per call:
 *   base32[c] = the front scene colour at 2^(mant_bits - 2) plus
 *               col[0][0][c] >> 2 of every kept light without FXL_PL_ATT or
 *               FXL_PL_SPOT (its ambient term, att*spot = 1 everywhere);
 *   pow_cut   = fxli_pow_zero_cut(shininess[0]): x^shininess[0] is 0 for
 *               every x <= pow_cut (INT32_MIN when shininess[0] <= 0). */

/* fxl_program.flags */
#define FXL_PG_TWO_SIDE 0x01u
#define FXL_PG_LOCAL_VIEWER 0x02u
#define FXL_PG_SEPARATE 0x04u
#define FXL_PG_NEED_POS 0x08u
#define FXL_PG_CM 0x10u          /* some term or the emission uses the vertex colour */
#define FXL_PG_CM_EMISSION_F 0x20u /* vertex colour is the front emission */
#define FXL_PG_CM_EMISSION_B 0x40u /* ... the back emission */
#define FXL_PG_CM_ALPHA_F 0x80u  /* vertex alpha is the front lit alpha */
#define FXL_PG_CM_ALPHA_B 0x100u /* ... the back lit alpha */
#define FXL_PG_SIMPLE_OUT 0x200u /* one accumulator group, acc_frac >= 48 */
#define FXL_PG_SIMPLE 0x400u     /* ... and one-sided: shade_simple() */
#define FXL_PG_UNIT_NORMALS 0x800u /* normals used as given (no GL_NORMALIZE) */

/* fxl_program.flags bits 12..14: the shading kernel fxl_compile chose for
 * the scene (src/light/fxl_shade.c), an index rather than a function
 * pointer, so that a program emitted as const data by `host_sim compile`
 * is valid in any firmware. fxl_shade_batch dispatches on it once per
 * call. Every kernel computes exactly what the general one does, with the
 * same roundings in the same order (tests/unit/test_kernels.c): the index
 * only changes the speed. A program of an older build (bits 0) runs the
 * general kernel. */
#define FXL_PG_KERNEL_SHIFT 12
#define FXL_PG_KERNEL_MASK (7u << FXL_PG_KERNEL_SHIFT)
#define FXL_PG_KERNEL(flags) (((unsigned)(flags) & FXL_PG_KERNEL_MASK) >> FXL_PG_KERNEL_SHIFT)
#define FXL_KERNEL_GENERAL 0u  /* any scene */
#define FXL_KERNEL_DIR 1u      /* FXL_PG_SIMPLE, infinite viewer, directional lights, no specular */
#define FXL_KERNEL_DIR_SPEC 2u /* ... with specular */
#define FXL_KERNEL_POINT 3u    /* FXL_PG_SIMPLE, no light with attenuation or spot cone */
#define FXL_KERNEL_ATT_SPOT 4u /* FXL_PG_SIMPLE, some light with attenuation or a spot cone */
#define FXL_KERNEL_COUNT 5u

/* fxl_program_light.flags */
#define FXL_PL_POSITIONAL 0x01u
#define FXL_PL_ATT 0x02u       /* attenuation varies with distance */
#define FXL_PL_SPOT 0x04u      /* cutoff != 180 */
#define FXL_PL_SPOT_POW 0x08u  /* spot exponent != 0 */
#define FXL_PL_HALF_CONST 0x10u /* directional light, infinite viewer */
#define FXL_PL_POS_Q16 0x4000u  /* the light position is on the Q16.16 grid */
/* term t (0 ambient, 1 diffuse, 2 specular) of face f is nonzero */
#define FXL_PL_TERM(f, t) (0x20u << ((f) * 3 + (t)))
#define FXL_PL_ANY_SPEC (FXL_PL_TERM(0, 2) | FXL_PL_TERM(1, 2))
#define FXL_PL_ANY_DIFF_SPEC                                                   \
    (FXL_PL_TERM(0, 1) | FXL_PL_TERM(1, 1) | FXL_PL_ANY_SPEC)

/* accumulators a term may go to (fxl_program.route) */
#define FXL_ACC_PRIMARY 0
#define FXL_ACC_SECONDARY 1
#define FXL_ACC_PRIMARY_VC 2   /* to be multiplied by the vertex colour */
#define FXL_ACC_SECONDARY_VC 3
#define FXL_ACC_COUNT 4

/* The once-per-call check of a program (fxl_shade, fxl_shade_batch,
 * fxl_raster_draw; prog not NULL): this build's mark, and the counts that
 * index arrays, so that even a marked program edited by hand cannot make
 * the shading loops read past light[] or write past the accumulator
 * groups, nor pick a kernel that does not exist. Inline: a few instructions per fxl_shade call. */
static inline int fxli_program_ok(const fxl_program *prog)
{
    return prog->magic == FXL_PROGRAM_MAGIC && prog->nlights <= FXL_MAX_LIGHTS &&
           prog->ngroups >= 1 && prog->ngroups <= FXL_ACC_COUNT &&
           FXL_PG_KERNEL(prog->flags) < FXL_KERNEL_COUNT;
}

#endif
