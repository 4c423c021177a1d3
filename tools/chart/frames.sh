#!/bin/sh
# frames.sh BUILD OUT: per-vertex (Gouraud) against per-pixel shading on the
# 240x240 frame of `make bench` (tools/bench/frame240.scene and
# frame240_pixel.scene), for the chart. Speed: instructions per frame on
# Cortex-M4 (tools/mcu/frame.c under the plugin). Accuracy: the frame drawn
# RGB888 without dither by host_sim render, against the per-pixel frame (whose
# colours are within the accuracy budget of the double equation, so what
# this measures is interpolating colours instead of lighting each pixel):
# max and 99.9th percentile of |difference| in 1/255 over the torus' pixels.
# Writes OUT/frames.tab: "<method> <instr per frame> <max> <p99.9>".
set -u
B=$1; O=$2
make --no-print-directory "$B/mcu/cortex-m4/frame-frame240.elf" "$B/mcu/cortex-m4/frame-frame240_pixel.elf" \
    "$B/host_sim" "$B/mcu/insncount.so" > "$O/frames.build.log" 2>&1 || { echo "FAIL frames: build"; exit 1; }
cc -O2 -Ihost_sim -o "$O/ppmdiff" tools/chart/ppmdiff.c host_sim/io/ppm.c || exit 1
for m in gouraud pixel; do
    sed -e 's/^pixel_format .*/pixel_format rgb888/' -e 's/^dither .*/dither 0/' -e "s/^shading .*/shading $m/" \
        tools/bench/frame240.scene > "$O/f888_$m.scene"
    "$B/host_sim" render "$O/f888_$m.scene" -o "$O/f888_$m.ppm" || exit 1
done
: > "$O/frames.tab"
for m in gouraud pixel; do
    f=frame240; [ $m = pixel ] && f=frame240_pixel
    sh tools/mcu/run.sh cortex-m4 "$B/mcu/cortex-m4/frame-$f.elf" "$O/frame-$f.log" > "$O/frame-$f.out" 2>&1 || { echo "FAIL frames: $f"; exit 1; }
    n=$(awk '$1 == "MARK" { m[$2] = $3 } END { print m[4] - m[3] - (m[2] - m[1]) }' "$O/frame-$f.log")
    d=$("$O/ppmdiff" "$O/f888_$m.ppm" "$O/f888_pixel.ppm")
    echo "$m $n $(echo "$d" | awk '{ print $2, $4, $6 }')" >> "$O/frames.tab"
done
cat "$O/frames.tab"
