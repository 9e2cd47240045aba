#!/usr/bin/python3
"""The export recipes of docs/techniques.md, tried end to end with random weights (no downloads).

Usage: /usr/bin/python3 scripts/torch_recipes.py [--export-only] OUT_DIR [MODEL...]    (MODEL: cosplace, mixvpr, vit_boq, vit_cls; default all)

For each model: OUT_DIR/NAME.pt (torch.jit.trace + torch.jit.save, for torchscript:), OUT_DIR/NAME.onnx
(torch.onnx.export at opset 13, for cnn:), and OUT_DIR/NAME_torch_scores.npy, torch's own similarity matrix on
shared/datasets/corridor (query x ref dot products of its descriptors), the images pre-processed here with cv2
(bilinear resize to the model's size, RGB, /255, ImageNet mean/std) to compare with vprbench's
`eval --save-scores` (scripts/torch_recipes.sh does both); --export-only writes the two model files alone. Needs python3-torch, python3-torchvision,
python3-opencv.
"""
import glob
import os
import sys

import cv2
import numpy as np
import torch
import torch.nn as nn
import torch.nn.functional as F
import torchvision

MEAN = np.array([0.485, 0.456, 0.406], np.float32)
STD = np.array([0.229, 0.224, 0.225], np.float32)


class GeM(nn.Module):
    def __init__(self, p=3.0, eps=1e-6):
        super().__init__()
        self.p, self.eps = nn.Parameter(torch.ones(1) * p), eps

    def forward(self, x):
        return F.avg_pool2d(x.clamp(min=self.eps).pow(self.p), (x.size(-2), x.size(-1))).pow(1.0 / self.p)


class CosPlace(nn.Module):
    """CosPlace / EigenPlaces: ResNet-50 to layer4, GeM, FC to 512, L2 (the published heads)."""

    def __init__(self, dim=512):
        super().__init__()
        resnet = torchvision.models.resnet50(weights=None)
        self.backbone = nn.Sequential(*list(resnet.children())[:-2])
        self.gem, self.fc = GeM(), nn.Linear(2048, dim)

    def forward(self, x):
        return F.normalize(self.fc(self.gem(self.backbone(x)).flatten(1)), p=2, dim=1)


class FeatureMixerLayer(nn.Module):
    def __init__(self, in_dim, mlp_ratio=1):
        super().__init__()
        self.mix = nn.Sequential(nn.LayerNorm(in_dim), nn.Linear(in_dim, in_dim * mlp_ratio), nn.ReLU(),
                                 nn.Linear(in_dim * mlp_ratio, in_dim))

    def forward(self, x):
        return x + self.mix(x)


class MixVPR(nn.Module):
    """MixVPR (Ali-bey et al. 2023): ResNet-50 cut after layer3 (1024 x 20 x 20 at 320x320), 4 feature-mixer
    layers over the flattened map, channel projection 1024 -> 1024, row projection 400 -> 4, L2: 4096 dims."""

    def __init__(self, hw=400, channels=1024, out_channels=1024, out_rows=4, depth=4):
        super().__init__()
        resnet = torchvision.models.resnet50(weights=None)
        self.backbone = nn.Sequential(*list(resnet.children())[:-3])
        self.mix = nn.Sequential(*[FeatureMixerLayer(hw) for _ in range(depth)])
        self.channel_proj, self.row_proj = nn.Linear(channels, out_channels), nn.Linear(hw, out_rows)

    def forward(self, x):
        x = self.mix(self.backbone(x).flatten(2))
        x = self.row_proj(self.channel_proj(x.permute(0, 2, 1)).permute(0, 2, 1))
        return F.normalize(x.flatten(1), p=2, dim=-1)


class VitBoQ(nn.Module):
    """A DINOv2-style ViT backbone (torchvision's ViT-B/16 encoder: its patch tokens) with BoQ-like pooling
    (Ali-bey et al. 2024): 64 learned queries cross-attend to the tokens, a linear map, flatten, L2."""

    def __init__(self, queries=64, dim=768, out=32):
        super().__init__()
        self.vit = torchvision.models.vit_b_16(weights=None)
        self.queries = nn.Parameter(torch.randn(1, queries, dim) * 0.02)
        self.attention = nn.MultiheadAttention(dim, 8, batch_first=True)
        self.norm, self.proj = nn.LayerNorm(dim), nn.Linear(dim, out)

    def forward(self, x):
        x = self.vit._process_input(x)
        cls = self.vit.class_token.expand(x.shape[0], -1, -1)
        tokens = self.vit.encoder(torch.cat([cls, x], dim=1))[:, 1:]
        q = self.queries.expand(x.shape[0], -1, -1)
        pooled, _ = self.attention(q, tokens, tokens, need_weights=False)
        return F.normalize(self.proj(self.norm(pooled)).flatten(1), p=2, dim=-1)


class VitCls(nn.Module):
    """torchvision's ViT-B/16, its CLS token (heads removed), L2."""

    def __init__(self):
        super().__init__()
        self.vit = torchvision.models.vit_b_16(weights=None)
        self.vit.heads = nn.Identity()

    def forward(self, x):
        return F.normalize(self.vit(x), p=2, dim=-1)


MODELS = {"cosplace": (CosPlace, (224, 224)), "mixvpr": (MixVPR, (320, 320)), "vit_boq": (VitBoQ, (224, 224)),
          "vit_cls": (VitCls, (224, 224))}


def preprocess(path, size):
    small = cv2.resize(cv2.imread(path, cv2.IMREAD_COLOR), size, interpolation=cv2.INTER_LINEAR)
    rgb = cv2.cvtColor(small, cv2.COLOR_BGR2RGB).astype(np.float32) / 255.0
    return torch.from_numpy(((rgb - MEAN) / STD).transpose(2, 0, 1).copy())[None]


def corridor_images(kind):
    root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "shared", "datasets", "corridor", kind)
    files = glob.glob(os.path.join(root, "*.jpg"))
    return sorted(files, key=lambda f: int(os.path.splitext(os.path.basename(f))[0]))


def main():
    args = sys.argv[1:]
    export_only = bool(args) and args[0] == "--export-only"
    if export_only:
        args = args[1:]
    out_dir, names = args[0], args[1:] or list(MODELS)
    os.makedirs(out_dir, exist_ok=True)
    torch.set_num_threads(2)
    for name in names:
        cls, size = MODELS[name]
        torch.manual_seed(0)
        model = cls().eval()
        example = torch.zeros(1, 3, size[1], size[0])
        torch.jit.save(torch.jit.trace(model, example, check_trace=False), os.path.join(out_dir, name + ".pt"))
        torch.onnx.export(model, example, os.path.join(out_dir, name + ".onnx"), opset_version=13,
                          input_names=["input"], output_names=["descriptor"])
        if export_only:
            print(name, "exported", flush=True)
            continue
        with torch.no_grad():
            q = np.stack([model(preprocess(f, size))[0].numpy() for f in corridor_images("query")])
            r = np.stack([model(preprocess(f, size))[0].numpy() for f in corridor_images("ref")])
        np.save(os.path.join(out_dir, name + "_torch_scores.npy"), (q.astype(np.float64) @ r.T.astype(np.float64)))
        print(name, "descriptor", q.shape[1], "written", flush=True)


if __name__ == "__main__":
    main()
