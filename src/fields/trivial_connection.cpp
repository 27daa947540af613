// Design of an n-direction field with prescribed singularities and turning numbers: the trivial connection of
// minimum weighted norm (Crane, Desbrun, Schröder 2010), one sparse SPD solve, then transport over a dual tree.
#include <Eigen/Sparse>
#include <string>

#include "fields/connection.h"
#include "homap/error.h"
#include "homap/fields.h"
#include "homap/operators.h"

namespace homap {
using namespace fields_detail;

DirectionField design_direction_field(const Surface& s, const HomologyBasis& basis, int n,
                                      const Eigen::VectorXi& vertex_index, const Eigen::VectorXi& turning_numbers,
                                      double angle0) {
  check_symmetry(n);
  const Index nv = s.num_vertices(), ne = s.num_edges(), k = Index(basis.loops.size());
  if (vertex_index.size() != nv)
    throw InputError("singularities: " + std::to_string(vertex_index.size()) + " vertex indices, the surface has " +
                     std::to_string(nv) + " vertices");
  if (turning_numbers.size() != k)
    throw InputError("turning numbers: " + std::to_string(turning_numbers.size()) + " values, the basis has " +
                     std::to_string(k) + " loops (2g)");
  if (!std::isfinite(angle0)) throw InputError("direction of face 0 is not finite");
  long long total = 0;
  for (Index v = 0; v < nv; ++v) total += vertex_index[v];
  if (total != (long long)n * s.euler_characteristic())
    throw InputError("singularities: the indices sum to " + std::to_string(total) + "/" + std::to_string(n) +
                     ", but Poincaré–Hopf needs χ = " + std::to_string(s.euler_characteristic()) + " (" +
                     std::to_string(n * s.euler_characteristic()) + "/" + std::to_string(n) + ")");

  const Connection c = levi_civita(s);
  // Per-face angles show a rotation across a dual edge only modulo 2π/n: a cone whose rotation, shared by the d
  // dual edges around it, exceeds π/n per edge cannot be represented (docs/fields.md "Limits").
  for (Index v = 0; v < nv; ++v)
    if (vertex_index[v] != 0 && std::abs(2 * M_PI * vertex_index[v] - n * c.defect[v]) >= M_PI * s.degree(v))
      throw InputError("singularities: vertex " + std::to_string(v) + " (degree " + std::to_string(s.degree(v)) +
                       ") cannot carry index " + std::to_string(vertex_index[v]) + "/" + std::to_string(n) +
                       ": the field would turn by more than π/n across a dual edge; spread it over several vertices");
  const DualGenerators generators = dual_generators(s, basis, c);
  const Eigen::VectorXi generator_turning =
      k ? Eigen::VectorXi(generators.classes.transpose() * turning_numbers) : Eigen::VectorXi(0);

  // Rows: the dual cycle around every vertex but the last (the rows sum to zero) and the generators.
  const Index rows = nv - 1 + k;
  std::vector<Eigen::Triplet<double>> triplets;
  Eigen::VectorXd rhs(rows);
  const auto add_row = [&](Index r, const std::vector<Index>& crossings) {
    for (const Index x : crossings) triplets.emplace_back(r, s.edge(x), double(s.sign(x)));
  };
  for (Index v = 0; v < nv - 1; ++v) {
    add_row(v, crossings_around(s, v));
    rhs[v] = 2 * M_PI * vertex_index[v] / n - c.defect[v];
  }
  for (Index j = 0; j < k; ++j) {
    add_row(nv - 1 + j, generators.cycles[size_t(j)].crossings);
    rhs[nv - 1 + j] = 2 * M_PI * generator_turning[j] / n + generators.cycles[size_t(j)].curvature;
  }
  SparseMatrix C(rows, ne);
  C.setFromTriplets(triplets.begin(), triplets.end());
  // Minimum-norm x = Cᵀ (C Cᵀ)⁻¹ b. Unweighted, as in Crane et al.: a Dirichlet weight |e| / |e*| concentrates the
  // rotation on few dual edges of anisotropic meshes, beyond what per-face angles can show (measured).
  const SparseMatrix normal = C * SparseMatrix(C.transpose());
  const PositiveDefiniteSolver solver(normal);
  const Eigen::VectorXd x = C.transpose() * solver.solve(rhs);

  DirectionField field;
  double residual = (C * x - rhs).cwiseAbs().maxCoeff();
  {  // the dropped row
    double around = c.defect[nv - 1] - 2 * M_PI * vertex_index[nv - 1] / n;
    for (const Index y : crossings_around(s, nv - 1)) around += s.sign(y) * x[s.edge(y)];
    residual = std::max(residual, std::abs(around));
  }
  field.connection_residual = residual;

  // Transport over a BFS dual tree with the adjusted connection ρ + x.
  field.angles = Eigen::VectorXd::Constant(s.num_faces(), std::nan(""));
  std::vector<Index> queue{0};
  field.angles[0] = angle0;
  for (size_t q = 0; q < queue.size(); ++q) {
    const Index f = queue[q];
    for (int i = 0; i < 3; ++i) {
      const Index h = 3 * f + i, g = Surface::face(s.opposite(h));
      if (!std::isnan(field.angles[g])) continue;
      field.angles[g] = wrap_angle(field.angles[f] + s.sign(h) * (c.rho[s.edge(h)] + x[s.edge(h)]));
      queue.push_back(g);
    }
  }
  field.analysis = analyze(s, c, generators, field.angles, n);
  for (Index v = 0; v < nv; ++v)
    if (field.analysis.vertex_index[v] != vertex_index[v]) field.unrealized.push_back(v);
  field.turning_realized = field.analysis.turning_numbers == turning_numbers;
  return field;
}

DirectionFieldTransfer transfer_direction_field(const Surface& a, const HomologyBasis& basis_a, const Surface& b,
                                                const HomologyBasis& basis_b, const MatrixXi& homology_map,
                                                const Eigen::VectorXd& angles_a, int n,
                                                const std::vector<Index>& vertex_image) {
  if (a.genus() != b.genus())
    throw InputError("genus mismatch: A has genus " + std::to_string(a.genus()) + ", B has genus " +
                     std::to_string(b.genus()));
  const Index k = Index(basis_a.loops.size());
  if (homology_map.rows() != Index(basis_b.loops.size()) || homology_map.cols() != k)
    throw InputError("homology map is " + std::to_string(homology_map.rows()) + " x " +
                     std::to_string(homology_map.cols()) + " for bases of " + std::to_string(k) + " and " +
                     std::to_string(basis_b.loops.size()) + " loops");
  if (Index(vertex_image.size()) != a.num_vertices())
    throw InputError("vertex image: " + std::to_string(vertex_image.size()) + " entries, A has " +
                     std::to_string(a.num_vertices()) + " vertices");
  DirectionFieldTransfer out;
  out.on_a = analyze_direction_field(a, basis_a, angles_a, n);
  out.vertex_index_b = Eigen::VectorXi::Zero(b.num_vertices());
  for (Index v = 0; v < a.num_vertices(); ++v) {
    if (out.on_a.vertex_index[v] == 0) continue;
    const Index w = vertex_image[size_t(v)];
    if (w < 0 || w >= b.num_vertices())
      throw InputError("singular vertex " + std::to_string(v) + " of A (index " +
                       std::to_string(out.on_a.vertex_index[v]) + "/" + std::to_string(n) +
                       ") has no image vertex on B (the map leaves it out)");
    out.vertex_index_b[w] += out.on_a.vertex_index[v];
  }
  out.turning_numbers_b = k ? Eigen::VectorXi(cohomology_map(homology_map) * out.on_a.turning_numbers)
                            : Eigen::VectorXi(0);
  out.on_b = design_direction_field(b, basis_b, n, out.vertex_index_b, out.turning_numbers_b);
  return out;
}

}  // namespace homap
