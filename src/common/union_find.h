#pragma once
// Disjoint sets over 0..n-1 with path halving (shared by the surface validation and the tree-cotree basis).
#include <numeric>
#include <vector>

#include "homap/surface.h"

namespace homap {

struct UnionFind {
  std::vector<Index> parent;
  explicit UnionFind(Index n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  Index find(Index x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  /// Joins the sets of a and b; false when they were already one.
  bool unite(Index a, Index b) {
    a = find(a), b = find(b);
    if (a == b) return false;
    parent[a] = b;
    return true;
  }
};

}  // namespace homap
