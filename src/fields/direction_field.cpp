// Reading an n-direction field: rotation across dual edges relative to Levi-Civita transport, vertex indices,
// turning numbers along the dual generators and, by linearity, along the basis loops.
#include <string>

#include "fields/connection.h"
#include "homap/error.h"
#include "homap/fields.h"

namespace homap {

using fields_detail::wrap_angle;

std::vector<Index> DirectionFieldAnalysis::singularities() const {
  std::vector<Index> out;
  for (Index v = 0; v < vertex_index.size(); ++v)
    if (vertex_index[v] != 0) out.push_back(v);
  return out;
}

namespace fields_detail {

void check_symmetry(int n) {
  if (n != 1 && n != 2 && n != 4)
    throw InputError("direction field symmetry n = " + std::to_string(n) + ": expected 1 (vectors), 2 (lines) or 4 "
                     "(crosses)");
}

int nearest_integer(double x, const char* what) {
  const double r = std::round(x);
  if (!std::isfinite(x) || std::abs(x - r) > 1e-6 || std::abs(r) > 1e9)
    throw NumericalError(std::string(what) + " is not an integer (" + std::to_string(x) + ")");
  return int(r);
}

DirectionFieldAnalysis analyze(const Surface& s, const Connection& c, const DualGenerators& generators,
                               const Eigen::VectorXd& angles, int n) {
  DirectionFieldAnalysis out;
  out.n = n;
  Eigen::VectorXd delta(s.num_edges());
  for (Index e = 0; e < s.num_edges(); ++e) {
    const Index h = s.edge_halfedge(e);
    delta[e] = wrap_angle(n * (angles[Surface::face(s.opposite(h))] - angles[Surface::face(h)] - c.rho[e]));
    out.dirichlet_energy += c.weight[e] * (delta[e] / n) * (delta[e] / n);
    out.rotation_norm += (delta[e] / n) * (delta[e] / n);
  }
  const auto along = [&](Index x) { return s.sign(x) * delta[s.edge(x)]; };
  out.vertex_index.resize(s.num_vertices());
  for (Index v = 0; v < s.num_vertices(); ++v) {
    double total = n * c.defect[v];
    for (const Index x : crossings_around(s, v)) total += along(x);
    out.vertex_index[v] = nearest_integer(total / (2 * M_PI), "vertex index");
  }
  const Index k = Index(generators.cycles.size());
  out.generator_turning_numbers.resize(k);
  for (Index j = 0; j < k; ++j) {
    const DualCycle& cycle = generators.cycles[size_t(j)];
    double total = -n * cycle.curvature;
    for (const Index x : cycle.crossings) total += along(x);
    out.generator_turning_numbers[j] = nearest_integer(total / (2 * M_PI), "turning number");
  }
  // T_gen = Hᵀ t (H: classes of the generators), so t = H⁻ᵀ T_gen.
  out.turning_numbers = k ? Eigen::VectorXi(generators.classes_inverse.transpose() * out.generator_turning_numbers)
                          : Eigen::VectorXi(0);
  return out;
}

}  // namespace fields_detail

DirectionFieldAnalysis analyze_direction_field(const Surface& s, const HomologyBasis& basis,
                                               const Eigen::VectorXd& angles, int n) {
  fields_detail::check_symmetry(n);
  if (angles.size() != s.num_faces())
    throw InputError("direction field: " + std::to_string(angles.size()) + " angles, the surface has " +
                     std::to_string(s.num_faces()) + " faces (one angle per face)");
  for (Index f = 0; f < angles.size(); ++f)
    if (!std::isfinite(angles[f])) throw InputError("direction field: face " + std::to_string(f) + " is not finite");
  const fields_detail::Connection c = fields_detail::levi_civita(s);
  return fields_detail::analyze(s, c, fields_detail::dual_generators(s, basis, c), angles, n);
}

}  // namespace homap
