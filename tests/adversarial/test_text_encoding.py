"""Text inputs saved with a UTF-8 byte order mark (as some Windows editors do) read like plain ones."""

import json

from conftest import run

BOM = "\ufeff"


def test_obj_keeps_its_first_vertex(meshes, work):
    lines = [line for line in (meshes / "A.obj").read_text().splitlines(True) if not line.startswith("#")]
    assert lines[0].startswith("v ")
    (work / "bom.obj").write_text(BOM + "".join(lines), encoding="utf-8")
    code, err = run(["basis", "bom.obj", "-o", "b.json", "-q"], work)
    assert code == 0, err
    assert json.loads((work / "b.json").read_text())["vertices"] == 384


def test_map_and_loops_files(meshes, work):
    (work / "bom.v2v").write_text(BOM + (meshes / "id.v2v").read_text(), encoding="utf-8")
    code, err = run(["infer", meshes / "A.obj", meshes / "A.obj", "--v2v", "bom.v2v", "-o", "r.json", "-q"], work)
    assert code == 0, err
    basis = json.loads((work / "r.json").read_text())["basis_a"]
    (work / "loops.txt").write_text(BOM + "".join(" ".join(map(str, loop)) + "\n" for loop in basis),
                                    encoding="utf-8")
    code, err = run(["basis", meshes / "A.obj", "--loops", "loops.txt", "-q"], work)
    assert code == 0, err


def test_matrix_market(meshes, work):
    n = 384
    body = "".join(f"{i + 1} {i + 1} 1\n" for i in range(n))
    (work / "W.mtx").write_text(BOM + "%%MatrixMarket matrix coordinate real general\n" + f"{n} {n} {n}\n" + body,
                                encoding="utf-8")
    code, err = run(["infer", meshes / "A.obj", meshes / "A.obj", "--softmap", "W.mtx", "-o", "r.json", "-q"], work)
    assert code == 0, err
