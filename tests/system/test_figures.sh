#!/bin/sh
# Every instruction count, size and stack depth quoted in README.md, docs/
# and the public headers equals today's measurement (tools/figures/), and
# docs/bench.md is what `make bench` writes today. make builds the
# measurements first (mk/figures.mk). Fails naming the file, what it says
# and what was measured; `make figures` rewrites them.
set -eu
sh tools/figures/figures.sh "${FXL_BUILD:-build}" check
