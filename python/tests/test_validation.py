"""Every validation error of the public API: a ValueError naming the argument, raised before C++ runs; and
errors from C++ arriving as ValueError with its message."""
import numpy as np
import pytest
import scipy.sparse as sp

import homap


@pytest.fixture(scope="module")
def torus():
    return homap.generate(1, vertices=400)


@pytest.fixture(scope="module")
def pair():
    VA, FA = homap.generate(1, vertices=400)
    VB, FB = homap.generate(1, vertices=600, family="plate")
    return VA, FA, VB, FB


def identity_v2v(pair):
    VA, FA, VB, FB = pair
    return np.zeros(len(VA), dtype=np.int64)


# ---- meshes ------------------------------------------------------------------------------------------------------

@pytest.mark.parametrize("mutate,message", [
    (lambda V, F: (V[:, :2], F), r"V: expected shape \(n, 3\), got \(\d+, 2\)"),
    (lambda V, F: (V.ravel(), F), r"V: expected shape \(n, 3\)"),
    (lambda V, F: (V[:0], F), r"V: no vertices"),
    (lambda V, F: (V.astype(complex), F), r"V: expected a real numeric array, got dtype complex128"),
    (lambda V, F: (V.astype(str), F), r"V: expected a real numeric array"),
    (lambda V, F: (np.where(np.arange(len(V))[:, None] == 5, np.nan, V), F), r"V: row 5 is not finite"),
    (lambda V, F: (np.where(np.arange(len(V))[:, None] == 3, np.inf, V), F), r"V: row 3 is not finite"),
    (lambda V, F: (V, F[:, :2]), r"F: expected shape \(n, 3\)"),
    (lambda V, F: (V, F[:0]), r"F: no faces"),
    (lambda V, F: (V, F.astype(float)), r"F: expected an integer array, got dtype float64"),
    (lambda V, F: (V, F.astype(bool)), r"F: expected an integer array, got dtype bool"),
    (lambda V, F: (V, np.where(np.arange(len(F))[:, None] == 4, -1, F)), r"F: row 4, column 0 is -1, below"),
    (lambda V, F: (V, np.where(np.arange(len(F))[:, None] == 9, len(V), F)),
     r"F: row 9, column 0 is \d+, but the vertex index must be < \d+"),
])
def test_mesh_validation(torus, mutate, message):
    V, F = mutate(*torus)
    with pytest.raises(ValueError, match=message):
        homap.homology_basis(V, F)


def test_max_index_is_exactly_n_minus_one(torus):
    """The largest allowed index is n - 1: F referencing vertex n fails even when every other check passes."""
    V, F = torus
    n = len(V)
    assert F.max() == n - 1  # the generated mesh uses every vertex, so its max index is the boundary case
    homap.homology_basis(V, F)  # fine
    G = F.copy()
    G[G == n - 1] = n
    with pytest.raises(ValueError, match=rf"F: row \d+, column \d is {n}, but the vertex index must be < {n}"):
        homap.homology_basis(V, G)


def test_int64_and_uint_faces_are_accepted(torus):
    V, F = torus
    l32, o32 = homap.homology_basis(V, F.astype(np.int32))
    l64, o64 = homap.homology_basis(V.astype(np.float32).astype(np.float64), F.astype(np.uint64))
    assert (o32 == o64).all()


def test_cpp_topology_error_is_value_error(torus):
    V, F = torus
    with pytest.raises(ValueError, match="boundary|not closed|edge"):
        homap.homology_basis(V, F[1:])  # a hole: the surface is no longer closed


def test_read_mesh_errors(tmp_path):
    with pytest.raises(ValueError, match="no such file"):
        homap.read_mesh(tmp_path / "missing.obj")
    bad = tmp_path / "bad.obj"
    bad.write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n")
    with pytest.raises(ValueError, match=r"bad\.obj:4"):
        homap.read_mesh(bad)


def test_write_read_mesh_round_trip(torus, tmp_path):
    V, F = torus
    for ext in ("obj", "off", "ply"):
        path = tmp_path / f"t.{ext}"
        homap.write_mesh(path, V, F)
        V2, F2 = homap.read_mesh(path)
        assert (V2 == V).all() and (F2 == F).all()


