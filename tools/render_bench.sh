#!/bin/sh
# tools/render_bench.sh - render time and memory of each example scene
# (docs/render.md). Median wall time of RUNS runs of `host_sim render`
# (whole process: parse, mesh generation, render, PPM write); the library's
# RAM at band heights 1 and 16 from --stats; the process's peak RSS from
# /usr/bin/time -v when present. Usage: sh tools/render_bench.sh [RUNS]
set -u
HS=${HOST_SIM:-build/host_sim}
RUNS=${1:-9}
T=$(mktemp -d "${TMPDIR:-/tmp}/render_bench.XXXXXX") || exit 1
trap 'rm -rf "$T"' EXIT
echo "| scene | size | vertices / triangles | shading | median ms ($RUNS runs) | library RAM, band 1 | library RAM, band 16 | peak RSS band 1 / 16 |"
echo "|---|---|---|---|---|---|---|---|"
for s in scenes/*.scene; do
    n=$(basename "$s" .scene)
    times=""
    i=0
    while [ $i -lt "$RUNS" ]; do
        t0=$(date +%s%N)
        "$HS" render "$s" -o "$T/o.ppm" 2>/dev/null || { echo "render $s failed" >&2; exit 1; }
        t1=$(date +%s%N)
        times="$times $(( (t1 - t0) / 1000 ))"
        i=$((i + 1))
    done
    med=$(printf '%s\n' $times | sort -n | awk '{a[NR]=$1} END {printf "%.1f", a[int((NR+1)/2)]/1000}')
    st1=$("$HS" render "$s" -o "$T/o.ppm" --band-height 1 --stats 2>&1)
    st16=$("$HS" render "$s" -o "$T/o.ppm" --band-height 16 --stats 2>&1)
    size=$(echo "$st1" | sed -n 's/.*: \([0-9]*x[0-9]*\),.*/\1/p')
    vt=$(echo "$st1" | sed -n 's/.* \([0-9]*\) vertices, \([0-9]*\) triangles.*/\1 \/ \2/p')
    ram1=$(echo "$st1" | sed -n 's/.*RAM: \(.*\) bytes/\1/p')
    ram16=$(echo "$st16" | sed -n 's/.*= \([0-9]*\) bytes/\1/p')
    shade=$(sed -n 's/^shading \([a-z]*\).*/\1/p' "$s" | tail -n 1)
    rss="-"
    if [ -x /usr/bin/time ]; then
        r1=$(/usr/bin/time -v "$HS" render "$s" -o "$T/o.ppm" --band-height 1 2>&1 | sed -n 's/.*Maximum resident set size (kbytes): //p')
        r16=$(/usr/bin/time -v "$HS" render "$s" -o "$T/o.ppm" --band-height 16 2>&1 | sed -n 's/.*Maximum resident set size (kbytes): //p')
        rss="$r1 / $r16 KiB"
    fi
    echo "| $n | $size | $vt | ${shade:-gouraud} | $med | $ram1 | $ram16 | $rss |"
done
