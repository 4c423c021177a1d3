/**
 * @file fxl_fixed.h
 * @brief The Q16.16 number type of fixlight's public API.
 *
 * A fxl_fixed holds value * 65536 in an int32_t: range -32768 .. +32767.99998,
 * step 2^-16 (1.5e-5). Colours, positions, exponents, angles (degrees) and
 * attenuation factors all cross the API in this format.
 *
 * Conversions: `FXL_INT(3)` for an integer, `FXL_C(0.25)` for a constant,
 * `(fxl_fixed)(num * 65536 / den)` (in 64 bits) for a run-time ratio. Back to
 * a real number on a host: `v / 65536.0`.
 */
#ifndef FXL_FIXED_H
#define FXL_FIXED_H

#include <stdint.h>

/** A Q16.16 fixed-point number: the int32_t value v stands for v / 65536.
 *  Range -32768 (#FXL_FIXED_MIN) .. +32767.99998 (#FXL_FIXED_MAX), step
 *  2^-16. */
typedef int32_t fxl_fixed;

#define FXL_ONE ((fxl_fixed)0x00010000)          /**< 1.0 in Q16.16 (65536). */
#define FXL_HALF ((fxl_fixed)0x00008000)         /**< 0.5 in Q16.16 (32768). */
#define FXL_FIXED_MAX ((fxl_fixed)0x7fffffff)    /**< Largest Q16.16 value, +32767.99998. */
#define FXL_FIXED_MIN ((fxl_fixed)(-0x7fffffff - 1)) /**< Smallest Q16.16 value, -32768. */

/** An integer as Q16.16.
 *  @param n an integer constant or expression, -32768..32767 (outside that
 *           range the product overflows int: undefined, no saturation)
 *  @return n * 65536 as a fxl_fixed */
#define FXL_INT(n) ((fxl_fixed)((n) * 65536))

/** A compile-time constant such as FXL_C(0.25) as Q16.16, rounded to
 * nearest (half away from zero). For constants only: with a variable
 * argument it would pull floating-point code into firmware.
 * @param x a real constant, -32768 <= x < 32768 (not saturated: a value
 *          outside the range is undefined behaviour of the conversion)
 * @return x * 65536 rounded to nearest, as a fxl_fixed */
#define FXL_C(x) ((fxl_fixed)((x) >= 0 ? (x) * 65536.0 + 0.5 : (x) * 65536.0 - 0.5))

#endif /* FXL_FIXED_H */
