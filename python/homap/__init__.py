"""homap: surface map homology inference (SGP 2021, "Surface Map Homology Inference") for numpy users.

Meshes are numpy arrays: ``V`` (n, 3) float64 positions and ``F`` (m, 3) integer, 0-based vertex indices of
counter-clockwise triangles; surfaces must be closed, connected, oriented and manifold. Maps go A -> B. Vertex and
face indices follow the arrays' (or the mesh file's) order. 1-forms live on edges ``(i, j)`` with i < j, oriented
from i to j.

Every function validates its inputs and raises ``ValueError`` naming the argument and the offending element
(errors detected by the C++ core arrive as ``ValueError`` too, with its message); numerical failures raise
``RuntimeError``.
"""

import json as _json
import time as _time

import numpy as _np

from . import _homap
from . import _validate as _v
from ._result import Result
from . import _fields
from ._fields import *  # noqa: F401,F403  (fields and classes, Sec. 6.3: docs/fields.md)
from . import _layout
from ._layout import *  # noqa: F401,F403  (layout transfer, Sec. 6.5: docs/layout.md)

__all__ = [
    "Result", "read_mesh", "write_mesh", "generate", "homology_basis", "harmonic_basis", "homology_coordinates",
    "shortest_loop_in_class", "cotan_laplacian", "lumped_mass", "laplacian_eigenbasis", "infer", "degrade", "solve",
    "benchmark_instance", "homeomorphism",
    "checker_colors",
] + _fields.__all__ + _layout.__all__

_FAMILIES = {"ring-chain": "ring-chain", "ring_chain": "ring-chain", "plate": "plate"}
_MAP_KEYWORDS = ("vtpm", "v2v", "p2p_21", "landmarks", "samples", "fmap", "softmap", "project")


def _surface(V, F, name="", source=None):
    V, F = _v.mesh(V, F, name)
    return _homap.Surface(V, F, source if source is not None else (name or "surface"))


# ---- Meshes -----------------------------------------------------------------------------------------------------

def read_mesh(path):
    """Reads an OBJ, OFF or PLY file (chosen by extension; polygons are fan-triangulated without renumbering).

    Returns ``(V, F)``: V (n, 3) float64, F (m, 3) int32. The surface is validated (closed, connected, oriented,
    manifold): a ValueError names the file and the first offending element.
    """
    s = _homap.read_surface(_v.existing_file(path, "path"))
    return _np.array(s.V), _np.array(s.F)


def write_mesh(path, V, F, binary_ply=True):
    """Writes V (n, 3), F (m, 3) as OBJ, OFF or PLY (by extension), atomically, with exactly round-tripping
    coordinates."""
    V, F = _v.mesh(V, F, "")
    _homap.write_mesh(_v.path(path, "path"), V, F, bool(binary_ply))


def generate(genus, vertices=10000, family="ring-chain"):
    """A procedural closed surface of the given genus (0..64), deterministic for the same arguments.

    family: "ring-chain" (g tori fused in a row, like the paper's double torus) or "plate" (a thick plate with g
    holes). ``vertices`` is the approximate vertex count (8 .. 20,000,000). Returns ``(V, F)``: V (n, 3)
    float64, F (m, 3) int32.
    """
    genus = _v.integer(genus, "genus", -2**31, 2**31)  # the bounds are C++'s (generate.h)
    vertices = _v.integer(vertices, "vertices", -2**31, 2**31)
    if family not in _FAMILIES:
        raise ValueError(f"family: expected 'ring-chain' or 'plate', got {family!r}")
    s = _homap.generate_surface(genus, vertices, _FAMILIES[family])
    return _np.array(s.V), _np.array(s.F)


# ---- Homology ---------------------------------------------------------------------------------------------------

def _root(root, n, name):
    return -1 if root is None else _v.integer(root, name, 0, n)


def _loops(s, loops, name):
    return _v.vertex_loops(loops, s.num_vertices, name)


def homology_basis(V, F, root=None):
    """Tree-cotree homology basis (Erickson & Whittlesey 2005) rooted at ``root`` (default: the vertex nearest
    the centroid).

    Returns ``(loops, omega)``: ``loops`` a list of 2g int64 arrays, each a closed vertex sequence (first vertex
    not repeated; a loop may retrace a tree path, so vertices can repeat), sorted by length; ``omega`` the
    (2g, 2g) int64 intersection form Ω_ij = ω(a_i, a_j) (antisymmetric, unimodular; on a torus with a =
    longitude, b = meridian, Ω = [[0, 1], [-1, 0]]).
    """
    s = _surface(V, F)
    loops, omega, _ = _homap.homology_basis(s, None, _root(root, s.num_vertices, "root"))
    return [_np.array(loop, dtype=_np.int64) for loop in loops], _np.array(omega, dtype=_np.int64)


def harmonic_basis(V, F, loops=None):
    """Harmonic cohomology basis dual to a homology basis: 2g closed, co-closed 1-forms α_j with
    ∮_{loops_i} α_j = δ_ij.

    ``loops``: 2g closed vertex sequences (as returned by homology_basis); None uses homology_basis(V, F).
    Returns ``(forms, edges)``: forms (n_edges, 2g) float64, the value of each form on each edge; edges
    (n_edges, 2) int32 with edges[e] = (i, j), i < j, the orientation of edge e.
    """
    s = _surface(V, F)
    if loops is None:
        loops, _, _ = _homap.homology_basis(s, None, -1)
    forms, _ = _homap.harmonic_basis(s, _loops(s, loops, "loops"))
    return _np.array(forms), _np.array(s.E)


