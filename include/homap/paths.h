#pragma once
// Homology-constrained shortest loops and paths (paper Sec. 6.4, 6.5) and transfer of homological data along an
// inferred homology map (Sec. 6.3).
//
// Method: the class of an edge path is read off by integer closed cochains, the Poincaré duals η_k of the basis
// loops (∮_c η_k = ω(c, a_k), supported next to a_k). A shortest path in a prescribed class is a shortest path on
// the homology cover, the graph with states (vertex, ∮ η ∈ Z^{2g}); only edges in the supports of the η_k change
// the period vector. Loops: one Dijkstra tree from (v, 0) serves as both halves of a bidirectional search to
// (v, Ωᵀh), because the deck transformation by Ωᵀh maps one half onto the other; it stops at half the loop
// length. Paths: A* whose consistent lower bound is the surface distance to the goal and, for each period still
// wrong, the detour through that cochain's support. Lengths are Euclidean edge lengths; the cover is infinite,
// so every search has a state budget.
//
// Conventions: a homology class is given by coordinates h in the basis, [c] = Σ_i h_i [a_i]. A homology map M
// (2g x 2g, `homology_map` in result.json) sends coordinates on A's basis to coordinates on B's basis; the
// cohomology map is M̄ = M⁻ᵀ.
#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "homap/homology.h"

