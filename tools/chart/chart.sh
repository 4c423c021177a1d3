#!/bin/sh
# tools/chart/chart.sh - `make chart`: accuracy against
# speed for every method the engine offers.
#
# A method is a set of build options of include/fixlight/fxl_config.h (power
# table sizes FXL_POW_LOG_BITS / FXL_POW_EXP_BITS, FXL_RSQRT_STEPS, FXL_ROUND,
# FXL_MUL64) or normalisation off (fxl_normalize_enable(st, 0)). Each is
# built twice, once per core of the chart, with that core's product setting
# (FXL_MUL64 defaults to 0 on Cortex-M0+, 1 on Cortex-M4; the "mul64 swapped"
# method gives each core the other one):
#   accuracy  build/test_accuracy of the same options on the host over every
#             accuracy-budget category (--markdown): the worst category's
#             max and 99.9th percentile error, 1/255 units;
#   speed     build/mcu/<core>/bench.elf of the same options under QEMU with
#             the instruction-count plugin (tools/bench/bench.sh's method):
#             instructions per lit vertex, dir_specular and mixed8.
# Per-pixel against per-vertex shading is measured on the 240x240 frame of
# `make bench` (tools/bench/frame240*.scene) on Cortex-M4: instructions per
# frame, and the error of each frame (RGB888, no dither) against a per-pixel
# frame lit by the double reference equation... approximated by the
# library's own per-pixel frame, which is within the accuracy budget of it.
# Writes docs/chart.md, docs/chart.svg, docs/chart.png (gnuplot).
set -u
B=${BUILD:-build}; C=$B/chart; mkdir -p "$C"
J=${JOBS:-2}
CORES="cortex-m0plus cortex-m4"
# name | options | accuracy args | label
METHODS='default||--|default (LOG 5, EXP 6, 1 Newton step, rounding)
log3|-DFXL_POW_LOG_BITS=3|--|log table 2^3
log4|-DFXL_POW_LOG_BITS=4|--|log table 2^4
log6|-DFXL_POW_LOG_BITS=6|--|log table 2^6
log8|-DFXL_POW_LOG_BITS=8|--|log table 2^8
log10|-DFXL_POW_LOG_BITS=10|--|log table 2^10
exp3|-DFXL_POW_EXP_BITS=3|--|exp table 2^3
exp4|-DFXL_POW_EXP_BITS=4|--|exp table 2^4
exp5|-DFXL_POW_EXP_BITS=5|--|exp table 2^5
exp8|-DFXL_POW_EXP_BITS=8|--|exp table 2^8
exp10|-DFXL_POW_EXP_BITS=10|--|exp table 2^10
rsqrt2|-DFXL_RSQRT_STEPS=2|--|rsqrt 2 Newton steps
round0|-DFXL_ROUND=0|--|truncating (FXL_ROUND=0)
mulswap|SWAP|--|products swapped (M0+ 64-bit, M4 32-bit)
nonorm|-DBENCH_NORMALIZE=0|--no-normalize|normalisation off (unit normals)'
rm -f "$C/fail"
: > "$C/data.tab"
echo "$METHODS" | while IFS='|' read -r name opts accargs label; do
    for c in $CORES; do
        case $c in cortex-m0plus) mul=0; other=1 ;; *) mul=1; other=0 ;; esac
        if [ "$opts" = SWAP ]; then o="-DFXL_MUL64=$other"; else o="$opts -DFXL_MUL64=$mul"; fi
        d=$C/$name.$c
        if ! make < /dev/null --no-print-directory -j"$J" BUILD="$d" CFLAGS="$o" MCU_OPTS="$o" \
                "$d/test_accuracy" "$d/mcu/$c/bench.elf" "$d/mcu/insncount.so" > "$d.build.log" 2>&1; then
            echo "FAIL $name $c: build (see $d.build.log)"; tail -n 5 "$d.build.log"; touch "$C/fail"; continue
        fi
        a=""; [ "$accargs" != "--" ] && a=$accargs
        "$d/test_accuracy" $a --markdown "$d/acc.md" > "$d/acc.out" 2>&1   # over budget is data here
        acc=$(awk -F'|' '$2 ~ /^ [a-z_]+ $/ && $3 ~ /[0-9]/ { m = $5 + 0; p = $6 + 0; if (m > M) { M = m; Mc = $2 } if (p > P) P = p }
                         END { gsub(/ /, "", Mc); printf "%.4f %.4f %s", M, P, Mc }' "$d/acc.md")
        INSNCOUNT=$d/mcu/insncount.so sh tools/mcu/run.sh "$c" "$d/mcu/$c/bench.elf" "$d/bench.log" < /dev/null > "$d/bench.out" 2> "$d/bench.err"
        if ! grep -q "BENCH DONE" "$d/bench.out"; then echo "FAIL $name $c: bench"; touch "$C/fail"; continue; fi
        sp=$(awk 'FNR == NR { if ($1 == "R") { nm[n] = $2; im[n] = $3; nv[n] = $4; n++ } next }
                  $1 == "MARK" { m[$2] = $3 }
                  END { cal = m[2] - m[1]
                        for (k = 1; k < n; k++) if (im[k] == "fxl") v[nm[k]] = (m[2*k+2] - m[2*k+1] - cal) / nv[k]
                        printf "%.0f %.0f", v["dir_specular"], v["mixed8"] }' "$d/bench.out" "$d/bench.log")
        echo "$name $c $sp $acc|$label" >> "$C/data.tab"
        echo "$name $c: instr/vertex dir_specular mixed8 = $sp; max p99.9 (worst category) = $acc"
    done
done
fail=0; [ -f "$C/fail" ] && fail=1
[ -s "$C/data.tab" ] || { echo "FAIL no data"; exit 1; }
sh tools/chart/frames.sh "$B" "$C" || fail=1
sh tools/chart/plot.sh "$C" || fail=1
exit $fail
