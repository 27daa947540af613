"""The stage functions on their own: bases, harmonic forms, operators, shortest loops, the exact solver; checked
against invariants, numpy re-implementations, brute force and the CLI."""
import itertools
import json

import numpy as np
import pytest

import homap
from conftest import run_cli


def cotan_operators(V, F):
    """Cotan Laplacian (PSD), lumped mass and the per-edge cotan weights, written in plain numpy/scipy."""
    import scipy.sparse as sp
    n = len(V)
    rows, cols, vals = [], [], []
    for k in range(3):
        i, j, o = F[:, (k + 1) % 3], F[:, (k + 2) % 3], F[:, k]
        u, w = V[i] - V[o], V[j] - V[o]
        cot = np.einsum("ij,ij->i", u, w) / np.linalg.norm(np.cross(u, w), axis=1)
        rows += [i, j, i, j]
        cols += [j, i, i, j]
        vals += [-cot / 2, -cot / 2, cot / 2, cot / 2]
    L = sp.csc_matrix((np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))), shape=(n, n))
    area = np.linalg.norm(np.cross(V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]]), axis=1) / 2
    mass = np.bincount(F.ravel(), weights=np.repeat(area / 3, 3), minlength=n)
    return L, mass


def loop_integral(forms, edges, loop):
    index = {(int(i), int(j)): e for e, (i, j) in enumerate(edges)}
    total = np.zeros(forms.shape[1])
    for p, q in zip(loop, np.roll(loop, -1)):
        total += forms[index[(p, q)]] if p < q else -forms[index[(q, p)]]
    return total


def loop_length(V, loop):
    return np.linalg.norm(V[np.roll(loop, -1)] - V[loop], axis=1).sum()


@pytest.fixture(scope="module")
def genus2():
    return homap.generate(2, vertices=1500)


@pytest.fixture(scope="module")
def torus():
    return homap.generate(1, vertices=800)


def test_generate_is_deterministic_and_has_the_genus():
    for g, family in ((0, "ring-chain"), (1, "plate"), (3, "ring-chain"), (2, "plate")):
        V, F = homap.generate(g, vertices=1200, family=family)
        V2, F2 = homap.generate(g, vertices=1200, family=family)
        assert (V == V2).all() and (F == F2).all()
        n_edges = len(F) * 3 // 2
        assert len(V) - n_edges + len(F) == 2 - 2 * g
        assert V.dtype == np.float64 and F.shape[1] == 3


def test_homology_basis_matches_cli_result(example):
    loops, omega = homap.homology_basis(example["VA"], example["FA"])
    assert [l.tolist() for l in loops] == example["cli"]["basis_a"]
    assert omega.tolist() == example["cli"]["intersection_form_a"]


def test_homology_basis_invariants(genus2):
    V, F = genus2
    for root in (None, 0, len(V) - 1):
        loops, omega = homap.homology_basis(V, F, root=root)
        assert len(loops) == 4 and omega.shape == (4, 4)
        assert (omega == -omega.T).all() and round(abs(np.linalg.det(omega))) == 1
        if root is not None:
            assert all(l[0] == root for l in loops)  # tree-cotree loops start at the root
        for i, loop in enumerate(loops):
            assert (homap.homology_coordinates(V, F, loops, loop) == np.eye(4, dtype=int)[i]).all()


