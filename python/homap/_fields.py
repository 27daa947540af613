"""Homological data transfer that produces fields (paper Sec. 6.3, Fig. 10; docs/fields.md): integration of
1-forms along loops, homology-constrained shortest paths, classes and cohomology coefficients moved by an inferred
homology map, harmonic fields and n-direction fields (n = 1, 2, 4) carried from A to B.

Conventions: edges ``(i, j)`` with i < j, oriented from i to j, in the order of :func:`edges`; a 1-form is one
value per edge in that orientation. Halfedge ``h = 3 f + k`` runs from ``F[f, k]`` to ``F[f, (k + 1) % 3]``.
Per-face vectors are (m, 3) arrays (the component along the face normal is ignored); the frame of face f is
``e1 = unit(V[F[f, 1]] - V[F[f, 0]])``, ``e2 = n_f x e1``, and an angle is measured from e1 towards e2.
"""

import numpy as _np

from . import _homap
from . import _validate as _v

__all__ = [
    "edges", "integrate", "shortest_path_in_class", "path_class", "cohomology_map", "transfer_classes",
    "transfer_cohomology", "transfer_turning_numbers", "harmonic_class", "harmonic_field",
    "transfer_harmonic_field", "face_frames", "analyze_direction_field", "design_direction_field",
    "transfer_direction_field",
]


def _surface(V, F, name=""):
    V, F = _v.mesh(V, F, name)
    return _homap.Surface(V, F, name or "surface")


def _loops(s, loops, name):
    return _v.vertex_loops(loops, s.num_vertices, name)


def _homology_map(result, n=None):
    """M from a Result (or anything with ``homology_map``) or an (n, n) integer array."""
    M = getattr(result, "homology_map", result)
    if _v.is_path(M):
        raise ValueError("result: expected a homap Result or an integer matrix M, got a path (use Result.from_json)")
    M = _v.integer_matrix(M, "homology_map", (n, n) if n else (None, None))
    if M.shape[0] != M.shape[1] or M.shape[0] % 2:
        raise ValueError(f"homology_map: expected a (2g, 2g) matrix, got shape {M.shape}")
    return M


def _result_bases(result, a, b):
    for key in ("basis_a", "basis_b", "homology_map"):
        if not hasattr(result, key):
            raise ValueError(f"result: expected a homap Result (from infer or Result.from_json), missing {key!r}")
    if a.genus != b.genus:
        raise ValueError(f"genus mismatch: A has genus {a.genus}, B has genus {b.genus}")
    basis_a = _loops(a, result.basis_a, "result.basis_a")
    basis_b = _loops(b, result.basis_b, "result.basis_b")
    M = _homology_map(result, len(basis_a))
    if len(basis_a) != 2 * a.genus or len(basis_b) != 2 * b.genus:
        raise ValueError(f"result: bases of {len(basis_a)} and {len(basis_b)} loops do not fit genus {a.genus}")
    return basis_a, basis_b, M


def edges(V, F):
    """Edges (n_edges, 2) int32, ``edges[e] = (i, j)`` with i < j: the order and orientation of every 1-form
    homap reads and returns."""
    return _np.array(_surface(V, F).E)


def integrate(V, F, form, loop=None, *, halfedges=None, closed=True):
    """Integral of a 1-form (n_edges,) or of several (n_edges, k) along an edge path: Σ ± form[e] over its edges,
    + where the path runs along edge e's orientation (low -> high vertex index), − otherwise.

    The path is ``loop``, a vertex sequence (``closed=True``: a closed loop, the edge from the last vertex back to
    the first included, as homology_basis returns them; ``closed=False``: an open path), or ``halfedges``, halfedge
    indices h = 3 f + k (consecutive; closed unless ``closed=False``). Returns a float (one form) or (k,).
    """
    s = _surface(V, F)
    forms = _v.real_array(form, "form", None)
    single = forms.ndim == 1
    if single:
        forms = forms[:, None]
    _v.check_shape(forms, "form", (s.num_edges, None))
    if (loop is None) == (halfedges is None):
        raise ValueError("integrate: give the path as exactly one of loop (vertex sequence) or halfedges")
    if loop is not None:
        vertices = _v.index_array(loop, "loop", (None,), 0, s.num_vertices, "vertex index")
        path = _homap.path_from_vertices(s, vertices.tolist(), bool(closed))
    else:
        path = _v.index_array(halfedges, "halfedges", (None,), 0, 3 * s.num_faces, "halfedge index").tolist()
    out = _np.array(_homap.integrate_along(s, forms, path, bool(closed and halfedges is not None))).reshape(-1)
    return float(out[0]) if single else out


