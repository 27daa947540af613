// Homology-constrained shortest loops and paths, checked against analytic lengths and independent ground truth
// (Dijkstra on the explicit unrolled grid of a torus, brute-force enumeration of short closed walks).
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <queue>

#include "homap/error.h"
#include "homap/generate.h"
#include "homap/io.h"
#include "homap/paths.h"
#include "test_meshes.h"

namespace homap {
namespace {

constexpr int kNu = 16, kNv = 8;  // even kNv: the inner equator is a grid circle
constexpr double kR = 2.0, kr = 0.7;

Index vid(int i, int j) { return ((i % kNu + kNu) % kNu) * kNv + ((j % kNv + kNv) % kNv); }

/// Winding numbers (around the big circle, around the tube) of a loop on grid_torus(kNu, kNv): an independent
/// reading of its homology class.
std::pair<int, int> windings(const Surface& s, const Path& loop, int nu = kNu, int nv = kNv) {
  int di = 0, dj = 0;
  for (Index h : loop) {
    const int a = s.tail(h), b = s.head(h);
    int si = b / nv - a / nv, sj = b % nv - a % nv;
    if (si > 1) si -= nu;
    if (si < -1) si += nu;
    if (sj > 1) sj -= nv;
    if (sj < -1) sj += nv;
    di += si;
    dj += sj;
  }
  EXPECT_EQ(di % nu, 0);
  EXPECT_EQ(dj % nv, 0);
  return {di / nu, dj / nv};
}

bool is_closed_walk(const Surface& s, const Path& loop) {
  for (std::size_t i = 0; i < loop.size(); ++i)
    if (s.head(loop[i]) != s.tail(loop[(i + 1) % loop.size()])) return false;
  return true;
}

/// Basis (inner equator, meridian at i = 0): class (p, q) in windings has coordinates (p, q).
HomologyBasis winding_basis(const Surface& s) {
  std::vector<Index> equator, meridian;
  for (int i = 0; i < kNu; ++i) equator.push_back(vid(i, kNv / 2));
  for (int j = 0; j < kNv; ++j) meridian.push_back(vid(0, j));
  return basis_from_vertex_loops(s, {equator, meridian});
}

Eigen::VectorXi vec(std::initializer_list<int> v) {
  Eigen::VectorXi x(int(v.size()));
  int k = 0;
  for (int a : v) x[k++] = a;
  return x;
}

/// Shortest path on the universal cover of the grid torus (the unrolled Z^2 grid, plain Dijkstra) from lift
/// (i0, j0) to (i1, j1): ground truth independent of cochains.
double unrolled_distance(const Surface& s, int i0, int j0, int i1, int j1) {
  const int lo_i = std::min(i0, i1) - 2 * kNu, hi_i = std::max(i0, i1) + 2 * kNu;
  const int lo_j = std::min(j0, j1) - 2 * kNv, hi_j = std::max(j0, j1) + 2 * kNv;
  std::map<std::pair<int, int>, double> dist;
  using Item = std::pair<double, std::pair<int, int>>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  dist[{i0, j0}] = 0;
  queue.push({0.0, {i0, j0}});
  const int steps[6][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, 1}, {-1, -1}};  // the grid's edges
  while (!queue.empty()) {
    const auto [d, ij] = queue.top();
    queue.pop();
    if (d > dist[ij]) continue;
    if (ij == std::make_pair(i1, j1)) return d;
    for (const auto& st : steps) {
      const int i = ij.first + st[0], j = ij.second + st[1];
      if (i < lo_i || i > hi_i || j < lo_j || j > hi_j) continue;
      const double w = d + (s.position(vid(ij.first, ij.second)) - s.position(vid(i, j))).norm();
      auto it = dist.find({i, j});
      if (it == dist.end() || w < it->second) {
        dist[{i, j}] = w;
        queue.push({w, {i, j}});
      }
    }
  }
  return -1;
}

TEST(ShortestLoop, TorusBasisClassesHaveAnalyticLengths) {
  const Surface s = test::grid_torus(kNu, kNv, kR, kr);
  const HomologyBasis basis = winding_basis(s);
  const double equator = kNu * 2 * (kR - kr) * std::sin(M_PI / kNu);  // innermost longitude
  const double meridian = kNv * 2 * kr * std::sin(M_PI / kNv);
  LoopSearchOptions exact;
  exact.max_starts = 0;
  struct Case {
    int p, q;
    double length;
  };
  for (const Case c : {Case{1, 0, equator}, Case{0, 1, meridian}, Case{2, 0, 2 * equator}, Case{0, -2, 2 * meridian},
                       Case{-1, 0, equator}}) {
    SCOPED_TRACE(testing::Message() << "class (" << c.p << ", " << c.q << ")");
    const Loop loop = shortest_loop_in_class(s, basis, vec({c.p, c.q}), -1, exact);
    ASSERT_TRUE(is_closed_walk(s, loop));
    EXPECT_NEAR(path_length(s, loop), c.length, 1e-9);
    EXPECT_EQ(windings(s, loop), std::make_pair(c.p, c.q));
    EXPECT_EQ(homology_coordinates(s, basis, loop), vec({c.p, c.q}));
  }
  // Through a vertex on the inner equator the equator itself is shortest; from the outer equator the loop in
  // class (1, 0) is longer than the inner one but no longer than the outer circle.
  EXPECT_NEAR(path_length(s, shortest_loop_in_class(s, basis, vec({1, 0}), vid(3, kNv / 2))), equator, 1e-9);
  const double outer = kNu * 2 * (kR + kr) * std::sin(M_PI / kNu);
  const double from_outer = path_length(s, shortest_loop_in_class(s, basis, vec({1, 0}), vid(3, 0)));
  EXPECT_GT(from_outer, equator + 1e-6);
  EXPECT_LE(from_outer, outer + 1e-9);
}

TEST(ShortestLoop, TorusMatchesUnrolledGridForManyClassesAndStarts) {
  const Surface s = test::grid_torus(kNu, kNv, kR, kr);
  const HomologyBasis basis = winding_basis(s);
  const PeriodCochains cochains = period_cochains(s, basis);
  for (const auto& [p, q] : std::vector<std::pair<int, int>>{{1, 1}, {1, -1}, {2, 1}, {-1, 2}, {0, 1}}) {
    for (const auto& [i0, j0] : std::vector<std::pair<int, int>>{{0, 0}, {5, 2}, {9, 4}, {2, 7}}) {
      SCOPED_TRACE(testing::Message() << "class (" << p << ", " << q << ") through (" << i0 << ", " << j0 << ")");
      const Loop loop = shortest_loop_in_class(s, basis, cochains, vec({p, q}), vid(i0, j0));
      ASSERT_FALSE(loop.empty());
      EXPECT_EQ(s.tail(loop.front()), vid(i0, j0));
      EXPECT_EQ(windings(s, loop), std::make_pair(p, q));
      EXPECT_NEAR(path_length(s, loop), unrolled_distance(s, i0, j0, i0 + p * kNu, j0 + q * kNv), 1e-9);
    }
  }
}

TEST(ShortestLoop, GlobalSearchIsMinimumOverAllStarts) {
  const Surface s = test::grid_torus(kNu, kNv, kR, kr);
  const HomologyBasis basis = tree_cotree_basis(s);  // a basis not aligned with the grid
  const PeriodCochains cochains = period_cochains(s, basis);
  LoopSearchOptions exact;
  exact.max_starts = 0;
  for (const auto& h : {vec({1, 0}), vec({0, 1}), vec({1, 1}), vec({1, -1}), vec({2, -1})}) {
    double best = INFINITY;
    for (Index v = 0; v < s.num_vertices(); ++v)
      best = std::min(best, path_length(s, shortest_loop_in_class(s, basis, cochains, h, v)));
    const Loop global = shortest_loop_in_class(s, basis, cochains, h, -1, exact);
    EXPECT_NEAR(path_length(s, global), best, 1e-9);
    EXPECT_EQ(homology_coordinates(s, basis, global), h);
    // The sampled search is never better than the exact one and never worse than the loop through the root.
    const double sampled = path_length(s, shortest_loop_in_class(s, basis, cochains, h));
    EXPECT_GE(sampled, best - 1e-9);
    EXPECT_LE(sampled, path_length(s, shortest_loop_in_class(s, basis, cochains, h, basis.root)) + 1e-9);
  }
}

// Brute force: every closed walk from a vertex with at most kMaxEdges edges on a tiny torus, minimum length
// per class. A class's brute-force minimum is exact when it is below (kMaxEdges + 1) * shortest edge.
TEST(ShortestLoop, BruteForceOnTinyTorus) {
  constexpr int nu = 5, nv = 3, kMaxEdges = 8;
  const Surface s = test::grid_torus(nu, nv, 2.0, 0.9);
  const HomologyBasis basis = tree_cotree_basis(s);
  double min_edge = INFINITY;
  for (Index e = 0; e < s.num_edges(); ++e) min_edge = std::min(min_edge, s.edge_length(e));
  for (Index start : {Index(0), Index(7)}) {
    std::map<std::pair<int, int>, double> best;  // windings -> length
    Path walk;
    std::function<void(Index, double, int, int)> extend = [&](Index v, double length, int di, int dj) {
      if (!walk.empty() && v == start && (di != 0 || dj != 0)) {
        auto key = std::make_pair(di / nu, dj / nv);
        auto it = best.find(key);
        if (it == best.end() || length < it->second) best[key] = length;
      }
      if (int(walk.size()) == kMaxEdges) return;
      Index h = s.vertex_halfedge(v);
      do {
        const Index w = s.head(h);
        int si = w / nv - v / nv, sj = w % nv - v % nv;
        si = si > 1 ? si - nu : si < -1 ? si + nu : si;
        sj = sj > 1 ? sj - nv : sj < -1 ? sj + nv : sj;
        walk.push_back(h);
        extend(w, length + s.edge_length(s.edge(h)), di + si, dj + sj);
        walk.pop_back();
        h = s.next_around(h);
      } while (h != s.vertex_halfedge(v));
    };
    extend(start, 0, 0, 0);
    int compared = 0;
    for (const auto& [w, length] : best) {
      if (length > (kMaxEdges + 1) * min_edge) continue;
      // Coordinates of the winding class in the tree-cotree basis, from the grid's own circles.
      const Loop along_i = loop_from_vertices(s, {0, 3, 6, 9, 12}), along_j = loop_from_vertices(s, {0, 1, 2});
      const Eigen::VectorXi h = w.first * homology_coordinates(s, basis, along_i) +
                                w.second * homology_coordinates(s, basis, along_j);
      const Loop loop = shortest_loop_in_class(s, basis, h, start);
      EXPECT_NEAR(path_length(s, loop), length, 1e-9) << "windings (" << w.first << ", " << w.second << ")";
      EXPECT_EQ(windings(s, loop, nu, nv), w);
      ++compared;
    }
    EXPECT_GE(compared, 6);  // (±1, 0), (0, ±1), (1, 1), (-1, -1) at least
  }
}

TEST(ShortestLoop, ZeroClassIsEmptyAndBadInputIsRejected) {
  const Surface s = test::grid_torus(kNu, kNv, kR, kr);
  const HomologyBasis basis = winding_basis(s);
  EXPECT_TRUE(shortest_loop_in_class(s, basis, vec({0, 0})).empty());
  EXPECT_TRUE(shortest_loop_in_class(s, basis, vec({0, 0}), 5).empty());
  EXPECT_THROW(shortest_loop_in_class(s, basis, vec({1, 0, 0})), InputError);
  EXPECT_THROW(shortest_loop_in_class(s, basis, vec({1, 0}), s.num_vertices()), InputError);
  EXPECT_THROW(shortest_loop_in_class(s, basis, vec({1, 0}), -2), InputError);
  LoopSearchOptions tiny;
  tiny.max_states = 50;
  try {
    shortest_loop_in_class(s, basis, vec({3, 2}), 0, tiny);
    ADD_FAILURE() << "expected NumericalError";
  } catch (const NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("max_states"), std::string::npos) << e.what();
  }
}

