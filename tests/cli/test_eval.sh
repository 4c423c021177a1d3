#!/bin/sh
# tests/cli/test_eval.sh - the scene-file and `eval` contract of build/host_sim
# (docs/scene-format.md). Run from the repository root:
#     sh tests/cli/test_eval.sh
# HOST_SIM=path overrides the program under test. One line per check; the
# exit status is non-zero when any check fails.
#
# Lit values: tests/data/eval/NAME.scene + NAME.samples are lit and compared with
# NAME.expect, whose numbers were worked out by hand from the equation in
# docs/lighting.md (each file shows its derivation), within TOL.

LC_ALL=C
export LC_ALL
HS=${HOST_SIM:-build/host_sim}
FIX=tests/data/eval
TOL=0.0001

if [ ! -x "$HS" ]; then
    echo "FAIL $HS is not built"
    exit 1
fi

T=$(mktemp -d "${TMPDIR:-/tmp}/test_eval.XXXXXX") || exit 1
trap 'rm -rf "$T"' EXIT INT TERM

checks=0
fails=0
ok() { checks=$((checks + 1)); echo "ok   $*"; }
bad() { checks=$((checks + 1)); fails=$((fails + 1)); echo "FAIL $*"; }

# run ARGS... : runs host_sim, stdout in $T/out, stderr in $T/err, status $rc
run() {
    "$HS" "$@" >"$T/out" 2>"$T/err"
    rc=$?
}

# expect_error NAME EXPECTED-STDERR : after run, status 2, no stdout, and
# exactly the expected message on stderr.
expect_error() {
    got=$(cat "$T/err")
    if [ "$rc" -ne 2 ]; then
        bad "$1: exit status $rc, want 2 (stderr: $got)"
    elif [ -s "$T/out" ]; then
        bad "$1: stdout not empty: $(head -n 2 "$T/out")"
    elif [ "$got" != "$2" ]; then
        bad "$1: stderr '$got', want '$2'"
    else
        ok "$1: $2"
    fi
}

printf '0 0 0 0 0 1\n' >"$T/one.samples"

# scene_error NAME LINE MESSAGE < scene-text
scene_error() {
    cat >"$T/$1.scene"
    run eval "$T/$1.scene" "$T/one.samples"
    expect_error "$1" "$T/$1.scene:$2: $3"
}

# scene_ok NAME < scene-text : the scene is accepted (status 0, one line)
scene_ok() {
    cat >"$T/$1.scene"
    run eval "$T/$1.scene" "$T/one.samples"
    if [ "$rc" -ne 0 ]; then
        bad "$1: exit status $rc, want 0 (stderr: $(cat "$T/err"))"
    elif [ -s "$T/err" ]; then
        bad "$1: stderr not empty: $(cat "$T/err")"
    elif [ "$(wc -l <"$T/out")" -ne 1 ]; then
        bad "$1: want 1 output line, got $(wc -l <"$T/out")"
    else
        ok "$1: accepted"
    fi
}

# sample_error NAME SCENE-FILE LINE MESSAGE < samples-text
sample_error() {
    cat >"$T/$1.samples"
    run eval "$2" "$T/$1.samples"
    expect_error "$1" "$T/$1.samples:$3: $4"
}

