#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>

#include "homap/error.h"
#include "homap/io.h"
#include "test_files.h"
#include "test_meshes.h"

using namespace homap;
namespace fs = std::filesystem;

namespace {

std::string data(const std::string& name) { return std::string(HOMAP_TEST_DATA) + "/" + name; }

using test::TempDir;
using test::write_bytes;

const MatrixX3i tetra_faces = (MatrixX3i(4, 3) << 0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3).finished();
const MatrixX3d tetra_vertices = (MatrixX3d(4, 3) << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1).finished();

template <class T>
void put(std::string& out, T value, bool big_endian) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  if (big_endian) std::reverse(bytes, bytes + sizeof(T));
  out.append(bytes, sizeof(T));
}

}  // namespace

TEST(ReadMesh, ObjSyntaxVariantsAndNegativeIndices) {
  const MeshArrays m = read_mesh_arrays(data("tetra_syntax.obj"));
  EXPECT_EQ(m.V, tetra_vertices);
  EXPECT_EQ(m.F, tetra_faces);
  EXPECT_EQ(read_surface(data("tetra_syntax.obj")).genus(), 0);
}

TEST(ReadMesh, OffWithColoursAndComments) {
  const MeshArrays m = read_mesh_arrays(data("tetra_colors.off"));
  EXPECT_EQ(m.V, tetra_vertices);
  EXPECT_EQ(m.F, tetra_faces);
}

TEST(ReadMesh, AsciiPlyWithExtraPropertiesAndElements) {
  const MeshArrays m = read_mesh_arrays(data("tetra_extra.ply"));
  EXPECT_EQ(m.V, tetra_vertices);
  EXPECT_EQ(m.F, tetra_faces);
}

TEST(ReadMesh, ObjFacesMayPrecedeVertices) {
  TempDir dir;
  const std::string path = dir.file("late.obj");
  write_bytes(path, "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n");
  const MeshArrays m = read_mesh_arrays(path);
  EXPECT_EQ(m.F, tetra_faces);
}

TEST(ReadMesh, ObjCrlfTabsAndIndentation) {
  // Windows line ends, tabs between tokens, statements indented (the arrays are sized by a pre-pass that only
  // looks at line starts: it must not miscount these), and an error line number counted across CRLF lines.
  TempDir dir;
  const std::string path = dir.file("crlf.obj");
  write_bytes(path, "# tetra\r\nv\t0 0 0\r\n  v 1\t0 0\r\nv 0 1 0\r\n\tv 0 0 1\r\n\r\nf 1/1/1\t3/1/1 2/1/1\r\n"
                    "  f 1//1 2//1 4//1\r\n\tf -4 -1 -2\r\nf 2 3 4");
  const MeshArrays m = read_mesh_arrays(path);
  EXPECT_EQ(m.V, tetra_vertices);
  EXPECT_EQ(m.F, tetra_faces);
  EXPECT_EQ(m.face_line, (std::vector<int>{7, 8, 9, 10}));
  write_bytes(path, "v 0 0 0\r\nv 1 0 0\r\nv 0 x 0\r\n");
  try {
    read_mesh_arrays(path);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("crlf.obj:3: vertex 2: coordinate 'x' is not a number"), std::string::npos)
        << e.what();
  }
}

TEST(ReadMesh, LargeObjRoundTripsThroughTheWholeFileRead) {
  // Far beyond one read buffer; quads and triangles mixed, so the triangle count exceeds the face lines.
  TempDir dir;
  const std::string path = dir.file("grid.obj");
  const int n = 300;  // n x n vertex grid on a torus: 90,000 vertices, 90,000 quads
  std::string text;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double u = 2 * M_PI * i / n, v = 2 * M_PI * j / n;
      text += "v " + std::to_string((3 + std::cos(v)) * std::cos(u)) + " " +
              std::to_string((3 + std::cos(v)) * std::sin(u)) + " " + std::to_string(std::sin(v)) + "\n";
    }
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const int a = i * n + j + 1, b = ((i + 1) % n) * n + j + 1, c = ((i + 1) % n) * n + (j + 1) % n + 1,
                d = i * n + (j + 1) % n + 1;
      text += (i + j) % 2 ? "f " + std::to_string(a) + " " + std::to_string(b) + " " + std::to_string(c) + " " +
                                std::to_string(d) + "\n"
                          : "f " + std::to_string(a) + " " + std::to_string(b) + " " + std::to_string(c) + "\nf " +
                                std::to_string(a) + " " + std::to_string(c) + " " + std::to_string(d) + "\n";
    }
  write_bytes(path, text);
  ASSERT_GT(fs::file_size(path), size_t(1) << 20);
  const Surface s = read_surface(path);
  EXPECT_EQ(s.num_vertices(), n * n);
  EXPECT_EQ(s.num_faces(), 2 * n * n);
  EXPECT_EQ(s.genus(), 1);
  EXPECT_NEAR(s.V()(n + 1, 2), std::sin(2 * M_PI / n), 1e-6);
}

