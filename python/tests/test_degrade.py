"""homap.degrade and `homap degrade`: the same samples for the same seed, the invariants of each degradation, the
answer of a moderately degraded map, and bad arguments."""
import numpy as np
import pytest

import homap
from conftest import read_vtpm_arrays, run_cli


def mesh_args(ex):
    return ex["VA"], ex["FA"], ex["VB"], ex["FB"]


def read_samples(path):
    x = np.loadtxt(path, comments="#").reshape(-1, 6)
    bary = lambda u, v: np.stack([1 - u - v, u, v], axis=1)
    return x[:, 0].astype(int), bary(x[:, 1], x[:, 2]), x[:, 3].astype(int), bary(x[:, 4], x[:, 5])


def test_python_and_cli_give_the_same_samples(example, tmp_path):
    out = tmp_path / "d.samples"
    p = run_cli("degrade", example["A"], example["B"], "--vtpm", example["vtpm"], "--samples", 500, "--keep", 300,
                "--outliers", 0.25, "--noise", 0.03, "--seed", 7, "-o", out)
    assert p.returncode == 0, p.stderr
    cli = read_samples(out)
    py = homap.degrade(*mesh_args(example), vtpm=example["vtpm"], n=500, keep=300, outliers=0.25, noise=0.03, seed=7)
    assert len(py[0]) == 300
    for a, b in zip(cli, py):
        np.testing.assert_allclose(a, b, atol=1e-15)


def test_outliers_permute_the_images(example):
    face_b, bary = read_vtpm_arrays(example["vtpm"], example["FB"])
    clean = homap.degrade(*mesh_args(example), vtpm=(face_b, bary), n=400, seed=3)
    bad = homap.degrade(*mesh_args(example), vtpm=(face_b, bary), n=400, outliers=0.5, seed=3)
    np.testing.assert_array_equal(clean[0], bad[0])  # A's side untouched
    moved = (clean[2] != bad[2]) | (np.abs(clean[3] - bad[3]).max(axis=1) > 0)
    assert moved.sum() == 200
    key = lambda f, w: sorted(zip(f.tolist(), map(tuple, np.round(w, 12).tolist())))
    assert key(clean[2], clean[3]) == key(bad[2], bad[3])  # same multiset of images


@pytest.mark.parametrize("outliers, noise", [(0.4, 0.0), (0.0, 0.03)])
def test_moderately_degraded_map_keeps_the_answer(example, outliers, noise):
    samples = homap.degrade(*mesh_args(example), vtpm=example["vtpm"], outliers=outliers, noise=noise, seed=1)
    r = homap.infer(*mesh_args(example), samples=samples)
    assert r.homology_map.tolist() == example["cli"]["homology_map"]
    assert r.determined
    assert abs(r.map["inlier_share"] - (1 - outliers)) < 0.1


def test_bad_arguments(example, tmp_path):
    with pytest.raises(ValueError, match="outliers"):
        homap.degrade(*mesh_args(example), vtpm=example["vtpm"], outliers=1.5)
    with pytest.raises(ValueError, match="noise"):
        homap.degrade(*mesh_args(example), vtpm=example["vtpm"], noise=-0.1)
    with pytest.raises(ValueError, match="exactly one"):
        homap.degrade(*mesh_args(example), vtpm=example["vtpm"], v2v=np.zeros(len(example["VA"]), int))
    with pytest.raises(ValueError, match="n:"):
        homap.degrade(*mesh_args(example), vtpm=example["vtpm"], n=0)
    with pytest.raises(ValueError, match=r"keep \(20\) is more than the samples drawn \(10\)"):
        homap.degrade(*mesh_args(example), vtpm=example["vtpm"], n=10, keep=20)
    p = run_cli("degrade", example["A"], example["B"], "-o", "/tmp/never-written.samples")
    assert p.returncode == 2 and "exactly one map to degrade" in p.stderr
    out = tmp_path / "never.samples"
    p = run_cli("degrade", example["A"], example["B"], "--vtpm", example["vtpm"], "-n", 10, "-k", 20, "-o", out)
    assert p.returncode == 2 and "keep (20)" in p.stderr and not out.exists()


def test_modulus_weights_keep_the_concentrated_twist(example):
    # homap example's twist sits in a narrow band, where noise lowers the transported modulus most: the former,
    # harmonic-only weighted fit answered the untwisted map at 4 % noise (seeds 1-3); the fit with an exact part
    # keeps the twist (docs/robustness.md, section 3).
    truth = example["cli"]["homology_map"]
    samples = homap.degrade(*mesh_args(example), vtpm=example["vtpm"], noise=0.04, seed=2)
    plain = homap.infer(*mesh_args(example), samples=samples, modulus_weights=False)
    weighted = homap.infer(*mesh_args(example), samples=samples)  # the default
    assert plain.settings["modulus_weights"] is False and weighted.settings["modulus_weights"] is True
    assert homap.infer(*mesh_args(example), samples=samples, modulus_weights=True).homology_map.tolist() == truth
    assert plain.homology_map.tolist() == truth
    assert weighted.homology_map.tolist() == truth
    # Same answer, so each reported fit is at least the plain one's (the larger of the weighted and plain fits).
    assert all(w["fit"] >= p["fit"] - 1e-12 for w, p in zip(weighted.confidence["columns"],
                                                            plain.confidence["columns"]))
    with pytest.raises(ValueError, match="modulus_weights"):
        homap.infer(*mesh_args(example), samples=samples, modulus_weights="yes")


def test_a_twist_lost_in_the_noise_is_never_reported_determined(example):
    # At 6 % noise the samples inside the example's narrow twist band cancel out and the fit answers the untwisted
    # map, its twist coordinate shrunk to about 0.3 (fit 0.31): that is a completion, not a determination
    # (docs/confidence.md, "Calibration"). Seed 2 was reported determined with the fit threshold at 0.35.
    truth = example["cli"]["homology_map"]
    wrong = 0
    for seed in (1, 2, 3):
        samples = homap.degrade(*mesh_args(example), vtpm=example["vtpm"], noise=0.06, seed=seed)
        r = homap.infer(*mesh_args(example), samples=samples)
        if r.homology_map.tolist() != truth:
            wrong += 1
            assert not r.determined, seed
            assert r.confidence["warnings"], seed
    assert wrong >= 1  # the case this test is about still occurs
    # The undegraded map shrinks the band's winding too (twist coordinate 0.73), but stays well inside the bound.
    clean = homap.infer(*mesh_args(example), vtpm=example["vtpm"])
    assert clean.determined
    assert max(c["fit"] for c in clean.confidence["columns"]) < 0.2
