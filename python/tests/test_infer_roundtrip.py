"""homap.infer against `homap infer` on the same inputs: identical result.json fields (timings aside), for file
and array forms of every map kind."""
import numpy as np
import pytest
import scipy.io
import scipy.sparse as sp
from scipy.spatial import cKDTree

import homap
from conftest import SHARED, assert_same_result, cli_infer, read_vtpm_arrays, run_cli


def mesh_args(ex):
    return ex["VA"], ex["FA"], ex["VB"], ex["FB"]


def image_positions(ex, face_b, bary):
    return np.einsum("ij,ijk->ik", bary, ex["VB"][ex["FB"][face_b]])


def test_vtpm_path_matches_cli(example):
    r = homap.infer(*mesh_args(example), vtpm=example["vtpm"])
    assert_same_result(r, example["cli"])
    assert r.map["kind"] == "vtpm" and r.map["samples"] == len(example["VA"])


def test_vtpm_arrays_match_cli(example):
    face_b, bary = read_vtpm_arrays(example["vtpm"], example["FB"])
    r = homap.infer(*mesh_args(example), vtpm=(face_b, bary))
    assert_same_result(r, example["cli"])


def test_result_invariants(example):
    r = homap.infer(*mesh_args(example), vtpm=example["vtpm"])
    M, Mbar = r.homology_map, r.cohomology_map
    assert M.shape == (4, 4) and M.dtype == np.int64
    assert (M.T @ r.intersection_form_b @ M == r.intersection_form_a).all()
    assert (Mbar.T @ M == np.eye(4, dtype=np.int64)).all()  # M̄ = M⁻ᵀ
    assert r.status == "optimal" and r.lower_bound <= r.objective + 1e-12
    assert [len(l) for l in r.basis_a] == [len(l) for l in example["cli"]["basis_a"]]


def test_twist_is_a_transvection(example, tmp_path):
    """The example's map is the untwisted map composed with a Dehn twist T about one handle on A, so
    T = M_0⁻¹ M_1 satisfies T ≠ I, rank(T − I) = 1 and (T − I)² = 0 (T x = x + ω(c, x) c)."""
    d = tmp_path / "untwisted"
    p = run_cli("example", "--out", d, "--vertices-a", 2000, "--vertices-b", 3000, "--twists", 0)
    assert p.returncode == 0, p.stderr
    M1 = homap.infer(*mesh_args(example), vtpm=example["vtpm"]).homology_map
    M0 = homap.infer(*mesh_args(example), vtpm=d / "twist.vtpm").homology_map
    T = np.rint(np.linalg.inv(M0) @ M1).astype(np.int64)
    assert (M0 @ T == M1).all()
    N = T - np.eye(4, dtype=np.int64)
    assert np.linalg.matrix_rank(N) == 1 and not (N @ N).any()


def test_partial_vtpm_arrays_match_cli_file(example, tmp_path):
    """A sparse vtpm (every 3rd vertex, others -1): array form, written file and CLI agree."""
    face_b, bary = read_vtpm_arrays(example["vtpm"], example["FB"])
    face_b[np.arange(len(face_b)) % 3 != 0] = -1
    lines = [f"{len(face_b)}", f"{len(example['VB'])}"]
    for f, w in zip(face_b, bary):
        if f < 0:
            lines.append("-1 -1 0 0")
        else:  # corner 0 -> corner 1 of the face: alpha = w1, beta = w2
            lines.append(f"{example['FB'][f, 0]} {example['FB'][f, 1]} {w[1]!r} {w[2]!r}")
    path = tmp_path / "partial.vtpm"
    path.write_text("\n".join(lines) + "\n")
    cli = cli_infer(tmp_path, "partial", example["A"], example["B"], "--vtpm", path)
    r = homap.infer(*mesh_args(example), vtpm=(face_b, bary))
    assert_same_result(r, cli)
    assert r.map["samples"] == int((face_b >= 0).sum())
    assert (r.homology_map == np.array(example["cli"]["homology_map"])).all()


def test_v2v_arrays_and_path_match_cli(example, tmp_path):
    face_b, bary = read_vtpm_arrays(example["vtpm"], example["FB"])
    target = example["FB"][face_b, np.argmax(bary, axis=1)]  # nearest corner of each image
    path = tmp_path / "map.v2v"
    path.write_text("".join(f"{t}\n" for t in target))
    cli = cli_infer(tmp_path, "v2v", example["A"], example["B"], "--v2v", path)
    assert_same_result(homap.infer(*mesh_args(example), v2v=target), cli)
    assert_same_result(homap.infer(*mesh_args(example), v2v=path), cli)
    assert cli["homology_map"] == example["cli"]["homology_map"]


