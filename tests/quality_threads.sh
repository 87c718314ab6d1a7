#!/usr/bin/env bash
# skelhex quality gives the same report at 1 and 2 threads (and --threads is accepted).
# Usage: quality_threads.sh SKELHEX OUT_DIR SURFACE SKELETON
set -eu
skelhex=$1 out=$2 surface=$3 skeleton=$4
mkdir -p "$out"
"$skelhex" -q mesh "$surface" "$skeleton" -o "$out/tube.mesh" > /dev/null
for t in 1 2; do
  "$skelhex" -q quality "$out/tube.mesh" --surface "$surface" --threads "$t" --json "$out/quality.$t.json" > /dev/null
done
cmp "$out/quality.1.json" "$out/quality.2.json"