def test_harmonic_basis_duality_closed_coclosed(genus2):
    V, F = genus2
    loops, _ = homap.homology_basis(V, F)
    forms, edges = homap.harmonic_basis(V, F, loops)
    assert forms.shape == (len(F) * 3 // 2, 4) and edges.shape == (forms.shape[0], 2)
    assert (edges[:, 0] < edges[:, 1]).all()
    periods = np.array([loop_integral(forms, edges, l) for l in loops])
    assert np.abs(periods - np.eye(4)).max() < 1e-8
    index = {(int(i), int(j)): e for e, (i, j) in enumerate(edges)}
    # closed: the sum around every face vanishes
    face_sums = np.zeros((len(F), 4))
    for k in range(3):
        for f, (p, q) in enumerate(zip(F[:, k], F[:, (k + 1) % 3])):
            face_sums[f] += forms[index[(p, q)]] if p < q else -forms[index[(q, p)]]
    assert np.abs(face_sums).max() < 1e-9
    # co-closed: the cotan-weighted divergence vanishes at every vertex (weights from numpy's Laplacian)
    L, _ = cotan_operators(V, F)
    w = -np.asarray(L[edges[:, 0], edges[:, 1]]).ravel()
    flux = w[:, None] * forms
    div = np.zeros((len(V), 4))
    np.add.at(div, edges[:, 0], flux)
    np.add.at(div, edges[:, 1], -flux)
    scale = np.zeros((len(V), 4))
    np.add.at(scale, edges[:, 0], np.abs(flux))
    np.add.at(scale, edges[:, 1], np.abs(flux))
    assert np.abs(div).max() < 1e-6 * scale.max()
    # default loops: the tree-cotree basis
    forms2, _ = homap.harmonic_basis(V, F)
    assert np.allclose(forms2, forms)


def test_operators_match_numpy(genus2):
    V, F = genus2
    L, mass = cotan_operators(V, F)
    L_h = homap.cotan_laplacian(V, F)
    assert L_h.shape == (len(V), len(V))
    assert abs(L_h - L).max() < 1e-10 * abs(L).max()
    assert np.allclose(homap.lumped_mass(V, F), mass, rtol=1e-12)


def test_laplacian_eigenbasis_matches_scipy(genus2):
    import scipy.sparse as sp
    from scipy.sparse.linalg import eigsh
    V, F = genus2
    evals, phi = homap.laplacian_eigenbasis(V, F, 8)
    L, mass = cotan_operators(V, F)
    ref = eigsh(L, k=8, M=sp.diags(mass), sigma=-1e-6, which="LM")[0]
    assert np.allclose(evals, np.sort(ref), rtol=1e-6, atol=1e-9)
    assert np.allclose(phi.T @ (mass[:, None] * phi), np.eye(8), atol=1e-8)


def test_shortest_loop_in_class(torus):
    V, F = torus
    loops, _ = homap.homology_basis(V, F)
    for h in ([1, 0], [0, 1], [1, 1], [-1, 2]):
        loop = homap.shortest_loop_in_class(V, F, loops, h)
        assert (homap.homology_coordinates(V, F, loops, loop) == h).all()
    root = int(loops[0][0])
    for i in range(2):
        h = np.eye(2, dtype=int)[i]
        loop = homap.shortest_loop_in_class(V, F, loops, h, through=root)
        assert root in loop.tolist()
        assert loop_length(V, loop) <= loop_length(V, loops[i]) + 1e-12  # exact through the root
    assert homap.shortest_loop_in_class(V, F, loops, [0, 0]).size == 0


def symplectic_brute_force(G, C, omega_a, omega_b, bound):
    best, best_m = np.inf, None
    for entries in itertools.product(range(-bound, bound + 1), repeat=4):
        M = np.array(entries).reshape(2, 2)
        if (M @ omega_a @ M.T == omega_b).all():
            obj = sum((M[:, j] - C[:, j]) @ G @ (M[:, j] - C[:, j]) for j in range(2))
            if obj < best:
                best, best_m = obj, M
    return best, best_m


def test_solve_genus1_against_brute_force():
    rng = np.random.default_rng(3)
    J = np.array([[0, 1], [-1, 0]])
    for trial in range(6):
        Q = rng.normal(size=(2, 2))
        G = Q @ Q.T + 0.3 * np.eye(2)
        C = rng.normal(scale=2.0, size=(2, 2))
        omega_b = J if trial % 2 == 0 else -J
        best, best_m = symplectic_brute_force(G, C, J, omega_b, 6)
        out = homap.solve(G, C, J, omega_b)
        assert out["status"] == "optimal"
        assert out["objective"] == pytest.approx(best, rel=1e-9, abs=1e-12)
        assert (out["cohomology_map"] @ J @ out["cohomology_map"].T == omega_b).all()
        assert (out["homology_map"].T @ out["cohomology_map"] == np.eye(2, dtype=int)).all()
        if out["runner_up"] is not None:
            assert out["runner_up"]["objective"] >= out["objective"] - 1e-12


def test_solve_flags_uninformative_columns():
    # A genus-2 target whose second column is (nearly) zero: the map says nothing about that class.
    J = np.array([[0, 0, 1, 0], [0, 0, 0, 1], [-1, 0, 0, 0], [0, -1, 0, 0]])
    C = np.eye(4) + 0.05 * np.arange(16).reshape(4, 4) / 16
    C[:, 1] = [0.1, -0.2, 0.05, 0.0]
    out = homap.solve(np.eye(4), C, J, J, time_limit=5)
    assert out["uninformative_columns"] == [1]
    assert (out["cohomology_map"] @ J @ out["cohomology_map"].T == J).all()
    assert homap.solve(np.eye(4), np.eye(4), J, J)["uninformative_columns"] == []


def test_benchmark_instance_is_solved_to_its_planted_matrix():
    # A low-noise benchmark cell: the optimum is the planted matrix; the same instance as bench_matching's.
    inst = homap.benchmark_instance(3, 0.05, 1)
    assert (inst["omega_a"] != homap.benchmark_instance(3, 0.05, 0)["omega_a"]).any()  # odd index: non-canonical
    out = homap.solve(inst["G"], inst["C"], inst["omega_a"], inst["omega_b"], time_limit=30)
    assert out["status"] == "optimal"
    assert (out["cohomology_map"] == inst["planted"]).all()
    degen = homap.benchmark_instance(4, -1, 2)
    assert sum(not degen["C"][:, j].any() for j in range(8)) == 2


@pytest.mark.parametrize("args, message", [
    ((0, 0.1, 0), "genus: 0 is below"), ((2, 0.1, -1), "index: -1 is below"), ((2, float("nan"), 0), "sigma"),
    ((2.5, 0.1, 0), "genus: expected an integer"),
])
def test_benchmark_instance_validation(args, message):
    with pytest.raises(ValueError, match=message):
        homap.benchmark_instance(*args)


def test_solve_thread_count_changes_nothing_but_time():
    # A genus-3 target with noise: the root's subtrees are searched in parallel, reproducibly.
    rng = np.random.default_rng(7)
    n = 6
    J = np.block([[np.zeros((3, 3)), np.eye(3)], [-np.eye(3), np.zeros((3, 3))]]).astype(int)
    Q = rng.normal(size=(n, n))
    G = Q @ Q.T + n * np.eye(n)
    C = np.eye(n) + 0.4 * rng.normal(size=(n, n))
    outs = [homap.solve(G, C, J, J, time_limit=30, threads=t) for t in (1, 2)]
    assert outs[0]["status"] == outs[1]["status"] == "optimal"
    assert outs[0]["nodes"] == outs[1]["nodes"]
    assert (outs[0]["cohomology_map"] == outs[1]["cohomology_map"]).all()
    assert outs[0]["objective"] == outs[1]["objective"]


def test_solve_reproduces_infer(example):
    cli = example["cli"]
    out = homap.solve(np.array(cli["solver"]["gram"]), np.array(cli["unconstrained_cohomology_map"]),
                      cli["intersection_form_a"], cli["intersection_form_b"])
    assert out["cohomology_map"].tolist() == cli["cohomology_map"]
    assert out["homology_map"].tolist() == cli["homology_map"]
    assert out["objective"] == cli["objective"]


def test_solve_matches_cli_solve(example, tmp_path):
    cli = example["cli"]
    instance = {"gram": cli["solver"]["gram"], "target": cli["unconstrained_cohomology_map"],
                "omega_a": cli["intersection_form_a"], "omega_b": cli["intersection_form_b"]}
    path = tmp_path / "instance.json"
    path.write_text(json.dumps(instance))
    p = run_cli("solve", path, "-o", tmp_path / "out.json", "--runner-up-gap", 3)
    assert p.returncode == 0, p.stderr
    ref = json.loads((tmp_path / "out.json").read_text())
    out = homap.solve(*(np.array(instance[k]) for k in ("gram", "target", "omega_a", "omega_b")), runner_up_gap=3)
    assert set(ref) <= set(out)
    for key in ("cohomology_map", "homology_map"):
        assert out[key].tolist() == ref[key]
    for key in ("objective", "lower_bound", "status", "nodes"):
        assert out[key] == ref[key], key
    if ref["runner_up"] is None:
        assert out["runner_up"] is None
    else:
        assert out["runner_up"]["cohomology_map"].tolist() == ref["runner_up"]["cohomology_map"]
        assert out["runner_up"]["objective"] == ref["runner_up"]["objective"]
