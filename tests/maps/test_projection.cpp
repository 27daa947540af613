// Closest-point projection through Embree against brute force over all triangles.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <algorithm>
#include <limits>
#include <random>

#include "homap/maps.h"
#include "test_meshes.h"

namespace homap {
namespace {

// Brute-force distance of p to the surface: per triangle, the interior critical point (if inside) or the
// closest point on one of its edges.
double brute_force_distance(const Surface& s, const Eigen::Vector3d& p) {
  double best = std::numeric_limits<double>::infinity();
  for (Index f = 0; f < s.num_faces(); ++f) {
    const Eigen::Vector3d a = s.position(s.F()(f, 0)), b = s.position(s.F()(f, 1)), c = s.position(s.F()(f, 2));
    const Eigen::Vector3d n = (b - a).cross(c - a);
    Eigen::Matrix2d G;
    G << (b - a).dot(b - a), (b - a).dot(c - a), (b - a).dot(c - a), (c - a).dot(c - a);
    const Eigen::Vector2d uv = G.ldlt().solve(Eigen::Vector2d((p - a).dot(b - a), (p - a).dot(c - a)));
    if (n.norm() > 0 && uv.minCoeff() >= 0 && uv.sum() <= 1)
      best = std::min(best, (a + uv[0] * (b - a) + uv[1] * (c - a) - p).norm());
    for (const auto& [s0, s1] : {std::pair{a, b}, std::pair{b, c}, std::pair{c, a}}) {
      const double t = std::clamp((p - s0).dot(s1 - s0) / (s1 - s0).squaredNorm(), 0.0, 1.0);
      best = std::min(best, (s0 + t * (s1 - s0) - p).norm());
    }
  }
  return best;
}

TEST(Projection, MatchesBruteForce) {
  const Surface b = test::grid_torus(20, 9);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> coordinate(-3.5, 3.5);
  MatrixX3d points(300, 3);
  for (Index i = 0; i < points.rows(); ++i) points.row(i) << coordinate(rng), coordinate(rng), coordinate(rng) / 2;
  const std::vector<SurfacePoint> image = closest_points(b, points);
  ASSERT_EQ(image.size(), 300u);
  for (Index i = 0; i < points.rows(); ++i) {
    const SurfacePoint& q = image[size_t(i)];
    ASSERT_GE(q.face, 0);
    EXPECT_GE(q.u, -1e-15);
    EXPECT_GE(q.v, -1e-15);
    EXPECT_LE(q.u + q.v, 1 + 1e-15);
    const Eigen::Vector3d p = points.row(i).transpose();
    EXPECT_NEAR((point_position(b, q) - p).norm(), brute_force_distance(b, p), 1e-12) << "point " << i;
  }
}

TEST(Projection, VerticesOfBProjectOntoThemselves) {
  const Surface b = test::grid_torus(30, 14);
  const std::vector<SurfacePoint> image = closest_points(b, b.V());
  for (Index v = 0; v < b.num_vertices(); ++v) EXPECT_LT((point_position(b, image[size_t(v)]) - b.position(v)).norm(), 1e-12);
}

TEST(Projection, AlignmentUndoesAMotionBeforeProjecting) {
  // B is A moved rigidly and scaled: after aligning with 4 landmarks every vertex projects onto its copy, so the
  // transported fields equal the originals up to the smoothing.
  const Surface a = test::grid_torus(24, 10);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(1.1, Eigen::Vector3d(0, 1, 1).normalized()).toRotationMatrix();
  MatrixX3d V = a.V();
  for (Index v = 0; v < a.num_vertices(); ++v) V.row(v) = (0.5 * R * a.position(v) + Eigen::Vector3d(4, 0, 1)).transpose();
  const Surface b(V, a.F(), "moved");
  ProjectionOptions options;
  options.align_with = Correspondences{};
  for (Index v : {0, 33, 101, 170}) {
    options.align_with->on_a.push_back(vertex_point(a, v));
    options.align_with->on_b.push_back(vertex_point(b, v));
  }
  options.scale = AlignScale::Similarity;
  options.transport.smoothness_weight = 1e-12;
  Eigen::MatrixXcd z(a.num_vertices(), 1);
  for (Index v = 0; v < a.num_vertices(); ++v) z(v, 0) = std::polar(1.0, 2 * M_PI * (v / 10) / 24.0);
  TransportStats stats;
  const Eigen::MatrixXcd zb = projection_map(a, b, options)->transport(z, stats);
  EXPECT_EQ(stats.kind, "projection");
  // The phase is exact; the fit's modulus (its confidence) is 1 up to the smoothing.
  EXPECT_LT((zb.array() / zb.array().abs() - z.array()).abs().maxCoeff(), 1e-8);
  EXPECT_LT((zb.array().abs() - 1).abs().maxCoeff(), 1e-3);
  // Without the alignment the shapes do not overlap and the projection is a different map.
  options.align_with.reset();
  EXPECT_GT((projection_map(a, b, options)->transport(z, stats) - z).cwiseAbs().maxCoeff(), 0.1);
}

}  // namespace
}  // namespace homap
