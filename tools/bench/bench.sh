#!/bin/sh
# bench.sh BUILD CORE... : `make bench`. Runs build/mcu/<core>/bench.elf under
# QEMU with the instruction-count plugin (exact, deterministic counts), and
# build/mcu/host/bench under callgrind (--dump-before=bench_mark), pairs the
# program's "R <scene> <impl> <n>" lines with the marks, subtracts the empty
# region (the marks' own cost) and divides by the vertex count. Prints one
# table and writes BUILD/mcu/bench/bench.md and docs/bench.md (with the date
# and the command; BENCH_DOC=0: not docs/bench.md; BENCH_HOST=0: no host
# callgrind figures), plus a
# per-function profile of the 8-light scene on M0+ and M4 (plugin prof=on).
set -u
B=$1; shift; CORES="$*"
export INSNCOUNT=${INSNCOUNT:-$B/mcu/insncount.so}  # the plugin this BUILD made
O=$B/mcu/bench; mkdir -p "$O"; rm -f "$O"/*.tab "$O/frame.host"
fail=0
percore() { # name outfile logfile  -> writes "scene impl per_vertex" lines
    awk -v out="$2" '
        FNR == NR { if ($1 == "R") { name[n] = $2; impl[n] = $3; nv[n] = $4; n++ } next }
        $1 == "MARK" { m[$2] = $3 }
        END { cal = m[2] - m[1]
              for (k = 1; k < n; k++) { d = m[2*k+2] - m[2*k+1] - cal
                  printf "%s %s %.0f\n", name[k], impl[k], d / nv[k] > out } }' "$1" "$3"
}
for c in $CORES; do
    elf=$B/mcu/$c/bench.elf
    if ! sh tools/mcu/run.sh "$c" "$elf" "$O/$c.log" > "$O/$c.out" 2> "$O/$c.err" || ! grep -q "BENCH DONE" "$O/$c.out"; then
        echo "FAIL $c: $(tail -n 2 "$O/$c.err" "$O/$c.out" | tr '\n' ' ')"; fail=1; continue
    fi
    percore "$O/$c.out" "$O/$c.tab" "$O/$c.log"
done
# host: callgrind, one dump per mark; dump 2k+2 holds region k (pair 2k+1, 2k+2)
if [ "${BENCH_HOST:-1}" = 0 ]; then
    : # BENCH_HOST=0: the cores only (tools/figures needs no host figure)
elif command -v valgrind >/dev/null 2>&1; then
    rm -f "$O"/cg.out*
    if valgrind --tool=callgrind --dump-before=bench_mark --callgrind-out-file="$O/cg.out" \
        "$B/mcu/host/bench" > "$O/host.out" 2> "$O/host.err"; then
        for f in "$O"/cg.out.*; do
            k=${f##*.}; t=$(awk '/^(summary|totals):/ {print $2; exit}' "$f")
            echo "MARK $k ${t:-0}"
        done | sort -k2 -n > "$O/host.marks"
        # dumps hold per-interval counts: make them cumulative like the plugin's
        awk '{ s += $3; print "MARK", $2, s }' "$O/host.marks" > "$O/host.log"
        percore "$O/host.out" "$O/host.tab" "$O/host.log"
    else
        echo "FAIL host callgrind: $(tail -n 2 "$O/host.err")"; fail=1
    fi
else
    echo "FAIL valgrind not found (apt-get install valgrind)"; fail=1
fi
# the table
cols="$CORES host"
{
    printf '| scene |'; for c in $cols; do printf ' %s fxl | %s float | ratio |' "$c" "$c"; done; echo
    printf '|---|'; for c in $cols; do printf -- '---:|---:|---:|'; done; echo
    for s in $(awk '$2 == "fxl" {print $1}' "$O/$(echo $CORES | cut -d' ' -f1).tab"); do
        printf '| %s |' "$s"
        for c in $cols; do
            a=$(awk -v s="$s" '$1 == s && $2 == "fxl" {print $3}' "$O/$c.tab" 2>/dev/null)
            b=$(awk -v s="$s" '$1 == s && $2 == "float" {print $3}' "$O/$c.tab" 2>/dev/null)
            r=$(awk -v a="${a:-0}" -v b="${b:-0}" 'BEGIN { if (a > 0) printf "%.1fx", b / a; else print "-" }')
            printf ' %s | %s | %s |' "${a:--}" "${b:--}" "$r"
        done
        echo
    done
} > "$O/table.md"
# where the instructions go: 8 mixed lights, fixlight, on M0+ and M4
fx_pair=$(awk '$1 == "R" {n++; if ($2 == "mixed8" && $3 == "fxl") {print n; exit}}' "$O/$(echo $CORES | cut -d' ' -f1).out")
{
    for c in cortex-m0plus cortex-m4; do
        case " $CORES " in *" $c "*) ;; *) continue ;; esac
        sh tools/mcu/run.sh "$c" "$B/mcu/$c/bench.elf" "$O/$c.prof.log" "prof=on" "hwin=$fx_pair:$fx_pair" > /dev/null 2>&1
        echo "$c, mixed8 (fixlight), instructions per vertex by function:"
        echo '```'
        grep '^SYM' "$O/$c.prof.log" | sort -k2 -nr | awk '{ printf "%8.0f  %s\n", $2 / 32, $3 }' | head -n 14
        echo '```'
    done
} > "$O/profile.md"
# ---- the 240x240 frame (tools/bench/frame240.scene, tools/mcu/frame.c) ----
# Instructions between the marks around fxl_raster_draw (flush does nothing)
# minus the empty region; the lighting share is the plugin's per-function
# count (prof=on) of the functions the link map places in the library's
# lighting objects (fxl_shade, fxl_math, fxl_pow, ...: fxl_shade_batch and
# everything it calls that is not shared) against the rest (renderer,
# libgcc helpers such as 64-bit divides, memcpy).
light_syms() { # map -> names of functions in the lighting objects
    awk '/^ \.text\./ { n = substr($1, 7); if (NF >= 4) { o = $4 } else { getline; o = $3 }
                         if (o ~ /libfixlight\.a\(fxl_(shade|math|pow|tables|trig|compile|state)\.o\)/) print n }' "$1" | sort -u
}
: > "$O/frame.tab"
for FR in frame240 frame240_pixel; do
FCORES=""
for c in $CORES; do [ -f "$B/mcu/$c/frame-$FR.elf" ] && FCORES="$FCORES $c"; done
# host: the same program under callgrind; lighting = inclusive cost of fxl_shade_batch (fxl_shade per pixel)
if [ "${BENCH_HOST:-1}" != 0 ] && command -v valgrind >/dev/null 2>&1 && [ -x "$B/mcu/host/frame-$FR" ]; then
    rm -f "$O"/cgf.$FR.out* "$O/frame.host"
    if valgrind --tool=callgrind --dump-before=bench_mark --callgrind-out-file="$O/cgf.$FR.out" \
        "$B/mcu/host/frame-$FR" > "$O/host.$FR.out" 2> "$O/host.$FR.err"; then
        t2=$(awk '/^(summary|totals):/ {print $2; exit}' "$O/cgf.$FR.out.2"); t4=$(awk '/^(summary|totals):/ {print $2; exit}' "$O/cgf.$FR.out.4")
        hl=$(callgrind_annotate --inclusive=yes "$O/cgf.$FR.out.4" 2>/dev/null | awk '/[: ]fxl_shade(_batch)? / { gsub(",", "", $1); print $1; exit }')
        echo "$FR host $((t4 - t2)) ${hl:-0}" > "$O/frame.host"
    else
        echo "FAIL host frame callgrind: $(tail -n 2 "$O/host.$FR.err")"; fail=1
    fi
fi
for c in $FCORES; do
    elf=$B/mcu/$c/frame-$FR.elf
    if ! sh tools/mcu/run.sh "$c" "$elf" "$O/$c.$FR.log" prof=on hwin=2:2 > "$O/$c.$FR.out" 2> "$O/$c.$FR.err" \
        || ! grep -q "FRAME DONE" "$O/$c.$FR.out"; then
        echo "FAIL $c frame: $(tail -n 2 "$O/$c.$FR.err" "$O/$c.$FR.out" | tr '\n' ' ')"; fail=1; continue
    fi
    light_syms "$elf.map" > "$O/$c.$FR.light"
    tot=$(awk '$1 == "MARK" { m[$2] = $3 } END { print m[4] - m[3] - (m[2] - m[1]) }' "$O/$c.$FR.log")
    lit=$(awk 'FNR == NR { L[$1] = 1; next } $1 == "SYM" && ($3 in L) { s += $2 } END { print s + 0 }' "$O/$c.$FR.light" "$O/$c.$FR.log")
    echo "$FR $c $tot $lit" >> "$O/frame.tab"
    if [ "$c" = cortex-m4 ] && [ "$FR" = frame240 ]; then
        grep '^SYM' "$O/$c.$FR.log" | sort -k2 -nr | head -n 16 | \
            awk 'FNR == NR { L[$1] = 1; next } { printf "%10d  %s%s\n", $2, $3, ($3 in L) ? "  (lighting)" : "" }' "$O/$c.$FR.light" - > "$O/frame.prof"
    fi
    if ! cmp -s "$B/mcu/$c/frame-$FR.ppm" "$B/mcu/host/frame-$FR.ppm" 2>/dev/null && [ -f "$B/mcu/host/frame-$FR.ppm" ]; then
        echo "FAIL $c frame: its PPM differs from the host build's"; fail=1
    fi
done
cat "$O/frame.host" >> "$O/frame.tab" 2>/dev/null
done
fhead=$(grep -h '^FRAME [0-9]' "$O"/*.frame240.out 2>/dev/null | head -n 1 | sed 's/ hash.*//')
{
    echo "| frame | core | instructions per frame | lighting (fxl_shade_batch / fxl_shade and callees) | lighting share | rest (transform, clip, raster, helpers) | per pixel | frames/s at 168 MHz, 1 instr/cycle |"
    echo "|---|---|---:|---:|---:|---:|---:|---:|"
    awk '{ printf "| %s | %s | %d | %d | %.1f%% | %d | %.1f | %.1f |\n", ($1 == "frame240" ? "Gouraud" : "per pixel"), $2, $3, $4, 100 * $4 / $3, $3 - $4, $3 / 57600, 168e6 / $3 }' "$O/frame.tab"
} > "$O/frame.md"
cat "$O/table.md"; echo; cat "$O/profile.md"; echo; echo "240x240 frame: ${fhead#FRAME }"; cat "$O/frame.md"; cat "$O/frame.prof" 2>/dev/null
{
    echo "# fixlight bench: instructions per lit vertex"
    echo
    echo "Measured $(date -u +%Y-%m-%d) with \`make bench\` (tools/bench/bench.sh; QEMU $(qemu-system-arm --version | head -n 1 | awk '{print $4}'),"
    echo "$(arm-none-eabi-gcc --version | head -n 1), -O2; host: $(cc --version | head -n 1), valgrind --tool=callgrind)."
    echo
    echo "Exact instruction counts (QEMU TCG plugin tools/mcu/plugin/insncount.c, marks around"
    echo "a batch of 32 vertices - the front hemisphere of a unit sphere at z = -5 - minus the"
    echo "marks' own cost, divided by 32). *fxl*: \`fxl_shade_batch\` of a program compiled on the"
    echo "core; *float*: tools/bench/float_light.c, the same equation in single-precision float with"
    echo "the C library's sqrtf/powf, same compiler and flags (soft float on cortex-m0plus and"
    echo "cortex-m4, hard float on cortex-m4f (FPv4-SP) and cortex-m7 (FPv5-D16), -ffreestanding);"
    echo "*ratio* = float / fxl. cortex-m0plus runs on QEMU's microbit (a Cortex-M0, same ARMv6-M"
    echo "instructions). The fixlight library is the same on cortex-m4 and cortex-m4f (integer"
    echo "only, -mgeneral-regs-only on hard-float cores)."
    echo "The +variants must cost what the plain scene costs (a disabled light, a zero specular"
    echo "product, a 180-degree cutoff cost nothing)."
    echo
    cat "$O/table.md"
    echo
    cat "$O/profile.md"
    echo
    echo "## A whole 240x240 frame"
    echo
    echo "tools/bench/frame240.scene: a lit torus, Gouraud, 2 lights (directional key with specular,"
    echo "positional fill with attenuation, local viewer), RGB565 with dithering, bands of 16 lines"
    echo "(${fhead#FRAME }). tools/mcu/frame.c draws it with \`fxl_raster_draw\` (mesh from"
    echo "\`host_sim mesh\`, state from \`host_sim compile --state-only\`, set-up from tools/mcu/gen_frame);"
    echo "counted: the whole draw call with a flush callback that does nothing (a firmware's display"
    echo "transfer is not included). Lighting = the plugin's per-function counts (prof=on) of the"
    echo "functions in the library's lighting objects; host: callgrind's inclusive cost of"
    echo "fxl_shade_batch. Target: <= 5.6 M instructions per frame on Cortex-M4. Not run on"
    echo "cortex-m0plus: QEMU's only ARMv6-M machine (microbit) has 16 KiB of RAM and the frame"
    echo "needs 64 KiB (bands 15 KiB + vertex work 49 KiB); the 64x64 self-test frames of"
    echo "\`make test-mcu\` do run there. Each core's PPM equals the host build's byte for byte."
    echo
    cat "$O/frame.md"
    echo
    echo "cortex-m4, where the frame's instructions go (per function, whole frame):"
    echo '```'
    cat "$O/frame.prof" 2>/dev/null
    echo '```'
} > "$O/bench.md"
# BENCH_DOC=0 (tools/figures/figures.sh): measure only, docs/bench.md untouched
if [ "${BENCH_DOC:-1}" = 1 ]; then cp "$O/bench.md" docs/bench.md; echo "wrote docs/bench.md"; fi
exit $fail
