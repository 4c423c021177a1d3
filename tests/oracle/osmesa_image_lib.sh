# tests/oracle/osmesa_image_lib.sh - shared by tests/oracle/test_osmesa_image.sh and
# tests/oracle/osmesa_gallery.sh (sourced, not run): one scene drawn by
# `host_sim render` and by `osmesa_render`, compared by `osmesa_image`.
#
# Every scene is compared as a Gouraud RGB888 copy: OSMesa's fixed
# function lights per vertex only, so a scene that says `shading pixel` or
# `shading flat`, `pixel_format rgb565` or `dither 1` gets
#   shading gouraud / pixel_format rgb888 / dither 0
# appended (a later statement overrides an earlier one) for BOTH
# renderers. `mesh obj PATH` is made absolute, since the copy lives in the
# output directory.
#
# Needs: B (build dir), OUT (output dir). Sets CMP_LINE (the result line)
# and CMP_RC (osmesa_image's exit status: 0 ok, 1 over budget, 2 error).

HS=$B/host_sim
OR=$B/osmesa_render
OI=$B/osmesa_image

# scene_copy SRC DST [EXTRA]: the comparison copy of SRC, with the lines of
# EXTRA appended after the Gouraud ones
scene_copy() {
    _dir=$(cd "$(dirname "$1")" && pwd)
    sed -e "s#^\([[:space:]]*mesh[[:space:]][[:space:]]*obj[[:space:]][[:space:]]*\)\([^/[:space:]]\)#\1$_dir/\2#" "$1" >"$2" || return 1
    printf 'shading gouraud\npixel_format rgb888\ndither 0\n%s\n' "${3:-}" >>"$2"
}

# shading_of SCENE: what the scene itself says (default gouraud)
shading_of() {
    _s=$(sed -n 's/^[[:space:]]*shading[[:space:]][[:space:]]*\([a-z]*\).*/\1/p' "$1" | tail -n 1)
    _f=$(sed -n 's/^[[:space:]]*pixel_format[[:space:]][[:space:]]*\([a-z0-9]*\).*/\1/p' "$1" | tail -n 1)
    echo "${_s:-gouraud}${_f:+ $_f}"
}

# compare NAME SCENE FXL_EXTRA OSM_ARGS [IMAGE_ARGS]:
#   FXL_EXTRA  scene lines for fixlight's copy only (a perturbation)
#   OSM_ARGS   extra osmesa_render options (a perturbation)
# Writes OUT/NAME.{scene,fixlight.ppm,osmesa.ppm} (and NAME.diff.ppm on
# failure, or always with IMAGE_ARGS "--diff ..." without --budget).
compare() {
    _n=$1 _scene=$2 _fx=$3 _oa=$4
    shift 4
    CMP_LINE= CMP_RC=2
    scene_copy "$_scene" "$OUT/$_n.scene" || return
    _fs=$OUT/$_n.scene
    if [ -n "$_fx" ]; then
        _fs=$OUT/$_n.fixlight.scene
        scene_copy "$_scene" "$_fs" "$_fx" || return
    fi
    if ! "$HS" render "$_fs" -o "$OUT/$_n.fixlight.ppm" >"$OUT/$_n.log" 2>&1; then
        CMP_LINE="$_n: host_sim render failed: $(cat "$OUT/$_n.log")"
        return
    fi
    # shellcheck disable=SC2086
    if ! "$OR" "$OUT/$_n.scene" -o "$OUT/$_n.osmesa.ppm" $_oa >"$OUT/$_n.log" 2>&1; then
        CMP_LINE="$_n: osmesa_render failed: $(cat "$OUT/$_n.log") (apt-get install libosmesa6-dev)"
        return
    fi
    CMP_LINE=$("$OI" "$OUT/$_n.scene" "$OUT/$_n.fixlight.ppm" "$OUT/$_n.osmesa.ppm" \
        --name "$_n" "$@" 2>&1)
    CMP_RC=$?
}
