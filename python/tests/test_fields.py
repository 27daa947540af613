"""Fields and classes (Sec. 6.3, docs/fields.md): integration along loops, shortest paths in a class, class and
cohomology transfer, harmonic and direction fields carried from A to B, through Python and the CLI; the Fig. 10
situations on the reference pairs."""
import base64
import json

import numpy as np
import pytest

import homap
from conftest import SHARED, cli_infer, run_cli
from test_stages import loop_integral


@pytest.fixture(scope="module")
def genus2():
    V, F = homap.generate(2, vertices=1500)
    loops, omega = homap.homology_basis(V, F)
    return V, F, loops, omega


@pytest.fixture(scope="module")
def example_result(example):
    return homap.Result.from_json(json.dumps(example["cli"]))


# ---- integrate, edges, paths ------------------------------------------------------------------------------------

def test_integrate_matches_an_independent_edge_dictionary(genus2):
    V, F, loops, _ = genus2
    forms, E = homap.harmonic_basis(V, F, loops)
    assert (homap.edges(V, F) == E).all() and (E[:, 0] < E[:, 1]).all()
    for i, loop in enumerate(loops):
        np.testing.assert_allclose(homap.integrate(V, F, forms, loop), loop_integral(forms, E, loop), atol=1e-12)
        np.testing.assert_allclose(homap.integrate(V, F, forms, loop), np.eye(len(loops))[i], atol=1e-9)
        assert homap.integrate(V, F, forms[:, i], loop) == pytest.approx(1, abs=1e-9)  # one form: a float


def test_integrate_halfedges_and_open_paths(genus2):
    V, F, loops, _ = genus2
    phi = np.random.default_rng(1).normal(size=len(V))
    E = homap.edges(V, F)
    exact = phi[E[:, 1]] - phi[E[:, 0]]
    path = homap.shortest_path_in_class(V, F, loops, 0, 200, [0, 0, 0, 0])
    assert homap.integrate(V, F, exact, path, closed=False) == pytest.approx(phi[200] - phi[0], abs=1e-12)
    # The same path as halfedges h = 3 f + k (from F[f, k] to F[f, (k + 1) % 3]).
    where = {(int(F[f, k]), int(F[f, (k + 1) % 3])): 3 * f + k for f in range(len(F)) for k in range(3)}
    halfedges = [where[(int(p), int(q))] for p, q in zip(path[:-1], path[1:])]
    assert homap.integrate(V, F, exact, halfedges=halfedges, closed=False) == pytest.approx(phi[200] - phi[0], abs=1e-12)
    loop = loops[0]
    closed = [where[(int(p), int(q))] for p, q in zip(loop, np.roll(loop, -1))]
    forms, _ = homap.harmonic_basis(V, F, loops)
    np.testing.assert_allclose(homap.integrate(V, F, forms, halfedges=closed), np.eye(4)[0], atol=1e-9)


def test_integrate_bad_input(genus2):
    V, F, loops, _ = genus2
    E = homap.edges(V, F)
    form = np.ones(len(E))
    not_adjacent = [0, int(np.argmax(np.linalg.norm(V - V[0], axis=1)))]
    with pytest.raises(ValueError, match="position 0: vertices 0 and .* are not joined by an edge"):
        homap.integrate(V, F, form, not_adjacent, closed=False)
    with pytest.raises(ValueError, match=r"form: expected shape \(%d, n\)" % len(E)):
        homap.integrate(V, F, np.ones(5), loops[0])
    bad = form.copy()
    bad[3] = np.nan
    with pytest.raises(ValueError, match="form: row 3 is not finite"):
        homap.integrate(V, F, bad, loops[0])
    with pytest.raises(ValueError, match="exactly one of loop"):
        homap.integrate(V, F, form)
    with pytest.raises(ValueError, match="halfedges: entry 0 is .* must be <"):
        homap.integrate(V, F, form, halfedges=[3 * len(F)])
    with pytest.raises(ValueError, match="ends at vertex"):
        homap.integrate(V, F, form, halfedges=[0, 0])
    with pytest.raises(ValueError, match="vertex index"):
        homap.integrate(V, F, form, [0, len(V)])


