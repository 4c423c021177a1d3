#!/bin/sh
# The library's global symbols: every one is either public API (an fxl_
# name declared in include/fixlight/*.h) or internal with the fxli_ prefix,
# so a firmware engineer can tell them apart and nothing internal reads
# like API; and every public declaration is defined.
set -eu
B=${FXL_BUILD:-build}
lib=$B/libfixlight.a
[ -f "$lib" ] || { echo "FAIL $lib missing"; exit 1; }
tmp=$B/symbols; mkdir -p "$tmp"
# (a sanitized build adds the sanitizers' own symbols: __odr_asan.NAME etc.)
nm -g --defined-only "$lib" | awk 'NF == 3 && $2 ~ /[TDRB]/ && $3 !~ /^__(odr_asan|asan|ubsan|tsan|sancov)/ {print $3}' | sort -u > "$tmp/defined"
# declarations: a name followed by '(' at the start of a declaration line or
# after a return type (not the ones in comments: those lines start with *)
grep -hv '^ *\*\|^/\*\*' include/fixlight/*.h | grep -o '\bfxl_[a-z0-9_]*(' | tr -d '(' | sort -u > "$tmp/declared"
rc=0
bad=$(grep -v '^fxli_' "$tmp/defined" | comm -23 - "$tmp/declared" | tr '\n' ' ')
[ -z "$bad" ] || { echo "FAIL internal symbols without the fxli_ prefix: $bad"; rc=1; }
leak=$(grep '^fxli_' "$tmp/defined" | grep -F -x -f - "$tmp/declared" | tr '\n' ' ' || true)
[ -z "$leak" ] || { echo "FAIL fxli_ names declared in public headers: $leak"; rc=1; }
missing=$(comm -13 "$tmp/defined" "$tmp/declared" | tr '\n' ' ')
[ -z "$missing" ] || { echo "FAIL declared in include/ but not defined: $missing"; rc=1; }
other=$(grep -v '^fxli\?_' "$tmp/defined" | tr '\n' ' ' || true)
[ -z "$other" ] || { echo "FAIL symbols outside the fxl_/fxli_ namespaces: $other"; rc=1; }
[ $rc -ne 0 ] || echo "ok   $(wc -l < "$tmp/declared") public functions, $(grep -c '^fxli_' "$tmp/defined") internal fxli_ symbols, nothing else"
exit $rc
