// Field files: 1-forms in both layouts, per-face rows, PLY with per-face vectors; errors name file and line.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "homap/error.h"
#include "homap/fields.h"
#include "test_meshes.h"

namespace homap {
namespace {

namespace fs = std::filesystem;

class FieldFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("homap-fields-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) const {
    const std::string path = (dir_ / name).string();
    std::ofstream(path) << text;
    return path;
  }
  std::string error_of(const std::function<void()>& f) const {
    try {
      f();
    } catch (const InputError& e) {
      return e.what();
    }
    return "(no error)";
  }
  fs::path dir_;
};

TEST_F(FieldFiles, EdgeFormRoundTripsInBothLayouts) {
  const Surface s = test::grid_torus(8, 6);
  Eigen::VectorXd form(s.num_edges());
  for (Index e = 0; e < s.num_edges(); ++e) form[e] = 0.1 * e - 3.3;
  const std::string pairs = (dir_ / "form.txt").string();
  write_edge_form(pairs, s, form);
  EXPECT_EQ(read_edge_form(pairs, s), form);
  std::string column;
  for (Index e = 0; e < s.num_edges(); ++e) column += std::to_string(form[e]) + "\n";
  EXPECT_LT((read_edge_form(write("column.txt", column), s) - form).cwiseAbs().maxCoeff(), 1e-5);
  // `j i value` is the value on the edge from j to i: the sign flips.
  std::string reversed;
  for (Index e = 0; e < s.num_edges(); ++e)
    reversed += std::to_string(s.E()(e, 1)) + " " + std::to_string(s.E()(e, 0)) + " " + std::to_string(-form[e]) + "\n";
  EXPECT_LT((read_edge_form(write("reversed.txt", reversed), s) - form).cwiseAbs().maxCoeff(), 1e-5);
}

TEST_F(FieldFiles, EdgeFormErrorsNameTheLine) {
  const Surface s = test::grid_torus(8, 6);
  EXPECT_NE(error_of([&] { read_edge_form(write("a.txt", "# c\n0 1 2\n0 1 3\n"), s); }).find("a.txt:3: edge 0-1 was "
                                                                                              "already given on line 2"),
            std::string::npos);
  EXPECT_NE(error_of([&] { read_edge_form(write("b.txt", "0 3 1\n"), s); }).find("b.txt:1: vertices 0 and 3 are not "
                                                                                "joined"),
            std::string::npos);
  EXPECT_NE(error_of([&] { read_edge_form(write("c.txt", "1\n2\n"), s); }).find("2 values, but grid_torus has"),
            std::string::npos);
  EXPECT_NE(error_of([&] { read_edge_form(write("d.txt", "1 2\n"), s); }).find("d.txt:1: expected one value"),
            std::string::npos);
  EXPECT_NE(error_of([&] { read_edge_form(write("e.txt", "0 1 inf\n"), s); }).find("e.txt:1: 'inf' is not finite"),
            std::string::npos);
  EXPECT_NE(error_of([&] { read_edge_form(write("f.txt", "# only\n"), s); }).find("empty file"), std::string::npos);
  EXPECT_NE(error_of([&] { read_edge_form((dir_ / "missing.txt").string(), s); }).find("missing.txt"),
            std::string::npos);
}

TEST_F(FieldFiles, FaceRowsAndPly) {
  const Surface s = test::grid_torus(8, 6);
  const MatrixX3d vectors = face_vectors_of_angles(s, Eigen::VectorXd::LinSpaced(s.num_faces(), 0, 3));
  const std::string rows = (dir_ / "v.txt").string();
  write_face_rows(rows, vectors, "two\nlines");
  const FaceFieldFile back = read_face_field(rows, s);
  EXPECT_EQ(back.columns, 3);
  EXPECT_EQ(back.values, Eigen::MatrixXd(vectors));
  EXPECT_NE(error_of([&] { read_face_field(write("g.txt", "1 2\n"), s); }).find("g.txt:1: expected one angle or three"),
            std::string::npos);
  EXPECT_NE(error_of([&] { read_face_field(write("h.txt", "1\n2\n"), s); }).find("2 rows, but grid_torus has 96 faces"),
            std::string::npos);
  const std::string ply = (dir_ / "f.ply").string();
  Eigen::VectorXi index = Eigen::VectorXi::Zero(s.num_vertices());
  index[3] = -1;
  write_face_field_ply(ply, s, vectors, index);
  std::ifstream in(ply);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("element face 96\nproperty list uchar int vertex_indices\nproperty double vx"), std::string::npos);
  EXPECT_NE(text.find("property int index"), std::string::npos);
}

TEST(NearestCorners, PicksTheClosestCorner) {
  const Surface s = test::grid_torus(8, 6);
  const std::vector<Index> image =
      nearest_corners(s, {0, 0, -1}, {Eigen::Vector2d(0.1, 0.1), Eigen::Vector2d(0.8, 0.1), Eigen::Vector2d(0, 0)});
  EXPECT_EQ(image[0], s.F()(0, 0));
  EXPECT_EQ(image[1], s.F()(0, 1));
  EXPECT_EQ(image[2], -1);
  EXPECT_THROW(nearest_corners(s, {1000}, {Eigen::Vector2d(0, 0)}), InputError);
}

}  // namespace
}  // namespace homap