def test_samples_arrays_and_path_match_cli(example, tmp_path):
    face_b, bary = read_vtpm_arrays(example["vtpm"], example["FB"])
    rng = np.random.default_rng(7)
    keep = rng.choice(len(face_b), size=len(face_b) // 2, replace=False)
    # A point of A inside a face next to each kept vertex: the vertex's corner of its first face, moved inwards.
    FA = example["FA"]
    face_a = np.array([int(np.flatnonzero((FA == v).any(axis=1))[0]) for v in keep])
    bary_a = np.array([(FA[f] == v).astype(float) for f, v in zip(face_a, keep)])
    lines = []
    for fa, wa, fb, wb in zip(face_a, bary_a, face_b[keep], bary[keep]):
        lines.append(f"{fa} {wa[1]!r} {wa[2]!r} {fb} {wb[1]!r} {wb[2]!r}")
    path = tmp_path / "pairs.samples"
    path.write_text("\n".join(lines) + "\n")
    cli = cli_infer(tmp_path, "samples", example["A"], example["B"], "--samples", path)
    assert_same_result(homap.infer(*mesh_args(example), samples=(face_a, bary_a, face_b[keep], bary[keep])), cli)
    assert_same_result(homap.infer(*mesh_args(example), samples=path), cli)
    assert cli["map"]["kind"] == "samples" and cli["map"]["samples"] == len(keep)


def test_landmark_arrays_and_files_match_cli(example, tmp_path):
    face_b, bary = read_vtpm_arrays(example["vtpm"], example["FB"])
    ia = np.arange(0, len(face_b), 7)
    ib = example["FB"][face_b[ia], np.argmax(bary[ia], axis=1)]
    pa, pb, pairs = tmp_path / "a.pinned", tmp_path / "b.pinned", tmp_path / "pairs.txt"
    pa.write_text("".join(f"{i}\n" for i in ia))
    pb.write_text("".join(f"{i}\n" for i in ib))
    pairs.write_text("".join(f"{i} {j}\n" for i, j in zip(ia, ib)))
    cli = cli_infer(tmp_path, "landmarks", example["A"], example["B"], "--landmarks", pa, pb)
    assert_same_result(homap.infer(*mesh_args(example), landmarks=(ia, ib)), cli)
    assert_same_result(homap.infer(*mesh_args(example), landmarks=(pa, pb)), cli)
    assert_same_result(homap.infer(*mesh_args(example), landmarks=pairs), cli)


def test_projection_matches_cli(example, tmp_path):
    cli = cli_infer(tmp_path, "project", example["A"], example["B"], "--project")
    assert_same_result(homap.infer(*mesh_args(example), project=True), cli)
    assert cli["map"]["kind"] == "projection"


def test_projection_with_alignment_matches_cli(example, tmp_path):
    """Rigidly move B away, then align from landmarks (arrays and files) before projecting."""
    face_b, bary = read_vtpm_arrays(example["vtpm"], example["FB"])
    ia = np.arange(0, len(face_b), 97)
    ib = example["FB"][face_b[ia], np.argmax(bary[ia], axis=1)]
    c, s = np.cos(0.7), np.sin(0.7)
    R = np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])
    VB = example["VB"] @ R.T + [3.0, -1.0, 2.0]
    moved = tmp_path / "B_moved.obj"
    homap.write_mesh(moved, VB, example["FB"])
    pa, pb = tmp_path / "a.pinned", tmp_path / "b.pinned"
    pa.write_text("".join(f"{i}\n" for i in ia))
    pb.write_text("".join(f"{i}\n" for i in ib))
    cli = cli_infer(tmp_path, "aligned", example["A"], moved, "--project", "--align-landmarks", pa, pb)
    args = (example["VA"], example["FA"], VB, example["FB"])
    assert_same_result(homap.infer(*args, project=True, align_landmarks=(ia, ib)), cli)
    assert_same_result(homap.infer(*args, project=True, align_landmarks=(pa, pb)), cli)


def test_softmap_matches_cli_and_point_map(example, tmp_path):
    """A soft map from the inverse point map (for each B vertex, the A vertex whose image is nearest)."""
    face_b, bary = read_vtpm_arrays(example["vtpm"], example["FB"])
    _, p2p_ba = cKDTree(image_positions(example, face_b, bary)).query(example["VB"])
    nb, na = len(example["VB"]), len(example["VA"])
    W = sp.csr_matrix((np.ones(nb), (np.arange(nb), p2p_ba)), shape=(nb, na))
    path = tmp_path / "soft.mtx"
    scipy.io.mmwrite(str(path), W)
    cli = cli_infer(tmp_path, "soft", example["A"], example["B"], "--softmap", path)
    r = homap.infer(*mesh_args(example), softmap=W)
    assert_same_result(r, cli)
    assert_same_result(homap.infer(*mesh_args(example), softmap=path), cli)
    assert (r.homology_map == np.array(example["cli"]["homology_map"])).all()


