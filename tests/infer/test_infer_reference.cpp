// End-to-end inference on the paper's reference data (skipped when ../shared/data is absent).
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "homap/error.h"
#include "homap/infer.h"
#include "homap/io.h"
#include "homap/maps.h"
#include "test_meshes.h"

using namespace homap;

namespace {

const std::string kRef = "reference/";

void expect_valid(const InferResult& r) {
  const MatrixXi& M = r.matching.homology_map;
  const MatrixXi lhs = M.transpose() * r.basis_b.intersection_form * M;
  EXPECT_EQ(lhs, r.basis_a.intersection_form) << "Mᵀ Ω_B M != Ω_A";
  EXPECT_EQ(r.matching.status, MatchingStatus::Optimal);
  EXPECT_LE(r.matching.lower_bound, r.matching.objective + 1e-9);
}

InferResult run(const Surface& a, const Surface& b, const InputMap& map, InferOptions options = {}) {
  options.matching.time_limit = 30;
  return infer_homology_map(a, b, map, options);
}

struct DoubleTorus {
  Surface a, b;
};

const DoubleTorus& double_torus() {
  static const DoubleTorus dt{read_surface(test::shared_data(kRef + "double_torus_round_iso.obj")),
                              read_surface(test::shared_data(kRef + "double_torus_blocky.obj"))};
  return dt;
}

MatrixXi infer_vtpm(const std::string& name, const InferOptions& options = {}) {
  const DoubleTorus& dt = double_torus();
  const auto map = vtpm_map(dt.a, dt.b, test::shared_data(kRef + name));
  const InferResult r = run(dt.a, dt.b, *map, options);
  expect_valid(r);
  return r.matching.homology_map;
}

}  // namespace

TEST(InferReference, DoubleTorusTwistsAreDistinguishedAndFullTwistIsInvisible) {
  HOMAP_REQUIRE_SHARED(p, kRef + "double_torus_round_iso_on_blocky_id.vtpm");
  const MatrixXi id = infer_vtpm("double_torus_round_iso_on_blocky_id.vtpm");
  const MatrixXi handle = infer_vtpm("double_torus_round_iso_on_blocky_handle_twist.vtpm");
  const MatrixXi half = infer_vtpm("double_torus_round_iso_on_blocky_half_twist.vtpm");
  const MatrixXi full = infer_vtpm("double_torus_round_iso_on_blocky_full_twist.vtpm");
  EXPECT_NE(id, handle);
  EXPECT_NE(id, half);
  EXPECT_NE(handle, half);
  EXPECT_EQ(full, id) << "a Dehn twist about the separating neck acts trivially on homology";
}

TEST(InferReference, IdMapAgreesWithIntegralObjectiveAndRoundedPeriods) {
  HOMAP_REQUIRE_SHARED(p, kRef + "double_torus_round_iso_on_blocky_id.vtpm");
  const DoubleTorus& dt = double_torus();
  const auto map = vtpm_map(dt.a, dt.b, p);
  const InferResult alignment = run(dt.a, dt.b, *map);
  InferOptions integral_options;
  integral_options.objective = Objective::Integral;
  const InferResult integral = run(dt.a, dt.b, *map, integral_options);
  expect_valid(alignment);
  expect_valid(integral);
  EXPECT_EQ(alignment.matching.cohomology_map, integral.matching.cohomology_map);
  const MatrixXi rounded = alignment.period_matrix.array().round().cast<int>();
  EXPECT_EQ(alignment.matching.cohomology_map, rounded) << "Eq. (16) read directly";
  EXPECT_LT((alignment.period_matrix - rounded.cast<double>()).cwiseAbs().maxCoeff(), 0.25);
}

TEST(InferReference, BasisChangeInvariance) {
  HOMAP_REQUIRE_SHARED(p, kRef + "double_torus_round_iso_on_blocky_handle_twist.vtpm");
  const DoubleTorus& dt = double_torus();
  const auto map = vtpm_map(dt.a, dt.b, p);
  const InferResult r0 = run(dt.a, dt.b, *map);
  InferOptions other;
  other.basis_a.root = 17;
  other.basis_b.root = dt.b.num_vertices() - 5;
  const InferResult r1 = run(dt.a, dt.b, *map, other);
  expect_valid(r0);
  expect_valid(r1);
  // Q: columns = coordinates of the new basis loops in the old basis (from intersection numbers only).
  const auto coordinates = [](const Surface& s, const HomologyBasis& old_basis, const HomologyBasis& new_basis) {
    MatrixXi Q(old_basis.loops.size(), new_basis.loops.size());
    for (size_t k = 0; k < new_basis.loops.size(); ++k)
      Q.col(k) = homology_coordinates(s, old_basis, new_basis.loops[k]);
    return Q;
  };
  const MatrixXi QA = coordinates(dt.a, r0.basis_a, r1.basis_a);
  const MatrixXi QB = coordinates(dt.b, r0.basis_b, r1.basis_b);
  ASSERT_EQ(std::abs(integer_determinant(QA)), 1);
  ASSERT_EQ(std::abs(integer_determinant(QB)), 1);
  EXPECT_NE(r0.basis_a.root, r1.basis_a.root);
  // h_new = Q⁻¹ h_old on each side, so M' = Q_B⁻¹ M Q_A.
  const MatrixXi expected = unimodular_inverse(QB) * r0.matching.homology_map * QA;
  EXPECT_EQ(r1.matching.homology_map, expected);
}

