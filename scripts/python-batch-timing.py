"""encode vs encode_batch for a PyTorch model through vprbench.run (docs/python.md, "Batches"): the same ResNet-18
(torchvision, random weights, 224 x 224 input) run twice on a dataset, once with encode() per image and once with
encode_batch() on batches of BATCH images. Prints, for each: t_e (encode_s_per_image, per image; from batches the
batch's time divided by its size), encode_wall_s, the process CPU time of the run, the timing source, and whether
the metrics agree (batched convolutions round differently, so they may differ in the last digits).

  PYTHONPATH=build/python /usr/bin/python3 scripts/python-batch-timing.py [DATASET] [BATCH] [OUT]

DATASET defaults to ../shared/datasets/corridor; torch's own threads are set to 1, as the engine's t_e is
single-thread.
"""
import json
import pathlib
import resource
import sys
import time

import numpy as np
import torch
import torchvision

import vprbench

dataset = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "../shared/datasets/corridor")
batch = int(sys.argv[2]) if len(sys.argv) > 2 else 16
out = pathlib.Path(sys.argv[3] if len(sys.argv) > 3 else "/tmp/vprbench_batch_timing")
torch.set_num_threads(1)
torch.manual_seed(0)
net = torchvision.models.resnet18(weights=None).eval()
net.fc = torch.nn.Identity()


def tensor_of(image):
    x = torch.from_numpy(image).permute(2, 0, 1).float() / 255
    return torch.nn.functional.interpolate(x[None], size=(224, 224), mode="bilinear", align_corners=False)[0]


class ResNet:
    name = "resnet18"

    def encode(self, image):
        with torch.no_grad():
            return net(tensor_of(image)[None])[0]


class BatchedResNet(ResNet):
    batch_size = batch

    def encode_batch(self, images):
        with torch.no_grad():
            return net(torch.stack([tensor_of(image) for image in images]))


def cpu_s():
    usage = resource.getrusage(resource.RUSAGE_SELF)
    return usage.ru_utime + usage.ru_stime


rows = {}
for label, technique in (("encode", ResNet()), (f"encode_batch ({batch})", BatchedResNet())):
    cpu0, wall0 = cpu_s(), time.perf_counter()
    results = vprbench.run(datasets=[dataset], techniques=[technique], out=out / label.split()[0], report=False,
                           bootstrap=0, progress=False)
    wall, cpu = time.perf_counter() - wall0, cpu_s() - cpu0
    run = json.loads(open(results).read())["runs"][0]
    rows[label] = run
    t = run["timing"]
    images = run["dataset"]["queries"] + run["dataset"]["refs"]
    print(f"{label:20s} t_e {t['encode_s_per_image'] * 1e3:8.2f} ms  encode_wall {t['encode_wall_s']:7.2f} s  "
          f"run wall {wall:7.2f} s  run CPU {cpu:7.2f} s ({cpu / images * 1e3:.1f} ms per image)  "
          f"source: {t['source']}", flush=True)
(a, b) = rows.values()
keys = [k for k in a["metrics"] if k not in ("pcu", "rmf", "undefined", "recall_at_n")]
diff = max(abs((a["metrics"][k] or 0) - (b["metrics"][k] or 0)) for k in keys)
print(f"largest metric difference (timing metrics aside): {diff:.3g}; "
      f"t_e ratio batch/encode: {b['timing']['encode_s_per_image'] / a['timing']['encode_s_per_image']:.3f}")
