/*
 * test_rng.h - the pseudo-random generators the unit tests draw their
 * cases from, one copy of each. They are not merged into one: each test
 * keeps the generator and seeds it was written (and its breaks were
 * checked) with, so its cases are the same ones, and so are the outcome
 * counts some tests require of them (test_setup's plane outcomes,
 * test_raster's span walks, test_plane's switched walks, test_kernels'
 * scenes reaching the kernel). A generator steps the state it is given
 * and returns the new state; the users take the bits they need.
 */
#ifndef TEST_RNG_H
#define TEST_RNG_H

#include <stdint.h>

/* xorshift64 (Marsaglia 2003, shifts 13, 7, 17), state nonzero: period
 * 2^64 - 1. test_div (bits 16..47), test_fixed, test_mat, test_xform. */
static inline uint64_t rng_xs64(uint64_t *s)
{
    *s ^= *s << 13;
    *s ^= *s >> 7;
    *s ^= *s << 17;
    return *s;
}

/* xorshift32 (Marsaglia 2003, shifts 13, 17, 5), state nonzero: period
 * 2^32 - 1. test_lit, test_state, test_put_n. */
static inline uint32_t rng_xs32(uint32_t *s)
{
    *s ^= *s << 13;
    *s ^= *s >> 17;
    *s ^= *s << 5;
    return *s;
}

/* The LCG modulo 2^32 of Numerical Recipes (a = 1664525, c = 1013904223).
 * Its low bits have short periods (bit k: 2^(k+1)): test_kernels,
 * test_plane and test_setup take the top 24 (>> 8), test_raster's
 * quotient tests fold the top into the bottom (v ^ v >> 15). */
static inline uint32_t rng_lcg(uint32_t *s)
{
    *s = *s * 1664525u + 1013904223u;
    return *s;
}

/* The LCG modulo 2^64 of Knuth's MMIX (a = 6364136223846793005, c =
 * 1442695040888963407): test_raster's outcode test (bits 8 up). */
static inline uint64_t rng_lcg64(uint64_t *s)
{
    *s = *s * 6364136223846793005u + 1442695040888963407u;
    return *s;
}

/* The LCG modulo 2^32 of the C standard's example rand() (a = 1103515245,
 * c = 12345): test_raster's span walk (bits 8 up). */
static inline uint32_t rng_ansi(uint32_t *s)
{
    *s = *s * 1103515245u + 12345u;
    return *s;
}

#endif