// The state budget bounds the whole call, not each start: a budget above every single search's states but below
// their sum fails (and names the states the earlier starts spent), the sum itself succeeds.
TEST(ShortestLoop, StateBudgetCoversAllStartsOfACall) {
  const Surface s = test::grid_torus(kNu, kNv, kR, kr);
  const HomologyBasis basis = tree_cotree_basis(s);
  const PeriodCochains cochains = period_cochains(s, basis);
  LoopSearchStats stats;
  LoopSearchOptions options;
  options.max_starts = 0;
  options.stats = &stats;
  const Eigen::VectorXi h = vec({2, 1});
  const Loop loop = shortest_loop_in_class(s, basis, cochains, h, -1, options);
  ASSERT_GT(stats.searches, 2u);
  const std::size_t total = stats.states;
  options.max_states = total;
  stats = {};
  EXPECT_EQ(shortest_loop_in_class(s, basis, cochains, h, -1, options), loop);
  EXPECT_EQ(stats.states, total);
  options.max_states = total - 1;
  stats = {};
  try {
    shortest_loop_in_class(s, basis, cochains, h, -1, options);
    ADD_FAILURE() << "expected NumericalError";
  } catch (const NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("spent on earlier starts"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("--max-states"), std::string::npos) << e.what();
  }
  EXPECT_EQ(stats.states, total - 1);  // counted on the way out of the failed call too
}

