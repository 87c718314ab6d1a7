#!/usr/bin/env bash
# End-to-end: skelhex mesh SURFACE SKELETON, then ../shared/tools/hexcheck on the result.
# Usage: mesh_and_check.sh SKELHEX HEXCHECK OUT_DIR SURFACE [SKELETON]. Exit 77 (skip) when the data is absent.
set -u
skelhex=$1 hexcheck=$2 out=$3 surface=$4 skeleton=${5:-}
for f in "$surface" $skeleton "$hexcheck"; do
  [ -e "$f" ] || { echo "skipped: $f not found"; exit 77; }
done
/usr/bin/python3 -c 'import numpy, scipy' 2>/dev/null || { echo "skipped: python3-numpy/scipy missing"; exit 77; }
mkdir -p "$out"
name=$(basename "${surface%.*}")
"$skelhex" mesh "$surface" $skeleton -o "$out/$name.mesh" --stats "$out/$name.json" || exit 1
"$hexcheck" "$out/$name.mesh" --surface "$surface" --min-sj 0 --json "$out/$name.hexcheck.json" || exit 1
# The scaled Jacobian does not see a near-collapsed edge: bound the longest over the shortest
# edge of every hex (before the edge floors of untangling and optimisation, ARMADILLO had 1252;
# before the optimisation pushed the edges below their floor back up, tree3 had 69).
/usr/bin/python3 - "$out/$name.json" <<'EOF_PY'
import json, sys
ratio = json.load(open(sys.argv[1]))["edges"]["max_edge_ratio"]
print(f"largest edge ratio in a hex: {ratio:.1f}")
sys.exit(0 if ratio < 50 else 1)
EOF_PY
