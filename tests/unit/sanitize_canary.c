/*
 * sanitize_canary.c - proves a sanitized build really traps: each mode does
 * one kind of undefined behaviour the sanitizers must stop (make sanitize
 * runs every mode and fails unless each dies with a sanitizer report).
 *
 *     sanitize_canary overflow   signed int32 overflow (a Q16.16 product
 *                                done in 32 bits)
 *     sanitize_canary shift      left shift of a negative value (C99 UB;
 *                                UBSan's shift-base check)
 *     sanitize_canary index      read past the end of the library's
 *                                power table fxli_log_table
 *     sanitize_canary none       no UB: must exit 0
 * The operands come from the command line so nothing is folded away.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "common/fxl_internal.h"

int main(int argc, char **argv)
{
    volatile int32_t k = argc > 2 ? (int32_t)atol(argv[2]) : 1;
    const char *mode = argc > 1 ? argv[1] : "none";
    int32_t r = 0;

    if (strcmp(mode, "overflow") == 0) {
        int32_t a = FXL_INT(300) * k; /* 300 * 300 * 65536 > 2^31 */
        r = a * 300;
    } else if (strcmp(mode, "shift") == 0) {
        int32_t neg = -k;
        r = neg << 4;
    } else if (strcmp(mode, "index") == 0) {
        /* one past the end, whatever size the table has */
        r = (int32_t)fxli_log_table[sizeof fxli_log_table / sizeof fxli_log_table[0] - 1 + (size_t)k];
    } else if (strcmp(mode, "none") != 0) {
        fprintf(stderr, "usage: sanitize_canary overflow|shift|index|none\n");
        return 2;
    }
    printf("sanitize_canary %s: %ld (not trapped)\n", mode, (long)r);
    return 0;
}
