"""Several outputs of one command are written together or not at all."""

import os

from conftest import expect, run


def infer(meshes, *extra):
    return ["infer", meshes / "A.obj", meshes / "A.obj", "--v2v", meshes / "id.v2v", "-q", *extra]


def test_report_into_a_missing_directory_writes_nothing(meshes, work):
    expect(infer(meshes, "-o", "r.json", "--report", "no/report.html"), work, 2, "directory 'no' does not exist",
           absent=["r.json"])


def test_full_disk_writes_nothing(meshes, work):
    # result.json (a few kB) fits under the 100 kB file-size limit, the report (~600 kB) does not.
    err = expect(infer(meshes, "-o", "r.json", "--report", "report.html"), work, 2, "report.html",
                 absent=["r.json", "report.html"], file_size=100_000)
    assert os.listdir(work) == [], os.listdir(work)
    assert "disk full" in err


def test_view_export_failure_leaves_no_report(meshes, work):
    code, err = run(infer(meshes, "-o", "r.json"), work)
    assert code == 0, err
    os.mkdir(work / "x.cycles_b.ply")
    expect(["view", "r.json", meshes / "A.obj", meshes / "A.obj", "-o", "v.html", "--export", "x"], work, 2,
           "x.cycles_b.ply: it is a directory", absent=["v.html", "x.cycles_a.obj"])


def test_example_out_on_an_existing_file(work):
    (work / "taken").write_text("mine")
    expect(["example", "--out", "taken"], work, 2, "--out taken: cannot create the folder")
    assert (work / "taken").read_text() == "mine"