@pytest.mark.parametrize("kwargs,message", [
    (dict(genus=-1), r"generate: genus -1 is outside \[0, 64\]"),  # from C++
    (dict(genus=1.5), "genus: expected an integer"),
    (dict(genus=True), "genus: expected an integer"),
    (dict(genus=1, vertices=5), r"generate: target vertex count 5 is outside \[8, 20000000\]"),  # from C++
    (dict(genus=1, family="donut"), "family: expected 'ring-chain' or 'plate'"),
])
def test_generate_validation(kwargs, message):
    with pytest.raises(ValueError, match=message):
        homap.generate(**kwargs)


# ---- homology, harmonic, paths --------------------------------------------------------------------------------

def test_root_validation(torus):
    V, F = torus
    with pytest.raises(ValueError, match="root: -2 is below"):
        homap.homology_basis(V, F, root=-2)
    with pytest.raises(ValueError, match=rf"root: {len(V)} is out of range, must be < {len(V)}"):
        homap.homology_basis(V, F, root=len(V))
    with pytest.raises(ValueError, match="root: expected an integer"):
        homap.homology_basis(V, F, root=1.0)
    homap.homology_basis(V, F, root=len(V) - 1)


def test_loops_validation(torus):
    V, F = torus
    loops, _ = homap.homology_basis(V, F)
    with pytest.raises(ValueError, match="loops: expected a list"):
        homap.harmonic_basis(V, F, "loops.txt")
    with pytest.raises(ValueError, match=r"loops\[1\]: entry 0 is \d+, but the vertex index must be"):
        homap.harmonic_basis(V, F, [loops[0], np.r_[len(V), loops[1][1:]]])
    with pytest.raises(ValueError, match=r"loops\[0\]: expected an integer array"):
        homap.harmonic_basis(V, F, [loops[0].astype(float), loops[1]])
    with pytest.raises(ValueError, match=r"loops\[1\]: empty loop"):
        homap.harmonic_basis(V, F, [loops[0], np.array([], dtype=int)])
    with pytest.raises(ValueError, match="2g|basis|loops"):  # from C++: one loop is not a basis of H1(torus)
        homap.harmonic_basis(V, F, [loops[0]])
    with pytest.raises(ValueError, match="adjacent|not an edge"):  # from C++
        homap.harmonic_basis(V, F, [loops[0], loops[1][::2]])


def test_shortest_loop_validation(torus):
    V, F = torus
    loops, _ = homap.homology_basis(V, F)
    with pytest.raises(ValueError, match=r"h: expected shape \(2,\)"):
        homap.shortest_loop_in_class(V, F, loops, [1, 0, 0])
    with pytest.raises(ValueError, match="h: row 0 has non-integer"):
        homap.shortest_loop_in_class(V, F, loops, [0.5, 0])
    with pytest.raises(ValueError, match="through: .* out of range"):
        homap.shortest_loop_in_class(V, F, loops, [1, 0], through=len(V))


def test_cpp_numerical_error_is_runtime_error(torus):
    V, F = torus
    loops, _ = homap.homology_basis(V, F)
    with pytest.raises(RuntimeError, match="state"):  # NumericalError: the search budget is exhausted
        homap.shortest_loop_in_class(V, F, loops, [3, 2], max_states=5)
    with pytest.raises(ValueError, match="max_states: 0 is below"):
        homap.shortest_loop_in_class(V, F, loops, [1, 0], max_states=0)


def test_eigenbasis_validation(torus):
    V, F = torus
    with pytest.raises(ValueError, match="k: 0 is below"):
        homap.laplacian_eigenbasis(V, F, 0)
    with pytest.raises(ValueError, match="k: .* out of range"):
        homap.laplacian_eigenbasis(V, F, len(V))


# ---- infer: map keywords ---------------------------------------------------------------------------------------

