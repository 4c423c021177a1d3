/**
 * @file fxl_light_private.h
 * @brief The layout of a compiled lighting program (private).
 *
 * Included by fxl_light.h so that sizeof(fxl_program) is known to the
 * firmware (static allocation, const programs in flash from `host_sim
 * compile`); nothing outside the library reads these fields, and they
 * change between versions. The meaning of the flag bits is in
 * src/light/fxl_program.h.
 */
#ifndef FXL_LIGHT_PRIVATE_H
#define FXL_LIGHT_PRIVATE_H

#include <stdint.h>
#include "fxl_config.h"
#include "fxl_fixed.h"

/** One light of a compiled program. Internal layout, subject to change:
 * read nothing from it. Its size is part of sizeof(fxl_program); README
 * ("Memory") gives it per target. */
typedef struct {
    uint16_t flags;        /**< path bits: which terms and steps this light needs */
    int32_t dir[3];        /**< unit direction to a directional light, Q2.30 */
    int64_t pos[3];        /**< position of a positional light, Q32.32 */
    int32_t half[3];       /**< constant unit half vector, Q2.30 */
    int32_t spot_dir[3];   /**< unit spot direction, Q2.30 */
    int32_t spot_cos;      /**< cos(cutoff), Q2.30 */
    fxl_fixed spot_exp;    /**< Q16.16 */
    int32_t att_m[3];      /**< attenuation k0 k1 k2 as mantissas in [2^29, 2^30), or 0 */
    int8_t att_e[3];       /**< their exponents: k = att_m * 2^att_e */
    int32_t col[2][3][3];  /**< [face][ambient,diffuse,specular][r,g,b]:
                              colour products in the program's mantissa
                              scale (2^-mant_bits), |col| < 2^28 */
} fxl_program_light;

/** A compiled lighting program: what fxl_shade() reads (144 B plus 160 B
 * a light slot: 1424 B with 8 slots, on the host and on Cortex-M alike).
 * Made by fxl_compile(); may be copied, or emitted as a `const` table into
 * flash. Internal layout, subject to change: read nothing from it.
 * Its first word is a validity mark that fxl_shade(), fxl_shade_batch()
 * and fxl_raster_draw() check (#FXL_ERR_PROGRAM): it depends on this
 * build's options, so a program compiled by a differently configured
 * library, or memory that was never compiled into, is refused. It is a
 * mark, not a checksum: a program edited after fxl_compile() keeps it. */
typedef struct {
    uint32_t magic;          /**< validity mark: a constant mixed with the build options and layout */
    uint16_t flags;          /**< scene-wide path bits */
    uint8_t nlights;         /**< lights kept (those that can contribute), in light[0..nlights-1] */
    uint8_t ngroups;         /**< accumulator groups a vertex needs (1..4) */
    int8_t acc_frac;         /**< fraction bits of the 64-bit accumulators */
    int8_t mant_bits;        /**< fraction bits of the colour mantissas */
    uint8_t route[2][3];     /**< per face and term: which accumulator */
    fxl_fixed shininess[2];  /**< Q16.16 per face */
    fxl_fixed alpha[2];      /**< lit alpha per face, Q16.16 in [0, 1] */
    int64_t base[2][3];      /**< e_cm + a_cm*a_cs per face, accumulator scale */
    int32_t base32[3];       /**< the front one at 2^(mant_bits - 2) plus the
                                ambient terms of the lights without
                                attenuation or spot cone, for the 32-bit
                                accumulators of one-sided scenes */
    int32_t pow_cut;         /**< x^shininess[0] is 0 for x at or below it (Q2.30) */
    int64_t cm_base[2][3];   /**< a_cs when the vertex colour is the ambient */
    fxl_program_light light[FXL_MAX_LIGHTS]; /**< the kept lights */
} fxl_program;

#endif /* FXL_LIGHT_PRIVATE_H */
