#!/bin/sh
# Every instruction count, size and stack depth quoted in README.md, docs/
# and the public headers equals today's measurement (tools/figures/), and
# docs/bench.md is what `make bench` writes today. make builds the
# measurements first (mk/figures.mk). Fails naming the file, what it says
# and what was measured; `make figures` rewrites them.
# First, tools/mcu/stack.py on a call graph whose answer is known.
set -eu
B=${FXL_BUILD:-build}
t=$B/stack-selftest; rm -rf "$t"; mkdir -p "$t/sub"
cat > "$t/sub/x.ci" <<'CI'
graph: { title: "x.c"
node: { title: "api_a" label: "api_a\nx.c:1:1\n16 bytes (static)" }
node: { title: "x.c:b" label: "b\nx.c:2:1\n32 bytes (static)" }
node: { title: "x.c:c" label: "c\nx.c:3:1\n8 bytes (static)" }
node: { title: "x.c:d" label: "d\nx.c:4:1\n100 bytes (static)" }
node: { title: "memcpy" label: "__builtin_memcpy\n<built-in>" shape : ellipse }
edge: { sourcename: "api_a" targetname: "x.c:b" }
edge: { sourcename: "x.c:b" targetname: "x.c:c" }
edge: { sourcename: "x.c:b" targetname: "memcpy" }
edge: { sourcename: "api_a" targetname: "x.c:d" }
edge: { sourcename: "x.c:d" targetname: "__indirect_call" }
}
CI
got=$(python3 tools/mcu/stack.py "$t" | awk '$1 == "api_a" {print $2, $4}')
[ "$got" = "116 +callback" ] || { echo "FAIL stack.py self-test: api_a gives '$got', want '116 +callback' (16 + 100, and the callback flagged)"; exit 1; }
echo 'edge: { sourcename: "x.c:c" targetname: "api_a" }' >> "$t/sub/x.ci"
if python3 tools/mcu/stack.py "$t" >/dev/null 2>&1; then echo "FAIL stack.py self-test: recursion not refused"; exit 1; fi
echo 'edge: { sourcename: "x.c:c" targetname: "__indirect_call" }' > "$t/sub/y.ci"
if python3 tools/mcu/stack.py --indirect /dev/null "$t" >/dev/null 2>&1; then echo "FAIL stack.py self-test: an unlisted call through a pointer not refused"; exit 1; fi
echo "ok   stack.py self-test (deepest chain 116 B, callback flagged, recursion and unlisted pointer calls refused)"
# every function of the pixel-format table is a listed target of a pointer call
tab=$(sed -n '/^static const fxli_format formats/,/^};/p' src/raster/fxl_format.c | tail -n +2 | grep -o 'fxli_[a-z0-9_]*' | sort -u)
[ -n "$tab" ] || { echo "FAIL the pixel-format table of src/raster/fxl_format.c was not found"; exit 1; }
for f in $tab; do
    grep -q "[: ]$f\b" tools/mcu/stack_indirect.txt || { echo "FAIL $f (src/raster/fxl_format.c's table) is not in tools/mcu/stack_indirect.txt: make stack would not count it"; exit 1; }
done
echo "ok   the $(echo $tab | wc -w) functions of the pixel-format table are in tools/mcu/stack_indirect.txt"
sh tools/figures/figures.sh "$B" check
# README's accuracy table equals build/test_accuracy's output today
"$B/test_accuracy" > "$B/figures/accuracy.txt" 2>&1 || true
awk '$NF == "ok" && NF == 7 {print $1, $2, $3, $4, $5, $6}' "$B/figures/accuracy.txt" > "$B/figures/acc_measured"
grep -E '^\| [a-z_]+ \| [0-9]+ \| [0-9]+ \| [0-9.]+ \| [0-9.]+ \| [0-9.]+ % \|' README.md | tr -d '|%' |
    awk '{print $1, $2, $3, $4, $5, $6}' > "$B/figures/acc_readme"
if [ ! -s "$B/figures/acc_measured" ] || ! cmp -s "$B/figures/acc_measured" "$B/figures/acc_readme"; then
    echo "FAIL README's accuracy table differs from build/test_accuracy (measured < > README):"
    diff "$B/figures/acc_measured" "$B/figures/acc_readme"; exit 1
fi
echo "ok   README's accuracy table ($(wc -l < "$B/figures/acc_measured") categories) equals build/test_accuracy"
