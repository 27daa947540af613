#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

#include "homap/degrade.h"
#include "homap/error.h"
#include "test_meshes.h"

using namespace homap;
using homap::test::grid_torus;

namespace {

// The closed box [0, sx] x [0, sy] x [0, sz], each side an n x n grid of squares split into two triangles,
// faces counter-clockwise seen from outside.
Surface grid_box(int n, double sx, double sy, double sz) {
  std::map<std::tuple<long, long, long>, Index> ids;
  std::vector<Eigen::Vector3d> points;
  const auto vertex = [&](const Eigen::Vector3d& p) {
    const auto key = std::make_tuple(std::lround(p.x() * 1e6), std::lround(p.y() * 1e6), std::lround(p.z() * 1e6));
    const auto [it, fresh] = ids.try_emplace(key, Index(points.size()));
    if (fresh) points.push_back(p);
    return it->second;
  };
  std::vector<Eigen::Vector3i> faces;
  const Eigen::Vector3d size(sx, sy, sz);
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side) {
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          Index c[4];
          for (int k = 0; k < 4; ++k) {
            Eigen::Vector3d p = Eigen::Vector3d::Zero();
            p[axis] = side * size[axis];
            p[u] = size[u] * (i + (k == 1 || k == 2)) / n;
            p[v] = size[v] * (j + (k >= 2)) / n;
            c[k] = vertex(p);
          }
          // (u, v, axis) is right-handed, so (c0, c1, c2) is counter-clockwise seen from +axis.
          if (side == 1) {
            faces.emplace_back(c[0], c[1], c[2]);
            faces.emplace_back(c[0], c[2], c[3]);
          } else {
            faces.emplace_back(c[0], c[2], c[1]);
            faces.emplace_back(c[0], c[3], c[2]);
          }
        }
    }
  MatrixX3d V(Index(points.size()), 3);
  for (size_t i = 0; i < points.size(); ++i) V.row(Index(i)) = points[i].transpose();
  MatrixX3i F(Index(faces.size()), 3);
  for (size_t i = 0; i < faces.size(); ++i) F.row(Index(i)) = faces[i].transpose();
  return Surface(V, F, "box");
}

// The face of s containing x (a point on the surface), with its barycentric coordinates.
SurfacePoint locate(const Surface& s, const Eigen::Vector3d& x) {
  for (Index f = 0; f < s.num_faces(); ++f) {
    const Eigen::Vector3d p0 = s.position(s.F()(f, 0)), e1 = s.position(s.F()(f, 1)) - p0,
                          e2 = s.position(s.F()(f, 2)) - p0, r = x - p0;
    if (std::abs(r.dot(e1.cross(e2).normalized())) > 1e-12) continue;
    const double a = e1.dot(e1), b = e1.dot(e2), c = e2.dot(e2), d = r.dot(e1), e = r.dot(e2), det = a * c - b * b;
    const double u = (c * d - b * e) / det, v = (a * e - b * d) / det;
    if (u >= -1e-12 && v >= -1e-12 && u + v <= 1 + 1e-12) return {f, u, v};
  }
  ADD_FAILURE() << "point not on the surface";
  return {};
}

TEST(TraceGeodesic, StraightLineOnAFlatSideIsExact) {
  const Surface box = grid_box(20, 4, 4, 1);
  const Eigen::Vector3d start(1.1, 1.3, 1.0);  // top side (z = 1)
  for (double angle : {0.1, 0.7, 1.9, 3.0, 4.4, 5.9}) {
    const Eigen::Vector3d dir(std::cos(angle), std::sin(angle), 0);
    const GeodesicTrace t = trace_geodesic(box, locate(box, start), dir, 0.75);
    EXPECT_NEAR((point_position(box, t.end) - (start + 0.75 * dir)).norm(), 0, 1e-12) << angle;
    EXPECT_NEAR(t.length, 0.75, 1e-12);
    EXPECT_GT(t.crossings, 2);  // the path really crossed triangles
  }
}

TEST(TraceGeodesic, UnfoldsAcrossAFold) {
  // From the top side toward the edge x = 4 at 45°: after the fold the path keeps its angle with the edge.
  const Surface box = grid_box(16, 4, 4, 2);
  const Eigen::Vector3d start(3.5, 1.05, 2.0);
  const Eigen::Vector3d dir = Eigen::Vector3d(1, 1, 0).normalized();
  const double to_edge = 0.5 * std::sqrt(2.0), beyond = 0.6;
  const GeodesicTrace t = trace_geodesic(box, locate(box, start), dir, to_edge + beyond);
  const Eigen::Vector3d expected(4.0, 1.05 + 0.5 + beyond / std::sqrt(2.0), 2.0 - beyond / std::sqrt(2.0));
  EXPECT_NEAR((point_position(box, t.end) - expected).norm(), 0, 1e-9);
}

