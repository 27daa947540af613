"""Bad option values fail at once, before the first stage: here A is a broken mesh, so a run that reads the
meshes before validating its options reports the mesh instead of the option."""

import pytest

from conftest import expect


@pytest.mark.parametrize("options, fragment", [
    (["--v2v", "id.v2v", "--root-a", "-1"], "--root-a: Value -1 not in range"),
    (["--v2v", "id.v2v", "--root-b", "-1"], "--root-b: Value -1 not in range"),
    (["--project", "--align-scale"], "--align-scale goes with --align-landmarks"),
    (["--v2v", "id.v2v", "--threads", "2000"], "--threads: Value 2000 not in range 0 to 1024"),
    (["--v2v", "id.v2v", "--time-limit", "nan"], "--time-limit: value nan is not a finite number"),
    (["--v2v", "id.v2v", "--time-limit", "inf"], "--time-limit: value inf is not a finite number"),
    (["--v2v", "id.v2v", "--smoothness", "0"], "--smoothness: value 0 is not a finite number in (0, 1e+06]"),
    (["--v2v", "id.v2v", "--smoothness", "nan"], "--smoothness: value nan is not a finite number"),
])
def test_infer_options(meshes, work, options, fragment):
    (work / "broken.obj").write_text("v 0 0 0\nf 1 2 x\n")
    (work / "id.v2v").write_text((meshes / "id.v2v").read_text())
    err = expect(["infer", "broken.obj", meshes / "A.obj", *options, "-o", "r.json"], work, 2, fragment)
    assert "broken.obj" not in err


@pytest.mark.parametrize("options, fragment", [
    (["--threads", "2000"], "--threads: Value 2000 not in range 0 to 1024"),
    (["--time-limit", "nan"], "--time-limit: value nan is not a finite number"),
    (["--runner-up-gap", "nan"], "--runner-up-gap: value nan is not a finite number"),
])
def test_solve_options(work, options, fragment):
    (work / "broken.json").write_text("{")
    err = expect(["solve", "broken.json", *options], work, 2, fragment)
    assert "invalid JSON" not in err
