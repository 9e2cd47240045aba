#!/usr/bin/python3
"""Small random-weight PyTorch models for the torchscript: and cnn: tests (torchscript_test.cc).

Usage: torch_test_models.py OUT_DIR IMAGE...

Writes to OUT_DIR, for each model NAME: NAME.pt (torch.jit.trace, torch.jit.save), NAME.onnx (torch.onnx.export,
opset 13, as a user would) and NAME_torch.npy, the (N, D) outputs of torch itself on IMAGE... pre-processed here
independently of vprbench: cv2.imread, cv2.resize (bilinear) to the model's size, BGR -> RGB, /255, ImageNet
mean/std. Models:
  cnn_gem   conv-ReLU-conv-ReLU, GeM (p a parameter, clamp(min=eps): Clip with 3 inputs in ONNX), FC, L2
            (F.normalize: ReduceL2, Clip, Shape, Expand, Div in ONNX), 64x48 input;
  vit_cls   torchvision's VisionTransformer (the ViT-B/16 code: class token expanded to the batch, position
            embedding, encoder) at 1 layer, 32 dims, 32x32 input, heads removed: the CLS token; then L2;
  vit_tokens the same encoder's (1, T, C) token output (no L2), with NAME_torch_cls.npy / _mean.npy / _gem.npy,
            the CLS token, the mean and the GeM (p = 3, clamp 1e-6) of the patch tokens, each L2-normalised.
Exit status 3 when torch or torchvision is missing (the test skips then).
"""
import os
import sys

try:
    import cv2
    import numpy as np
    import torch
    import torch.nn as nn
    import torch.nn.functional as F
    import torchvision
except ImportError as e:  # the caller skips the test, naming what is missing
    print("missing python module: %s" % e, file=sys.stderr)
    sys.exit(3)

MEAN = np.array([0.485, 0.456, 0.406], np.float32)
STD = np.array([0.229, 0.224, 0.225], np.float32)


def preprocess(path, size):
    bgr = cv2.imread(path, cv2.IMREAD_COLOR)
    small = cv2.resize(bgr, size, interpolation=cv2.INTER_LINEAR)
    rgb = cv2.cvtColor(small, cv2.COLOR_BGR2RGB).astype(np.float32) / 255.0
    return torch.from_numpy(((rgb - MEAN) / STD).transpose(2, 0, 1).copy())[None]


class GeM(nn.Module):
    def __init__(self, p=3.0, eps=1e-6):
        super().__init__()
        self.p = nn.Parameter(torch.ones(1) * p)
        self.eps = eps

    def forward(self, x):
        return F.avg_pool2d(x.clamp(min=self.eps).pow(self.p), (x.size(-2), x.size(-1))).pow(1.0 / self.p)


class CnnGem(nn.Module):
    def __init__(self):
        super().__init__()
        self.body = nn.Sequential(nn.Conv2d(3, 8, 3, 2, 1), nn.ReLU(), nn.Conv2d(8, 16, 3, 2, 1), nn.ReLU())
        self.gem = GeM()
        self.fc = nn.Linear(16, 12)

    def forward(self, x):
        return F.normalize(self.fc(self.gem(self.body(x)).flatten(1)), p=2, dim=1)


def tiny_vit():
    vit = torchvision.models.VisionTransformer(image_size=32, patch_size=8, num_layers=1, num_heads=2, hidden_dim=32,
                                               mlp_dim=64)
    vit.heads = nn.Identity()
    return vit


class VitCls(nn.Module):
    def __init__(self, vit):
        super().__init__()
        self.vit = vit

    def forward(self, x):
        return F.normalize(self.vit(x), p=2, dim=1)


class VitTokens(nn.Module):
    """The encoder's tokens, as torchvision's VisionTransformer.forward computes them before taking token 0."""

    def __init__(self, vit):
        super().__init__()
        self.vit = vit

    def forward(self, x):
        x = self.vit._process_input(x)
        cls = self.vit.class_token.expand(x.shape[0], -1, -1)
        return self.vit.encoder(torch.cat([cls, x], dim=1))


def export(model, name, size, out_dir, images):
    model.eval()
    example = torch.zeros(1, 3, size[1], size[0])
    # Traced and exported with gradients on, as the published recipes do (under no_grad, torch 1.13's attention
    # takes a fast path that the ONNX exporter does not know).
    torch.jit.save(torch.jit.trace(model, example, check_trace=False), os.path.join(out_dir, name + ".pt"))
    torch.onnx.export(model, example, os.path.join(out_dir, name + ".onnx"), opset_version=13,
                      input_names=["input"], output_names=["output"])
    with torch.no_grad():
        return [model(preprocess(p, size))[0].numpy() for p in images]


def l2(v):
    return v / np.linalg.norm(v)


def main():
    out_dir, images = sys.argv[1], sys.argv[2:]
    torch.manual_seed(0)
    outs = export(CnnGem(), "cnn_gem", (64, 48), out_dir, images)
    np.save(os.path.join(out_dir, "cnn_gem_torch.npy"), np.stack(outs))
    vit = tiny_vit()
    outs = export(VitCls(vit), "vit_cls", (32, 32), out_dir, images)
    np.save(os.path.join(out_dir, "vit_cls_torch.npy"), np.stack(outs))
    tokens = export(VitTokens(vit), "vit_tokens", (32, 32), out_dir, images)
    np.save(os.path.join(out_dir, "vit_tokens_torch_cls.npy"), np.stack([l2(t[0]) for t in tokens]))
    np.save(os.path.join(out_dir, "vit_tokens_torch_mean.npy"), np.stack([l2(t[1:].mean(0)) for t in tokens]))
    gem = [l2((np.maximum(t[1:].astype(np.float64), 1e-6) ** 3).mean(0) ** (1 / 3)) for t in tokens]
    np.save(os.path.join(out_dir, "vit_tokens_torch_gem.npy"), np.stack(gem))


if __name__ == "__main__":
    main()
