#!/bin/sh
# tools/variants.sh - builds and tests every configuration variant of
# include/fixlight/fxl_config.h (make variants).
#
# The options are read from the header at run time: every `#ifndef FXL_X`
# block is an option; its range comes from the header's own checks
# (`#if FXL_X < a || FXL_X > b` -> a..b, `#if FXL_X != 0 && FXL_X != 1` ->
# 0, 1; only the values the header then accepts, e.g. powers of two); its
# default is what the preprocessor gives on this host. An option
# without a recognisable range check is listed as "not varied" (and the run
# fails, so a new option is never silently untested).
#
# Variants: the default; every option at every other value of its range
# with the rest at their defaults; every two-valued option's non-default
# value crossed with the extremes of every wider option (except the
# target-only options, TARGET_ONLY below); "all-min" and
# "all-max" (every option at its minimum / maximum). Each builds into build/variant-NAME/ with
# CFLAGS="-Wundef -Werror -DFXL_X=v ..." (the library is always built with
# -Wundef -Werror too) and runs:
#   unit     build/.../test_fixed, test_state, test_fuzz_light, test_fuzz_parse;
#            also test_raster and test_plane where the variant sets an
#            FXL_RASTER_ option or FXL_MUL64 (the renderer reads those)
#   eval     tests/cli/test_eval.sh; with FXL_MAX_LIGHTS < 8 a check may fail
#            only with host_sim's "light N is used, but the library was built
#            with FXL_MAX_LIGHTS=..." message (counted as "skipped")
#   accuracy build/.../test_accuracy (lights beyond FXL_MAX_LIGHTS disabled
#            for library and reference alike); the worst category's max
#            error is recorded. A variant is REQUIRED to pass the budget when
#            both power tables are at least the default size
#            (FXL_POW_LOG_BITS >= 5 and FXL_POW_EXP_BITS >= 6); smaller
#            tables are measured and reported, not failed.
# Results: build/variants.md (a markdown table) and stdout. Exit status 1
# when a variant fails to build, fails a unit or eval check, or a required
# variant is over budget.
#
# Usage: sh tools/variants.sh [-j JOBS] [NAME-FILTER]
set -u
LC_ALL=C
export LC_ALL
cd "$(dirname "$0")/.." || exit 2
HDR=include/fixlight/fxl_config.h
JOBS=${VARIANT_JOBS:-$(nproc 2>/dev/null || echo 2)}
# Variants build at -O1, except default, all-min and all-max (-O2, where
# -Wmaybe-uninitialized once broke all-min): the build is nearly all of a
# variant's time, and -O1 takes about 40 % less of it than -O2 (one
# variant, 27 s -> 16 s); the default configuration is also tested at -O2
# by `make test` and at -O0, -O2 and -Os by `make determinism`.
VARIANT_OPT=${VARIANT_OPT:--O1}
export VARIANT_OPT
CC=${CC:-cc}
MAKE=${MAKE:-make}
filter=""
if [ "${1:-}" = "-j" ]; then JOBS=$2; shift 2; fi
[ $# -gt 0 ] && filter=$1

# ---- one variant (run in parallel by the loop at the end) -------------------
if [ "${1:-}" = "--one" ]; then
    name=$2; defs=$3
    out=build/variant-$name
    mkdir -p "$out"
    log=$out/log.txt
    res=$out/result.txt
    : >"$log"
    light_n=$(printf '%s' "$defs" | sed -n 's/.*-DFXL_MAX_LIGHTS=\([0-9]*\).*/\1/p')
    [ -n "$light_n" ] || light_n=$(printf '#include "fixlight/fxl_config.h"\nFXL_MAX_LIGHTS\n' | $CC -E -P -Iinclude - | tail -n 1)
    flags="-Wundef -Werror $defs"
    t0=$(date +%s)
    # the renderer's own tests where an option reaches it (the raster
    # options, FXL_MUL64's products, the all-min/all-max variants)
    rtests=""
    case "$defs" in *FXL_RASTER_*|*FXL_MUL64*) rtests="test_raster test_plane" ;; esac
    rtargets=""
    for t in $rtests; do rtargets="$rtargets $out/$t"; done
    # host_sim and the tests only (`all` would add the OSMesa tools)
    opt=$VARIANT_OPT
    case $name in default|all-min|all-max) opt=-O2 ;; esac
    if ! $MAKE -s BUILD="$out" OPT="$opt" CFLAGS="$flags" "$out/host_sim" "$out/test_fixed" "$out/test_state" \
        "$out/test_fuzz_light" "$out/test_fuzz_parse" "$out/test_accuracy" $rtargets >>"$log" 2>&1; then
        echo "$name|$defs|BUILD FAILED|-|-|-|-|FAIL" >"$res"
        exit 0
    fi
    unit=ok
    crashed=no
    for t in test_fixed test_state test_fuzz_light test_fuzz_parse $rtests; do
        "$out/$t" >>"$log" 2>&1
        trc=$?
        if [ "$trc" -ne 0 ]; then unit="FAIL ($t)"; fi
        # a signal (abort of a fuzz check, a crash) is never a precision matter
        if [ "$trc" -ge 128 ] || { [ "$trc" -ne 0 ] && [ "${t#test_fuzz}" != "$t" ]; }; then
            crashed=yes
        fi
    done
    HOST_SIM=$out/host_sim sh tests/cli/test_eval.sh >"$out/eval.txt" 2>&1
    total=$(grep -c '^\(ok\|FAIL\) ' "$out/eval.txt")
    nfail=$(grep -c '^FAIL ' "$out/eval.txt")
    nskip=$(grep '^FAIL ' "$out/eval.txt" | grep -c "but the library was built with FXL_MAX_LIGHTS=$light_n")
    if [ "$light_n" -ge 8 ]; then nskip=0; fi
    if [ "$nfail" -eq "$nskip" ] && [ "$total" -gt 0 ]; then
        eval_r="ok $((total - nfail))/$total"
        [ "$nskip" -gt 0 ] && eval_r="$eval_r ($nskip skipped: light > $((light_n - 1)))"
    else
        eval_r="FAIL $((nfail - nskip))/$total"
    fi
    "$out/test_accuracy" >"$out/accuracy.txt" 2>&1
    acc_rc=$?
    worst=$(awk '$NF == "ok" || $NF == "BUDGET" { if ($4 + 0 > m) { m = $4 + 0; c = $1 } }
                 END { printf "%.4f (%s)", m, c }' "$out/accuracy.txt")
    over=$(awk '$NF == "BUDGET" && $(NF-1) == "OVER" && $1 != "test_accuracy:" { printf "%s%s", s, $1; s = "," }' "$out/accuracy.txt")
    log_bits=$(printf '#include "fixlight/fxl_config.h"\nFXL_POW_LOG_BITS FXL_POW_EXP_BITS\n' | $CC -E -P -Iinclude $defs - | tail -n 1)
    set -- $log_bits
    required=no
    [ "$1" -ge 5 ] && [ "$2" -ge 6 ] && required=yes
    if [ "$acc_rc" -eq 0 ]; then acc="within budget"; else acc="over budget: $over"; fi
    # Required variants pass everything. Variants with smaller tables may
    # miss precision checks (the unit tests' error bounds, the eval files'
    # 1e-4 tolerance, the budget): recorded, not failed; a crash or a fuzz
    # check failure still fails them.
    verdict=ok
    precision=no
    case "$unit" in ok) ;; *) precision=yes ;; esac
    case "$eval_r" in ok*) ;; *) precision=yes ;; esac
    [ "$acc_rc" -ne 0 ] && precision=yes
    if [ "$precision" = yes ]; then
        if [ "$required" = yes ]; then verdict=FAIL; else verdict="ok (below budget/precision, recorded)"; fi
    fi
    [ "$crashed" = yes ] && verdict=FAIL
    t1=$(date +%s)
    echo "$name|$defs|$unit|$eval_r|$worst|$acc|$required|$verdict|$((t1 - t0)) s" >"$res"
    exit 0
