// compatible_cut_graphs: A's loop system, B's loops in the image classes and A's cyclic order, verification.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <numeric>
#include <random>

#include "cut_graph/loop_system.h"
#include "homap/error.h"

namespace homap {
namespace {

using cut_detail::Side;

constexpr int kReorderings = 6;

/// Checks one side's loops (simple, meeting only at the root), cuts it and reads the boundary word.
LoopSystem finish_side(Side& side, const PeriodCochains& cochains) {
  cut_detail::split_chords(side);  // no chord in the disk: the embedding needs none (docs/homeomorphism.md)
  const int n = int(side.loops.size());
  MatrixXi classes(n, n);
  for (int k = 0; k < n; ++k)
    classes.col(k) = cochains.class_of_periods(cut_detail::loop_periods(side.pm, side.loops[k]));
  std::vector<int> rotation = cut_detail::root_rotation(side);
  RefinedSurface mesh = side.pm.refined_surface();
  const Surface& s = mesh.surface;
  const std::string what = fmt::format("cut graph on {} ({})", side.name, s.source());
  std::vector<int> owner(s.num_vertices(), -1);
  for (int k = 0; k < n; ++k)
    for (std::size_t i = 1; i < side.loops[k].size(); ++i) {
      const Index v = side.loops[k][i];
      if (v == side.root || owner[v] >= 0)
        throw NumericalError(fmt::format("{}: loops {} and {} share vertex {}", what, owner[v], k, v));
      owner[v] = k;
    }
  // Side codes of the loops' halfedges (and the cut), then the boundary split at the root's copies.
  std::vector<int> code(s.num_halfedges(), 0);
  std::vector<char> cut(s.num_edges(), 0);
  for (int k = 0; k < n; ++k) {
    const auto& loop = side.loops[k];
    for (std::size_t i = 0; i < loop.size(); ++i) {
      const Index h = s.find_halfedge(loop[i], loop[(i + 1) % loop.size()]);
      if (h < 0) throw NumericalError("cut graph: a loop uses a pair of vertices that is not an edge");
      code[h] = k + 1;
      code[s.opposite(h)] = -(k + 1);
      cut[s.edge(h)] = 1;
    }
  }
  const CutDisk disk = cut_along(s, cut);
  if (disk.euler_characteristic != 1 || disk.boundary_loops != 1)
    throw NumericalError(fmt::format("{}: cutting along the loops gives χ = {} and {} boundary loops, not a disk",
                                     what, disk.euler_characteristic, disk.boundary_loops));
  std::vector<int> word;
  const std::size_t m = disk.boundary.size();
  std::size_t start = 0;
  while (start < m && disk.vertex[disk.boundary[start]] != side.root) ++start;
  for (std::size_t i = 0; i < m; ++i) {
    const std::size_t j = (start + i) % m;
    const int c = code[disk.boundary_halfedge[j]];
    if (disk.vertex[disk.boundary[j]] == side.root) word.push_back(c);
    else if (c != word.back())
      throw NumericalError(fmt::format("{}: a side of the cut disk changes loops away from the root", what));
  }
  const auto first = std::find(word.begin(), word.end(), 1);
  if (first == word.end() || int(word.size()) != 2 * n)
    throw NumericalError(fmt::format("{}: the cut disk's boundary has {} sides, expected {}", what, word.size(), 2 * n));
  std::rotate(word.begin(), first, word.end());
  return LoopSystem{std::move(mesh), side.root, side.loops, std::move(classes), std::move(rotation),
                    std::move(word)};
}

}  // namespace

Index default_root(const Surface& s) {
  const Eigen::RowVector3d c = s.V().colwise().mean();
  Index best = 0;
  (s.V().rowwise() - c).rowwise().squaredNorm().minCoeff(&best);
  return best;
}

CompatibleCutGraphs compatible_cut_graphs(const Surface& a, const HomologyBasis& basis_a, const Surface& b,
                                          const HomologyBasis& basis_b, const MatrixXi& m,
                                          const CutGraphOptions& options) {
  if (a.genus() != b.genus())
    throw InputError(fmt::format("genus mismatch: A ({}) has genus {}, B ({}) has genus {}", a.source(), a.genus(),
                                 b.source(), b.genus()));
  const int g = a.genus();
  if (g < 1) throw InputError(fmt::format("{}: genus 0 has no cut graph of loops (a sphere needs none)", a.source()));
  if (m.rows() != 2 * g || m.cols() != 2 * g)
    throw InputError(fmt::format("homology map is {} x {}, expected {} x {} for genus {}", m.rows(), m.cols(), 2 * g,
                                 2 * g, g));
  if (Index(basis_a.loops.size()) != 2 * g || Index(basis_b.loops.size()) != 2 * g)
    throw InputError("cut graph: the bases must have 2g loops each");
  if (m.transpose() * basis_b.intersection_form * m != basis_a.intersection_form)
    throw InputError("homology map M does not satisfy Mᵀ Ω_B M = Ω_A (orientation-reversing maps are not "
                     "supported by the homeomorphism construction)");
  const Index root_a = options.root_a >= 0 ? options.root_a : default_root(a);
  if (root_a >= a.num_vertices())
    throw InputError(fmt::format("root on A: vertex {} out of range ({} has {} vertices)", root_a, a.source(),
                                 a.num_vertices()));
  Index root_b = options.root_b;
  if (root_b < 0) (b.V().rowwise() - a.V().row(root_a)).rowwise().squaredNorm().minCoeff(&root_b);
  if (root_b >= b.num_vertices())
    throw InputError(fmt::format("root on B: vertex {} out of range ({} has {} vertices)", root_b, b.source(),
                                 b.num_vertices()));

  const PeriodCochains cochains_a = period_cochains(a, basis_a), cochains_b = period_cochains(b, basis_b);
  // A: the greedy system (each loop the shortest whose class is independent of the earlier ones, crossing an
  // earlier one), so that on B every loop's two ends fall into different sectors.
  Side side_a{cut_detail::WorkMesh(a, cochains_a), root_a, {}, {}, "A"};
  for (int k = 0; k < 2 * g; ++k) {
    try {
      cut_detail::add_loop(side_a, {}, options.max_states);
    } catch (const NumericalError&) {  // the mesh is as before: try the simple search
      cut_detail::LoopRequest simple;
      simple.simple_search = true;
      cut_detail::add_loop(side_a, simple, options.max_states);
    }
  }
  LoopSystem system_a = finish_side(side_a, cochains_a);
  Side side_b{cut_detail::WorkMesh(b, cochains_b), root_b, {}, {}, "B"};
  // B's loops are placed in A's order where possible. A loop whose shortest representative cannot be made
  // simple on the current cut surface is deferred, and the next one tried: the later cut surface is more
  // constrained, which often leaves only simple routes. When no remaining loop can be placed, B starts over with
  // the loops in another order (a few fixed shuffles).
  side_b.pm.begin_trial();  // each order starts from the unrefined B
  std::string failures;
  bool complete = false;
  std::mt19937 shuffle(17);
  // First with the lasso repairs only, all orders; then, if that fails, all orders with the simple search (B's
  // loops are then the shortest simple ones found; kept second so that pairs that succeed the first way keep
  // their loop systems: docs/homeomorphism.md, limits).
  for (int attempt = 0; attempt < 2 * (kReorderings + 1) && !complete; ++attempt) {
    const int round = attempt % (kReorderings + 1);
    const bool simple_search = attempt > kReorderings;
    if (round == 0) shuffle.seed(17);
    if (attempt > 0) side_b.pm.rollback(), side_b.pm.begin_trial();
    side_b.loops.clear(), side_b.labels.clear();
    std::vector<int> placed, pending(2 * g);
    std::iota(pending.begin(), pending.end(), 0);
    if (round > 0) std::shuffle(pending.begin(), pending.end(), shuffle);
    while (!pending.empty()) {
      bool done = false;
      for (std::size_t i = 0; i < pending.size() && !done; ++i) {
        const int k = pending[i];
        cut_detail::LoopRequest request;
        if (options.homology_constraint) request.periods = cochains_b.periods_of_class(m * system_a.classes.col(k));
        request.free_sectors = false;
        request.sectors = cut_detail::sectors_of_loop(system_a.rotation, placed, k);
        request.label = k;
        request.simple_search = simple_search;
        try {  // a failed attempt leaves side_b as it was (its repairs are discarded)
          cut_detail::add_loop(side_b, request, options.max_states);
        } catch (const NumericalError& e) {
          if (attempt == kReorderings + 1) failures += fmt::format("\n  {}", e.what());
          continue;
        }
        placed.push_back(k);
        pending.erase(pending.begin() + std::ptrdiff_t(i));
        done = true;
      }
      if (!done) break;
    }
    complete = pending.empty();
  }
  side_b.pm.commit();
  if (!complete)
    throw NumericalError(fmt::format("cut graph on B ({}): the loops cannot all be placed as simple loops (A's order "
                                     "and {} other orders tried, with and without the simple search); in A's order "
                                     "with it:{}",
                                     b.source(), kReorderings, failures));
  // Back to A's labels.
  std::vector<std::vector<Index>> ordered(2 * g);
  for (int i = 0; i < 2 * g; ++i) ordered[side_b.labels[i]] = side_b.loops[i];
  side_b.loops = std::move(ordered);
  side_b.labels.clear();
  CompatibleCutGraphs out{std::move(system_a), finish_side(side_b, cochains_b), m, options.homology_constraint,
                          true};
  if (out.b.rotation != out.a.rotation || out.b.boundary_word != out.a.boundary_word)
    throw NumericalError(fmt::format("cut graph: the loops leave and enter the roots in different orders (A {}, "
                                     "B {}) or the boundary words differ (A {}, B {})",
                                     out.a.rotation, out.b.rotation, out.a.boundary_word, out.b.boundary_word));
  out.classes_match = out.b.classes == m * out.a.classes;
  if (options.homology_constraint && !out.classes_match)
    throw NumericalError("cut graph: B's loop classes are not M applied to A's");
  return out;
}

}  // namespace homap
