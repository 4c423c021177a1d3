#!/bin/sh
# bench.sh BUILD CORE... : `make bench`. Runs build/mcu/<core>/bench.elf under
# QEMU with the instruction-count plugin (exact, deterministic counts), and
# build/mcu/host/bench under callgrind (--dump-before=bench_mark), pairs the
# program's "R <scene> <impl> <n>" lines with the marks, subtracts the empty
# region (the marks' own cost) and divides by the vertex count. Prints one
# table and writes docs/bench.md (with the date and the command), plus a
# per-function profile of the 8-light scene on M0+ and M4 (plugin prof=on).
set -u
B=$1; shift; CORES="$*"
O=$B/mcu/bench; mkdir -p "$O"; rm -f "$O"/*.tab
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
if command -v valgrind >/dev/null 2>&1; then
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
cat "$O/table.md"; echo; cat "$O/profile.md"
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
} > docs/bench.md
echo "wrote docs/bench.md"
exit $fail
