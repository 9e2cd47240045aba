"""Acceptance 4 of issue 14: vprbench.evaluate on a 2,760 x 27,592 float32 matrix from numpy against the CLI on the
same matrix (a ground-truth-only dataset + precomputed:scores.npy). Prints wall times and peak RSS of both.

  PYTHONPATH=build/python /usr/bin/python3 scripts/python-overhead.py [WORKDIR] [REPEATS]
"""
import os
import pathlib
import subprocess
import sys
import time

import numpy as np

import vprbench

Q, R = 2760, 27592
work = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "/tmp/vprbench_overhead")
repeats = int(sys.argv[2]) if len(sys.argv) > 2 else 2
binary = os.environ.get("VPRBENCH_BINARY", "build/vprbench")
work.mkdir(parents=True, exist_ok=True)
scores_file, dataset = work / "scores.npy", work / "gt_only"
rng = np.random.default_rng(0)
gt = [np.sort(rng.choice(R, size=5, replace=False)) for _ in range(Q)]
if not scores_file.exists():
    np.save(scores_file, rng.random((Q, R), dtype=np.float32))
    dataset.mkdir(exist_ok=True)
    (dataset / "ground_truth.csv").write_text(
        "query,refs\n" + "".join(f"{q},{' '.join(map(str, g))}\n" for q, g in enumerate(gt)))

cli_times, cli_rss = [], []
for i in range(repeats):
    out = work / f"cli_out{i}"
    subprocess.run(["rm", "-rf", str(out)], check=True)
    t0 = time.perf_counter()
    done = subprocess.run(["/usr/bin/time", "-f", "%M", binary, "eval", "--dataset", str(dataset), "--technique",
                           f"precomputed:{scores_file}", "--out", str(out), "--no-report", "--bootstrap", "0"],
                          capture_output=True, text=True, check=True)
    cli_times.append(time.perf_counter() - t0)
    cli_rss.append(int(done.stderr.strip().splitlines()[-1]) / 1024)

# vprbench.evaluate in a fresh process of its own, so that its peak RSS is that of the call alone (import, memory
# map, evaluate): no float64 copy of the matrix means a peak near the float32 file's size, not 3x it.
child = f"""
import json, resource, sys, time
import numpy as np, vprbench
gt = [np.array(list(map(int, l.split(",")[1].split())), dtype=np.int64)
      for l in open({str(dataset / 'ground_truth.csv')!r}).read().splitlines()[1:]]
scores = np.load({str(scores_file)!r}, mmap_mode="r")
times = []
for _ in range({repeats}):
    t0 = time.perf_counter()
    m = vprbench.evaluate(scores, gt, recall_at=None)
    times.append(time.perf_counter() - t0)
print(json.dumps({{"times": times, "rss": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024, "m": m}}, default=str))
"""
import json

done = subprocess.run([sys.executable, "-c", child], capture_output=True, text=True, check=True)
result = json.loads(done.stdout)
py_times, py_rss, m = result["times"], result["rss"], result["m"]
cli_metrics = json.loads((work / "cli_out0" / "results.json").read_text())["runs"][0]["metrics"]
same = all(str(m[k]) == str(v) for k, v in cli_metrics.items() if k not in ("recall_at_n", "undefined", "pcu", "rmf", "tmf"))
print(f"matrix {Q} x {R} float32 = {Q * R * 4 / 2**20:.0f} MiB; its float64 copy would be {Q * R * 8 / 2**20:.0f} MiB")
print(f"CLI eval (load .npy + rank + metrics + write results): min {min(cli_times):.2f} s of "
      f"{[round(t, 2) for t in cli_times]}, peak RSS {max(cli_rss):.0f} MiB")
print(f"vprbench.evaluate (memory-mapped .npy, own process): min {min(py_times):.2f} s of "
      f"{[round(t, 2) for t in py_times]}, peak RSS {py_rss:.0f} MiB")
print(f"ratio python/cli {min(py_times) / min(cli_times):.3f}; metrics equal to the CLI's: {same}")