def shortest_path_in_class(V, F, loops, source, target, h, max_states=20_000_000):
    """A shortest edge path from vertex ``source`` to ``target`` with prescribed homology: for the shortest path
    q0, ``path - q0`` has class Σ h_i [loops_i] when h = path_class(q0) + Δh (path_class reads h of any path).
    Returns the vertex sequence (int64, from source to target)."""
    s = _surface(V, F)
    basis = _loops(s, loops, "loops")
    source = _v.integer(source, "source", 0, s.num_vertices)
    target = _v.integer(target, "target", 0, s.num_vertices)
    h = _v.integer_matrix(h, "h", (len(basis),))
    max_states = _v.integer(max_states, "max_states", 1)
    return _np.array(_homap.shortest_path_in_class(s, basis, source, target, h, max_states), dtype=_np.int64)


def path_class(V, F, loops, path):
    """h (2g,) of an open vertex path in the sense of shortest_path_in_class (for a path that returns to its
    start this is its homology class)."""
    s = _surface(V, F)
    basis = _loops(s, loops, "loops")
    path = _v.index_array(path, "path", (None,), 0, s.num_vertices, "vertex index")
    return _np.array(_homap.relative_class(s, basis, path.tolist()), dtype=_np.int64)


def cohomology_map(result):
    """M̄ = M⁻ᵀ (exact) of a Result's homology map or of an integer matrix M."""
    return _np.array(_homap.cohomology_map(_homology_map(result)), dtype=_np.int64)


def _columns(x, n, name, integer):
    a = _v.real_array(x, name, None)
    single = a.ndim == 1
    a = a[:, None] if single else a
    _v.check_shape(a, name, (n, None))
    if integer:
        a = _v.integer_matrix(a, name, (n, None))
    return a, single


def transfer_classes(result, h):
    """Classes on B of classes on A: M h (h (2g,) or (2g, k) integers)."""
    M = _homology_map(result)
    h, single = _columns(h, M.shape[0], "h", True)
    out = _np.array(_homap.transfer_classes(M, h), dtype=_np.int64)
    return out[:, 0] if single else out


def transfer_cohomology(result, x):
    """Cohomology coefficients on B: M̄ x (x (2g,) or (2g, k) real), so that ∮_{f(c)} β = ∮_c α."""
    M = _homology_map(result)
    x, single = _columns(x, M.shape[0], "x", False)
    out = _np.array(_homap.transfer_cohomology_coefficients(M, x))
    return out[:, 0] if single else out


def transfer_turning_numbers(result, t):
    """Turning numbers along B's basis loops of the field with the same turning numbers along images: M̄ t."""
    M = _homology_map(result)
    t, single = _columns(t, M.shape[0], "t", False)
    out = _np.array(_homap.transfer_turning_numbers(M, t))
    return out[:, 0] if single else out


def harmonic_class(V, F, loops, *, form=None, face_vectors=None, closedness_tolerance=1e-6):
    """Coefficients x (2g,) in the harmonic basis dual to ``loops`` of a closed 1-form (its periods ∮_{loops_i};
    a form with max_f |d1 α| / max_e |α| above ``closedness_tolerance`` is refused, the message says how far from
    closed it is) or of per-face vectors (m, 3) (the L2 projection onto the harmonic fields: their harmonic part,
    exact whether or not the field is curl-free)."""
    s = _surface(V, F)
    basis = _loops(s, loops, "loops")
    if (form is None) == (face_vectors is None):
        raise ValueError("harmonic_class: give exactly one of form or face_vectors")
    tol = _v.real(closedness_tolerance, "closedness_tolerance", 0)
    if form is not None:
        data = _v.real_array(form, "form", (s.num_edges,))[:, None]
        return _np.array(_homap.harmonic_class(s, basis, "form", data, tol))
    data = _v.real_array(face_vectors, "face_vectors", (s.num_faces, 3))
    return _np.array(_homap.harmonic_class(s, basis, "vectors", data, tol))


