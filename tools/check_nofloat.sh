#!/bin/sh
# check_nofloat.sh - proves the library has no floating point in it.
#
# For each target (Cortex-M0+ at -Os as the issue asks, Cortex-M4 and RV32IMAC
# at -O2) every file of src/ is compiled with the cross compiler, then:
#   1. every undefined symbol must be in a short list of integer helpers
#      (64-bit multiply/shift/divide, leading zeros) or memcpy/memset/memmove
#      (GCC emits them for struct copies and clearing loops; every firmware
#      C library has them); anything else, such as __aeabi_f*, __aeabi_d*,
#      __*sf3, __*df3, sqrt, pow, fails;
#   2. no defined or undefined symbol may name a float helper or libm entry;
#   3. the disassembly must hold no FPU instruction (VFP v*.f32/.f64, vmov,
#      vldr; RISC-V f*.s/.d, flw/fsw).
# Exit status 0 only if every target passes. Targets whose compiler is
# missing fail (install gcc-arm-none-eabi / gcc-riscv64-unknown-elf).
# Targets: every core of mk/cross.mk (Cortex-M0+ at -Os and -O2, M4, M4F and
# M7 with -mgeneral-regs-only, RV32IMAC).
#
#   check_nofloat.sh --selftest   proves the check can fail: on every target
#       an object with float code (tools/mcu/nofloat_selftest/float_code.c;
#       hard-float targets without -mgeneral-regs-only, so it has VFP code)
#       must be reported FAIL, and an integer-only one ok.
set -u
cd "$(dirname "$0")/.." || exit 2
out=${BUILD:-build}/nofloat
rc=0
ALLOWED='^(memcpy|memset|memmove|__gnu_thumb1_case_uqi|__gnu_thumb1_case_sqi|__gnu_thumb1_case_uhi|__gnu_thumb1_case_shi|__aeabi_lmul|__aeabi_llsl|__aeabi_llsr|__aeabi_lasr|__aeabi_uldivmod|__aeabi_ldivmod|__aeabi_uidiv|__aeabi_idiv|__aeabi_uidivmod|__aeabi_idivmod|__clzsi2|__clzdi2|__muldi3|__ashldi3|__ashrdi3|__lshrdi3|__divdi3|__udivdi3|__moddi3|__umoddi3|fxli?_.*)$'
FLOATSYM='(__aeabi_[fd]|__aeabi_[iul]+2[fd]|__(add|sub|mul|div|neg|cmp|eq|ne|lt|le|gt|ge|unord)[sdt]f[23]|__float|__fix|__extend|__trunc|^(sqrt|pow|exp|exp2|log|log2|sin|cos|tan|atan2?|fabs|floor|ceil|fmod|round|ldexp|frexp)[fl]?$|__ieee754_)'
FPUINSN='	(v[a-z0-9]+\.(f16|f32|f64)|vmov|vldr|vstr|vpush|vpop|vmrs|vmsr)|	(f[a-z]+\.(s|d|h)|flw|fld|fsw|fsd|fmv\.[a-z.]+|fcvt\.[a-z.]+)[ 	]'

SRCS=${NOFLOAT_SRCS:-src/*/*.c}
check() { # name prefix flags...
    name=$1; prefix=$2; shift 2
    dir=$out/$name
    rm -rf "$dir"; mkdir -p "$dir"
    if ! command -v "${prefix}gcc" >/dev/null 2>&1; then
        echo "FAIL $name: ${prefix}gcc not found"; rc=1; return
    fi
    for f in $SRCS; do
        o=$dir/$(basename "$f" .c).o
        "${prefix}gcc" "$@" -std=c99 -pedantic -Wall -Wextra -Werror -Wundef -ffreestanding -Iinclude -c "$f" -o "$o" || { echo "FAIL $name: $f does not build"; rc=1; return; }
    done
    und=$("${prefix}nm" -u "$dir"/*.o | awk 'NF>=2 {print $NF}' | sort -u | grep -vE "$ALLOWED" | tr '\n' ' ')
    fsym=$("${prefix}nm" "$dir"/*.o | awk 'NF>=2 {print $NF}' | sort -u | grep -E "$FLOATSYM" | tr '\n' ' ')
    fpu=$("${prefix}objdump" -d "$dir"/*.o | grep -cE "$FPUINSN")
    helpers=$("${prefix}nm" -u "$dir"/*.o | awk 'NF>=2 {print $NF}' | sort -u | grep -vE '^fxli?_' | tr '\n' ' ')
    if [ -n "$und" ] || [ -n "$fsym" ] || [ "$fpu" != 0 ]; then
        echo "FAIL $name: unexpected symbols [$und] float symbols [$fsym] FPU instructions $fpu"
        rc=1
    else
        echo "ok   $name: no float symbol, no libm, no FPU instruction (integer helpers used: ${helpers:-none})"
    fi
}

GRO=-mgeneral-regs-only
targets() {
    check cortex-m0plus-Os arm-none-eabi- -mcpu=cortex-m0plus -mthumb -mfloat-abi=soft -Os
    check cortex-m0plus-O2 arm-none-eabi- -mcpu=cortex-m0plus -mthumb -mfloat-abi=soft -O2
    check cortex-m4-O2 arm-none-eabi- -mcpu=cortex-m4 -mthumb -mfloat-abi=soft -O2
    check cortex-m4f-O2 arm-none-eabi- -mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16 $GRO -O2
    check cortex-m7-O2 arm-none-eabi- -mcpu=cortex-m7 -mthumb -mfloat-abi=hard -mfpu=fpv5-d16 $GRO -O2
    check rv32imac-O2 riscv64-unknown-elf- -march=rv32imac -mabi=ilp32 -O2
}

if [ "${1:-}" = --selftest ]; then
    st=tools/mcu/nofloat_selftest
    out=${BUILD:-build}/nofloat-selftest/float SRCS=$st/float_code.c GRO=
    res=$(targets 2>&1); good=$(echo "$res" | grep -c '^ok ')
    fails=$(echo "$res" | grep -c '^FAIL .*unexpected symbols')
    echo "$res" | sed 's/^/  float code: /'
    out=${BUILD:-build}/nofloat-selftest/int SRCS=$st/int_code.c GRO=-mgeneral-regs-only rc=0
    targets > /dev/null 2>&1; irc=$rc
    if [ "$good" = 0 ] && [ "$fails" = 6 ] && [ "$irc" = 0 ]; then
        echo "ok   check_nofloat self-test: float code FAILS on all 6 targets, integer code passes"; exit 0
    fi
    echo "FAIL check_nofloat self-test: float code passed on $good targets (failed on $fails of 6), integer code rc=$irc"; exit 1
fi
targets
exit $rc
