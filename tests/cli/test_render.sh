#!/bin/sh
# tests/cli/test_render.sh - `host_sim render` (docs/render-scene.md). Run from
# the repository root. HOST_SIM=path overrides the program under test.
#   - every scenes/*.scene renders, byte-identical on a second run and at
#     band heights 1, 7, 16 and the full height (sha256 of the PPM)
#   - --frames N writes OUT_0000.ppm ... (also N = 1; 5 digits above 10000
#     frames) and the frames differ; -o - (every mode), a FIFO, /dev/stdout,
#     a symbolic link, the mode of a replaced file
#   - --vertices band / `vertices band` (no vertex work): the same pixels
#   - render statement and OBJ errors: FILE:LINE message, exit 2, no file
#   - `eval` ignores render statements; the output is written atomically
LC_ALL=C
export LC_ALL
HS=${HOST_SIM:-build/host_sim}
FIX=tests/data/render
[ -x "$HS" ] || { echo "FAIL $HS is not built"; exit 1; }
T=$(mktemp -d "${TMPDIR:-/tmp}/test_render.XXXXXX") || exit 1
trap 'rm -rf "$T"' EXIT INT TERM
checks=0
fails=0
ok() { checks=$((checks + 1)); echo "ok   $*"; }
bad() { checks=$((checks + 1)); fails=$((fails + 1)); echo "FAIL $*"; }
hash() { sha256sum "$1" | cut -c1-16; }