def homology_coordinates(V, F, loops, cycle):
    """Integer coordinates h (2g,) of a closed vertex sequence ``cycle`` in the basis ``loops``:
    [cycle] = Σ_i h_i [loops_i]."""
    s = _surface(V, F)
    basis = _loops(s, loops, "loops")
    cycle = _v.index_array(cycle, "cycle", (None,), 0, s.num_vertices, "vertex index")
    return _np.array(_homap.homology_coordinates(s, basis, cycle.tolist()), dtype=_np.int64)


def shortest_loop_in_class(V, F, loops, h, through=None, max_starts=8, max_states=20_000_000):
    """A shortest closed edge loop in the homology class Σ_i h_i [loops_i] (homology-cover Dijkstra).

    ``h``: (2g,) integers. ``through``: a vertex the loop must pass through (then the result is exact); None
    searches from ``max_starts`` start vertices (0 = all candidates: the globally shortest loop, slower).
    ``max_states`` bounds the covering-graph states of the call (all starts; about 40 bytes each): beyond it RuntimeError.
    Returns the loop as a closed vertex sequence (int64 array; empty for h = 0).
    """
    s = _surface(V, F)
    basis = _loops(s, loops, "loops")
    h = _v.integer_matrix(h, "h", (len(basis),))
    through = _root(through, s.num_vertices, "through")
    max_starts = _v.integer(max_starts, "max_starts", 0)
    max_states = _v.integer(max_states, "max_states", 1)
    return _np.array(_homap.shortest_loop_in_class(s, basis, h, through, max_starts, max_states), dtype=_np.int64)


def transfer_loops(VA, FA, VB, FB, result, loops_on_a, max_starts=8, max_states=20_000_000):
    """Shortest loops on B in the image classes of loops on A (as ``homap transfer``, Sec. 6.4).

    ``result``: a Result of ``infer`` (or ``Result.from_json`` of a result.json) for these meshes: its
    ``basis_a``, ``basis_b`` and ``homology_map`` M are used; for each closed vertex sequence on A with class
    h_A, the loop on B is a shortest loop in class M h_A (``max_starts``, ``max_states`` as in
    shortest_loop_in_class). Returns a list of int64 arrays, empty for null-homologous loops.
    """
    a, b = _surface(VA, FA, "A"), _surface(VB, FB, "B")
    for key in ("basis_a", "basis_b", "homology_map"):
        if not hasattr(result, key):
            raise ValueError(f"result: expected a homap Result (from infer or Result.from_json), missing {key!r}")
    basis_a = _loops(a, result.basis_a, "result.basis_a")
    basis_b = _loops(b, result.basis_b, "result.basis_b")
    M = _v.integer_matrix(result.homology_map, "result.homology_map", (len(basis_b), len(basis_a)))
    loops = _loops(a, loops_on_a, "loops_on_a")
    max_starts = _v.integer(max_starts, "max_starts", 0)
    max_states = _v.integer(max_states, "max_states", 1)
    images = _homap.transfer_loops(a, basis_a, b, basis_b, M, loops, max_starts, max_states)
    return [_np.array(loop, dtype=_np.int64) for loop in images]


def _preserving_result(VA, FA, VB, FB, result, what):
    """Both surfaces, the result's bases and M, checked: a Result for meshes of equal genus, orientation
    preserving (what `what` needs)."""
    a, b = _surface(VA, FA, "A"), _surface(VB, FB, "B")
    for key in ("basis_a", "basis_b", "homology_map"):
        if not hasattr(result, key):
            raise ValueError(f"result: expected a homap Result (from infer or Result.from_json), missing {key!r}")
    if a.genus != b.genus:
        raise ValueError(f"genus mismatch: A has genus {a.genus}, B has genus {b.genus}")
    if getattr(result, "orientation", "preserving") == "reversing":
        raise ValueError(f"result: orientation-reversing; {what} needs an orientation-preserving map")
    basis_a = _loops(a, result.basis_a, "result.basis_a")
    basis_b = _loops(b, result.basis_b, "result.basis_b")
    M = _v.integer_matrix(result.homology_map, "result.homology_map", (len(basis_b), len(basis_a)))
    return a, b, basis_a, basis_b, M