def test_exactly_one_map_keyword(pair):
    with pytest.raises(ValueError, match="exactly one map keyword is needed .* 0 given"):
        homap.infer(*pair)
    with pytest.raises(ValueError, match="2 given: v2v, project"):
        homap.infer(*pair, v2v=identity_v2v(pair), project=True)
    with pytest.raises(ValueError, match="2 given: vtpm, softmap"):
        homap.infer(*pair, vtpm="x.vtpm", softmap="y.mtx")
    with pytest.raises(ValueError, match="align_landmarks goes with project=True"):
        homap.infer(*pair, v2v=identity_v2v(pair), align_landmarks=([0, 1, 2], [0, 1, 2]))


def test_infer_mesh_and_option_validation(pair):
    VA, FA, VB, FB = pair
    v2v = identity_v2v(pair)
    with pytest.raises(ValueError, match=r"VB: expected shape \(n, 3\)"):
        homap.infer(VA, FA, VB[:, :2], FB, v2v=v2v)
    with pytest.raises(ValueError, match=rf"FA: row \d+, column \d is {len(VA)}, but the vertex index must be"):
        homap.infer(VA, np.where(FA == len(VA) - 1, len(VA), FA), VB, FB, v2v=v2v)
    with pytest.raises(ValueError, match="objective: expected 'alignment' or 'integral'"):
        homap.infer(*pair, v2v=v2v, objective="best")
    with pytest.raises(ValueError, match="metric: expected 'edges' or 'hodge'"):
        homap.infer(*pair, v2v=v2v, metric="l2")
    with pytest.raises(ValueError, match="time_limit: -1 is below 0"):
        homap.infer(*pair, v2v=v2v, time_limit=-1)
    with pytest.raises(ValueError, match="time_limit: expected a finite number"):
        homap.infer(*pair, v2v=v2v, time_limit=float("nan"))
    with pytest.raises(ValueError, match="root_b: .* out of range"):
        homap.infer(*pair, v2v=v2v, root_b=len(VB))
    with pytest.raises(ValueError, match=r"loops_a\[0\]: entry 0 is -1, below"):
        homap.infer(*pair, v2v=v2v, loops_a=[[-1, 2, 3], [1, 2, 3]])


def test_genus_mismatch(pair):
    VA, FA, _, _ = pair
    VB, FB = homap.generate(2, vertices=600)
    with pytest.raises(ValueError, match="genus mismatch: A has genus 1, B has genus 2"):
        homap.infer(VA, FA, VB, FB, v2v=np.zeros(len(VA), dtype=int))


def test_vtpm_array_validation(pair):
    VA, FA, VB, FB = pair
    n, m = len(VA), len(FB)
    face = np.zeros(n, dtype=int)
    bary = np.tile([0.2, 0.3, 0.5], (n, 1))
    homap_ok = homap.infer(*pair, vtpm=(face, bary))  # all to one point: valid input
    assert homap_ok.map["samples"] == n
    cases = [
        ((face[:-1], bary), rf"vtpm\[0\] \(face_b\): expected shape \({n},\)"),
        ((face.astype(float), bary), r"vtpm\[0\] \(face_b\): expected an integer array"),
        ((np.r_[face[:-1], m], bary), rf"entry {n - 1} is {m}, but the face index of B must be < {m}"),
        ((np.r_[-2, face[1:]], bary), r"entry 0 is -2, below the smallest allowed face index of B -1"),
        ((np.full(n, -1), bary), r"vtpm: empty map"),
        ((face, bary[:, :2]), rf"vtpm\[1\] \(bary\): expected shape \({n}, 3\)"),
        ((face, np.where(np.arange(n)[:, None] == 2, [0.5, 0.6, 0.1], bary)), r"row 2 sums to 1.2"),
        ((face, np.where(np.arange(n)[:, None] == 3, [1.1, -0.1, 0.0], bary)), r"row 3 .* outside the triangle"),
        ((face, np.where(np.arange(n)[:, None] == 4, [np.nan, 0.5, 0.5], bary)), r"row 4 is not finite"),
        (face, r"vtpm: expected a pair"),
    ]
    for vtpm, message in cases:
        with pytest.raises(ValueError, match=message):
            homap.infer(*pair, vtpm=vtpm)
    with pytest.raises(ValueError, match="vtpm: no such file"):
        homap.infer(*pair, vtpm="/nonexistent.vtpm")