def test_shortest_path_in_class(genus2):
    V, F, loops, _ = genus2
    base = homap.shortest_path_in_class(V, F, loops, 5, 700, np.zeros(4, int))
    h0 = homap.path_class(V, F, loops, base)
    for dh in np.eye(4, dtype=int):
        path = homap.shortest_path_in_class(V, F, loops, 5, 700, h0 + dh)
        assert path[0] == 5 and path[-1] == 700
        assert (homap.path_class(V, F, loops, path) == h0 + dh).all()
        # path followed by base backwards is a closed loop in class dh
        loop = np.concatenate([path, base[::-1][1:-1]])
        assert (homap.homology_coordinates(V, F, loops, loop) == dh).all()
    with pytest.raises(ValueError, match=r"h: expected shape \(4,\)"):
        homap.shortest_path_in_class(V, F, loops, 5, 700, [1, 0])
    with pytest.raises(ValueError, match="target: .* out of range"):
        homap.shortest_path_in_class(V, F, loops, 5, len(V), [0, 0, 0, 0])


def test_class_and_cohomology_transfer(example_result):
    M = example_result.homology_map
    Mbar = homap.cohomology_map(example_result)
    assert (Mbar == np.round(np.linalg.inv(M).T)).all()
    h = np.array([[1, 0], [0, 1], [-1, 0], [2, 0]])
    assert (homap.transfer_classes(example_result, h) == M @ h).all()
    x = np.array([0.5, -1.0, 2.0, 0.25])
    np.testing.assert_allclose(homap.transfer_cohomology(example_result, x), Mbar @ x)
    np.testing.assert_allclose(homap.transfer_turning_numbers(M, [1, 0, 0, 0]), Mbar[:, 0])
    # Pairing is preserved: ⟨M̄ x, M h⟩ = ⟨x, h⟩.
    assert homap.transfer_cohomology(M, x) @ (M @ h[:, 0]) == pytest.approx(x @ h[:, 0])
    with pytest.raises(ValueError, match="not unimodular|det"):
        homap.transfer_cohomology(np.diag([2, 1, 1, 1]), x)
    with pytest.raises(ValueError, match=r"x: expected shape \(4, n\)"):
        homap.transfer_cohomology(M, [1, 2])
    with pytest.raises(ValueError, match="h: row 0 has non-integer"):
        homap.transfer_classes(M, [0.5, 0, 0, 0])
    with pytest.raises(ValueError, match="not finite"):
        homap.transfer_cohomology(M, [np.nan, 0, 0, 0])


# ---- harmonic fields ------------------------------------------------------------------------------------------

def image_periods(VB, FB, result, form_b):
    """Periods of a form on B along shortest loops in the classes M e_i (the images of A's basis loops)."""
    return np.array([homap.integrate(VB, FB, form_b, homap.shortest_loop_in_class(VB, FB, result.basis_b, col))
                     for col in result.homology_map.T])


