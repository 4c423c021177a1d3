#!/bin/sh
# plot.sh DIR: DIR/data.tab (chart.sh) + DIR/frames.tab (frames.sh) ->
# docs/chart.md, docs/chart.svg, docs/chart.png. Pareto front per core:
# the methods no other method beats on both instructions per lit vertex
# (mixed8) and worst-category max error.
set -u
C=$1
# pareto flag per row: 1 when no row of the same core has m8 <= and max <= (one strictly)
awk -F'|' '{ split($1, f, " "); n++; nm[n] = f[1]; co[n] = f[2]; ds[n] = f[3]; m8[n] = f[4]; mx[n] = f[5]; p9[n] = f[6]; wc[n] = f[7]; lb[n] = $2 }
     END { for (i = 1; i <= n; i++) { p = 1
               for (j = 1; j <= n; j++) if (j != i && co[j] == co[i] && m8[j] <= m8[i] && mx[j] <= mx[i] && (m8[j] < m8[i] || mx[j] < mx[i])) p = 0
               printf "%s\t%s\t%s\t%s\t%s\t%s\t%s\t%d\t%s\n", nm[i], co[i], ds[i], m8[i], mx[i], p9[i], wc[i], p, lb[i] } }' \
    "$C/data.tab" > "$C/points.tsv"
for c in cortex-m0plus cortex-m4; do
    awk -F'\t' -v c=$c '$2 == c' "$C/points.tsv" > "$C/points.$c.tsv"
    awk -F'\t' -v c=$c '$2 == c && $8 == 1' "$C/points.tsv" | sort -t"$(printf '\t')" -k4,4n > "$C/front.$c.tsv"
done
{
    echo "# Accuracy against speed: every method (\`make chart\`)"
    echo
    echo "Generated $(date -u +%Y-%m-%d) by \`make chart\` (tools/chart/chart.sh). Each method is the library"
    echo "built with the options shown (include/fixlight/fxl_config.h) and the core's product setting"
    echo "(FXL_MUL64=0 on Cortex-M0+, 1 on Cortex-M4, unless swapped). *Speed*: instructions per lit"
    echo "vertex under QEMU (the bench's 32 vertices, \`make bench\`'s method) for dir_specular (one"
    echo "directional light, specular, infinite viewer) and mixed8 (8 mixed lights, local viewer)."
    echo "*Accuracy*: build/test_accuracy of the same options (host, same FXL_MUL64) over every"
    echo "accuracy-budget category, against the double reference: the worst category's max error and"
    echo "99.9th percentile, in 1/255 (budget: max <= 1, p99.9 <= 0.5). *Pareto*: no other method on"
    echo "that core is both faster (mixed8) and at least as accurate (max). The default is marked **bold**."
    echo
    echo "![accuracy against speed](chart.svg)"
    echo
    echo "| method | core | dir_specular instr/vertex | mixed8 instr/vertex | max error (1/255) | p99.9 (1/255) | worst category | Pareto |"
    echo "|---|---|---:|---:|---:|---:|---|---|"
    awk -F'\t' '{ b = ($1 == "default") ? "**" : ""; printf "| %s%s%s | %s | %s | %s | %s | %s | %s | %s |\n", b, $9, b, $2, $3, $4, $5, $6, $7, $8 ? "yes" : "" }' "$C/points.tsv"
    echo
    echo "## Per-vertex against per-pixel shading (the 240x240 frame)"
    echo
    echo "tools/bench/frame240.scene (Gouraud) and frame240_pixel.scene (per pixel) on Cortex-M4,"
    echo "instructions per frame (tools/mcu/frame.c, the whole fxl_raster_draw). Error: the frame drawn"
    echo "RGB888 without dither against the per-pixel frame, over the torus' pixels, in 1/255 (8-bit"
    echo "steps). The per-pixel frame's colours are the library's per-pixel lighting, within the"
    echo "accuracy budget above of the double equation (plus rounding to 8 bits), so the Gouraud row is"
    echo "the cost of interpolating colours instead of lighting each pixel."
    echo
    echo "| shading | instructions per frame (Cortex-M4) | max error (1/255) | p99.9 (1/255) | pixels |"
    echo "|---|---:|---:|---:|---:|"
    awk '{ printf "| %s | %d | %s | %s | %s |\n", $1 == "gouraud" ? "per vertex (Gouraud)" : "per pixel", $2, $3, $4, $5 }' "$C/frames.tab" 2>/dev/null
} > docs/chart.md
# the default's labels
dm0=$(awk -F'\t' '$1 == "default" && $2 == "cortex-m0plus" { print $4, $5 }' "$C/points.tsv")
dm4=$(awk -F'\t' '$1 == "default" && $2 == "cortex-m4" { print $4, $5 }' "$C/points.tsv")
for t in svg png; do
    if [ $t = svg ]; then term="set terminal svg size 1200,520 dynamic font 'Sans,11'"; out=docs/chart.svg
    else term="set terminal pngcairo size 1200,520 font 'Sans,10'"; out=docs/chart.png; fi
    gnuplot <<GP || exit 1
$term
set output '$out'
set datafile separator '\t'
set multiplot layout 1,2 title "fixlight methods: accuracy (worst accuracy-budget category, vs double reference) against speed (mixed8, 8 lights)"
set logscale y
set grid
set key top right font ',9'
set ylabel 'error, 1/255 units (log)'
set xlabel 'Cortex-M0+ instructions per lit vertex (mixed8)'
set title 'Cortex-M0+'
set label 1 'default' at $(echo $dm0 | awk '{ print $1 "," $2 }') offset 1,1 front
plot '$C/points.cortex-m0plus.tsv' using 4:5 with points pt 7 ps 1.2 title 'max error', \
     '' using 4:6 with points pt 6 ps 1.0 title 'p99.9', \
     '$C/front.cortex-m0plus.tsv' using 4:5 with linespoints lw 2 pt 7 lc rgb '#d62728' title 'Pareto front (max)', \
     '' using 4:5:1 with labels offset 0,-0.9 font ',8' notitle, \
     1 with lines dt 2 lc rgb 'black' title 'budget: max 1/255'
set xlabel 'Cortex-M4 instructions per lit vertex (mixed8)'
set title 'Cortex-M4'
set label 1 'default' at $(echo $dm4 | awk '{ print $1 "," $2 }') offset 1,1 front
plot '$C/points.cortex-m4.tsv' using 4:5 with points pt 7 ps 1.2 title 'max error', \
     '' using 4:6 with points pt 6 ps 1.0 title 'p99.9', \
     '$C/front.cortex-m4.tsv' using 4:5 with linespoints lw 2 pt 7 lc rgb '#d62728' title 'Pareto front (max)', \
     '' using 4:5:1 with labels offset 0,-0.9 font ',8' notitle, \
     1 with lines dt 2 lc rgb 'black' title 'budget: max 1/255'
unset multiplot
GP
done
echo "wrote docs/chart.md docs/chart.svg docs/chart.png"
cat docs/chart.md | sed -n '/^| method/,$p'