def test_vtpm_small_excursions_are_clamped(pair):
    VA = pair[0]
    n = len(VA)
    bary = np.tile([0.5, 0.5, 0.0], (n, 1))
    bary[:10] = [0.5005, 0.5, -0.0005]
    r = homap.infer(*pair, vtpm=(np.zeros(n, dtype=int), bary))
    assert r.map["clamped"] == 10


def test_vtpm_file_errors_from_cpp(pair, tmp_path):
    VA, FA, VB, FB = pair
    path = tmp_path / "bad.vtpm"
    path.write_text(f"{len(VA) + 1}\n{len(VB)}\n")
    with pytest.raises(ValueError, match=rf"bad\.vtpm:1: map is for {len(VA) + 1} vertices on A"):
        homap.infer(*pair, vtpm=path)


def test_v2v_validation(pair):
    VA, FA, VB, FB = pair
    n, nb = len(VA), len(VB)
    with pytest.raises(ValueError, match=rf"v2v: expected shape \({n},\)"):
        homap.infer(*pair, v2v=np.zeros(n + 1, dtype=int))
    with pytest.raises(ValueError, match=rf"v2v: entry 7 is {nb}, but the vertex index of B must be < {nb}"):
        homap.infer(*pair, v2v=np.where(np.arange(n) == 7, nb, 0))
    with pytest.raises(ValueError, match="v2v: entry 0 is -3, below"):
        homap.infer(*pair, v2v=np.r_[-3, np.zeros(n - 1, dtype=int)])
    with pytest.raises(ValueError, match="v2v: expected an integer array"):
        homap.infer(*pair, v2v=np.zeros(n))
    with pytest.raises(ValueError, match="v2v: empty map"):
        homap.infer(*pair, v2v=np.full(n, -1))
    r = homap.infer(*pair, v2v=np.where(np.arange(n) < 5, nb - 1, -1))  # max index nb - 1 is fine
    assert r.map["samples"] == 5


def test_landmark_validation(pair):
    VA, FA, VB, FB = pair
    with pytest.raises(ValueError, match="landmarks: 3 landmarks on A but 2 on B"):
        homap.infer(*pair, landmarks=([0, 1, 2], [0, 1]))
    with pytest.raises(ValueError, match=rf"landmarks\[1\]: entry 1 is {len(VB)}, but the vertex index of B"):
        homap.infer(*pair, landmarks=([0, 1], [0, len(VB)]))
    with pytest.raises(ValueError, match=r"landmarks\[0\]: entry 0 is -1, below"):
        homap.infer(*pair, landmarks=([-1, 1], [0, 1]))
    with pytest.raises(ValueError, match="landmarks: no landmarks"):
        homap.infer(*pair, landmarks=([], []))
    with pytest.raises(ValueError, match="landmarks: expected a pair"):
        homap.infer(*pair, landmarks=[0, 1, 2])
    with pytest.raises(ValueError, match="align_landmarks: rigid alignment needs at least 3 landmarks"):
        homap.infer(*pair, project=True, align_landmarks=([0, 1], [0, 1]))
    with pytest.raises(ValueError, match=r"align_landmarks\[0\]: .* vertex index of A must be"):
        homap.infer(*pair, project=True, align_landmarks=([0, 1, len(VA)], [0, 1, 2]))


def test_samples_validation(pair):
    VA, FA, VB, FB = pair
    w = np.array([[0.2, 0.3, 0.5]] * 3)
    ok = ([0, 1, 2], w, [0, 1, 2], w)
    r = homap.infer(*pair, samples=(np.array(ok[0]), w, np.array(ok[2]), w))
    assert r.map["samples"] == 3
    with pytest.raises(ValueError, match="samples: expected a path or"):
        homap.infer(*pair, samples=ok[:3])
    with pytest.raises(ValueError, match=rf"samples\[0\] \(face_a\): entry 2 is {len(FA)}, but the face index"):
        homap.infer(*pair, samples=(np.array([0, 1, len(FA)]), w, np.array(ok[2]), w))
    with pytest.raises(ValueError, match=r"samples\[2\] \(face_b\): expected shape \(3,\)"):
        homap.infer(*pair, samples=(np.array(ok[0]), w, np.array([0, 1]), w))
    with pytest.raises(ValueError, match=r"samples\[3\] \(bary_b\): row 1 sums to"):
        homap.infer(*pair, samples=(np.array(ok[0]), w, np.array(ok[2]), w * [[1], [2], [1]]))
    with pytest.raises(ValueError, match=r"samples\[1\] \(bary_a\): expected shape \(3, 3\)"):
        homap.infer(*pair, samples=(np.array(ok[0]), w[:2], np.array(ok[2]), w))
    with pytest.raises(ValueError, match="samples: no samples"):
        homap.infer(*pair, samples=(np.array([], dtype=int), w[:0], np.array([], dtype=int), w[:0]))