TEST(ReadMesh, PolygonsAreFanTriangulatedWithoutRenumbering) {
  TempDir dir;
  const std::string path = dir.file("cube.obj");
  // Unit cube as 6 outward quads; vertex (x,y,z) has index 4x+2y+z (1-based in the file).
  std::string text;
  for (int i = 0; i < 8; ++i) text += "v " + std::to_string(i >> 2) + " " + std::to_string((i >> 1) & 1) + " " +
                                      std::to_string(i & 1) + "\n";
  const int quads[6][4] = {{0, 1, 3, 2}, {4, 6, 7, 5}, {0, 4, 5, 1}, {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 5, 7, 3}};
  for (const auto& q : quads)
    text += "f " + std::to_string(q[0] + 1) + " " + std::to_string(q[1] + 1) + " " + std::to_string(q[2] + 1) + " " +
            std::to_string(q[3] + 1) + "\n";
  write_bytes(path, text);
  const MeshArrays m = read_mesh_arrays(path);
  ASSERT_EQ(m.F.rows(), 12);
  for (int f = 0; f < 6; ++f) {
    EXPECT_EQ(m.F.row(2 * f), Eigen::RowVector3i(quads[f][0], quads[f][1], quads[f][2]));
    EXPECT_EQ(m.F.row(2 * f + 1), Eigen::RowVector3i(quads[f][0], quads[f][2], quads[f][3]));
  }
  for (int i = 0; i < 8; ++i) EXPECT_EQ(m.V.row(i), Eigen::RowVector3d(i >> 2, (i >> 1) & 1, i & 1));
  const Surface s = read_surface(path);
  EXPECT_EQ(s.genus(), 0);
  EXPECT_EQ(m.face_line.size(), 12u);
  EXPECT_EQ(m.face_line[11], 14);
}

TEST(ReadMesh, BinaryPlyAnyTypesBothEndiannesses) {
  for (const bool big : {false, true}) {
    TempDir dir;
    const std::string path = dir.file("tetra.ply");
    std::string bytes = std::string("ply\nformat ") + (big ? "binary_big_endian" : "binary_little_endian") +
                        " 1.0\nelement vertex 4\nproperty uchar red\nproperty float x\nproperty double y\n"
                        "property list ushort short junk\nproperty int16 z\nelement face 4\n"
                        "property list uint8 uint32 vertex_indices\nproperty float quality\nend_header\n";
    for (int v = 0; v < 4; ++v) {
      put<uint8_t>(bytes, 200, big);
      put<float>(bytes, float(tetra_vertices(v, 0)), big);
      put<double>(bytes, tetra_vertices(v, 1), big);
      put<uint16_t>(bytes, uint16_t(v), big);  // a list of v shorts to skip
      for (int k = 0; k < v; ++k) put<int16_t>(bytes, -7, big);
      put<int16_t>(bytes, int16_t(tetra_vertices(v, 2)), big);
    }
    for (int f = 0; f < 4; ++f) {
      put<uint8_t>(bytes, 3, big);
      for (int k = 0; k < 3; ++k) put<uint32_t>(bytes, uint32_t(tetra_faces(f, k)), big);
      put<float>(bytes, 0.5f, big);
    }
    write_bytes(path, bytes);
    const MeshArrays m = read_mesh_arrays(path);
    EXPECT_EQ(m.V, tetra_vertices) << (big ? "big" : "little");
    EXPECT_EQ(m.F, tetra_faces);
    EXPECT_TRUE(m.face_line.empty());
    // Cut in the middle of the faces: the error says how many faces were complete.
    write_bytes(path, bytes.substr(0, bytes.size() - 20));
    try {
      read_mesh_arrays(path);
      FAIL() << "truncated binary PLY accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("truncated file: expected 4 face elements, found 2"), std::string::npos)
          << e.what();
    }
  }
}

