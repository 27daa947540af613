// Straightest geodesics: a straight line in each triangle, unfolded across every edge it crosses.
#include <Eigen/Geometry>
#include <algorithm>
#include <limits>
#include <cmath>
#include <string>

#include "homap/degrade.h"
#include "homap/error.h"

namespace homap {
namespace {

using Vec3 = Eigen::Vector3d;

// Keeps a path that would leave exactly through a vertex on one side of it (relative edge parameter).
constexpr double kVertexMargin = 1e-9;
// A full turn around a degenerate fan could loop; no real path crosses this many edges per unit of length.
constexpr Index kMaxCrossings = 50'000'000;

Vec3 corner(const Surface& s, Index f, int k) { return s.position(s.F()(f, k)); }

// Barycentric (u, v) of a point in face f's plane (least squares, then clamped into the triangle).
SurfacePoint to_surface_point(const Surface& s, Index f, const Vec3& x) {
  const Vec3 p0 = corner(s, f, 0), e1 = corner(s, f, 1) - p0, e2 = corner(s, f, 2) - p0, r = x - p0;
  const double a = e1.dot(e1), b = e1.dot(e2), c = e2.dot(e2), d = r.dot(e1), e = r.dot(e2);
  const double det = a * c - b * b;
  double u = det > 0 ? (c * d - b * e) / det : 0, v = det > 0 ? (a * e - b * d) / det : 0;
  u = std::clamp(u, 0.0, 1.0);
  v = std::clamp(v, 0.0, 1.0);
  if (u + v > 1) {
    const double t = u + v;
    u /= t;
    v /= t;
  }
  return {f, u, v};
}

}  // namespace

GeodesicTrace trace_geodesic(const Surface& s, const SurfacePoint& start, const Vec3& direction, double length) {
  if (start.face < 0 || start.face >= s.num_faces())
    throw InputError("trace_geodesic: start face " + std::to_string(start.face) + " is out of range");
  if (!std::isfinite(length) || length < 0)
    throw InputError("trace_geodesic: length must be finite and non-negative, got " + std::to_string(length));
  Index f = start.face;
  Vec3 x = point_position(s, start);
  Vec3 n = s.face_normal(f);
  Vec3 d = direction - direction.dot(n) * n;
  if (!(d.norm() > 1e-12 * direction.norm()) || !d.allFinite())
    throw InputError("trace_geodesic: the direction has no component in the plane of face " + std::to_string(f));
  d.normalize();
  GeodesicTrace trace;
  double left = length;
  Index entered = -1;  // halfedge of f through which the path came in
  while (left > 0) {
    if (n.squaredNorm() == 0) break;  // zero-area face: no plane to continue in
    // Exit: the first edge (other than the entry) that the ray x + t d crosses outward.
    double t_exit = std::numeric_limits<double>::infinity();
    int k_exit = -1;
    for (int k = 0; k < 3; ++k) {
      const Index h = 3 * f + k;
      if (h == entered) continue;
      const Vec3 a = corner(s, f, k), b = corner(s, f, (k + 1) % 3);
      const Vec3 outward = (b - a).cross(n);  // interior is to the left of a -> b
      const double speed = d.dot(outward);
      if (speed <= 0) continue;
      const double t = std::max(0.0, (a - x).dot(outward) / speed);
      if (t < t_exit) t_exit = t, k_exit = k;
    }
    if (k_exit < 0 || t_exit >= left) {  // ends inside f (k_exit < 0 only by rounding at a corner)
      x += std::min(left, k_exit < 0 ? 0.0 : t_exit) * d;
      trace.length += left;
      left = 0;
      break;
    }
    if (++trace.crossings > kMaxCrossings) break;
    const Index h = 3 * f + k_exit;
    const Vec3 a = corner(s, f, k_exit), b = corner(s, f, (k_exit + 1) % 3);
    const Vec3 edge = b - a;
    const double edge_length = edge.norm();
    const Vec3 t_edge = edge / edge_length;
    // Crossing point as a parameter along the edge, kept off the vertices.
    const double lambda = std::clamp((x + t_exit * d - a).dot(t_edge) / edge_length, kVertexMargin, 1 - kVertexMargin);
    x = a + lambda * edge;
    left -= t_exit;
    trace.length += t_exit;
    // Unfold: same component along the edge, the rest perpendicular to it into the next face.
    const Index g = s.opposite(h);
    const Index f_next = Surface::face(g);
    const Vec3 n_next = s.face_normal(f_next);
    const double along = std::clamp(d.dot(t_edge), -1.0, 1.0);
    const Vec3 inward = n_next.cross(-t_edge);  // interior of f_next is left of its halfedge b -> a
    d = along * t_edge + std::sqrt(std::max(0.0, 1 - along * along)) * inward;
    if (d.squaredNorm() == 0) break;
    d.normalize();
    f = f_next;
    n = n_next;
    entered = g;
  }
  trace.end = to_surface_point(s, f, x);
  return trace;
}

}  // namespace homap