def test_harmonic_transfer_preserves_periods_along_images(example, example_result):
    VA, FA, VB, FB, r = example["VA"], example["FA"], example["VB"], example["FB"], example_result
    x = np.array([1.0, -0.5, 0.25, 2.0])
    forms_a, E = homap.harmonic_basis(VA, FA, r.basis_a)
    phi = np.random.default_rng(2).normal(size=len(VA))
    closed = forms_a @ x + (phi[E[:, 1]] - phi[E[:, 0]])  # same class, not harmonic
    vectors = homap.harmonic_field(VA, FA, r.basis_a, x)[1]
    e1, e2 = homap.face_frames(VA, FA)
    normals = np.cross(e1, e2)
    grad_phi = np.zeros_like(vectors)
    for k in range(3):  # ∇ of the PL function phi: Σ φ_k n × (opposite edge) / 2A
        opp = VA[FA[:, (k + 2) % 3]] - VA[FA[:, (k + 1) % 3]]
        area2 = np.linalg.norm(np.cross(VA[FA[:, 1]] - VA[FA[:, 0]], VA[FA[:, 2]] - VA[FA[:, 0]]), axis=1)
        grad_phi += phi[FA[:, k], None] * np.cross(normals, opp) / area2[:, None]
    for kwargs in ({"form": closed}, {"face_vectors": vectors + grad_phi}, {"coefficients": x}):
        out = homap.transfer_harmonic_field(VA, FA, VB, FB, r, **kwargs)
        np.testing.assert_allclose(out["coefficients_a"], x, atol=1e-8)
        np.testing.assert_allclose(out["coefficients_b"], homap.cohomology_map(r) @ x, atol=1e-8)
        assert out["vectors_b"].shape == (len(FB), 3)
    np.testing.assert_allclose(image_periods(VB, FB, r, out["form_b"]), x, atol=1e-8)


def test_harmonic_bad_input(example, example_result):
    VA, FA, VB, FB, r = example["VA"], example["FA"], example["VB"], example["FB"], example_result
    forms_a, E = homap.harmonic_basis(VA, FA, r.basis_a)
    bent = forms_a[:, 0].copy()
    bent[10] += 0.3
    with pytest.raises(ValueError, match=r"not closed: max_f \|d1 α\| / max_e \|α\| = [0-9.e+-]+ \(face \d+\)"):
        homap.transfer_harmonic_field(VA, FA, VB, FB, r, form=bent)
    with pytest.raises(ValueError, match=r"form: expected shape"):
        homap.transfer_harmonic_field(VA, FA, VB, FB, r, form=bent[:-1])
    with pytest.raises(ValueError, match="face_vectors: row 2 is not finite"):
        v = np.zeros((len(FA), 3))
        v[2, 0] = np.inf
        homap.transfer_harmonic_field(VA, FA, VB, FB, r, face_vectors=v)
    with pytest.raises(ValueError, match="exactly one of form, face_vectors or coefficients; 2 given"):
        homap.transfer_harmonic_field(VA, FA, VB, FB, r, coefficients=[1, 0, 0, 0], form=bent)
    with pytest.raises(ValueError, match=r"coefficients: expected shape \(4,\)"):
        homap.transfer_harmonic_field(VA, FA, VB, FB, r, coefficients=[1, 0])
    with pytest.raises(ValueError, match="genus mismatch"):
        V1, F1 = homap.generate(1, 500)
        homap.transfer_harmonic_field(VA, FA, V1, F1, r, coefficients=[1, 0, 0, 0])


# ---- direction fields -----------------------------------------------------------------------------------------

def test_direction_field_design_and_transfer(example, example_result):
    VA, FA, VB, FB, r = example["VA"], example["FA"], example["VB"], example["FB"], example_result
    cones = {int(v): -1 for v in np.linspace(100, len(VA) - 100, 8).astype(int)}
    t_a = np.array([1, 0, 2, -1])
    on_a = homap.design_direction_field(VA, FA, r.basis_a, 4, cones, t_a)
    assert on_a["unrealized"].size == 0 and on_a["turning_realized"]
    assert sorted(on_a["analysis"]["singularities"]) == sorted(cones)
    analysis = homap.analyze_direction_field(VA, FA, r.basis_a, 4, vectors=on_a["vectors"])
    assert (analysis["turning_numbers"] == t_a).all()
    out = homap.transfer_direction_field(VA, FA, VB, FB, r, 4, angles=on_a["angles"], vtpm=example["vtpm"])
    b = out["on_b"]["analysis"]
    assert (out["turning_numbers_b"] == homap.cohomology_map(r) @ t_a).all()
    assert (b["turning_numbers"] == out["turning_numbers_b"]).all()
    assert (r.homology_map.T @ b["turning_numbers"] == t_a).all()  # along the images of A's loops
    assert (b["vertex_index"] == out["vertex_index_b"]).all() and b["vertex_index"].sum() == 4 * (2 - 2 * 2)
    # each cone lands at the nearest corner of its image under the vtpm
    from conftest import read_vtpm_arrays
    face_b, bary = read_vtpm_arrays(example["vtpm"], FB)
    expected = sorted(int(FB[face_b[v]][np.argmin(np.linalg.norm(VB[FB[face_b[v]]] - bary[v] @ VB[FB[face_b[v]]],
                                                                  axis=1))]) for v in cones)
    assert sorted(b["singularities"].tolist()) == expected
    assert b["dirichlet_energy"] > 0


