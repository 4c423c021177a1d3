#!/bin/sh
# Runs every test runner given as an argument (an executable or a .sh
# script), prints each one's result and a summary, exits non-zero if any
# failed.
pass=0; fail=0; failed=""
for t in "$@"; do
    echo "=== $t"
    case "$t" in
        *.sh) sh "$t" ;;
        *) "$t" ;;
    esac
    rc=$?
    if [ $rc -eq 0 ]; then pass=$((pass+1)); echo "--- PASS $t";
    else fail=$((fail+1)); failed="$failed $t"; echo "--- FAIL $t (exit $rc)"; fi
done
echo "=== summary: $pass passed, $fail failed"
[ $fail -eq 0 ] || { echo "failed:$failed"; exit 1; }
