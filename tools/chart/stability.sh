#!/bin/sh
# tools/chart/stability.sh - `make stability`. Builds the
# library once per method (host; the cores are bit-identical to the host
# build of the same options, `make test-mcu`), links tools/chart/stability.c
# with it, sweeps every axis and writes docs/stability.md (a table per axis,
# each cell the worst error in 1/255 against the double reference, cells over
# 1/255 in bold) and docs/stability.svg / .png (one panel per axis).
set -u
B=${BUILD:-build}; S=$B/stability; mkdir -p "$S"
J=${JOBS:-2}
# name | options | stability args
METHODS='default||
mul32|-DFXL_MUL64=0|
log3|-DFXL_POW_LOG_BITS=3|
log4|-DFXL_POW_LOG_BITS=4|
exp3|-DFXL_POW_EXP_BITS=3|
exp4|-DFXL_POW_EXP_BITS=4|
log10exp10|-DFXL_POW_LOG_BITS=10 -DFXL_POW_EXP_BITS=10|
rsqrt2|-DFXL_RSQRT_STEPS=2|
round0|-DFXL_ROUND=0|
nonorm||--no-normalize'
STAB_SRC="tools/chart/stability.c tests/oracle/ref_lighting.c tests/oracle/scene_gen.c host_sim/scene/scene_fxl.c host_sim/scene/scene.c"
names=""
fail=0
for line in $(echo "$METHODS" | tr ' ' '~'); do
    name=$(echo "$line" | cut -d'|' -f1); opts=$(echo "$line" | cut -d'|' -f2 | tr '~' ' '); args=$(echo "$line" | cut -d'|' -f3)
    d=$S/$name
    if ! make < /dev/null --no-print-directory -j"$J" BUILD="$d" CFLAGS="$opts" "$d/libfixlight.a" > "$d.build.log" 2>&1 ||
       ! cc -std=c11 -Wall -Wextra -Werror -O2 $opts -Iinclude -Ihost_sim -Itests $STAB_SRC "$d/libfixlight.a" -lm -o "$d/stability" 2>> "$d.build.log"; then
        echo "FAIL $name: build (see $d.build.log)"; fail=1; continue
    fi
    "$d/stability" $args > "$S/$name.out" || { echo "FAIL $name: run"; fail=1; continue; }
    names="$names $name"
    echo "$name: worst $(awk '$3 > m { m = $3; a = $1 " " $2 } END { printf "%.4f/255 at %s", m, a }' "$S/$name.out")"
done
AXES="exponent nh_to_1 nh_to_0 grazing distance bright_att normal_len coords"
desc() {
    case $1 in
    exponent) echo "shininess 0..128, n.h uniform in (0, 1], specular only" ;;
    nh_to_1) echo "1 - n.h = value, shininess 128" ;;
    nh_to_0) echo "n.h = value (= n.L, light along the viewer), shininess 0.1, normals 20000 long (unit for nonorm)" ;;
    grazing) echo "n.L = value, diffuse and specular (shininess 10); the highlight switches off at n.L = 0; normals 20000 long (unit for nonorm)" ;;
    distance) echo "positional light at this distance from the vertex, no attenuation, local viewer" ;;
    bright_att) echo "light at distance d = value with quadratic attenuation 1 and colour d^2 (up to 32761): light 1 at the vertex" ;;
    normal_len) echo "normal of this length (normalisation on, except nonorm)" ;;
    coords) echo "vertex coordinates up to +-value (one of them exactly), positional spot light 1..10 away, local viewer" ;;
    esac
}
{
    echo "# Where methods fail: the stability sweep (\`make stability\`)"
    echo
    echo "Generated $(date -u +%Y-%m-%d) by \`make stability\` (tools/chart/stability.sh, tools/chart/stability.c)."
    echo "Each method is the library built on the host with the options below (the cores give"
    echo "bit-identical results for the same options, \`make test-mcu\`); each axis drives one quantity"
    echo "toward its limit with everything else ordinary. A cell is the worst error of 300 random samples"
    echo "at that point (front R G B, displayed colour), against the double reference"
    echo "(tests/oracle/ref_lighting.c) fed exactly the same Q16.16 inputs, in 1/255 units. **Bold**: over 1/255."
    echo
    echo "Methods: default (FXL_POW_LOG_BITS 5, FXL_POW_EXP_BITS 6, FXL_RSQRT_STEPS 1, FXL_ROUND 1, FXL_MUL64 1);"
    echo "mul32 = FXL_MUL64=0 (the Cortex-M0+ default); log3/log4 and exp3/exp4 = smaller power tables;"
    echo "log10exp10 = the largest; rsqrt2 = two Newton steps; round0 = truncation; nonorm ="
    echo "fxl_normalize_enable(st, 0) (normals used as given, the method for unit normals only)."
    echo
    echo "![error along each axis](stability.svg)"
    echo
    for a in $AXES; do
        echo "## $a"
        echo
        echo "$(desc $a)."
        echo
        printf '| value |'; for n in $names; do printf ' %s |' "$n"; done; echo
        printf '|---:|'; for n in $names; do printf -- '---:|'; done; echo
        for v in $(awk -v a=$a '$1 == a { print $2 }' "$S/default.out"); do
            printf '| %s |' "$v"
            for n in $names; do
                awk -v a=$a -v v="$v" '$1 == a && $2 == v { if ($3 > 1) printf " **%.3f** |", $3; else printf " %.4f |", $3 }' "$S/$n.out"
            done
            echo
        done
        echo
    done
    echo "## Over 1/255 inside the range"
    echo
    over=$(for n in $names; do awk -v n=$n '$3 > 1 { printf "- %s: axis %s, value %s: %.3f/255\n", n, $1, $2, $3 }' "$S/$n.out"; done)
    if [ -n "$over" ]; then echo "$over"; else echo "None."; fi
} > docs/stability.md
# plot: one panel per axis, x = the sweep's points (labelled), y = error (log)
mkdir -p "$S/plot"
for n in $names; do for a in $AXES; do
    awk -v a=$a '$1 == a { e = $3 < 1e-4 ? 1e-4 : $3; print $2, e }' "$S/$n.out" > "$S/plot/$a.$n.dat"
done; done
for t in svg png; do
    if [ $t = svg ]; then term="set terminal svg size 1400,1400 dynamic font 'Sans,10'"; out=docs/stability.svg
    else term="set terminal pngcairo size 1400,1400 font 'Sans,9'"; out=docs/stability.png; fi
    {
        echo "$term"; echo "set output '$out'"
        echo "set multiplot layout 4,2 title 'fixlight stability sweep: worst error (1/255, log; floor 1e-4) against the double reference, per method'"
        echo "set logscale y; set yrange [1e-4:*]; set grid; set key outside right font ',8'; set xtics rotate by -45 font ',8'"
        for a in $AXES; do
            echo "set title '$a: $(desc $a | sed "s/'//g")' font ',9'"
            printf "plot 1 with lines dt 2 lc rgb 'black' title '1/255'"
            for n in $names; do printf ", '%s' using 0:2:xtic(1) with linespoints title '%s'" "$S/plot/$a.$n.dat" "$n"; done
            echo
        done
        echo "unset multiplot"
    } > "$S/plot.gp"
    gnuplot "$S/plot.gp" || fail=1
done
echo "wrote docs/stability.md docs/stability.svg docs/stability.png"
sed -n '/^## Over/,$p' docs/stability.md
exit $fail
