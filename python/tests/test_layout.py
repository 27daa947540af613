"""homap.layout: arrays, B's cycle classes are M times A's (identity and a handle twist), bad input."""
import json
import types

import numpy as np
import pytest

import homap


@pytest.fixture(scope="module")
def pair(deformed_pair):
    return deformed_pair


def loop_layout(V, loop):
    """Three nodes on a loop joined by its arcs (given paths), a far node joined by computed paths."""
    loop = list(loop)
    n = len(loop)
    cut = [0, n // 3, 2 * n // 3, n]
    closed = loop + [loop[0]]
    far = int(np.argmax(np.min(np.linalg.norm(V[:, None, :] - V[loop][None], axis=2), axis=1)))
    nodes = [loop[0], loop[n // 3], loop[2 * n // 3], far]
    edges = [(0, 1), (1, 2), (2, 0), (3, 0), (1, 3)]
    paths = [closed[cut[i]:cut[i + 1] + 1] for i in range(3)] + [None, None]
    return nodes, edges, paths


def twisted(result, k):
    """The result with M replaced by M T, T the handle twist along basis class e_k of A."""
    omega = np.asarray(result.intersection_form_a)
    c = np.zeros(len(omega), dtype=np.int64)
    c[k] = 1
    t = np.eye(len(omega), dtype=np.int64) + np.outer(c, c @ omega)
    return types.SimpleNamespace(basis_a=result.basis_a, basis_b=result.basis_b,
                                 homology_map=np.asarray(result.homology_map) @ t)


def check_paths(side, nodes_count, edges):
    inner = [set(p[1:-1].tolist()) for p in side["paths"]]
    for i in range(len(inner)):
        for j in range(i):
            assert not inner[i] & inner[j], f"paths {i} and {j} meet"
    for k, (u, v) in enumerate(edges):
        assert side["paths"][k][0] == side["nodes"][u] and side["paths"][k][-1] == side["nodes"][v]
    assert len(side["nodes"]) == nodes_count


def test_classes_are_m_times_a_and_the_twist_shows(pair):
    V, F, W, result = pair
    omega = np.asarray(result.intersection_form_a)
    k_twist = 0
    k_loop = int(np.nonzero(omega[k_twist])[0][0])  # a loop the twist along e_0 changes
    nodes, edges, paths = loop_layout(V, result.basis_a[k_loop])
    plain = homap.layout(V, F, W, F, result, nodes, edges, paths, nodes_b=nodes)
    twist = twisted(result, k_twist)
    tw = homap.layout(V, F, W, F, twist, nodes, edges, paths, nodes_b=nodes)
    for out, m in ((plain, np.asarray(result.homology_map)), (tw, twist.homology_map)):
        assert out["classes_match"]
        assert np.array_equal(out["b"]["cycle_classes"], m @ out["a"]["cycle_classes"])
        assert out["a"]["rotation"] == out["b"]["rotation"]
        assert np.array_equal(out["a"]["V"][: len(V)], V), "original vertices keep their indices"
        for side in ("a", "b"):
            check_paths(out[side], len(nodes), edges)
        assert len(out["cycles"]) == 2
    assert np.array_equal(plain["a"]["cycle_classes"], tw["a"]["cycle_classes"])
    assert not np.array_equal(plain["b"]["cycle_classes"], tw["b"]["cycle_classes"])


def test_nodes_from_a_map_and_without_the_constraint(pair):
    V, F, W, result = pair
    nodes, edges, paths = loop_layout(V, result.basis_a[1])
    # The identity map as points: vertex i of A at corner 0 of a face of B containing vertex i.
    face = np.zeros(len(V), dtype=np.int64)
    bary = np.zeros((len(V), 3))
    for f, tri in enumerate(np.asarray(F)):
        for c, v in enumerate(tri):
            face[v] = f
            bary[v] = 0
            bary[v, c] = 1
    out = homap.layout(V, F, W, F, result, nodes, edges, paths, vtpm=(face, bary))
    assert list(out["b"]["nodes"]) == nodes
    free = homap.layout(V, F, W, F, result, nodes, edges, paths, nodes_b=nodes, homology_constraint=False)
    assert free["a"]["rotation"] == free["b"]["rotation"]
    assert free["classes_match"] == np.array_equal(free["b"]["cycle_classes"],
                                                  np.asarray(result.homology_map) @ free["a"]["cycle_classes"])


def test_bad_input(pair):
    V, F, W, result = pair
    nodes, edges, paths = loop_layout(V, result.basis_a[1])
    # A second edge 0 -> 1 along the same given path: the two share edges of A.
    with pytest.raises(ValueError, match=r"edge 0 \(nodes 0–1\) and layout: edge 5 \(nodes 0–1\): the given paths share"):
        homap.layout(V, F, W, F, result, nodes, edges + [(0, 1)], paths + [paths[0]])
    with pytest.raises(ValueError, match="repeats vertex"):
        homap.layout(V, F, W, F, result, nodes[:3] + [nodes[0]], edges, paths)
    with pytest.raises(ValueError, match="to itself"):
        homap.layout(V, F, W, F, result, nodes, edges[:4] + [(1, 1)], paths)
    with pytest.raises(ValueError, match="not a path of edges"):
        homap.layout(V, F, W, F, result, nodes, edges, paths[:3] + [[nodes[3], nodes[0]], None])
    with pytest.raises(ValueError, match="not both"):
        homap.layout(V, F, W, F, result, nodes, edges, paths, nodes_b=nodes, vtpm=(np.zeros(len(V)), np.eye(3)[[0] * len(V)]))
    with pytest.raises(ValueError, match="paths: 2 entries for 5 edges"):
        homap.layout(V, F, W, F, result, nodes, edges, paths[:2])
    with pytest.raises(ValueError, match="edges"):
        homap.layout(V, F, W, F, result, nodes, [(0, 9)], None)
    with pytest.raises(ValueError, match="nodes_b"):
        homap.layout(V, F, W, F, result, nodes, edges, paths, nodes_b=[0, 1])
    T, G = homap.generate(1, 1000)
    with pytest.raises(ValueError, match="genus"):
        homap.layout(V, F, T, G, result, nodes, edges, paths)


def test_report_and_summary(pair, tmp_path):
    V, F, W, result = pair
    nodes, edges, paths = loop_layout(V, result.basis_a[1])
    out = homap.layout(V, F, W, F, result, nodes, edges, paths, nodes_b=nodes, report=tmp_path / "layout.html")
    s = out["summary"]
    assert s["format"] == "homap-layout" and s["nodes_b"] == out["b"]["nodes"].tolist()
    assert np.array_equal(np.array(s["classes_b"]).T, out["b"]["cycle_classes"]), "layout.json stores columns"
    html = (tmp_path / "layout.html").read_text()
    meta = json.loads(html.split('id="homap-meta">', 1)[1].split("</script>", 1)[0].replace("<\\/", "</"))
    (layout_curves,) = meta["curves"]
    assert not layout_curves["closed"]
    for side in ("a", "b"):
        assert layout_curves[side]["lengths"] == [len(p) for p in out[side]["paths"]]
    assert meta["sections"] == [{"title": "Layout", "values": s}]
    with pytest.raises(ValueError, match="does not exist"):
        homap.layout(V, F, W, F, result, nodes, edges, paths, report=tmp_path / "no" / "layout.html")
    with pytest.raises(ValueError, match="report: needs a homap Result"):
        homap.layout(V, F, W, F, twisted(result, 0), nodes, edges, paths, report=tmp_path / "t.html")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["layout.html"]
