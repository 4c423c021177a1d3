/* Integer-only code the no-float check must pass (64-bit products allowed). */
#include <stdint.h>
int32_t int_code(int32_t a, int32_t b);
int32_t int_code(int32_t a, int32_t b)
{
    return (int32_t)(((int64_t)a * b) >> 16);
}
