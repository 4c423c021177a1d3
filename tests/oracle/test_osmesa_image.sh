#!/bin/sh
# tests/oracle/test_osmesa_image.sh - the whole-image comparison:
# every example scene (scenes/*.scene) and the coverage scenes
# tests/data/image/*.scene drawn by `host_sim render` and by OSMesa
# (build/osmesa_render: the same Q16.16 mesh, matrices and eye-space
# lights, per-vertex Gouraud, depth test, culling as the scene says,
# RGB888), compared pixel by pixel outside the edge mask by
# build/osmesa_image (the mask and the budget: docs/osmesa-differences.md,
# "Whole-image comparison"). Scenes with flat or per-pixel shading or
# RGB565 are compared as Gouraud RGB888 copies (tests/oracle/osmesa_image_lib.sh).
#
# Then the proof that it can fail: each perturbation below must make the
# comparison FAIL (exit 1, over budget); a run that cannot run (exit 2) is
# a failure of this test too, so it never passes without OSMesa.
# Outputs: build/osmesa_image_out/NAME.{scene,fixlight.ppm,osmesa.ppm}, and
# NAME.diff.ppm (|difference| x 32, mask dark grey) for a failed scene.
# Run from the repository root: sh tests/oracle/test_osmesa_image.sh

LC_ALL=C
export LC_ALL
B=${BUILD:-build}
OUT=$B/osmesa_image_out
fails=0

. tests/oracle/osmesa_image_lib.sh

for p in "$HS" "$OR" "$OI"; do
    if [ ! -x "$p" ]; then
        echo "FAIL $p is not built (OSMesa missing? apt-get install libosmesa6-dev)"
        exit 1
    fi
done
mkdir -p "$OUT" || exit 1
rm -f "$OUT"/*.diff.ppm

drv=$("$OR" scenes/matte_sphere.scene -o "$OUT/driver.ppm" --driver 2>&1)
if [ $? -ne 0 ]; then
    echo "FAIL osmesa_render cannot run: $drv"
    echo "     apt-get install libosmesa6-dev"
    exit 1
fi
echo "$drv"
echo "budget per scene, unmasked pixels, in 1/255: max <= 3, p99.9 <= 1, mean <= 0.10,"
echo "  >= 90 % of pixels equal, |bias| <= 0.05 per channel; mask: 1 px around"
echo "  silhouettes, open boundaries, creases and near-plane cuts"

# 1. every scene within the budget
for s in scenes/*.scene tests/data/image/*.scene; do
    n=$(basename "$s" .scene)
    sh_=$(shading_of "$s")
    compare "$n" "$s" "" "" --budget --diff "$OUT/$n.diff.ppm"
    case "$sh_" in
        gouraud) note= ;;
        *) note=" [scene says: $sh_; compared as gouraud rgb888]" ;;
    esac
    echo "$CMP_LINE$note"
    if [ $CMP_RC -ne 0 ]; then
        echo "FAIL $n (exit $CMP_RC)"
        fails=$((fails + 1))
    fi
done

# 2. known differences, asserted
#    R1 (fixed): with FXL_RASTER_SEG 16 the linear steps between
#    perspective-correct points cost up to 2.4/255 on perspective_cube; at
#    the default 8 it is within the budget, checked with the other scenes.
#    D8: Mesa lights colour material with the material's own colour when
#    no glColor comes with the vertices (osmesa_render gives 1,1,1,1 per
#    vertex; without it the scene is far off)
compare d8_no_current_color tests/data/image/color_material_white.scene "" \
    "--no-current-color" --budget
echo "$CMP_LINE"
if [ $CMP_RC -eq 1 ]; then
    echo "ok   known difference D8: without glColor per vertex OSMesa is over budget"
else
    echo "FAIL known difference D8 changed (exit $CMP_RC): update docs/osmesa-differences.md"
    fails=$((fails + 1))
fi

# 3. perturbations: each must FAIL the comparison
# must_fail LABEL NAME SCENE FXL_EXTRA OSM_ARGS
must_fail() {
    label=$1
    shift
    compare "$@" --budget --diff "$OUT/$1.diff.ppm"
    if [ $CMP_RC -eq 1 ]; then
        why=$(echo "$CMP_LINE" | sed -n 's/.*OVER BUDGET: *//p')
        echo "ok   $label: FAILS as it must ($why; $OUT/$1.diff.ppm)"
    elif [ $CMP_RC -eq 0 ]; then
        echo "$CMP_LINE"
        echo "FAIL $label: the comparison passed"
        fails=$((fails + 1))
    else
        echo "$CMP_LINE"
        echo "FAIL $label: the comparison could not run (exit $CMP_RC)"
        fails=$((fails + 1))
    fi
}
must_fail "wrong light colour: matte_sphere light 0 red - 2/255 (fixlight)" \
    p_light_colour scenes/matte_sphere.scene "light 0 diffuse 0.992157 1 1 1" ""
must_fail "wrong light colour: eight_lights light 2 blue + 2/255 (fixlight)" \
    p_light_colour8 scenes/eight_lights.scene "light 2 diffuse 1 1 0.007843 1" ""
must_fail "swapped R/B: matte_sphere (OSMesa)" \
    p_swap_rb scenes/matte_sphere.scene "" "--perturb-swap-rb"
must_fail "swapped R/B: vertex_colors (OSMesa)" \
    p_swap_rb2 scenes/vertex_colors.scene "" "--perturb-swap-rb"
must_fail "missing highlight: shiny_two_lights specular off (fixlight)" \
    p_no_spec scenes/shiny_two_lights.scene "material specular 0 0 0 1" ""
must_fail "missing highlight: spot_plane specular off (fixlight)" \
    p_no_spec2 scenes/spot_plane.scene "material specular 0 0 0 1" ""
must_fail "light in the wrong place: matte_sphere light 0 turned 1.6 degrees (fixlight)" \
    p_light_place scenes/matte_sphere.scene "light 0 position -1 1.05 1 0" ""
must_fail "light in the wrong place: spot_plane spot moved 0.05 in x (fixlight)" \
    p_light_place2 scenes/spot_plane.scene "light 0 position 0.85 2.0303 -4.1386 1" ""

if [ $fails -eq 0 ]; then
    echo PASS
else
    echo "FAIL ($fails); diff images (failed scenes and perturbations): $(ls "$OUT"/*.diff.ppm 2>/dev/null | tr '\n' ' ')"
    exit 1
fi