def test_direction_field_bad_input(example, example_result, genus2):
    VA, FA, VB, FB, r = example["VA"], example["FA"], example["VB"], example["FB"], example_result
    V, F, loops, _ = genus2
    with pytest.raises(ValueError, match="Poincaré–Hopf needs χ = -2"):
        homap.design_direction_field(V, F, loops, 4, {3: -1}, [0, 0, 0, 0])
    with pytest.raises(ValueError, match="n: expected 1 .* got 3"):
        homap.design_direction_field(V, F, loops, 3, {3: -2, 50: -4}, [0, 0, 0, 0])
    with pytest.raises(ValueError, match="angles: row 5 is not finite"):
        a = np.zeros(len(F))
        a[5] = np.nan
        homap.analyze_direction_field(V, F, loops, 1, angles=a)
    with pytest.raises(ValueError, match="face 0 has a vector with no component in the face plane"):
        homap.analyze_direction_field(V, F, loops, 1, vectors=np.zeros((len(F), 3)))
    with pytest.raises(ValueError, match="exactly one of vtpm"):
        homap.transfer_direction_field(VA, FA, VB, FB, r, 1, angles=np.zeros(len(FA)))
    with pytest.raises(ValueError, match=r"v2v: expected shape"):
        homap.transfer_direction_field(VA, FA, VB, FB, r, 1, angles=np.zeros(len(FA)), v2v=[0, 1])
    # Cones of A that land on one vertex of B add up, beyond what that vertex can carry: refused, naming it.
    cones = {int(v): -1 for v in np.linspace(30, len(VA) - 30, 8).astype(int)}
    field = homap.design_direction_field(VA, FA, r.basis_a, 4, cones, [0, 0, 0, 0])
    with pytest.raises(ValueError, match=r"vertex 0 \(degree \d+\) cannot carry index -8/4"):
        homap.transfer_direction_field(VA, FA, VB, FB, r, 4, angles=field["angles"], v2v=np.zeros(len(VA), int))
    reversing = homap.Result({**r.to_dict(), "orientation": "reversing"})
    with pytest.raises(ValueError, match="reverses orientation"):
        homap.transfer_direction_field(VA, FA, VB, FB, reversing, 1, angles=np.zeros(len(FA)), v2v=np.zeros(len(VA), int))


def test_cli_field_with_v2v(example, example_result, tmp_path):
    d, r = example["dir"], example_result
    res = tmp_path / "r.json"
    res.write_text(json.dumps(example["cli"]))
    VA, FA, VB = example["VA"], example["FA"], example["VB"]
    # A v2v map: every vertex of A to the nearest vertex of B (the example's meshes overlap in space).
    image = np.array([int(np.argmin(np.linalg.norm(VB - p, axis=1))) for p in VA])
    v2v = tmp_path / "map.v2v"
    v2v.write_text("\n".join(map(str, image)) + "\n")
    cones = {int(v): -1 for v in np.linspace(30, len(VA) - 30, 8).astype(int)}
    field = homap.design_direction_field(VA, FA, r.basis_a, 4, cones, [0, 0, 1, 0])
    vectors = tmp_path / "vectors.txt"
    np.savetxt(vectors, field["vectors"])
    p = run_cli("field", res, d / "A.obj", d / "B.obj", "--direction-field", vectors, "--n", 4, "--v2v", v2v,
                "--out", tmp_path / "out", "-q")
    assert p.returncode == 0, p.stderr
    summary = json.loads((tmp_path / "out" / "field.json").read_text())
    on_b = {c["vertex"]: c["index"] for c in summary["direction"]["on_b"]["singularities"]}
    expected = {}
    for v in cones:
        expected[int(image[v])] = expected.get(int(image[v]), 0) - 1
    assert on_b == expected
    assert summary["direction"]["on_b"]["turning_numbers"] == (homap.cohomology_map(r) @ [0, 0, 1, 0]).tolist()


