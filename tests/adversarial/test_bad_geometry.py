"""Valid connectivity, hostile coordinates: exit 2 naming the vertex or face (never a numerical failure)."""

import math

import pytest

from conftest import expect, read_obj, run, write_obj


def edited(meshes, work, edit):
    V, F = read_obj(meshes / "A.obj")
    edit(V, F)
    write_obj(work / "bad.obj", V, F)
    return "bad.obj"


def collinear(V, F):  # a zero-area triangle: face 10's first corner on the middle of its opposite edge
    a, b, c = F[10]
    V[a] = [(p + q) / 2 for p, q in zip(V[b], V[c])]


def far(V, F):  # one vertex 1e5 mesh sizes away: needle triangles
    V[F[10][0]][0] += 1e5 * 3


def sliver(angle):
    def edit(V, F):  # face 10's third corner moved next to the middle of its first edge
        a, b, c = F[10]
        m = [(p + q) / 2 for p, q in zip(V[a], V[b])]
        e = [q - p for p, q in zip(V[a], V[b])]
        u = [p - q for p, q in zip(V[c], m)]
        ee = sum(x * x for x in e)
        u = [x - sum(p * q for p, q in zip(u, e)) / ee * y for x, y in zip(u, e)]
        norm = math.sqrt(sum(x * x for x in u))
        V[c] = [p + math.tan(angle) * math.sqrt(ee) / 2 * x / norm for p, x in zip(m, u)]
    return edit


@pytest.mark.parametrize("edit, fragment", [
    (collinear, "face 10 is degenerate: it has zero area"),
    (far, "is degenerate: its angle at vertex"),
    (sliver(5e-6), "face 10 is degenerate: its angle at vertex"),
    (lambda V, F: V[7].__setitem__(2, 1e155), "vertex 7 has coordinate 1e+155, beyond the supported ±1e+15"),
    (lambda V, F: V.__setitem__(slice(None), [[x * 1e-150 for x in v] for v in V]),
     "below the supported 1e-15"),
])
def test_rejected(meshes, work, edit, fragment):
    bad = edited(meshes, work, edit)
    expect(["basis", bad], work, 2, fragment)
    expect(["infer", bad, meshes / "A.obj", "--v2v", meshes / "id.v2v", "-o", "r.json"], work, 2, fragment,
           absent=["r.json"])


def test_sliver_just_above_the_limit_works(meshes, work):
    bad = edited(meshes, work, sliver(1.2e-5))
    code, err = run(["infer", bad, meshes / "A.obj", "--v2v", meshes / "id.v2v", "-o", "r.json", "-q"], work)
    assert code == 0, err
