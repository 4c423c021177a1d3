/*
 * fxl_pow.c - x^s for x in [0, 1] (Q2.30) and s in [0, 128] (Q16.16).
 *
 * x^s = 2^(s * log2 x). The log is taken as log2 x = -k + log2 m with
 * m = x * 2^k in (0.5, 1], and log2 m = -(1 - m) * H(1 - m): H varies only
 * from 1.44 to 2, so a short table of it gives a *relative* error in the log,
 * and x near 1 (where x^128 is steep) keeps full precision. 2^-g for the
 * fractional part g of the exponent comes from a second table. Both tables
 * are exponent-independent flash constants (fxl_tables.c): no set-up and no
 * RAM per exponent, and every real exponent is served, 0.5 and 0.15 too.
 * Error (tools/power_error): below 0.02/255 everywhere for the default sizes.
 */
#include "fxl_pow_inline.h"

int32_t fxli_pow_q30(int32_t x, fxl_fixed s)
{
    if (s <= 0)
        return FXL_Q30_ONE; /* x^0 = 1, also 0^0 */
    return fxli_pow_pos_inline(x, s);
}
