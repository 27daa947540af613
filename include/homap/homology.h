#pragma once
// Homology bases (tree-cotree, Erickson & Whittlesey 2005) and algebraic intersection forms.
//
// Sign convention: Ω_ij = ω(a_i, a_j) counts +1 where a_j crosses a_i from a_i's right to its left (a_i pointing
// "forward", the surface normal "up"), i.e. ω(x, y) = +1 for the x-axis and y-axis of the plane. On a torus
// with a = longitude and b = meridian oriented so that the pair is positive, Ω = [[0, 1], [-1, 0]].
#include <Eigen/Core>
#include <vector>

#include "homap/surface.h"

namespace homap {

/// A closed, oriented edge loop: halfedges h_0..h_{k-1} with head(h_i) == tail(h_{i+1}) and
/// head(h_{k-1}) == tail(h_0). Loops may revisit vertices and edges.
using Loop = std::vector<Index>;
using MatrixXi = Eigen::Matrix<int, Eigen::Dynamic, Eigen::Dynamic>;

struct HomologyBasis {
  std::vector<Loop> loops;  ///< 2g loops whose classes form a basis of H1(S; Z)
  MatrixXi intersection_form;  ///< Ω_ij = ω(a_i, a_j): antisymmetric, unimodular
  Index root = -1;             ///< common vertex of tree-cotree loops; -1 for user-supplied loops
};

struct TreeCotreeOptions {
  Index root = -1;  ///< -1: the vertex closest to the centroid
};

/// Tree-cotree basis: shortest-path (Dijkstra, edge length) tree from the root, dual spanning tree chosen as a
/// maximum spanning tree of the dual graph weighted by the loop length each primal edge would close, and one
/// loop root -> u -> v -> root per remaining edge u -> v (oriented low -> high index), sorted by length.
/// Every loop starts at the root; the two tree paths may share a prefix, which the loop then traverses out and
/// back, so a loop (and its loop_vertices) can repeat vertices and edges. Throws InputError for a root out of
/// range. O(n log n).
HomologyBasis tree_cotree_basis(const Surface& s, const TreeCotreeOptions& options = {});

/// Checks 2g user loops (closed vertex sequences, first vertex not repeated) and computes Ω. Throws InputError
/// naming the loop and position when consecutive vertices are not adjacent, when the count is not 2g, or when
/// the loops do not form a basis of H1 (|det Ω| != 1).
HomologyBasis basis_from_vertex_loops(const Surface& s, const std::vector<std::vector<Index>>& vertex_loops);

/// Closed vertex sequence of a loop (first vertex not repeated).
std::vector<Index> loop_vertices(const Surface& s, const Loop& loop);
/// The loop through consecutive vertices (closing edge back to the first included). Throws InputError when two
/// consecutive vertices are not adjacent.
Loop loop_from_vertices(const Surface& s, const std::vector<Index>& vertices);

/// Edge coefficients of a loop as a 1-chain (|E| integers, edges oriented low -> high vertex index).
Eigen::VectorXi loop_chain(const Surface& s, const Loop& loop);
/// An integer closed 1-cochain η with Σ_e chain_a(e) η(e) = ω(a, loop) for every closed loop a
/// (the Poincaré dual of the loop, built from the loop pushed off to its left).
Eigen::VectorXi poincare_dual(const Surface& s, const Loop& loop);
/// Ω_ij = ω(loops_i, loops_j) for any closed edge loops (shared vertices and edges allowed).
MatrixXi intersection_form(const Surface& s, const std::vector<Loop>& loops);
/// Integer coordinates h of a closed loop's class in the basis: [c] = Σ_i h_i [a_i]. Computed from
/// intersection numbers: h = Ω⁻¹ (ω(a_k, c))_k.
/// Basis change: if C holds the coordinates of loops b_j in the basis a (column j = coordinates of b_j), then
/// Ω_b = Cᵀ Ω_a C.
Eigen::VectorXi homology_coordinates(const Surface& s, const HomologyBasis& basis, const Loop& c);

/// Exact inverse of a unimodular integer matrix (throws InputError when |det| != 1).
MatrixXi unimodular_inverse(const MatrixXi& A);
/// Exact determinant of a small integer matrix (fraction-free Bareiss elimination with 128-bit intermediates;
/// throws NumericalError instead of overflowing).
long long integer_determinant(const MatrixXi& A);

}  // namespace homap