TEST(TraceGeodesic, ZeroLengthStaysAndBadInputIsRejected) {
  const Surface torus = grid_torus();
  const SurfacePoint p{5, 0.2, 0.3};
  const GeodesicTrace t = trace_geodesic(torus, p, Eigen::Vector3d(1, 0, 0) + torus.face_normal(5), 0);
  EXPECT_NEAR((point_position(torus, t.end) - point_position(torus, p)).norm(), 0, 1e-12);
  EXPECT_THROW(trace_geodesic(torus, {-1, 0, 0}, Eigen::Vector3d(1, 0, 0), 1), InputError);
  EXPECT_THROW(trace_geodesic(torus, p, torus.face_normal(5), 1), InputError);  // no tangent component
  EXPECT_THROW(trace_geodesic(torus, p, Eigen::Vector3d(1, 0, 0), -1), InputError);
  EXPECT_THROW(trace_geodesic(torus, p, Eigen::Vector3d(1, 0, 0), std::nan("")), InputError);
}

TEST(TraceGeodesic, ChordNeverExceedsArcLength) {
  const Surface torus = grid_torus(48, 24);
  for (int i = 0; i < 50; ++i) {
    const SurfacePoint p{(37 * i) % torus.num_faces(), 0.25, 0.25};
    const Eigen::Vector3d d = Eigen::Vector3d(std::cos(i), std::sin(i), 0.3 * i);
    const double length = 0.05 * (i % 10 + 1);
    const GeodesicTrace t = trace_geodesic(torus, p, d, length);
    const double chord = (point_position(torus, t.end) - point_position(torus, p)).norm();
    EXPECT_LE(chord, length + 1e-9);
    if (length <= 0.1) {
      EXPECT_GT(chord, 0.97 * length);  // short geodesics are nearly straight
    }
  }
}

Correspondences vertex_pairs(const Surface& s) {
  Correspondences c;
  for (Index v = 0; v < s.num_vertices(); ++v) {
    c.on_a.push_back(vertex_point(s, v));
    c.on_b.push_back(vertex_point(s, (v * 7 + 3) % s.num_vertices()));
  }
  return c;
}

bool same(const SurfacePoint& p, const SurfacePoint& q) { return p.face == q.face && p.u == q.u && p.v == q.v; }

TEST(Degrade, SamplesAndKeepDrawSubsetsOfTheInput) {
  const Surface t = grid_torus();
  const Correspondences dense = vertex_pairs(t);
  DegradeOptions o;
  o.samples = 100;
  const Correspondences s = degrade_correspondences(t, t, dense, o);
  ASSERT_EQ(s.on_a.size(), 100u);
  std::vector<Index> faces;
  for (size_t i = 0; i < s.on_a.size(); ++i) {
    // Every drawn pair is a pair of the input, and none is drawn twice.
    const auto it = std::find_if(dense.on_a.begin(), dense.on_a.end(), [&](const SurfacePoint& p) { return same(p, s.on_a[i]); });
    ASSERT_NE(it, dense.on_a.end());
    EXPECT_TRUE(same(dense.on_b[size_t(it - dense.on_a.begin())], s.on_b[i]));
    faces.push_back(Index(it - dense.on_a.begin()));
  }
  std::sort(faces.begin(), faces.end());
  EXPECT_EQ(std::unique(faces.begin(), faces.end()), faces.end());
  o.keep = 12;
  EXPECT_EQ(degrade_correspondences(t, t, dense, o).on_a.size(), 12u);
  o.samples = 1'000'000;  // more than there are: all of them
  o.keep.reset();
  EXPECT_EQ(degrade_correspondences(t, t, dense, o).on_a.size(), dense.on_a.size());
}

