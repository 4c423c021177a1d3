/*
 * fxl_trig.c - cos of a spot cutoff angle, at compile time only.
 */
#include "fxl_internal.h"

/* pi/180 in Q2.40 (19190098069.4) */
#define DEG_TO_RAD_Q40 19190098069ull

int32_t fxli_cos_deg_q30(fxl_fixed deg)
{
    uint64_t x, x2, term;
    int64_t sum;
    int n;

    if (deg <= 0)
        return FXL_Q30_ONE;
    if (deg >= FXL_INT(90))
        return 0;
    /* radians in Q2.30 (deg < 2^23 in Q16, so the product fits 64 bits) */
    x = ((uint64_t)(uint32_t)deg * DEG_TO_RAD_Q40 + ((uint64_t)1 << 25)) >> 26;
    x2 = (x * x) >> 30; /* < 2.47 * 2^30 */
    /* Taylor series: term_{n+1} = -term_n x^2 / ((2n+1)(2n+2)); at x <= pi/2
     * twelve terms leave an error below 2^-40. Terms are kept in Q2.40 so
     * their rounding stays far below the Q2.30 result. */
    term = (uint64_t)1 << 40;
    sum = (int64_t)term;
    for (n = 0; n < 12; n++) {
        /* term * x2 >> 30 without overflowing: split term at bit 30 */
        uint64_t p = (term >> 30) * x2 + (((term & 0x3fffffffu) * x2) >> 30);
        term = p / (uint64_t)((2 * n + 1) * (2 * n + 2));
        sum += (n & 1) ? (int64_t)term : -(int64_t)term;
    }
    sum = fxli_rshift_round64(sum, 10);
    return sum < 0 ? 0 : (int32_t)sum;
}
