#include "cut_graph/loop_system.h"

#include <fmt/format.h>

#include <algorithm>
#include <limits>
#include <cmath>
#include <optional>

#include "cut_graph/arc_search.h"
#include "homap/error.h"

namespace homap::cut_detail {
namespace {

constexpr int kMaxRepairs = 12;
// The simple search's bounds: loops up to this factor longer than the shortest (non-simple) one, and states.
constexpr double kSimpleStretch = 3;
constexpr std::size_t kSimpleStates = 2'000'000;

/// The root's neighbours counter-clockwise and the loop end (or 0) on each spoke.
struct Star {
  std::vector<Index> spokes;
  std::vector<int> code;
};

Star root_star(const Side& side) {
  const WorkMesh& s = side.pm;
  Star star;
  const Index h0 = s.vertex_halfedge(side.root);
  Index h = h0;
  do {
    star.spokes.push_back(s.head(h));
    h = s.next_around(h);
  } while (h != h0);
  star.code.assign(star.spokes.size(), 0);
  for (std::size_t k = 0; k < side.loops.size(); ++k) {
    const auto& loop = side.loops[k];
    for (std::size_t i = 0; i < star.spokes.size(); ++i) {
      const int label = side.labels.empty() ? int(k) : side.labels[k];
      if (star.spokes[i] == loop[1]) star.code[i] = label + 1;
      if (star.spokes[i] == loop.back()) star.code[i] = -(label + 1);
    }
  }
  return star;
}

/// Spokes without an end that follow the end `after` counter-clockwise, up to the next end.
std::vector<Index> gap(const Star& star, int after) {
  const std::size_t d = star.spokes.size();
  const auto it = std::find(star.code.begin(), star.code.end(), after);
  if (it == star.code.end()) throw NumericalError(fmt::format("cut graph: loop end {} not at the root", after));
  std::vector<Index> out;
  for (std::size_t i = std::size_t(it - star.code.begin()) + 1;; ++i) {
    if (star.code[i % d] != 0) break;
    out.push_back(star.spokes[i % d]);
  }
  return out;
}

bool is_simple(const ArcResult& arc, Index num_vertices) {
  std::vector<char> seen(num_vertices, 0);
  for (std::size_t i = 1; i < arc.loop.size(); ++i) {
    if (seen[arc.loop[i]]) return false;
    seen[arc.loop[i]] = 1;
  }
  return true;
}

}  // namespace

std::vector<char> cut_vertices(const Side& side) {
  std::vector<char> on(side.pm.num_vertices(), 0);
  on[side.root] = 1;
  for (const auto& loop : side.loops)
    for (Index v : loop) on[v] = 1;
  return on;
}

std::vector<char> cut_edges(const Side& side) {
  const WorkMesh& s = side.pm;
  std::vector<char> cut(s.num_edges(), 0);
  for (const auto& loop : side.loops)
    for (std::size_t i = 0; i < loop.size(); ++i) {
      const Index h = s.find_halfedge(loop[i], loop[(i + 1) % loop.size()]);
      if (h < 0) throw NumericalError("cut graph: a loop uses a pair of vertices that is not an edge");
      cut[s.edge(h)] = 1;
    }
  return cut;
}

namespace {

/// The chords of the cut surface (edges off the loops with both ends on them); empty when there are none.
std::vector<char> chords(const Side& side) {
  const WorkMesh& s = side.pm;
  const std::vector<char> on = cut_vertices(side), cut = cut_edges(side);
  std::vector<char> split(s.num_edges(), 0);
  bool any = false;
  for (Index e = 0; e < s.num_edges(); ++e) {
    split[e] = !cut[e] && on[s.edge_vertex(e, 0)] && on[s.edge_vertex(e, 1)];
    any = any || split[e];
  }
  if (!any) split.clear();
  return split;
}

}  // namespace

void split_chords(Side& side) {
  const std::vector<char> split = chords(side);
  if (!split.empty()) side.pm.split_edges(split);
}

std::vector<int> root_rotation(const Side& side) {
  const Star star = root_star(side);
  std::vector<int> ends;
  for (int c : star.code)
    if (c != 0) ends.push_back(c);
  const auto first = std::find(ends.begin(), ends.end(), 1);
  if (first != ends.end()) std::rotate(ends.begin(), first, ends.end());
  return ends;
}

Sectors sectors_of_loop(const std::vector<int>& rotation, const std::vector<int>& placed, int k) {
  std::vector<int> restricted;
  for (int c : rotation)
    if (std::abs(c) == k + 1 || std::find(placed.begin(), placed.end(), std::abs(c) - 1) != placed.end())
      restricted.push_back(c);
  Sectors sectors;
  if (placed.empty()) return sectors;
  const int n = int(restricted.size());
  auto position = [&](int code) { return int(std::find(restricted.begin(), restricted.end(), code) - restricted.begin()); };
  auto predecessor = [&](int i) {
    for (int j = 1; j < n; ++j) {
      const int c = restricted[(i - j + n) % n];
      if (std::abs(c) != k + 1) return c;
    }
    return 0;
  };
  const int out = position(k + 1), in = position(-(k + 1));
  sectors.out_after = predecessor(out);
  sectors.in_after = predecessor(in);
  if (sectors.out_after == sectors.in_after) {
    const int after = position(sectors.out_after);
    sectors.out_first = restricted[(after + 1) % n] == k + 1;
  }
  return sectors;
}

namespace {

template <class Refine>
void grow_loop(Side& side, const LoopRequest& request, std::size_t max_states, Refine&& refine) {
  const int k = int(side.loops.size());
  const bool free_class = request.periods.size() == 0;
  std::vector<Eigen::VectorXi> earlier;
  for (const auto& loop : side.loops) earlier.push_back(loop_periods(side.pm, loop));
  // Every sector between consecutive ends gets two spokes, so that two ends can share one: the edge from a short
  // sector's first spoke to the next one is split. The chords and the short sectors of the unrefined star are
  // split in one refinement (one mesh rebuild), a second one only where the chord splits left a sector short.
  // (One spoke per sector for A's loops, which leave and return in different sectors, was tried: it changes A's
  // loop system so that B needs much more refinement; docs/homeomorphism.md has the measurement.)
  const std::size_t need = 2;
  auto short_sectors = [&](std::vector<char>& split) {
    const WorkMesh& s = side.pm;
    const Star star = root_star(side);
    bool any = false;
    for (int c : star.code) {
      if (c != 0 && gap(star, c).size() < need) {
        const std::size_t i = std::size_t(std::find(star.code.begin(), star.code.end(), c) - star.code.begin());
        const Index h = s.find_halfedge(side.root, star.spokes[i]);
        if (split.empty()) split.assign(s.num_edges(), 0);
        split[s.edge(WorkMesh::next(h))] = 1;  // the edge from this end's spoke to the next spoke
        any = true;
      }
    }
    return any;
  };
  std::vector<char> split = chords(side);
  if (k > 0) short_sectors(split);
  if (!split.empty()) refine(split);
  if (std::vector<char> more; k > 0 && short_sectors(more)) refine(more);
  // A shortest loop may touch itself: a lasso whose stem runs out and back along the same edges (the mesh is too
  // coarse for two parallel paths), or turns the short way round through one vertex. Repairs: see
  // LoopRequest::simple_search. (Avoiding the touching vertices fails for a loop that retraces a whole turn:
  // they form a closed wall that separates the cut surface.)
  std::vector<char> avoided(side.pm.num_vertices(), 0);
  for (int attempt = 0;; ++attempt) {
    const WorkMesh& s = side.pm;
    const Star star = root_star(side);
    ArcQuery q;
    q.root = side.root;
    q.blocked = cut_vertices(side);
    avoided.resize(s.num_vertices(), 0);
    for (Index v = 0; v < s.num_vertices(); ++v) q.blocked[v] = q.blocked[v] || avoided[v];
    q.target = request.periods;
    q.free_class = free_class;
    q.independent_of = earlier;
    q.max_states = max_states;
    q.what = fmt::format("cut graph on {} ({}), loop {}", side.name, s.source(), request.label >= 0 ? request.label : k);
    std::vector<Index> all;
    for (std::size_t i = 0; i < star.spokes.size(); ++i)
      if (star.code[i] == 0) all.push_back(star.spokes[i]);
    if (k == 0) {
      q.out_spokes = q.in_spokes = all;
    } else if (request.free_sectors) {
      // Any sector, but the loop must return in another one than it left from: spokes labelled by sector.
      int sector = 0;
      const std::size_t d = star.spokes.size();
      const std::size_t first = std::size_t(std::find_if(star.code.begin(), star.code.end(), [](int c) { return c != 0; }) -
                                            star.code.begin());
      for (std::size_t j = 0; j < d; ++j) {
        const std::size_t i = (first + j) % d;
        if (star.code[i] != 0) {
          ++sector;
          continue;
        }
        q.out_spokes.push_back(star.spokes[i]);
        q.out_labels.push_back(sector);
      }
      q.in_spokes = q.out_spokes;
      q.in_labels = q.out_labels;
    } else if (request.sectors.out_after != request.sectors.in_after) {
      q.out_spokes = gap(star, request.sectors.out_after);
      q.in_spokes = gap(star, request.sectors.in_after);
    } else {
      const std::vector<Index> g = gap(star, request.sectors.out_after);
      const std::size_t half = (g.size() + 1) / 2;
      std::vector<Index> first(g.begin(), g.begin() + std::ptrdiff_t(half));
      std::vector<Index> second(g.begin() + std::ptrdiff_t(half), g.end());
      q.out_spokes = request.sectors.out_first ? first : second;
      q.in_spokes = request.sectors.out_first ? second : first;
    }
    std::optional<ArcResult> arc = shortest_arc(side.pm, q);
    if (arc && request.simple_search && !is_simple(*arc, s.num_vertices())) {
      // The shortest loop touches itself; the shortest vertex-simple one on this mesh, when the bounded search
      // finds one, is taken instead (a helix where the shortest loop winds several times through one vertex).
      q.simple = true;
      q.max_length = kSimpleStretch * arc->length;
      q.max_states = std::min(max_states, kSimpleStates);
      if (std::optional<ArcResult> simple = shortest_arc(side.pm, q)) arc = std::move(simple);
    }
    if (!arc)
      throw NumericalError(fmt::format("{}: no loop in the requested class avoids the earlier loops between the "
                                       "requested sectors at the root{}",
                                       q.what, attempt ? fmt::format(" (after {} repairs)", attempt) : ""));
    if (is_simple(*arc, s.num_vertices())) {
      side.loops.push_back(arc->loop);
      if (!side.labels.empty() || request.label >= 0) side.labels.push_back(request.label >= 0 ? request.label : k);
      return;
    }
    if (attempt >= kMaxRepairs)
      throw NumericalError(fmt::format("{}: no simple loop in the requested class found (the shortest is not "
                                       "simple) after {} repairs",
                                       q.what, attempt));
    const std::vector<char> cut = cut_edges(side);
    std::vector<char> split(s.num_edges(), 0);
    // Simple search: none was found either, the mesh is too coarse along the whole course for the turns to run
    // side by side (a helix needs parallel strands), so the band of edges around the shortest loop is split.
    // Otherwise the touching vertices are avoided and the edges around them split.
    std::vector<Index> around;
    std::vector<int> count(s.num_vertices(), 0);
    for (std::size_t i = 1; i < arc->loop.size(); ++i)
      if (request.simple_search || ++count[arc->loop[i]] == 2) around.push_back(arc->loop[i]);
    if (!request.simple_search)
      for (Index v : around) avoided[v] = 1;
    for (Index v : around) {
      const Index h0 = s.vertex_halfedge(v);
      Index h = h0;
      do {
        if (!cut[s.edge(h)]) split[s.edge(h)] = 1;
        h = s.next_around(h);
      } while (h != h0);
    }
    refine(split);
  }
}

}  // namespace

void add_loop(Side& side, const LoopRequest& request, std::size_t max_states) {
  // Strong guarantee: a failed attempt undoes its refinements.
  side.pm.begin_trial();
  try {
    grow_loop(side, request, max_states, [&](const std::vector<char>& split) { side.pm.split_edges(split); });
  } catch (...) {
    side.pm.rollback();
    throw;
  }
  side.pm.commit();
}

}  // namespace homap::cut_detail
