/*
 * fxl_config.h - build-time options of fixlight.
 *
 * Every option has a default here and can be overridden with -D on the
 * compiler command line (e.g. -DFXL_MAX_LIGHTS=4). Every option is always
 * defined, so the library builds cleanly with -Wundef.
 */
#ifndef FXL_CONFIG_H
#define FXL_CONFIG_H

/* Number of light slots in a state and in a compiled program (1..8).
 * Each slot of a compiled program costs about 90 bytes of RAM. */
#ifndef FXL_MAX_LIGHTS
#define FXL_MAX_LIGHTS 8
#endif

/* log2 of the interval count of the log2 correction table used by the power
 * function x^s (table of 2^N + 1 entries, 4 bytes each, in flash).
 * Range 3..10. */
#ifndef FXL_POW_LOG_BITS
#define FXL_POW_LOG_BITS 5
#endif

/* log2 of the interval count of the exp2 table (2^N + 1 entries of 4 bytes,
 * in flash). Range 3..10. */
#ifndef FXL_POW_EXP_BITS
#define FXL_POW_EXP_BITS 6
#endif

/* Newton steps after the table guess of the reciprocal square root
 * (normalising normals, light and half vectors). 1 gives ~2^-22 relative
 * error (well below one 8-bit step even at shininess 128), 2 gives ~2^-29.
 * Range 1..2. */
#ifndef FXL_RSQRT_STEPS
#define FXL_RSQRT_STEPS 1
#endif

/* 1: the final Q16.16 colours and the internal narrowing shifts round to
 * nearest. 0: they truncate (a few instructions less, a bias of up to one
 * Q16.16 step per narrowing). */
#ifndef FXL_ROUND
#define FXL_ROUND 1
#endif

/* 1: products of two 32-bit values are taken in 64 bits (one instruction on
 * Cortex-M3/M4/M7 and RV32IM, where 64-bit accumulation is free too).
 * 0: they are composed of 16x16-bit multiplies, which is several times
 * faster where a 64-bit product is a library call (Cortex-M0/M0+, armv6-m),
 * at a cost of about 2^-29 in each product. Default: 0 on armv6-m, else 1.
 * Results differ in the last bits between the two settings (each stays
 * within the accuracy budget): compare targets with a host build of the
 * same setting. */
#ifndef FXL_MUL64
#if defined(__ARM_ARCH_6M__) || defined(__ARM_ARCH_8M_BASE__)
#define FXL_MUL64 0
#else
#define FXL_MUL64 1
#endif
#endif

#if FXL_MAX_LIGHTS < 1 || FXL_MAX_LIGHTS > 8
#error "FXL_MAX_LIGHTS must be in 1..8"
#endif
#if FXL_POW_LOG_BITS < 3 || FXL_POW_LOG_BITS > 10
#error "FXL_POW_LOG_BITS must be in 3..10"
#endif
#if FXL_POW_EXP_BITS < 3 || FXL_POW_EXP_BITS > 10
#error "FXL_POW_EXP_BITS must be in 3..10"
#endif
#if FXL_RSQRT_STEPS < 1 || FXL_RSQRT_STEPS > 2
#error "FXL_RSQRT_STEPS must be 1 or 2"
#endif
#if FXL_MUL64 != 0 && FXL_MUL64 != 1
#error "FXL_MUL64 must be 0 or 1"
#endif
#if FXL_ROUND != 0 && FXL_ROUND != 1
#error "FXL_ROUND must be 0 or 1"
#endif

#endif /* FXL_CONFIG_H */
