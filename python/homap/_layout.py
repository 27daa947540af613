"""Layout transfer (paper Sec. 6.5, Fig. 16; docs/layout.md): a graph on A (nodes at vertices, edges as paths)
embedded on B with A's cyclic orders at the nodes and every cycle in the class M applied to its class on A."""

import json

import numpy as _np

from . import _homap
from . import _validate as _v

__all__ = ["layout"]


def layout(VA, FA, VB, FB, result, nodes, edges, paths=None, nodes_b=None, vtpm=None, homology_constraint=True,
           report=None):
    """Embeds a layout of A on B (as ``homap layout``, docs/layout.md).

    ``result``: a Result of ``infer`` (or ``Result.from_json``) for these meshes (orientation preserving).
    ``nodes``: (n,) vertices of A. ``edges``: (m, 2) node indices. ``paths``: optional list of m entries, each
    None (computed: shortest, around the paths before it) or the edge's vertex sequence on A from its first to
    its second node. The nodes on B: ``nodes_b`` (n,) vertices of B, or ``vtpm`` = (face (nA,), bary (nA, 3)),
    a map of every vertex of A to a point on B (each node goes to its image's nearest vertex, B refined where two
    would share one), or neither (the nearest vertex in space). ``homology_constraint=False``: plain shortest
    paths in A's cyclic orders (the paper's Fig. 16d).

    Returns a dict: ``a`` and ``b``, each with the refined mesh ``V``, ``F`` (original vertices first, same
    indices), ``original_face``, ``nodes`` (vertices of the refined mesh), ``paths`` (one int64 vertex array per
    edge), ``rotation`` (per node the edge ends counter-clockwise, +(k+1) where edge k leaves, -(k+1) where it
    arrives), ``cycle_classes`` (2g x c, column j = class of fundamental cycle j), ``vertices_added``; and
    ``tree_edges``, ``cycle_edges``, ``cycles`` (signed edge codes), ``classes_match``, ``seconds``; ``summary``:
    what ``homap layout`` writes to layout.json. ``report``: a path: also write the HTML report of
    ``homap layout --report`` there (the layout's paths and nodes on A and B; docs/report.md).
    Raises ValueError for bad input (crossing given paths, a node repeated, genus mismatch, ...).
    """
    from . import _preserving_result, _report_target  # the package's shared checks (imported late: no cycle)
    a, b, basis_a, basis_b, M = _preserving_result(VA, FA, VB, FB, result, "layout transfer")
    nodes = _v.index_array(nodes, "nodes", (None,), 0, a.num_vertices, "vertex index")
    edges = _v.index_array(edges, "edges", (None, 2), 0, len(nodes), "node index")
    if paths is None:
        paths = [None] * len(edges)
    paths = list(paths)
    if len(paths) != len(edges):
        raise ValueError(f"paths: {len(paths)} entries for {len(edges)} edges")
    paths = [[] if p is None else _v.index_array(p, f"paths[{k}]", (None,), 0, a.num_vertices, "vertex index").tolist()
             for k, p in enumerate(paths)]
    if nodes_b is not None and vtpm is not None:
        raise ValueError("give the nodes on B as nodes_b or through vtpm, not both")
    vb = [] if nodes_b is None else _v.index_array(nodes_b, "nodes_b", (len(nodes),), 0, b.num_vertices,
                                                   "vertex index").tolist()
    faces, uv = [], []
    if vtpm is not None:
        face, bary = vtpm
        face = _v.index_array(face, "vtpm face", (a.num_vertices,), -1, b.num_faces, "face index")
        uv_all = _v.barycentric(bary, a.num_vertices, "vtpm bary")
        faces = face[nodes].tolist()
        uv = [tuple(x) for x in uv_all[nodes].tolist()]
    report, result_json = _report_target(report, result)
    out = _homap.layout(a, basis_a, b, basis_b, M, nodes.tolist(), [tuple(e) for e in edges.tolist()], paths, vb,
                        faces, uv, bool(homology_constraint), report, result_json)
    for side in ("a", "b"):
        d = out[side]
        d["paths"] = [_np.array(p, dtype=_np.int64) for p in d["paths"]]
        d["nodes"] = _np.array(d["nodes"], dtype=_np.int64)
    out["summary"] = json.loads(out["summary"])
    return out