def homeomorphism(VA, FA, VB, FB, result, root_a=None, root_b=None, homology_constraint=True, smooth=0, pull=0,
                  targets=None, report=None):
    """A bijective map A <-> B with the homology map of ``result`` (as ``homap homeomorphism``,
    docs/homeomorphism.md): compatible cut graphs, both disks embedded on the same 4g-gon, overlaid.

    ``result``: a Result of ``infer`` (or ``Result.from_json``) for these meshes (orientation preserving).
    ``root_a`` / ``root_b``: root vertices (default: A's vertex closest to its centroid; B's vertex closest to
    it in space). ``homology_constraint=False``: the paper's comparison, B's loops in any independent class.
    Returns a dict: ``a_to_b`` = (face (nA,) int32, bary (nA, 3) float64), every vertex of A as a point of B's
    ORIGINAL faces (barycentric on the face's corners in file order; the form ``infer(vtpm=...)`` takes);
    ``b_to_a`` likewise; ``a`` and
    ``b``: dicts with the refined mesh ``V``, ``F`` (original vertices first, same indices), ``original_face``
    of each refined face, ``root``, ``loops`` (closed vertex sequences on the refined mesh), ``classes``
    (2g x 2g, column k = class of loop k), ``rotation``, ``boundary_word``, ``vertices_added``, the disk
    (``disk_vertex``, ``disk_faces``, ``disk_uv``) and ``min_area_ratio``; ``classes_match`` (B's classes are
    M A's); ``seconds`` (cut graphs, embeddings, overlay).

    ``smooth``: up to that many stretch-minimizing Tutte solves for both disks (each bijective; docs/homeomorphism.md
    "Smoothing"); ``pull`` rounds move B's embedding toward ``targets`` = (face_b (nA,), bary (nA, 3)), the input
    map A -> B in the ``infer(vtpm=...)`` form (face -1: none), with a flip-free line search. The dict then also has
    per side ``stretch``, and ``smoothing_iterations`` (A, B), ``pull_steps``, ``pull_residual`` (before, after).
    ``summary``: what ``homap homeomorphism`` writes to homeomorphism.json (with ``targets``, also the map's
    distance to them).

    ``report``: a path: also write the HTML report of ``homap homeomorphism --report`` there (cut loops on A and
    B, A's checkerboard carried to B; docs/report.md).
    """
    a, b, basis_a, basis_b, M = _preserving_result(VA, FA, VB, FB, result, "the homeomorphism")
    ra = -1 if root_a is None else _v.integer(root_a, "root_a", 0)
    rb = -1 if root_b is None else _v.integer(root_b, "root_b", 0)
    if ra >= a.num_vertices:
        raise ValueError(f"root_a: vertex {ra} out of range (A has {a.num_vertices} vertices)")
    if rb >= b.num_vertices:
        raise ValueError(f"root_b: vertex {rb} out of range (B has {b.num_vertices} vertices)")
    smooth = _v.integer(smooth, "smooth", 0)
    pull = _v.integer(pull, "pull", 0)
    if pull > 0 and targets is None:
        raise ValueError("pull: needs targets (the input map A -> B whose images B's embedding is pulled toward)")
    points = None
    if targets is not None:
        face_b, bary = _pair(targets, "targets")
        face_b = _v.index_array(face_b, "targets[0] (face_b)", (a.num_vertices,), -1, b.num_faces, "face index of B")
        uv = _v.barycentric(bary, a.num_vertices, "targets[1] (bary)")
        points = (face_b.astype(_np.int32), _np.column_stack([1 - uv[:, 0] - uv[:, 1], uv]))
    report, result_json = _report_target(report, result)
    out = _homap.homeomorphism(a, basis_a, b, basis_b, M, ra, rb, bool(homology_constraint), smooth, pull, points,
                               report, result_json)
    for side in ("a", "b"):
        d = out[side]
        d["loops"] = [_np.array(loop, dtype=_np.int64) for loop in d["loops"]]
    out["summary"] = _json.loads(out["summary"])
    return out


def _report_target(report, result):
    """(checked report path or None, the result as result.json text for the report's panel)."""
    if report is None:
        return None, ""
    report = _v.path(report, "report")
    if not hasattr(result, "to_dict"):
        raise ValueError("report: needs a homap Result (from infer or Result.from_json) for the report's panel")
    _homap.check_output_path(report, [])  # before the work, as the CLI
    return report, _json.dumps(result.to_dict())


def checker_colors(reference_V, points, cells=12):
    """Colors (n, 3) uint8 of 3D points under the checkerboard of ``homap homeomorphism --report`` and its
    ``*_refined_checker.ply`` (docs/report.md "Curves and textures"): a position color ramp over the bounding box
    of ``reference_V`` (A's vertices), darkened on every other cube of ``cells`` cells along its longest side.

    Carried by a map: color every vertex of B by the checker at its image on A, e.g. with ``h = homeomorphism(...)``,
    ``face, bary = h["b_to_a"]``; ``checker_colors(VA, (VA[FA[face]] * bary[:, :, None]).sum(1))``.
    """
    ref = _v.vertices(reference_V, "reference_V")
    P = _v.real_array(points, "points", (None, 3))
    return _np.asarray(_homap.checker_colors(ref, P, _v.integer(cells, "cells", 1)), dtype=_np.uint8)


# ---- Operators --------------------------------------------------------------------------------------------------

def cotan_laplacian(V, F):
    """Cotan Laplacian L (n, n) scipy.sparse.csc_matrix, positive semi-definite (L = d0ᵀ ⋆1 d0)."""
    return _homap.cotan_laplacian(_surface(V, F))


def lumped_mass(V, F):
    """Lumped (barycentric) vertex areas, (n,) float64: the diagonal of the mass matrix."""
    return _np.array(_homap.lumped_mass(_surface(V, F)))


