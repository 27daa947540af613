#pragma once
// Internals of the direction-field stage: the Levi-Civita connection on dual edges and the dual generators.
// Dual edge of edge e is oriented from face(edge_halfedge(e)) to face(opposite(edge_halfedge(e))); a crossing is
// a halfedge c, read as the step from face(c) to face(opposite(c)), with sign(c) relative to that orientation.
#include <Eigen/Core>
#include <cmath>
#include <vector>

#include "homap/fields.h"
#include "homap/homology.h"

namespace homap::fields_detail {

/// a mod 2π in [−π, π].
inline double wrap_angle(double a) { return a - 2 * M_PI * std::round(a / (2 * M_PI)); }

struct Connection {
  Eigen::VectorXd rho;     ///< |E|: transport angle across each dual edge, θ_g = θ_f + ρ_e (wrapped)
  Eigen::VectorXd defect;  ///< |V|: angle defect K_v = 2π − Σ corner angles (Σ = 2π χ)
  Eigen::VectorXd weight;  ///< |E|: w_e = |e| / |c_f − c_g| > 0
};
Connection levi_civita(const Surface& s);

/// Halfedges crossed around vertex v, counter-clockwise: prev(h) for every outgoing h.
std::vector<Index> crossings_around(const Surface& s, Index v);

/// A simple closed dual cycle: crossings c_0..c_{m−1} with face(opposite(c_i)) == face(c_{i+1}).
struct DualCycle {
  std::vector<Index> crossings;
  double curvature = 0;  ///< Σ κ_i: rotation of the cycle's tangent relative to transport (geodesic curvature)
};
struct DualGenerators {
  std::vector<DualCycle> cycles;  ///< 2g cycles, a basis of H1
  MatrixXi classes;               ///< column j: coordinates of cycle j in the primal basis
  MatrixXi classes_inverse;       ///< exact
};
/// Tree-cotree generators of the dual graph (BFS primal tree from vertex 0, BFS dual tree from face 0), their
/// tangent curvature and their classes in `basis` (from signed crossings with the basis loops).
DualGenerators dual_generators(const Surface& s, const HomologyBasis& basis, const Connection& connection);

/// InputError unless n is 1, 2 or 4.
void check_symmetry(int n);
/// The analysis of per-face angles with precomputed connection and generators.
DirectionFieldAnalysis analyze(const Surface& s, const Connection& c, const DualGenerators& generators,
                               const Eigen::VectorXd& angles, int n);

}  // namespace homap::fields_detail
