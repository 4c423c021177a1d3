#!/bin/sh
# size.sh BUILD CORE... : `make size`. For each core, the library's flash
# (text + rodata) and RAM (data + bss) at -Os and -O2 (build/<core>-Os and
# build/<core>, made by make), and sizeof(fxl_program) / sizeof(fxl_state)
# on that core (a probe object's symbol sizes: nothing runs).
B=$1; shift
tmp=$B/mcu/size; mkdir -p "$tmp"
cat > "$tmp/probe.c" <<'P'
#include "fixlight/fixlight.h"
#include "fixlight/fxl_raster.h"
char probe_program[sizeof(fxl_program)];
char probe_state[sizeof(fxl_state)];
char probe_raster[sizeof(fxl_raster)];
char probe_rvertex[sizeof(fxl_raster_vertex)];
char probe_rvcache[sizeof(fxl_raster_vcache_entry)];
P
# symsize OBJ NAME: the size of a probe symbol, in bytes
symsize() { echo $((0x$(${p:-arm-none-eabi-}nm -S "$1" | awk -v n="$2" '$4 == n {print $2}'))); }
# machine-readable figures for tools/figures (SIZE key value), Cortex-M0+ -Os
tab=$tmp/size.tab; : > "$tab.new"
printf '%-14s %9s %8s %9s %8s %11s %11s %12s %10s\n' core "flash-Os" "RAM-Os" "flash-O2" "RAM-O2" "light-Os" "light-O2" "fxl_program" "fxl_state"
rc=0
for c in "$@"; do
    case $c in rv32imac) p=riscv64-unknown-elf-; a="-march=rv32imac -mabi=ilp32 --specs=picolibc.specs" ;;
        *) p=arm-none-eabi-; a="-mcpu=cortex-m0plus -mthumb" ;; esac  # one AAPCS layout for every M core
    line=$c
    for o in -Os ""; do
        lib=$B/$c$o/libfixlight.a
        [ -f "$lib" ] || { echo "FAIL $lib missing"; rc=1; continue 2; }
        set -- $(${p}size -t "$lib" | tail -n 1)
        line="$line $1 $(($2 + $3))"
        # the lighting engine alone (every member but the renderer's: src/raster/, fxl_raster*, fxl_format*)
        eval "light$(echo "$o" | tr - _)=$(${p}size "$lib" | awk 'NR > 1 && $6 !~ /fxl_(raster|format)/ {t += $1} END {print t + 0}')"
    done
    ${p}gcc $a -Iinclude -c "$tmp/probe.c" -o "$tmp/probe_$c.o" || { rc=1; continue; }
    ps=$(symsize "$tmp/probe_$c.o" probe_program)
    ss=$(symsize "$tmp/probe_$c.o" probe_state)
    set -- $line
    echo "SIZE $c.flash_os $2" >> "$tab.new"
    echo "SIZE $c.light_os $light_Os" >> "$tab.new"
    echo "SIZE $c.raster_os $(($2 - light_Os))" >> "$tab.new"
    echo "SIZE $c.flash_o2 $4" >> "$tab.new"
    echo "SIZE $c.ram_os $3" >> "$tab.new"
    echo "SIZE $c.raster_state $(symsize "$tmp/probe_$c.o" probe_raster)" >> "$tab.new"
    echo "SIZE $c.raster_vertex $(symsize "$tmp/probe_$c.o" probe_rvertex)" >> "$tab.new"
    echo "SIZE $c.raster_vcache $(symsize "$tmp/probe_$c.o" probe_rvcache)" >> "$tab.new"
    # the const tables, and the engine a firmware lighting a fixed scene from
    # `host_sim compile` data links (no fxl_compile, fxl_state, fxl_trig, fxl_unit_round)
    echo "SIZE $c.tables_os $(${p}size "$B/$c-Os/libfixlight.a" | awk '$6 ~ /fxl_tables/ {t += $1} END {print t + 0}')" >> "$tab.new"
    echo "SIZE $c.shade_only_os $(${p}size "$B/$c-Os/libfixlight.a" | awk 'NR > 1 && $6 !~ /fxl_(raster|format|compile|state|trig|unit_round)/ {t += $1} END {print t + 0}')" >> "$tab.new"
    # program and state per light-slot count (FXL_MAX_LIGHTS)
    for n in 1 2 4 8; do
        ${p}gcc $a -Iinclude -DFXL_MAX_LIGHTS=$n -c "$tmp/probe.c" -o "$tmp/probe_${c}_$n.o" || { rc=1; continue; }
        echo "SIZE $c.program$n $(symsize "$tmp/probe_${c}_$n.o" probe_program)" >> "$tab.new"
        echo "SIZE $c.state$n $(symsize "$tmp/probe_${c}_$n.o" probe_state)" >> "$tab.new"
    done
    printf '%-14s %9s %8s %9s %8s %11s %11s %12s %10s\n' "$1" "$2" "$3" "$4" "$5" "$light_Os" "$light" "$ps B" "$ss B"
