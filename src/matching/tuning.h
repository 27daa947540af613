#pragma once
// The solver's tuned constants. Each comment says what the value controls; why it has this value (and what
// was measured) is in the table "Tuned constants" of docs/solver.md, the numbers in BENCHMARKS.md.
#include <cstddef>

namespace homap::matching_detail {

// Candidate lists (candidates.cpp).
inline constexpr long long kBaseCap = 4096;  // enumeration visits before a list extension is split

// Bounds (bounds.cpp, search.cpp).
inline constexpr size_t kScreenScan = 48;   // list entries scanned per column when screening a child
inline constexpr size_t kPairList = 32;     // list entries per column that the pair bound combines
inline constexpr double kPairReach = 1.5;   // pair-bound lists reach this times the excess at which pairs prune
inline constexpr int kPairReachColumns = 8;  // ... at up to this many free columns (beyond: the whole budget)
inline constexpr double kPairSlack = 1.0;   // pair bound only where the column bound leaves this slack (units of s)
inline constexpr int kPairOthersAll = 12;   // up to this many free columns, every column's budget uses pairs

// Branching (search.cpp): the excess split.
inline constexpr int kSplitColumns = 3;     // excess split from this many free columns
inline constexpr double kSplitGain = 1.0;   // ... when its children count is below this fraction of one column's
inline constexpr double kSplitClear = 4.0;  // ... chosen without counting one column's when listed points say so

// Primal heuristics (heuristics.cpp, transvections.cpp).
inline constexpr int kDiveWidth = 32;                // children tried per level by the heuristic dive
inline constexpr long long kDiveEffortPerColumn = 16;  // effort of the first dive on C, per column
inline constexpr double kGrace = 0.02;       // seconds past the limit the fallback's local search may use
inline constexpr size_t kNeighbourhoods = 3000;  // subsets of columns re-solved per size and pass (then sampled)
inline constexpr double kProjectionMerit = 100;  // weight (units of s) of ‖Sᵀ K S − T‖ in the projection's merit
// The projected target's search: a share of the remaining time R (larger after a cut dive, whose search then
// is the only one), or R − kProvingReserve when that is more; at most kProjectedEffort (reproducible).
inline constexpr double kProjectedShare = 0.5;
inline constexpr double kProjectedShareAfterCut = 0.75;
inline constexpr double kProvingReserve = 15;  // seconds
inline constexpr long long kProjectedEffort = 200000;

// Budget (budget.cpp): heuristics pauses on hard instances.
inline constexpr long long kPauseNodes = 500;   // effort before the first heuristics pause (the second: 10x later)
inline constexpr long long kTicksPerNode = 10;  // effort = nodes + clock checks / this

// Root subtrees (subtrees.cpp): the deterministic commit protocol.
inline constexpr double kSerialSubtreeSeconds = 0.002;  // the root's subtrees run on the calling thread alone this long
inline constexpr size_t kSubtreeWindow = 16;       // subtree k starts from the incumbents committed before k − this
inline constexpr long long kHeuristicsLag = 2000;  // committed effort before a pause's incumbents enter,
inline constexpr long long kHeuristicsLagFactor = 3;  // ... and at least this times the pause's own effort

}  // namespace homap::matching_detail
