"""Issue 13's scale benchmarks (docs/search.md), each as one command on a fresh build:

  /usr/bin/python3 bench/scale_search.py dense   WORK [--binary B] [--queries 2760 --refs 27592 --dims 4096]
  /usr/bin/python3 bench/scale_search.py million WORK [--binary B] [--queries 10000 --refs 1000000 --dims 512]
                                                  [--search exact --search 'faiss:IVF4096,Flat;nprobe=16;train=163840']
  /usr/bin/python3 bench/scale_search.py images  WORK [--binary B] [--before OLD_BINARY] [--count 3576]

dense/million: planted float32 descriptors (refs: unit Gaussian rows; query q: ref p(q) plus noise of the same
norm times 0.8, so that p(q) is its nearest ref by far under exact search), ground truth {p(q)}; `vprbench eval
--technique precomputed:DIR --no-report --bootstrap 0` under each --search. images: COUNT query and COUNT ref
640x480 JPEGs made from the corridor and Gardens Point images beside the checkout (shifted, scaled, noisy), frame
i matching ref i +- 2, evaluated with hog (and with --before's binary, for a before/after).

Prints per run: wall, peak RSS (from /usr/bin/time), every "vprbench phase:" line, the GEMM rate line, R@1/5/10.
Data is generated once into WORK and reused.
"""
import argparse
import json
import os
import pathlib
import re
import subprocess
import sys
import time

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parent.parent
SHARED = pathlib.Path(os.environ.get("VPRBENCH_SHARED", ROOT.parent / "shared"))


def write_ground_truth(folder, rows):
    folder.mkdir(parents=True, exist_ok=True)
    with open(folder / "ground_truth.csv", "w") as f:
        f.write("query,refs\n")
        for q, refs in enumerate(rows):
            f.write(f"{q},{' '.join(map(str, refs))}\n")


