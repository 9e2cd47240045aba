#!/usr/bin/env bash
# End to end, side by side: the original VPR-Bench (its own evaluate_vpr_techniques loop, Python 3, CoHOG's
# Cython hog.pyx compiled; shared/peer/vprbench_original) and `vprbench eval --technique hog --technique cohog
# --protocol vprbench` WITH the report, on corridor, alternating run by run in one script so that both see
# the same machine load. Prints each run's wall (and CPU) time, the medians, their ratio, the load average,
# and our phases (VPRBENCH_PHASES: technique = decode + encode + t_m sampling, then matching and ranking,
# metrics, statistics, results.json, summaries, report; encode / match / decode walls from results.json).
# Usage: bench/e2e_corridor.sh [BUILD_DIR] [RUNS] [--no-original]
# Needs shared/datasets/corridor beside the checkout (or $VPRBENCH_SHARED); for the original, the Debian
# packages cython3, python3-dev, python3-opencv and python3-skimage. Writes only under a temp dir.
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$here/build}"
runs="${2:-3}"
with_original=1
[[ "${3:-}" == "--no-original" ]] && with_original=0
shared="${VPRBENCH_SHARED:-$here/../shared}"
dataset="$shared/datasets/corridor"
peer="$shared/peer/vprbench_original"
[[ -x "$build/vprbench" ]] || { echo "e2e_corridor: $build/vprbench not found (build the vprbench target)" >&2; exit 2; }
[[ -d "$dataset" ]] || { echo "e2e_corridor: $dataset not found (set VPRBENCH_SHARED)" >&2; exit 2; }
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
if ((with_original)); then
  [[ -d "$peer" ]] || { echo "e2e_corridor: $peer not found (or pass --no-original)" >&2; exit 2; }
  bash "$peer/build.sh" "$peer/original" "$tmp/original" > "$tmp/original_build.log" 2>&1 ||
    { cat "$tmp/original_build.log" >&2; exit 1; }
fi
median() { sort -n | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR+1)/2] : (a[NR/2] + a[NR/2+1]) / 2}'; }
ours=() cpus=() originals=() orig_cpus=()
for i in $(seq 1 "$runs"); do
  if ((with_original)); then
    wall=$(/usr/bin/time -f '%U %S' -o "$tmp/orig_cpu$i" /usr/bin/python3 "$peer/run_peer.py" "$tmp/original" \
           "$dataset" "$tmp/orig$i" HOG CoHOG 2> "$tmp/orig_log$i" | tail -1) || { cat "$tmp/orig_log$i" >&2; exit 1; }
    originals+=("$wall")
    orig_cpus+=("$(awk '{print $1 + $2}' "$tmp/orig_cpu$i")")
    rm -rf "$tmp/orig$i"
    printf 'run %d: original %.2f s wall, %.2f s CPU\n' "$i" "$wall" "${orig_cpus[-1]}"
  fi
  start=$(date +%s.%N)
  VPRBENCH_PHASES=1 /usr/bin/time -f '%U %S' -o "$tmp/cpu$i" "$build/vprbench" eval --dataset "$dataset" \
    --technique hog --technique cohog --protocol vprbench --out "$tmp/run$i" > "$tmp/log$i" 2>&1 ||
    { cat "$tmp/log$i" >&2; exit 1; }
  end=$(date +%s.%N)
  wall=$(echo "$end - $start" | bc -l)
  cpu=$(awk '{print $1 + $2}' "$tmp/cpu$i")
  ours+=("$wall")
  cpus+=("$cpu")
  printf 'run %d: vprbench eval (with report) %.2f s wall, %.2f s CPU\n' "$i" "$wall" "$cpu"
done
ours_median=$(printf '%s\n' "${ours[@]}" | median)
printf 'vprbench median of %d: %.2f s wall, %.2f s CPU (hog + cohog on corridor, report included)\n' "$runs" \
  "$ours_median" "$(printf '%s\n' "${cpus[@]}" | median)"
if ((with_original)); then
  orig_median=$(printf '%s\n' "${originals[@]}" | median)
  orig_cpu_median=$(printf '%s\n' "${orig_cpus[@]}" | median)
  ours_cpu_median=$(printf '%s\n' "${cpus[@]}" | median)
  printf 'original median of %d: %.2f s wall, %.2f s CPU; ratio %.1fx wall, %.1fx CPU\n' "$runs" "$orig_median" \
    "$orig_cpu_median" "$(echo "$orig_median / $ours_median" | bc -l)" "$(echo "$orig_cpu_median / $ours_cpu_median" | bc -l)"
fi
printf 'load average at the end: %s\n' "$(cut -d' ' -f1-3 /proc/loadavg)"
# Our phases, run 1 (wall seconds, as VPRBENCH_PHASES printed them) and the timings results.json records.
echo "phases of run 1 (wall s):"
grep '^vprbench phase: ' "$tmp/log1" | sed 's/^vprbench phase: /  /'
# What no phase covers: from main's return to the end of the process (destructors, unmapping, thread joins).
awk -v wall="${ours[0]}" '/^vprbench phase: start-up/ {s = $NF} /^vprbench phase: command/ {c = $NF}
  END {if (s != "" && c != "") printf "  exit (return from main to the end of the process) %.4f\n", wall - s - c}' "$tmp/log1"
results="$tmp/run1/results.json"
if [[ -f "$results" ]]; then
  /usr/bin/python3 - "$results" <<'PY' || true
import json, sys
doc = json.load(open(sys.argv[1]))
for run in doc.get("runs", []):
    t = run.get("timing", {})
    name = run.get("technique", {}).get("name", "?")
    ms = lambda k: f"{t[k] * 1e3:.3g} ms" if t.get(k) is not None else "-"
    s = lambda k: f"{t[k]:.3f} s" if t.get(k) is not None else "-"
    print(f"  {name}: encode wall {s('encode_wall_s')}, match wall {s('match_wall_s')}, t_e {ms('encode_s_per_image')}, "
          f"decode {ms('decode_s_per_image')}/image, t_m {ms('match_s_per_pair')}/pair "
          f"(float64 {ms('match_s_per_pair_float64')})")
PY
fi
