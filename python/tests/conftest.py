"""Shared fixtures: the shared/ data folder beside the checkout, the CLI binary, a tiny image dataset.

ctest sets PYTHONPATH (build/python), VPRBENCH_BINARY and VPRBENCH_SOURCE_DIR; run by hand from the repository
root with `PYTHONPATH=build/python /usr/bin/python3 -m pytest python/tests`.
"""
import os
import pathlib
import subprocess

import numpy as np
import pytest

REPO = pathlib.Path(os.environ.get("VPRBENCH_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))


def shared_dir():
    """shared/ beside the checkout, or $VPRBENCH_SHARED; None when absent (tests then skip, saying so)."""
    env = os.environ.get("VPRBENCH_SHARED")
    if env:
        return pathlib.Path(env) if pathlib.Path(env).is_dir() else None
    beside = REPO / ".." / "shared"
    return beside.resolve() if beside.is_dir() else None


@pytest.fixture
def shared():
    root = shared_dir()
    if root is None:
        pytest.skip("shared/ folder not found (set VPRBENCH_SHARED); skipping")
    return root


@pytest.fixture
def corridor(shared):
    path = shared / "datasets" / "corridor"
    if not (path / "query").is_dir():
        pytest.skip(f"{path} not found; skipping")
    return path


@pytest.fixture
def cli():
    binary = pathlib.Path(os.environ.get("VPRBENCH_BINARY", REPO / "build" / "vprbench"))
    if not binary.exists():
        pytest.skip(f"the vprbench binary {binary} is not built; skipping")

    def run(*args, check=True):
        done = subprocess.run([str(binary), *map(str, args)], capture_output=True, text=True)
        if check and done.returncode != 0:
            raise AssertionError(f"vprbench {' '.join(map(str, args))} failed:\n{done.stderr}")
        return done

    return run


def write_png(path, image):
    """A PNG written with PIL (the engine reads it with OpenCV)."""
    from PIL import Image

    Image.fromarray(image).save(path)


@pytest.fixture
def tiny_dataset(tmp_path):
    """A VPR-Bench template dataset: 6 queries and 6 refs of 64 x 48 noise images, ref i = query i plus a little
    noise, so that a sensible technique gets most of them; ground truth query i -> ref i."""
    root = tmp_path / "tiny"
    (root / "query").mkdir(parents=True)
    (root / "ref").mkdir()
    rng = np.random.default_rng(7)
    for i in range(6):
        base = rng.integers(0, 256, size=(48, 64, 3), dtype=np.uint8)
        noisy = np.clip(base.astype(int) + rng.integers(-10, 11, size=base.shape), 0, 255).astype(np.uint8)
        write_png(root / "query" / f"{i}.png", base)
        write_png(root / "ref" / f"{i}.png", noisy)
    (root / "ground_truth.csv").write_text("query,refs\n" + "".join(f"{i},{i}\n" for i in range(6)))
    return root
