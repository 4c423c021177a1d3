#!/bin/sh
# No shared state: tests/system/test_threads.c (two threads lighting and
# rendering different scenes at once, compared with a one-thread run) built
# with ThreadSanitizer over the library's sources, so a race is a failure
# as well as a wrong bit. clang or gcc, whichever has the TSan runtime.
set -u
B=${FXL_BUILD:-build}
O=$B/threads; mkdir -p "$O"
for cc in clang gcc; do
    command -v $cc >/dev/null 2>&1 || continue
    if $cc -std=c11 -g -O1 -fsanitize=thread -Wall -Wextra -Werror -Iinclude \
        tests/system/test_threads.c src/*/*.c -lpthread -o "$O/test_threads" 2> "$O/build.log"; then
        TSAN_OPTIONS="halt_on_error=1 exitcode=66" setarch "$(uname -m)" -R "$O/test_threads"
        rc=$?
        [ $rc -eq 0 ] && echo "ok   ThreadSanitizer ($cc): no race reported"
        exit $rc
    fi
done
echo "FAIL no compiler could build with -fsanitize=thread:"; cat "$O/build.log"; exit 1