def test_softmap_transposed_matches_cli_flag(example, tmp_path):
    face_b, bary = read_vtpm_arrays(example["vtpm"], example["FB"])
    _, p2p_ba = cKDTree(image_positions(example, face_b, bary)).query(example["VB"])
    nb, na = len(example["VB"]), len(example["VA"])
    Wt = sp.csr_matrix((np.ones(nb), (p2p_ba, np.arange(nb))), shape=(na, nb))  # |V_A| x |V_B|
    path = tmp_path / "soft_t.mtx"
    scipy.io.mmwrite(str(path), Wt)
    cli = cli_infer(tmp_path, "soft_t", example["A"], example["B"], "--softmap", path, "--softmap-transposed")
    assert_same_result(homap.infer(*mesh_args(example), softmap=path, softmap_transposed=True), cli)
    r = homap.infer(*mesh_args(example), softmap=Wt, softmap_transposed=True)
    assert_same_result(r, cli)
    assert r.homology_map.tolist() == example["cli"]["homology_map"]


def test_landmarks_at_one_end_are_uninformative_and_the_cli_warns(example, tmp_path):
    """Landmarks clustered at one end of the chain see no handle: every column of C rounds to 0."""
    VA, VB = example["VA"], example["VB"]
    ia = np.argsort(VA[:, 0])[:40]
    _, ib = cKDTree(VB).query(VA[ia])
    r = homap.infer(*mesh_args(example), landmarks=(ia, ib))
    assert r.uninformative_columns == [0, 1, 2, 3]
    assert not r.determined and r.confidence["support"] != "determined"
    assert all(c["support"] != "determined" for c in r.confidence["columns"])
    # Nor the orientation: the default (preserving) with a warning.
    assert r.orientation == "preserving" and not r.orientation_evidence["decided"]
    assert any("does not decide the orientation" in w for w in r.confidence["warnings"])
    assert (r.cohomology_map @ r.intersection_form_a @ r.cohomology_map.T == r.intersection_form_b).all()
    pairs = tmp_path / "pairs.txt"
    pairs.write_text("".join(f"{a} {b}\n" for a, b in zip(ia, ib)))
    p = run_cli("infer", example["A"], example["B"], "--landmark-pairs", pairs, "-o", tmp_path / "r.json")
    assert p.returncode == 0, p.stderr
    assert "carries no information about column(s) 0, 1, 2, 3" in p.stderr
    # A good map: nothing flagged, no warning, determined.
    good = homap.infer(*mesh_args(example), vtpm=example["vtpm"])
    assert good.uninformative_columns == [] and good.determined and good.confidence["warnings"] == []


def test_transfer_loops_maps_classes_by_M_and_matches_cli(example, tmp_path):
    """Images of A's basis loops lie in the classes given by the columns of M; same loops as `homap transfer`."""
    r = homap.infer(*mesh_args(example), vtpm=example["vtpm"])
    images = homap.transfer_loops(*mesh_args(example), r, r.basis_a)
    assert len(images) == len(r.basis_a)
    for j, loop in enumerate(images):
        h = homap.homology_coordinates(example["VB"], example["FB"], r.basis_b, loop)
        assert h.tolist() == r.homology_map[:, j].tolist()
    (tmp_path / "result.json").write_text(__import__("json").dumps(r.to_dict()))
    loops_file = tmp_path / "loops_a.txt"
    loops_file.write_text("".join(" ".join(map(str, l)) + "\n" for l in r.basis_a))
    p = run_cli("transfer", tmp_path / "result.json", example["A"], example["B"], "--loops", loops_file,
                "-o", tmp_path / "on_b.txt")
    assert p.returncode == 0, p.stderr
    cli_loops = [list(map(int, line.split())) for line in (tmp_path / "on_b.txt").read_text().splitlines()
                 if line.strip() and not line.startswith("#")]
    assert cli_loops == [l.tolist() for l in images]
    # Null-homologous loops map to empty loops; bad inputs are named.
    assert homap.transfer_loops(*mesh_args(example), r, [example["FA"][0]])[0].size == 0  # a face boundary
    with pytest.raises(ValueError, match="result"):
        homap.transfer_loops(*mesh_args(example), {"basis_a": []}, r.basis_a)
    with pytest.raises(ValueError, match="loops_on_a"):
        homap.transfer_loops(*mesh_args(example), r, [[0, len(example["VA"])]])


