#!/bin/sh
# tests/oracle/test_osmesa_dep.sh - OSMesa is a real dependency of `make test`: this
# check FAILS, saying how to install it, when the OSMesa test programs were
# built without it (mk/osmesa.mk builds failing stubs then) or when
# libOSMesa cannot be loaded at run time (a loader error alone would not
# say what to install). Run from the repository root.
LC_ALL=C
export LC_ALL
B=${BUILD:-build}
HINT="install OSMesa: apt-get install libosmesa6-dev (Debian; .ci/run does it via tools/install-deps.sh)"
fails=0
for p in "$B/test_osmesa" "$B/test_osmesa_compare"; do
    if [ ! -x "$p" ]; then
        echo "FAIL $p is not built - $HINT"
        fails=$((fails + 1))
        continue
    fi
    if ! command -v ldd >/dev/null 2>&1; then
        echo "ok   $p built (no ldd to check its libraries)"
        continue
    fi
    libs=$(ldd "$p" 2>&1)
    if printf '%s\n' "$libs" | grep -q 'not found'; then
        printf '%s\n' "$libs" | grep 'not found'
        echo "FAIL $p: a library cannot be loaded - $HINT"
        fails=$((fails + 1))
    elif printf '%s\n' "$libs" | grep -q 'libOSMesa'; then
        echo "ok   $p loads $(printf '%s\n' "$libs" | grep -o 'libOSMesa[^ ]*' | head -n 1)"
    else
        echo "FAIL $p is not linked with libOSMesa (built without OSMesa) - $HINT"
        fails=$((fails + 1))
    fi
done
[ $fails -eq 0 ] && echo PASS || { echo FAIL; exit 1; }