def test_fmap_validation(pair):
    VA, FA, VB, FB = pair
    phi_a, phi_b = np.ones((len(VA), 4)), np.ones((len(VB), 3))
    with pytest.raises(ValueError, match=r"fmap\[0\] \(C\): expected shape \(k_B, k_A\) = \(3, 4\)"):
        homap.infer(*pair, fmap=(np.eye(4), phi_a, phi_b))
    with pytest.raises(ValueError, match=rf"fmap\[1\] \(PhiA\): expected shape \({len(VA)}, n\)"):
        homap.infer(*pair, fmap=(np.ones((3, 4)), phi_a[1:], phi_b))
    with pytest.raises(ValueError, match=r"fmap\[0\] \(C\): row 1 is not finite"):
        homap.infer(*pair, fmap=(np.array([[1, 0], [np.nan, 1]]), "eigen", "eigen"))
    with pytest.raises(ValueError, match="give both bases PhiA and PhiB, or 'eigen' for both"):
        homap.infer(*pair, fmap=(np.eye(3), phi_a, None))
    with pytest.raises(ValueError, match="computing the eigenbases needs a square C"):
        homap.infer(*pair, fmap=(np.ones((3, 4)), "eigen", "eigen"))
    with pytest.raises(ValueError, match=r"fmap: expected \(C, PhiA, PhiB\)"):
        homap.infer(*pair, fmap=(np.eye(3), phi_a))
    with pytest.raises(ValueError, match=r"fmap: expected \(C, PhiA, PhiB\)"):
        homap.infer(*pair, fmap=np.eye(3))


def test_softmap_validation(pair):
    VA, FA, VB, FB = pair
    na, nb = len(VA), len(VB)
    with pytest.raises(ValueError, match="softmap: expected a scipy.sparse matrix"):
        homap.infer(*pair, softmap=np.ones((nb, na)))
    with pytest.raises(ValueError, match=rf"softmap: expected shape \(n_B, n_A\) = \({nb}, {na}\)"):
        homap.infer(*pair, softmap=sp.eye(na, nb, format="csr"))
    W = sp.csr_matrix((np.array([1.0, -2.0]), ([0, 4], [0, 3])), shape=(nb, na))
    with pytest.raises(ValueError, match=r"softmap: entry \(4, 3\) = -2 is negative or not finite"):  # from C++
        homap.infer(*pair, softmap=W)
    W = sp.csr_matrix((np.array([1.0, np.inf]), ([0, 4], [0, 3])), shape=(nb, na))
    with pytest.raises(ValueError, match=r"softmap: entry \(4, 3\) = inf"):
        homap.infer(*pair, softmap=W)


# ---- solve -------------------------------------------------------------------------------------------------------

J = np.array([[0, 1], [-1, 0]])