fi

# ---- the options of the header -----------------------------------------------
opts=$(sed -n 's/^#ifndef \(FXL_[A-Z0-9_]*\).*/\1/p' "$HDR" | grep -v '^FXL_CONFIG_H$')
spec=""      # lines "NAME DEFAULT V1 V2 ..."
unvaried=""
for o in $opts; do
    def=$(printf '#include "fixlight/fxl_config.h"\n%s\n' "$o" | $CC -E -P -Iinclude - | tail -n 1)
    range=$(sed -n "s/^#if $o < \([0-9]*\) || $o > \([0-9]*\).*/\1 \2/p" "$HDR")
    if [ -n "$range" ]; then
        set -- $range
        vals=$(seq "$1" "$2" | tr '\n' ' ')
    else
        vals=$(sed -n "s/^#if $o != \([0-9]*\) && $o != \([0-9]*\).*/\1 \2/p" "$HDR")
    fi
    # keep the values the header's own checks accept (e.g. powers of two)
    okvals=""
    for v in $vals; do
        if printf '#include "fixlight/fxl_config.h"\n' | $CC -E -P -Iinclude "-D$o=$v" - >/dev/null 2>&1; then
            okvals="$okvals $v"
        fi
    done
    vals=$okvals
    if [ -z "$vals" ]; then
        unvaried="$unvaried $o"
        continue
    fi
    spec="$spec$o $def $vals