def laplacian_eigenbasis(V, F, k):
    """The k eigenpairs of L φ = λ M φ with smallest λ (cotan L, lumped M).

    Returns ``(eigenvalues (k,), Phi (n, k))`` sorted by increasing λ, with Φᵀ M Φ = I (pyFM's convention).
    """
    s = _surface(V, F)
    k = _v.integer(k, "k", 1, s.num_vertices)
    evals, phi = _homap.laplacian_eigenbasis(s, k)
    return _np.array(evals), _np.array(phi)


# ---- Input maps -------------------------------------------------------------------------------------------------

def _pair(x, name):
    if _v.is_path(x) or not isinstance(x, (tuple, list)) or len(x) != 2:
        raise ValueError(f"{name}: expected a pair (A side, B side)")
    return x


def _landmark_indices(x, a, b, name):
    ia, ib = _pair(x, name)
    ia = _v.index_array(ia, f"{name}[0]", (None,), 0, a.num_vertices, "vertex index of A")
    ib = _v.index_array(ib, f"{name}[1]", (None,), 0, b.num_vertices, "vertex index of B")
    if ia.shape != ib.shape:
        raise ValueError(f"{name}: {ia.size} landmarks on A but {ib.size} on B; landmarks are paired by position")
    if ia.size == 0:
        raise ValueError(f"{name}: no landmarks")
    return ia, ib


def _file_map(a, b, smoothness, **fields):
    """The map of a file source, built by the C++ factory that `homap infer` uses (map_source.h)."""
    source = _homap.MapSource()
    for key, value in fields.items():
        setattr(source, key, value)
    return _homap.input_map(a, b, source, smoothness)


def _correspondences(a, b, vertices_a, face_b, uv_b, kind, smoothness, clamped=0):
    face_a, uv_a = _homap.vertex_points(a, vertices_a)
    return _homap.correspondence_map(a, b, face_a, uv_a, face_b, uv_b, kind, clamped, smoothness)


def _vtpm(a, b, vtpm, smoothness):
    if _v.is_path(vtpm):
        return _file_map(a, b, smoothness, vtpm=_v.existing_file(vtpm, "vtpm"))
    face_b, bary = _pair(vtpm, "vtpm")
    face_b = _v.index_array(face_b, "vtpm[0] (face_b)", (a.num_vertices,), -1, b.num_faces, "face index of B")
    uv = _v.barycentric(bary, a.num_vertices, "vtpm[1] (bary)")
    has_image = _np.flatnonzero(face_b >= 0).astype(_np.int32)
    if has_image.size == 0:
        raise ValueError("vtpm: empty map (every face_b is -1)")
    uv_b, clamped = _homap.clamp_barycentric(uv[has_image])
    return _correspondences(a, b, has_image, face_b[has_image], uv_b, "vtpm", smoothness, clamped)


def _v2v(a, b, v2v, smoothness):
    if _v.is_path(v2v):
        return _file_map(a, b, smoothness, v2v=_v.existing_file(v2v, "v2v"))
    target = _v.index_array(v2v, "v2v", (a.num_vertices,), -1, b.num_vertices, "vertex index of B")
    has_image = _np.flatnonzero(target >= 0).astype(_np.int32)
    if has_image.size == 0:
        raise ValueError("v2v: empty map (every entry is -1)")
    face_b, uv_b = _homap.vertex_points(b, target[has_image])
    return _correspondences(a, b, has_image, face_b, uv_b, "v2v", smoothness)


def _p2p_21(a, b, p2p_21, smoothness):
    if _v.is_path(p2p_21):
        return _file_map(a, b, smoothness, p2p_21=_v.existing_file(p2p_21, "p2p_21"))
    source = _v.index_array(p2p_21, "p2p_21", (b.num_vertices,), -1, a.num_vertices, "vertex index of A")
    has_source = _np.flatnonzero(source >= 0).astype(_np.int32)
    if has_source.size == 0:
        raise ValueError("p2p_21: empty map (every entry is -1)")
    face_a, uv_a = _homap.vertex_points(a, source[has_source])
    face_b, uv_b = _homap.vertex_points(b, has_source)
    return _homap.correspondence_map(a, b, face_a, uv_a, face_b, uv_b, "p2p_21", 0, smoothness)


def _landmarks(a, b, landmarks, smoothness):
    if _v.is_path(landmarks):  # one file of 'vertex_A vertex_B' lines
        return _file_map(a, b, smoothness, landmark_pairs=_v.existing_file(landmarks, "landmarks"))
    pa, pb = _pair(landmarks, "landmarks")
    if _v.is_path(pa) and _v.is_path(pb):
        paths = [_v.existing_file(pa, "landmarks[0]"), _v.existing_file(pb, "landmarks[1]")]
        return _file_map(a, b, smoothness, landmarks=paths)
    ia, ib = _landmark_indices(landmarks, a, b, "landmarks")
    face_b, uv_b = _homap.vertex_points(b, ib)
    return _correspondences(a, b, ia, face_b, uv_b, "landmarks", smoothness)


