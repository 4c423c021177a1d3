/*
 * fxl_fixed.h - the Q16.16 number type of fixlight's public API.
 *
 * A fxl_fixed holds value * 65536 in an int32_t: range -32768 .. +32767.99998,
 * step 2^-16 (1.5e-5). Colours, positions, exponents, angles (degrees) and
 * attenuation factors all cross the API in this format.
 */
#ifndef FXL_FIXED_H
#define FXL_FIXED_H

#include <stdint.h>

typedef int32_t fxl_fixed;

#define FXL_ONE ((fxl_fixed)0x00010000)          /* 1.0 */
#define FXL_HALF ((fxl_fixed)0x00008000)         /* 0.5 */
#define FXL_FIXED_MAX ((fxl_fixed)0x7fffffff)    /* +32767.99998 */
#define FXL_FIXED_MIN ((fxl_fixed)(-0x7fffffff - 1)) /* -32768 */

/* An integer n (-32768..32767) as Q16.16. */
#define FXL_INT(n) ((fxl_fixed)((n) * 65536))

/* A compile-time constant such as FXL_C(0.25) as Q16.16, rounded to
 * nearest. For constants only: with a variable argument it would pull
 * floating-point code into firmware. */
#define FXL_C(x) ((fxl_fixed)((x) >= 0 ? (x) * 65536.0 + 0.5 : (x) * 65536.0 - 0.5))

#endif /* FXL_FIXED_H */
