#!/bin/sh
# tests/system/test_mcu.sh - the library on every microcontroller core gives
# bit-identical results to the host build.
# Needs the images of `make mcu-images` (make test / make test-mcu build
# them): build/mcu/host/selftest and build/mcu/<core>/selftest.elf.
# Each prints one hash a case (scene files and random scenes of every
# accuracy category, lit with fxl_shade and fxl_shade_batch, front and back,
# const programs from `host_sim compile` beside fxl_compile on the core);
# the cores' lines must equal the host's. A missing QEMU is a FAIL.
# Then whole frames: see below.
B=${BUILD:-build}/mcu
CORES=${MCU_CORES:-"cortex-m0plus cortex-m4 cortex-m4f cortex-m7 rv32imac"}
fails=0
# host references, one per build-option variant (mk/mcu.mk: FXL_MUL64)
for v in mul64 mul32; do
    if ! "$B/host-$v/selftest" > "$B/host-$v/selftest.out"; then
        echo "FAIL host ($v) self-test: $(grep -v '^case ' "$B/host-$v/selftest.out" | head -n 3 | tr '\n' ' ')"; exit 1
    fi
    echo "ok   host ($v): $(grep -c '^case ' "$B/host-$v/selftest.out") cases, $(head -n 1 "$B/host-$v/selftest.out")"
done
for c in $CORES; do
    elf=$B/$c/selftest.elf
    v=$(cat "$B/$c/variant" 2>/dev/null || echo mul64); ref=$B/host-$v/selftest.out
    n=$(grep -c '^case ' "$ref")
    if [ ! -f "$elf" ]; then echo "FAIL $c: $elf not built"; fails=$((fails + 1)); continue; fi
    sh tools/mcu/run.sh "$c" "$elf" > "$B/$c/selftest.out" 2>"$B/$c/selftest.err"
    rc=$?
    if [ $rc -ne 0 ]; then
        echo "FAIL $c: exit $rc: $(tail -n 3 "$B/$c/selftest.err" "$B/$c/selftest.out" | tr '\n' ' ')"
        fails=$((fails + 1)); continue
    fi
    if ! grep -q '^SELFTEST PASS' "$B/$c/selftest.out"; then
        echo "FAIL $c: $(grep -v '^case ' "$B/$c/selftest.out" | head -n 5 | tr '\n' ' ')"
        fails=$((fails + 1)); continue
    fi
    if ! diff "$ref" "$B/$c/selftest.out" > "$B/$c/selftest.diff"; then
        echo "FAIL $c: results differ from the host's in $(grep -c '^>' "$B/$c/selftest.diff") cases:"
        grep '^[<>]' "$B/$c/selftest.diff" | head -n 6
        fails=$((fails + 1)); continue
    fi
    echo "ok   $c: $n cases bit-identical to the host ($v), const programs = fxl_compile"
done
# Whole frames: tools/mcu/frame.c on each core draws the scenes of
# tools/mcu/frames/ (mesh from host_sim mesh, no libm on the target) and
# writes the PPM through semihosting; it must equal `host_sim render` of the
# same scene (the host build of the core's FXL_MUL64 setting) byte for byte.
# cortex-m0plus-fp, cortex-m4-fp: the M0+ and M4 frames built with
# -fno-omit-frame-pointer (mk/mcu.mk), run as cortex-m0plus and cortex-m4.
FP_CORES=${MCU_FP_CORES-cortex-m0plus-fp cortex-m4-fp}
for c in $CORES $FP_CORES; do
    q=${c%-fp}
    v=$(cat "$B/$c/variant" 2>/dev/null || echo mul64)
    for f in tools/mcu/frames/*.scene; do
        n=$(basename "$f" .scene); elf=$B/$c/frame-$n.elf; ppm=$B/$c/frame-$n.ppm; ref=$B/host-$v/frame-$n.ppm
        if [ ! -f "$elf" ] || [ ! -f "$ref" ]; then echo "FAIL $c frame $n: $elf or $ref not built"; fails=$((fails + 1)); continue; fi
        rm -f "$ppm"
        if ! sh tools/mcu/run.sh "$q" "$elf" > "$B/$c/frame-$n.out" 2> "$B/$c/frame-$n.err" || ! grep -q '^FRAME DONE' "$B/$c/frame-$n.out"; then
            echo "FAIL $c frame $n: $(tail -n 3 "$B/$c/frame-$n.err" "$B/$c/frame-$n.out" | tr '\n' ' ')"
            fails=$((fails + 1)); continue
        fi
        if ! cmp -s "$ppm" "$ref"; then
            echo "FAIL $c frame $n: $ppm differs from host_sim render's $ref ($(cmp "$ppm" "$ref" 2>&1 | head -n 1))"
            fails=$((fails + 1)); continue
        fi
        echo "ok   $c frame $n: $(grep '^FRAME ' "$B/$c/frame-$n.out" | head -n 1 | cut -d' ' -f2-) = host_sim render ($v), byte for byte"
    done
done
[ $fails -eq 0 ]