TEST(ReadMesh, BinaryPlyBadIndexNamesFace) {
  TempDir dir;
  const std::string path = dir.file("bad.ply");
  std::string bytes =
      "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
  for (int i = 0; i < 9; ++i) put<float>(bytes, float(i), false);
  put<uint8_t>(bytes, 3, false);
  for (int i : {0, 1, 5}) put<int32_t>(bytes, i, false);
  write_bytes(path, bytes);
  try {
    read_mesh_arrays(path);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("face 0 refers to vertex 5, out of range [0, 3)"), std::string::npos)
        << e.what();
  }
}

TEST(ReadMesh, MalformedInputsNameTheLine) {
  TempDir dir;
  const std::map<std::string, std::pair<std::string, std::string>> cases = {
      {"a.obj", {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 x\n", "a.obj:4: face 0: 'x' is not a vertex index"}},
      {"b.obj", {"v 0 0 0\nv 1 0 0\nf 1 2\n", "b.obj:3: face 0 has 2 vertices"}},
      {"c.obj", {"v 0 0\n", "c.obj:1: vertex 0: expected 3 coordinates, found 2"}},
      {"d.obj", {"v 0 0 0\nf -2 1 1\n", "d.obj:2: face 0: relative vertex index -2"}},
      {"e.obj", {"v 0 0 0\nf 0 1 1\n", "e.obj:2: face 0: vertex index 0"}},
      {"f.off", {"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1\n", "f.off:6: face 0: expected 3 vertex indices, found 2"}},
      {"g.off", {"OFX\n", "g.off:1: expected the OFF header keyword"}},
      {"h.off", {"OFF\n3 1 0\n0 0 0\n1 0 0\n", "h.off:4: truncated file: expected 3 vertices, found 2"}},
      {"i.ply", {"ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n", "i.ply:4: truncated header"}},
      {"j.ply", {"ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nend_header\n0 0\n",
                 "j.ply:3: the vertex element lacks an x, y or z property"}},
      {"k.ply", {"ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\n"
                 "end_header\n0 zero 0\n",
                 "k.ply:8: vertex 0: y 'zero' is not a number"}},
      {"l.ply", {"ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\n"
                 "end_header\n0 0\n",
                 "k.ply:8: vertex 0: missing value for z"}},
  };
  for (const auto& [name, content] : cases) {
    const std::string path = dir.file(name);
    write_bytes(path, content.first);
    try {
      read_mesh_arrays(path);
      ADD_FAILURE() << name << " accepted";
    } catch (const InputError& e) {
      std::string expected = content.second;
      if (name == "l.ply") expected.replace(0, 1, "l");
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what() << "\nexpected: " << expected;
    }
  }
}

TEST(ReadMesh, OffHeaderVariants) {
  TempDir dir;
  const std::string body = "3 1 0\n0 0 0 9 9 9\n1 0 0 9 9 9\n0 1 0 9 9 9\n3 0 1 2\n";  // extra columns ignored
  for (const std::string keyword : {"OFF", "COFF", "NOFF", "CNOFF", "STOFF", "STCOFF", "STCNOFF"}) {
    write_bytes(dir.file("v.off"), keyword + "\n" + body);
    EXPECT_EQ(read_mesh_arrays(dir.file("v.off")).V.rows(), 3) << keyword;
  }
  for (const std::string keyword : {"4OFF", "NCOFF", "OFFX", "STSTOFF", "nOFF"}) {
    write_bytes(dir.file("v.off"), keyword + "\n" + body);
    try {
      read_mesh_arrays(dir.file("v.off"));
      ADD_FAILURE() << keyword << " accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("v.off:1: unsupported OFF variant '" + keyword + "'"), std::string::npos)
          << e.what();
    }
  }
}

// Surface names a bad triangle by index; read_surface adds the file line it came from (comments and vertex lines
// in between, so the two differ).
TEST(ReadMesh, SurfaceErrorsNameTheFaceLine) {
  TempDir dir;
  write_bytes(dir.file("r.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n# the faces\nf 1 2 3\n\nf 1 1 4\n");
  try {
    read_surface(dir.file("r.obj"));
    FAIL() << "a repeated vertex accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("face 1 is degenerate"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("[face 1 is on line 8]"), std::string::npos) << e.what();
  }
}

TEST(WriteMesh, RoundTripsExactlyInEveryFormat) {
  TempDir dir;
  const Surface torus = test::grid_torus(9, 7);
  MatrixX3d V = torus.V();
  V(0, 0) = 1.0 / 3.0;  // values without a short decimal form
  V(1, 1) = -1e-300;
  V(2, 2) += 0.0123456789012345678;
  for (const std::string name : {"t.obj", "t.off", "t.ply", "t_ascii.ply"}) {
    const std::string path = dir.file(name);
    write_mesh(path, V, torus.F(), name != "t_ascii.ply");
    const MeshArrays m = read_mesh_arrays(path);
    EXPECT_EQ(m.V, V) << name;
    EXPECT_EQ(m.F, torus.F()) << name;
    EXPECT_EQ(read_surface(path).genus(), 1) << name;
  }
  EXPECT_EQ(dir.entries(), 4u);  // no temporaries left behind
}

TEST(WriteMesh, AtomicWriteLeavesTargetUntouchedOnFailure) {
  TempDir dir;
  const std::string path = dir.file("out.obj");
  write_bytes(path, "old");
  EXPECT_THROW(write_atomically(path, [](std::ostream& os) {
                 os << "partial";
                 throw InputError("boom");
               }),
               InputError);
  std::ifstream in(path);
  std::string content((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(content, "old");
  EXPECT_EQ(dir.entries(), 1u);
  EXPECT_THROW(write_mesh(dir.file("no/such/dir/x.obj"), tetra_vertices, tetra_faces), InputError);
  EXPECT_THROW(write_mesh(dir.file("x.stl"), tetra_vertices, tetra_faces), InputError);
}

TEST(ReadLoops, ParsesCommentsAndClosingVertex) {
  TempDir dir;
  const std::string path = dir.file("loops.txt");
  write_bytes(path, "# two loops\n1 2 3 1\n\n4 5 6 7  # trailing comment\n");
  const auto loops = read_vertex_loops(path);
  ASSERT_EQ(loops.size(), 2u);
  EXPECT_EQ(loops[0], (std::vector<Index>{1, 2, 3}));
  EXPECT_EQ(loops[1], (std::vector<Index>{4, 5, 6, 7}));
  write_bytes(path, "1 2 3\n4 -5 6\n");
  try {
    read_vertex_loops(path);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("loops.txt:2: loop 1: vertex index -5"), std::string::npos) << e.what();
  }
  write_bytes(path, "1 2 a\n");
  EXPECT_THROW(read_vertex_loops(path), InputError);
  write_bytes(path, "# nothing\n");
  EXPECT_THROW(read_vertex_loops(path), InputError);
  write_bytes(path, "3 3\n");
  EXPECT_THROW(read_vertex_loops(path), InputError);
}

// Vertex counts of ../shared/data/README.md.
TEST(ReferenceMeshes, LoadWithDocumentedVertexCounts) {
  const std::map<std::string, std::pair<Index, int>> meshes = {
      {"double_torus_round_iso.obj", {8825, 2}}, {"double_torus_blocky.obj", {3710, 2}},
      {"bob_tri.obj", {5344, 1}},                {"donut.obj", {1271, 1}},
      {"pretzel.obj", {1780, 3}},                {"three_hole_smooth.obj", {4348, 3}},
      {"pyramid_frame.obj", {5626, 4}},          {"eiffel_tower.obj", {8043, 4}},
      {"shrec07_108.off", {10500, 3}},           {"shrec07_105.off", {9261, 3}},
      {"komainu_a_25k.obj", {25393, 2}},         {"komainu_b_31k.obj", {31165, 2}}};
  for (const auto& [name, expected] : meshes) {
    HOMAP_REQUIRE_SHARED(path, "reference/" + name);
    const Surface s = read_surface(path);
    EXPECT_EQ(s.num_vertices(), expected.first) << name;
    EXPECT_EQ(s.genus(), expected.second) << name;
  }
}

TEST(ReferenceMeshes, PyramidFrameQuadsKeepFileVertexOrder) {
  HOMAP_REQUIRE_SHARED(path, "reference/pyramid_frame.obj");
  const MeshArrays m = read_mesh_arrays(path);
  // The file's first face line is "f 1//1 5//1 6//1 2//1": triangles (0,4,5) and (0,5,1).
  EXPECT_EQ(m.F.row(0), Eigen::RowVector3i(0, 4, 5));
  EXPECT_EQ(m.F.row(1), Eigen::RowVector3i(0, 5, 1));
  // Its first vertex line gives vertex 0.
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line) && line.rfind("v ", 0) != 0) {
  }
  std::istringstream first(line.substr(2));
  Eigen::RowVector3d p;
  first >> p(0) >> p(1) >> p(2);
  EXPECT_EQ(m.V.row(0), p);
}
