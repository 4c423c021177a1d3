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
# Three implementations per scene: fxl (fixlight), float (tools/bench/
# float_light.c: the plain port, newlib powf) and tuned (float_tuned.c).
# Estimated cycles: the plugin's per-region histograms (hist=region) through
# tools/mcu/cyclemodel.py (TRM timings, zero wait states; none for cortex-m7).
# Accuracy: BUILD/mcu/host{,-mul32}/bench_accuracy (host, against the double
# reference); the host build's output bits of the bench vertices (H lines)
# are compared with each core's.
# BUILD/mcu/bench/<core>.tab: "scene impl insns [cycles]" per vertex.
set -u
B=$1; shift; CORES="$*"
export INSNCOUNT=${INSNCOUNT:-$B/mcu/insncount.so}  # the plugin this BUILD made
O=$B/mcu/bench; mkdir -p "$O"; rm -f "$O"/*.tab "$O/frame.host"
fail=0
percore() { # outfile tabfile logfile [cycfile] -> "scene impl insns [cycles]" per vertex
    # region k (R line k, k = 0 the empty one) lies between marks 2k+1 and 2k+2:
    # pair k+1 of the plugin's histograms (cyclemodel.py's "C <pair> <cycles>")
    awk -v out="$2" '
        FILENAME == ARGV[1] { if ($1 == "R") { name[n] = $2; impl[n] = $3; nv[n] = $4; n++ } next }
        $1 == "MARK" { m[$2] = $3 }
        $1 == "C" { cy[$2] = $3; have = 1 }
        END { cal = m[2] - m[1]
              for (k = 1; k < n; k++) { d = m[2*k+2] - m[2*k+1] - cal
                  if (have) printf "%s %s %.0f %.0f\n", name[k], impl[k], d / nv[k], (cy[k+1] - cy[1]) / nv[k] > out
                  else printf "%s %s %.0f\n", name[k], impl[k], d / nv[k] > out } }' "$1" "$3" ${4:+"$4"}
}
python3 tools/mcu/cyclemodel.py --selftest > "$O/cyclemodel.selftest" || { cat "$O/cyclemodel.selftest"; fail=1; }
has_model() { case $1 in cortex-m0plus|cortex-m4|cortex-m4f|rv32imac) return 0 ;; esac; return 1; }
for c in $CORES; do
    elf=$B/mcu/$c/bench.elf
    if ! sh tools/mcu/run.sh "$c" "$elf" "$O/$c.log" hist=region > "$O/$c.out" 2> "$O/$c.err" || ! grep -q "BENCH DONE" "$O/$c.out"; then
        echo "FAIL $c: $(tail -n 2 "$O/$c.err" "$O/$c.out" | tr '\n' ' ')"; fail=1; continue
    fi
    if has_model "$c"; then
        python3 tools/mcu/cyclemodel.py "$c" "$O/$c.log" > "$O/$c.cyc" || fail=1
        percore "$O/$c.out" "$O/$c.tab" "$O/$c.log" "$O/$c.cyc"
    else
        percore "$O/$c.out" "$O/$c.tab" "$O/$c.log"
    fi
done
# accuracy against the double reference (host; FXL_MUL64=0 for fixlight on cortex-m0plus)
for v in host host-mul32; do
    "$B/mcu/$v/bench_accuracy" > "$O/acc.$v" 2> "$O/acc.$v.err" || { echo "FAIL $v bench_accuracy: $(tail -n 2 "$O/acc.$v.err")"; fail=1; }
done
# the same bits on every core as on the host? (H lines: hash of the 32 bench vertices' outputs)
"$B/mcu/host/bench" > "$O/host.native.out" 2> "$O/host.native.err" || { echo "FAIL host bench: $(tail -n 2 "$O/host.native.err")"; fail=1; }
{
    for c in $CORES; do
        [ -f "$O/$c.out" ] || continue
        awk -v c="$c" 'FNR == NR { if ($1 == "H") h[$2 " " $3] = $4; next }
            $1 == "H" { n[$3]++; if (h[$2 " " $3] == $4) e[$3]++; else if (!($3 in d)) d[$3] = $2 }
            END { printf "| %s | %d of %d | %d of %d%s |\n", c, e["tuned"], n["tuned"], e["float"], n["float"],
                          ("float" in d) ? " (first differing: " d["float"] ")" : "" }' "$O/host.native.out" "$O/$c.out"
    done
} > "$O/bits.md"
if awk -F'|' '{ split($3, a, " of "); if (a[1] + 0 != a[2] + 0) bad = 1 } END { exit !bad }' "$O/bits.md"; then
    echo "FAIL the tuned float's bits differ between the host and a core:"; cat "$O/bits.md"; fail=1
fi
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
# the tables: per scene and implementation, accuracy beside instructions and
# estimated cycles per lit vertex on every core
cols="$CORES host"
impl_name() { case $1 in fxl) echo "fixlight" ;; float) echo "float, newlib powf" ;; tuned) echo "tuned float" ;; esac; }
first=$(echo $CORES | cut -d' ' -f1)
{
    printf '| scene | implementation | max error | p99.9 | equal 8-bit |'
    for c in $cols; do
        if has_model "$c"; then printf ' %s insns | %s cycles |' "$c" "$c"; else printf ' %s insns |' "$c"; fi
    done; echo
    printf '|---|---|---:|---:|---:|'
    for c in $cols; do if has_model "$c"; then printf -- '---:|---:|'; else printf -- '---:|'; fi; done; echo
    for s in $(awk '$2 == "fxl" {print $1}' "$O/$first.tab"); do
        for i in fxl tuned float; do
            printf '| %s | %s |' "$s" "$(impl_name $i)"
            awk -v s="$s" -v i="$i" '$1 == "A" && $2 == s && $3 == i { printf " %.4f | %.4f | %.2f%% |", $4, $5, $6; f = 1 }
                END { if (!f) printf " - | - | - |" }' "$O/acc.host" 2>/dev/null
            for c in $cols; do
                awk -v s="$s" -v i="$i" -v m="$(has_model "$c" && echo 1)" '$1 == s && $2 == i { a = $3; y = $4 }
                    END { printf " %s |", a == "" ? "-" : a; if (m) printf " %s |", y == "" ? "-" : y }' "$O/$c.tab" 2>/dev/null
            done
            echo
        done
    done
} > "$O/table.md"
# fixlight with FXL_MUL64=0 (its build on cortex-m0plus): accuracy
{
    echo "| scene | max error | p99.9 | equal 8-bit |"
    echo "|---|---:|---:|---:|"
    awk '$1 == "A" && $3 == "fxl" { printf "| %s | %.4f | %.4f | %.2f%% |\n", $2, $4, $5, $6 }' "$O/acc.host-mul32"
} > "$O/acc-mul32.md"
# fixlight against the tuned float, estimated cycles (< 1: fixlight is faster)
{
    echo "| scene | cortex-m0plus fxl / tuned | cortex-m4 fxl / tuned (soft float) | cortex-m4 fxl / cortex-m4f tuned | cortex-m4f fxl / tuned | rv32imac fxl / tuned |"
    echo "|---|---:|---:|---:|---:|---:|"
    for s in $(awk '$2 == "fxl" {print $1}' "$O/$first.tab"); do
        printf '| %s |' "$s"
        for pr in cortex-m0plus:cortex-m0plus cortex-m4:cortex-m4 cortex-m4:cortex-m4f cortex-m4f:cortex-m4f rv32imac:rv32imac; do
            a=$(awk -v s="$s" '$1 == s && $2 == "fxl" {print $4}' "$O/${pr%%:*}.tab" 2>/dev/null)
            b=$(awk -v s="$s" '$1 == s && $2 == "tuned" {print $4}' "$O/${pr##*:}.tab" 2>/dev/null)
            awk -v a="${a:-0}" -v b="${b:-0}" 'BEGIN { if (a > 0 && b > 0) printf " %.2f |", a / b; else printf " - |" }'
        done
        echo
    done
} > "$O/ratio.md"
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
for FR in frame240 frame240_pixel frame240_band frame240_band0; do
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
    # cortex-m0plus: on mps2-an385 (4 MiB; the microbit's 16 KiB is too small), see tools/mcu/run.sh
    if ! M0_MACHINE=mps2-an385 sh tools/mcu/run.sh "$c" "$elf" "$O/$c.$FR.log" prof=on hwin=1:2 hist=region > "$O/$c.$FR.out" 2> "$O/$c.$FR.err" \
        || ! grep -q "FRAME DONE" "$O/$c.$FR.out"; then
        echo "FAIL $c frame: $(tail -n 2 "$O/$c.$FR.err" "$O/$c.$FR.out" | tr '\n' ' ')"; fail=1; continue
    fi
    light_syms "$elf.map" > "$O/$c.$FR.light"
    tot=$(awk '$1 == "MARK" { m[$2] = $3 } END { print m[4] - m[3] - (m[2] - m[1]) }' "$O/$c.$FR.log")
    lit=$(awk 'FNR == NR { L[$1] = 1; next } $1 == "SYM" && ($3 in L) { s += $2 } END { print s + 0 }' "$O/$c.$FR.light" "$O/$c.$FR.log")
    cyc=-   # estimated cycles: the draw's pair (2) minus the empty one (1)
    has_model "$c" && cyc=$(python3 tools/mcu/cyclemodel.py "$c" "$O/$c.$FR.log" | awk '$2 == 1 { a = $3 } $2 == 2 { b = $3 } END { print b - a }')
    ram=$(awk '$1 == "FRAME" && $2 == "RAM" { print $4, $6, $8, $10 }' "$O/$c.$FR.out")
    bins=$(awk '$1 == "FRAME" && $2 == "RAM" { print $12 }' "$O/$c.$FR.out")
    vcache=$(awk '$1 == "FRAME" && $2 == "RAM" { print $14 }' "$O/$c.$FR.out")
    stk=$(awk -v k="$c-O2" '$1 == "STACK" && $2 == k && $3 == "fxl_raster_draw" { print $4 }' "$B/stack/stack.tab" 2>/dev/null)
    echo "$FR $c $tot $lit $cyc ${ram:-- - - -} ${stk:--} ${bins:--} ${vcache:--}" >> "$O/frame.tab"
    if [ "$c" = cortex-m4 ] && [ "$FR" = frame240 ]; then
        grep '^SYM' "$O/$c.$FR.log" | sort -k2 -nr | head -n 16 | \
            awk 'FNR == NR { L[$1] = 1; next } { printf "%10d  %s%s\n", $2, $3, ($3 in L) ? "  (lighting)" : "" }' "$O/$c.$FR.light" - > "$O/frame.prof"
    fi
    # host_sim render of the scene by the host build of the core's FXL_MUL64 setting
    v=$(cat "$B/mcu/$c/variant" 2>/dev/null || echo mul64)
    if ! cmp -s "$B/mcu/$c/frame-$FR.ppm" "$B/mcu/host-$v/frame-$FR.ppm" 2>/dev/null; then
        echo "FAIL $c frame: its PPM differs from host_sim render's ($v build, $B/mcu/host-$v/frame-$FR.ppm)"; fail=1
    fi
done
cat "$O/frame.host" >> "$O/frame.tab" 2>/dev/null
done
fhead=$(grep -h '^FRAME [0-9]' "$O"/*.frame240.out 2>/dev/null | head -n 1 | sed 's/ hash.*//')
# the frame's size and bits a pixel on the wire, for the SPI time
fw=$(echo "$fhead" | awk '{ split($2, d, "x"); print d[1] }'); fh=$(echo "$fhead" | awk '{ split($2, d, "x"); print d[2] }')
fbpp=$(echo "$fhead" | awk '{ print ($3 == "rgb888") ? 24 : 16 }')
# A part and its clock per core (the clock the FPS is quoted at): RP2040
# (Cortex-M0+, 133 MHz), STM32F407 (Cortex-M4F, 168 MHz), i.MX RT1062
# (Cortex-M7, 600 MHz), ESP32-C3 (RV32IMC, 160 MHz; the cycle model is a
# generic single-issue core, not Espressif's).
PARTS='cortex-m0plus RP2040 133
cortex-m4 STM32F407 168
cortex-m4f STM32F407 168
cortex-m7 i.MX-RT1062 600
rv32imac ESP32-C3 160'
echo "$PARTS" > "$O/parts.tab"
# the frames' names in the tables
FNAME='function fname(n) { return n == "frame240" ? "Gouraud" : n == "frame240_band" ? "Gouraud, vertices per band, 128-entry cache" : n == "frame240_band0" ? "Gouraud, vertices per band, no cache" : "per pixel" } '

