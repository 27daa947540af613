"""homap.homeomorphism: arrays, the produced map re-infers M, the plain construction's flag, bad input."""
import json

import numpy as np
import pytest

import homap


@pytest.fixture(scope="module")
def pair(deformed_pair):
    return deformed_pair


def test_arrays_and_reinference(pair):
    V, F, W, result = pair
    h = homap.homeomorphism(V, F, W, F, result)
    face, bary = h["a_to_b"]
    assert face.shape == (len(V),) and bary.shape == (len(V), 3)
    assert face.min() >= 0 and face.max() < len(F)
    assert (bary >= -1e-12).all() and np.allclose(bary.sum(1), 1)
    a = h["a"]
    assert np.array_equal(a["V"][: len(V)], V), "original vertices keep their indices and positions"
    assert len(a["loops"]) == 4 and all(loop[0] == a["root"] for loop in a["loops"])
    assert h["classes_match"]
    assert np.array_equal(h["b"]["classes"], np.asarray(result.homology_map) @ a["classes"])
    again = homap.infer(V, F, W, F, vtpm=h["a_to_b"], loops_a=result.basis_a, loops_b=result.basis_b)
    assert np.array_equal(again.homology_map, result.homology_map)


def test_bad_input(pair):
    V, F, W, result = pair
    T, G = homap.generate(1, 1000)
    with pytest.raises(ValueError, match="genus"):
        homap.homeomorphism(V, F, T, G, result)
    with pytest.raises(ValueError, match="root_a"):
        homap.homeomorphism(V, F, W, F, result, root_a=len(V))
    with pytest.raises(ValueError, match="root_b"):
        homap.homeomorphism(V, F, W, F, result, root_b=-1)
    with pytest.raises(ValueError, match="Result"):
        homap.homeomorphism(V, F, W, F, {"homology_map": [[1]]})


def test_checker_colors(pair):
    box = np.array([[0, 0, 0], [1, 1, 1.0]])
    c = homap.checker_colors(box, [[0.25, 0.25, 0.25], [0.75, 0.25, 0.25], [0.75, 0.75, 0.25]], cells=2)
    assert c.dtype == np.uint8 and c.shape == (3, 3)
    ramp = lambda t: round(255 * (0.25 + 0.7 * t))  # noqa: E731  (position color on even cells)
    assert c[0].tolist() == [ramp(0.25)] * 3
    assert c[1].tolist() == [round(0.45 * ramp(0.75)), round(0.45 * ramp(0.25)), round(0.45 * ramp(0.25))]
    assert c[2].tolist() == [ramp(0.75), ramp(0.75), ramp(0.25)]
    # Carried by the homeomorphism: B's vertices colored by the checker at their images on A.
    V, F, W, result = pair
    h = homap.homeomorphism(V, F, W, F, result)
    face, bary = h["b_to_a"]
    on_b = homap.checker_colors(V, (V[F[face]] * bary[:, :, None]).sum(1))
    assert on_b.shape == (len(W), 3) and len({tuple(x) for x in on_b}) > 100
    with pytest.raises(ValueError, match="points"):
        homap.checker_colors(V, np.zeros((4, 2)))
    with pytest.raises(ValueError, match="cells"):
        homap.checker_colors(V, V, cells=0)
    with pytest.raises(ValueError, match="not finite"):
        homap.checker_colors(V, [[0, np.nan, 0]])


def test_smooth_and_pull(pair):
    V, F, W, result = pair
    plain = homap.homeomorphism(V, F, W, F, result)
    face = np.array([np.flatnonzero((F == v).any(1))[0] for v in range(len(V))], dtype=np.int64)
    corner = (F[face] == np.arange(len(V))[:, None]).astype(float)
    targets = (face, corner)  # vertex v of A -> vertex v of B (the deformation's map)
    h = homap.homeomorphism(V, F, W, F, result, smooth=3)
    pulled = homap.homeomorphism(V, F, W, F, result, pull=3, targets=targets)
    for side in ("a", "b"):
        assert h[side]["stretch"] < plain[side]["stretch"]
        assert h[side]["min_area_ratio"] > 0
    assert 0 < h["smoothing_iterations"][0] <= 3
    assert h["pull_steps"] == [] and plain["smoothing_iterations"] == (0, 0)
    before, after = pulled["pull_residual"]
    assert len(pulled["pull_steps"]) > 0 and after < before
    assert np.array_equal(pulled["a"]["disk_uv"], plain["a"]["disk_uv"]), "the pull moves only B's embedding"
    again = homap.infer(V, F, W, F, vtpm=pulled["a_to_b"], loops_a=result.basis_a, loops_b=result.basis_b)
    assert np.array_equal(again.homology_map, result.homology_map)
    with pytest.raises(ValueError, match="smooth"):
        homap.homeomorphism(V, F, W, F, result, smooth=-1)
    with pytest.raises(ValueError, match="pull: needs targets"):
        homap.homeomorphism(V, F, W, F, result, pull=2)
    with pytest.raises(ValueError, match="targets"):
        homap.homeomorphism(V, F, W, F, result, pull=2, targets=(face[:-1], corner[:-1]))


def report_meta(path):
    html = path.read_text()
    assert html.startswith("<!DOCTYPE html>")
    return json.loads(html.split('id="homap-meta">', 1)[1].split("</script>", 1)[0].replace("<\\/", "</"))


def test_report_and_summary(pair, tmp_path):
    V, F, W, result = pair
    h = homap.homeomorphism(V, F, W, F, result, report=tmp_path / "h.html")
    s = h["summary"]
    assert s["format"] == "homap-homeomorphism" and s["root_a"] == h["a"]["root"] and s["root_b"] == h["b"]["root"]
    assert np.array_equal(np.array(s["classes_b"]), h["b"]["classes"]), "homeomorphism.json stores rows"
    assert s["vertices_added_b"] == h["b"]["vertices_added"] and "distance_to_vtpm" not in s
    meta = report_meta(tmp_path / "h.html")
    assert meta["result"]["homology_map"] == np.asarray(result.homology_map).tolist()
    (cuts,) = meta["curves"]
    for side in ("a", "b"):
        assert cuts[side]["lengths"] == [len(loop) for loop in h[side]["loops"]]
    assert meta["texture"]["kind"] == "checker"
    assert meta["sections"] == [{"title": "Homeomorphism", "values": s}]
    # With the input map as targets the summary also says how far the homeomorphism is from it.
    t = homap.homeomorphism(V, F, W, F, result, targets=h["a_to_b"])
    assert t["summary"]["distance_to_vtpm"]["max"] < 1e-9 * np.linalg.norm(W.max(0) - W.min(0))


def test_report_path_is_checked_before_the_work(pair, tmp_path):
    V, F, W, result = pair
    with pytest.raises(ValueError, match="does not exist"):
        homap.homeomorphism(V, F, W, F, result, report=tmp_path / "no" / "h.html")
    with pytest.raises(ValueError, match="report: expected a file path"):
        homap.homeomorphism(V, F, W, F, result, report=3)
    assert not list(tmp_path.iterdir())
