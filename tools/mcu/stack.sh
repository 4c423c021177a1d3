#!/bin/sh
# stack.sh BUILD : `make stack`. The worst-case stack depth of every public
# library function, from GCC's call graph (-fcallgraph-info=su, nothing
# runs): the library is built for Cortex-M0+ (-Os and -O2), Cortex-M4 and
# RV32IMAC (-O2) into BUILD/stack/<core><opt>/, and tools/mcu/stack.py adds
# up the frames along the deepest call chain below each function.
# Prints one table per build, then "STACK <core><opt> <function> <bytes>"
# lines that tools/figures/figures.sh reads.
set -eu
B=$1
O=$B/stack; mkdir -p "$O"
# the public API: every fxl_ function declared in include/fixlight/*.h
grep -ho '\bfxl_[a-z0-9_]*[ ]*(' include/fixlight/*.h | tr -d ' (' | sort -u > "$O/public.txt"
for b in cortex-m0plus:-Os cortex-m0plus:-O2 cortex-m4:-O2 rv32imac:-O2; do
    c=${b%%:*}; o=${b#*:}; d=$O/$c$o
    make --no-print-directory -s MCU=$c BUILD=$d OPT=$o CFLAGS="-fcallgraph-info=su" lib >/dev/null
    echo "$c $o (bytes of stack below the call; library frames only):"
    python3 tools/mcu/stack.py --only "$O/public.txt" --indirect tools/mcu/stack_indirect.txt "$d/lib" > "$O/$c$o.txt"
    cat "$O/$c$o.txt"
    awk -v b="$c$o" '{ print "STACK", b, $1, $2 }' "$O/$c$o.txt" >> "$O/stack.tab.new"
    echo
done
mv "$O/stack.tab.new" "$O/stack.tab"
echo "+callback: add the flush callback's own stack. Not counted: libgcc's"
echo "helpers called without a call-graph edge (64-bit division and shifts)."
