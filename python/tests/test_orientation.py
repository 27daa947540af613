"""Orientation-reversing maps (docs/orientation.md) through Python and the CLI: detection, forcing, transfer."""
import json

import numpy as np
import pytest

import homap
from conftest import SHARED, read_vtpm_arrays, run_cli


@pytest.fixture(scope="module")
def flipped_pair():
    VA, FA = homap.generate(2, vertices=1500)
    return VA, FA, VA.copy(), FA[:, [0, 2, 1]].copy()


def check_constraint(r, sign):
    M = r.homology_map
    assert (M.T @ r.intersection_form_b @ M == sign * r.intersection_form_a).all()


def test_flipped_copy_is_reversing(flipped_pair):
    VA, FA, VB, FB = flipped_pair
    r = homap.infer(VA, FA, VB, FB, v2v=np.arange(len(VA)))
    assert r.orientation == "reversing"
    check_constraint(r, -1)
    e = r.orientation_evidence
    assert e["mode"] == "auto" and e["decided"] and e["margin"] >= 1
    assert e["form_sign"] < -0.9
    assert e["other_cohomology_map"].shape == (4, 4)
    assert r.settings["orientation"] == "auto"
    assert r.determined, r.confidence["warnings"]


def test_forced_preserving_warns(flipped_pair):
    VA, FA, VB, FB = flipped_pair
    r = homap.infer(VA, FA, VB, FB, v2v=np.arange(len(VA)), orientation="preserving")
    assert r.orientation == "preserving"
    check_constraint(r, 1)
    assert r.orientation_evidence["margin"] <= -1
    assert not r.determined
    assert any("forced to preserving" in w for w in r.confidence["warnings"])


def test_identity_is_preserving(flipped_pair):
    VA, FA, _, _ = flipped_pair
    r = homap.infer(VA, FA, VA, FA, v2v=np.arange(len(VA)))
    assert r.orientation == "preserving" and r.orientation_evidence["decided"]
    assert (r.homology_map == np.eye(4, dtype=np.int64)).all()


def test_bad_orientation_is_a_value_error(flipped_pair):
    VA, FA, VB, FB = flipped_pair
    with pytest.raises(ValueError, match="orientation"):
        homap.infer(VA, FA, VB, FB, v2v=np.arange(len(VA)), orientation="mirror")


def test_cli_reports_and_transfer_accepts_reversing(flipped_pair, tmp_path):
    VA, FA, VB, FB = flipped_pair
    homap.write_mesh(tmp_path / "A.obj", VA, FA)
    homap.write_mesh(tmp_path / "B.obj", VB, FB)
    (tmp_path / "id.v2v").write_text("\n".join(map(str, range(len(VA)))) + "\n")
    out = tmp_path / "r.json"
    p = run_cli("infer", tmp_path / "A.obj", tmp_path / "B.obj", "--v2v", tmp_path / "id.v2v", "-o", out)
    assert p.returncode == 0, p.stderr
    assert "[orientation] reversing" in p.stderr and "orientation reversing" in p.stdout
    result = json.loads(out.read_text())
    assert result["orientation"] == "reversing"
    p = run_cli("transfer", out, tmp_path / "A.obj", tmp_path / "B.obj", "-o", tmp_path / "loops.txt", "-q")
    assert p.returncode == 0, p.stderr
    # The same M claimed to be preserving contradicts the bases: exit 2 naming the file.
    result["orientation"] = "preserving"
    (tmp_path / "wrong.json").write_text(json.dumps(result))
    p = run_cli("transfer", tmp_path / "wrong.json", tmp_path / "A.obj", tmp_path / "B.obj", "-o",
                tmp_path / "loops2.txt", "-q")
    assert p.returncode == 2 and "wrong.json" in p.stderr and "Ω_A" in p.stderr
    p = run_cli("infer", tmp_path / "A.obj", tmp_path / "B.obj", "--v2v", tmp_path / "id.v2v", "-o",
                tmp_path / "bad.json", "--orientation", "sideways")
    assert p.returncode == 2 and "orientation" in p.stderr


@pytest.mark.skipif(not SHARED.is_dir(), reason=f"shared data absent at {SHARED}")
def test_reference_pair_mirrored_keeps_its_homology_map():
    # Fig. 9's handle-twist map onto a mirrored copy of the blocky double torus (faces flipped to keep the
    # normals outward): with B's loops unchanged, Ω_B flips sign and the loops' images keep their classes, so M
    # is the same and the answer is reversing.
    VA, FA = homap.read_mesh(SHARED / "double_torus_round_iso.obj")
    VB, FB = homap.read_mesh(SHARED / "double_torus_blocky.obj")
    face_b, bary = read_vtpm_arrays(SHARED / "double_torus_round_iso_on_blocky_handle_twist.vtpm", FB)
    r = homap.infer(VA, FA, VB, FB, vtpm=(face_b, bary))
    assert r.orientation == "preserving" and r.orientation_evidence["decided"]
    VM = VB * np.array([-1.0, 1.0, 1.0])
    FM = FB[:, [0, 2, 1]].copy()
    m = homap.infer(VA, FA, VM, FM, vtpm=(face_b, bary[:, [0, 2, 1]]), loops_a=r.basis_a, loops_b=r.basis_b)
    assert m.orientation == "reversing" and m.orientation_evidence["decided"]
    assert (m.intersection_form_b == -r.intersection_form_b).all()
    assert (m.homology_map == r.homology_map).all()
    check_constraint(m, -1)
