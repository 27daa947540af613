#include "homap/homology.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <queue>
#include <string>
#include <utility>

#include "common/union_find.h"
#include "homap/error.h"

namespace homap {
namespace {

using Wide = __int128;

Index closest_to_centroid(const Surface& s) {
  const Eigen::RowVector3d centroid = s.V().colwise().mean();
  Index best = 0;
  (s.V().rowwise() - centroid).rowwise().squaredNorm().minCoeff(&best);
  return best;
}

// Shortest-path tree: parent_halfedge[v] runs from v's parent to v (-1 at the root).
struct ShortestPathTree {
  std::vector<double> distance;
  std::vector<Index> parent_halfedge;
};

ShortestPathTree dijkstra(const Surface& s, Index root, const std::vector<double>& edge_length) {
  const Index n = s.num_vertices();
  ShortestPathTree tree{std::vector<double>(n, std::numeric_limits<double>::infinity()), std::vector<Index>(n, -1)};
  using Item = std::pair<double, Index>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  tree.distance[root] = 0;
  queue.emplace(0.0, root);
  std::vector<char> done(n, 0);
  while (!queue.empty()) {
    const auto [d, u] = queue.top();
    queue.pop();
    if (done[u]) continue;
    done[u] = 1;
    const Index h0 = s.vertex_halfedge(u);
    Index h = h0;
    do {
      const Index v = s.head(h);
      const double dv = d + edge_length[s.edge(h)];
      if (dv < tree.distance[v]) {
        tree.distance[v] = dv;
        tree.parent_halfedge[v] = h;
        queue.emplace(dv, v);
      }
      h = s.next_around(h);
    } while (h != h0);
  }
  return tree;
}

void check_loop(const Surface& s, const Loop& loop, const char* what) {
  if (loop.empty()) throw InputError(std::string(what) + ": empty loop");
  for (size_t i = 0; i < loop.size(); ++i) {
    const Index h = loop[i], g = loop[(i + 1) % loop.size()];
    if (h < 0 || h >= s.num_halfedges())
      throw InputError(std::string(what) + ": halfedge " + std::to_string(h) + " at position " + std::to_string(i) +
                       " is out of range");
    if (g < 0 || g >= s.num_halfedges() || s.head(h) != s.tail(g))
      throw InputError(std::string(what) + ": halfedges at positions " + std::to_string(i) + " and " +
                       std::to_string((i + 1) % loop.size()) + " are not consecutive");
  }
}

// Adds the Poincaré dual of `loop` (scaled by `factor`) to `dual`. At each vertex the loop passes through
// (h_in arriving, h_out leaving), the pushed-off curve sweeps clockwise through the left wedge, i.e. across the
// outgoing halfedges strictly between h_out and opposite(h_in) counter-clockwise. Crossing an outgoing halfedge
// that way goes from its left to its right: -1 on the halfedge, -sign(h) on its edge.
template <class Dual>
void add_poincare_dual(const Surface& s, const Loop& loop, int factor, Dual& dual) {
  for (size_t i = 0; i < loop.size(); ++i) {
    const Index h_in = loop[(i + loop.size() - 1) % loop.size()], h_out = loop[i];
    const Index stop = s.opposite(h_in);
    for (Index h = s.next_around(h_out); h != stop; h = s.next_around(h)) dual[s.edge(h)] -= factor * s.sign(h);
  }
}

int pair_chain_with(const Surface& s, const Loop& loop, const std::vector<int>& cochain) {
  long long sum = 0;
  for (const Index h : loop) sum += s.sign(h) * cochain[s.edge(h)];
  return int(sum);
}

Wide checked_mul(Wide a, Wide b) {
  Wide r;
  if (__builtin_mul_overflow(a, b, &r))
    throw NumericalError("exact integer elimination overflowed 128 bits (matrix entries too large)");
  return r;
}
Wide checked_sub(Wide a, Wide b) {
  Wide r;
  if (__builtin_sub_overflow(a, b, &r))
    throw NumericalError("exact integer elimination overflowed 128 bits (matrix entries too large)");
  return r;
}

// Forward Bareiss elimination of the first n columns of the n x cols matrix M (fraction-free: every entry stays an
// integer minor of the input, so the divisions are exact). Returns det of the leading n x n block, 0 if singular.
Wide bareiss_forward(std::vector<std::vector<Wide>>& M, Index n) {
  const Index cols = n == 0 ? 0 : Index(M[0].size());
  Wide previous = 1;
  int sign = 1;
  for (Index k = 0; k < n; ++k) {
    Index pivot = k;
    while (pivot < n && M[pivot][k] == 0) ++pivot;
    if (pivot == n) return 0;
    if (pivot != k) {
      std::swap(M[pivot], M[k]);
      sign = -sign;
    }
    for (Index i = k + 1; i < n; ++i) {
      for (Index j = k + 1; j < cols; ++j)
        M[i][j] = checked_sub(checked_mul(M[k][k], M[i][j]), checked_mul(M[i][k], M[k][j])) / previous;
      M[i][k] = 0;
    }
    previous = M[k][k];
  }
  return sign * previous;
}

}  // namespace

HomologyBasis tree_cotree_basis(const Surface& s, const TreeCotreeOptions& options) {
  const Index n = s.num_vertices(), ne = s.num_edges();
  const Index root = options.root < 0 ? closest_to_centroid(s) : options.root;
  if (root >= n)
    throw InputError(s.source() + (s.source().empty() ? "" : ": ") + "root vertex " + std::to_string(root) +
                     " is out of range [0, " + std::to_string(n) + ")");
  std::vector<double> length(ne);
  for (Index e = 0; e < ne; ++e) length[e] = s.edge_length(e);
  const ShortestPathTree tree = dijkstra(s, root, length);
  std::vector<char> in_tree(ne, 0);
  for (Index v = 0; v < n; ++v)
    if (tree.parent_halfedge[v] >= 0) in_tree[s.edge(tree.parent_halfedge[v])] = 1;

  // Maximum spanning tree of the dual graph (Kruskal): the long loops get absorbed into the cotree, so the
  // 2g edges left over close the shortest loops.
  struct Candidate {
    double loop_length;
    Index edge;
  };
  std::vector<Candidate> candidates;
  candidates.reserve(size_t(ne - n + 1));
  for (Index e = 0; e < ne; ++e)
    if (!in_tree[e]) candidates.push_back({tree.distance[s.E()(e, 0)] + length[e] + tree.distance[s.E()(e, 1)], e});
  std::sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) {
    return a.loop_length != b.loop_length ? a.loop_length > b.loop_length : a.edge < b.edge;
  });
  UnionFind faces(s.num_faces());
  std::vector<Candidate> generators;
  for (const Candidate& c : candidates) {
    const Index h = s.edge_halfedge(c.edge);
    if (!faces.unite(Surface::face(h), Surface::face(s.opposite(h)))) generators.push_back(c);
  }
  if (Index(generators.size()) != 2 * s.genus())
    throw NumericalError("tree-cotree: " + std::to_string(generators.size()) + " generator edges, expected 2g = " +
                         std::to_string(2 * s.genus()));
  std::sort(generators.begin(), generators.end(), [](const Candidate& a, const Candidate& b) {
    return a.loop_length != b.loop_length ? a.loop_length < b.loop_length : a.edge < b.edge;
  });

  HomologyBasis basis;
  basis.root = root;
  for (const Candidate& c : generators) {
    const Index h = s.edge_halfedge(c.edge);
    Loop loop;
    for (Index v = s.tail(h); v != root; v = s.tail(tree.parent_halfedge[v])) loop.push_back(tree.parent_halfedge[v]);
    std::reverse(loop.begin(), loop.end());
    loop.push_back(h);
    for (Index v = s.head(h); v != root; v = s.tail(tree.parent_halfedge[v]))
      loop.push_back(s.opposite(tree.parent_halfedge[v]));
    basis.loops.push_back(std::move(loop));
  }
  basis.intersection_form = intersection_form(s, basis.loops);
  return basis;
}

