#pragma once
// One side's system of loops through the root, grown one loop at a time on the surface cut along the loops so
// far, with the local refinement that keeps room for the next loop.
#include <string>
#include <vector>

#include "cut_graph/work_mesh.h"

namespace homap::cut_detail {

struct Side {
  WorkMesh pm;
  Index root = -1;
  std::vector<std::vector<Index>> loops;  ///< closed vertex sequences starting at the root
  std::vector<int> labels;                ///< loop i's label in rotation codes (empty: i)
  std::string name;                       ///< "A" or "B", for messages
};

/// Where the next loop leaves and enters the root, in terms of the ends already there: the end each of its
/// two ends follows counter-clockwise (0 when there are no ends yet: anywhere), and when both follow the same
/// end, whether the outgoing end comes first.
struct Sectors {
  int out_after = 0, in_after = 0;
  bool out_first = true;
};

/// Flags of the vertices (root included) and edges on the loops.
std::vector<char> cut_vertices(const Side& side);
std::vector<char> cut_edges(const Side& side);

/// Splits every edge off the loops whose two ends are on them (a chord of the cut surface), so that the cut
/// surface's interior vertices span it and a new loop never needs a vertex or edge of an old one.
void split_chords(Side& side);

/// The loop ends at the root in counter-clockwise order, starting with loop 0's outgoing end: +(k+1) where
/// loop k leaves, −(k+1) where it returns. Empty without loops.
std::vector<int> root_rotation(const Side& side);

/// For loop k of a side with rotation `rotation` (of all its loops): the sectors of its ends relative to the
/// loops `placed`.
Sectors sectors_of_loop(const std::vector<int>& rotation, const std::vector<int>& placed, int k);

/// What the next loop must satisfy.
struct LoopRequest {
  /// Periods of the loop; empty: any class linearly independent of the side's earlier loops (the greedy,
  /// unconstrained choice: the shortest such loop is simple up to discretization, and independence keeps the
  /// cut surface connected).
  Eigen::VectorXi periods;
  /// Sectors at the root; when free, the loop chooses: after the first, its ends lie in different sectors
  /// (it crosses an earlier loop), the shortest such.
  bool free_sectors = true;
  Sectors sectors;
  int label = -1;  ///< the loop's label in rotation codes (-1: its index)
  /// How a loop whose shortest representative is not simple is repaired. false: the touching vertices are kept
  /// out of the next search and the edges around them split (enough for lassos on coarse meshes); true: the
  /// shortest simple loop is searched for, and where none is found the band around the loop is split.
  bool simple_search = false;
};

/// Adds the shortest loop satisfying the request, or when that is not simple the shortest simple one found.
/// Refines first (split_chords, and each sector between consecutive ends gets at least two spokes) and where no
/// simple loop is found (repairs: the band around the shortest loop). Throws NumericalError when no loop is
/// found or none is simple after the repairs.
void add_loop(Side& side, const LoopRequest& request, std::size_t max_states);

}  // namespace homap::cut_detail