def harmonic_field(V, F, loops, coefficients):
    """The harmonic field Σ x_j α_j of the basis dual to ``loops``: ``(form (n_edges,), vectors (m, 3))``, the
    vectors being the per-face mean of the form's Whitney interpolant."""
    s = _surface(V, F)
    basis = _loops(s, loops, "loops")
    x = _v.real_array(coefficients, "coefficients", (len(basis),))
    form, vectors = _homap.harmonic_field(s, basis, x)
    return _np.array(form), _np.array(vectors)


def transfer_harmonic_field(VA, FA, VB, FB, result, *, form=None, face_vectors=None, coefficients=None,
                            closedness_tolerance=1e-6):
    """A harmonic field on A (a closed 1-form, per-face vectors or coefficients in A's harmonic basis) carried to
    B by M̄ = M⁻ᵀ of ``result`` (a Result for these meshes). Returns a dict: "coefficients_a", "coefficients_b"
    (= M̄ x), "form_b" (n_edges_B,), "vectors_b" (m_B, 3)."""
    a, b = _surface(VA, FA, "A"), _surface(VB, FB, "B")
    basis_a, basis_b, M = _result_bases(result, a, b)
    given = [k for k, x in (("form", form), ("face_vectors", face_vectors), ("coefficients", coefficients))
             if x is not None]
    if len(given) != 1:
        raise ValueError(f"transfer_harmonic_field: give exactly one of form, face_vectors or coefficients; "
                         f"{len(given)} given")
    if coefficients is not None:
        x = _v.real_array(coefficients, "coefficients", (len(basis_a),))
    else:
        x = harmonic_class(VA, FA, result.basis_a, form=form, face_vectors=face_vectors,
                           closedness_tolerance=closedness_tolerance)
    y = _np.array(_homap.transfer_cohomology_coefficients(M, x[:, None]))[:, 0]
    form_b, vectors_b = _homap.harmonic_field(b, basis_b, y)
    return {"coefficients_a": x, "coefficients_b": y, "form_b": _np.array(form_b), "vectors_b": _np.array(vectors_b)}


def face_frames(V, F):
    """The per-face frames angles refer to: ``(e1 (m, 3), e2 (m, 3))``."""
    e1, e2 = _homap.face_frames(_surface(V, F))
    return _np.array(e1), _np.array(e2)


def _n(n):
    n = _v.integer(n, "n")
    if n not in (1, 2, 4):
        raise ValueError(f"n: expected 1 (vectors), 2 (lines) or 4 (crosses), got {n}")
    return n


def _angles(s, angles, vectors):
    if (angles is None) == (vectors is None):
        raise ValueError("give the field as exactly one of angles (m,) or vectors (m, 3)")
    if angles is not None:
        return _v.real_array(angles, "angles", (s.num_faces,))
    return _np.array(_homap.angles_of_face_vectors(s, _v.real_array(vectors, "vectors", (s.num_faces, 3))))


def _analysis(d):
    return {**d, "vertex_index": _np.asarray(d["vertex_index"], dtype=_np.int64),
            "turning_numbers": _np.asarray(d["turning_numbers"], dtype=_np.int64),
            "generator_turning_numbers": _np.asarray(d["generator_turning_numbers"], dtype=_np.int64),
            "singularities": _np.flatnonzero(_np.asarray(d["vertex_index"])).astype(_np.int64)}


def _field(d):
    return {**d, "angles": _np.array(d["angles"]), "vectors": _np.array(d["vectors"]),
            "analysis": _analysis(d["analysis"]), "unrealized": _np.array(d["unrealized"], dtype=_np.int64)}


def analyze_direction_field(V, F, loops, n, *, angles=None, vectors=None):
    """Singularities and turning numbers of an n-direction field (n = 1, 2, 4) given per face as angles in the
    face frames or as vectors. Returns a dict: "vertex_index" (n_V,) and "turning_numbers" (2g,) along ``loops``,
    both int64 in units of 1/n (index of v = vertex_index[v] / n; Σ = n χ), "singularities" (vertices with a
    nonzero index), "generator_turning_numbers", "dirichlet_energy", "rotation_norm" (docs/fields.md)."""
    s = _surface(V, F)
    basis = _loops(s, loops, "loops")
    return _analysis(_homap.analyze_direction_field(s, basis, _angles(s, angles, vectors), _n(n)))