def _samples(a, b, samples, smoothness):
    if _v.is_path(samples):
        return _file_map(a, b, smoothness, samples=_v.existing_file(samples, "samples"))
    if not isinstance(samples, (tuple, list)) or len(samples) != 4:
        raise ValueError("samples: expected a path or (face_a, bary_a, face_b, bary_b)")
    fa, ba, fb, bb = samples
    fa = _v.index_array(fa, "samples[0] (face_a)", (None,), 0, a.num_faces, "face index of A")
    k = fa.shape[0]
    if k == 0:
        raise ValueError("samples: no samples")
    uva = _v.barycentric(ba, k, "samples[1] (bary_a)")
    fb = _v.index_array(fb, "samples[2] (face_b)", (k,), 0, b.num_faces, "face index of B")
    uvb = _v.barycentric(bb, k, "samples[3] (bary_b)")
    uva, clamped_a = _homap.clamp_barycentric(uva)
    uvb, clamped_b = _homap.clamp_barycentric(uvb)
    return _homap.correspondence_map(a, b, fa, uva, fb, uvb, "samples", clamped_a + clamped_b, smoothness)


def _smoothness(x):
    if isinstance(x, str):
        if x != "auto":
            raise ValueError(f"smoothness: expected 'auto' or a positive number, got {x!r}")
        return None
    return _v.real(x, "smoothness", 0)


def _point_map(a, b, vtpm, v2v, samples, name):
    given = [k for k, x in (("vtpm", vtpm), ("v2v", v2v), ("samples", samples)) if x is not None]
    if len(given) != 1:
        raise ValueError(f"{name}: exactly one of vtpm, v2v or samples is needed; {len(given)} given")
    if vtpm is not None:
        return _vtpm(a, b, vtpm, None)
    if v2v is not None:
        return _v2v(a, b, v2v, None)
    return _samples(a, b, samples, None)


def degrade(VA, FA, VB, FB, *, vtpm=None, v2v=None, samples=None, n=2400, keep=None, outliers=0.0, noise=0.0,
            seed=0):
    """Degrades a point map as in the paper's Fig. 12 (``homap degrade``): draws ``n`` of its correspondences,
    keeps ``keep`` of them, permutes the images of a share ``outliers`` (0..1) among themselves (none stays in
    place) and moves every image along a straightest geodesic of length ``noise`` x B's bounding-box diagonal
    in a random direction. Deterministic for a seed.

    The map is ``vtpm``, ``v2v`` or ``samples`` in any form :func:`infer` takes. Returns ``(face_a, bary_a,
    face_b, bary_b)``, the form ``infer(samples=...)`` takes.
    """
    a = _surface(VA, FA, "A")
    b = _surface(VB, FB, "B")
    m = _point_map(a, b, vtpm, v2v, samples, "degrade")
    n = _v.integer(n, "n", 1, 2**31)
    keep = None if keep is None else _v.integer(keep, "keep", 1, 2**31)
    outliers = _v.real(outliers, "outliers", 0)
    if outliers > 1:
        raise ValueError(f"outliers: expected a fraction in [0, 1], got {outliers}")
    noise = _v.real(noise, "noise", 0)
    seed = _v.integer(seed, "seed", 0, 2**63)
    fa, ba, fb, bb = _homap.degrade(a, b, m, n, keep, outliers, noise, seed)
    return _np.array(fa), _np.array(ba), _np.array(fb), _np.array(bb)


def _dense_or_file(x, name):
    if _v.is_path(x):
        return _homap.read_dense_matrix(_v.existing_file(x, name))
    return _v.real_array(x, name, (None, None))


def _fmap(a, b, fmap, smoothness, transposed=False):
    if _v.is_path(fmap) or isinstance(fmap, _np.ndarray) or not isinstance(fmap, (tuple, list)) or len(fmap) != 3:
        # C alone used to mean homap's eigenbases, whose signs differ from the user's: a silently wrong answer.
        raise ValueError("fmap: expected (C, PhiA, PhiB), the functional map with the bases it was computed in "
                         "(each an array or a file path), or (C, 'eigen', 'eigen') for homap's Laplacian "
                         "eigenbases (as --fmap-eigen K)")
    C, phi_a, phi_b = fmap
    C = _dense_or_file(C, "fmap[0] (C)")
    if transposed:
        C = _np.ascontiguousarray(C.T)
    eigen = [isinstance(x, str) and x == "eigen" for x in (phi_a, phi_b)]
    if eigen[0] != eigen[1] or phi_a is None or phi_b is None:
        raise ValueError("fmap: give both bases PhiA and PhiB, or 'eigen' for both")
    if eigen[0]:
        if C.shape[0] != C.shape[1]:
            raise ValueError(f"fmap[0] (C): is {C.shape[0]} x {C.shape[1]}; computing the eigenbases needs a "
                             "square C")
        k = C.shape[0]
        for s, side in ((a, "A"), (b, "B")):
            if not 1 <= k < s.num_vertices:
                raise ValueError(f"fmap[0] (C): k = {k} eigenfunctions do not fit {side} ({s.num_vertices} vertices)")
        _, phi_a = _homap.laplacian_eigenbasis(a, k)
        _, phi_b = _homap.laplacian_eigenbasis(b, k)
    else:
        phi_a = _dense_or_file(phi_a, "fmap[1] (PhiA)")
        phi_b = _dense_or_file(phi_b, "fmap[2] (PhiB)")
        _v.check_shape(phi_a, "fmap[1] (PhiA)", (a.num_vertices, None))
        _v.check_shape(phi_b, "fmap[2] (PhiB)", (b.num_vertices, None))
        if C.shape != (phi_b.shape[1], phi_a.shape[1]):
            raise ValueError(f"fmap[0] (C): expected shape (k_B, k_A) = ({phi_b.shape[1]}, {phi_a.shape[1]}) for "
                             f"PhiA {phi_a.shape} and PhiB {phi_b.shape}, got {C.shape}")
    return _homap.functional_map(a, b, C, phi_a, phi_b, False, smoothness)


