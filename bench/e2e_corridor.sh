#!/usr/bin/env bash
# End-to-end timing: `vprbench eval` of hog + cohog on corridor, wall time of the whole command, median
# of N runs (default 3). Usage: bench/e2e_corridor.sh [BUILD_DIR] [RUNS]
# Needs shared/datasets/corridor beside the checkout (or $VPRBENCH_SHARED). Writes only under a temp dir.
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$here/build}"
runs="${2:-3}"
shared="${VPRBENCH_SHARED:-$here/../shared}"
dataset="$shared/datasets/corridor"
[[ -x "$build/vprbench" ]] || { echo "e2e_corridor: $build/vprbench not found (build the vprbench target)" >&2; exit 2; }
[[ -d "$dataset" ]] || { echo "e2e_corridor: $dataset not found (set VPRBENCH_SHARED)" >&2; exit 2; }
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
walls=()
for i in $(seq 1 "$runs"); do
  start=$(date +%s.%N)
  "$build/vprbench" eval --dataset "$dataset" --technique hog --technique cohog --protocol vprbench \
    --no-report --out "$tmp/run$i" > "$tmp/log$i" 2>&1 || { cat "$tmp/log$i" >&2; exit 1; }
  end=$(date +%s.%N)
  wall=$(echo "$end - $start" | bc -l)
  walls+=("$wall")
  printf 'run %d: %.2f s wall\n' "$i" "$wall"
done
median=$(printf '%s\n' "${walls[@]}" | sort -n | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR+1)/2] : (a[NR/2] + a[NR/2+1]) / 2}')
printf 'median of %d: %.2f s wall (hog + cohog on corridor; target <= 4.8 s, the original 38.6 s)\n' "$runs" "$median"
# The timings the run recorded (t_e, t_m) are in results.json.
results="$tmp/run1/results.json"
if [[ -f "$results" ]] && command -v /usr/bin/python3 > /dev/null; then
  /usr/bin/python3 - "$results" <<'PY' || true
import json, sys
doc = json.load(open(sys.argv[1]))
def walk(node):
    if isinstance(node, dict):
        if "timing" in node and isinstance(node["timing"], dict):
            print(node.get("technique", node.get("name", "?")), {k: v for k, v in node["timing"].items()})
        for v in node.values():
            walk(v)
    elif isinstance(node, list):
        for v in node:
            walk(v)
walk(doc)
PY
fi
