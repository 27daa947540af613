"""Adversarial corpus: hostile inputs to the homap CLI, one file per class, each case a small input (generated
on the fly, also where it declares huge sizes) with its expected exit code and message fragment.

Every run is confined (2 GiB address space, 60 s), so a defect shows up as a failed case, not as a machine
out of memory; no case writes outside its temporary directory. Run by ctest (tests/CMakeLists.txt) with
HOMAP_CLI set to the binary."""

import os
import resource
import signal
import subprocess

import pytest

HOMAP = os.environ.get("HOMAP_CLI", "")
MEMORY = 2 << 30
TIMEOUT = 60


def _confine(file_size=None):
    def limits():
        resource.setrlimit(resource.RLIMIT_AS, (MEMORY, MEMORY))
        if file_size is not None:  # a "full disk": writes beyond it fail with EFBIG instead of killing
            resource.setrlimit(resource.RLIMIT_FSIZE, (file_size, file_size))
            signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
    return limits


def run(args, cwd, file_size=None, timeout=TIMEOUT):
    """Runs homap with `args` (a list) in `cwd`; returns (exit code, stderr)."""
    if not HOMAP:
        pytest.skip("HOMAP_CLI is not set (run through ctest)")
    p = subprocess.run([HOMAP, *map(str, args)], cwd=cwd, capture_output=True, text=True, timeout=timeout,
                       preexec_fn=_confine(file_size))
    return p.returncode, p.stderr


def expect(args, cwd, code, fragment, absent=(), **kw):
    """Runs and checks the exit code, that stderr contains `fragment`, and that no path of `absent` exists."""
    got, err = run(args, cwd, **kw)
    assert got == code, f"exit {got}, expected {code}: {err}"
    assert fragment in err, f"expected {fragment!r} in: {err}"
    for path in absent:
        assert not os.path.lexists(os.path.join(cwd, path)), f"{path} was written: {err}"
    return err


@pytest.fixture(scope="session")
def meshes(tmp_path_factory):
    """A genus-1 surface A (384 vertices), B (512 vertices) and the identity v2v map A -> A."""
    d = tmp_path_factory.mktemp("meshes")
    for name, n in (("A.obj", 400), ("B.obj", 500)):
        code, err = run(["generate", "--genus", 1, "--resolution", n, "-o", d / name], d)
        assert code == 0, err
    with open(d / "A.obj") as f:
        n = sum(line.startswith("v ") for line in f)
    (d / "id.v2v").write_text("".join(f"{i}\n" for i in range(n)))
    return d


@pytest.fixture
def work(tmp_path):
    return tmp_path


def read_obj(path):
    V, F = [], []
    for line in open(path):
        t = line.split()
        if t and t[0] == "v":
            V.append([float(x) for x in t[1:4]])
        elif t and t[0] == "f":
            F.append([int(x) - 1 for x in t[1:4]])
    return V, F


def write_obj(path, V, F):
    with open(path, "w") as f:
        f.writelines(f"v {x!r} {y!r} {z!r}\n" for x, y, z in V)
        f.writelines(f"f {a + 1} {b + 1} {c + 1}\n" for a, b, c in F)
