#!/usr/bin/env bash
# Tries docs/techniques.md's PyTorch export recipes end to end on corridor, with random weights:
#   scripts/torch_recipes.sh OUT_DIR [MODEL...]      (cosplace, mixvpr, vit_boq, vit_cls; default all)
# exports each model (scripts/torch_recipes.py; a model already in OUT_DIR is kept), runs `vprbench eval` with torchscript: and with cnn: on the ONNX
# export (whose graph vprbench normalises), compares each score matrix with torch's own (max |difference|) and
# prints t_e (encode_s_per_image) per backend. A backend that cannot load a model prints its one-line error.
set -euo pipefail
cd "$(dirname "$0")/.."
out=$(realpath -m "$1")
shift
models=("$@")
((${#models[@]})) || models=(cosplace mixvpr vit_boq vit_cls)
mkdir -p "$out"
# Models exported earlier into OUT (their torch scores are there) are not exported again.
missing=()
for m in "${models[@]}"; do [[ -f "$out/${m}_torch_scores.npy" ]] || missing+=("$m"); done
if ((${#missing[@]})); then
  /usr/bin/python3 scripts/torch_recipes.py "$out" "${missing[@]}" 2> "$out/export.log"
fi
imagenet="mean=0.485/0.456/0.406,std=0.229/0.224/0.225"
declare -A size=([cosplace]=224x224 [mixvpr]=320x320 [vit_boq]=224x224 [vit_cls]=224x224)
for m in "${models[@]}"; do
  for backend in torchscript cnn; do
    file="$out/$m.pt"
    [[ $backend == cnn ]] && file="$out/$m.onnx"
    spec="$backend:model=$file,size=${size[$m]},$imagenet"
    run="$out/eval_${m}_$backend"
    rm -rf "$run"
    if build/vprbench eval --dataset ../shared/datasets/corridor --technique "$spec" --out "$run" --save-scores \
      > "$run.log" 2>&1; then
      /usr/bin/python3 - "$run" "$out/${m}_torch_scores.npy" "$m" "$backend" <<'PY'
import glob, json, sys
import numpy as np
run, want, model, backend = sys.argv[1:]
got = np.load(glob.glob(run + "/scores/*/*.npy")[0]).astype(np.float64)
timing = json.load(open(run + "/results.json"))["runs"][0]["timing"]
load = timing.get("model_load_s")
print("%-8s %-12s max|scores - torch| %.2e   t_e %.1f ms   model_load %s" %
      (model, backend, np.abs(got - np.load(want)).max(), 1e3 * timing["encode_s_per_image"],
       "%.2f s" % load if load is not None else "not recorded"))
PY
    else
      echo "$m $backend: $(grep 'error:' "$run.log" | tail -1)"
    fi
  done
done
