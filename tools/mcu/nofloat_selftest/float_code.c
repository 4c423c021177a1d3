/* Float code the no-float check must catch (tools/check_nofloat.sh --selftest):
 * float/double arithmetic, conversions and libm calls. */
/* declared here: the check compiles freestanding (no libc headers on RV32) */
float powf(float, float);
float sqrtf(float);
#include <stdint.h>
int32_t float_code(int32_t a, int32_t b);
int32_t float_code(int32_t a, int32_t b)
{
    float x = (float)a / 65536.0f, y = (float)b / 65536.0f;
    double d = (double)x * y + 0.5;
    return (int32_t)(powf(x, y) * 65536.0f + sqrtf(y) + (float)d);
}