TEST(InferReference, DegradedIdMapKeepsTheResult) {
  HOMAP_REQUIRE_SHARED(p, kRef + "double_torus_round_iso_on_blocky_id.vtpm");
  const DoubleTorus& dt = double_torus();
  const VertexToPointMap vtpm = read_vtpm(p, dt.a, dt.b);
  const Correspondences clean = vertex_correspondences(dt.a, vtpm.image);
  const MatrixXi reference = run(dt.a, dt.b, *make_correspondence_map(dt.a, dt.b, clean, "vtpm")).matching.homology_map;
  std::mt19937 rng(12345);
  const Index n = Index(clean.on_a.size());

  Correspondences shuffled = clean;  // 30% outliers: permute the images of a random 30% of the samples
  std::vector<Index> idx(n);
  std::iota(idx.begin(), idx.end(), 0);
  std::shuffle(idx.begin(), idx.end(), rng);
  idx.resize(Index(0.3 * n));
  std::vector<Index> perm = idx;
  std::shuffle(perm.begin(), perm.end(), rng);
  for (size_t i = 0; i < idx.size(); ++i) shuffled.on_b[idx[i]] = clean.on_b[perm[i]];

  Correspondences sparse;  // keep 2%
  std::vector<Index> all(n);
  std::iota(all.begin(), all.end(), 0);
  std::shuffle(all.begin(), all.end(), rng);
  for (Index i = 0; i < std::max<Index>(3, n / 50); ++i) {
    sparse.on_a.push_back(clean.on_a[all[i]]);
    sparse.on_b.push_back(clean.on_b[all[i]]);
  }

  Correspondences noisy = clean;  // displace images by 3% of the bounding box diagonal, then re-project onto B
  std::normal_distribution<double> gauss(0.0, 0.03 * dt.b.bounding_box_diagonal() / std::sqrt(3.0));
  MatrixX3d displaced(n, 3);
  for (Index i = 0; i < n; ++i)
    displaced.row(i) = (point_position(dt.b, clean.on_b[i]) + Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng)))
                           .transpose();
  noisy.on_b = closest_points(dt.b, displaced);

  for (const auto& [name, pairs] : {std::pair{"shuffled 30%", shuffled}, std::pair{"2% kept", sparse},
                                    std::pair{"noise", noisy}}) {
    const InferResult r = run(dt.a, dt.b, *make_correspondence_map(dt.a, dt.b, pairs, "vtpm"));
    expect_valid(r);
    EXPECT_EQ(r.matching.homology_map, reference) << name;
  }
}

TEST(InferReference, IdentityOnItselfGivesIdentity) {
  HOMAP_REQUIRE_SHARED(p, kRef + "pretzel.obj");
  const Surface a = read_surface(p);
  std::vector<SurfacePoint> image;
  for (Index v = 0; v < a.num_vertices(); ++v) image.push_back(vertex_point(a, v));
  const auto map = make_correspondence_map(a, a, vertex_correspondences(a, image), "vtpm");
  const InferResult r = run(a, a, *map);
  expect_valid(r);
  EXPECT_EQ(r.basis_a.loops, r.basis_b.loops);
  EXPECT_EQ(r.matching.homology_map, MatrixXi::Identity(6, 6));
  EXPECT_EQ(r.matching.cohomology_map, MatrixXi::Identity(6, 6));
}

struct PairCase {
  std::string a, b, kind, map1, map2;
};

void PrintTo(const PairCase& c, std::ostream* os) { *os << c.a << " -> " << c.b << " (" << c.kind << ")"; }

class EveryReferencePair : public ::testing::TestWithParam<PairCase> {};