"
done

echo "fxl_config.h options (name, host default, values):"
printf '%s' "$spec" | sed 's/^/  /'
[ -n "$unvaried" ] && echo "  NOT VARIED (no range check found in $HDR):$unvaried"

# ---- the variant list: NAME|DEFS ------------------------------------------------
list=$(mktemp "${TMPDIR:-/tmp}/variants.XXXXXX") || exit 2
trap 'rm -f "$list"' EXIT INT TERM
echo "default|" >"$list"
printf '%s' "$spec" | while read -r o def vals; do
    short=$(printf '%s' "$o" | sed 's/^FXL_//' | tr 'A-Z_' 'a-z-')
    for v in $vals; do
        [ "$v" = "$def" ] && continue
        echo "$short-$v|-D$o=$v"
    done
done >>"$list"
mins=$(printf '%s' "$spec" | awk '{ printf "-D%s=%s ", $1, $3 }')
maxs=$(printf '%s' "$spec" | awk '{ printf "-D%s=%s ", $1, $NF }')
# each two-valued option at its non-default value crossed with the
# smallest and largest value of every option with a wider range (arithmetic
# paths that only meet there: FXL_MUL64=0 with small or large tables).
# Not crossed: the options in TARGET_ONLY, which select code compiled only
# for a target core, so that on this host both values build the same
# objects (FXL_ASM: the Arm inline assembly of fxl_format_rgb565.c). They
# are built once at the non-default value (above); their target builds are
# tested by tests/system/test_asm_off.sh (make test).
TARGET_ONLY="FXL_ASM"
printf '%s' "$spec" | while read -r b bdef bvals; do
    set -- $bvals
    [ $# -eq 2 ] || continue
    case " $TARGET_ONLY " in *" $b "*) continue ;; esac
    for bv in $bvals; do
        [ "$bv" = "$bdef" ] && continue
        bshort=$(printf '%s' "$b" | sed 's/^FXL_//' | tr 'A-Z_' 'a-z-')
        printf '%s' "$spec" | while read -r o odef ovals; do
            set -- $ovals
            [ $# -gt 2 ] || continue
            oshort=$(printf '%s' "$o" | sed 's/^FXL_//' | tr 'A-Z_' 'a-z-')
            lo=$1
            eval "hi=\${$#}"
            for ov in $lo $hi; do
                [ "$ov" = "$odef" ] && continue
                echo "$bshort-$bv+$oshort-$ov|-D$b=$bv -D$o=$ov"
            done
        done
    done
done >>"$list"
echo "all-min|$mins" >>"$list"
echo "all-max|$maxs" >>"$list"
if [ -n "$filter" ]; then
    grep -- "$filter" "$list" >"$list.f"; mv "$list.f" "$list"
fi
n=$(wc -l <"$list")
echo "building and testing $n variants, $JOBS at a time (build/variant-*/)"
t0=$(date +%s)
rm -f build/variant-*/result.txt
# -s: each make is quiet; the variants run side by side
tr '|' '\t' <"$list" | while IFS='	' read -r name defs; do
    printf '%s\0%s\0' "$name" "$defs"
done | xargs -0 -n 2 -P "$JOBS" sh "$0" --one
t1=$(date +%s)

# ---- the report ------------------------------------------------------------------
md=build/variants.md
{
    echo "| variant | -D | unit tests | eval contract | accuracy: worst max (category), 1/255 | budget | budget required | result |"
    echo "|---|---|---|---|---|---|---|---|"
    cut -d'|' -f1 "$list" | while read -r name; do
        r=build/variant-$name/result.txt
        if [ -f "$r" ]; then
            awk -F'|' '{ printf "| %s | `%s` | %s | %s | %s | %s | %s | %s |\n", $1, $2, $3, $4, $5, $6, $7, $8 }' "$r"
        else
            echo "| $name | | NO RESULT | | | | | FAIL |"
        fi
    done
} >"$md"
cat "$md"
echo "variants: $n in $((t1 - t0)) s; table in $md"
if grep -q '| FAIL |$' "$md" || grep -q 'NO RESULT' "$md"; then
    echo "variants: FAILED (logs in build/variant-NAME/log.txt, eval.txt, accuracy.txt)"
    exit 1
fi
if [ -n "$unvaried" ]; then
    echo "variants: FAILED: option(s)$unvaried have no range check to vary them by"
    exit 1
fi
echo "variants: all passed"
