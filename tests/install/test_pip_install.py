"""ctest pip_install: `pip install --no-build-isolation .` into a fresh venv (with the system site packages, for
Debian's numpy), then `import homap` from an unrelated folder and one small call. HOMAP_CMAKE_BUILD_DIR (the
ctest build) is reused, so the test checks the packaging, not a second compile."""
import importlib.util
import os
import pathlib
import subprocess
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]


def test_pip_install_into_a_venv_then_import_from_elsewhere(tmp_path):
    for module in ("pip", "venv", "ensurepip", "setuptools", "wheel"):
        if importlib.util.find_spec(module) is None:
            pytest.skip(f"python3 module {module} missing (Debian: python3-pip python3-venv python3-setuptools "
                        f"python3-wheel)")
    if "HOMAP_CMAKE_BUILD_DIR" not in os.environ:
        pytest.skip("HOMAP_CMAKE_BUILD_DIR not set (ctest sets it)")
    venv = tmp_path / "venv"
    subprocess.run([sys.executable, "-m", "venv", "--system-site-packages", str(venv)], check=True)
    python = venv / "bin" / "python"
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    install = subprocess.run([str(python), "-m", "pip", "install", "--no-build-isolation", "--no-index",
                              "--disable-pip-version-check", str(ROOT)],
                             env=env, capture_output=True, text=True)
    assert install.returncode == 0, install.stdout + install.stderr

    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    script = (
        "import pathlib, sys, homap\n"
        "print(pathlib.Path(homap.__file__).resolve())\n"
        "V, F = homap.generate(2, vertices=1500)\n"
        "loops, omega = homap.homology_basis(V, F)\n"
        "print(len(loops), round(abs(float(__import__('numpy').linalg.det(omega)))))\n")
    run = subprocess.run([str(python), "-c", script], cwd=elsewhere, env=env, capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    location, counts = run.stdout.splitlines()
    assert pathlib.Path(location).is_relative_to(venv.resolve()), location  # the installed copy, not the tree's
    assert counts == "4 1"
