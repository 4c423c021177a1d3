#!/bin/sh
# tests/check_sanitizers.sh CANARY - runs a sanitized build's
# sanitize_canary in every mode: each UB mode must die with a sanitizer
# report (non-zero status, "runtime error" or "AddressSanitizer" on stderr),
# mode none must pass. Proves -fsanitize=... is really in effect.
C=${1:?usage: check_sanitizers.sh CANARY}
fails=0
for mode in overflow shift index; do
    err=$("$C" "$mode" 2>&1 >/dev/null)
    rc=$?
    if [ "$rc" -ne 0 ] && printf '%s' "$err" | grep -Eq 'runtime error|AddressSanitizer'; then
        echo "ok   canary $mode trapped: $(printf '%s' "$err" | grep -Em1 'runtime error|AddressSanitizer' | sed 's/^.*: runtime error/runtime error/')"
    else
        echo "FAIL canary $mode was not trapped (status $rc): $err"
        fails=$((fails + 1))
    fi
done
if "$C" none >/dev/null 2>&1; then echo "ok   canary none passes"; else echo "FAIL canary none"; fails=$((fails + 1)); fi
[ "$fails" -eq 0 ]