namespace homap {

/// An open edge path: halfedges h_0..h_{k-1} with head(h_i) == tail(h_{i+1}) (empty for a path from a vertex
/// to itself of length zero).
using Path = std::vector<Index>;

/// Work counters of the searches (for benchmarks and diagnostics).
struct LoopSearchStats {
  std::size_t searches = 0;  ///< covering-graph searches run (one per start vertex)
  std::size_t states = 0;    ///< covering-graph states created, summed over searches
};

struct LoopSearchOptions {
  /// Used only when no start vertex is prescribed. Every loop in a class h != 0 crosses the support of some
  /// η_k, so it passes through a vertex of a vertex cover of that support: searching from all of them
  /// (max_starts = 0) gives the globally shortest loop in the class. max_starts > 0 searches from that many
  /// cover vertices spread out by farthest-point sampling (plus the basis root), which is much faster and
  /// usually, but not provably, optimal.
  int max_starts = 8;
  /// Budget of covering-graph states per call (summed over the start vertices of a loop search); exceeding it
  /// throws NumericalError instead of exhausting memory or time (each state costs about 40 bytes and a few µs;
  /// the states a loop search needs grow like the loop's length to the power 2g).
  std::size_t max_states = 20'000'000;
  /// When set, the searches add their work counters here.
  LoopSearchStats* stats = nullptr;
  /// When set (|E| finite values >= 0), the length of edge e is (*edge_lengths)[e] instead of its Euclidean
  /// length: shortest loops and paths for a cost per edge (e.g. a data-coherence weight).
  const std::vector<double>* edge_lengths = nullptr;
};

/// The integer data the searches use: Poincaré duals of the basis loops and the intersection form.
struct PeriodCochains {
  /// η as a sparse |E| x 2g integer matrix in CSR form: edge e has the entries (index[t], value[t]) for
  /// t in [offset[e], offset[e+1]), value = η_index(e) on e oriented low -> high vertex index.
  std::vector<Index> offset, index;
  std::vector<int> value;
  MatrixXi intersection_form;          ///< Ω of the basis
  MatrixXi intersection_form_inverse;  ///< Ω⁻¹, exact
  /// (∮_c η_k)_k for a class with coordinates h: ω(c, a_k) = (Ωᵀ h)_k.
  Eigen::VectorXi periods_of_class(const Eigen::VectorXi& h) const;
  /// The coordinates h of a class from its periods: h = Ω⁻ᵀ p (exact).
  Eigen::VectorXi class_of_periods(const Eigen::VectorXi& p) const;
};

/// Builds the cochains from `poincare_dual` of every basis loop. O(|E| + Σ |a_i|).
PeriodCochains period_cochains(const Surface& s, const HomologyBasis& basis);

/// (∮_path η_k)_k for any edge path (closed or open). For a closed loop c this is (ω(c, a_k))_k.
Eigen::VectorXi path_periods(const Surface& s, const PeriodCochains& cochains, const Path& path);

/// Total Euclidean length of an edge path.
double path_length(const Surface& s, const Path& path);

/// A shortest closed edge loop c with [c] = Σ_i h_i [basis.loops_i]. With `through` >= 0 the loop starts and ends
/// at that vertex and is a shortest such loop (exact). With through = -1 it is the shortest over the start
/// vertices chosen by `options.max_starts` (see LoopSearchOptions). h = 0 gives the empty loop. The loop may
/// revisit vertices (e.g. class 2a goes twice around a). The result is verified with homology_coordinates before
/// it is returned. Throws InputError for a wrong-sized h or a vertex out of range, NumericalError when the
/// state budget is exceeded.
Loop shortest_loop_in_class(const Surface& s, const HomologyBasis& basis, const Eigen::VectorXi& h,
                            Index through = -1, const LoopSearchOptions& options = {});
/// Same with precomputed cochains (for many queries on one surface).
Loop shortest_loop_in_class(const Surface& s, const HomologyBasis& basis, const PeriodCochains& cochains,
                            const Eigen::VectorXi& h, Index through = -1, const LoopSearchOptions& options = {});

/// A shortest edge path from `from` to `to` whose periods are prescribed: ∮_path η = Ωᵀ h, i.e. for any path q
/// from `from` to `to`, the closed loop path − q has class h − h_q with h_q = class_of_periods(path_periods(q)).
/// Fix a reference path q0 (e.g. the shortest path, h = relative_class(q0)) to read h as the class of
/// path − q0. Throws InputError for vertices out of range or a wrong-sized h, NumericalError on budget overrun.
Path shortest_path_in_class(const Surface& s, const HomologyBasis& basis, Index from, Index to,
                            const Eigen::VectorXi& h, const LoopSearchOptions& options = {});
/// h of a path in the sense of shortest_path_in_class: class_of_periods(path_periods(path)). For a closed loop
/// this equals homology_coordinates.
Eigen::VectorXi relative_class(const Surface& s, const PeriodCochains& cochains, const Path& path);

/// For each loop on A: h_A = homology_coordinates(a, basis_a, loop), h_B = M h_A, and a shortest loop on B in
/// class h_B (through = -1, `options`). Throws InputError when M is not 2g_B x 2g_A or the genera differ.
std::vector<Loop> transfer_loops(const Surface& a, const HomologyBasis& basis_a, const Surface& b,
                                 const HomologyBasis& basis_b, const MatrixXi& homology_map,
                                 const std::vector<Loop>& loops_on_a, const LoopSearchOptions& options = {});

/// Cohomology map M̄ = M⁻ᵀ of a homology map M (exact; InputError when M is not unimodular).
MatrixXi cohomology_map(const MatrixXi& homology_map);

/// Transfer of real cohomology coefficients (paper Sec. 6.3, e.g. a harmonic vector field Σ_j x_j α_j on A with
/// α the harmonic basis dual to basis_a). Returns y = M̄ x, the coefficients on B's dual basis of the class
/// whose periods along images match: ∮_{f(c)} β = ∮_c α for every cycle c. Columns of `x` are transferred
/// independently (2g x k).
Eigen::MatrixXd transfer_cohomology_coefficients(const MatrixXi& homology_map, const Eigen::MatrixXd& x);

/// Transfer of turning numbers along basis cycles (paper Fig. 10b): t_A(i) is the turning number of a field on A
/// along a_i. Turning numbers along cycles of a field without singularities are a linear function of the class,
/// i.e. a cohomology class; the field on B with the same turning number along f(c) for every c has
/// t_B = M⁻ᵀ t_A on B's basis cycles (so that Mᵀ t_B = t_A, the turning numbers along the images f(a_i)).
/// Note: this is the cohomology map, not M itself. Columns are transferred independently.
Eigen::MatrixXd transfer_turning_numbers(const MatrixXi& homology_map, const Eigen::MatrixXd& t_a);

/// Homology coordinates on B of the images of classes on A: M h_A (columns independently).
MatrixXi transfer_classes(const MatrixXi& homology_map, const MatrixXi& h_a);

}  // namespace homap