# ---- CLI ------------------------------------------------------------------------------------------------------

def test_cli_classes_and_shortest(example, tmp_path):
    d = example["dir"]
    res = tmp_path / "r.json"
    res.write_text(json.dumps(example["cli"]))
    p = run_cli("classes", res, "--class", "1 0 0 0", "--cohomology", "1,2,3,4", "--turning", "0 0 0 1")
    assert p.returncode == 0, p.stderr
    M = np.array(example["cli"]["homology_map"])
    Mbar = np.round(np.linalg.inv(M).T).astype(int)
    lines = {l.split()[0]: l for l in p.stdout.splitlines() if not l.startswith("#")}
    assert lines["class"].endswith("-> [%s] on B" % " ".join(map(str, M[:, 0])))
    assert lines["turning"].endswith("-> [%s] on B" % " ".join(map(str, Mbar[:, 3])))
    p = run_cli("classes", res, "--class", "1 0 0")
    assert p.returncode == 2 and "3 numbers, expected 2g = 4" in p.stderr
    p = run_cli("classes", res, "--cohomology", "1 x 0 0")
    assert p.returncode == 2 and '"x" is not a finite number' in p.stderr

    out = tmp_path / "loop.txt"
    p = run_cli("shortest", d / "B.obj", "--result", res, "--side", "b", "--class", "0 1 0 0", "-o", out, "-q")
    assert p.returncode == 0, p.stderr
    VB, FB = example["VB"], example["FB"]
    loop = np.array(out.read_text().splitlines()[-1].split(), dtype=int)
    result = homap.Result.from_json(res.read_text())
    assert (homap.homology_coordinates(VB, FB, result.basis_b, loop) == [0, 1, 0, 0]).all()
    p = run_cli("shortest", d / "B.obj", "--result", res, "--side", "b", "--class", "0 1 0 0", "--from", "3",
                "--to", "40", "-o", out, "-q")
    assert p.returncode == 0, p.stderr
    path = np.array(out.read_text().splitlines()[-1].split(), dtype=int)
    assert path[0] == 3 and path[-1] == 40
    assert (homap.path_class(VB, FB, result.basis_b, path) == [0, 1, 0, 0]).all()
    p = run_cli("shortest", d / "B.obj", "--result", res, "--side", "a", "--class", "0 1 0 0", "-o", out)
    assert p.returncode == 2 and "basis_a" in p.stderr  # A's basis does not fit B
    p = run_cli("shortest", d / "B.obj", "--result", res, "--class", "0 1 0 0", "--from", "3", "-o", out)
    assert p.returncode == 2 and "--from and --to go together" in p.stderr
    # A large multiple needs a covering search far beyond a small budget: exit 3 in bounded time, naming the
    # option, and no output written.
    big = tmp_path / "never.txt"
    p = run_cli("shortest", d / "B.obj", "--result", res, "--side", "b", "--class", "50 0 0 0", "--max-states",
                "100000", "-o", big)
    assert p.returncode == 3 and "--max-states" in p.stderr and not big.exists(), p.stderr
    p = run_cli("shortest", d / "B.obj", "--result", res, "--side", "b", "--class", "0 1 0 0", "--max-states", "0",
                "-o", big)
    assert p.returncode == 2 and not big.exists()


