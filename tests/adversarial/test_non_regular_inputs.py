"""Inputs that are not regular files (endless devices, directories, FIFOs): refused before reading."""

import os

from conftest import expect


def test_dev_zero_as_mesh(work):
    os.symlink("/dev/zero", work / "zero.obj")
    expect(["basis", "zero.obj"], work, 2, "zero.obj: is a character device")


def test_fifo_as_map_does_not_block(meshes, work):
    os.mkfifo(work / "map.v2v")
    expect(["infer", meshes / "A.obj", meshes / "A.obj", "--v2v", "map.v2v", "-o", "r.json"], work, 2,
           "map.v2v: is a FIFO", timeout=30)


def test_directory_as_solve_instance(work):
    os.mkdir(work / "inst")
    expect(["solve", "inst"], work, 2, "inst: is a directory")


def test_dev_zero_as_loops(meshes, work):
    os.symlink("/dev/zero", work / "loops.txt")
    expect(["basis", meshes / "A.obj", "--loops", "loops.txt"], work, 2, "loops.txt: is a character device")
