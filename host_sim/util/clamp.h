/*
 * clamp.h - a colour channel clamped to [0, 1] as OpenGL clamps the lit
 * colour (the float reference, the OSMesa oracles). Header only.
 */
#ifndef HOST_UTIL_CLAMP_H
#define HOST_UTIL_CLAMP_H

/* x limited to [0, 1]; NaN gives 0 (the comparison x >= 0 is false), so a
 * NaN never reaches a colour unnoticed as a NaN pixel. */
static inline double clamp01(double x)
{
    return x > 1.0 ? 1.0 : x >= 0.0 ? x : 0.0;
}

#endif
