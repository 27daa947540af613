"""-o pointing at things that are not plain files: never replace a symlink, FIFO or device, never an input."""

import json
import os
import stat
import subprocess
import threading
import time

from conftest import HOMAP, expect, run


def test_symlink_is_followed_and_kept(meshes, work):
    (work / "real.json").write_text("old")
    os.symlink("real.json", work / "link.json")
    code, err = run(["basis", meshes / "A.obj", "-o", "link.json", "-q"], work)
    assert code == 0, err
    assert os.path.islink(work / "link.json"), "the symbolic link was replaced by a file"
    assert json.loads((work / "real.json").read_text())["genus"] == 1
    assert sorted(os.listdir(work)) == ["link.json", "real.json"]


def test_dangling_symlink_creates_its_target(meshes, work):
    os.mkdir(work / "sub")
    os.symlink("sub/new.json", work / "link.json")
    code, err = run(["basis", meshes / "A.obj", "-o", "link.json", "-q"], work)
    assert code == 0, err
    assert os.path.islink(work / "link.json") and (work / "sub" / "new.json").is_file()


def test_fifo_is_written_in_place(meshes, work):
    os.mkfifo(work / "pipe")
    received = []
    reader = threading.Thread(target=lambda: received.append(open(work / "pipe").read()))
    reader.start()
    code, err = run(["basis", meshes / "A.obj", "-o", "pipe", "-q"], work)
    if code != 0:  # unblock the reader
        with open(work / "pipe", "w"):
            pass
    reader.join(10)
    assert code == 0, err
    assert stat.S_ISFIFO(os.lstat(work / "pipe").st_mode), "the FIFO was replaced by a file"
    assert json.loads(received[0])["genus"] == 1


def test_proc_fd_link_is_a_stream(meshes, work):
    # /dev/stdout is such a link; /proc/self/fd/1 itself is safe to test even against a broken build.
    p = subprocess.run([HOMAP, "basis", meshes / "A.obj", "-o", "/proc/self/fd/1", "-q"], cwd=work,
                       capture_output=True, text=True, timeout=60)
    assert p.returncode == 0, p.stderr
    assert '"genus": 1' in p.stdout


def test_directory_is_refused(meshes, work):
    os.mkdir(work / "out.json")
    expect(["basis", meshes / "A.obj", "-o", "out.json"], work, 2, "out.json: it is a directory")


def test_missing_directory_fails_before_the_work(meshes, work):
    expect(["infer", meshes / "A.obj", meshes / "A.obj", "--v2v", meshes / "id.v2v", "-o", "no/r.json"], work, 2,
           "directory 'no' does not exist")


def test_output_that_is_an_input_is_refused(meshes, work):
    (work / "copy.v2v").write_text((meshes / "id.v2v").read_text())
    before = (work / "copy.v2v").read_text()
    expect(["infer", meshes / "A.obj", meshes / "A.obj", "--v2v", "copy.v2v", "-o", "copy.v2v"], work, 2,
           "is the input file copy.v2v")
    assert (work / "copy.v2v").read_text() == before


def test_sigterm_removes_the_temporaries(meshes, work):
    # The report goes to a FIFO without a reader, so homap blocks with result.json's temporary written.
    os.mkfifo(work / "report.html")
    p = subprocess.Popen([HOMAP, "infer", meshes / "A.obj", meshes / "A.obj", "--v2v", meshes / "id.v2v",
                          "-o", "r.json", "--report", "report.html", "-q"], cwd=work,
                         stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    deadline = time.time() + 60
    while not any(n.startswith("r.json.tmp-") for n in os.listdir(work)) and p.poll() is None:
        assert time.time() < deadline, "no temporary appeared"
        time.sleep(0.05)
    assert p.poll() is None, f"homap did not wait for the FIFO: {p.stderr.read().decode()}"
    p.terminate()
    p.wait(30)
    assert sorted(os.listdir(work)) == ["report.html"], os.listdir(work)
    assert stat.S_ISFIFO(os.lstat(work / "report.html").st_mode)
