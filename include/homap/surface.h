#pragma once
// The immutable surface type every stage shares: a closed, connected, oriented triangle mesh on flat index
// arrays, with implicit halfedges h = 3*f + k running from F(f,k) to F(f,(k+1)%3).
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

namespace homap {

using Index = int;
using MatrixX3d = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;
using MatrixX3i = Eigen::Matrix<Index, Eigen::Dynamic, 3, Eigen::RowMajor>;
using MatrixX2i = Eigen::Matrix<Index, Eigen::Dynamic, 2, Eigen::RowMajor>;

/// Closed, connected, consistently oriented, manifold triangle mesh without isolated vertices, with
/// coordinates within ±1e15, at least 1e-15 across, and no triangle angle below 1e-5 rad (homap/limits.h).
/// Construction validates all of this and throws InputError naming the first offending element; `source`
/// (usually the file name) prefixes every message. Construction is O(n) expected time.
///
/// Edges: edge e joins edge_vertices(e) = (i, j) with i < j and is oriented from i to j; a 1-form is a vector
/// of values on edges in that orientation. Halfedge h has sign +1 if it runs i -> j, -1 otherwise.
class Surface {
 public:
  Surface(MatrixX3d V, MatrixX3i F, std::string source = "");

  const MatrixX3d& V() const { return V_; }
  const MatrixX3i& F() const { return F_; }
  const MatrixX2i& E() const { return E_; }
  const std::string& source() const { return source_; }

  Index num_vertices() const { return Index(V_.rows()); }
  Index num_faces() const { return Index(F_.rows()); }
  Index num_edges() const { return Index(E_.rows()); }
  Index num_halfedges() const { return 3 * num_faces(); }
  int euler_characteristic() const { return num_vertices() - num_edges() + num_faces(); }
  int genus() const { return (2 - euler_characteristic()) / 2; }

  // Halfedge connectivity (all O(1)).
  static Index face(Index h) { return h / 3; }
  static Index next(Index h) { return h % 3 == 2 ? h - 2 : h + 1; }
  static Index prev(Index h) { return h % 3 == 0 ? h + 2 : h - 1; }
  Index tail(Index h) const { return F_(h / 3, h % 3); }
  Index head(Index h) const { return F_(h / 3, (h % 3 + 1) % 3); }
  Index opposite(Index h) const { return opposite_[h]; }
  Index edge(Index h) const { return edge_of_halfedge_[h]; }
  /// +1 if h runs along its edge's orientation (low -> high vertex index), -1 otherwise.
  int sign(Index h) const { return tail(h) < head(h) ? 1 : -1; }
  /// The halfedge of edge e oriented along the edge (from E(e,0) to E(e,1)).
  Index edge_halfedge(Index e) const { return halfedge_of_edge_[e]; }
  /// One halfedge leaving v. Rotating with next_around(h) = opposite(prev(h)) visits v's outgoing halfedges
  /// counter-clockwise.
  Index vertex_halfedge(Index v) const { return halfedge_of_vertex_[v]; }
  Index next_around(Index h) const { return opposite(prev(h)); }
  /// The halfedge from u to v, or -1 when u and v are not adjacent. O(degree).
  Index find_halfedge(Index u, Index v) const;
  Index degree(Index v) const;

  // Geometry.
  Eigen::Vector3d position(Index v) const { return V_.row(v).transpose(); }
  Eigen::Vector3d face_normal(Index f) const;  // unit; zero for a zero-area face
  double face_area(Index f) const;
  double edge_length(Index e) const;
  double bounding_box_diagonal() const;

 private:
  MatrixX3d V_;
  MatrixX3i F_;
  MatrixX2i E_;
  std::string source_;
  std::vector<Index> opposite_, edge_of_halfedge_, halfedge_of_edge_, halfedge_of_vertex_;
};

}  // namespace homap