# ---- every example scene: deterministic, same at every band height -------
for s in scenes/*.scene "$FIX"/obj_cube.scene; do
    n=$(basename "$s" .scene)
    if ! "$HS" render "$s" -o "$T/$n.ppm" 2>"$T/err"; then
        bad "$n: render failed: $(cat "$T/err")"
        continue
    fi
    if [ "$(head -c 2 "$T/$n.ppm")" != "P6" ]; then
        bad "$n: not a binary PPM"
        continue
    fi
    h=$(hash "$T/$n.ppm")
    "$HS" render "$s" -o "$T/$n.again.ppm" 2>/dev/null
    if [ "$(hash "$T/$n.again.ppm")" != "$h" ]; then
        bad "$n: two runs differ"
    else
        ok "$n: two runs identical ($h)"
    fi
    height=$(sed -n 2p "$T/$n.ppm" | cut -d' ' -f2)
    # the same bits at every band height, and with FXL_VERTICES_BAND (no
    # work array) at band heights 1 and 16
    diff=""
    for opts in "--band-height 1" "--band-height 7" "--band-height 16" "--band-height $height" \
        "--band-height 1 --vertices band" "--band-height 16 --vertices band"; do
        rm -f "$T/$n.x.ppm"
        # shellcheck disable=SC2086
        if ! "$HS" render "$s" -o "$T/$n.x.ppm" $opts 2>/dev/null ||
            [ "$(hash "$T/$n.x.ppm")" != "$h" ]; then
            diff="$diff [$opts]"
        fi
    done
    if [ -n "$diff" ]; then
        bad "$n: other pixels with$diff"
    else
        ok "$n: band heights 1 7 16 $height, and --vertices band at 1 and 16: identical"
    fi
done
# the scene statement, and a bad value of it and of the option
printf 'vertices band\n' > "$T/vb.scene"
if "$HS" render "$T/vb.scene" -o "$T/vb.ppm" --stats 2>"$T/err" &&
    grep -q 'vertex work 0 ' "$T/err" &&
    grep -q 'the last frame needed [1-9][0-9]* bytes of bins' "$T/err" &&
    "$HS" render "$T/vb.scene" -o "$T/vf.ppm" --vertices frame 2>/dev/null &&
    cmp -s "$T/vb.ppm" "$T/vf.ppm"; then
    ok "'vertices band': no vertex work (--stats), the pixels of --vertices frame"
else
    bad "'vertices band': $(cat "$T/err")"
fi
printf 'image 8 8\nvertices bands\n' > "$T/vbad.scene"
"$HS" render "$T/vbad.scene" -o "$T/vbad.ppm" 2>"$T/err"
rc=$?
if [ $rc -eq 2 ] && grep -q "vbad.scene:2: vertices 'bands' must be frame|band" "$T/err" &&
    [ ! -e "$T/vbad.ppm" ]; then
    ok "'vertices bands': FILE:LINE message, exit 2, no file"
else
    bad "'vertices bands': exit $rc: $(cat "$T/err")"
fi
"$HS" render scenes/matte_sphere.scene -o "$T/vo.ppm" --vertices 1 2>"$T/err"
rc=$?
if [ $rc -eq 2 ] && grep -q -- "--vertices must be frame or band, got '1'" "$T/err" &&
    [ ! -e "$T/vo.ppm" ]; then
    ok "--vertices 1: refused, exit 2, no file"
else
    bad "--vertices 1: exit $rc: $(cat "$T/err")"
fi

# ---- --frames -----------------------------------------------------------
if "$HS" render scenes/vertex_colors.scene -o "$T/seq.ppm" --frames 3 2>"$T/err" &&
    [ -s "$T/seq_0000.ppm" ] && [ -s "$T/seq_0001.ppm" ] && [ -s "$T/seq_0002.ppm" ] &&
    [ ! -e "$T/seq_0003.ppm" ]; then
    if [ "$(hash "$T/seq_0000.ppm")" != "$(hash "$T/seq_0001.ppm")" ] &&
        [ "$(hash "$T/seq_0000.ppm")" = "$(hash "$T/vertex_colors.ppm")" ]; then
        ok "--frames 3: seq_0000..0002, frame 0 is the scene, frame 1 turned"
    else
        bad "--frames 3: frames not as expected"
    fi
else
    bad "--frames 3: $(cat "$T/err")"
fi

# --frames 1 numbers its file like any N; without --frames the name is as
# given (docs/render-scene.md)
if "$HS" render scenes/vertex_colors.scene -o "$T/one.ppm" --frames 1 2>"$T/err" &&
    [ -s "$T/one_0000.ppm" ] && [ ! -e "$T/one.ppm" ] &&
    cmp -s "$T/one_0000.ppm" "$T/vertex_colors.ppm"; then
    ok "--frames 1: one_0000.ppm, the scene as rendered without --frames"
else
    bad "--frames 1: $(ls "$T" | grep '^one') $(cat "$T/err")"
fi
# 10001 frames: 5 digits in every name, so that they sort in frame order
# (tmpfs when there is one: each frame is synced before its rename)
F=$(mktemp -d /dev/shm/test_render.XXXXXX 2>/dev/null) || F=$(mktemp -d "$T/frames.XXXXXX")
printf 'light 0 position 0 0 1 0\nmesh cube\nimage 1 1\n' >"$T/tiny.scene"
if "$HS" render "$T/tiny.scene" -o "$F/f.ppm" --frames 10001 2>"$T/err"; then
    first=$(ls "$F" | sort | head -n 1) last=$(ls "$F" | sort | tail -n 1)
    n=$(ls "$F" | grep -c '^f_[0-9][0-9][0-9][0-9][0-9]\.ppm$')
    if [ "$n" -eq 10001 ] && [ "$first" = f_00000.ppm ] && [ "$last" = f_10000.ppm ]; then
        ok "--frames 10001: f_00000.ppm ... f_10000.ppm, sorted in frame order"
    else
        bad "--frames 10001: $n names of 5 digits, first $first, last $last"
    fi
else
    bad "--frames 10001: $(cat "$T/err")"
fi
rm -rf "$F"

# ---- output paths: standard output, FIFOs, symbolic links, modes -------------
# (output.h: a regular file is replaced atomically, a link is followed to its
# target, anything else is written through)
HSA=$(cd "$(dirname "$HS")" && pwd)/$(basename "$HS")
"$HS" render scenes/matte_sphere.scene -o "$T/ref.ppm" 2>/dev/null
(cd "$T" && "$HSA" render "$OLDPWD/scenes/matte_sphere.scene" -o - >"$T/stdout.ppm" 2>"$T/err")
if cmp -s "$T/stdout.ppm" "$T/ref.ppm" && [ ! -e "$T/-" ]; then
    ok "render -o -: the PPM on standard output"
else
    bad "render -o -: $(wc -c <"$T/stdout.ppm") bytes on stdout, file '-' $( [ -e "$T/-" ] && echo made) $(cat "$T/err")"
fi
(cd "$T" && "$HSA" render "$OLDPWD/scenes/vertex_colors.scene" -o - --frames 3 >"$T/stream.ppm" 2>"$T/err")
cat "$T/seq_0000.ppm" "$T/seq_0001.ppm" "$T/seq_0002.ppm" >"$T/seq_all.ppm" 2>/dev/null
if cmp -s "$T/stream.ppm" "$T/seq_all.ppm" && ! ls "$T" | grep -q '^-'; then
    ok "render -o - --frames 3: the three PPMs one after the other"
else
    bad "render -o - --frames 3: $(wc -c <"$T/stream.ppm") bytes, $(cat "$T/err")"
fi
for mode in mesh compile; do
    "$HS" $mode "$(pwd)/scenes/shiny_torus.scene" -o "$T/$mode.file.c" 2>/dev/null
    (cd "$T" && "$HSA" $mode "$OLDPWD/scenes/shiny_torus.scene" -o - >"$T/$mode.stdout.c" 2>"$T/err")
    if [ -s "$T/$mode.file.c" ] && cmp -s "$T/$mode.stdout.c" "$T/$mode.file.c" && [ ! -e "$T/-" ]; then
        ok "$mode -o -: the C file on standard output"
    else
        bad "$mode -o -: stdout differs from -o FILE $(cat "$T/err")"
    fi
    rm -f "$T/-"
done
# a FIFO stays a FIFO and gets the frame (the reader gives up after 20 s)
mkfifo "$T/fifo"
timeout 20 cat "$T/fifo" >"$T/from_fifo.ppm" &
reader=$!
"$HS" render scenes/matte_sphere.scene -o "$T/fifo" 2>"$T/err"
rc=$?
[ -p "$T/fifo" ] || kill "$reader" 2>/dev/null
wait "$reader"
if [ $rc -eq 0 ] && [ -p "$T/fifo" ] && cmp -s "$T/from_fifo.ppm" "$T/ref.ppm"; then
    ok "render -o FIFO: written through, the FIFO stays a FIFO"
    fifo_ok=1
else
    bad "render -o FIFO: exit $rc, $( [ -p "$T/fifo" ] || echo 'replaced by a file,') $(cat "$T/err")"
    fifo_ok=0
fi
# /dev/stdout through a pipe (only once the FIFO case shows that devices are
# written through: an older host_sim run as root would rename over /dev/stdout)
if [ $fifo_ok -eq 1 ]; then
    "$HS" render scenes/matte_sphere.scene -o /dev/stdout 2>"$T/err" | cat >"$T/devstdout.ppm"
    if cmp -s "$T/devstdout.ppm" "$T/ref.ppm" && [ -L /dev/stdout -o -c /dev/stdout ]; then
        ok "render -o /dev/stdout into a pipe: the PPM through the pipe"
    else
        bad "render -o /dev/stdout: $(wc -c <"$T/devstdout.ppm") bytes, $(cat "$T/err")"
    fi
fi
# a symbolic link stays a link; its target (new, then replaced) gets the frame
ln -s target.ppm "$T/link.ppm"
"$HS" render scenes/matte_sphere.scene -o "$T/link.ppm" 2>"$T/err"
rc1=$?
"$HS" render scenes/matte_sphere.scene -o "$T/link.ppm" 2>>"$T/err"
rc2=$?
if [ $rc1 -eq 0 ] && [ $rc2 -eq 0 ] && [ -L "$T/link.ppm" ] && cmp -s "$T/target.ppm" "$T/ref.ppm"; then
    ok "render -o SYMLINK (dangling, then to a file): the link stays, its target is the frame"
else
    bad "render -o SYMLINK: exit $rc1/$rc2, $( [ -L "$T/link.ppm" ] || echo 'link replaced,') $(cat "$T/err")"
fi
# a replaced file keeps its permission bits
cp "$T/ref.ppm" "$T/mode.ppm" && chmod 600 "$T/mode.ppm"
"$HS" render scenes/matte_sphere.scene -o "$T/mode.ppm" 2>/dev/null
if [ "$(ls -l "$T/mode.ppm" | cut -c1-10)" = "-rw-------" ]; then
    ok "a replaced output keeps its mode (0600)"
else
    bad "a replaced output's mode: $(ls -l "$T/mode.ppm" | cut -c1-10), want -rw-------"
fi

# ---- errors ---------------------------------------------------------------
# render_error NAME LINE MESSAGE < scene-text
render_error() {
    cat >"$T/$1.scene"
    "$HS" render "$T/$1.scene" -o "$T/$1.ppm" >"$T/out" 2>"$T/err"
    rc=$?
    want="$T/$1.scene:$2: $3"
    got=$(cat "$T/err")
    if [ $rc -ne 2 ]; then
        bad "$1: exit $rc, want 2 ($got)"
    elif [ -e "$T/$1.ppm" ]; then
        bad "$1: an output file was written"
    elif [ "$got" != "$want" ]; then
        bad "$1: stderr '$got', want '$want'"
    else
        ok "$1: $3"
    fi
}
render_error mesh_kind 2 "unknown mesh kind 'teapot' (expected sphere|hemisphere|torus|cube|plane|wave|obj)" <<'X'
light 0 position 0 0 1 0
mesh teapot
X
render_error mesh_radius 1 "mesh sphere: radius -1 must be > 0" <<'X'
mesh sphere -1
X
render_error mesh_slices 1 "slices 2.5 is not an integer 3..200" <<'X'
mesh sphere 1 2.5 8
X
render_error mesh_too_many 1 "'mesh cube' takes at most 1 numbers [EDGE], got 2" <<'X'
mesh cube 1 2
X
render_error camera_syntax 1 "'camera' needs: eye X Y Z target X Y Z up X Y Z" <<'X'
camera eye 0 0 5 target 0 0 0
X
render_error camera_up 1 "camera: up 0 0 1 is zero or parallel to the view direction" <<'X'
camera eye 0 0 5 target 0 0 0 up 0 0 1
X
render_error camera_same 1 "camera: eye and target are the same point" <<'X'
camera eye 1 1 1 target 1 1 1 up 0 1 0
X
render_error perspective_near 1 "perspective: need 0 < NEAR < FAR, got 0 10" <<'X'
perspective 45 0 10
X
render_error perspective_fov 1 "perspective: FOVY 180 is outside (0, 180) degrees" <<'X'
perspective 180 1 10
X
render_error image_size 1 "image width 5000 is not an integer 1..4096" <<'X'
image 5000 10
X
render_error image_count 1 "'image' needs 2 numbers, got 1" <<'X'
image 64
X
render_error background_range 1 "background 1.5 is outside 0..1" <<'X'
background 1.5 0 0
X
render_error shading_word 1 "shading 'phong' must be flat|gouraud|pixel" <<'X'
shading phong
X
render_error pixel_format 1 "pixel_format 'rgb555' must be rgb888|rgb565|rgb565_swap|gray4|mono1" <<'X'
pixel_format rgb555
X
render_error dither_flag 1 "dither 2 must be 0 or 1" <<'X'
dither 2
X
render_error cull_flag 1 "'cull' needs 1 number, got 0" <<'X'
cull
X
render_error band_zero 1 "band_height 0 is not an integer 1..4096" <<'X'
band_height 0
X
render_error rotate_axis 1 "model_rotate: the axis 0 0 0 is zero" <<'X'
model_rotate 30 0 0 0
X
render_error rotate_number 1 "model_rotate: 'x' is not a number" <<'X'
model_rotate x 0 1 0
X
render_error scale_zero 1 "model_scale: a scale factor of 0 flattens the mesh" <<'X'
model_scale 1 0 1
X
render_error colors_gradient 1 "'mesh_colors gradient' needs an axis x|y|z, then R G B A R G B A" <<'X'
mesh_colors gradient w 1 0 0 1 0 0 1 1
X
render_error obj_missing 3 "cannot open OBJ file '$T/nothere.obj': No such file or directory" <<'X'
light 0 position 0 0 1 0

mesh obj nothere.obj
X

# OBJ content errors: OBJFILE:LINE
obj_error() { # NAME OBJ LINE MESSAGE
    printf 'mesh obj %s\n' "$(pwd)/$FIX/$2" >"$T/$1.scene"
    "$HS" render "$T/$1.scene" -o "$T/$1.ppm" 2>"$T/err"
    rc=$?
    want="$(pwd)/$FIX/$2:$3: $4"
    got=$(cat "$T/err")
    if [ $rc -ne 2 ] || [ -e "$T/$1.ppm" ] || [ "$got" != "$want" ]; then
        bad "$1: exit $rc, stderr '$got', want '$want'"
    else
        ok "$1: $4"
    fi
}
obj_error obj_index bad_index.obj 4 "vertex index in '4' is out of range (3 vertices so far)"
obj_error obj_statement bad_statement.obj 3 "unknown OBJ statement 'vq'"
obj_error obj_number bad_number.obj 2 "'zero' is not a number"

# the scene's own errors still come first, with the lighting messages
render_error light_error 2 "shininess 200 is outside 0..128" <<'X'
mesh cube
material shininess 200
X

# ---- eval ignores the render statements --------------------------------
printf '0 0 -2 0 0 1\n0.5 0.2 -3 0.3 0.1 1\n' >"$T/s.samples"
grep -v -E '^(mesh|mesh_colors|model_|camera|perspective|image|background|shading|pixel_format|dither|band_height|cull)( |$)' \
    scenes/shiny_torus.scene >"$T/lights_only.scene"
if "$HS" eval scenes/shiny_torus.scene "$T/s.samples" >"$T/e1" 2>"$T/err" &&
    "$HS" eval "$T/lights_only.scene" "$T/s.samples" >"$T/e2" && cmp -s "$T/e1" "$T/e2"; then
    ok "eval ignores render statements"
else
    bad "eval with render statements: $(cat "$T/err")"
fi

# ---- atomic output --------------------------------------------------------
printf 'old\n' >"$T/keep.ppm"
printf 'mesh sphere\nimage 0 0\n' >"$T/bad.scene"
"$HS" render "$T/bad.scene" -o "$T/keep.ppm" 2>/dev/null
if [ "$(cat "$T/keep.ppm")" = "old" ]; then ok "a bad scene leaves an existing output alone"
else bad "a bad scene touched the existing output"; fi
"$HS" render scenes/matte_sphere.scene -o "$T/nodir/x.ppm" 2>"$T/err"
rc=$?
if [ $rc -eq 1 ] && [ ! -e "$T/nodir" ] && grep -q "cannot create" "$T/err"; then
    ok "unwritable output: exit 1, $(cat "$T/err")"
else
    bad "unwritable output: exit $rc ($(cat "$T/err"))"
fi
if ls "$T" | grep -q 'tmp'; then bad "temporary files left: $(ls "$T" | grep tmp)"
else ok "no temporary file left"; fi

# ---- usage and panel without hardware ---------------------------------------
"$HS" render scenes/matte_sphere.scene 2>"$T/err"
[ $? -eq 2 ] && ok "no -o and no --panel: exit 2" || bad "no output: $(cat "$T/err")"
"$HS" render scenes/matte_sphere.scene --panel st7789 --spi "$T/no-spidev" --gpiochip "$T/no-chip" --dc 25 2>"$T/err"
rc=$?
if [ $rc -eq 2 ] && grep -q "no-" "$T/err"; then
    ok "--panel without hardware: exit 2, $(head -n 1 "$T/err")"
else
    bad "--panel without hardware: exit $rc ($(cat "$T/err"))"
fi
for v in 0x5 64 64x 64x64x 4097x1 ax1; do
    "$HS" render scenes/matte_sphere.scene --panel st7789 --spi /dev/null --gpiochip x --dc 0 \
        --panel-size "$v" 2>"$T/err"
    rc=$?
    if [ $rc -eq 2 ] && grep -qF -- "--panel-size needs WxH with W and H 1..4096, got '$v'" "$T/err"; then
        ok "--panel-size $v: exit 2, names it"
    else
        bad "--panel-size $v: exit $rc ($(cat "$T/err"))"
    fi
done
"$HS" render scenes/matte_sphere.scene -o "$T/ps.ppm" --panel-size 64x64 2>"$T/err"
[ $? -eq 2 ] && grep -q "need --panel" "$T/err" && ok "--panel-size without --panel: exit 2" ||
    bad "--panel-size without --panel: $(cat "$T/err")"

# ---- mesh export ------------------------------------------------------------
if "$HS" mesh scenes/wave_rgb565.scene -o "$T/wave.c" 2>"$T/err" &&
    ${CC:-cc} -std=c99 -pedantic -Wall -Werror -Iinclude -c "$T/wave.c" -o "$T/wave.o" 2>>"$T/err"; then
    ok "host_sim mesh writes C data that compiles"
else
    bad "host_sim mesh: $(cat "$T/err")"
fi
# clang's -Wmissing-variable-declarations: NAME_mesh is declared before it
# is defined (firmware projects build with it)
if command -v clang >/dev/null 2>&1; then
    if clang -std=c99 -pedantic -Wall -Wextra -Wmissing-variable-declarations -Werror \
        -Iinclude -c "$T/wave.c" -o "$T/wave_clang.o" 2>"$T/err"; then
        ok "host_sim mesh output compiles with clang -Wmissing-variable-declarations -Werror"
    else
        bad "host_sim mesh output with clang -Wmissing-variable-declarations: $(head -n 3 "$T/err")"
    fi
fi

echo "$checks checks, $fails failed"
[ $fails -eq 0 ]
