#pragma once
// Candidate lists: per free column of a node, the admissible points of its coset z0 + L_F sorted by cost up to
// a frontier, grown by enumeration in an LLL-reduced basis of L_F and inherited by children by lazy filtering.
// Every column bound of the search is the first entry (or the frontier) of such a list.
#include <Eigen/Core>
#include <climits>
#include <cstdint>
#include <limits>
#include <tuple>
#include <vector>

#include "matching/budget.h"
#include "matching/lattice.h"
#include "matching/problem.h"

namespace homap::matching_detail {

struct Candidates {
  VectorXl z0;              // a point of the coset z0 + L_F
  std::vector<i64> points;  // admissible coset points, n entries each, sorted by cost
  std::vector<double> cost;
  double frontier = 0;      // every admissible point of cost < frontier is listed
  long long visits = 0;     // size of the last enumeration, to scale the next cap
  // Inherited list, filtered on demand: a child's points are the parent's points that pair to t with the
  // new column (kz = Kᵀ z) and stay admissible. Most children are pruned after their first few points, so
  // filtering whole parent lists up front was most of the search time. The parent outlives the child
  // (depth first; beam levels detach first). While a source is set, the cursor is inside it and frontier = the
  // cost at the cursor; a fully scanned source ends (seek_frontier).
  const Candidates* source = nullptr;
  size_t cursor = 0;
  double floor = -std::numeric_limits<double>::infinity();  // points below it belong to other branches
  VectorXl source_kz;
  i64 source_t = 0;
  size_t size() const { return cost.size(); }
  double lower() const { return cost.empty() ? frontier : cost.front(); }
  const i64* point(size_t e, int n) const { return points.data() + e * n; }
};

struct Node {
  std::vector<int> free;          // free columns
  std::vector<Candidates> cand;   // parallel to free
  MatrixXl M;                     // fixed columns are valid
  double cost = 0;                // Σ over fixed columns
  MatrixXl B, KB;                 // basis of L_F (n x d) and K·B
  bool reduced = false;           // B LLL-reduced, R and GBt valid
  Eigen::MatrixXd R, GBt;         // chol(BᵀGB) upper, (G B)ᵀ
};

/// Where long list work polls the budget (the search may pause there for heuristics: Solver::checkpoint).
class Checkpoint {
 public:
  /// True once the budget has stopped.
  virtual bool checkpoint() = 0;

 protected:
  ~Checkpoint() = default;
};

/// Index of the first listed point of cost >= floor.
size_t first_at_floor(const Candidates& c, double floor);

/// The list work at the nodes of one solver: the problem, its budget (enumeration rate, stop) and its
/// checkpoint. A view, made where needed; it owns nothing.
class Lists {
 public:
  Lists(const Problem& problem, Budget& budget, Checkpoint& checkpoint)
      : p_(problem), budget_(budget), checkpoint_(checkpoint) {}

  const Problem& problem() const { return p_; }
  bool stopped() const { return budget_.stopped(); }

  /// Every column free, nothing listed yet.
  Node fresh_root() const;
  /// The node whose free columns are `subset`, all others fixed to M's (Ninv = (MᵀK)⁻¹).
  Node neighbourhood(const MatrixXl& M, const MatrixXl& Ninv, const std::vector<int>& subset) const;
  /// The node with free column p fixed to its e-th candidate; `floors` (per free column) raise the children's
  /// floors (excess split).
  Node make_child(const Node& node, int p, size_t e, const std::vector<double>* floors = nullptr) const;

  /// LLL-reduces the node's basis and recenters the cosets near the target.
  void reduce(Node& node) const;
  /// Completes the list of candidate i below `radius`, or stops once it has `want` entries; an infinite
  /// radius grows geometrically. With max_splits, gives up after that many oversized enumerations.
  void ensure(Node& node, int i, double radius, size_t want = SIZE_MAX, int max_splits = INT_MAX,
              long long max_cap = LLONG_MAX);
  /// Moves inherited points of free column i below `radius` into its list until it holds `want`.
  void pull(Node& node, int i, double radius, size_t want) const;
  /// Pulls every inherited point, so the node no longer refers to its parent.
  void detach(Node& node) const;

 private:
  Eigen::VectorXd center(const Node& node, int j, const VectorXl& z0) const;
  std::tuple<Eigen::VectorXd, double, double> coset_ball(const Node& node, int i, double radius) const;
  void coset_point(const Node& node, int i, const std::vector<i64>& a, std::vector<i64>& z) const;
  bool extend(Node& node, int i, double radius, long long cap);
  bool first_point(Node& node, int i, double radius, long long cap);
  bool tick() { return checkpoint_.checkpoint(); }

  const Problem& p_;
  Budget& budget_;
  Checkpoint& checkpoint_;
};

}  // namespace homap::matching_detail
