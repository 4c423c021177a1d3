#!/bin/sh
# tests/cli/test_obj.sh - OBJ files through `host_sim mesh` and `host_sim render`
# (docs/render-scene.md, `mesh obj`). Run from the repository root.
# HOST_SIM=path overrides the program under test. Expected normals are
# worked out by hand from the files written here (Q16.16: 1.0 = 65536,
# 1/sqrt(3) = 37837), never taken from the program's output.
#   - corners without a normal index in a file with vn lines (they once
#     crashed the loader) get the smooth normal; a corner's own vn is kept
#   - a polygon of any size (the old limit was 63 corners) is a fan
#   - smooth normals do not depend on the corner a quad's fan starts at;
#     the two sides of a sheet sharing positions keep their face normals
#   - `mesh obj "PATH WITH SPACES"`; `mesh obj DIR` is reported at the
#     scene's line; an empty OBJ, a NUL byte; a byte-order mark is skipped
LC_ALL=C
export LC_ALL
HS=${HOST_SIM:-build/host_sim}
FIX=tests/data/render
[ -x "$HS" ] || { echo "FAIL $HS is not built"; exit 1; }
T=$(mktemp -d "${TMPDIR:-/tmp}/test_obj.XXXXXX") || exit 1
trap 'rm -rf "$T"' EXIT INT TERM
checks=0
fails=0
ok() { checks=$((checks + 1)); echo "ok   $*"; }
bad() { checks=$((checks + 1)); fails=$((fails + 1)); echo "FAIL $*"; }

# The "X Y Z" rows of the normals array in `host_sim mesh` output.
normals() {
    awk '/_normals\[/ { f = 1; next } f && /^};/ { f = 0 }
         f { gsub(/[{},]/, " "); print $1, $2, $3 }' "$1"
}
# "V T": the vertex and triangle counts of `host_sim mesh` output.
counts() {
    sed -n 's/.*host_sim mesh: \([0-9]*\) vertices, \([0-9]*\) triangles.*/\1 \2/p' "$1"
}

# mesh_ok NAME WANT_COUNTS WANT_NORMALS: $T/NAME.obj through `mesh` (and
# `render`); WANT_NORMALS is the sorted, de-duplicated list of normal rows,
# one per line.
mesh_ok() {
    printf 'light 0 position 0 0 1 0\nmesh obj %s.obj\ncull 0\n' "$1" >"$T/$1.scene"
    "$HS" mesh "$T/$1.scene" -o "$T/$1.c" 2>"$T/err"
    rc=$?
    if [ $rc -ne 0 ]; then
        bad "$1: host_sim mesh exit $rc ($(cat "$T/err"))"
        return
    fi
    got_c=$(counts "$T/$1.c")
    got_n=$(normals "$T/$1.c" | sort -u)
    if [ "$got_c" != "$2" ]; then
        bad "$1: vertices/triangles '$got_c', want '$2'"
    elif [ "$got_n" != "$3" ]; then
        bad "$1: normals '$(echo $got_n)', want '$(echo $3)'"
    else
        ok "$1: $2 vertices/triangles, normals $(echo $3)"
    fi
    "$HS" render "$T/$1.scene" -o "$T/$1.ppm" 2>"$T/err"
    rc=$?
    [ $rc -eq 0 ] && ok "$1: renders" || bad "$1: render exit $rc ($(cat "$T/err"))"
}

# ---- vn lines, corners without a normal index ------------------------------
# the triangle (0,0,0) (1,0,0) (0,1,0) is counter-clockwise about +z
TRI='v 0 0 0\nv 1 0 0\nv 0 1 0\n'
printf "$TRI"'vn 0 0 1\nf 1 2 3\n' >"$T/vn_plain.obj"
printf "$TRI"'vn 0 0 1\nf 1//1 2 3\n' >"$T/vn_mixed.obj"
printf "$TRI"'vt 0 0\nvn 0 0 1\nf 1/1/1 2/1 3//1\n' >"$T/vn_mixed_vt.obj"
for n in vn_plain vn_mixed vn_mixed_vt; do
    mesh_ok $n "3 1" "0 0 65536"
done
# a corner's own normal stays; the others get the face's smooth +z
printf "$TRI"'vn 1 0 0\nf 1//1 2 3\n' >"$T/vn_own.obj"
mesh_ok vn_own "3 1" "0 0 65536
65536 0 0"

# ---- a polygon of any size: 100 corners on the unit circle, a fan ----------
awk 'BEGIN { n = 100; for (i = 0; i < n; i++)
        printf "v %.6f %.6f 0\n", cos(6.283185307179586 * i / n), sin(6.283185307179586 * i / n)
    printf "f"; for (i = 1; i <= n; i++) printf " %d", i; printf "\n" }' >"$T/poly100.obj"
