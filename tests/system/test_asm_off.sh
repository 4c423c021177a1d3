#!/bin/sh
# FXL_ASM 0 (fxl_config.h) takes the inline assembly of
# src/raster/fxl_format_rgb565.c out: built for Cortex-M0+ and Cortex-M4
# at -O2 with r8-r12 reserved (-ffixed-<reg>, as a firmware with a
# platform register builds), the file's code must not name any of them.
# The same build with FXL_ASM 1 must name them (the blocks use r8-r12), or
# the check could not fail. A third build, FXL_ASM 2, must stop with the
# header's #error.
set -u
CC=${ARM_CC:-arm-none-eabi-gcc}
OBJDUMP=${ARM_OBJDUMP:-arm-none-eabi-objdump}
SRC=src/raster/fxl_format_rgb565.c
FIXED="-ffixed-r8 -ffixed-r9 -ffixed-r10 -ffixed-r11 -ffixed-r12"
tmp=${TMPDIR:-/tmp}/fxl_asm_off.$$
mkdir -p "$tmp"
trap 'rm -rf "$tmp"' EXIT
fail=0
# objdump names r10-r12 sl, fp, ip (and r9 sb in some modes)
high_regs() {
    # the instruction text only: not objdump's comments (a padding nop
    # shows as "@ (mov r8, r8)") nor the symbol lines
    "$OBJDUMP" -d "$1" | grep -E '^[[:space:]]*[0-9a-f]+:' | sed 's/@.*//' \
        | grep -E '(^|[^a-z0-9])(r8|r9|r10|r11|r12|sl|fp|ip|sb)([^a-z0-9]|$)' | wc -l
}
for cpu in cortex-m0plus cortex-m4; do
    for asm in 0 1; do
        o=$tmp/$cpu-$asm.o
        if ! "$CC" -std=c99 -Wall -Werror -Wundef -O2 -mcpu=$cpu -mthumb -Iinclude $FIXED \
            -DFXL_ASM=$asm -c "$SRC" -o "$o" 2>"$tmp/err"; then
            echo "FAIL $cpu FXL_ASM=$asm: does not build:"; cat "$tmp/err"; fail=1; continue
        fi
        n=$(high_regs "$o")
        if [ "$asm" = 0 ] && [ "$n" -ne 0 ]; then
            echo "FAIL $cpu FXL_ASM=0: $n instructions name r8-r12 though -ffixed reserves them"; fail=1
        elif [ "$asm" = 1 ] && [ "$n" -eq 0 ]; then
            echo "FAIL $cpu FXL_ASM=1: no instruction names r8-r12: the assembly is gone, the check cannot fail"; fail=1
        else
            echo "ok   $cpu FXL_ASM=$asm: $n instructions name r8-r12"
        fi
    done
done
if "$CC" -std=c99 -O2 -mcpu=cortex-m4 -mthumb -Iinclude -DFXL_ASM=2 -c "$SRC" -o "$tmp/bad.o" 2>"$tmp/err"; then
    echo "FAIL FXL_ASM=2 builds"; fail=1
elif grep -q 'FXL_ASM must be 0 or 1' "$tmp/err"; then
    echo "ok   FXL_ASM=2 stops with the header's #error"
else
    echo "FAIL FXL_ASM=2: not the header's #error:"; cat "$tmp/err"; fail=1
fi
exit $fail
