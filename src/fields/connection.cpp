// Levi-Civita transport between faces (unfolding across the shared edge) and tree-cotree dual generators.
#include "fields/connection.h"

#include <string>

#include "homap/error.h"
#include "homap/fields.h"

namespace homap::fields_detail {
namespace {

// Angle of halfedge h's direction in the frame of its face.
double halfedge_angle(const Surface& s, const MatrixX3d& e1, const MatrixX3d& e2, Index h) {
  const Eigen::Vector3d d = s.position(s.head(h)) - s.position(s.tail(h));
  const Index f = Surface::face(h);
  return std::atan2(d.dot(e2.row(f).transpose()), d.dot(e1.row(f).transpose()));
}

Eigen::Vector3d centroid(const Surface& s, Index f) {
  return (s.position(s.F()(f, 0)) + s.position(s.F()(f, 1)) + s.position(s.F()(f, 2))) / 3;
}

Eigen::Vector3d midpoint(const Surface& s, Index h) { return (s.position(s.tail(h)) + s.position(s.head(h))) / 2; }

double direction_angle(const MatrixX3d& e1, const MatrixX3d& e2, Index f, const Eigen::Vector3d& d) {
  return std::atan2(d.dot(e2.row(f).transpose()), d.dot(e1.row(f).transpose()));
}

double crossing_rho(const Surface& s, const Connection& c, Index h) { return s.sign(h) * c.rho[s.edge(h)]; }

}  // namespace

Connection levi_civita(const Surface& s) {
  MatrixX3d e1, e2;
  face_frames(s, e1, e2);
  Connection c;
  c.rho.resize(s.num_edges());
  c.weight.resize(s.num_edges());
  for (Index e = 0; e < s.num_edges(); ++e) {
    const Index h = s.edge_halfedge(e), o = s.opposite(h);
    // The edge direction is angle φ(h) in f and φ(o) + π in g; transport keeps the angle to the edge.
    c.rho[e] = wrap_angle(halfedge_angle(s, e1, e2, o) + M_PI - halfedge_angle(s, e1, e2, h));
    const double dual = (centroid(s, Surface::face(h)) - centroid(s, Surface::face(o))).norm();
    c.weight[e] = s.edge_length(e) / std::max(dual, 1e-300);
  }
  c.defect = Eigen::VectorXd::Constant(s.num_vertices(), 2 * M_PI);
  for (Index h = 0; h < s.num_halfedges(); ++h) {
    const Eigen::Vector3d u = s.position(s.head(h)) - s.position(s.tail(h));
    const Eigen::Vector3d w = s.position(s.tail(Surface::prev(h))) - s.position(s.tail(h));
    c.defect[s.tail(h)] -= std::atan2(u.cross(w).norm(), u.dot(w));
  }
  return c;
}

std::vector<Index> crossings_around(const Surface& s, Index v) {
  std::vector<Index> out;
  const Index start = s.vertex_halfedge(v);
  Index h = start;
  do {
    out.push_back(Surface::prev(h));
    h = s.next_around(h);
  } while (h != start);
  return out;
}

DualGenerators dual_generators(const Surface& s, const HomologyBasis& basis, const Connection& connection) {
  const Index nv = s.num_vertices(), nf = s.num_faces(), ne = s.num_edges();
  std::vector<char> primal_tree(size_t(ne), 0), dual_tree(size_t(ne), 0);
  {  // BFS primal spanning tree
    std::vector<char> seen(size_t(nv), 0);
    std::vector<Index> queue{0};
    seen[0] = 1;
    for (size_t q = 0; q < queue.size(); ++q) {
      const Index start = s.vertex_halfedge(queue[q]);
      Index h = start;
      do {
        if (!seen[size_t(s.head(h))]) {
          seen[size_t(s.head(h))] = 1;
          primal_tree[size_t(s.edge(h))] = 1;
          queue.push_back(s.head(h));
        }
        h = s.next_around(h);
      } while (h != start);
    }
  }
  // BFS dual spanning tree avoiding primal tree edges; up[f] = the crossing from f to its parent.
  std::vector<Index> up(size_t(nf), -1), depth(size_t(nf), -1);
  {
    std::vector<Index> queue{0};
    depth[0] = 0;
    for (size_t q = 0; q < queue.size(); ++q) {
      const Index f = queue[q];
      for (int k = 0; k < 3; ++k) {
        const Index h = 3 * f + k, o = s.opposite(h), g = Surface::face(o);
        if (primal_tree[size_t(s.edge(h))] || depth[size_t(g)] >= 0) continue;
        depth[size_t(g)] = depth[size_t(f)] + 1;
        up[size_t(g)] = o;
        dual_tree[size_t(s.edge(h))] = 1;
        queue.push_back(g);
      }
    }
  }
  MatrixX3d e1, e2;
  face_frames(s, e1, e2);
  std::vector<Eigen::VectorXi> chains;
  for (const Loop& loop : basis.loops) chains.push_back(loop_chain(s, loop));
  const Index k = Index(basis.loops.size());

  DualGenerators out;
  Eigen::MatrixXi omega_columns(k, 0);
  for (Index e = 0; e < ne; ++e) {
    if (primal_tree[size_t(e)] || dual_tree[size_t(e)]) continue;
    const Index c = s.edge_halfedge(e);
    Index f = Surface::face(c), g = Surface::face(s.opposite(c));
    // Cycle: g up to the common ancestor, down to f, then across c back to g.
    std::vector<Index> from_g, from_f;
    while (f != g) {
      if (depth[size_t(g)] >= depth[size_t(f)]) {
        from_g.push_back(up[size_t(g)]);
        g = Surface::face(s.opposite(up[size_t(g)]));
      } else {
        from_f.push_back(up[size_t(f)]);
        f = Surface::face(s.opposite(up[size_t(f)]));
      }
    }
    DualCycle cycle;
    cycle.crossings = from_g;
    for (auto it = from_f.rbegin(); it != from_f.rend(); ++it) cycle.crossings.push_back(s.opposite(*it));
    cycle.crossings.push_back(c);
    const size_t m = cycle.crossings.size();
    // Tangent in each face: from the entry edge's midpoint to the exit edge's midpoint.
    std::vector<double> tau(m);
    for (size_t i = 0; i < m; ++i) {
      const Index exit = cycle.crossings[i], entry = s.opposite(cycle.crossings[(i + m - 1) % m]);
      const Eigen::Vector3d d = midpoint(s, exit) - midpoint(s, entry);
      if (d.norm() == 0 || entry == exit) throw NumericalError("dual generator: degenerate tangent");
      tau[i] = direction_angle(e1, e2, Surface::face(exit), d);
    }
    for (size_t i = 0; i < m; ++i)
      cycle.curvature += wrap_angle(tau[(i + 1) % m] - tau[i] - crossing_rho(s, connection, cycle.crossings[i]));
    // ω(a_j, ℓ): ℓ crossing c goes from the left of c to its right.
    Eigen::VectorXi omega(k);
    for (Index j = 0; j < k; ++j) {
      int total = 0;
      for (const Index x : cycle.crossings) total -= chains[size_t(j)][s.edge(x)] * s.sign(x);
      omega[j] = total;
    }
    omega_columns.conservativeResize(k, omega_columns.cols() + 1);
    omega_columns.col(omega_columns.cols() - 1) = omega;
    out.cycles.push_back(std::move(cycle));
  }
  if (Index(out.cycles.size()) != k)
    throw InputError("dual generators: " + std::to_string(out.cycles.size()) + " found for a basis of " +
                     std::to_string(k) + " loops (basis from another surface?)");
  if (k == 0) {
    out.classes = out.classes_inverse = MatrixXi(0, 0);
    return out;
  }
  out.classes = unimodular_inverse(basis.intersection_form) * omega_columns;
  if (std::abs(integer_determinant(out.classes)) != 1)
    throw NumericalError("dual generators do not form a homology basis (|det| != 1)");
  out.classes_inverse = unimodular_inverse(out.classes);
  return out;
}

}  // namespace homap::fields_detail
