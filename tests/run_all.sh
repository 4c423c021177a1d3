#!/bin/sh
# Runs every test runner given as an argument (an executable or a .sh
# script), prints each one's result and a summary, exits non-zero if any
# failed. Each result line gives the runner's wall time, to keep the
# suite inside its time budget (README: make check < 30 s, make test < 10 min).
pass=0; fail=0; failed=""
now() { date +%s%N 2>/dev/null | awk '{ printf "%.1f", $1 / 1e9 }'; }
for t in "$@"; do
    echo "=== $t"
    t0=$(now)
    case "$t" in
        *.sh) sh "$t" ;;
        *) "$t" ;;
    esac
    rc=$?
    dt=$(awk -v a="$t0" -v b="$(now)" 'BEGIN { printf "%.1f", b - a }')
    if [ $rc -eq 0 ]; then pass=$((pass+1)); echo "--- PASS $t (${dt} s)";
    else fail=$((fail+1)); failed="$failed $t"; echo "--- FAIL $t (exit $rc, ${dt} s)"; fi
done
echo "=== summary: $pass passed, $fail failed"
[ $fail -eq 0 ] || { echo "failed:$failed"; exit 1; }
