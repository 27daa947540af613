"""Shared fixtures: the built CLI next to the extension, and the bundled example pair run through it once."""
import json
import os
import pathlib
import subprocess

import numpy as np
import pytest

import homap

BUILD_DIR = pathlib.Path(homap.__file__).resolve().parents[2]
CLI = BUILD_DIR / "homap"
SHARED = pathlib.Path(os.environ.get("HOMAP_SHARED_DATA", "/work/shared/data")) / "reference"


def run_cli(*args):
    if not CLI.exists():
        pytest.skip(f"CLI not built at {CLI}")
    p = subprocess.run([str(CLI), *map(str, args)], capture_output=True, text=True)
    return p


def cli_infer(out_dir, name, *args):
    """Runs `homap infer ... -o out_dir/name.json` and returns the parsed result.json."""
    out = pathlib.Path(out_dir) / f"{name}.json"
    p = run_cli("infer", *args, "-o", out, "--quiet")
    assert p.returncode == 0, p.stderr
    return json.loads(out.read_text())


@pytest.fixture(scope="session")
def example(tmp_path_factory):
    """`homap example` (A.obj, B.obj, twist.vtpm: a genus-2 pair and a handle-twisting map), loaded, plus the
    CLI's result for --vtpm."""
    d = tmp_path_factory.mktemp("example")
    p = run_cli("example", "--out", d, "--vertices-a", 2000, "--vertices-b", 3000)
    assert p.returncode == 0, p.stderr
    VA, FA = homap.read_mesh(d / "A.obj")
    VB, FB = homap.read_mesh(d / "B.obj")
    cli = cli_infer(d, "cli_vtpm", d / "A.obj", d / "B.obj", "--vtpm", d / "twist.vtpm")
    return {"dir": d, "A": d / "A.obj", "B": d / "B.obj", "vtpm": d / "twist.vtpm", "VA": VA, "FA": FA,
            "VB": VB, "FB": FB, "cli": cli}


def read_vtpm_arrays(path, FB):
    """Parses a .vtpm independently of homap: (face_b (n_A,), bary (n_A, 3)) with weights of FB's corners."""
    lines = [l.split() for l in pathlib.Path(path).read_text().splitlines() if l.strip()]
    rows = np.array([[float(x) for x in l] for l in lines[2:]])
    halfedge_face = {}
    for f, tri in enumerate(FB):
        for k in range(3):
            halfedge_face[(int(tri[k]), int(tri[(k + 1) % 3]))] = (f, k)
    face_b = np.full(len(rows), -1, dtype=np.int64)
    bary = np.zeros((len(rows), 3))
    for i, (v0, v1, alpha, beta) in enumerate(rows):
        if v0 < 0:
            continue
        f, k = halfedge_face[(int(v0), int(v1))]
        face_b[i] = f
        bary[i, k], bary[i, (k + 1) % 3], bary[i, (k + 2) % 3] = 1 - alpha - beta, alpha, beta
    return face_b, bary


def assert_same_result(result, cli):
    """Every field of result.json identical (matrices exactly), except the timings."""
    d = result.to_dict()
    assert set(d) == set(cli)
    for key in cli:
        if key == "timings":
            assert set(d[key]) == set(cli[key])
            continue
        if key == "solver":
            assert d[key]["gram"] == cli[key]["gram"]
            assert d[key]["nodes"] == cli[key]["nodes"]
            continue
        assert d[key] == cli[key], key


@pytest.fixture(scope="session")
def deformed_pair():
    """A generated genus-2 surface, a smoothly deformed copy (same connectivity) and the result of inferring the
    identity map between them: (V, F, W, result)."""
    V, F = homap.generate(2, 3000)
    W = V.copy()
    d = np.linalg.norm(V.max(0) - V.min(0))
    W[:, 2] += 0.15 * d * np.sin(3 * V[:, 0] / d) * np.cos(2 * V[:, 1] / d)
    W[:, 0] *= 1 + 0.3 * V[:, 1] / d
    result = homap.infer(V, F, W, F, v2v=np.arange(len(V)))
    return V, F, W, result
