#pragma once
// How a triangle is re-triangulated when some of its edges are split at their midpoints (shared by the rebuilt
// PeriodMesh and the in-place WorkMesh, so that both refine alike).
#include <array>

namespace homap::cut_detail {

// New-face corners refer to their parent face: 0..2 a parent corner, 3..5 the midpoint of parent edge k - 3
// (from corner k - 3 to corner k - 2).
using Pattern = std::array<int, 3>;

/// The new faces of a face whose flagged edges are split (at most four).
struct Patterns {
  std::array<Pattern, 4> face;
  int count = 0;
  const Pattern* begin() const { return face.data(); }
  const Pattern* end() const { return face.data() + count; }
};

inline Patterns patterns(const std::array<bool, 3>& split) {
  const int count = int(split[0]) + int(split[1]) + int(split[2]);
  if (count == 0) return {{{{0, 1, 2}}}, 1};
  if (count == 3) return {{{{0, 3, 5}, {3, 1, 4}, {5, 4, 2}, {3, 4, 5}}}, 4};
  if (count == 1) {
    const int k = split[0] ? 0 : split[1] ? 1 : 2;
    return {{{{k, 3 + k, (k + 2) % 3}, {3 + k, (k + 1) % 3, (k + 2) % 3}}}, 2};
  }
  const int u = !split[0] ? 0 : !split[1] ? 1 : 2;  // the unsplit edge
  const int k = (u + 1) % 3, k1 = (k + 1) % 3, k2 = (k + 2) % 3;
  return {{{{3 + k, k1, 3 + k1}, {k, 3 + k, 3 + k1}, {k, 3 + k1, k2}}}, 3};
}

}  // namespace homap::cut_detail
