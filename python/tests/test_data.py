"""load_dataset, load_ground_truth (the restricted unpickler), GroundTruth."""
import os

import numpy as np
import pytest

import vprbench


class Evil:
    """Pickles as a call of os.system: the restricted unpickler must refuse it without running it."""

    def __init__(self, marker):
        self.marker = marker

    def __reduce__(self):
        return (os.system, (f"touch {self.marker}",))


def test_pickle_naming_os_system_is_refused_and_not_run(tmp_path):
    marker = tmp_path / "ran"
    bad = tmp_path / "ground_truth_new.npy"
    np.save(bad, np.array([Evil(marker)], dtype=object), allow_pickle=True)
    with pytest.raises(vprbench.Error) as info:
        vprbench.load_ground_truth(bad)
    assert "system" in str(info.value) and "refuses" in str(info.value)
    assert not marker.exists()


def test_ground_truth_csv_and_object_npy(tmp_path):
    csv = tmp_path / "ground_truth.csv"
    csv.write_text("query,refs\n0,1 0\n1,\n2,2 9\n")
    gt = vprbench.load_ground_truth(csv)
    assert [list(r) for r in gt.refs] == [[0, 1], [], [2, 9]]
    assert gt.num_true_negatives == 1
    assert [list(r) for r in vprbench.load_ground_truth(csv, num_refs=5).refs] == [[0, 1], [], [2]]
    # VPR-Bench's own format: an object array of [query index, list of refs] rows.
    npy = tmp_path / "ground_truth_new.npy"
    rows = np.empty((3, 2), dtype=object)
    for q, refs in enumerate([[0, 1], [-1], [2]]):
        rows[q, 0], rows[q, 1] = q, refs
    np.save(npy, rows, allow_pickle=True)
    assert [list(r) for r in vprbench.load_ground_truth(npy).refs] == [[0, 1], [], [2]]
    assert vprbench.load_ground_truth(npy).to_matrix(3).tolist() == [[True, True, False], [False] * 3,
                                                                     [False, False, True]]


def test_missing_file_is_an_error(tmp_path):
    with pytest.raises(vprbench.Error) as info:
        vprbench.load_ground_truth(tmp_path / "nope.csv")
    assert "nope.csv" in str(info.value)
    with pytest.raises(vprbench.Error):
        vprbench.load_dataset(tmp_path / "no_such_folder")


def test_load_template_dataset(tiny_dataset):
    d = vprbench.load_dataset(tiny_dataset)
    assert (d.name, d.num_queries, d.num_refs, d.layout) == ("tiny", 6, 6, "vprbench-template")
    assert d.query_images[3].endswith("query/3.png") and d.has_images
    assert [list(r) for r in d.ground_truth.refs] == [[i] for i in range(6)]


def test_load_corridor(corridor):
    d = vprbench.load_dataset(corridor)
    assert (d.num_queries, d.num_refs) == (111, 111)
    # The README's construction fact: query i matches refs max(0, i-2) .. min(110, i+2).
    assert list(d.ground_truth[50]) == [48, 49, 50, 51, 52]
    assert list(d.ground_truth[0]) == [0, 1, 2]


def test_ground_truth_object():
    gt = vprbench.GroundTruth([[2, 0], [-1], []], num_refs=3)
    assert [list(r) for r in gt.refs] == [[0, 2], [], []] and len(gt) == 3 and list(gt[-3]) == [0, 2]
    with pytest.raises(vprbench.Error):
        vprbench.GroundTruth([[3]], num_refs=3)