TEST(Degrade, OutliersPermuteImagesAndMoveExactlyTheRequestedShare) {
  const Surface t = grid_torus();
  const Correspondences dense = vertex_pairs(t);
  DegradeOptions clean;
  clean.samples = 200;
  clean.seed = 5;
  DegradeOptions o = clean;
  o.outliers = 0.37;
  const Correspondences a = degrade_correspondences(t, t, dense, clean);
  const Correspondences b = degrade_correspondences(t, t, dense, o);
  ASSERT_EQ(a.on_a.size(), b.on_a.size());
  int moved = 0;
  for (size_t i = 0; i < a.on_a.size(); ++i) {
    EXPECT_TRUE(same(a.on_a[i], b.on_a[i]));  // A's side untouched, same draw
    moved += !same(a.on_b[i], b.on_b[i]);
  }
  EXPECT_EQ(moved, int(std::lround(0.37 * 200)));
  // The multiset of images is unchanged.
  const auto key = [](const SurfacePoint& p) { return std::make_tuple(p.face, p.u, p.v); };
  std::vector<std::tuple<Index, double, double>> ka, kb;
  for (size_t i = 0; i < a.on_b.size(); ++i) ka.push_back(key(a.on_b[i])), kb.push_back(key(b.on_b[i]));
  std::sort(ka.begin(), ka.end());
  std::sort(kb.begin(), kb.end());
  EXPECT_EQ(ka, kb);
}

TEST(Degrade, NoiseMovesEveryImageByTheRequestedArcLength) {
  const Surface box = grid_box(30, 10, 10, 10);
  Correspondences dense;
  const SurfacePoint centre = locate(box, Eigen::Vector3d(5, 5, 10));  // middle of the top side
  for (int i = 0; i < 50; ++i) dense.on_a.push_back(centre), dense.on_b.push_back(centre);
  DegradeOptions o;
  o.noise = 0.1;  // 0.1 x diagonal 17.3 = 1.73 < 5: stays on the top side
  const Correspondences n = degrade_correspondences(box, box, dense, o);
  const double length = 0.1 * box.bounding_box_diagonal();
  double sx = 0, sy = 0;
  for (const SurfacePoint& p : n.on_b) {
    const Eigen::Vector3d d = point_position(box, p) - Eigen::Vector3d(5, 5, 10);
    EXPECT_NEAR(d.norm(), length, 1e-9);
    EXPECT_NEAR(d.z(), 0, 1e-12);
    sx += d.x() / length, sy += d.y() / length;
  }
  EXPECT_LT(std::hypot(sx, sy) / 50, 0.4);  // directions spread around (mean resultant of 50 uniform angles)
}

TEST(Degrade, DeterministicForASeed) {
  const Surface t = grid_torus();
  const Correspondences dense = vertex_pairs(t);
  DegradeOptions o;
  o.samples = 150;
  o.keep = 90;
  o.outliers = 0.3;
  o.noise = 0.05;
  o.seed = 42;
  const Correspondences a = degrade_correspondences(t, t, dense, o), b = degrade_correspondences(t, t, dense, o);
  for (size_t i = 0; i < a.on_b.size(); ++i) EXPECT_TRUE(same(a.on_b[i], b.on_b[i]) && same(a.on_a[i], b.on_a[i]));
  o.seed = 43;
  const Correspondences c = degrade_correspondences(t, t, dense, o);
  int differ = 0;
  for (size_t i = 0; i < a.on_b.size(); ++i) differ += !same(a.on_b[i], c.on_b[i]);
  EXPECT_GT(differ, 45);
}

TEST(Degrade, RejectsBadOptions) {
  const Surface t = grid_torus();
  const Correspondences dense = vertex_pairs(t);
  const auto with = [&](auto change) {
    DegradeOptions o;
    change(o);
    return o;
  };
  EXPECT_THROW(degrade_correspondences(t, t, {}, {}), InputError);
  EXPECT_THROW(degrade_correspondences(t, t, dense, with([](DegradeOptions& o) { o.samples = 0; })), InputError);
  EXPECT_THROW(degrade_correspondences(t, t, dense, with([](DegradeOptions& o) { o.keep = 0; })), InputError);
  EXPECT_THROW(degrade_correspondences(t, t, dense, with([](DegradeOptions& o) {
                 o.samples = 10;
                 o.keep = 11;
               })),
               InputError);
  EXPECT_THROW(degrade_correspondences(t, t, dense, with([](DegradeOptions& o) { o.outliers = 1.5; })), InputError);
  EXPECT_THROW(degrade_correspondences(t, t, dense, with([](DegradeOptions& o) { o.noise = -0.1; })), InputError);
  EXPECT_THROW(degrade_correspondences(t, t, dense, with([](DegradeOptions& o) { o.noise = std::nan(""); })),
               InputError);
  Correspondences bad = dense;
  bad.on_b[3].face = t.num_faces();
  EXPECT_THROW(degrade_correspondences(t, t, bad, {}), InputError);
}

}  // namespace
