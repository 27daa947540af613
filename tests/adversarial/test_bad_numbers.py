"""Numbers beyond what the solver or the transport can take: exit 2 naming the file and the reason."""

import json

import numpy as np
import pytest

from conftest import expect, run

J = [[0, 1], [-1, 0]]


def instance(work, gram=((2, 0.3), (0.3, 1)), target=((1, 3), (0.5, 1)), text=None):
    doc = text or json.dumps({"gram": gram, "target": target, "omega_a": J, "omega_b": J})
    (work / "i.json").write_text(doc)
    return "i.json"


@pytest.mark.parametrize("edit, fragment", [
    (lambda t: t.replace('"target":[[1,', '"target":[[1e400,'), "i.json: invalid JSON"),
    (lambda t: t.replace('"target":[[1,', '"target":[[' + "9" * 100000 + ","), "i.json: invalid JSON"),
])
def test_solve_json_numbers(work, edit, fragment):
    text = json.dumps({"gram": [[2, 0], [0, 1]], "target": [[1, 0], [0, 1]], "omega_a": J, "omega_b": J})
    text = text.replace(" ", "")
    err = expect(["solve", instance(work, text=edit(text)), "-o", "out.json"], work, 2, fragment, absent=["out.json"])
    assert len(err) < 1000, "the message should not echo a 100000-digit number"


def test_solve_target_too_large(work):
    expect(["solve", instance(work, target=((1e15, 3), (0.5, 1)))], work, 2,
           "i.json: matching: target entry (0, 0) = 1e+15 is beyond the supported ±1e+06")


def test_solve_ill_conditioned_gram(work):
    err = expect(["solve", instance(work, gram=((1e12, 0), (0, 1)))], work, 2, "condition number 1e+12")
    assert "smallest eigenvalue" not in err


def test_solve_not_positive_definite(work):
    expect(["solve", instance(work, gram=((-5, 0), (0, 1)))], work, 2, "not positive definite (smallest eigenvalue -5)")


def test_smoothness_beyond_limit(meshes, work):
    expect(["infer", meshes / "A.obj", meshes / "A.obj", "--v2v", meshes / "id.v2v", "--smoothness", "1e308",
            "-o", "r.json"], work, 2, "--smoothness: value 1e308 is not a finite number in (0, 1e+06]")


def test_all_zero_functional_map(meshes, work):
    np.savetxt(work / "C.txt", np.zeros((6, 6)))
    expect(["infer", meshes / "A.obj", meshes / "B.obj", "--fmap", "C.txt", "--fmap-eigen", 6, "-o", "r.json"], work,
           2, "C.txt: C is all zero")


@pytest.mark.parametrize("weight", ["1e-320", "1e-400"])
def test_tiny_soft_map_weights_are_weights(meshes, work, weight):
    # 1e-320 is subnormal, 1e-400 underflows to 0; neither is "not finite". Rows are normalized anyway.
    n = 384
    lines = [f"{i + 1} {i + 1} {weight}" for i in range(n)] + [f"{i + 1} {i + 1} 1" for i in range(n)[::2]]
    (work / "W.mtx").write_text("%%%%MatrixMarket matrix coordinate real general\n%d %d %d\n%s\n"
                                % (n, n, len(lines), "\n".join(lines)))
    code, err = run(["infer", meshes / "A.obj", meshes / "A.obj", "--softmap", "W.mtx", "-o", "r.json", "-q"], work)
    assert code == 0, err
    assert json.loads((work / "r.json").read_text())["homology_map"] in ([[1, 0], [0, 1]],)