HomologyBasis basis_from_vertex_loops(const Surface& s, const std::vector<std::vector<Index>>& vertex_loops) {
  const std::string where = s.source().empty() ? "" : s.source() + ": ";
  const Index expected = 2 * s.genus();
  if (Index(vertex_loops.size()) != expected)
    throw InputError(where + "expected 2g = " + std::to_string(expected) + " loops for a genus-" +
                     std::to_string(s.genus()) + " surface, got " + std::to_string(vertex_loops.size()));
  HomologyBasis basis;
  for (size_t i = 0; i < vertex_loops.size(); ++i) {
    try {
      basis.loops.push_back(loop_from_vertices(s, vertex_loops[i]));
    } catch (const InputError& e) {
      throw InputError(where + "loop " + std::to_string(i) + ": " + e.what());
    }
  }
  basis.intersection_form = intersection_form(s, basis.loops);
  const long long det = integer_determinant(basis.intersection_form);
  if (det != 1 && det != -1)
    throw InputError(where + "the " + std::to_string(expected) +
                     " loops do not form a basis of H1: their intersection form has determinant " +
                     std::to_string(det) + " (a basis needs ±1)");
  return basis;
}

std::vector<Index> loop_vertices(const Surface& s, const Loop& loop) {
  std::vector<Index> vertices;
  vertices.reserve(loop.size());
  for (const Index h : loop) vertices.push_back(s.tail(h));
  return vertices;
}

Loop loop_from_vertices(const Surface& s, const std::vector<Index>& vertices) {
  if (vertices.size() < 2)
    throw InputError("a closed loop needs at least 2 vertices, got " + std::to_string(vertices.size()));
  for (size_t i = 0; i < vertices.size(); ++i)
    if (vertices[i] < 0 || vertices[i] >= s.num_vertices())
      throw InputError("vertex " + std::to_string(vertices[i]) + " at position " + std::to_string(i) +
                       " is out of range [0, " + std::to_string(s.num_vertices()) + ")");
  Loop loop(vertices.size());
  for (size_t i = 0; i < vertices.size(); ++i) {
    const Index u = vertices[i], v = vertices[(i + 1) % vertices.size()];
    loop[i] = s.find_halfedge(u, v);
    if (loop[i] < 0)
      throw InputError("vertices " + std::to_string(u) + " (position " + std::to_string(i) + ") and " +
                       std::to_string(v) + " (position " + std::to_string((i + 1) % vertices.size()) +
                       ") are not adjacent" + (i + 1 == vertices.size() ? " (closing edge)" : ""));
  }
  return loop;
}