{
    echo "| frame | core | part at its clock | instructions per frame | estimated cycles per frame | frames/s at that clock | clock for 30 frames/s | lighting share | instructions per pixel |"
    echo "|---|---|---|---:|---:|---:|---:|---:|---:|"
    awk "$FNAME"'FNR == NR { part[$1] = $2; mhz[$1] = $3; next }
         $2 != "host" { y = ($5 == "" || $5 == "-") ? 0 : $5; c = y ? y : $3; m = mhz[$2]
           gsub("-", " ", part[$2])
           printf "| %s | %s | %s, %d MHz | %d | %s | %.1f%s | %.0f MHz%s | %.1f%% | %.1f |\n", fname($1), $2,
                  part[$2], m, $3, y ? sprintf("%d", y) : "- (no cycle model)", m * 1e6 / c, y ? "" : " (1 instr/cycle)",
                  30 * c / 1e6, y ? "" : " (1 instr/cycle)", 100 * $4 / $3, $3 / 57600 }' "$O/parts.tab" "$O/frame.tab"
} > "$O/frame.md"
# The display transfer: SPI time of a frame at 62.5 MHz (RP2040's SPI maximum,
# clk_peri / 2 at 125 MHz: RP2040 datasheet section 4.4.3.4) and 80 MHz (ESP32's
# SPI master through the IO MUX pins: ESP-IDF's SPI master driver, "Timing
# considerations"), against the rendering time at the part's clock. With the
# two-buffer flush the two overlap, so the slower one bounds the frame rate.
{
    echo "| frame | core | rendering at the part's clock | SPI at 62.5 MHz | SPI at 80 MHz | frames/s with two buffers, 62.5 / 80 MHz | bound by |"
    echo "|---|---|---:|---:|---:|---:|---|"
    awk -v bits=$((fw * fh * fbpp)) "$FNAME"'FNR == NR { mhz[$1] = $3; next }
         $2 != "host" { y = ($5 == "" || $5 == "-") ? 0 : $5; c = y ? y : $3
           r = c / (mhz[$2] * 1e6); s1 = bits / 62.5e6; s2 = bits / 80e6
           f1 = 1 / (r > s1 ? r : s1); f2 = 1 / (r > s2 ? r : s2)
           printf "| %s | %s | %.1f ms%s | %.1f ms | %.1f ms | %.1f / %.1f | %s |\n", fname($1), $2,
                  1e3 * r, y ? "" : " (1 instr/cycle)", 1e3 * s1, 1e3 * s2, f1, f2,
                  (r > s1) ? "rendering" : ((r > s2) ? "rendering at 80 MHz, SPI at 62.5 MHz" : "SPI") }' "$O/parts.tab" "$O/frame.tab"
} > "$O/frame_spi.md"
# RAM of the Gouraud frame per core: the renderer's state, the colour band
# (twice with the two-buffer flush), the depth band, the vertex work, the bins
# (as gen_frame sizes them: the need host_sim render measures, + 1/8), and the stack below fxl_raster_draw at -O2 (make
# stack; - where not measured)
{
    echo "| frame | core | renderer state | colour band | second colour band (two-buffer) | depth band | vertex work | vertex cache | bins (the frame's need + 1/8) | stack below fxl_raster_draw | total, one buffer / two |"
    echo "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|"
    awk "$FNAME"'$1 != "frame240_pixel" && $2 != "host" && $6 != "-" { st = ($10 == "-") ? 0 : $10; bn = ($11 == "-" || $11 == "") ? 0 : $11
           vc = ($12 == "-" || $12 == "") ? 0 : $12; one = $6 + $7 + $8 + $9 + vc + bn + st
           printf "| %s | %s | %d | %d | %d | %d | %d | %d | %d | %s | %d / %d |\n", fname($1), $2, $6, $7, $7, $8, $9, vc, bn, ($10 == "-") ? "-" : $10, one, one + $7 }' "$O/frame.tab"
} > "$O/frame_ram.md"
cat "$O/table.md"; echo; cat "$O/profile.md"; echo; echo "240x240 frame: ${fhead#FRAME }"; cat "$O/frame.md"; echo; cat "$O/frame_spi.md"; echo; cat "$O/frame_ram.md"; cat "$O/frame.prof" 2>/dev/null
{
    pw=$(awk '$1 == "P" { print $2 " (x^y >= 1/256), absolute " $3 }' "$O/acc.host")
    echo "# fixlight bench: instructions and estimated cycles per lit vertex"
    echo
    echo "Measured $(date -u +%Y-%m-%d) with \`make bench\` (tools/bench/bench.sh; QEMU $(qemu-system-arm --version | head -n 1 | awk '{print $4}'),"
    echo "$(arm-none-eabi-gcc --version | head -n 1), -O2; host: $(cc --version | head -n 1), valgrind --tool=callgrind)."
    echo
    echo "Three implementations of the same equation on the same 32 vertices (the front hemisphere"
    echo "of a unit sphere at z = -5), each compiled with the same compiler and -O2 for each core:"
    echo
    echo "- *fixlight*: \`fxl_shade_batch\` of a program compiled on the core (integer only; the same"
    echo "  library on cortex-m4 and cortex-m4f, -mgeneral-regs-only on hard-float cores)."
    echo "- *tuned float*: tools/bench/float_tuned.c, single precision written for an FPU core:"
    echo "  \`__builtin_sqrtf\` with -fno-math-errno (one VSQRT on cortex-m4f/m7), one reciprocal per"
    echo "  normalisation, the half vector's n.h from two dot products, x^y as 2^(y log2 x) with"
    echo "  Remez polynomials (tools/bench/pow_fit.py; measured max relative error $pw),"
    echo "  a one-sided path for one-sided scenes, sums in locals, -ffp-contract=off."
    echo "- *float, newlib powf*: tools/bench/float_light.c, the plain port: the C library's sqrtf and"
    echo "  powf (-ffreestanding: sqrtf stays a call), three divides per normalisation, one generic"
    echo "  two-sided loop."
    echo
    echo "Both float ones are soft float on cortex-m0plus, cortex-m4 (no FPU) and rv32imac, hard"
    echo "float on cortex-m4f (FPv4-SP) and cortex-m7 (FPv5-D16)."
    echo
    echo "*insns*: exact instruction counts (QEMU TCG plugin tools/mcu/plugin/insncount.c, marks"
    echo "around the batch minus the marks' own cost, divided by 32). *cycles*: estimated, not"
    echo "measured: the plugin's per-mnemonic histogram of the same region (with taken branches and"
    echo "register-list lengths) weighted by tools/mcu/cyclemodel.py with the instruction timings of"
    echo "the Cortex-M0+ and Cortex-M4/FPv4 technical reference manuals, **zero wait states** (no"
    echo "flash wait states, no bus contention; taken-branch refill 2 cycles on M4, loads 2, VDIV and"
    echo "VSQRT 14, LDM/STM/PUSH/POP 1+N; the script lists every weight). rv32imac: a *generic"
    echo "single-issue* model (loads 2, taken branches 2, DIV 33), not any vendor's core. cortex-m7:"
    echo "no cycle model (dual issue, branch prediction, caches; ARM publishes no per-instruction"
    echo "table). cortex-m0plus runs on QEMU's microbit (a Cortex-M0: the same ARMv6-M"
    echo "instructions, timed here as an M0+ with the single-cycle multiplier)."
    echo
    echo "*Accuracy* (tools/bench/bench_accuracy.c, on the host): each implementation against the"
    echo "double reference (tests/oracle/ref_lighting.c) over 16,384 vertices of each scene (the whole"
    echo "unit sphere at z = -5), every R G B A channel (front, and back when two-sided) as in the"
    echo "accuracy budget: the largest error and the 99.9th percentile in 1/255, and the share of"
    echo "channels equal to the reference after rounding to 8 bits. fixlight's figures are its"
    echo "FXL_MUL64=1 build (every core but cortex-m0plus); the FXL_MUL64=0 build's are below."
    echo "The host's single precision is IEEE like the cores' soft and hard float, so the tuned"
    echo "float's host figures are the cores': its output bits for the bench vertices equal the"
    echo "host build's on each core (table below, compared by hash). The newlib-powf float's are"
    echo "the host's with glibc's powf and cosf, which differ from newlib's in the last bits."
    echo "The +variants must cost what the plain scene costs (a disabled light, a zero specular"
    echo "product, a 180-degree cutoff cost nothing)."
    echo
    cat "$O/table.md"
    echo
    echo "fixlight against the tuned float, estimated cycles per vertex (below 1: fixlight is faster;"
    echo "the third column is the issue-10 comparison, fixlight on an M4 against the tuned float on an M4F):"
    echo
    cat "$O/ratio.md"
    echo
    echo "fixlight's accuracy with FXL_MUL64=0 (the cortex-m0plus build):"
    echo
    cat "$O/acc-mul32.md"
    echo
    echo "Output bits of the 32 bench vertices equal to the host build's (scenes of 9):"
    echo
    echo "| core | tuned float | float, newlib powf |"
    echo "|---|---:|---:|"
    cat "$O/bits.md"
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
    echo "fxl_shade_batch. Estimated cycles: the same cycle model as above (zero wait states)."
    echo "cortex-m0plus: the ARMv6-M image runs on QEMU's mps2-an385 (a Cortex-M3 machine with 4 MiB"
    echo "of RAM; the microbit's 16 KiB is too small for the frame): it executes the same instruction"
    echo "stream an M0+ does, counted with the M0+ timings. cortex-m7 has no cycle model: its frame"
    echo "rates are at 1 instruction a cycle (marked). Each core's PPM equals host_sim render's byte"
    echo "for byte (the host build of the same FXL_MUL64 setting). The part named per core is the clock the frame rate is quoted at (RP2040,"
    echo "STM32F407, i.MX RT1062, ESP32-C3); the RV32 cycle model is a generic single-issue core."
    echo "\"Gouraud, vertices per band\" is the same frame with \`vertices band\` (FXL_VERTICES_BAND):"
    echo "no vertex work array, each triangle's vertices transformed again wherever it is looked at"
    echo "and lit again in each band it is drawn in (the same pixels), with a vertex cache of 128"
    echo "entries (tools/bench/frame240_band.scene, \`vertex_cache 128\`: 7 KiB that keep the vertices"
    echo "the next triangles share) and without one (frame240_band0.scene): the RAM it saves against"
    echo "the time it costs."
    echo
    cat "$O/frame.md"
    echo
    echo "The display transfer of a frame ($fw x $fh, $fbpp bits a pixel on the wire) at 62.5 MHz"
    echo "(RP2040's SPI maximum, clk_peri / 2 at 125 MHz: RP2040 datasheet, section 4.4.3.4) and"
    echo "80 MHz (ESP32's SPI master on its IO MUX pins: ESP-IDF, SPI master driver, \"Timing"
    echo "considerations\"), against the rendering time above. With the two-buffer flush"
    echo "(\`fxl_raster_set_second_buffer\`) the renderer draws the next band while the DMA sends the"
    echo "last, so the slower of the two bounds the frame rate (the first band's rendering and the last"
    echo "band's transfer, 1/15 of the frame each, do not overlap; not counted here)."
    echo
    cat "$O/frame_spi.md"
    echo
    echo "RAM of the Gouraud frames (bytes, each core's own sizes; the stack from \`make stack\` at -O2,"
    echo "the build these frames use):"
    echo
    cat "$O/frame_ram.md"
    echo
    echo "cortex-m4, where the frame's instructions go (per function, whole frame):"
    echo '```'
    cat "$O/frame.prof" 2>/dev/null
    echo '```'
} > "$O/bench.md"
# BENCH_DOC=0 (tools/figures/figures.sh): measure only, docs/bench.md untouched
if [ "${BENCH_DOC:-1}" = 1 ]; then cp "$O/bench.md" docs/bench.md; echo "wrote docs/bench.md"; fi
exit $fail