def _softmap(a, b, softmap, smoothness, transposed=False):
    if _v.is_path(softmap):
        return _file_map(a, b, smoothness, softmap=_v.existing_file(softmap, "softmap"),
                         softmap_transposed=bool(transposed))
    try:
        import scipy.sparse as sp
    except ImportError:  # pragma: no cover
        raise ValueError("softmap: arrays need scipy.sparse") from None
    if not sp.issparse(softmap):
        raise ValueError(f"softmap: expected a scipy.sparse matrix or a .mtx path, got {type(softmap).__name__}")
    W = sp.coo_matrix(softmap.T if transposed else softmap)
    if W.shape != (b.num_vertices, a.num_vertices):
        raise ValueError(f"softmap: expected shape (n_B, n_A) = ({b.num_vertices}, {a.num_vertices}), got {W.shape}")
    if W.dtype.kind not in "fiu":
        raise ValueError(f"softmap: expected real weights, got dtype {W.dtype}")
    values = _np.asarray(W.data, dtype=_np.float64)  # C++ checks that every weight is finite and >= 0
    return _homap.soft_map(a, b, W.row.astype(_np.int32), W.col.astype(_np.int32), values, b.num_vertices,
                           a.num_vertices, False, smoothness)


def _projection(a, b, align_landmarks, align_scale, smoothness):
    files = indices = None
    if align_landmarks is not None:
        pa, pb = _pair(align_landmarks, "align_landmarks")
        if _v.is_path(pa) and _v.is_path(pb):
            files = [_v.existing_file(pa, "align_landmarks[0]"), _v.existing_file(pb, "align_landmarks[1]")]
        else:
            indices = _landmark_indices(align_landmarks, a, b, "align_landmarks")
            if indices[0].size < 3:
                raise ValueError(f"align_landmarks: rigid alignment needs at least 3 landmarks, got {indices[0].size}")
    if align_scale is not None and not isinstance(align_scale, (bool, _np.bool_)):
        raise ValueError(f"align_scale: expected None (automatic), True or False, got {align_scale!r}")
    if align_scale is not None and align_landmarks is None:
        raise ValueError("infer: align_scale goes with align_landmarks")
    if files:
        return _file_map(a, b, smoothness, project=True, align_landmarks=files, align_scale=align_scale is True,
                         align_rigid=align_scale is False)
    return _homap.projection_map(a, b, indices, None if align_scale is None else bool(align_scale), smoothness)