@pytest.mark.parametrize("args,message", [
    ((np.eye(3), np.eye(3), J, J), r"G: expected an \(n, n\) matrix with n = 2g > 0"),
    ((np.ones((2, 3)), np.eye(2), J, J), r"G: expected an \(n, n\) matrix"),
    ((np.array([[1, 0.5], [0, 1]]), np.eye(2), J, J), r"gram is not symmetric at entry \(0, 1\)"),  # from C++
    ((np.eye(2), np.eye(4), J, J), r"C: expected shape \(2, 2\)"),
    ((np.eye(2), np.array([[1, np.nan], [0, 1]]), J, J), "C: row 0 is not finite"),
    ((np.eye(2), np.eye(2), J * 0.5, J), "omega_a: row 0 has non-integer"),
    ((np.eye(2), np.eye(2), J, np.ones((2, 2))), "omega_b is not antisymmetric at entry"),  # from C++
    ((np.eye(2), np.eye(2), J, np.eye(4)), r"omega_b: expected shape \(2, 2\)"),
    ((-np.eye(2), np.eye(2), J, J), "positive definite|SPD"),  # from C++
    ((np.eye(2), np.eye(2), 2 * J, J), "unimodular"),  # from C++
])
def test_solve_validation(args, message):
    with pytest.raises(ValueError, match=message):
        homap.solve(*args)


@pytest.mark.parametrize("threads,message", [(-1, "threads: -1 is below"), (1.5, "threads: expected an integer"),
                                             (1025, "threads: 1025 is out of range")])
def test_solve_and_infer_threads_validation(threads, message, pair):
    with pytest.raises(ValueError, match=message):
        homap.solve(np.eye(2), np.eye(2), J, J, threads=threads)
    with pytest.raises(ValueError, match=message):
        homap.infer(*pair, v2v=identity_v2v(pair), threads=threads)


# ---- hostile inputs (issue 16): ValueError everywhere, never TypeError, OSError or AttributeError -----------------

@pytest.mark.parametrize("path, message", [
    (None, "path: expected a file path"),
    (3, "path: expected a file path"),
    ("/dev/zero", "path: not a regular file"),
])
def test_read_mesh_bad_paths(path, message):
    with pytest.raises(ValueError, match=message):
        homap.read_mesh(path)


def test_write_mesh_bad_path(torus):
    with pytest.raises(ValueError, match="path: expected a file path"):
        homap.write_mesh(None, *torus)


def test_degenerate_geometry_is_value_error(torus):
    V, F = torus
    V = V.copy()
    a, b, c = F[10]
    V[a] = (V[b] + V[c]) / 2  # a zero-area triangle: was "CHOLMOD factorization failed" (RuntimeError)
    with pytest.raises(ValueError, match="face 10 is degenerate: it has zero area"):
        homap.homology_basis(V, F)


def test_result_load_errors(tmp_path):
    with pytest.raises(ValueError, match="no such file"):
        homap.Result.load(tmp_path / "missing.json")
    with pytest.raises(ValueError, match="not a regular file"):
        homap.Result.load(tmp_path)
    (tmp_path / "array.json").write_text("[1, 2]")
    with pytest.raises(ValueError, match="array.json: expected a JSON object"):
        homap.Result.load(tmp_path / "array.json")
    (tmp_path / "other.json").write_text('{"genus": 1}')
    with pytest.raises(ValueError, match="other.json: not a homap result: keys 'homology_map', 'basis_a', 'basis_b' are missing"):
        homap.Result.load(tmp_path / "other.json")
    (tmp_path / "broken.json").write_text('{"genus": ')
    with pytest.raises(ValueError, match="broken.json: invalid JSON"):
        homap.Result.load(tmp_path / "broken.json")
    (tmp_path / "deep.json").write_text("[" * 100000 + "]" * 100000)
    with pytest.raises(ValueError, match="deep.json: invalid JSON: nested deeper than 64 levels"):
        homap.Result.load(tmp_path / "deep.json")
    with pytest.raises(ValueError, match="result: key 'homology_map': expected a 2 x 2 matrix"):
        homap.Result.from_json('{"genus": 1, "homology_map": 5, "basis_a": [], "basis_b": []}')


@pytest.mark.parametrize("index", [2**31, 10**30])
def test_benchmark_instance_index_bound(index):
    with pytest.raises(ValueError, match="index"):
        homap.benchmark_instance(2, 0.1, index)


@pytest.mark.parametrize("smoothness", [0, 1e308])
def test_smoothness_out_of_range_is_value_error(pair, smoothness):
    with pytest.raises(ValueError, match=r"smoothness weight must be in \(0, 1e6\]"):
        homap.infer(*pair, v2v=identity_v2v(pair), smoothness=smoothness)  # 1e308 was a RuntimeError