mesh_ok poly100 "100 98" "0 0 65536"

# ---- smooth normals of quads: every cube corner on its diagonal -------------
# tests/data/render/cube_colors.obj: 8 corners, quads; the smooth normal of a
# corner is (+-1, +-1, +-1)/sqrt(3) whichever corner a face's fan starts at
cp "$FIX/cube_colors.obj" "$T/cube.obj"
mesh_ok cube "8 12" "-37837 -37837 -37837
-37837 -37837 37837
-37837 37837 -37837
-37837 37837 37837
37837 -37837 -37837
37837 -37837 37837
37837 37837 -37837
37837 37837 37837"

# ---- a sheet's two sides share positions: their normals cancel ---------------
printf 'v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\nf 4 3 2 1\n' >"$T/sheet.obj"
mesh_ok sheet "8 4" "0 0 -65536
0 0 65536"
# each side's four vertices all have its own normal
if [ "$(normals "$T/sheet.c" | sort | uniq -c | awk '{print $1}' | sort -u)" = "4" ]; then
    ok "sheet: four vertices per side"
else
    bad "sheet: normals $(normals "$T/sheet.c" | tr '\n' ';')"
fi

# ---- a byte-order mark before the first line is skipped ----------------------
printf '\357\273\277'"$TRI"'f 1 2 3\n' >"$T/bom.obj"
mesh_ok bom "3 1" "0 0 65536"

# ---- errors -------------------------------------------------------------------
# err_case NAME SCENE_TEXT WANT_STDERR: render and mesh both exit 2, no output
err_case() {
    printf '%s\n' "$2" >"$T/$1.scene"
    for cmd in render mesh; do
        rm -f "$T/$1.out"
        "$HS" $cmd "$T/$1.scene" -o "$T/$1.out" 2>"$T/err"
        rc=$?
        got=$(cat "$T/err")
        if [ $rc -ne 2 ] || [ -e "$T/$1.out" ] || [ "$got" != "$3" ]; then
            bad "$1 ($cmd): exit $rc, stderr '$got', want '$3'"
        else
            ok "$1 ($cmd): $got"
        fi
    done
}
mkdir "$T/adir"
err_case obj_dir 'light 0 position 0 0 1 0
mesh obj adir' "$T/obj_dir.scene:2: cannot read OBJ file '$T/adir': Is a directory"
: >"$T/empty.obj"
err_case obj_empty 'mesh obj empty.obj' "$T/empty.obj:1: no faces in the file"
printf "$TRI"'f 1 2 3\0 4\n' >"$T/nul.obj"
err_case obj_nul 'mesh obj nul.obj' "$T/nul.obj:4: NUL byte in the line"
err_case quote_open 'mesh obj "a b.obj' "$T/quote_open.scene:1: 'mesh obj': the quoted path has no closing '\"'"
err_case quote_extra 'mesh obj "a b.obj" x' "$T/quote_extra.scene:1: 'mesh obj': unexpected text after the quoted path"
err_case obj_two_words 'mesh obj a b.obj' "$T/obj_two_words.scene:1: 'mesh obj' needs one path, got 2 words (a path with spaces goes in double quotes)"

# ---- a path with spaces (and a tab), quoted; the plain form still works ------
mkdir "$T/sub dir"
printf "$TRI"'f 1 2 3\n' >"$T/sub dir/my	model.obj"
printf 'mesh obj "sub dir/my\tmodel.obj"  # a comment after it\n' >"$T/spaces.scene"
if "$HS" mesh "$T/spaces.scene" -o "$T/spaces.c" 2>"$T/err" &&
    [ "$(counts "$T/spaces.c")" = "3 1" ]; then
    ok "mesh obj \"PATH WITH SPACES\": $(counts "$T/spaces.c")"
else
    bad "mesh obj \"PATH WITH SPACES\": $(cat "$T/err")"
fi
err_case quoted_missing 'mesh obj "no such.obj"' "$T/quoted_missing.scene:1: cannot open OBJ file '$T/no such.obj': No such file or directory"
cp "$T/sub dir/my	model.obj" "$T/plain.obj"
printf 'mesh obj plain.obj\n' >"$T/plain.scene"
if "$HS" mesh "$T/plain.scene" -o "$T/plain.c" 2>"$T/err" &&
    [ "$(counts "$T/plain.c")" = "3 1" ]; then
    ok "mesh obj PATH (unquoted) still accepted"
else
    bad "mesh obj PATH: $(cat "$T/err")"
fi

echo "$checks checks, $fails failed"
[ $fails -eq 0 ]
