// Every failure mode of reading a surface, each with a small hand-made file in tests/data/: reading must
// throw InputError whose message names the file, the offending element and what is wrong.
#include <gtest/gtest.h>

#include <string>

#include "homap/error.h"
#include "homap/io.h"

using namespace homap;

namespace {

std::string data(const std::string& name) { return std::string(HOMAP_TEST_DATA) + "/" + name; }

/// Reads `name` with read_surface and returns the InputError message (fails the test if none is thrown).
std::string error_of(const std::string& name) {
  try {
    read_surface(data(name));
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << name << " was accepted";
  return "";
}

void expect_contains(const std::string& message, const std::string& part) {
  EXPECT_NE(message.find(part), std::string::npos) << "message: " << message << "\nexpected to contain: " << part;
}

}  // namespace

TEST(Validation, IndexOutOfRangeObjNamesLineAndVertex) {
  const std::string m = error_of("index_out_of_range.obj");
  expect_contains(m, "index_out_of_range.obj:9:");
  expect_contains(m, "face 3");
  expect_contains(m, "vertex 9");
}

TEST(Validation, IndexOutOfRangeOffNamesFace) {
  const std::string m = error_of("index_out_of_range.off");
  expect_contains(m, "index_out_of_range.off:10:");
  expect_contains(m, "face 3 refers to vertex 7");
}

TEST(Validation, DegenerateFace) {
  const std::string m = error_of("degenerate_face.obj");
  expect_contains(m, "face 3 is degenerate");
  expect_contains(m, "line 9");
}

TEST(Validation, NonManifoldEdge) {
  const std::string m = error_of("non_manifold_edge.obj");
  expect_contains(m, "edge (0, 1) is non-manifold");
  expect_contains(m, "3 faces");
}

TEST(Validation, NonManifoldVertex) {
  const std::string m = error_of("non_manifold_vertex.obj");
  expect_contains(m, "vertex 0 is non-manifold");
  expect_contains(m, "2 fans");
}

TEST(Validation, InconsistentOrientationNamesTheFace) {
  const std::string m = error_of("inconsistent_orientation.obj");
  expect_contains(m, "inconsistently oriented");
  expect_contains(m, "face 5 ");
}

TEST(Validation, NonOrientableProjectivePlane) {
  const std::string m = error_of("non_orientable.obj");
  expect_contains(m, "non-orientable");
  EXPECT_EQ(m.find("inconsistently oriented"), std::string::npos) << m;
}

TEST(Validation, BoundaryCountsLoops) {
  expect_contains(error_of("boundary_two_loops.obj"), "2 boundary loops");
  expect_contains(error_of("boundary_one_loop.obj"), "1 boundary loop,");
}

TEST(Validation, ComponentsAreCounted) {
  expect_contains(error_of("two_components.obj"), "2 connected components");
}

TEST(Validation, IsolatedVertex) {
  expect_contains(error_of("isolated_vertex.obj"), "vertex 4 is isolated");
}

TEST(Validation, NonFiniteCoordinateNamesVertexAndLine) {
  const std::string obj = error_of("non_finite.obj");
  expect_contains(obj, "non_finite.obj:4:");
  expect_contains(obj, "vertex 2 has a non-finite coordinate");
  const std::string off = error_of("non_finite.off");
  expect_contains(off, "non_finite.off:7:");
  expect_contains(off, "vertex 3 has a non-finite coordinate");
}

TEST(Validation, EmptyFiles) {
  for (const char* name : {"empty.obj", "empty.off", "empty.ply", "comments_only.obj"}) {
    const std::string m = error_of(name);
    expect_contains(m, name);
    expect_contains(m, "empty file");
  }
}

TEST(Validation, TruncatedFilesSayExpectedAndFound) {
  const std::string off = error_of("truncated.off");
  expect_contains(off, "truncated file: expected 4 faces, found 3");
  const std::string ply = error_of("truncated.ply");
  expect_contains(ply, "truncated file: expected 4 vertex elements, found 3");
}

TEST(Validation, MalformedTokenNamesLineAndToken) {
  const std::string m = error_of("malformed_token.obj");
  expect_contains(m, "malformed_token.obj:3:");
  expect_contains(m, "vertex 1");
  expect_contains(m, "'0x'");
}

TEST(Validation, UnknownExtensionAndMissingFile) {
  try {
    read_surface(data("tetra.stl"));
    FAIL();
  } catch (const InputError& e) {
    expect_contains(e.what(), "unknown mesh format '.stl'");
  }
  try {
    read_surface(data("does_not_exist.obj"));
    FAIL();
  } catch (const InputError& e) {
    expect_contains(e.what(), "cannot open");
    expect_contains(e.what(), "does_not_exist.obj");
  }
}