done

# The fixlight flash of a firmware per scene kind: tools/mcu/flash_probe.c
# linked (Cortex-M0+, -Os, --gc-sections) with one bench scene's const
# program from `host_sim compile`, calling the program's own entry
# (probe_shade_batch: only its kernel), minus the same image without the
# call (the program's data, the vector table, nothing of fixlight). The
# difference is everything the call links: fixlight code, its const tables,
# and the libgcc and libc helpers it needs (memset). Last, the generic
# fxl_shade_batch (dispatch to all five kernels) with the dir_specular program.
fw() { # fw OUT CALL PROGRAM.c: the image's flash (text + data)
    arm-none-eabi-gcc -mcpu=cortex-m0plus -mthumb -Os -std=c99 -ffunction-sections -fdata-sections \
        -Iinclude -DPROBE_CALL=$2 tools/mcu/flash_probe.c "$3" -nostartfiles -nostdlib \
        -T tools/mcu/arm/m.ld -Wl,-e,main -Wl,--gc-sections -Wl,-Map="$1.map" \
        "$B/cortex-m0plus-Os/libfixlight.a" -Wl,--start-group -lc -lgcc -Wl,--end-group -o "$1" || return 1
    arm-none-eabi-size "$1" | awk 'NR == 2 {print $1 + $2}'
}
HS=$B/host_sim
allk=
if [ -x "$HS" ] && [ -f "$B/cortex-m0plus-Os/libfixlight.a" ]; then
    echo
    echo "fixlight flash of a firmware per scene kind (Cortex-M0+ -Os, one const program, --gc-sections):"
    printf '%-16s %-10s %9s\n' scene kernel "flash B"
    for s in tools/bench/scenes/*.scene; do
        n=$(basename "$s" .scene)
        "$HS" compile "$s" --mcu cortex-m0plus --name probe -o "$tmp/fw_$n.c" 2>"$tmp/fw_$n.err" || { cat "$tmp/fw_$n.err"; rc=1; continue; }
        k=$(sed -n 's/.*probe_shade_batch = fxl_shade_batch_\([a-z_]*\);.*/\1/p' "$tmp/fw_$n.c")
        with=$(fw "$tmp/fw_$n.elf" 1 "$tmp/fw_$n.c") && without=$(fw "$tmp/fw0_$n.elf" 0 "$tmp/fw_$n.c") || { rc=1; continue; }
        printf '%-16s %-10s %9s\n' "$n" "$k" $((with - without))
        echo "SIZE cortex-m0plus.fw_$n $((with - without))" >> "$tab.new"
        [ "$n" = dir_specular ] && allk=$(fw "$tmp/fw2_$n.elf" 2 "$tmp/fw_$n.c") && allk=$((allk - without))
    done
    if [ -n "$allk" ]; then
        printf '%-16s %-10s %9s\n' "fxl_shade_batch" "(all five)" "$allk"
        echo "SIZE cortex-m0plus.fw_all_kernels $allk" >> "$tab.new"
    else
        echo "FAIL no dir_specular scene for the generic fxl_shade_batch firmware"; rc=1
    fi
    echo "(the image with the call minus the same image without it: fixlight code, const tables,"
    echo " libgcc helpers; the program's own data, about 1.4 KiB, is in neither difference)"
else
    echo "FAIL $HS or $B/cortex-m0plus-Os/libfixlight.a missing: no per-scene firmware sizes"; rc=1
fi
mv "$tab.new" "$tab"
echo "flash = text + rodata of libfixlight.a (size -t); RAM = its data + bss;"
echo "light-Os/-O2 = flash of the lighting engine alone (all but the renderer objects, fxl_raster* and fxl_format*)."
echo "fxl_program: the RAM of a compiled 8-light scene (FXL_MAX_LIGHTS slots), 0 when it is"
echo "const data from 'host_sim compile'; the power/rsqrt tables are const (in flash)."
exit $rc
