/*
 * mat4d.c - double-precision 4x4 matrices for host code (mat4d.h).
 */
#include "util/mat4d.h"

#include <string.h>

void mat4d_identity(double m[16])
{
    int i;

    for (i = 0; i < 16; i++)
        m[i] = i % 5 == 0 ? 1.0 : 0.0;
}

void mat4d_mul(const double a[16], const double b[16], double out[16])
{
    double t[16];
    int i, j, k;

    for (i = 0; i < 4; i++)
        for (j = 0; j < 4; j++) {
            double s = 0.0;
            for (k = 0; k < 4; k++)
                s += a[4 * i + k] * b[4 * k + j];
            t[4 * i + j] = s;
        }
    memcpy(out, t, sizeof t);
}

void mat4d_rotation(double m[16], double c, double s, double x, double y,
                    double z)
{
    double k = 1.0 - c;

    mat4d_identity(m);
    m[0] = x * x * k + c;
    m[1] = x * y * k - z * s;
    m[2] = x * z * k + y * s;
    m[4] = y * x * k + z * s;
    m[5] = y * y * k + c;
    m[6] = y * z * k - x * s;
    m[8] = z * x * k - y * s;
    m[9] = z * y * k + x * s;
    m[10] = z * z * k + c;
}
