/*
 * mat4d.h - double-precision 4x4 matrices for host code (scene set-up,
 * the OSMesa oracle): row-major, m[4 * row + col], column vectors (out =
 * M v), as GL's matrices transposed. The library's own matrices are
 * Q16.16 (fxl_raster.h); these only build them.
 */
#ifndef MAT4D_H
#define MAT4D_H

void mat4d_identity(double m[16]);

/* out = a b; out may be a or b */
void mat4d_mul(const double a[16], const double b[16], double out[16]);

/* glRotate's matrix about the unit axis (x, y, z) for an angle of cosine c
 * and sine s */
void mat4d_rotation(double m[16], double c, double s, double x, double y,
                    double z);

#endif