TEST(ShortestLoop, CustomEdgeLengthsAreWhatIsMinimized) {
  const Surface s = test::grid_torus(kNu, kNv, kR, kr);
  const HomologyBasis basis = winding_basis(s);
  LoopSearchOptions o;
  o.max_starts = 0;
  // Unit lengths: the cheapest loop in class (p, q) has the fewest edges, kNu·|p| + kNv·|q| − min(...) along the
  // grid's diagonals when p and q have the same sign, the plain sum otherwise.
  std::vector<double> unit(size_t(s.num_edges()), 1.0);
  o.edge_lengths = &unit;
  EXPECT_EQ(shortest_loop_in_class(s, basis, vec({1, 0}), -1, o).size(), size_t(kNu));
  EXPECT_EQ(shortest_loop_in_class(s, basis, vec({0, 1}), -1, o).size(), size_t(kNv));
  EXPECT_EQ(shortest_loop_in_class(s, basis, vec({1, 1}), -1, o).size(), size_t(kNu));
  EXPECT_EQ(shortest_loop_in_class(s, basis, vec({1, -1}), -1, o).size(), size_t(kNu + kNv));
  // Edges within the meridian circle i = 5 cost a tenth: the cheapest meridian runs there.
  std::vector<double> cheap_band(size_t(s.num_edges()));
  for (Index e = 0; e < s.num_edges(); ++e) {
    const bool in_band = s.E()(e, 0) / kNv == 5 && s.E()(e, 1) / kNv == 5;
    cheap_band[size_t(e)] = s.edge_length(e) * (in_band ? 0.1 : 1.0);
  }
  o.edge_lengths = &cheap_band;
  const Loop meridian = shortest_loop_in_class(s, basis, vec({0, 1}), -1, o);
  ASSERT_EQ(meridian.size(), size_t(kNv));
  for (Index h : meridian) EXPECT_EQ(s.tail(h) / kNv, 5);
  EXPECT_EQ(windings(s, meridian), std::make_pair(0, 1));
  // Paths use the same lengths (and their A* bounds stay consistent with them).
  const Path path = shortest_path_in_class(s, basis, vid(5, 0), vid(5, 4), vec({0, 0}), o);
  double cost = 0;
  for (Index h : path) cost += cheap_band[size_t(s.edge(h))];
  EXPECT_NEAR(cost, 0.1 * 4 * 2 * kr * std::sin(M_PI / kNv), 1e-9);
  // Wrong size, negative or non-finite lengths are refused.
  for (std::vector<double> bad : {std::vector<double>(3, 1.0), std::vector<double>(size_t(s.num_edges()), -1.0),
                                  std::vector<double>(size_t(s.num_edges()), std::nan(""))}) {
    o.edge_lengths = &bad;
    EXPECT_THROW(shortest_loop_in_class(s, basis, vec({1, 0}), -1, o), InputError);
  }
}