TEST_P(EveryReferencePair, RunsAndIsProvenOptimal) {
  const PairCase& c = GetParam();
  HOMAP_REQUIRE_SHARED(pa, kRef + c.a);
  const Surface a = read_surface(pa);
  const Surface b = read_surface(test::shared_data(kRef + c.b));
  std::unique_ptr<InputMap> map;
  if (c.kind == "vtpm") map = vtpm_map(a, b, test::shared_data(kRef + c.map1));
  if (c.kind == "landmarks")
    map = landmark_map(a, b, test::shared_data(kRef + c.map1), test::shared_data(kRef + c.map2));
  if (c.kind == "projection") {
    ProjectionOptions options;
    options.align_with =
        read_landmarks(test::shared_data(kRef + c.map1), test::shared_data(kRef + c.map2), a, b);
    map = projection_map(a, b, options);
  }
  ASSERT_TRUE(map);
  const InferResult r = run(a, b, *map);
  expect_valid(r);
  EXPECT_EQ(r.genus, a.genus());
  std::cout << c.a << " -> " << c.b << ": M =\n" << r.matching.homology_map << "\nobjective " << r.matching.objective
            << ", runner-up " << r.matching.runner_up_objective << "\n";
}

INSTANTIATE_TEST_SUITE_P(
    Reference, EveryReferencePair,
    ::testing::Values(
        PairCase{"double_torus_round_iso.obj", "double_torus_blocky.obj", "vtpm",
                 "double_torus_round_iso_on_blocky_id.vtpm", ""},
        PairCase{"bob_tri.obj", "donut.obj", "vtpm", "bob_tri_on_donut.vtpm", ""},
        PairCase{"bob_tri.obj", "donut.obj", "landmarks", "bob_tri_donut.pinned", "donut_bob.pinned"},
        PairCase{"pretzel.obj", "three_hole_smooth.obj", "vtpm", "pretzel_on_three_hole_smooth.vtpm", ""},
        PairCase{"pyramid_frame.obj", "eiffel_tower.obj", "landmarks", "pyramid_frame.pinned",
                 "eiffel_tower.pinned"},
        PairCase{"shrec07_108.off", "shrec07_105.off", "projection", "shrec07_108.vts", "shrec07_105.vts"}),
    [](const auto& info) {
      std::string n = info.param.a.substr(0, info.param.a.find('.')) + "_" + info.param.kind;
      std::replace_if(n.begin(), n.end(), [](char ch) { return !std::isalnum(ch); }, '_');
      return n;
    });

TEST(Infer, GenusMismatchNamesBothGenera) {
  const Surface torus = test::grid_torus(12, 8);
  MatrixX3d V(4, 3);
  V << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1;
  MatrixX3i F(4, 3);
  F << 0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3;
  const Surface tet(V, F, "tet");
  std::vector<SurfacePoint> image(torus.num_vertices(), vertex_point(tet, 0));
  const auto map = make_correspondence_map(torus, tet, vertex_correspondences(torus, image), "vtpm");
  try {
    infer_homology_map(torus, tet, *map);
    FAIL();
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("genus 1"), std::string::npos) << msg;
    EXPECT_NE(msg.find("genus 0"), std::string::npos) << msg;
  }
}

// Fig. 7: the chairs differ in size. The default alignment must notice (similarity, not rigid) and give the answer
// whose classes the projection supports: the rigid alignment with the paper's fixed smoothness gives another M
// with a larger objective, a near-tie (1.01x) and an uninformative column.
TEST(InferReference, ShrecDefaultAlignmentScalesAndIsWellDetermined) {
  HOMAP_REQUIRE_SHARED(pa, kRef + "shrec07_108.off");
  const Surface a = read_surface(pa), b = read_surface(test::shared_data(kRef + "shrec07_105.off"));
  const Correspondences landmarks =
      read_landmarks(test::shared_data(kRef + "shrec07_108.vts"), test::shared_data(kRef + "shrec07_105.vts"), a, b);
  const auto infer_with = [&](AlignScale scale, bool automatic_smoothness) {
    ProjectionOptions options;
    options.align_with = landmarks;
    options.scale = scale;
    options.transport.automatic_smoothness = automatic_smoothness;
    return run(a, b, *projection_map(a, b, options));
  };
  const InferResult by_default = infer_with(AlignScale::Auto, true);
  const InferResult paper_rigid = infer_with(AlignScale::Rigid, false);
  const InferResult paper_scaled = infer_with(AlignScale::Similarity, false);
  expect_valid(by_default);
  ASSERT_TRUE(by_default.map_stats.alignment.has_value());
  EXPECT_EQ(by_default.map_stats.alignment->model, "similarity");
  EXPECT_NEAR(by_default.map_stats.alignment->scale, 0.914, 0.01);
  EXPECT_EQ(by_default.matching.homology_map, paper_scaled.matching.homology_map);
  EXPECT_NE(paper_rigid.matching.homology_map, paper_scaled.matching.homology_map);
  EXPECT_TRUE(by_default.matching.uninformative_columns.empty());
  EXPECT_FALSE(paper_rigid.matching.uninformative_columns.empty());
  EXPECT_LT(paper_scaled.matching.objective, paper_rigid.matching.objective);
  for (const ColumnConfidence& c : by_default.confidence.columns) EXPECT_EQ(c.agreement, 1);
}
