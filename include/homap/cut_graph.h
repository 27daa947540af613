#pragma once
// Compatible cut graphs (paper Sec. 6.4, Fig. 15): systems of 2g simple loops through a root on A and on B that
// meet only at the root, leave and enter it in the same cyclic order on both surfaces, cut each surface into one
// disk with the same boundary word, and (with the homology constraint) have classes M h_k on B where h_k are
// the classes of A's loops. Method, guarantees and limits: docs/homeomorphism.md.
#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <vector>

#include "homap/homology.h"
#include "homap/maps.h"
#include "homap/surface.h"

namespace homap {

/// A refinement of an original surface by edge splits: vertices 0..original_vertices-1 are the original ones
/// (same indices, same positions), new vertices are appended. Every refined face lies inside one original face.
struct RefinedSurface {
  Surface surface;
  Index original_vertices = 0;
  std::vector<Index> original_face;                 ///< per refined face: the original face containing it
  std::vector<Eigen::Matrix3d> corner_coordinates;  ///< per refined face: row k = barycentric coordinates of
                                                    ///< corner k in its original face's corners (file order)
  /// A point (barycentric w0, w1, w2 on refined face f's corners) as a point of the original surface.
  SurfacePoint original_point(Index f, const Eigen::Vector3d& w) const;
  /// Where vertex v of the refined mesh lies on the original surface.
  SurfacePoint original_point_of_vertex(Index v) const;
};

/// The unrefined surface as a RefinedSurface (identity correspondence).
RefinedSurface unrefined(const Surface& s);

/// The default root: the vertex closest to the centroid of the vertices (as tree_cotree_basis).
Index default_root(const Surface& s);

struct CutGraphOptions {
  Index root_a = -1;  ///< -1: the vertex of A closest to its centroid (as tree_cotree_basis)
  Index root_b = -1;  ///< -1: the vertex of B closest to root_a's position
  /// true: B's loop k lies in class M h_k. false (the paper's comparison, Fig. 15a): B's loop k is the shortest
  /// loop in any non-zero class with the same cyclic order at the root, so its class need not be M h_k.
  bool homology_constraint = true;
  std::size_t max_states = 30'000'000;  ///< homology-cover states per loop search (NumericalError beyond)
};

/// One side's cut graph: loops on the refined surface.
struct LoopSystem {
  RefinedSurface mesh;
  Index root = -1;
  /// 2g closed vertex sequences starting at the root (root not repeated), simple, pairwise meeting only at
  /// the root.
  std::vector<std::vector<Index>> loops;
  MatrixXi classes;  ///< column k: homology coordinates of loop k in the side's basis
  /// Cyclic order (counter-clockwise) of the loop ends at the root, starting with loop 0's outgoing end:
  /// +(k+1) = loop k leaves, −(k+1) = loop k returns.
  std::vector<int> rotation;
  /// Sides of the cut disk's boundary in order (interior on the left), starting at the side that runs along
  /// loop 0 forward: +(k+1) = loop k forward, −(k+1) = backward.
  std::vector<int> boundary_word;
  Index vertices_added() const { return mesh.surface.num_vertices() - mesh.original_vertices; }
};

struct CompatibleCutGraphs {
  LoopSystem a, b;
  MatrixXi homology_map;        ///< M as given
  bool homology_constrained = true;
  /// Class of B's loops in the input's M sense: classes_b = M classes_a when constrained (verified).
  bool classes_match = true;
};

/// Builds and verifies compatible cut graphs. A's loops are grown one after another on A cut along the previous
/// ones, each the shortest loop through root_a whose class is independent of the earlier ones and whose ends
/// separate an earlier loop's (a greedy system of loops); B's loops are grown the same way in the classes
/// M h_k, each from and to the corner sectors at root_b that reproduce A's cyclic order.
/// Where the mesh is too coarse for disjoint loops, edges are split (see docs/homeomorphism.md). Throws
/// InputError for genus mismatch, a wrong-sized or non-symplectic M, roots out of range; NumericalError when
/// a search exceeds its budget or a verification fails (each side one disk with χ = 1 and one boundary loop,
/// equal boundary words, B's classes = M A's classes when constrained).
CompatibleCutGraphs compatible_cut_graphs(const Surface& a, const HomologyBasis& basis_a, const Surface& b,
                                          const HomologyBasis& basis_b, const MatrixXi& homology_map,
                                          const CutGraphOptions& options = {});

/// A surface cut open along edges: a triangulated topological disk if the cut is a cut graph.
struct CutDisk {
  std::vector<Index> vertex;             ///< disk vertex -> surface vertex
  std::vector<std::array<Index, 3>> faces;  ///< same order and corner order as the surface's faces
  std::vector<Index> boundary;           ///< boundary disk vertices in order, interior on the left
  std::vector<Index> boundary_halfedge;  ///< surface halfedge of boundary[i] -> boundary[i+1]
  int euler_characteristic = 0;
  int boundary_loops = 0;
};
/// Cuts `s` along the edges flagged in `cut` (|E| entries). O(n).
CutDisk cut_along(const Surface& s, const std::vector<char>& cut);

}  // namespace homap