Eigen::VectorXi loop_chain(const Surface& s, const Loop& loop) {
  check_loop(s, loop, "loop_chain");
  Eigen::VectorXi chain = Eigen::VectorXi::Zero(s.num_edges());
  for (const Index h : loop) chain[s.edge(h)] += s.sign(h);
  return chain;
}

Eigen::VectorXi poincare_dual(const Surface& s, const Loop& loop) {
  check_loop(s, loop, "poincare_dual");
  Eigen::VectorXi dual = Eigen::VectorXi::Zero(s.num_edges());
  add_poincare_dual(s, loop, 1, dual);
  return dual;
}

MatrixXi intersection_form(const Surface& s, const std::vector<Loop>& loops) {
  const Index k = Index(loops.size());
  for (const Loop& loop : loops) check_loop(s, loop, "intersection_form");
  MatrixXi omega(k, k);
  // One scratch cochain, filled with each dual in turn and emptied again by subtracting it.
  std::vector<int> dual(s.num_edges(), 0);
  for (Index j = 0; j < k; ++j) {
    add_poincare_dual(s, loops[j], 1, dual);
    for (Index i = 0; i < k; ++i) omega(i, j) = pair_chain_with(s, loops[i], dual);
    add_poincare_dual(s, loops[j], -1, dual);
  }
  return omega;
}

Eigen::VectorXi homology_coordinates(const Surface& s, const HomologyBasis& basis, const Loop& c) {
  check_loop(s, c, "homology_coordinates");
  const Index k = Index(basis.loops.size());
  std::vector<int> dual(s.num_edges(), 0);
  add_poincare_dual(s, c, 1, dual);
  Eigen::VectorXi intersections(k);
  for (Index i = 0; i < k; ++i) intersections[i] = pair_chain_with(s, basis.loops[i], dual);
  return unimodular_inverse(basis.intersection_form) * intersections;
}

long long integer_determinant(const MatrixXi& A) {
  if (A.rows() != A.cols())
    throw InputError("integer_determinant: matrix is " + std::to_string(A.rows()) + " x " + std::to_string(A.cols()));
  const Index n = Index(A.rows());
  std::vector<std::vector<Wide>> M(n, std::vector<Wide>(n));
  for (Index i = 0; i < n; ++i)
    for (Index j = 0; j < n; ++j) M[i][j] = A(i, j);
  const Wide det = bareiss_forward(M, n);
  if (det > std::numeric_limits<long long>::max() || det < std::numeric_limits<long long>::min())
    throw NumericalError("integer_determinant: the determinant does not fit in 64 bits");
  return (long long)det;
}

MatrixXi unimodular_inverse(const MatrixXi& A) {
  const Index n = Index(A.rows());
  if (A.rows() != A.cols())
    throw InputError("unimodular_inverse: matrix is " + std::to_string(A.rows()) + " x " + std::to_string(A.cols()));
  std::vector<std::vector<Wide>> M(n, std::vector<Wide>(2 * n, 0));
  for (Index i = 0; i < n; ++i) {
    for (Index j = 0; j < n; ++j) M[i][j] = A(i, j);
    M[i][n + i] = 1;
  }
  const Wide det = bareiss_forward(M, n);
  if (det != 1 && det != -1)
    throw InputError("unimodular_inverse: determinant is " +
                     (det == 0 ? std::string("0") : std::to_string((long long)det)) + ", not ±1");
  // Back substitution on the triangular system: the solution A⁻¹ is integral, so every division is exact.
  MatrixXi inverse(n, n);
  std::vector<Wide> x(n);
  for (Index col = 0; col < n; ++col) {
    for (Index i = n - 1; i >= 0; --i) {
      Wide rest = M[i][n + col];
      for (Index j = i + 1; j < n; ++j) rest = checked_sub(rest, checked_mul(M[i][j], x[j]));
      x[i] = rest / M[i][i];
      if (x[i] * M[i][i] != rest || x[i] > std::numeric_limits<int>::max() || x[i] < std::numeric_limits<int>::min())
        throw NumericalError("unimodular_inverse: internal error, non-integral or oversized inverse entry");
      inverse(i, col) = int(x[i]);
    }
  }
  const Eigen::Matrix<long long, Eigen::Dynamic, Eigen::Dynamic> product = A.cast<long long>() * inverse.cast<long long>();
  if (product != Eigen::Matrix<long long, Eigen::Dynamic, Eigen::Dynamic>::Identity(n, n))
    throw NumericalError("unimodular_inverse: internal error, A · A⁻¹ != I");
  return inverse;
}

}  // namespace homap