def planted(work, queries, refs, dims, seed=0):
    """WORK/descriptors/{query,ref}.npy and WORK/dataset/ground_truth.csv; made in chunks (1M x 512 is 2 GB)."""
    desc, dataset = work / "descriptors", work / "dataset"
    done = work / "planted.json"
    want = {"queries": queries, "refs": refs, "dims": dims, "seed": seed}
    if done.exists() and json.loads(done.read_text()) == want:
        return desc, dataset
    desc.mkdir(parents=True, exist_ok=True)
    rng = np.random.default_rng(seed)
    ref = np.lib.format.open_memmap(desc / "ref.npy", mode="w+", dtype=np.float32, shape=(refs, dims))
    chunk = max(1, (1 << 26) // dims)
    for start in range(0, refs, chunk):
        block = rng.standard_normal((min(chunk, refs - start), dims), dtype=np.float32)
        block /= np.linalg.norm(block, axis=1, keepdims=True)
        ref[start:start + len(block)] = block
    ref.flush()
    plant = rng.choice(refs, size=queries, replace=False) if queries <= refs else rng.integers(0, refs, queries)
    noise = rng.standard_normal((queries, dims), dtype=np.float32)
    noise *= 0.8 / np.linalg.norm(noise, axis=1, keepdims=True)
    np.save(desc / "query.npy", (np.asarray(ref[np.sort(plant)])[np.argsort(np.argsort(plant))] + noise)
            .astype(np.float32))
    del ref
    write_ground_truth(dataset, [[int(p)] for p in plant])
    done.write_text(json.dumps(want))
    return desc, dataset


def nordland_sized(work, count, seed=0):
    """WORK/images: COUNT query + COUNT ref 640x480 JPEGs, query i = ref i seen again (another crop, light, noise)."""
    import cv2  # python3-opencv

    dataset = work / "images"
    done = work / "images.json"
    if done.exists() and json.loads(done.read_text()) == {"count": count, "seed": seed}:
        return dataset
    sources = sorted((SHARED / "datasets" / "corridor").glob("*/*.jpg")) + sorted(
        (SHARED / "datasets" / "gardenspoint_day_cohog_thumbs").glob("*/*.jpg"))
    if not sources:
        sys.exit(f"scale_search.py: no corridor or gardens images under {SHARED / 'datasets'} (set VPRBENCH_SHARED)")
    rng = np.random.default_rng(seed)
    for side in ("query", "ref"):
        (dataset / side).mkdir(parents=True, exist_ok=True)
    for i in range(count):
        base = cv2.imread(str(sources[i % len(sources)]))
        big = cv2.resize(base, (800, 600), interpolation=cv2.INTER_CUBIC)
        place = np.random.default_rng(seed * 1_000_003 + i)  # what makes frame i its own place
        texture = place.normal(0, 18, (600, 800, 1)).astype(np.float32)
        for side in ("ref", "query"):
            dx, dy = (int(v) for v in rng.integers(0, 160, 2))
            crop = big[dy // 2:dy // 2 + 540, dx:dx + 640].astype(np.float32)
            crop += texture[dy // 2:dy // 2 + 540, dx:dx + 640]
            crop = crop * rng.uniform(0.7, 1.3) + rng.normal(0, 6, crop.shape)
            image = cv2.resize(np.clip(crop, 0, 255).astype(np.uint8), (640, 480))
            cv2.imwrite(str(dataset / side / f"{i}.jpg"), image, [cv2.IMWRITE_JPEG_QUALITY, 90])
    write_ground_truth(dataset, [list(range(max(0, i - 2), min(count, i + 3))) for i in range(count)])
    done.write_text(json.dumps({"count": count, "seed": seed}))
    return dataset


def run_eval(binary, dataset, technique, out, extra=()):
    subprocess.run(["rm", "-rf", str(out)], check=True)
    # An older binary (--before) may predate --bootstrap; statistics are off there anyway.
    help_text = subprocess.run([binary, "eval", "--help"], capture_output=True, text=True).stdout
    statistics = ["--bootstrap", "0"] if "--bootstrap" in help_text else []
    cmd = ["/usr/bin/time", "-f", "TIME %e %M %U %S", binary, "eval", "--dataset", str(dataset), "--technique",
           technique, "--out", str(out), "--no-report", *statistics, *extra]
    env = dict(os.environ, VPRBENCH_PHASES="1")
    start = time.perf_counter()
    done = subprocess.run(cmd, capture_output=True, text=True, env=env)
    wall = time.perf_counter() - start
    if done.returncode != 0:
        print(done.stderr[-3000:])
        sys.exit(f"scale_search.py: {' '.join(cmd)} failed ({done.returncode})")
    timing = [l for l in done.stderr.splitlines() if l.startswith("TIME ")][-1].split()
    # The sgemm reference is measured only for the rate line: its time is not part of the run.
    reference = sum(float(l.split()[-1]) for l in done.stderr.splitlines()
                    if l.startswith("vprbench phase: sgemm reference"))
    runs = json.loads((out / "results.json").read_text())["runs"]
    recall = {str(e["n"]): e["value"] for e in runs[0]["metrics"].get("recall_at_n", [])}
    return {
        "wall_s": wall - reference, "elapsed_s": float(timing[1]) - reference, "peak_rss_mb": int(timing[2]) / 1024,
        "cpu_s": float(timing[3]) + float(timing[4]),
        "phases": [l for l in done.stderr.splitlines() if l.startswith(("vprbench phase:", "vprbench rate:"))],
        "recall": {n: recall.get(n) for n in ("1", "5", "10")}, "search": runs[0].get("search"),
    }


def show(label, r, queries):
    recall = " ".join(f"R@{n} {v if v is None else round(v, 4)}" for n, v in r["recall"].items())
    print(f"== {label}: wall {r['elapsed_s']:.2f} s (the sgemm reference's time left out), CPU {r['cpu_s']:.1f} s, peak RSS {r['peak_rss_mb']:.0f} MiB, "
          f"{1e3 * r['elapsed_s'] / queries:.2f} ms per query; {recall}")
    for line in r["phases"]:
        print("   " + line)
    if r["search"]:
        s = r["search"]
        print(f"   search record: {s.get('backend')} {s.get('factory', '')} parameters {s.get('parameters')} "
              f"train {s.get('train_s')} s add {s.get('add_s')} s search {s.get('search_s')} s")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("case", choices=["dense", "million", "images"])
    parser.add_argument("work", type=pathlib.Path)
    parser.add_argument("--binary", default=str(ROOT / "build" / "vprbench"))
    parser.add_argument("--before", help="an older vprbench binary to run the same case with, for before/after")
    parser.add_argument("--queries", type=int)
    parser.add_argument("--refs", type=int)
    parser.add_argument("--dims", type=int)
    parser.add_argument("--count", type=int, default=3576)
    parser.add_argument("--search", action="append")
    parser.add_argument("--runs", type=int, default=1, help="repeat each run, report each")
    parser.add_argument("--prepare-only", action="store_true", help="make the data and stop")
    a = parser.parse_args()
    print(f"load average before: {os.getloadavg()}")
    if a.case == "images":
        dataset = nordland_sized(a.work, a.count)
        if a.prepare_only:
            return
        binaries = [("after", a.binary)] + ([("before", a.before)] if a.before else [])
        for _ in range(a.runs):
            for label, binary in binaries:
                show(f"{label} hog {a.count} x {a.count}", run_eval(binary, dataset, "hog", a.work / f"out_{label}"),
                     a.count)
        return
    defaults = {"dense": (2760, 27592, 4096), "million": (10000, 1000000, 512)}[a.case]
    q, r, d = a.queries or defaults[0], a.refs or defaults[1], a.dims or defaults[2]
    desc, dataset = planted(a.work, q, r, d)
    if a.prepare_only:
        return
    searches = a.search or ["exact"]
    binaries = [("after", a.binary)] + ([("before", a.before)] if a.before else [])
    for _ in range(a.runs):
        for search in searches:
            for label, binary in binaries:
                out = a.work / ("out_" + label + "_" + re.sub(r"[^A-Za-z0-9]+", "_", search))
                extra = [] if search == "exact" else ["--search", search]
                show(f"{label} {q} x {r} x {d} --search {search}", run_eval(binary, dataset, f"precomputed:{desc}",
                                                                           out, extra), q)
    print(f"load average after: {os.getloadavg()}")


if __name__ == "__main__":
    main()
