#!/bin/sh
# tests/oracle/test_osmesa_perturb.sh - proves that build/test_osmesa_compare can
# FAIL: the same comparison on a small subset (--scale 0.05) must pass
# unperturbed and fail (exit 1, "over budget") when fixlight is given
#   --perturb-light 0.02  a wrong light colour: light 0's diffuse and
#                         specular red + 0.02 in fixlight's scene only
#   --perturb-red 2       fixlight's red output + 2/255
# A run that fails for another reason (exit 2: OSMesa missing, usage) is a
# failure of this test too, so it never passes without OSMesa.
# Run from the repository root: sh tests/oracle/test_osmesa_perturb.sh
# OSMESA_COMPARE=path overrides the program.

LC_ALL=C
export LC_ALL
CMP=${OSMESA_COMPARE:-${BUILD:-build}/test_osmesa_compare}
SCALE=0.05
fails=0

if [ ! -x "$CMP" ]; then
    echo "FAIL $CMP is not built (OSMesa missing? apt-get install libosmesa6-dev)"
    exit 1
fi

T=$(mktemp "${TMPDIR:-/tmp}/osmesa_perturb.XXXXXX") || exit 1
trap 'rm -f "$T"' EXIT INT TERM

# run NAME EXPECTED_STATUS ARGS...: the status must match; prints the
# summary line and the number of categories over budget.
run() {
    name=$1 want=$2
    shift 2
    "$CMP" --scale $SCALE "$@" >"$T" 2>&1
    rc=$?
    summary=$(tail -n 1 "$T")
    over=$(grep -c '^   budget: FAIL' "$T")
    if [ $rc -eq 2 ] || grep -q 'cannot use OSMesa' "$T"; then
        cat "$T"
        echo "FAIL $name: the comparison could not run (exit $rc)"
        echo "     apt-get install libosmesa6-dev"
        fails=$((fails + 1))
    elif [ $rc -ne "$want" ]; then
        cat "$T"
        echo "FAIL $name: exit $rc, expected $want ($summary)"
        fails=$((fails + 1))
    elif [ "$want" -eq 1 ] && ! grep -q 'FAIL: fixlight vs OSMesa over budget' "$T"; then
        cat "$T"
        echo "FAIL $name: failed, but not on the fixlight vs OSMesa budget"
        fails=$((fails + 1))
    else
        echo "ok   $name: exit $rc, $over categories over budget ($summary)"
    fi
}

run "unperturbed" 0
run "wrong light colour (light 0 red + 0.02)" 1 --perturb-light 0.02
run "fixlight red + 2/255" 1 --perturb-red 2
# the typical category alone must catch the wrong light
run "wrong light colour, typical only" 1 --perturb-light 0.02 --category typical

[ $fails -eq 0 ] && echo PASS || { echo FAIL; exit 1; }