def _vertex_index(s, singularities, n):
    if isinstance(singularities, dict):
        k = _np.zeros(s.num_vertices, dtype=_np.int32)
        for v, index in singularities.items():
            k[_v.integer(v, "singularities key", 0, s.num_vertices)] += _v.integer(index, f"singularities[{v}]")
        return k
    return _v.integer_matrix(singularities, "singularities", (s.num_vertices,))


def design_direction_field(V, F, loops, n, singularities, turning_numbers, angle0=0.0):
    """The smoothest n-direction field with the given singularities ({vertex: index numerator} or (n_V,) int, in
    units of 1/n, summing to n χ) and turning numbers along ``loops`` ((2g,) int, units of 1/n), by a trivial
    connection (one sparse solve). Returns a dict: "angles" (m,), "vectors" (m, 3), "analysis" (measured on the
    result, as analyze_direction_field), "connection_residual", "unrealized" (vertices whose measured index
    differs from the prescription; empty when realized), "turning_realized"."""
    s = _surface(V, F)
    basis = _loops(s, loops, "loops")
    n = _n(n)
    k = _vertex_index(s, singularities, n)
    t = _v.integer_matrix(turning_numbers, "turning_numbers", (len(basis),))
    return _field(_homap.design_direction_field(s, basis, n, k, t, _v.real(angle0, "angle0")))


def _vertex_image(a, b, vtpm, v2v):
    if (vtpm is None) == (v2v is None):
        raise ValueError("give the input map as exactly one of vtpm (path or (face_b, bary)) or v2v")
    if v2v is not None:
        return _v.index_array(v2v, "v2v", (a.num_vertices,), -1, b.num_vertices, "vertex index of B").tolist()
    if _v.is_path(vtpm):
        face, uv = _homap.read_vtpm_points(a, b, _v.existing_file(vtpm, "vtpm"))
        return _homap.nearest_corners(b, face, uv)
    if not isinstance(vtpm, (tuple, list)) or len(vtpm) != 2:
        raise ValueError("vtpm: expected a path or (face_b (n_A,), bary (n_A, 3))")
    face = _v.index_array(vtpm[0], "vtpm[0] (face_b)", (a.num_vertices,), -1, b.num_faces, "face index of B")
    uv = _v.barycentric(vtpm[1], a.num_vertices, "vtpm[1] (bary)")
    return _homap.nearest_corners(b, face.tolist(), uv)


def transfer_direction_field(VA, FA, VB, FB, result, n, *, angles=None, vectors=None, vtpm=None, v2v=None):
    """An n-direction field on A carried to B: its singular vertices move to the nearest corner of their image
    under the input map (``vtpm``: a .vtpm path or (face_b, bary); ``v2v``: (n_A,) vertex of B per vertex of A),
    its turning numbers along A's basis loops become t_B = M̄ t_A along B's, and B gets the smoothest field with
    those (design_direction_field). Orientation-reversing results are refused (docs/fields.md). Returns a dict:
    "on_a" (analysis of the input), "vertex_index_b", "turning_numbers_b" (the prescription on B), "on_b" (the
    designed field, as design_direction_field returns it)."""
    a, b = _surface(VA, FA, "A"), _surface(VB, FB, "B")
    basis_a, basis_b, M = _result_bases(result, a, b)
    if getattr(result, "orientation", "preserving") == "reversing":
        raise ValueError("result: the map reverses orientation; direction fields are transferred only along "
                         "orientation-preserving maps")
    n = _n(n)
    theta = _angles(a, angles, vectors)
    image = _vertex_image(a, b, vtpm, v2v)
    r = _homap.transfer_direction_field(a, basis_a, b, basis_b, M, theta, n, image)
    return {"on_a": _analysis(r["on_a"]), "vertex_index_b": _np.asarray(r["vertex_index_b"], dtype=_np.int64),
            "turning_numbers_b": _np.asarray(r["turning_numbers_b"], dtype=_np.int64), "on_b": _field(r["on_b"])}
