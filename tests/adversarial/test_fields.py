"""homap field, classes and shortest on hostile inputs: endless or huge field files, a full disk, junk values."""

import os

from conftest import expect, run


def result(meshes, work):
    code, err = run(["infer", meshes / "A.obj", meshes / "A.obj", "--v2v", meshes / "id.v2v", "-o", "r.json", "-q"],
                    work)
    assert code == 0, err
    return work / "r.json"


def field(meshes, r, *extra):
    return ["field", r, meshes / "A.obj", meshes / "A.obj", *extra]


def test_fifo_as_form_does_not_block(meshes, work):
    r = result(meshes, work)
    os.mkfifo(work / "form.txt")
    expect(field(meshes, r, "--form", "form.txt", "--out", "out"), work, 2, "form.txt: is a FIFO", timeout=30,
           absent=["out/field.json"])


def test_directory_as_direction_field(meshes, work):
    r = result(meshes, work)
    os.mkdir(work / "dir.txt")
    expect(field(meshes, r, "--direction-field", "dir.txt", "--v2v", meshes / "id.v2v", "--out", "out"), work, 2,
           "dir.txt: is a directory")


def test_full_disk_writes_no_field_file(meshes, work):
    r = result(meshes, work)
    # field.json is small, the PLY files are not: either all of them or none.
    err = expect(field(meshes, r, "--coefficients", "1 0", "--out", "out"), work, 2, "disk full",
                 file_size=20_000)
    assert not os.path.exists(work / "out"), err  # nor the directory the failed run created


def test_a_failed_run_keeps_an_existing_output_directory(meshes, work):
    r = result(meshes, work)
    (work / "out").mkdir()
    (work / "out" / "mine.txt").write_text("kept\n")
    expect(field(meshes, r, "--coefficients", "1 0", "--out", "out"), work, 2, "disk full", file_size=20_000)
    assert sorted(os.listdir(work / "out")) == ["mine.txt"]


def test_huge_and_junk_values(meshes, work):
    r = result(meshes, work)
    (work / "form.txt").write_text("0 1 1e999\n")
    expect(field(meshes, r, "--form", "form.txt", "--out", "out"), work, 2, "form.txt:1:")
    (work / "form.txt").write_text("0 99999999999 1\n")
    expect(field(meshes, r, "--form", "form.txt", "--out", "out"), work, 2, "are not two vertex indices")
    (work / "angles.txt").write_text("0x10\n")
    expect(field(meshes, r, "--direction-field", "angles.txt", "--v2v", meshes / "id.v2v", "--out", "out"), work, 2,
           "angles.txt:1:")
    expect(["classes", r, "--class", "1e400 0"], work, 2, "is not a finite number")
    expect(["classes", r, "--class", "99999999999 0"], work, 2, "is not an integer")
    expect(["shortest", meshes / "A.obj", "--result", r, "--class", "1 0", "--through", "99999999", "-o", "l.txt"],
           work, 2, "out of range", absent=["l.txt"])
