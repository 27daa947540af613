// The homeomorphism A <-> B: embeddings verified, and the produced maps checked independently: re-running the
// inference on them returns M (A -> B) and M⁻¹ (B -> A), the two directions are inverse up to the mesh
// resolution, on the reference pairs and generated surfaces of genus 3–8.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "homap/error.h"
#include "homap/generate.h"
#include "homap/homeomorphism.h"
#include "homap/infer.h"
#include "homap/io.h"
#include "homap/maps.h"
#include "homap/paths.h"
#include "refined_loops.h"
#include "test_meshes.h"

namespace homap {
namespace {

const std::string kRef = "reference/";

std::vector<std::vector<Index>> vertex_loops(const Surface& s, const HomologyBasis& basis) {
  std::vector<std::vector<Index>> out;
  for (const Loop& loop : basis.loops) out.push_back(loop_vertices(s, loop));
  return out;
}

/// Inference on a produced map with the given bases.
InferResult infer_on(const Surface& a, const HomologyBasis& ba, const Surface& b, const HomologyBasis& bb,
                     const std::vector<SurfacePoint>& image) {
  InferOptions o;
  o.loops_a = vertex_loops(a, ba);
  o.loops_b = vertex_loops(b, bb);
  o.matching.time_limit = 30;
  const auto map = make_correspondence_map(a, b, vertex_correspondences(a, image), "vtpm");
  return infer_homology_map(a, b, *map, o);
}

double mean_edge_length(const Surface& s) {
  double sum = 0;
  for (Index e = 0; e < s.num_edges(); ++e) sum += s.edge_length(e);
  return sum / s.num_edges();
}

/// a_to_b followed by b_to_a (interpolated over the image face's corners) against the identity on A.
double median_round_trip_error(const Surface& a, const Surface& b, const Homeomorphism& h) {
  std::vector<double> error;
  for (Index v = 0; v < a.num_vertices(); ++v) {
    const SurfacePoint p = h.a_to_b[v];
    const double w[3] = {1 - p.u - p.v, p.u, p.v};
    Eigen::Vector3d back = Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k) back += w[k] * point_position(a, h.b_to_a[b.F()(p.face, k)]);
    error.push_back((back - a.position(v)).norm());
  }
  std::nth_element(error.begin(), error.begin() + std::ptrdiff_t(error.size() / 2), error.end());
  return error[error.size() / 2];
}

/// The homology map of a continuous vertex map read off directly: each basis loop of A is carried vertex by
/// vertex (to the nearest corner of each image point), consecutive images joined by shortest paths on B, and the
/// image loop's class read in B's basis. Column j = class of the image of basis loop j.
MatrixXi carried_classes(const Surface& a, const HomologyBasis& ba, const Surface& b, const HomologyBasis& bb,
                         const std::vector<SurfacePoint>& image) {
  const int n = int(ba.loops.size());
  MatrixXi out(n, n);
  for (int j = 0; j < n; ++j) {
    std::vector<Index> corners;
    for (Index v : loop_vertices(a, ba.loops[j])) {
      const SurfacePoint p = image[v];
      const double w[3] = {1 - p.u - p.v, p.u, p.v};
      corners.push_back(b.F()(p.face, int(std::max_element(w, w + 3) - w)));
    }
    Loop loop;
    for (std::size_t i = 0; i < corners.size(); ++i) {
      const Path piece = test::shortest_edge_path(b, corners[i], corners[(i + 1) % corners.size()]);
      loop.insert(loop.end(), piece.begin(), piece.end());
    }
    out.col(j) = homology_coordinates(b, bb, loop);
  }
  return out;
}

/// Checks a homeomorphism built with the homology constraint: its maps carry M both ways.
/// `carry`: also read the homology map off by carrying basis loops vertex by vertex (needs B -> A images of
/// consecutive vertices to stay close on A; off for the pretzel, whose 1.8k vertices make thin handles where the
/// snapped images' shortest connections can take the other way round).
void check(const Surface& a, const HomologyBasis& ba, const Surface& b, const HomologyBasis& bb, const MatrixXi& m,
           const Homeomorphism& h, bool carry = true) {
  ASSERT_EQ(Index(h.a_to_b.size()), a.num_vertices());
  ASSERT_EQ(Index(h.b_to_a.size()), b.num_vertices());
  EXPECT_EQ(h.embedding_a.non_positive, 0);
  EXPECT_EQ(h.embedding_b.non_positive, 0);
  for (const SurfacePoint& p : h.a_to_b) {
    ASSERT_TRUE(p.face >= 0 && p.face < b.num_faces());
    EXPECT_GE(std::min({p.u, p.v, 1 - p.u - p.v}), -1e-12);
  }
  if (carry) {
    EXPECT_EQ(carried_classes(a, ba, b, bb, h.a_to_b), m);
    EXPECT_EQ(carried_classes(b, bb, a, ba, h.b_to_a), unimodular_inverse(m));
  }
  const InferResult forward = infer_on(a, ba, b, bb, h.a_to_b);
  EXPECT_EQ(forward.matching.homology_map, m);
  // The unconstrained least-squares cohomology map C of Eq. (17) lies close to M̄ = M⁻ᵀ: far inside the
  // rounding cell, so that M is not a close call.
  const Eigen::MatrixXd gap = forward.problem.target - unimodular_inverse(m).transpose().cast<double>();
  EXPECT_LT(gap.cwiseAbs().maxCoeff(), 0.25) << "C =\n" << forward.problem.target;
  const InferResult backward = infer_on(b, bb, a, ba, h.b_to_a);
  EXPECT_EQ(backward.matching.homology_map, unimodular_inverse(m));
  EXPECT_LT(median_round_trip_error(a, b, h), 2 * mean_edge_length(a));
}

struct Pair {
  Surface a, b;
  InferResult result;
};

Pair reference_pair(const std::string& a, const std::string& b, const std::string& vtpm) {
  Surface sa = read_surface(test::shared_data(kRef + a)), sb = read_surface(test::shared_data(kRef + b));
  InferOptions o;
  o.matching.time_limit = 30;
  const auto map = vtpm_map(sa, sb, test::shared_data(kRef + vtpm));
  InferResult r = infer_homology_map(sa, sb, *map, o);
  return {std::move(sa), std::move(sb), std::move(r)};
}

class DoubleTorus : public ::testing::TestWithParam<std::string> {};

TEST_P(DoubleTorus, HomeomorphismCarriesTheInferredMap) {
  const std::string vtpm = "double_torus_round_iso_on_blocky_" + GetParam() + ".vtpm";
  HOMAP_REQUIRE_SHARED(path, kRef + vtpm);
  const Pair p = reference_pair("double_torus_round_iso.obj", "double_torus_blocky.obj", vtpm);
  const MatrixXi& m = p.result.matching.homology_map;
  const Homeomorphism h = homeomorphism(p.a, p.result.basis_a, p.b, p.result.basis_b, m);
  check(p.a, p.result.basis_a, p.b, p.result.basis_b, m, h);
}

INSTANTIATE_TEST_SUITE_P(Maps, DoubleTorus, ::testing::Values("id", "handle_twist", "half_twist", "full_twist"));

TEST(Homeomorphism, HandleTwistDiffersFromIdentityAndTheConstraintIsNeeded) {
  HOMAP_REQUIRE_SHARED(path, kRef + "double_torus_round_iso_on_blocky_handle_twist.vtpm");
  const Pair id = reference_pair("double_torus_round_iso.obj", "double_torus_blocky.obj",
                                 "double_torus_round_iso_on_blocky_id.vtpm");
  const Pair twist = reference_pair("double_torus_round_iso.obj", "double_torus_blocky.obj",
                                    "double_torus_round_iso_on_blocky_handle_twist.vtpm");
  const MatrixXi& m_id = id.result.matching.homology_map;
  const MatrixXi& m_twist = twist.result.matching.homology_map;
  ASSERT_NE(m_id, m_twist);
  // Both constrained homeomorphisms carry their own M (checked above); the unconstrained construction with the
  // twisted M builds the same loops as with the identity's (it ignores M), so at least one of the two inputs gets
  // a homeomorphism whose homology map is not its M.
  HomeomorphismOptions o;
  o.cut.homology_constraint = false;
  const Homeomorphism plain = homeomorphism(twist.a, twist.result.basis_a, twist.b, twist.result.basis_b, m_twist, o);
  const MatrixXi m_plain =
      infer_on(twist.a, twist.result.basis_a, twist.b, twist.result.basis_b, plain.a_to_b).matching.homology_map;
  EXPECT_TRUE(m_plain != m_twist || m_plain != m_id);
  EXPECT_NE(m_plain, m_twist) << "plain shortest loops lose the handle twist";
  EXPECT_EQ(plain.cut.classes_match, m_plain == m_twist);
}

TEST(Homeomorphism, PretzelToThreeHole) {
  HOMAP_REQUIRE_SHARED(path, kRef + "pretzel_on_three_hole_smooth.vtpm");
  const Pair p = reference_pair("pretzel.obj", "three_hole_smooth.obj", "pretzel_on_three_hole_smooth.vtpm");
  const MatrixXi& m = p.result.matching.homology_map;
  check(p.a, p.result.basis_a, p.b, p.result.basis_b, m,
        homeomorphism(p.a, p.result.basis_a, p.b, p.result.basis_b, m), false);
}

TEST(Homeomorphism, BobToDonut) {
  HOMAP_REQUIRE_SHARED(path, kRef + "bob_tri_on_donut.vtpm");
  const Pair p = reference_pair("bob_tri.obj", "donut.obj", "bob_tri_on_donut.vtpm");
  const MatrixXi& m = p.result.matching.homology_map;
  check(p.a, p.result.basis_a, p.b, p.result.basis_b, m,
        homeomorphism(p.a, p.result.basis_a, p.b, p.result.basis_b, m));
}

using test::deformed;

TEST(Homeomorphism, GeneratedSurfacesGenus3To8) {
  for (int g : {3, 4, 6, 8}) {
    SCOPED_TRACE(g);
    GenerateOptions o;
    o.genus = g;
    o.target_vertices = 2500;
    o.family = g % 2 ? SurfaceFamily::RingChain : SurfaceFamily::PerforatedPlate;
    const Surface a = generate_surface(o);
    const Surface b = deformed(a);
    const HomologyBasis ba = tree_cotree_basis(a);
    const HomologyBasis bb = basis_from_vertex_loops(b, vertex_loops(a, ba));
    // The deformation's identity map: M = I in these bases. The homeomorphism is built from different loops on
    // the two sides (their geometry differs), so it is not the identity map, but it carries I.
    const MatrixXi id = MatrixXi::Identity(2 * g, 2 * g);
    check(a, ba, b, bb, id, homeomorphism(a, ba, b, bb, id));
    // A handle twist: the cut graph and both embeddings are verified inside (B's loop classes = T A's); the
    // two maps are inverse to each other.
    Eigen::VectorXi c = Eigen::VectorXi::Zero(2 * g);
    c[0] = 1;
    const MatrixXi twist = id + c * (c.transpose() * ba.intersection_form);
    const Homeomorphism h = homeomorphism(a, ba, b, bb, twist);
    EXPECT_EQ(h.cut.b.classes, twist * h.cut.a.classes);
    EXPECT_LT(median_round_trip_error(a, b, h), 2 * mean_edge_length(a));
  }
}

TEST(Homeomorphism, CoarseTorusMapsWhoseShortestLoopsAreNotSimple) {
  // A + 3b and the like: the shortest loop in the class winds round the short way several times through one
  // vertex; B's loops are the shortest simple ones (helices) and the maps carry M.
  const Surface s = test::grid_torus(12, 6);
  const HomologyBasis basis = tree_cotree_basis(s);
  for (const MatrixXi& m : {(MatrixXi(2, 2) << 1, 0, 3, 1).finished(), (MatrixXi(2, 2) << 1, 0, -3, 1).finished(),
                            (MatrixXi(2, 2) << 1, 0, 4, 1).finished()}) {
    SCOPED_TRACE(::testing::Message() << m);
    // The cut graph and both embeddings are verified inside; the two maps are inverse to each other. (On this
    // 72-vertex torus the overlay is too coarse for the map-based re-inference: docs/homeomorphism.md, limits.)
    const Homeomorphism h = homeomorphism(s, basis, s, basis, m);
    EXPECT_EQ(h.embedding_a.non_positive, 0);
    EXPECT_EQ(h.embedding_b.non_positive, 0);
    EXPECT_EQ(h.cut.b.classes, m * h.cut.a.classes);
    EXPECT_LT(median_round_trip_error(s, s, h), 2 * mean_edge_length(s));
  }
}

TEST(Homeomorphism, OrientationReversingMapIsRefused) {
  const Surface s = test::grid_torus(12, 6);
  const HomologyBasis basis = tree_cotree_basis(s);
  const MatrixXi flip = (MatrixXi(2, 2) << 1, 0, 0, -1).finished();
  EXPECT_THROW(homeomorphism(s, basis, s, basis, flip), InputError);
}

}  // namespace
}  // namespace homap