def infer(VA, FA, VB, FB, *, vtpm=None, v2v=None, p2p_21=None, landmarks=None, samples=None, fmap=None, softmap=None,
          project=False, align_landmarks=None, align_scale=None, objective="alignment", metric="edges",
          time_limit=60, root_a=None, root_b=None, loops_a=None, loops_b=None, smoothness="auto",
          fmap_transposed=False, softmap_transposed=False, threads=0, orientation="auto", report=None,
          modulus_weights=None):
    """Infers the homology map A -> B from an input map (the whole method, as ``homap infer``).

    A is (VA (n_A, 3), FA (m_A, 3)), B is (VB (n_B, 3), FB (m_B, 3)); both must have the same genus g.
    Exactly one map keyword; each takes a file path in the CLI's format or arrays:

    - ``vtpm``: a .vtpm path, or ``(face_b, bary)``: face_b (n_A,) int, the face of B containing vertex i's
      image (-1 = no image), bary (n_A, 3) float, the image's barycentric weights (w0, w1, w2) of the corners
      FB[face_b[i]] (rows sum to 1; excursions up to 1e-3 outside the triangle are clamped).
    - ``v2v``: a path, or (n_A,) int, the vertex of B each vertex of A maps to (-1 = none).
    - ``p2p_21``: a path, or (n_B,) int, pyFM's point map B -> A: the vertex of A each vertex of B comes from
      (-1 = none); as pyFM's ``p2p_21`` with mesh1 = A.
    - ``landmarks``: ``(ia, ib)`` paired vertex index arrays (k,) on A and B, or ``(path_a, path_b)`` (.pinned
      or .vts files), or one path of 'vertex_A vertex_B' lines.
    - ``samples``: a path ('fa ua va fb ub vb' lines), or ``(face_a (k,), bary_a (k, 3), face_b (k,),
      bary_b (k, 3))`` point correspondences.
    - ``fmap``: ``(C, PhiA, PhiB)`` (or ``(C, "eigen", "eigen")`` for homap's Laplacian eigenbases): C (k_B, k_A) maps A's spectral coefficients to B's (pyFM's FM_12 with
      mesh1 = A), PhiA (n_A, k_A) M_A-orthonormal, PhiB (n_B, k_B); or C (k, k) alone, with both bases the
      first k cotan-Laplacian eigenfunctions (laplacian_eigenbasis). Each may be a path (.npy or text). Note:
      pyFM's point maps ``p2p_21`` go the other way (for each vertex of mesh2, a vertex of mesh1).
    - ``softmap``: scipy.sparse (n_B, n_A) non-negative weights (row b = weights of B's vertex b over A's
      vertices), or a Matrix Market path.
    - ``fmap_transposed`` / ``softmap_transposed``: the given C is the k_A x k_B transpose / the soft map is
      (n_A, n_B) (as the CLI's --fmap-transposed / --softmap-transposed; for files written the other way).
    - ``project=True``: closest-point projection of A's vertices onto B, after a rigid alignment from
      ``align_landmarks`` (same forms as ``landmarks``; ``align_scale``: None fits a uniform scale when it pays
      (shapes of different sizes; the rule is in docs/maps.md), True always, False never).

    Options: ``objective`` "alignment" (Eq. 18) or "integral" (Eq. 17); ``metric`` "edges" or "hodge";
    ``time_limit`` solver seconds (best-so-far and a certified bound on expiry, ``status`` "time_limit");
    ``root_a``, ``root_b`` tree-cotree roots; ``loops_a``, ``loops_b`` user bases (2g closed vertex sequences);
    ``smoothness`` weight of the harmonic regularizer in transport: "auto" (default) chooses it per point map by
    cross-validation on the correspondences, a number fixes it; ``threads`` solver threads (0: one per core; the
    answer does not depend on it); ``orientation`` "auto" (decided by the data: both constraints Mᵀ Ω_B M = ±Ω_A
    are solved and the better kept, with a warning when they are close), "preserving" or "reversing" (forced;
    a warning when the data favour the other), docs/orientation.md. ``modulus_weights`` (point maps): weight the fit
    of Eq. (18) by the transported fields' modulus, with an exact part so that a twist in a narrow band is kept;
    keeps thin handles under heavy noise; columns where the plain fit answers otherwise are reported ambiguous
    (docs/robustness.md). None (default, as ``homap infer``): on while 2g times B's vertex count is at most 200,000
    (the fit factorizes 4 · 2g Laplacians of B); True: on at any size (``--modulus-weights``); False: the paper's plain fit
    (``--no-modulus-weights``). ``result.settings["modulus_weights"]`` says whether they were applied.

    ``report``: a path: also write the interactive HTML report there, as ``homap infer --report`` (the result,
    the correspondences, the potentials on A and transported onto B, the image cycles on B); docs/report.md.

    Returns a :class:`Result` (the fields of result.json as numpy arrays).
    """
    t0 = _time.perf_counter()
    given = {"vtpm": vtpm is not None, "v2v": v2v is not None, "p2p_21": p2p_21 is not None,
             "landmarks": landmarks is not None,
             "samples": samples is not None, "fmap": fmap is not None, "softmap": softmap is not None,
             "project": bool(project)}
    chosen = [k for k in _MAP_KEYWORDS if given[k]]
    if len(chosen) != 1:
        raise ValueError("infer: exactly one map keyword is needed (vtpm, v2v, p2p_21, landmarks, samples, fmap, softmap "
                         f"or project=True); {len(chosen)} given" + (f": {', '.join(chosen)}" if chosen else ""))
    if align_landmarks is not None and not project:
        raise ValueError("infer: align_landmarks goes with project=True")
    if objective not in ("alignment", "integral"):
        raise ValueError(f"objective: expected 'alignment' or 'integral', got {objective!r}")
    if metric not in ("edges", "hodge"):
        raise ValueError(f"metric: expected 'edges' or 'hodge', got {metric!r}")
    if not isinstance(orientation, str) or orientation not in ("auto", "preserving", "reversing"):
        raise ValueError(f"orientation: expected 'auto', 'preserving' or 'reversing', got {orientation!r}")
    time_limit = _v.real(time_limit, "time_limit", 0)
    smoothness = _smoothness(smoothness)
    threads = _v.integer(threads, "threads", 0, _homap.MAX_THREADS + 1)
    if modulus_weights is not None and not isinstance(modulus_weights, (bool, _np.bool_)):
        raise ValueError(f"modulus_weights: expected None, True or False, got {modulus_weights!r}")
    modulus_weights = None if modulus_weights is None else bool(modulus_weights)
    if report is not None:
        report = _v.path(report, "report")
        inputs = [x for value in (vtpm, v2v, p2p_21, landmarks, samples, fmap, softmap, align_landmarks)
                  for x in (value if isinstance(value, (tuple, list)) else [value]) if _v.is_path(x)]
        _homap.check_output_path(report, [_v.path(x, "input") for x in inputs])  # before the work, as the CLI

    a = _surface(VA, FA, "A")
    b = _surface(VB, FB, "B")
    if a.genus != b.genus:
        raise ValueError(f"genus mismatch: A has genus {a.genus}, B has genus {b.genus}")
    root_a = _root(root_a, a.num_vertices, "root_a")
    root_b = _root(root_b, b.num_vertices, "root_b")
    loops_a = None if loops_a is None else _loops(a, loops_a, "loops_a")
    loops_b = None if loops_b is None else _loops(b, loops_b, "loops_b")
    t_load = _time.perf_counter() - t0

    kind = chosen[0]
    if kind == "vtpm":
        m = _vtpm(a, b, vtpm, smoothness)
    elif kind == "v2v":
        m = _v2v(a, b, v2v, smoothness)
    elif kind == "p2p_21":
        m = _p2p_21(a, b, p2p_21, smoothness)
    elif kind == "landmarks":
        m = _landmarks(a, b, landmarks, smoothness)
    elif kind == "samples":
        m = _samples(a, b, samples, smoothness)
    elif kind == "fmap":
        m = _fmap(a, b, fmap, smoothness, fmap_transposed)
    elif kind == "softmap":
        m = _softmap(a, b, softmap, smoothness, softmap_transposed)
    else:
        m = _projection(a, b, align_landmarks, align_scale, smoothness)
    t_map = _time.perf_counter() - t0 - t_load

    text = _homap.infer_json(a, b, m, root_a, root_b, loops_a, loops_b, objective, metric, orientation, time_limit,
                             threads, t_load, t_map, report, modulus_weights)
    return Result.from_json(text)


