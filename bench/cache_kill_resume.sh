#!/usr/bin/env bash
# Issue 13's kill test (docs/cache.md): an eval --cache of DATASET is killed (SIGKILL) at KILLS random points of its
# encoding, then run to the end; its metrics and per-query CSV must equal an uninterrupted run's, byte for byte once
# timings are left out. Prints where each kill landed (chunks committed) and the verdict.
#   bench/cache_kill_resume.sh BUILD/vprbench DATASET [TECHNIQUE=hog] [KILLS=3] [WORK=/tmp/cache_kill]
set -euo pipefail
vprbench=$1
dataset=$2
technique=${3:-hog}
kills=${4:-3}
work=${5:-/tmp/cache_kill}
rm -rf "$work"
mkdir -p "$work"
run() { "$vprbench" eval --no-report --bootstrap 0 --dataset "$dataset" --technique "$technique" "$@"; }
start=$(date +%s.%N)
run --out "$work/whole" 2>"$work/whole.log" >/dev/null
full_s=$(echo "$(date +%s.%N) - $start" | bc)
echo "uninterrupted eval: ${full_s} s"
chunks() { find "$work/cache" -name '*.json' ! -name key.json 2>/dev/null | wc -l; }
for k in $(seq "$kills"); do
  run --cache "$work/cache" --out "$work/killed$k" 2>"$work/killed$k.log" >/dev/null &
  pid=$!
  # A random point within the first 90% of an uninterrupted encode.
  delay=$(/usr/bin/python3 -c "import random; print(round(random.uniform(0.5, 0.9 * $full_s * 0.6), 2))")
  sleep "$delay"
  kill -9 "$pid" 2>/dev/null && echo "kill $k after ${delay} s: $(chunks) chunks committed" || echo "kill $k: the run had finished"
  wait "$pid" 2>/dev/null || true
done
run --cache "$work/cache" --out "$work/resumed" 2>"$work/resumed.log" >/dev/null
grep "read from the cache" "$work/resumed.log"
/usr/bin/python3 - "$work" <<'PY'
import json, sys, pathlib
work = pathlib.Path(sys.argv[1])
a, b = (json.loads((work / o / "results.json").read_text())["runs"] for o in ("whole", "resumed"))
same = len(a) == len(b)
for ra, rb in zip(a, b):
    same &= ra["metrics"] == rb["metrics"]
    same &= (work / "whole" / ra["per_query_csv"]).read_bytes() == (work / "resumed" / rb["per_query_csv"]).read_bytes()
print("results equal an uninterrupted run's (metrics, per-query CSV):", "yes" if same else "NO")
sys.exit(0 if same else 1)
PY
