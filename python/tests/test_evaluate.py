"""vprbench.evaluate and evaluate_descriptors: hand-worked values, every dtype and layout, hostile input, and
the VPR-Bench reference table (acceptance: expected_metrics.csv to 1e-9 under protocol="vprbench")."""
import csv
import json

import numpy as np
import pytest

import vprbench

# 4 queries x 5 refs; the best ref of each row is 0, 1, 3, 4; positives: q0 {0}, q1 {2}, q2 {3}, q3 none.
SCORES = np.array(
    [
        [0.9, 0.1, 0.2, 0.3, 0.0],
        [0.2, 0.8, 0.7, 0.1, 0.0],
        [0.1, 0.2, 0.3, 0.6, 0.5],
        [0.0, 0.1, 0.2, 0.3, 0.4],
    ]
)
GT = [[0], [2], [3], []]


def test_hand_worked_recall_and_accuracy():
    m = vprbench.evaluate(SCORES, GT, recall_at=(1, 2))
    # Standard protocol: R@N over the 3 queries with a positive. q0 and q2 right at 1, q1's positive is 2nd.
    assert m["recall_at_n"][1] == pytest.approx(2 / 3, abs=1e-12)
    assert m["recall_at_n"][2] == pytest.approx(1.0, abs=1e-12)
    # mAP over queries with a positive: AP = 1/rank of the one positive: (1 + 1/2 + 1) / 3.
    assert m["map"] == pytest.approx((1 + 0.5 + 1) / 3, abs=1e-12)
    # No timing was given, so the metrics that need t_e say why they are undefined.
    assert m["pcu"] is None and m["rmf"] is None
    assert "rmf" in m["undefined"]


def test_keys_are_results_json_metric_keys(tmp_path, cli):
    """The dict's keys are those of a results.json the CLI writes for the same matrix, and so are the values."""
    ds = tmp_path / "gt_only"
    ds.mkdir()
    (ds / "ground_truth.csv").write_text("query,refs\n0,0\n1,2\n2,3\n3,\n")
    np.save(tmp_path / "scores.npy", SCORES)
    out = tmp_path / "out"
    cli("eval", "--dataset", ds, "--technique", f"precomputed:{tmp_path / 'scores.npy'}", "--out", out,
        "--no-report", "--bootstrap", "0")
    stored = json.loads((out / "results.json").read_text())["runs"][0]["metrics"]
    ours = vprbench.evaluate(SCORES, GT, recall_at=None)
    assert set(ours) == set(stored)
    for key, value in stored.items():
        if key == "recall_at_n":
            assert ours[key] == {e["n"]: e["value"] for e in value}
        elif key in ("pcu", "rmf", "tmf", "undefined"):
            continue  # the CLI's precomputed run has (unknown) timing facts of its own
        else:
            assert ours[key] == value, key


@pytest.mark.parametrize("dtype", [np.float16, np.float32, np.float64])
@pytest.mark.parametrize("order", ["C", "F"])
def test_every_dtype_and_order_gives_the_same_numbers(dtype, order):
    rng = np.random.default_rng(3)
    scores = rng.random((40, 60))
    gt = [rng.choice(60, size=3, replace=False) for _ in range(40)]
    as_given = np.asarray(scores.astype(dtype), order=order)
    expected = vprbench.evaluate(as_given.astype(np.float64), gt)
    assert vprbench.evaluate(as_given, gt) == expected


def test_strided_view_and_memmap_read_in_place(tmp_path):
    rng = np.random.default_rng(4)
    big = rng.random((30, 80)).astype(np.float32)
    view = big[::2, 1::3]  # non-contiguous: read through its strides, not copied
    gt = [[i % view.shape[1]] for i in range(view.shape[0])]
    assert vprbench.evaluate(view, gt) == vprbench.evaluate(np.ascontiguousarray(view), gt)
    np.save(tmp_path / "s.npy", big)
    mapped = np.load(tmp_path / "s.npy", mmap_mode="r")
    gt2 = [[i] for i in range(30)]
    assert vprbench.evaluate(mapped, gt2) == vprbench.evaluate(big, gt2)


def test_ground_truth_forms_agree():
    matrix = np.zeros(SCORES.shape, dtype=bool)
    for q, refs in enumerate(GT):
        matrix[q, refs] = True
    as_lists = vprbench.evaluate(SCORES, GT)
    assert vprbench.evaluate(SCORES, matrix) == as_lists
    assert vprbench.evaluate(SCORES, vprbench.GroundTruth(GT, num_refs=5)) == as_lists
    assert vprbench.evaluate(SCORES, [np.array([0]), [2], (3,), [-1]]) == as_lists  # [-1]: VPR-Bench's new place


def error_of(call):
    with pytest.raises(vprbench.Error) as info:
        call()
    message = str(info.value)
    assert "\n" not in message
    return message