def _read_face_field_ply(path):
    """The per-face vx vy vz and the per-vertex index (0 when absent) of an ASCII PLY of `homap field`."""
    lines = path.read_text().splitlines()
    end = lines.index("end_header")
    nv = int(next(line for line in lines if line.startswith("element vertex")).split()[2])
    nf = int(next(line for line in lines if line.startswith("element face")).split()[2])
    has_index = "property int index" in lines[:end]
    verts = [line.split() for line in lines[end + 1:end + 1 + nv]]
    index = np.array([int(v[3]) if has_index else 0 for v in verts])
    vectors = np.array([[float(x) for x in line.split()[-3:]] for line in lines[end + 1 + nv:end + 1 + nv + nf]])
    return {"vectors": vectors, "index": index}


def test_cli_field(example, example_result, tmp_path):
    d, r = example["dir"], example_result
    res = tmp_path / "r.json"
    res.write_text(json.dumps(example["cli"]))
    VA, FA, VB, FB = example["VA"], example["FA"], example["VB"], example["FB"]
    x = np.array([0.5, 1.0, -1.0, 0.0])
    forms_a, E = homap.harmonic_basis(VA, FA, r.basis_a)
    form = tmp_path / "form.txt"
    # `j i value` (reversed edges) is read with the sign flipped
    np.savetxt(form, np.column_stack([E[:, 1], E[:, 0], -(forms_a @ x)]), fmt=["%d", "%d", "%.17g"])
    cones = {int(v): -1 for v in np.linspace(30, len(VA) - 30, 8).astype(int)}
    on_a = homap.design_direction_field(VA, FA, r.basis_a, 4, cones, [0, 1, 0, 0])
    angles = tmp_path / "angles.txt"
    np.savetxt(angles, on_a["angles"])
    out = tmp_path / "out"
    report = tmp_path / "report.html"
    p = run_cli("field", res, d / "A.obj", d / "B.obj", "--form", form, "--direction-field", angles, "--n", 4,
                "--vtpm", example["vtpm"], "--check", "--out", out, "--report", report, "-q")
    assert p.returncode == 0, p.stderr
    html = report.read_text()
    meta = json.loads(html.split('id="homap-meta">', 1)[1].split("</script>", 1)[0].replace("<\\/", "</"))
    assert meta["a"]["potential_count"] == 1 and meta["b"]["potential_count"] == 1  # the harmonic potential
    assert meta["a"]["samples"]["count"] == meta["b"]["samples"]["count"] == 3 * len(cones)  # cones, paired
    assert len(meta["image_cycles_b"]) == 4
    summary = json.loads((out / "field.json").read_text())
    # The fields as blobs: the vectors written in the PLY files (as float32), the singular vertices with their index
    assert [(f["name"], f["n"]) for f in meta["fields"]] == [("harmonic field", 1), ("4-direction field", 4)]

    def blob(desc, dtype):
        text = html.split(f'id="{desc["id"]}"', 1)[1].split(">", 1)[1].split("</script>", 1)[0]
        values = np.frombuffer(base64.b64decode(text), dtype=dtype)
        assert values.size == desc["count"]
        return values

    for j, name in enumerate(["harmonic", "direction"]):
        for side, faces in (("a", FA), ("b", FB)):
            ply = _read_face_field_ply(out / f"{name}_{side}.ply")
            vectors = blob(meta["fields"][j][side]["vectors"], "<f4").reshape(-1, 3)
            assert vectors.shape == (len(faces), 3)
            np.testing.assert_allclose(vectors, ply["vectors"], rtol=1e-6, atol=1e-7)
            if name == "direction":
                pairs = blob(meta["fields"][j][side]["singularities"], "<i4").reshape(-1, 2)
                singular = np.flatnonzero(ply["index"])
                assert (pairs[:, 0] == singular).all() and (pairs[:, 1] == ply["index"][singular]).all()
                key = "on_a" if side == "a" else "on_b"
                assert len(pairs) == len(summary["direction"][key]["singularities"])
            else:
                assert meta["fields"][j][side]["singularities"] is None
    assert "cone" in meta["labels"]["samples"] and "harmonic field" in meta["labels"]["potentials"]
    np.testing.assert_allclose(summary["harmonic"]["coefficients_a"], x, atol=1e-9)
    np.testing.assert_allclose(summary["harmonic"]["coefficients_b"], homap.cohomology_map(r) @ x, atol=1e-9)
    assert summary["harmonic"]["check"]["max_difference"] < 1e-8
    assert summary["direction"]["on_b"]["turning_numbers"] == (homap.cohomology_map(r) @ [0, 1, 0, 0]).tolist()
    assert sum(c["index"] for c in summary["direction"]["on_b"]["singularities"]) == -8
    ply = (out / "direction_b.ply").read_text().splitlines()
    assert "property double vx" in ply and f"element face {len(FB)}" in ply
    vectors = np.loadtxt(out / "harmonic_b_vectors.txt")
    np.testing.assert_allclose(vectors, homap.harmonic_field(VB, FB, r.basis_b, homap.cohomology_map(r) @ x)[1],
                               atol=1e-9)
    form_b = np.loadtxt(out / "harmonic_b_form.txt")
    assert form_b.shape == (len(homap.edges(VB, FB)), 3)

    # bad input: exit 2, a message naming the file and element, nothing written
    bad = tmp_path / "bad"
    bent = forms_a @ x
    bent[7] += 1
    np.savetxt(form, np.column_stack([E, bent]), fmt=["%d", "%d", "%.17g"])
    p = run_cli("field", res, d / "A.obj", d / "B.obj", "--form", form, "--out", bad)
    assert p.returncode == 2 and f"{form}: 1-form is not closed" in p.stderr
    assert not (bad / "field.json").exists()
    lines = form.read_text().splitlines()
    form.write_text("\n".join(lines[:-1]) + "\n")
    p = run_cli("field", res, d / "A.obj", d / "B.obj", "--form", form, "--out", bad)
    assert p.returncode == 2 and "has no value (every edge must be given once)" in p.stderr
    form.write_text("0 1 nan\n")
    p = run_cli("field", res, d / "A.obj", d / "B.obj", "--form", form, "--out", bad)
    assert p.returncode == 2 and f"{form}:1:" in p.stderr and "not finite" in p.stderr
    np.savetxt(angles, on_a["angles"][:-1])
    p = run_cli("field", res, d / "A.obj", d / "B.obj", "--direction-field", angles, "--vtpm", example["vtpm"],
                "--out", bad)
    assert p.returncode == 2 and f"rows, but {d / 'A.obj'} has {len(FA)} faces" in p.stderr
    p = run_cli("field", res, d / "A.obj", d / "B.obj", "--direction-field", angles, "--out", bad)
    assert p.returncode == 2 and "exactly one of --vtpm or --v2v" in p.stderr
    p = run_cli("field", res, d / "A.obj", d / "B.obj", "--coefficients", "1 2", "--out", bad)
    assert p.returncode == 2 and "expected 2g = 4" in p.stderr
    p = run_cli("field", res, d / "B.obj", d / "A.obj", "--coefficients", "1 0 0 0", "--out", bad)
    assert p.returncode == 2
    np.savetxt(angles, on_a["angles"])
    p = run_cli("field", res, d / "A.obj", d / "B.obj", "--face-vectors", angles, "--out", bad)
    assert p.returncode == 2 and "needs three components per face" in p.stderr
    p = run_cli("field", res, d / "A.obj", d / "B.obj", "--coefficients", "1 0 0 0", "--out", form)
    assert p.returncode == 2 and f"cannot write {form}" in p.stderr
    p = run_cli("field", res, d / "A.obj", d / "B.obj", "--coefficients", "1 0 0 0", "--closedness-tolerance",
                "nan", "--out", bad)
    assert p.returncode == 2
    assert not (bad / "field.json").exists()