TEST(ShortestPath, RelativeClassesMatchUnrolledGrid) {
  const Surface s = test::grid_torus(kNu, kNv, kR, kr);
  const HomologyBasis basis = winding_basis(s);
  const PeriodCochains cochains = period_cochains(s, basis);
  // Reference path (0,0) -> (3,0) -> (3,2) without wrapping: its lift ends at (3, 2).
  std::vector<Index> ref_vertices = {vid(0, 0), vid(1, 0), vid(2, 0), vid(3, 0), vid(3, 1), vid(3, 2)};
  Path reference;
  for (std::size_t i = 0; i + 1 < ref_vertices.size(); ++i)
    reference.push_back(s.find_halfedge(ref_vertices[i], ref_vertices[i + 1]));
  const Eigen::VectorXi h0 = relative_class(s, cochains, reference);
  for (const auto& [p, q] : std::vector<std::pair<int, int>>{{0, 0}, {1, 0}, {0, -1}, {1, 1}, {-1, 1}}) {
    SCOPED_TRACE(testing::Message() << "offset (" << p << ", " << q << ")");
    const Path path = shortest_path_in_class(s, basis, vid(0, 0), vid(3, 2), h0 + vec({p, q}));
    ASSERT_FALSE(path.empty());
    EXPECT_EQ(s.tail(path.front()), vid(0, 0));
    EXPECT_EQ(s.head(path.back()), vid(3, 2));
    EXPECT_EQ(relative_class(s, cochains, path), h0 + vec({p, q}));
    EXPECT_NEAR(path_length(s, path), unrolled_distance(s, 0, 0, 3 + p * kNu, 2 + q * kNv), 1e-9);
  }
  // A closed path's relative class is its homology class.
  const Loop loop = shortest_loop_in_class(s, basis, vec({1, 1}), 0);
  EXPECT_EQ(relative_class(s, cochains, loop), vec({1, 1}));
  EXPECT_THROW(shortest_path_in_class(s, basis, -1, 0, h0), InputError);
  EXPECT_THROW(shortest_path_in_class(s, basis, 0, s.num_vertices(), h0), InputError);
}

