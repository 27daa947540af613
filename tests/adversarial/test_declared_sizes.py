"""Tiny files that declare huge sizes: refused (exit 2, naming the file and the count) without allocating."""

import struct

import pytest

from conftest import expect

PLY_HEADER = ("ply\nformat {fmt} 1.0\nelement vertex {n}\nproperty float x\nproperty float y\nproperty float z\n"
              "element face 1\nproperty list uchar int vertex_indices\nend_header\n")


def npy(path, rows, cols, payload=64):
    header = "{'descr': '<f8', 'fortran_order': False, 'shape': (%d, %d), }" % (rows, cols)
    header += " " * (118 - len(header)) + "\n"
    path.write_bytes(b"\x93NUMPY\x01\x00" + struct.pack("<H", len(header)) + header.encode() + b"\0" * payload)


@pytest.mark.parametrize("name, text, fragment", [
    ("huge.ply", PLY_HEADER.format(fmt="ascii", n=999999999999) + "0 0 0\n",
     "huge.ply:3: element vertex 999999999999: more than 2^31 - 1"),
    ("ascii.ply", PLY_HEADER.format(fmt="ascii", n=2000000000) + "0 0 0\n",
     "expected 2000000000 vertex elements, found 1"),
    ("binary.ply", PLY_HEADER.format(fmt="binary_little_endian", n=2000000000) + "\0" * 12,
     "expected 2000000000 vertex elements, found 1"),
    ("empty_element.ply", "ply\nformat binary_little_endian 1.0\nelement nothing 999999999999\n"
     "element vertex 1\nproperty float x\nproperty float y\nproperty float z\nend_header\n",
     "expected 1 vertex elements, found 0"),
    ("huge.off", "OFF\n999999999 999999999 0\n0 0 0\n", "huge.off:3: truncated file: expected 999999999 vertices"),
])
def test_mesh_counts(work, name, text, fragment):
    (work / name).write_bytes(text.encode("latin-1"))
    expect(["basis", name], work, 2, fragment)


def test_npy_shape(meshes, work):
    npy(work / "C.npy", 50000, 50000)
    expect(["infer", meshes / "A.obj", meshes / "A.obj", "--fmap", "C.npy", "--fmap-eigen", 5, "-o", "r.json"], work,
           2, "C.npy: .npy header declares 50000 x 50000 values of 8 bytes, but the file holds only 64 bytes",
           absent=["r.json"])


def test_npy_extent_beyond_int(meshes, work):
    npy(work / "C.npy", 10**30, 1)
    expect(["infer", meshes / "A.obj", meshes / "A.obj", "--fmap", "C.npy", "--fmap-eigen", 5, "-o", "r.json"], work,
           2, "C.npy: .npy shape")


def test_soft_map_dimensions(meshes, work):
    (work / "W.mtx").write_text("%%MatrixMarket matrix coordinate real general\n999999999 999999999 3\n"
                                "1 1 1\n2 2 1\n3 3 1\n")
    expect(["infer", meshes / "A.obj", meshes / "A.obj", "--softmap", "W.mtx", "-o", "r.json"], work, 2,
           "W.mtx:2: matrix is 999999999 x 999999999, but a soft map must be |V_B| x |V_A| = 384 x 384")


def test_solve_matrix_rows(work):
    # 100000 empty rows: the reader must not allocate 100000 x 100000 before looking at them.
    rows = ",".join(["[]"] * 100000)
    (work / "i.json").write_text('{"gram": [%s], "target": [], "omega_a": [], "omega_b": []}' % rows)
    expect(["solve", "i.json"], work, 2, 'i.json: "gram" row 0 must be a list of 100000 numbers')
