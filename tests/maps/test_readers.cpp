// Readers and validation of every input-map kind, on grid_torus(3, 3) (vertex (i, j) = 3i + j) and the
// hand-made files in tests/data/maps.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "homap/error.h"
#include "homap/maps.h"
#include "test_files.h"
#include "test_meshes.h"

namespace homap {
namespace {

const std::string kData = std::string(HOMAP_TEST_DATA) + "/maps/";

Surface small() { return test::grid_torus(3, 3); }

// Runs f and checks that it throws InputError whose message contains every fragment.
template <class F>
void expect_input_error(F f, std::initializer_list<std::string> fragments) {
  try {
    f();
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    const std::string message = e.what();
    for (const std::string& fragment : fragments)
      EXPECT_NE(message.find(fragment), std::string::npos) << "'" << fragment << "' not in: " << message;
  }
}

TEST(Points, VertexPointIsTheVertex) {
  const Surface s = test::grid_torus(5, 4);
  for (Index v = 0; v < s.num_vertices(); ++v) EXPECT_LT((point_position(s, vertex_point(s, v)) - s.position(v)).norm(), 1e-15);
  expect_input_error([&] { vertex_point(s, 20); }, {"vertex 20"});
}

TEST(Points, ClampBarycentric) {
  double u = 0.25, v = 0.5;
  EXPECT_EQ(clamp_barycentric(u, v), std::optional<bool>(false));
  EXPECT_EQ(u, 0.25);
  u = -5e-4, v = 0.5;
  EXPECT_EQ(clamp_barycentric(u, v), std::optional<bool>(true));
  EXPECT_EQ(u, 0.0);
  EXPECT_DOUBLE_EQ(v, 0.5 / 1.0005);  // (0.5005, 0, 0.5) renormalized
  u = 0.6, v = 0.4008;  // w0 = -8e-4
  EXPECT_EQ(clamp_barycentric(u, v), std::optional<bool>(true));
  EXPECT_NEAR(u + v, 1.0, 1e-15);
  EXPECT_GE(u, 0);
  u = 1.5, v = 0;
  EXPECT_FALSE(clamp_barycentric(u, v).has_value());
  u = std::nan(""), v = 0;
  EXPECT_FALSE(clamp_barycentric(u, v).has_value());
}

TEST(Vtpm, IdentityFile) {
  const Surface s = small();
  const VertexToPointMap map = read_vtpm(kData + "identity.vtpm", s, s);
  ASSERT_EQ(map.image.size(), 9u);
  EXPECT_EQ(map.clamped, 0);
  for (Index v = 0; v < 9; ++v) EXPECT_LT((point_position(s, map.image[size_t(v)]) - s.position(v)).norm(), 1e-15);
}

TEST(Vtpm, HalfedgeConventionMatchesTheReadme) {
  // Line "0 3 0.25 0.25": the face containing halfedge 0 -> 3, point = 0.25 P[3] + 0.25 P[v2] + 0.5 P[0].
  const Surface s = small();
  const VertexToPointMap map = read_vtpm(kData + "partial.vtpm", s, s);
  const Index h = s.find_halfedge(0, 3);
  const Index v2 = s.head(Surface::next(h));
  const Eigen::Vector3d expected = 0.25 * s.position(3) + 0.25 * s.position(v2) + 0.5 * s.position(0);
  EXPECT_LT((point_position(s, map.image[0]) - expected).norm(), 1e-15);
  EXPECT_EQ(map.image[1].face, -1);  // "-1 -1 0 0"
  EXPECT_EQ(vertex_correspondences(s, map.image).on_a.size(), 3u);
}

TEST(Vtpm, WriteReadRoundTrip) {
  const Surface s = test::grid_torus(6, 5);
  std::vector<SurfacePoint> image(size_t(s.num_vertices()));
  for (Index v = 0; v < s.num_vertices(); ++v)
    image[size_t(v)] = v % 4 == 3 ? SurfacePoint{} : SurfacePoint{(7 * v) % s.num_faces(), 0.1 + 0.01 * (v % 7), 0.3};
  const std::string path = (std::filesystem::temp_directory_path() / "homap_roundtrip.vtpm").string();
  write_vtpm(path, s, image);
  const VertexToPointMap back = read_vtpm(path, s, s);
  std::remove(path.c_str());
  for (size_t i = 0; i < image.size(); ++i) {
    ASSERT_EQ(back.image[i].face, image[i].face);
    if (image[i].face >= 0) {
      EXPECT_LT((point_position(s, back.image[i]) - point_position(s, image[i])).norm(), 1e-14);
    }
  }
}

TEST(Vtpm, Clamped) {
  const Surface s = small();
  EXPECT_EQ(read_vtpm(kData + "clamped.vtpm", s, s).clamped, 1);
}

TEST(Vtpm, Errors) {
  const Surface s = small(), t = test::grid_torus(4, 3);
  expect_input_error([&] { read_vtpm(kData + "count_a.vtpm", s, s); }, {"count_a.vtpm:1:", "8 vertices on A", "has 9"});
  expect_input_error([&] { read_vtpm(kData + "count_b.vtpm", s, s); }, {"count_b.vtpm:2:", "10 vertices on B"});
  expect_input_error([&] { read_vtpm(kData + "identity.vtpm", s, t); }, {"identity.vtpm:2:", "B has 12"});
  expect_input_error([&] { read_vtpm(kData + "index_range.vtpm", s, s); }, {"index_range.vtpm:7:", "9 is out of range"});
  expect_input_error([&] { read_vtpm(kData + "not_edge.vtpm", s, s); }, {"not_edge.vtpm:5:", "(1, 8) is not an edge of B"});
  expect_input_error([&] { read_vtpm(kData + "nonfinite.vtpm", s, s); }, {"nonfinite.vtpm:8:", "not finite"});
  expect_input_error([&] { read_vtpm(kData + "overflow.vtpm", s, s); }, {"overflow.vtpm:8:", "'1e999' is not finite"});
  expect_input_error([&] { read_vtpm(kData + "not_number.vtpm", s, s); }, {"not_number.vtpm:8:", "'0.5x' is not a number"});
  expect_input_error([&] { read_vtpm(kData + "far.vtpm", s, s); }, {"far.vtpm:9:", "outside the triangle"});
  expect_input_error([&] { read_vtpm(kData + "bad_none.vtpm", s, s); }, {"bad_none.vtpm:4:", "-1 -1 0 0"});
  expect_input_error([&] { read_vtpm(kData + "tokens.vtpm", s, s); }, {"tokens.vtpm:10:", "expected 4 values"});
  expect_input_error([&] { read_vtpm(kData + "empty.vtpm", s, s); }, {"empty.vtpm", "empty map"});
  expect_input_error([&] { read_vtpm(kData + "short.vtpm", s, s); }, {"short.vtpm", "8 vertex lines", "A has 9"});
  expect_input_error([&] { read_vtpm(kData + "long.vtpm", s, s); }, {"long.vtpm:12:", "more than 9"});
  expect_input_error([&] { read_vtpm(kData + "missing.vtpm", s, s); }, {"missing.vtpm", "cannot open"});
}

TEST(V2v, ReadAndErrors) {
  const Surface s = small();
  const std::vector<Index> target = read_v2v(kData + "identity.v2v", s, s);
  ASSERT_EQ(target.size(), 9u);
  for (Index v = 0; v < 9; ++v) EXPECT_EQ(target[size_t(v)], v);
  expect_input_error([&] { read_v2v(kData + "short.v2v", s, s); }, {"short.v2v", "8 lines", "A has 9"});
  expect_input_error([&] { read_v2v(kData + "range.v2v", s, s); }, {"range.v2v:5:", "9 is out of range"});
  expect_input_error([&] { read_v2v(kData + "empty.v2v", s, s); }, {"empty.v2v", "empty map"});
  expect_input_error([&] { read_v2v(kData + "text.v2v", s, s); }, {"text.v2v:3:", "'x' is not an integer"});
}

TEST(Landmarks, PinnedVtsAndPairs) {
  const Surface s = small();
  const Correspondences pinned = read_landmarks(kData + "a.pinned", kData + "b.pinned", s, s);
  ASSERT_EQ(pinned.on_a.size(), 3u);
  EXPECT_LT((point_position(s, pinned.on_a[1]) - s.position(4)).norm(), 1e-15);
  EXPECT_LT((point_position(s, pinned.on_b[2]) - s.position(6)).norm(), 1e-15);
  const Correspondences vts = read_landmarks(kData + "a.vts", kData + "b.pinned", s, s);
  EXPECT_LT((point_position(s, vts.on_a[2]) - s.position(8)).norm(), 1e-15);
  const Correspondences pairs = read_landmark_pairs(kData + "pairs.txt", s, s);
  ASSERT_EQ(pairs.on_a.size(), 3u);
  for (size_t i = 0; i < 3; ++i)
    EXPECT_LT((point_position(s, pairs.on_b[i]) - point_position(s, pinned.on_b[i])).norm(), 1e-15);
}

TEST(Landmarks, Errors) {
  const Surface s = small();
  expect_input_error([&] { read_landmarks(kData + "a.pinned", kData + "b_short.pinned", s, s); },
                     {"a.pinned has 3", "b_short.pinned has 2"});
  expect_input_error([&] { read_landmarks(kData + "range.pinned", kData + "b.pinned", s, s); },
                     {"range.pinned:2:", "99 is out of range"});
  expect_input_error([&] { read_landmarks(kData + "bad_columns.vts", kData + "b.pinned", s, s); },
                     {"bad_columns.vts:1:", "expected 4 values"});
  expect_input_error([&] { read_landmarks(kData + "empty.pinned", kData + "b.pinned", s, s); },
                     {"empty.pinned", "no landmarks"});
  expect_input_error([&] { read_landmark_pairs(kData + "pairs_columns.txt", s, s); },
                     {"pairs_columns.txt:2:", "expected 2 values"});
}

TEST(Samples, ReadAndErrors) {
  const Surface s = small();
  const SampleCorrespondences samples = read_samples(kData + "samples.txt", s, s);
  ASSERT_EQ(samples.pairs.on_a.size(), 3u);
  EXPECT_EQ(samples.pairs.on_b[1].face, 7);
  EXPECT_EQ(samples.pairs.on_b[1].u, 0.5);
  EXPECT_EQ(samples.clamped, 0);
  EXPECT_EQ(read_samples(kData + "samples_clamped.txt", s, s).clamped, 1);
  expect_input_error([&] { read_samples(kData + "samples_face.txt", s, s); }, {"samples_face.txt:1:", "face of B 18"});
  expect_input_error([&] { read_samples(kData + "samples_far.txt", s, s); }, {"samples_far.txt:1:", "outside"});
  expect_input_error([&] { read_samples(kData + "samples_empty.txt", s, s); }, {"samples_empty.txt", "no samples"});
}

TEST(CorrespondenceMap, RejectsBadPairs) {
  const Surface s = small();
  expect_input_error([&] { make_correspondence_map(s, s, {}, "test"); }, {"no correspondences"});
  Correspondences uneven{{vertex_point(s, 0)}, {}};
  expect_input_error([&] { make_correspondence_map(s, s, uneven, "test"); }, {"1 points on A but 0 on B"});
  Correspondences bad_face{{vertex_point(s, 0)}, {SurfacePoint{18, 0, 0}}};
  expect_input_error([&] { make_correspondence_map(s, s, bad_face, "test"); }, {"face 18 of B"});
  Correspondences one{{vertex_point(s, 0)}, {vertex_point(s, 1)}};
  const auto map = make_correspondence_map(s, s, one, "test");
  TransportStats stats;
  expect_input_error([&] { map->transport(Eigen::MatrixXcd::Ones(8, 1), stats); }, {"8 rows", "A has 9"});
}

TEST(DenseMatrix, TextAndNpy) {
  Eigen::MatrixXd expected(2, 3);
  expected << 0.5, 1.5, 2.5, 3.5, 4.5, 5.5;
  EXPECT_EQ(read_dense_matrix(kData + "c_order_f8.npy"), expected);
  EXPECT_EQ(read_dense_matrix(kData + "fortran_f4.npy"), expected);
  EXPECT_EQ(read_npy(kData + "vector_f8.npy"), Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(read_dense_matrix(kData + "C23.txt").rows(), 2);
  EXPECT_EQ(read_dense_matrix(kData + "C23.txt").cols(), 3);
  expect_input_error([&] { read_npy(kData + "big_endian.npy"); }, {"big_endian.npy", "'>f8' is not supported"});
  expect_input_error([&] { read_npy(kData + "int.npy"); }, {"int.npy", "'<i8'"});
  expect_input_error([&] { read_npy(kData + "three_d.npy"); }, {"three_d.npy", "3 dimensions"});
  expect_input_error([&] { read_npy(kData + "truncated.npy"); }, {"truncated.npy", "truncated"});
  expect_input_error([&] { read_npy(kData + "C2.txt"); }, {"C2.txt", "bad magic"});
  expect_input_error([&] { read_dense_matrix(kData + "ragged.txt"); }, {"ragged.txt:2:", "3 values"});
}

// The header is a Python dict literal: spacing and key order vary between writers; a key must be followed by
// its value (a key mentioned elsewhere, e.g. inside another value, does not count).
TEST(DenseMatrix, NpyHeaderVariants) {
  test::TempDir dir;
  const auto npy = [&](const std::string& name, std::string header, const std::string& data) {
    header += std::string(118 - header.size(), ' ') + "\n";
    test::write_bytes(dir.file(name), std::string("\x93NUMPY\x01\x00", 8) + char(header.size()) + '\0' + header + data);
    return dir.file(name);
  };
  std::string two_doubles(16, '\0');
  const double values[2] = {1.25, -3.5};
  std::memcpy(two_doubles.data(), values, 16);
  EXPECT_EQ(read_npy(npy("a.npy", "{'shape':(2,),'fortran_order':True,'descr':'<f8'}", two_doubles)),
            Eigen::Vector2d(1.25, -3.5));
  EXPECT_EQ(read_npy(npy("b.npy", "{ 'descr' :\t'<f8' , 'fortran_order' : False , 'shape' : ( 1 , 2 ) }", two_doubles)),
            Eigen::RowVector2d(1.25, -3.5));
  EXPECT_EQ(read_npy(npy("c.npy", "{'descr': '<f8', 'fortran_order': False, 'shape': (), }", two_doubles.substr(0, 8))),
            Eigen::MatrixXd::Constant(1, 1, 1.25));
  expect_input_error([&] { read_npy(npy("d.npy", "{'fortran_order': False, 'shape': (2,)}", two_doubles)); },
                     {"d.npy", "no 'descr'"});
  expect_input_error([&] { read_npy(npy("e.npy", "{'descr': '<f8', 'fortran_order': 0, 'shape': (2,)}", two_doubles)); },
                     {"e.npy", "no 'fortran_order'"});
  expect_input_error([&] { read_npy(npy("f.npy", "{'descr': '<f8', 'fortran_order': False, 'x': 'shape'}", two_doubles)); },
                     {"f.npy", "no 'shape'"});
  expect_input_error([&] { read_npy(npy("g.npy", "{'descr': '<f8', 'fortran_order': False, 'shape': (2,", two_doubles)); },
                     {"g.npy", "no 'shape'"});
  expect_input_error([&] { read_npy(npy("h.npy", "{'descr': '<f8, 'fortran_order': False, 'shape': (2,)}", two_doubles)); },
                     {"h.npy", "dtype '<f8, '"});
}

TEST(FunctionalMap, ShapeErrors) {
  const Surface s = small();
  const Eigen::MatrixXd phi = Eigen::MatrixXd::Random(9, 2), phi3 = Eigen::MatrixXd::Random(9, 3);
  expect_input_error([&] { make_functional_map(s, s, Eigen::MatrixXd::Identity(2, 3), phi, phi); },
                     {"C is 2 x 3", "k_B x k_A = 2 x 2"});
  // The transposed flag: a stored 3 x 2 matrix is C = 2 x 3 = k_B x k_A for Φ_A with 3 and Φ_B with 2 columns.
  FunctionalMapOptions transposed;
  transposed.transposed = true;
  EXPECT_NO_THROW(make_functional_map(s, s, Eigen::MatrixXd::Ones(3, 2), phi3, phi, transposed));
  expect_input_error([&] { make_functional_map(s, s, Eigen::MatrixXd::Ones(2, 3), phi3, phi, transposed); },
                     {"after transposing"});
  expect_input_error([&] { make_functional_map(s, s, Eigen::MatrixXd::Identity(2, 2), Eigen::MatrixXd::Ones(8, 2), phi); },
                     {"basis of A is 8 x 2", "A has 9"});
  expect_input_error([&] { functional_map(s, s, kData + "C23.txt"); }, {"C23.txt", "square C"});
  expect_input_error([&] { functional_map(s, s, kData + "C2.txt", kData + "C2.txt", ""); }, {"both bases"});
  expect_input_error([&] { functional_map(s, s, kData + "C2.txt", kData + "c_order_f8.npy", kData + "c_order_f8.npy"); },
                     {"C2.txt", "basis of A is 2 x 3"});
}

TEST(SoftMap, ReadAndErrors) {
  const Surface s = small();
  const SparseMatrix W = read_matrix_market(kData + "soft.mtx");
  EXPECT_EQ(W.rows(), 9);
  EXPECT_EQ(W.nonZeros(), 10);
  EXPECT_EQ(W.coeff(0, 1), 0.5);
  EXPECT_EQ(read_matrix_market(kData + "soft_partial.mtx").coeff(4, 4), 1.0);
  expect_input_error([&] { read_matrix_market(kData + "soft_negative.mtx"); }, {"soft_negative.mtx:4:", "negative weight -0.5"});
  expect_input_error([&] { soft_map(s, s, kData + "soft_shape.mtx"); }, {"soft_shape.mtx", "9 x 8", "|V_B| x |V_A| = 9 x 9"});
  expect_input_error([&] { read_matrix_market(kData + "soft_range.mtx"); }, {"soft_range.mtx:4:", "row 10 is out of range"});
  expect_input_error([&] { read_matrix_market(kData + "soft_count.mtx"); }, {"soft_count.mtx", "has 2 entries", "declares 3"});
  expect_input_error([&] { read_matrix_market(kData + "soft_array.mtx"); }, {"soft_array.mtx:1:", "'array'"});
  expect_input_error([&] { soft_map(s, s, kData + "soft_empty.mtx"); }, {"soft_empty.mtx", "empty map"});
  expect_input_error([&] { read_matrix_market(kData + "not_mtx.mtx"); }, {"not_mtx.mtx:1:", "not a Matrix Market"});
}

TEST(HostileMaps, DeclaredSizesAreCheckedBeforeAllocating) {
  test::TempDir dir;
  std::string header = "{'descr': '<f8', 'fortran_order': False, 'shape': (50000, 50000), }";
  header += std::string(118 - header.size(), ' ') + "\n";
  test::write_bytes(dir.file("C.npy"), std::string("\x93NUMPY\x01\x00", 8) + char(header.size()) + '\0' + header +
                                           std::string(64, '\0'));
  expect_input_error([&] { read_npy(dir.file("C.npy")); },
                     {"C.npy", "declares 50000 x 50000 values of 8 bytes", "only 64 bytes"});
  const Surface s = small();
  test::write_bytes(dir.file("W.mtx"), "%%MatrixMarket matrix coordinate real general\n999999999 999999999 1\n1 1 1\n");
  expect_input_error([&] { soft_map(s, s, dir.file("W.mtx")); },
                     {"W.mtx:2:", "999999999 x 999999999", "|V_B| x |V_A| = 9 x 9"});
}

TEST(HostileMaps, SubnormalSoftMapWeightsAreNormalized) {
  const Surface s = small();
  SparseMatrix W(9, 9);
  for (Index v = 0; v < 9; ++v) W.insert(v, v) = 1e-320;
  const auto map = make_soft_map(s, s, W);
  TransportStats stats;
  const Eigen::MatrixXcd z = Eigen::MatrixXcd::Constant(9, 1, std::complex<double>(0.6, 0.8));
  const Eigen::MatrixXcd out = map->transport(z, stats);
  EXPECT_TRUE(out.allFinite());
  EXPECT_LT((out - z).norm(), 1e-12);
}

TEST(HostileMaps, AllZeroFunctionalMapIsRefused) {
  const Surface s = small();
  const Eigen::MatrixXd phi = Eigen::MatrixXd::Random(9, 2);
  expect_input_error([&] { make_functional_map(s, s, Eigen::MatrixXd::Zero(2, 2), phi, phi); }, {"C is all zero"});
}

TEST(Alignment, RecoversAScaledRigidMotion) {
  const Surface a = test::grid_torus(8, 6);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const Eigen::Vector3d t(0.3, -2, 5);
  MatrixX3d V = a.V();
  for (Index v = 0; v < a.num_vertices(); ++v) V.row(v) = (1.5 * R * a.position(v) + t).transpose();
  const Surface b(V, a.F(), "moved");
  Correspondences pairs;
  for (Index v : {0, 7, 19, 30, 41}) {
    pairs.on_a.push_back(vertex_point(a, v));
    pairs.on_b.push_back(vertex_point(b, v));
  }
  const RigidTransform T = rigid_alignment(a, b, pairs, true);
  EXPECT_NEAR(T.scale, 1.5, 1e-12);
  EXPECT_LT((T.rotation - R).norm(), 1e-12);
  EXPECT_LT((T.translation - t).norm(), 1e-12);
  EXPECT_LT(T.rms_residual, 1e-12);
  const RigidTransform rigid = rigid_alignment(a, b, pairs, false);
  EXPECT_EQ(rigid.scale, 1);
  EXPECT_GT(rigid.rms_residual, 0.1);  // a rigid motion cannot absorb the scale

  Correspondences two{{pairs.on_a[0], pairs.on_a[1]}, {pairs.on_b[0], pairs.on_b[1]}};
  expect_input_error([&] { rigid_alignment(a, b, two); }, {"at least 3"});
  // Three copies of one point on A: no plane, no rotation.
  Correspondences same{{pairs.on_a[0], pairs.on_a[0], pairs.on_a[0]}, {pairs.on_b[0], pairs.on_b[1], pairs.on_b[2]}};
  expect_input_error([&] { rigid_alignment(a, b, same); }, {"collinear"});
}

}  // namespace
}  // namespace homap
