#pragma once
// The mutable mesh a side's loops are grown on. Refinement splits edges in place, updating only the faces around
// the split edges (a rebuilt Surface per refinement cost half the time of the genus-8 bench pair), and carries the
// period cochains η and each face's place in the original face along. Converted once into the immutable
// RefinedSurface at the end. Trials (begin_trial / rollback) undo splits through a journal of overwritten entries.
#include <Eigen/Core>
#include <string>
#include <utility>
#include <vector>

#include "homap/cut_graph.h"
#include "homap/paths.h"

namespace homap::cut_detail {

class WorkMesh {
 public:
  /// The unrefined surface with the η of `cochains` (|E| x 2g, on edges oriented low -> high vertex index).
  WorkMesh(const Surface& s, const PeriodCochains& cochains);

  // The connectivity interface of Surface (halfedge h = 3 f + k from corner k to corner k + 1 of face f).
  Index num_vertices() const { return Index(position_.size()); }
  Index num_faces() const { return Index(F_.size() / 3); }
  Index num_edges() const { return Index(length_.size()); }
  Index num_halfedges() const { return Index(F_.size()); }
  static Index face(Index h) { return h / 3; }
  static Index next(Index h) { return h % 3 == 2 ? h - 2 : h + 1; }
  static Index prev(Index h) { return h % 3 == 0 ? h + 2 : h - 1; }
  Index tail(Index h) const { return F_[std::size_t(h)]; }
  Index head(Index h) const { return F_[std::size_t(next(h))]; }
  Index opposite(Index h) const { return opposite_[std::size_t(h)]; }
  Index edge(Index h) const { return edge_[std::size_t(h)]; }
  int sign(Index h) const { return tail(h) < head(h) ? 1 : -1; }
  /// Vertex k (0: the lower index) of edge e.
  Index edge_vertex(Index e, int k) const { return ends_[2 * std::size_t(e) + std::size_t(k)]; }
  Index vertex_halfedge(Index v) const { return out_[std::size_t(v)]; }
  Index next_around(Index h) const { return opposite(prev(h)); }
  Index find_halfedge(Index u, Index v) const;
  const Eigen::Vector3d& position(Index v) const { return position_[std::size_t(v)]; }
  double edge_length(Index e) const { return length_[std::size_t(e)]; }
  const std::string& source() const { return source_; }

  /// η: width() = 2g entries per edge.
  int width() const { return width_; }
  const int* eta(Index e) const { return eta_.data() + std::size_t(e) * std::size_t(width_); }
  bool eta_zero(Index e) const;
  /// η along halfedge h.
  Eigen::VectorXi along(Index h) const;

  /// Splits every flagged edge (|E| flags) at its midpoint and re-triangulates the faces around it (the patterns
  /// of split_edges in period_mesh.h). Old vertices keep their indices, new ones are appended in the order of
  /// their edges; a split face keeps its index for its first piece, the others are appended. η is carried exactly
  /// (each new edge gets the difference of a potential of η inside its parent face). Throws NumericalError, the
  /// mesh unchanged, when a new triangle has an angle below limits::kMinAngle.
  void split_edges(const std::vector<char>& split);

  /// Trials nest: rollback() undoes every split since the matching begin_trial(), commit() keeps them (in the
  /// enclosing trial, if any).
  void begin_trial();
  void commit();
  void rollback();

  /// The refined surface (one Surface construction).
  RefinedSurface refined_surface() const;

 private:
  struct Checkpoint {
    std::size_t vertices, faces, edges, journal, face_journal;
  };
  enum Array : unsigned char { kFace, kOpposite, kEdge, kOut, kEnds, kEdgeHalfedge };
  struct Entry {
    Array array;
    Index index, value;
  };
  struct FaceEntry {
    Index face, original_face;
    Eigen::Matrix3d coordinates;
  };
  std::vector<Index>& array(Array a);
  void set(Array a, std::size_t i, Index value);

  std::string source_;
  Index original_vertices_ = 0;
  int width_ = 0;
  std::vector<Eigen::Vector3d> position_;
  std::vector<Index> F_, opposite_, edge_, out_, ends_, edge_halfedge_;
  std::vector<double> length_;
  std::vector<int> eta_;
  std::vector<Index> original_face_;
  std::vector<Eigen::Matrix3d> coordinates_;
  std::vector<Index> slot_;  ///< scratch, per face: its position in the current split's list (-1: not split)
  std::vector<Checkpoint> trials_;
  std::vector<Entry> journal_;
  std::vector<FaceEntry> face_journal_;
};

/// (Σ η)_k along a closed vertex sequence (closing edge included).
Eigen::VectorXi loop_periods(const WorkMesh& m, const std::vector<Index>& loop);

}  // namespace homap::cut_detail