def test_hostile_input_is_a_clear_error():
    assert "dtype int64 is not float16, float32 or float64" in error_of(
        lambda: vprbench.evaluate(np.zeros((4, 5), dtype=np.int64), GT))
    assert "expected a 2-d array, got shape (5,)" in error_of(lambda: vprbench.evaluate(np.zeros(5), GT))
    assert "got shape (2, 2, 2)" in error_of(lambda: vprbench.evaluate(np.zeros((2, 2, 2)), GT))
    assert "byte order" in error_of(lambda: vprbench.evaluate(SCORES.astype(">f8"), GT))
    nan = SCORES.copy()
    nan[2, 1] = np.nan
    assert "scores[2, 1] is NaN" in error_of(lambda: vprbench.evaluate(nan, GT))
    assert vprbench.evaluate(nan, GT, allow_non_finite=True)["accuracy"] is not None
    assert "ground_truth[1]: ref index 5 is outside 0..4" in error_of(
        lambda: vprbench.evaluate(SCORES, [[0], [5], [3], []]))
    assert "ref index -3" in error_of(lambda: vprbench.evaluate(SCORES, [[0], [-3], [3], []]))
    assert "has 3 rows, the scores 4 queries" in error_of(lambda: vprbench.evaluate(SCORES, GT[:3]))
    assert "must be integers" in error_of(lambda: vprbench.evaluate(SCORES, [[0.5], [2], [3], []]))
    assert "boolean matrix must have the scores' shape" in error_of(
        lambda: vprbench.evaluate(SCORES, np.zeros((4, 4), dtype=bool)))
    assert "unknown protocol 'vpr'" in error_of(lambda: vprbench.evaluate(SCORES, GT, protocol="vpr"))
    assert "recall_at: 0 is not a positive N" in error_of(lambda: vprbench.evaluate(SCORES, GT, recall_at=(0,)))
    assert "the matrix is empty" in error_of(lambda: vprbench.evaluate(np.zeros((0, 3)), []))
    assert "expected a 2-d array" in error_of(lambda: vprbench.evaluate(object(), GT))


def test_descriptors_equal_scores_of_their_cosine():
    rng = np.random.default_rng(5)
    q = rng.standard_normal((20, 16)).astype(np.float32)
    r = rng.standard_normal((30, 16)).astype(np.float32)
    gt = [[i] for i in range(20)]
    qn = q.astype(np.float64) / np.linalg.norm(q.astype(np.float64), axis=1, keepdims=True)
    rn = r.astype(np.float64) / np.linalg.norm(r.astype(np.float64), axis=1, keepdims=True)
    assert vprbench.evaluate_descriptors(q, r, gt) == vprbench.evaluate(qn @ rn.T, gt)
    assert vprbench.evaluate_descriptors(q, r, gt, similarity="dot") == vprbench.evaluate(
        q.astype(np.float64) @ r.astype(np.float64).T, gt)
    assert "search 'faiss': expected exact or faiss:" in error_of(
        lambda: vprbench.evaluate_descriptors(q, r, gt, search="faiss"))
    assert "unknown similarity 'l2'" in error_of(lambda: vprbench.evaluate_descriptors(q, r, gt, similarity="l2"))
    assert "16 dims but ref has 8" in error_of(lambda: vprbench.evaluate_descriptors(q, r[:, :8], gt))


def test_descriptors_through_a_faiss_index():
    """search="faiss:Flat" is eval's --search: an exhaustive inner-product index finds the exact top K, so every
    RecallRate@N equals the exact search's (random data: no near-ties); mAP needs every rank and is undefined."""
    rng = np.random.default_rng(11)
    q = rng.standard_normal((25, 12)).astype(np.float32)
    r = rng.standard_normal((40, 12)).astype(np.float32)
    gt = [[i, (i + 7) % 40] for i in range(25)]
    exact = vprbench.evaluate_descriptors(q, r, gt)
    flat = vprbench.evaluate_descriptors(q, r, gt, search="faiss:Flat")
    for n, value in exact["recall_at_n"].items():
        assert flat["recall_at_n"][n] == pytest.approx(value, abs=1e-12), f"R@{n}"
    assert flat["map"] is None and exact["map"] is not None
    ivf = vprbench.evaluate_descriptors(q, r, gt, search="faiss:IVF4,Flat;nprobe=4")  # every list probed: exact
    assert ivf["recall_at_n"][1] == pytest.approx(exact["recall_at_n"][1], abs=1e-12)
    assert "Faiss" in error_of(lambda: vprbench.evaluate_descriptors(q, r, gt, search="faiss:NoSuchIndex"))


def test_vprbench_reference_table(shared):
    """Acceptance: the ten corridor matrices of the VPR-Bench authors give expected_metrics.csv to 1e-9."""
    table = shared / "reference_outputs" / "vprbench_precomputed" / "expected_metrics.csv"
    if not table.exists():
        pytest.skip(f"{table} not found; skipping")
    rows = list(csv.DictReader(table.open()))
    assert rows
    checked = 0
    for row in rows:
        what = f"{row['dataset']}/{row['method']}"
        scores = np.load(table.parent / row["dataset"] / row["method"] / "similarity.npy", mmap_mode="r")
        gt = vprbench.load_ground_truth(shared / "datasets" / row["dataset"] / "ground_truth.csv",
                                        num_refs=scores.shape[1])
        m = vprbench.evaluate(scores, gt, protocol="vprbench", recall_at=(1, 5, 10, 19))
        expected = {"auc_pr": "auc_pr", "auc_roc": "auc_roc", "accuracy": "accuracy_top1",
                    "extended_precision": "extended_precision"}
        for key, column in expected.items():
            assert m[key] == pytest.approx(float(row[column]), abs=1e-9), f"{what} {key}"
        for n in (1, 5, 10, 19):
            assert m["recall_at_n"][n] == pytest.approx(float(row[f"recall_at_{n}"]), abs=1e-9), f"{what} R@{n}"
        checked += 1
    print(f"checked {checked} reference rows to 1e-9")
    assert checked == len(rows)
