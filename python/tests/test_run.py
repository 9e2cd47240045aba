"""vprbench.run: the CLI's numbers from Python; Python techniques run like built-ins (results.json, report, resume,
Ctrl-C)."""
import json
import os
import signal

import numpy as np
import pytest

import vprbench

TIMING_METRICS = {"pcu", "rmf"}  # they depend on the measured t_e


def metrics_of(results_json):
    doc = json.loads(open(results_json).read())
    return {(r["dataset"]["name"], r["technique"]["name"]): r["metrics"] for r in doc["runs"]}


def test_same_numbers_as_the_cli_on_corridor(corridor, cli, tmp_path):
    """Acceptance: hog and cohog on corridor, every metric equal between the CLI and vprbench.run."""
    cli("eval", "--dataset", corridor, "--technique", "hog", "--technique", "cohog", "--out", tmp_path / "cli",
        "--no-report", "--bootstrap", "0")
    results = vprbench.run(datasets=[corridor], techniques=["hog", vprbench.Technique("cohog")],
                           out=tmp_path / "py", report=False, bootstrap=0, progress=False)
    ours, theirs = metrics_of(results), metrics_of(tmp_path / "cli" / "results.json")
    assert set(ours) == set(theirs) == {("corridor", "hog"), ("corridor", "cohog")}
    compared = 0
    for pair, metrics in theirs.items():
        for key, value in metrics.items():
            if key in TIMING_METRICS:
                continue
            if key == "undefined":
                value = {k: v for k, v in value.items() if k not in TIMING_METRICS}
                assert {k: v for k, v in ours[pair][key].items() if k not in TIMING_METRICS} == value
                continue
            assert ours[pair][key] == value, f"{pair} {key}"
            compared += 1
    print(f"{compared} metric values equal between the CLI and vprbench.run")


class NumpyTechnique:
    """A Python technique with no dependencies: a 4 x 4 grid of mean intensities, matched by its own match()."""

    name = "grid"
    params = {"cells": 4}

    def __init__(self):
        self.encoded = 0

    def encode(self, image):
        assert image.dtype == np.uint8 and image.ndim == 3 and image.shape[2] == 3
        self.encoded += 1
        h, w = image.shape[0] // 4 * 4, image.shape[1] // 4 * 4
        grey = image[:h, :w].mean(axis=2)
        return grey.reshape(4, h // 4, 4, w // 4).mean(axis=(1, 3)).ravel().astype(np.float32)

    def match(self, query, refs):
        return -np.abs(refs - query).sum(axis=1)  # negative L1: higher = more similar


def test_python_technique_runs_like_a_builtin(tiny_dataset, tmp_path):
    technique = NumpyTechnique()
    out = tmp_path / "out"
    results = vprbench.run(datasets=[tiny_dataset], techniques=["hog", technique], out=out, bootstrap=0,
                           progress=False)
    doc = json.loads(open(results).read())
    assert doc["complete"] is True
    run = next(r for r in doc["runs"] if r["technique"]["name"] == "grid")
    assert run["technique"]["spec"] == "python:grid:cells=4"
    assert run["timing"]["encode_s_per_image"] > 0 and run["timing"]["match_s_per_pair"] > 0
    assert run["metrics"]["recall_at_n"][0]["value"] == 1.0  # ref i is query i plus a little noise
    assert technique.encoded == 12
    assert (out / "report.html").exists() and (out / "summary.csv").exists()


def test_python_technique_without_match_uses_cosine(tiny_dataset, tmp_path):
    class Flat:
        def encode(self, image):
            return image[::8, ::8].astype(np.float64).ravel()

    results = vprbench.run(datasets=[tiny_dataset], techniques=[Flat()], out=tmp_path / "out", bootstrap=0,
                           progress=False, report=False)
    run = json.loads(open(results).read())["runs"][0]
    assert run["technique"]["name"] == "Flat" and run["metrics"]["accuracy"] == 1.0


def test_torch_cnn_with_random_weights(tiny_dataset, tmp_path):
    """Acceptance: a small PyTorch CNN with random weights through vprbench.run, with its report."""
    torch = pytest.importorskip("torch", reason="python3-torch is not installed; the numpy technique covers run()")

    class TinyNet:
        name = "tinynet"

        def __init__(self):
            torch.manual_seed(0)
            self.net = torch.nn.Sequential(torch.nn.Conv2d(3, 8, 3, stride=2), torch.nn.ReLU(),
                                           torch.nn.Conv2d(8, 16, 3, stride=2), torch.nn.AdaptiveAvgPool2d(2),
                                           torch.nn.Flatten()).eval()

        def encode(self, image):
            with torch.no_grad():
                x = torch.from_numpy(image).permute(2, 0, 1).float().unsqueeze(0) / 255
                return self.net(x)[0]  # a tensor: vprbench takes it as numpy

    out = tmp_path / "out"
    results = vprbench.run(datasets=[tiny_dataset], techniques=[TinyNet()], out=out, bootstrap=0, progress=False)
    run = json.loads(open(results).read())["runs"][0]
    assert run["technique"]["spec"] == "python:tinynet" and run["descriptor"]["dims"] == 64
    assert (out / "report.html").exists()


def test_python_errors_are_vprbench_errors(tiny_dataset, tmp_path):
    class Broken:
        def encode(self, image):
            raise ValueError("no model loaded")

    with pytest.raises(vprbench.Error, match="Broken.encode raised ValueError: no model loaded"):
        vprbench.run(datasets=[tiny_dataset], techniques=[Broken()], out=tmp_path / "o", progress=False)
    with pytest.raises(vprbench.Error, match="needs a method encode"):
        vprbench.run(datasets=[tiny_dataset], techniques=[object()], out=tmp_path / "o2", progress=False)
    with pytest.raises(vprbench.Error, match="unknown technique"):
        vprbench.run(datasets=[tiny_dataset], techniques=["nosuch"], out=tmp_path / "o3", progress=False)


def test_ctrl_c_records_the_finished_runs_and_resume_finishes(tiny_dataset, tmp_path):
    class Interrupting(NumpyTechnique):
        name = "interrupting"

        def encode(self, image):
            if self.encoded == 3 and not getattr(self, "fired", False):
                self.fired = True
                os.kill(os.getpid(), signal.SIGINT)  # what Ctrl-C does
            return super().encode(image)

    out = tmp_path / "out"
    with pytest.raises(KeyboardInterrupt):
        vprbench.run(datasets=[tiny_dataset], techniques=["hog", Interrupting()], out=out, bootstrap=0,
                     progress=False)
    doc = json.loads((out / "results.json").read_text())
    assert doc["complete"] is False
    assert [r["technique"]["name"] for r in doc["runs"]] == ["hog"]
    assert doc["interrupted"]["technique"] == "interrupting"
    # Python's own Ctrl-C handling is back after the run.
    assert signal.getsignal(signal.SIGINT) is signal.default_int_handler
    resumed = Interrupting()
    resumed.fired = True
    vprbench.run(datasets=[tiny_dataset], techniques=["hog", resumed], out=out, bootstrap=0, progress=False,
                 resume=True)
    doc = json.loads((out / "results.json").read_text())
    assert doc["complete"] is True and len(doc["runs"]) == 2
    assert resumed.encoded == 12  # hog was not run again; the Python technique ran once