TEST(Transfer, IdentityAndDehnTwistOnTorus) {
  const Surface s = test::grid_torus(kNu, kNv, kR, kr);
  const HomologyBasis basis = tree_cotree_basis(s);
  const HomologyBasis other = winding_basis(s);
  std::vector<Loop> inputs = basis.loops;
  inputs.push_back(shortest_loop_in_class(s, basis, vec({1, -1}), 0));
  const std::vector<Loop> same = transfer_loops(s, basis, s, basis, MatrixXi::Identity(2, 2), inputs);
  ASSERT_EQ(same.size(), inputs.size());
  for (std::size_t k = 0; k < inputs.size(); ++k) {
    EXPECT_EQ(homology_coordinates(s, basis, same[k]), homology_coordinates(s, basis, inputs[k]));
    EXPECT_LE(path_length(s, same[k]), path_length(s, inputs[k]) + 1e-9);
  }
  // A Dehn twist: f(a) = b1, f(a2) = b1 + b2 (Mᵀ Ω M = Ω for Ω = [[0,1],[-1,0]]).
  MatrixXi twist(2, 2);
  twist << 1, 1, 0, 1;
  const std::vector<Loop> twisted = transfer_loops(s, basis, s, other, twist, basis.loops);
  for (std::size_t k = 0; k < basis.loops.size(); ++k)
    EXPECT_EQ(homology_coordinates(s, other, twisted[k]), twist * homology_coordinates(s, basis, basis.loops[k]));
  EXPECT_THROW(transfer_loops(s, basis, s, basis, MatrixXi::Identity(3, 3), inputs), InputError);
}