# ---- Matching ---------------------------------------------------------------------------------------------------

def benchmark_instance(genus, sigma, index):
    """Instance ``index`` of the solver benchmark's cell (genus, sigma) in BENCHMARKS.md: a planted symplectic
    matrix M̄* (product of random transvections), G with condition number 10–100 and det 1, C = M̄* + noise
    Gaussian in the G-metric (e_jᵀ G e_j ~ σ² χ²_n), canonical forms for even indices, Uᵀ J U otherwise.
    sigma < 0 is the "degen" column (σ = 0.1, max(1, g/2) columns of C zeroed).

    Returns a dict with "G", "C" (float), "omega_a", "omega_b", "planted" (int64), ready for ``solve``.
    """
    genus = _v.integer(genus, "genus", 1, 33)
    sigma = _v.real(sigma, "sigma")
    index = _v.integer(index, "index", 0, 2**31)  # the C++ index is a 32-bit int
    out = _homap.benchmark_matching_instance(genus, sigma, index)
    for key in ("omega_a", "omega_b", "planted"):
        out[key] = _np.asarray(out[key], dtype=_np.int64)
    return out


def solve(G, C, omega_a, omega_b, time_limit=60, runner_up=True, runner_up_gap=4.0, threads=0):
    """Exact symplectic matching (Sec. 5.6): the integer cohomology map M̄ minimizing
    Σ_j (m̄_j − c_j)ᵀ G (m̄_j − c_j) subject to M̄ Ω_A M̄ᵀ = Ω_B, proven optimal (or best-so-far at the time limit).

    G (n, n) symmetric positive definite, C (n, n) real target, omega_a and omega_b (n, n) integer,
    antisymmetric and unimodular; n = 2g. The runner-up (best feasible matrix other than the optimum) is searched
    up to best + runner_up_gap · det(G)^{1/n}. ``threads``: search threads (0: one per core); answers and node
    counts do not depend on it. Same problem and output as ``homap solve``.

    Returns a dict with the fields ``homap solve`` writes (docs/result-format.md), the matrices as (n, n) int64:
    "format" ("homap-solve"), "version", "cohomology_map" and "homology_map" (M = M̄⁻ᵀ), "objective",
    "lower_bound", "status" ("optimal" | "time_limit"), "nodes", "runner_up" (None or {"cohomology_map",
    "homology_map", "objective", "differing_columns"}), "runner_up_lower_bound", "runner_up_proven", "unit"
    (det(G)^{1/n}), "uninformative_columns" (columns j of C nearest to 0: the data says nothing about them),
    "seconds". Errors the solver detects (G not symmetric or not positive definite, Ω not antisymmetric or not
    unimodular) name G "gram" and C "target", as the keys of a ``homap solve`` instance.
    """
    G = _v.real_array(G, "G", (None, None))
    n = G.shape[0]
    if G.shape != (n, n) or n == 0 or n % 2:
        raise ValueError(f"G: expected an (n, n) matrix with n = 2g > 0, got shape {G.shape}")
    C = _v.real_array(C, "C", (n, n))
    omega_a = _v.integer_matrix(omega_a, "omega_a", (n, n))
    omega_b = _v.integer_matrix(omega_b, "omega_b", (n, n))
    time_limit = _v.real(time_limit, "time_limit", 0)
    runner_up_gap = _v.real(runner_up_gap, "runner_up_gap", 0)
    threads = _v.integer(threads, "threads", 0, _homap.MAX_THREADS + 1)
    out = _homap.solve(G, C, omega_a, omega_b, time_limit, bool(runner_up), runner_up_gap, threads)
    for key in ("cohomology_map", "homology_map"):
        out[key] = _np.asarray(out[key], dtype=_np.int64)
    if out["runner_up"] is not None:
        for key in ("cohomology_map", "homology_map"):
            out["runner_up"][key] = _np.asarray(out["runner_up"][key], dtype=_np.int64)
    return out
