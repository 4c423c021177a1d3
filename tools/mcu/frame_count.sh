#!/bin/sh
# frame_count.sh BUILD CORE FRAME [TOP] - one bench frame on one core, counted
# exactly: the instructions of the fxl_raster_draw call (tools/mcu/frame.c's
# marks, minus the empty region, as tools/bench/bench.sh counts them), the
# cycle model's estimate (tools/mcu/cyclemodel.py, where the core has one),
# and with TOP > 0 the TOP functions with the most instructions (the
# plugin's prof=on). The inner loop of speed work: one frame in about a
# minute instead of `make bench`'s whole table. The ELF must be built
# (`make frame-count` builds it).
set -eu
B=$1; c=$2; fr=$3; top=${4:-0}
elf=$B/mcu/$c/frame-$fr.elf
[ -f "$elf" ] || { echo "frame_count: $elf not built (make frame-count CORE=$c FRAME=$fr)" >&2; exit 1; }
log=$B/mcu/$c/frame-$fr.count.log; out=$B/mcu/$c/frame-$fr.count.out
prof=""; [ "$top" -gt 0 ] && prof=prof=on
# cortex-m0plus runs on mps2-an385 (4 MiB; the microbit's 16 KiB is too small)
if ! M0_MACHINE=mps2-an385 sh tools/mcu/run.sh "$c" "$elf" "$log" hwin=1:2 hist=region $prof > "$out" 2>&1 \
    || ! grep -q "FRAME DONE" "$out"; then
    echo "frame_count: $c $fr did not finish:" >&2; tail -n 5 "$out" >&2; exit 1
fi
ins=$(awk '$1 == "MARK" { m[$2] = $3 } END { print m[4] - m[3] - (m[2] - m[1]) }' "$log")
cyc=-
if python3 tools/mcu/cyclemodel.py "$c" "$log" > "$log.cyc" 2>/dev/null; then
    cyc=$(awk '$2 == 1 { a = $3 } $2 == 2 { b = $3 } END { print b - a }' "$log.cyc")
fi
echo "$c $fr instructions $ins cycles $cyc"
if [ "$top" -gt 0 ]; then
    grep '^SYM' "$log" | sort -k2 -nr | head -n "$top" | awk '{ printf "%10d  %s\n", $2, $3 }'
fi