TEST(Transfer, CohomologyCoefficientsPreservePeriodsAndTurningNumbers) {
  MatrixXi m(4, 4);  // symplectic for the standard form: a handle twist composed with a handle swap
  m << 0, 0, 1, 1, 0, 0, 0, 1, 1, 0, 0, 0, 0, 1, 0, 0;
  MatrixXi omega(4, 4);
  omega << 0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 0, 1, 0, 0, -1, 0;
  ASSERT_EQ(m.transpose() * omega * m, omega);
  const MatrixXi mbar = cohomology_map(m);
  EXPECT_EQ(mbar.transpose() * m, MatrixXi::Identity(4, 4));
  EXPECT_EQ(mbar * omega * mbar.transpose(), omega);  // Eq. (10)
  Eigen::MatrixXd x(4, 2);
  x << 0.5, -1, 2, 0.25, -0.75, 3, 1, 0;
  const Eigen::MatrixXd y = transfer_cohomology_coefficients(m, x);
  // ∮_{f(c)} β = ∮_c α: the pairing of M h with y equals the pairing of h with x, for every class h.
  for (int i = 0; i < 4; ++i) {
    const Eigen::VectorXd h = Eigen::VectorXd::Unit(4, i);
    EXPECT_NEAR(((m.cast<double>() * h).transpose() * y - h.transpose() * x).norm(), 0, 1e-12);
  }
  const Eigen::MatrixXd t_b = transfer_turning_numbers(m, x);
  EXPECT_NEAR((m.cast<double>().transpose() * t_b - x).norm(), 0, 1e-12);
  EXPECT_EQ(transfer_classes(m, MatrixXi::Identity(4, 4)), m);
  EXPECT_THROW(transfer_cohomology_coefficients(m, Eigen::MatrixXd::Zero(3, 1)), InputError);
  MatrixXi singular = MatrixXi::Zero(4, 4);
  EXPECT_THROW(cohomology_map(singular), InputError);
}

// Genus 2 (reference double torus): shortest loops in every basis class, through the root and globally.
TEST(ShortestLoop, DoubleTorusBasisClasses) {
  HOMAP_REQUIRE_SHARED(path, "reference/double_torus_blocky.obj");
  const Surface s = read_surface(path);
  ASSERT_EQ(s.genus(), 2);
  const HomologyBasis basis = tree_cotree_basis(s);
  const PeriodCochains cochains = period_cochains(s, basis);
  for (int i = 0; i < 4; ++i) {
    SCOPED_TRACE(testing::Message() << "basis class " << i);
    const Eigen::VectorXi h = Eigen::VectorXi::Unit(4, i);
    const double basis_length = path_length(s, basis.loops[i]);
    const Loop through_root = shortest_loop_in_class(s, basis, cochains, h, basis.root);
    const Loop global = shortest_loop_in_class(s, basis, cochains, h);
    EXPECT_EQ(homology_coordinates(s, basis, through_root), h);
    EXPECT_EQ(homology_coordinates(s, basis, global), h);
    EXPECT_LE(path_length(s, through_root), basis_length + 1e-9);
    EXPECT_LE(path_length(s, global), path_length(s, through_root) + 1e-9);
  }
  // A sum of two handles' classes and a negative class.
  const Eigen::VectorXi h = vec({1, 0, -1, 1});
  EXPECT_EQ(homology_coordinates(s, basis, shortest_loop_in_class(s, basis, cochains, h)), h);
}

}  // namespace
}  // namespace homap

namespace homap {
namespace {

// Generated genus-3 surface: in every basis class the exact global loop is no longer than the default search's,
// which is no longer than the basis loop, and both have the requested coordinates.
TEST(ShortestLoop, GeneratedGenusThree) {
  Surface s = test::grid_torus(4, 4);
  try {
    s = generate_surface({.genus = 3, .target_vertices = 2000, .family = SurfaceFamily::PerforatedPlate});
  } catch (const std::exception& e) {
    GTEST_SKIP() << "generate_surface unavailable: " << e.what();
  }
  ASSERT_EQ(s.genus(), 3);
  const HomologyBasis basis = tree_cotree_basis(s);
  const PeriodCochains cochains = period_cochains(s, basis);
  LoopSearchOptions exact;
  exact.max_starts = 0;
  for (int i = 0; i < 6; ++i) {
    SCOPED_TRACE(testing::Message() << "basis class " << i);
    const Eigen::VectorXi h = Eigen::VectorXi::Unit(6, i);
    const Loop best = shortest_loop_in_class(s, basis, cochains, h, -1, exact);
    const Loop sampled = shortest_loop_in_class(s, basis, cochains, h);
    EXPECT_EQ(homology_coordinates(s, basis, best), h);
    EXPECT_EQ(homology_coordinates(s, basis, sampled), h);
    EXPECT_LE(path_length(s, best), path_length(s, sampled) + 1e-9);
    EXPECT_LE(path_length(s, sampled), path_length(s, basis.loops[i]) + 1e-9);
  }
}

}  // namespace
}  // namespace homap