# same_numbers FILE-GOT FILE-WANT : same lines, same number of fields,
# every number within TOL (# comments and blank lines in WANT skipped).
same_numbers() {
    awk -v tol="$TOL" '
        FNR == 1 { f++ }
        { sub(/#.*/, "") }
        f == 1 { if (NF == 0) next; nw++; want[nw] = $0; next }
        { ng++; got[ng] = $0 }
        END {
            if (ng != nw) { printf "%d lines, want %d\n", ng, nw; exit 1 }
            for (i = 1; i <= nw; i++) {
                n = split(want[i], w, " "); m = split(got[i], g, " ")
                if (n != m) { printf "line %d: %d numbers, want %d\n", i, m, n; exit 1 }
                for (j = 1; j <= n; j++) {
                    d = g[j] - w[j]; if (d < 0) d = -d
                    if (d > tol) {
                        printf "line %d: got \"%s\", want \"%s\"\n", i, got[i], want[i]
                        exit 1
                    }
                }
            }
        }' "$2" "$1"
}

# ---- lit values computed by hand ----------------------------------------
for s in "$FIX"/*.scene; do
    name=${s%.scene}
    run eval "$s" "$name.samples"
    if [ "$rc" -ne 0 ]; then
        bad "lit $(basename "$name"): exit status $rc ($(cat "$T/err"))"
    elif msg=$(same_numbers "$T/out" "$name.expect"); then
        ok "lit $(basename "$name")"
    else
        bad "lit $(basename "$name"): $msg"
    fi
done

# ---- output format ------------------------------------------------------
num='[0-9]+\.[0-9]{6,}'
run eval "$FIX/directional.scene" "$FIX/directional.samples"
if [ "$rc" -eq 0 ] && [ "$(wc -l <"$T/out")" -eq 6 ] &&
    ! grep -Evq "^$num( $num){3}\$" "$T/out"; then
    ok "format: 4 numbers a line, single spaces, >= 6 decimals"
else
    bad "format: 4 numbers a line: $(head -n 2 "$T/out")"
fi
run eval "$FIX/twoside.scene" "$FIX/twoside.samples"
if [ "$rc" -eq 0 ] && [ "$(wc -l <"$T/out")" -eq 2 ] &&
    ! grep -Evq "^$num( $num){7}\$" "$T/out"; then
    ok "format: 8 numbers a line with two_side"
else
    bad "format: 8 numbers with two_side: $(head -n 2 "$T/out")"
fi

# ---- samples from standard input -----------------------------------------
"$HS" eval "$FIX/directional.scene" <"$FIX/directional.samples" >"$T/stdin.out" 2>"$T/err"
rc=$?
if [ "$rc" -eq 0 ] && msg=$(same_numbers "$T/stdin.out" "$FIX/directional.expect"); then
    ok "samples from stdin (no SAMPLES argument)"
else
    bad "samples from stdin: status $rc $msg $(cat "$T/err")"
fi
"$HS" eval "$FIX/directional.scene" - <"$FIX/directional.samples" >"$T/stdin.out" 2>"$T/err"
rc=$?
if [ "$rc" -eq 0 ] && msg=$(same_numbers "$T/stdin.out" "$FIX/directional.expect"); then
    ok "samples from stdin ('-')"
else
    bad "samples from stdin '-': status $rc $msg $(cat "$T/err")"
fi
printf '0 0 0 0 0 1\n0 0 0 1 2\n' >"$T/bad.stdin"
"$HS" eval "$FIX/default.scene" - <"$T/bad.stdin" >"$T/out" 2>"$T/err"
rc=$?
expect_error "bad sample on stdin" \
    "<stdin>:2: a sample needs 6 numbers (X Y Z NX NY NZ), got 5"
printf '# only comments\n\n   \n' >"$T/empty.samples"
run eval "$FIX/default.scene" "$T/empty.samples"
if [ "$rc" -eq 0 ] && [ ! -s "$T/out" ] && [ ! -s "$T/err" ]; then
    ok "no samples: no output, status 0"
else
    bad "no samples: status $rc, output '$(cat "$T/out")' '$(cat "$T/err")'"
fi

# ---- comments, blank lines, tabs, CRLF -----------------------------------
printf '# comment\n\n\t \nlight\t0   position 0 0 1 0 # trailing comment\r\n#light 0 diffuse 0 0 0 1\n' >"$T/fmt.scene"
printf '\n# c\n0 0 0 0 0 1 # normal +z\r\n\n' >"$T/fmt.samples"
run eval "$T/fmt.scene" "$T/fmt.samples"
printf '0.84 0.84 0.84 1\n' >"$T/fmt.expect"
if [ "$rc" -eq 0 ] && msg=$(same_numbers "$T/out" "$T/fmt.expect"); then
    ok "comments, blank lines, tabs and CRLF are accepted"
else
    bad "comments/blank lines: status $rc $msg $(cat "$T/err")"
fi

# ---- scene errors (each with its line number) -----------------------------
scene_error unknown_statement 3 "unknown statement 'lihgt'" <<'EOF'
# a comment, then a blank line

lihgt 0 diffuse 1 1 1 1
EOF
scene_error unknown_light_word 2 "unknown light parameter 'difuse' (expected ambient, diffuse, specular, position, spot_direction, spot_exponent, spot_cutoff, attenuation)" <<'EOF'
light 0 position 0 0 1 0
light 0 difuse 1 1 1 1
EOF
scene_error unknown_material_word 1 "unknown material parameter 'shiny' (expected ambient, diffuse, specular, emission, ambient_and_diffuse, shininess)" <<'EOF'
material front shiny 3
EOF
scene_error unknown_model_word 2 "unknown model parameter 'two_sided' (expected ambient, local_viewer, two_side, color_control)" <<'EOF'

model two_sided 1
EOF
scene_error missing_parameter 1 "'material back' needs a parameter (ambient, diffuse, specular, emission, ambient_and_diffuse, shininess)" <<'EOF'
material back
EOF
scene_error light_no_parameter 1 "'light 0' needs a parameter (ambient, diffuse, specular, position, spot_direction, spot_exponent, spot_cutoff, attenuation)" <<'EOF'
light 0
EOF
scene_error light_8 2 "light number 8 is outside 0..7" <<'EOF'
light 7 diffuse 1 1 1 1
light 8 diffuse 1 1 1 1
EOF
scene_error light_not_integer 1 "light number '1.5' is not an integer 0..7" <<'EOF'
light 1.5 diffuse 1 1 1 1
EOF
scene_error light_negative 1 "light number '-1' is not an integer 0..7" <<'EOF'
light -1 diffuse 1 1 1 1
EOF
scene_error light_no_number 1 "'light' needs a light number 0..7" <<'EOF'
light
EOF
scene_error shininess_129 4 "shininess 129 is outside 0..128" <<'EOF'
material shininess 128
material shininess 0
# over
material front shininess 129
EOF
scene_error shininess_negative 1 "shininess -1 is outside 0..128" <<'EOF'
material shininess -1
EOF
scene_error spot_exponent_200 2 "spot_exponent 200 is outside 0..128" <<'EOF'
light 0 spot_exponent 128
light 0 spot_exponent 200
EOF
scene_error cutoff_95 3 "spot_cutoff 95 is outside 0..90 and not 180" <<'EOF'
light 0 spot_cutoff 90
light 0 spot_cutoff 0
light 0 spot_cutoff 95
EOF
scene_error cutoff_negative 1 "spot_cutoff -1 is outside 0..90 and not 180" <<'EOF'
light 0 spot_cutoff -1
EOF
scene_ok cutoff_180 <<'EOF'
light 0 spot_cutoff 45
light 0 spot_cutoff 180
EOF
scene_error attenuation_negative 2 "attenuation factor k1 -0.5 is negative (each factor must be >= 0)" <<'EOF'
light 2 position 0 0 1 1
light 2 attenuation 1 -0.5 0
EOF
scene_error attenuation_zero 1 "attenuation 0 0 0 is all zero (at least one factor must be > 0)" <<'EOF'
light 0 attenuation 0 0 0
EOF
scene_error attenuation_rounds_to_zero 2 "attenuation 0 0 0.000001 is all zero in Q16.16 (factors below 2^-17 round to 0)" <<'EOF'
light 0 position 0 0 1 1
light 0 attenuation 0 0 0.000001
EOF
scene_ok attenuation_small_ok <<'EOF'
light 0 attenuation 0 0 0.00001
EOF
scene_error missing_number 4 "'light 0 diffuse' needs 4 numbers, got 3" <<'EOF'
# three lines
# of comments
#
light 0 diffuse 1 1 1
EOF
scene_error extra_number 2 "'material shininess' needs 1 number, got 2" <<'EOF'
material diffuse 1 1 1 1
material shininess 10 20
EOF
scene_error extra_number_color 1 "'light 1 spot_direction' needs 3 numbers, got 4" <<'EOF'
light 1 spot_direction 0 0 -1 0
EOF
scene_error not_a_number 2 "model ambient: 'x' is not a number" <<'EOF'
model ambient 0.1 0.1 0.1 1
model ambient 0.2 0.2 x 1
EOF
scene_error not_a_number_suffix 1 "light 0 position: '1,5' is not a number" <<'EOF'
light 0 position 1,5 0 1 0
EOF
scene_error nan 2 "material emission: 'nan' is not a finite number" <<'EOF'
material emission 0 0 0 1
material emission 0 nan 0 1
EOF
scene_error inf 1 "material front diffuse: '-inf' is not a finite number" <<'EOF'
material front diffuse 1 -inf 1 1
EOF
scene_error huge 3 "light 0 position: '1e999' is not a finite number" <<'EOF'
light 0 position 0 0 1 0

light 0 position 1e999 0 1 0
EOF
scene_error hex 1 "light 0 spot_exponent: '0x10' is not a decimal number (hex is not accepted)" <<'EOF'
light 0 spot_exponent 0x10
EOF
scene_error value_40000 2 "light 0 position: value 40000 is beyond the Q16.16 range (|x| < 32768)" <<'EOF'
light 0 position 0 0 1 1
light 0 position 40000 0 1 1
EOF
scene_error value_minus_32768 1 "material ambient: value -32768 is beyond the Q16.16 range (|x| < 32768)" <<'EOF'
material ambient -32768 0 0 1
EOF
scene_ok value_32767_5 <<'EOF'
material emission 32767.5 -32767.5 0 1
EOF
scene_error local_viewer_2 1 "local_viewer 2 must be 0 or 1" <<'EOF'
model local_viewer 2
EOF
scene_error two_side_half 1 "two_side 0.5 must be 0 or 1" <<'EOF'
model two_side 0.5
EOF
scene_error color_control_bad 1 "color_control 'double' must be single or separate" <<'EOF'
model color_control double
EOF
scene_error color_control_missing 1 "'model color_control' needs one word (single or separate), got 0" <<'EOF'
model color_control
EOF
scene_error color_material_extra 1 "'color_material front diffuse' takes no argument, got '1'" <<'EOF'
color_material front diffuse 1
EOF
scene_error color_material_bad 1 "unknown color_material parameter 'shininess' (expected ambient, diffuse, ambient_and_diffuse, specular, emission, none)" <<'EOF'
color_material shininess
EOF
scene_error case_sensitive 1 "unknown statement 'Light'" <<'EOF'
Light 0 diffuse 1 1 1 1
EOF

# ---- sample errors (line numbers in the samples file) ----------------------
sample_error sample_missing_number "$FIX/default.scene" 3 "a sample needs 6 numbers (X Y Z NX NY NZ), got 5" <<'EOF'
0 0 0 0 0 1
# comment
0 0 0 0 1
EOF
sample_error sample_extra_number "$FIX/default.scene" 1 "a sample needs 6 numbers (X Y Z NX NY NZ), got 7" <<'EOF'
0 0 0 0 0 1 1
EOF
sample_error sample_color_without_cm "$FIX/default.scene" 1 "a sample needs 6 numbers (X Y Z NX NY NZ), got 10 (a vertex colour needs color_material in the scene)" <<'EOF'
0 0 0 0 0 1 1 1 1 1
EOF
sample_error sample_cm_count "$FIX/color_material.scene" 2 "a sample needs 6 numbers (X Y Z NX NY NZ) or 10 (X Y Z NX NY NZ R G B A), got 8" <<'EOF'
0 0 0 0 0 1 1 1 1 1
0 0 0 0 0 1 1 1
EOF
sample_error sample_not_a_number "$FIX/default.scene" 4 "'z' is not a number" <<'EOF'
0 0 0 0 0 1
0 0 0 0 0 1

0 0 z 0 0 1
EOF
sample_error sample_nan "$FIX/default.scene" 2 "'NaN' is not a finite number" <<'EOF'
0 0 0 0 0 1
0 0 0 NaN 0 1
EOF
sample_error sample_inf "$FIX/default.scene" 1 "'inf' is not a finite number" <<'EOF'
0 0 0 0 0 inf
EOF
sample_error sample_1e999 "$FIX/default.scene" 3 "'-1e999' is not a finite number" <<'EOF'


-1e999 0 0 0 0 1
EOF
sample_error sample_beyond_range "$FIX/default.scene" 1 "value 50000 is beyond the Q16.16 range (|x| < 32768)" <<'EOF'
50000 0 0 0 0 1
EOF

# ---- files that cannot be opened -----------------------------------------
run eval "$T/no-such.scene" "$T/one.samples"
expect_error "missing scene file" "$T/no-such.scene: cannot open: No such file or directory"
run eval "$FIX/default.scene" "$T/no-such.samples"
expect_error "missing samples file" "$T/no-such.samples: cannot open: No such file or directory"
mkdir "$T/dir.scene"
run eval "$T/dir.scene" "$T/one.samples"
expect_error "scene file is a directory" "$T/dir.scene: cannot read: Is a directory"
# a scene error is reported even when the samples are bad too
printf 'lihgt\n' >"$T/bad.scene"
run eval "$T/bad.scene" "$T/no-such.samples"
expect_error "scene checked first" "$T/bad.scene:1: unknown statement 'lihgt'"

# ---- usage --------------------------------------------------------------
for args in "" "frobnicate" "eval" "eval a b c"; do
    # shellcheck disable=SC2086
    run $args
    if [ "$rc" -eq 2 ] && [ ! -s "$T/out" ] && grep -q usage "$T/err"; then
        ok "usage error for '$args': status 2, usage on stderr"
    else
        bad "usage error for '$args': status $rc, stdout '$(cat "$T/out")', stderr '$(cat "$T/err")'"
    fi
done

echo "$checks checks, $fails failed"
[ "$fails" -eq 0 ]