@pytest.mark.parametrize("options,cli_options", [
    (dict(objective="integral"), ["--objective", "integral"]),
    (dict(metric="hodge"), ["--metric", "hodge"]),
    (dict(root_a=5, root_b=17), ["--root-a", 5, "--root-b", 17]),
])
def test_options_match_cli(example, tmp_path, options, cli_options):
    cli = cli_infer(tmp_path, "opt", example["A"], example["B"], "--vtpm", example["vtpm"], *cli_options)
    assert_same_result(homap.infer(*mesh_args(example), vtpm=example["vtpm"], **options), cli)


def test_user_loops_match_cli(example, tmp_path):
    loops_a, _ = homap.homology_basis(example["VA"], example["FA"], root=11)
    loops_b, _ = homap.homology_basis(example["VB"], example["FB"], root=23)
    fa, fb = tmp_path / "a.loops", tmp_path / "b.loops"
    fa.write_text("".join(" ".join(map(str, l)) + "\n" for l in loops_a))
    fb.write_text("".join(" ".join(map(str, l)) + "\n" for l in loops_b))
    cli = cli_infer(tmp_path, "loops", example["A"], example["B"], "--vtpm", example["vtpm"], "--loops-a", fa,
                    "--loops-b", fb)
    r = homap.infer(*mesh_args(example), vtpm=example["vtpm"], loops_a=loops_a, loops_b=loops_b)
    assert_same_result(r, cli)
    assert [l.tolist() for l in r.basis_a] == [l.tolist() for l in loops_a]


def test_result_load_and_to_dict(example, tmp_path):
    r = homap.infer(*mesh_args(example), vtpm=example["vtpm"])
    path = tmp_path / "r.json"
    path.write_text(r.to_json())
    again = homap.Result.load(path)
    assert again.to_dict() == r.to_dict()
    assert (again.homology_map == r.homology_map).all() and again.genus == 2
    assert "status optimal" in repr(r)


@pytest.mark.skipif(not SHARED.is_dir(), reason=f"shared data absent at {SHARED}")
def test_shared_double_torus_twists():
    """Paper Fig. 2 / 18: a full twist about the separating neck is invisible to homology, a handle twist is
    not."""
    VA, FA = homap.read_mesh(SHARED / "double_torus_round_iso.obj")
    VB, FB = homap.read_mesh(SHARED / "double_torus_blocky.obj")
    M = {k: homap.infer(VA, FA, VB, FB, vtpm=SHARED / f"double_torus_round_iso_on_blocky_{k}.vtpm").homology_map
         for k in ("id", "full_twist", "handle_twist")}
    assert (M["id"] == M["full_twist"]).all()
    assert not (M["id"] == M["handle_twist"]).all()


def test_p2p_21_matches_cli_and_the_point_map(example, tmp_path):
    """pyFM's p2p_21 (for each B vertex, the A vertex whose image is nearest) as a point map, array and file."""
    face_b, bary = read_vtpm_arrays(example["vtpm"], example["FB"])
    _, p2p_21 = cKDTree(image_positions(example, face_b, bary)).query(example["VB"])
    path = tmp_path / "p2p_21.txt"
    np.savetxt(path, p2p_21, fmt="%d")
    cli = cli_infer(tmp_path, "p2p", example["A"], example["B"], "--p2p-21", path)
    r = homap.infer(*mesh_args(example), p2p_21=p2p_21)
    assert r.map["kind"] == "p2p_21"
    assert r.map["samples"] == len(example["VB"])
    assert_same_result(r, cli)
    assert_same_result(homap.infer(*mesh_args(example), p2p_21=path), cli)
    assert (r.homology_map == np.array(example["cli"]["homology_map"])).all()
    with pytest.raises(ValueError, match="p2p_21"):
        homap.infer(*mesh_args(example), p2p_21=p2p_21[:-1])
    with pytest.raises(ValueError, match="vertex index of A"):
        homap.infer(*mesh_args(example), p2p_21=np.full(len(example["VB"]), len(example["VA"])))


def test_genus_zero_is_the_empty_map():
    V, F = homap.generate(0, 800)
    r = homap.infer(V, F, V, F, project=True)
    assert r.genus == 0
    assert r.homology_map.shape == (0, 0) and r.cohomology_map.shape == (0, 0)
    assert r.status == "optimal" and r.determined
    assert r.basis_a == [] and r.basis_b == []


def test_runner_up_carries_its_homology_map(example):
    r = homap.infer(*mesh_args(example), vtpm=example["vtpm"])
    ru = r.runner_up
    assert ru is not None
    assert (ru["homology_map"].T @ ru["cohomology_map"] == np.eye(4, dtype=np.int64)).all()
    assert ru["differing_columns"] == [j for j in range(4) if (ru["cohomology_map"][:, j] != r.cohomology_map[:, j]).any()]
    assert ru["differing_columns"]