# ---- Reference pairs (Fig. 10) --------------------------------------------------------------------------------

def reference(name):
    path = SHARED / name
    if not path.exists():
        pytest.skip(f"{path} is absent (../shared/data); test skipped")
    return path


def test_double_torus_handle_twist_changes_turning_numbers_as_mbar_says(tmp_path):
    a, b = reference("double_torus_round_iso.obj"), reference("double_torus_blocky.obj")
    VA, FA = homap.read_mesh(a)
    VB, FB = homap.read_mesh(b)
    results = {}
    for kind in ("id", "handle_twist"):
        vtpm = reference(f"double_torus_round_iso_on_blocky_{kind}.vtpm")
        results[kind] = (homap.Result.from_json(json.dumps(cli_infer(tmp_path, kind, a, b, "--vtpm", vtpm))), vtpm)
    r_id = results["id"][0]
    cones = {int(v): -1 for v in np.linspace(50, len(VA) - 50, 8).astype(int)}
    t_a = np.array([1, -1, 0, 2])
    on_a = homap.design_direction_field(VA, FA, r_id.basis_a, 4, cones, t_a)
    outs = {}
    for kind, (r, vtpm) in results.items():
        out = homap.transfer_direction_field(VA, FA, VB, FB, r, 4, angles=on_a["angles"], vtpm=vtpm)
        assert out["on_b"]["unrealized"].size == 0
        assert (out["on_b"]["analysis"]["turning_numbers"] == homap.cohomology_map(r) @ t_a).all()
        assert out["on_b"]["analysis"]["vertex_index"].sum() == -8
        outs[kind] = out
    # Both results share A's and B's bases (same meshes, same default roots): the twist's turning numbers differ
    # from the identity's exactly by (M̄_twist − M̄_id) t_A, and that difference is not zero.
    assert all((np.array(x) == np.array(y)).all() for x, y in zip(r_id.basis_b, results["handle_twist"][0].basis_b))
    diff = outs["handle_twist"]["on_b"]["analysis"]["turning_numbers"] - outs["id"]["on_b"]["analysis"]["turning_numbers"]
    expected = (homap.cohomology_map(results["handle_twist"][0]) - homap.cohomology_map(r_id)) @ t_a
    assert (diff == expected).all() and expected.any()
    # The harmonic field: periods along the image loops equal A's on both maps.
    x = np.array([1.0, 0.5, -0.5, 0.25])
    for kind, (r, _) in results.items():
        out = homap.transfer_harmonic_field(VA, FA, VB, FB, r, coefficients=x)
        np.testing.assert_allclose(image_periods(VB, FB, r, out["form_b"]), x, atol=1e-8)


def test_bob_to_donut_cross_field_without_singularities(tmp_path):
    a, b = reference("bob_tri.obj"), reference("donut.obj")
    vtpm = reference("bob_tri_on_donut.vtpm")
    r = homap.Result.from_json(json.dumps(cli_infer(tmp_path, "bob", a, b, "--vtpm", vtpm)))
    VA, FA = homap.read_mesh(a)
    VB, FB = homap.read_mesh(b)
    # Genus 1: χ = 0, so a cross field without singularities exists; give it turning numbers (1, 0).
    on_a = homap.design_direction_field(VA, FA, r.basis_a, 4, {}, [1, 0])
    assert on_a["analysis"]["singularities"].size == 0
    out = homap.transfer_direction_field(VA, FA, VB, FB, r, 4, vectors=on_a["vectors"], vtpm=vtpm)
    assert out["on_b"]["analysis"]["singularities"].size == 0
    assert (out["on_b"]["analysis"]["turning_numbers"] == homap.cohomology_map(r) @ [1, 0]).all()
    # Identity check on one surface: A onto itself with M = I gives back the class.
    same = homap.analyze_direction_field(VA, FA, r.basis_a, 4, angles=on_a["angles"])
    assert (same["turning_numbers"] == [1, 0]).all()
