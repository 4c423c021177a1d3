#!/bin/sh
# tests/system/test_export.sh - `host_sim export`: the C file it writes for
# tools/mcu/export/two_objects.scene (two objects, each its own program),
# built as firmware (tools/mcu/export_main.c calls ex_draw once) for the
# host and for Cortex-M0+ and Cortex-M4 under QEMU, must write the PPM
# `host_sim render` writes for the scene, byte for byte (the host build of
# the core's FXL_MUL64 setting: mul32 for the M0+); and the same for
# two_objects_band.scene (`vertices band`, a vertex cache: no work arrays)
# on the host and the Cortex-M0+. Needs the images of
# mk/mcu_export.mk (make test / make test-export build them).
B=${BUILD:-build}/mcu
fails=0
check() { # NAME OUT.ppm REF.ppm LOG
    if ! grep -q '^EXPORT DONE' "$4"; then
        echo "FAIL $1: $(tail -n 3 "$4" | tr '\n' ' ')"; fails=$((fails + 1)); return
    fi
    if ! cmp -s "$2" "$3"; then
        echo "FAIL $1: $2 differs from host_sim render's $3 ($(cmp "$2" "$3" 2>&1 | head -n 1))"; fails=$((fails + 1)); return
    fi
    echo "ok   $1: $(grep '^EXPORT ' "$4" | head -n 1 | cut -d' ' -f2-) = host_sim render, byte for byte"
}
for n in export export_band; do
    what=""; cores="cortex-m0plus cortex-m4"
    [ $n = export_band ] && { what=", vertices band + vertex cache"; cores=cortex-m0plus; }
    rm -f "$B/host/$n.ppm"
    "$B/host/$n" > "$B/host/$n.out" 2>&1
    check "host (exported C, -std=c99 -pedantic -Werror$what)" "$B/host/$n.ppm" "$B/host-mul64/$n.ppm" "$B/host/$n.out"
    for c in $cores; do
        v=mul64; [ "$c" = cortex-m0plus ] && v=mul32
        rm -f "$B/$c/$n.ppm"
        sh tools/mcu/run.sh "$c" "$B/$c/$n.elf" > "$B/$c/$n.out" 2>&1
        check "$c (--mcu $c$what)" "$B/$c/$n.ppm" "$B/host-$v/$n.ppm" "$B/$c/$n.out"
    done
done
# the band-mode export keeps no work array and sets up the vertex cache
g=${BUILD:-build}/mcu/gen/export_band-host/ex.c
if grep -q 'fxl_raster_set_vertex_cache(&ex_raster, ex_vcache, sizeof ex_vcache)' "$g" &&
    ! grep -q '_work\[' "$g" && grep -q '_work\[' "${BUILD:-build}/mcu/gen/export-host/ex.c"; then
    echo "ok   export of vertices band: no work arrays, the vertex cache set up"
else
    echo "FAIL export of vertices band: work arrays or no vertex cache in $g"; fails=$((fails + 1))
fi
[ $fails -eq 0 ]
