#!/bin/sh
# tests/cli/test_compile.sh - `host_sim compile --mul64 0|1` and `--mcu CORE`:
# one host_sim makes the const program of either FXL_MUL64 setting, exactly
# as a host_sim built with that setting does.
#   - every scenes/*.scene and tests/data/eval/*.scene: `compile --state --mul64 0`
#     equals build/host-mul32/host_sim's plain output (a library built with
#     -DFXL_MUL64=0), and that host_sim's `--mul64 1` equals the default
#     host_sim's plain output (all but the first line, which names the
#     command)
#   - `--mcu cortex-m0plus` output builds for Cortex-M0+ with
#     arm-none-eabi-gcc -Werror (the plain output stops there with #error),
#     `--mcu cortex-m4` for Cortex-M4
# The shading of these programs on the cores is tests/system/test_mcu.sh (the
# self-test's const programs come from `compile --mul64 N`: mk/mcu.mk).
LC_ALL=C
export LC_ALL
B=${FXL_BUILD:-build}
HS=${HOST_SIM:-$B/host_sim}
HS32=${HOST_SIM_MUL32:-$B/host-mul32/host_sim}
for p in "$HS" "$HS32"; do
    [ -x "$p" ] || { echo "FAIL $p is not built"; exit 1; }
done
T=$(mktemp -d "${TMPDIR:-/tmp}/test_compile.XXXXXX") || exit 1
trap 'rm -rf "$T"' EXIT INT TERM
checks=0
fails=0
ok() { checks=$((checks + 1)); echo "ok   $*"; }
bad() { checks=$((checks + 1)); fails=$((fails + 1)); echo "FAIL $*"; }

# body FILE: all but the first line
body() { tail -n +2 "$1"; }

# same FILE_A FILE_B: the same but for the first line, and not empty
same() { [ -s "$1" ] && [ -s "$2" ] && [ "$(body "$1")" = "$(body "$2")" ]; }
n=0 diff0="" diff1=""
for s in scenes/*.scene tests/data/eval/*.scene; do
    n=$((n + 1))
    rm -f "$T/a0.c" "$T/b0.c" "$T/a1.c" "$T/b1.c"
    "$HS" compile "$s" --state --mul64 0 -o "$T/a0.c" 2>"$T/err0"
    "$HS32" compile "$s" --state -o "$T/b0.c" 2>>"$T/err0"
    same "$T/a0.c" "$T/b0.c" || diff0="$diff0 $s $(head -n 1 "$T/err0")"
    "$HS32" compile "$s" --state --mul64 1 -o "$T/a1.c" 2>"$T/err1"
    "$HS" compile "$s" --state -o "$T/b1.c" 2>>"$T/err1"
    same "$T/a1.c" "$T/b1.c" || diff1="$diff1 $s $(head -n 1 "$T/err1")"
done
if [ -z "$diff0" ]; then
    ok "compile --mul64 0 = a host_sim built with FXL_MUL64=0, $n scenes"
else
    bad "compile --mul64 0 differs from host-mul32/host_sim:$diff0"
fi
if [ -z "$diff1" ]; then
    ok "compile --mul64 1 (from the FXL_MUL64=0 host_sim) = the default host_sim, $n scenes"
else
    bad "compile --mul64 1 differs from the default host_sim:$diff1"
fi
# --mcu is --mul64 of the core's default
"$HS" compile scenes/shiny_torus.scene --mcu cortex-m0plus -o "$T/m0.c" 2>/dev/null
"$HS" compile scenes/shiny_torus.scene --mul64 0 -o "$T/m0b.c" 2>/dev/null
"$HS" compile scenes/shiny_torus.scene --mcu cortex-m4 -o "$T/m4.c" 2>/dev/null
"$HS" compile scenes/shiny_torus.scene --mul64 1 -o "$T/m4b.c" 2>/dev/null
if [ -s "$T/m0.c" ] && [ "$(body "$T/m0.c")" = "$(body "$T/m0b.c")" ] &&
    [ -s "$T/m4.c" ] && [ "$(body "$T/m4.c")" = "$(body "$T/m4b.c")" ] &&
    [ "$(body "$T/m0.c")" != "$(body "$T/m4.c")" ]; then
    ok "--mcu cortex-m0plus = --mul64 0, --mcu cortex-m4 = --mul64 1 (and they differ)"
else
    bad "--mcu does not map to --mul64 as fxl_config.h's defaults"
fi

# the files build for the cores they were made for
XCC=arm-none-eabi-gcc
XFLAGS="-mthumb -mfloat-abi=soft -std=c99 -pedantic -Wall -Wextra -Werror -Iinclude"
if command -v $XCC >/dev/null 2>&1; then
    if $XCC -mcpu=cortex-m0plus $XFLAGS -c "$T/m0.c" -o "$T/m0.o" 2>"$T/err"; then
        ok "--mcu cortex-m0plus output builds for Cortex-M0+"
    else
        bad "--mcu cortex-m0plus output for Cortex-M0+: $(head -n 3 "$T/err")"
    fi
    if $XCC -mcpu=cortex-m4 $XFLAGS -c "$T/m4.c" -o "$T/m4.o" 2>"$T/err"; then
        ok "--mcu cortex-m4 output builds for Cortex-M4"
    else
        bad "--mcu cortex-m4 output for Cortex-M4: $(head -n 3 "$T/err")"
    fi
    # the check is real: the other setting's file stops the build
    if $XCC -mcpu=cortex-m0plus $XFLAGS -c "$T/m4.c" -o "$T/x.o" 2>"$T/err"; then
        bad "a FXL_MUL64=1 program built for Cortex-M0+ without #error"
    elif grep -q 'regenerate (host_sim compile --mcu CORE or --mul64 0|1)' "$T/err"; then
        ok "a FXL_MUL64=1 program for Cortex-M0+ stops with #error naming --mcu/--mul64"
    else
        bad "a FXL_MUL64=1 program for Cortex-M0+: $(head -n 3 "$T/err")"
    fi
else
    bad "$XCC not found (tools/install-deps.sh installs it)"
fi

echo "$checks checks, $fails failed"
[ "$fails" -eq 0 ]
