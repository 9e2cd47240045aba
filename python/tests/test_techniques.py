"""vprbench.Technique: built-ins from their spec strings, encode and match; techniques()."""
import numpy as np
import pytest

import vprbench


def image(seed, shape=(120, 160, 3)):
    return np.random.default_rng(seed).integers(0, 256, size=shape, dtype=np.uint8)


def test_spec_and_params_as_the_cli_lists_them():
    t = vprbench.Technique("cohog:et=0.4")
    assert t.name == "cohog"
    assert t.spec.startswith("cohog:") and "et=0.4" in t.spec
    assert t.params["et"] == "0.4"
    listed = {e["name"]: e for e in vprbench.techniques()}
    assert {"hog", "cohog", "precomputed"} <= set(listed)
    assert set(t.params) == {p["key"] for p in listed["cohog"]["params"]}


def test_unknown_technique_and_parameter_are_errors():
    with pytest.raises(vprbench.Error, match="unknown technique 'nosuch'"):
        vprbench.Technique("nosuch")
    with pytest.raises(vprbench.Error, match="cel"):
        vprbench.Technique("hog:cel=3")


def test_encode_and_match():
    t = vprbench.Technique("hog")
    a, b = image(1), image(2)
    da, db = t.encode(a), t.encode(b)
    assert np.asarray(da).dtype in (np.float32, np.float64) and np.asarray(da).shape[0] == 1
    scores = t.match(da, [da, db])
    assert scores.shape == (2,) and scores[0] == pytest.approx(1.0) and scores[0] > scores[1]
    # RGB and BGR orders are one channel swap apart.
    assert np.array_equal(np.asarray(t.encode(a[:, :, ::-1], order="bgr")), np.asarray(da))
    c = vprbench.Technique("cohog")
    dc = c.encode(a)
    assert dc.weights is not None
    assert c.match(dc, [dc, c.encode(b)]).shape == (2,)


def test_bad_images_are_errors():
    t = vprbench.Technique("hog")
    with pytest.raises(vprbench.Error, match="not uint8"):
        t.encode(np.zeros((10, 10, 3), dtype=np.float32))
    with pytest.raises(vprbench.Error, match=r"expected shape \(H, W\) or \(H, W, 3\)"):
        t.encode(np.zeros((10, 10, 4), dtype=np.uint8))
    with pytest.raises(vprbench.Error, match="has no encoder"):
        vprbench.Technique("precomputed:/nonexistent.npy").encode(image(1))
