#!/bin/sh
# figures.sh BUILD check|write : `make check-figures` / `make figures`.
# Every instruction count, size and stack depth that README.md and docs/
# quote is deterministic (QEMU's exact instruction counts, the cross
# toolchain's sizes, GCC's call graph), so it is measured here and compared
# with the text (tools/figures/figures.list says which figure sits where):
#   check  fail, naming the file, the text and the measured value, when a
#          quoted figure differs from the measurement (run by `make test`)
#   write  rewrite the quoted figures to the measured ones
# and docs/bench.md is compared with what `make bench` writes today (its
# date and its host callgrind columns aside: those depend on the host).
# Needs the measurements: make size, make bench, make stack and make
# fw-measure (the make targets run them first).
set -eu
B=$1; mode=$2
V=$B/figures; mkdir -p "$V"
{
    cat "$B/mcu/size/size.tab"
    for f in "$B"/mcu/bench/*.tab; do
        c=$(basename "$f" .tab)
        case $c in frame) continue ;; esac
        awk -v c="$c" '{ print "BENCH", c "." $1 "." $2, $3; if (NF >= 4) print "CYCLES", c "." $1 "." $2, $4 }' "$f"
    done
    # frames: instructions, lighting's, estimated cycles, RAM (state, colour
    # band, depth band, vertex work), the stack below fxl_raster_draw, bins
    awk '{ print "FRAME", $2 "." $1 ".total", $3; print "FRAME", $2 "." $1 ".light", $4
           if (NF >= 5 && $5 != "-") print "FRAME", $2 "." $1 ".cycles", $5
           if (NF >= 9 && $6 != "-") { print "FRAME", $2 "." $1 ".state", $6; print "FRAME", $2 "." $1 ".band", $7
                                       print "FRAME", $2 "." $1 ".depth", $8; print "FRAME", $2 "." $1 ".work", $9 }
           if (NF >= 10 && $10 != "-") print "FRAME", $2 "." $1 ".stack", $10
           if (NF >= 11 && $11 != "-") print "FRAME", $2 "." $1 ".bins", $11
           if (NF >= 12 && $12 != "-") print "FRAME", $2 "." $1 ".vcache", $12 }' "$B/mcu/bench/frame.tab"
    awk '{ print "STACK", $2 "." $3, $4 }' "$B/stack/stack.tab"
    # the example firmware (make fw-measure: tools/fw/measure.sh)
    cat "$B/fw/fw.tab"
    # make chart and make stability (minutes; not rerun here): their tracked tables
    cat docs/chart.tab docs/stability.tab 2>/dev/null
    # the renderer state on the host (docs/render.md quotes both)
    printf '#include "fixlight/fxl_raster.h"\nchar probe_raster[sizeof(fxl_raster)];\n' > "$V/probe_host.c"
    ${CC:-cc} -Iinclude -c "$V/probe_host.c" -o "$V/probe_host.o"
    echo "SIZE host.raster_state $((0x$(nm -S "$V/probe_host.o" | awk '$4 == "probe_raster" {print $2}')))"
} > "$V/values.txt"
python3 tools/figures/figures.py "$mode" "$V/values.txt" tools/figures/figures.list
python3 tools/figures/figures.py bench-"$mode" "$B/mcu/bench/bench.md" docs/bench.md
