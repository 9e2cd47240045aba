"""encode_batch: a Python technique that offers it is given lists of images by vprbench.run, with the same
descriptors and metrics as encode() one image at a time; bad batch results are one-line vprbench.Errors."""
import json
import os
import signal

import numpy as np
import pytest

import vprbench


def grid_of(image):
    """A 4 x 4 grid of mean intensities (float32), the descriptor of both techniques below."""
    h, w = image.shape[0] // 4 * 4, image.shape[1] // 4 * 4
    grey = image[:h, :w].mean(axis=2)
    return grey.reshape(4, h // 4, 4, w // 4).mean(axis=(1, 3)).ravel().astype(np.float32)


class OneByOne:
    """encode only: the engine's image-by-image path."""

    name = "grid"

    def __init__(self):
        self.encoded = 0

    def encode(self, image):
        self.encoded += 1
        return grid_of(image)


class Batched(OneByOne):
    """The same descriptor, with encode_batch: records the size of every batch it is given."""

    batch_size = 5

    def __init__(self):
        super().__init__()
        self.batches = []

    def encode_batch(self, images):
        assert isinstance(images, list)
        for image in images:
            assert image.dtype == np.uint8 and image.ndim == 3 and image.shape[2] == 3
        self.batches.append(len(images))
        return np.stack([grid_of(image) for image in images])


def run_of(results_json):
    return json.loads(open(results_json).read())["runs"][0]


def run_one(dataset, technique, out, **kwargs):
    return vprbench.run(datasets=[dataset], techniques=[technique], out=out, bootstrap=0, progress=False,
                        report=False, save_scores=True, **kwargs)


def untimed(metrics):
    """The metrics that do not depend on the measured t_e (pcu, rmf do)."""
    out = {k: v for k, v in metrics.items() if k not in ("pcu", "rmf", "undefined")}
    out["undefined"] = {k: v for k, v in metrics.get("undefined", {}).items() if k not in ("pcu", "rmf")}
    return out


def test_encode_batch_is_called_with_batches_and_gives_the_same_results(tiny_dataset, tmp_path):
    plain, batched = OneByOne(), Batched()
    run_one(tiny_dataset, plain, tmp_path / "plain")
    results = run_one(tiny_dataset, batched, tmp_path / "batched")
    # 12 images (6 queries, then 6 refs) in batches of at most 5, one thread (the GIL): 5, 5, 2; encode unused.
    assert batched.batches == [5, 5, 2]
    assert batched.encoded == 0 and plain.encoded == 12
    a, b = run_of(tmp_path / "plain" / "results.json"), run_of(results)
    assert untimed(a["metrics"]) == untimed(b["metrics"])
    assert a["descriptor"] == b["descriptor"]
    scores_a = np.load(tmp_path / "plain" / "scores" / "tiny" / "grid.npy")
    scores_b = np.load(tmp_path / "batched" / "scores" / "tiny" / "grid.npy")
    assert scores_a.shape == (6, 6) and np.array_equal(scores_a, scores_b)
    # t_e is per image (a batch's time over its size), and the run says where it came from.
    assert b["timing"]["encode_s_per_image"] > 0
    assert b["timing"]["source"] == "measured, t_e from batches of 5"
    assert any(note.startswith("t_e from batches: 12 images encoded in 3 encode_batch calls of up to 5 images")
               for note in b["notes"]), b["notes"]
    assert a["timing"]["source"] == "measured"
    assert not any("encode_batch" in note for note in a["notes"])


def test_a_torch_tensor_batch_is_taken_as_numpy(tiny_dataset, tmp_path):
    torch = pytest.importorskip("torch", reason="python3-torch is not installed; numpy batches are tested above")

    class TensorBatches(Batched):
        def encode_batch(self, images):
            return torch.from_numpy(super().encode_batch(images))

    technique = TensorBatches()
    results = run_one(tiny_dataset, technique, tmp_path / "out")
    assert technique.batches == [5, 5, 2] and run_of(results)["descriptor"]["dims"] == 16


@pytest.mark.parametrize("bad, message", [
    (lambda rows: rows[:-1], r"grid\.encode_batch's result has shape \(4, 16\) for 5 images: expected \(5, D\)"),
    (lambda rows: rows.ravel(), r"grid\.encode_batch's result has shape \(80,\) for 5 images: expected \(5, D\)"),
    (lambda rows: rows[:, :, None], r"grid\.encode_batch's result has shape \(5, 16, 1\) for 5 images"),
    (lambda rows: np.where(np.arange(16) == 3, np.nan, rows), r"grid\.encode_batch's result has NaN at \[0, 3\]"),
    (lambda rows: rows.astype(str), r"grid\.encode_batch's result: dtype <U\d+ is not numeric"),
])
def test_a_wrong_batch_result_is_one_error_line_naming_the_technique(tiny_dataset, tmp_path, bad, message):
    class Wrong(Batched):
        def encode_batch(self, images):
            return bad(super().encode_batch(images))

    with pytest.raises(vprbench.Error, match=message) as error:
        run_one(tiny_dataset, Wrong(), tmp_path / "out")
    assert "\n" not in str(error.value)


def test_encode_with_nan_is_an_error_too(tiny_dataset, tmp_path):
    class NanEncode(OneByOne):
        def encode(self, image):
            out = grid_of(image)
            out[2] = np.inf
            return out

    with pytest.raises(vprbench.Error, match=r"grid\.encode's result has an infinite value at \[0, 2\]"):
        run_one(tiny_dataset, NanEncode(), tmp_path / "out")


@pytest.mark.parametrize("size", [0, -3, 2.5, "8", True])
def test_batch_size_must_be_a_positive_int(tiny_dataset, tmp_path, size):
    technique = Batched()
    technique.batch_size = size
    with pytest.raises(vprbench.Error, match="technique 'grid': batch_size must be a positive int"):
        run_one(tiny_dataset, technique, tmp_path / "out")


def test_batch_size_defaults_to_16(tiny_dataset, tmp_path):
    class Default(Batched):
        batch_size = None

    technique = Default()
    run_one(tiny_dataset, technique, tmp_path / "out")
    assert technique.batches == [12]


def test_a_cached_rerun_reads_batched_descriptors_from_the_cache(tiny_dataset, tmp_path):
    cache = tmp_path / "cache"
    first = Batched()
    results = run_one(tiny_dataset, first, tmp_path / "first", cache=cache)
    assert first.batches == [5, 5, 2]
    again = Batched()
    rerun = run_one(tiny_dataset, again, tmp_path / "again", cache=cache)
    assert again.batches == [] and again.encoded == 0  # nothing encoded: all 12 from the cache
    a, b = run_of(results), run_of(rerun)
    assert b["timing"]["source"] == "measured (descriptor cache)"
    assert any("12 of 12 images read from it" in note for note in b["notes"]), b["notes"]
    # t_e as measured when the batches were encoded; every metric equal.
    assert b["timing"]["encode_s_per_image"] == a["timing"]["encode_s_per_image"]
    assert untimed(a["metrics"]) == untimed(b["metrics"])  # pcu and rmf use this run's t_m
    # The same descriptors serve the technique without encode_batch (same spec): batching is not in the key.
    plain = OneByOne()
    run_one(tiny_dataset, plain, tmp_path / "plain", cache=cache)
    assert plain.encoded == 0


def test_ctrl_c_during_batches_then_resume(tiny_dataset, tmp_path):
    class Interrupting(Batched):
        fired = False

        def encode_batch(self, images):
            if len(self.batches) == 1 and not self.fired:
                self.fired = True
                os.kill(os.getpid(), signal.SIGINT)  # what Ctrl-C does, during the second batch
            return super().encode_batch(images)

    out = tmp_path / "out"
    first = Interrupting()
    with pytest.raises(KeyboardInterrupt):
        vprbench.run(datasets=[tiny_dataset], techniques=["hog", first], out=out, bootstrap=0, progress=False)
    assert first.batches == [5, 5]  # the third call saw the interrupt
    doc = json.loads((out / "results.json").read_text())
    assert doc["complete"] is False and doc["interrupted"]["technique"] == "grid"
    resumed = Interrupting()
    resumed.fired = True
    vprbench.run(datasets=[tiny_dataset], techniques=["hog", resumed], out=out, bootstrap=0, progress=False,
                 resume=True)
    doc = json.loads((out / "results.json").read_text())
    assert doc["complete"] is True and [r["technique"]["name"] for r in doc["runs"]] == ["hog", "grid"]
    assert resumed.batches == [5, 5, 2]
