// Lower bounds at a node (bounds.h): screens, pair bounds, the root bound.
#include "matching/bounds.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "matching/assignment.h"
#include "matching/tuning.h"

namespace homap::matching_detail {
namespace {

/// ½ max derangement of P without row and column `skip`; with `lower`, each entry is raised to
/// lower[a] + lower[b] (both columns' bounds in a child).
double half_derangement_without(const Eigen::MatrixXd& P, int skip, const std::vector<double>* lower) {
  const int r = static_cast<int>(P.rows());
  Eigen::MatrixXd Q(r - 1, r - 1);
  for (int a = 0, qa = 0; a < r; ++a) {
    if (a == skip) continue;
    for (int b = 0, qb = 0; b < r; ++b)
      if (b != skip) Q(qa, qb++) = lower && a != b ? std::max(P(a, b), (*lower)[a] + (*lower)[b]) : P(a, b);
    ++qa;
  }
  return 0.5 * max_derangement_weight(Q);
}

}  // namespace

double screen(const Problem& prob, const Node& node, int p, size_t e, double thr, std::vector<double>* lower,
              const std::vector<double>* floors) {
  const Candidates& cp = node.cand[p];
  const i64* z = cp.point(e, prob.n);
  const VectorXl kz = prob.pairing_vector(z);
  double bound = node.cost + cp.cost[e];
  for (size_t k = 0; k < node.free.size(); ++k) {
    if (static_cast<int>(k) == p) continue;
    const Candidates& ck = node.cand[k];
    const i64 t = prob.T(node.free[p], node.free[k]);
    // The first compatible listed point at or above the floor, scanning at most kScreenScan entries
    // (sorted, so the entry after the scanned ones bounds any compatible point further down).
    const double floor = floors ? (*floors)[k] : -kInf;
    const size_t first = first_at_floor(ck, floor);
    const size_t scan = std::min(ck.size(), first + kScreenScan);
    double lb = std::max(floor, scan < ck.size() ? ck.cost[scan] : ck.frontier);
    for (size_t q = first; q < scan; ++q)
      if (prob.pairs_to(kz, ck.point(q, prob.n), t)) {
        lb = ck.cost[q];
        break;
      }
    if (lower) (*lower)[k] = lb;
    bound += lb;
    if (bound >= thr) return kInf;
  }
  return bound;
}

bool pair_bounds(Lists& lists, Node& node, double thr, double total, PairBounds& out) {
  const Problem& prob = lists.problem();
  const int r = static_cast<int>(node.free.size());
  std::vector<size_t> len(r);
  std::vector<double> beyond(r);            // every admissible point outside the prefix costs >= this
  std::vector<std::vector<i64>> kpoints(r);  // Kᵀ a for the prefix points a
  for (int i = 0; i < r; ++i) {
    Candidates& c = node.cand[i];
    // Entries far above the column bound rarely decide a pair (the bound prunes once the pairs average an
    // excess of 2(thr − total)/r): with few free columns lists reach kPairReach times that, at least half the
    // slack; with more, the whole budget (which then prunes enough to pay for itself).
    const double reach = r <= kPairReachColumns ? std::max(0.5, kPairReach * 2 / r) : 1.0;
    const double radius = std::min(thr - (total - c.lower()), c.lower() + reach * (thr - total));
    lists.ensure(node, i, radius, kPairList, 2, kBaseCap);
    if (lists.stopped()) return true;
    len[i] = std::min(c.size(), kPairList);
    beyond[i] = len[i] < c.size() ? c.cost[len[i]] : c.frontier;
    kpoints[i].resize(len[i] * prob.n);
    for (size_t e = 0; e < len[i]; ++e) {
      const VectorXl kz = prob.pairing_vector(c.point(e, prob.n));
      std::copy(kz.data(), kz.data() + prob.n, kpoints[i].data() + e * prob.n);
    }
  }
  out.P = Eigen::MatrixXd::Zero(r, r);
  for (int i = 0; i < r; ++i)
    for (int k = i + 1; k < r; ++k) {
      const Candidates &ci = node.cand[i], &ck = node.cand[k];
      const i64 t = prob.T(node.free[i], node.free[k]);
      double best = std::min(beyond[i] + ck.lower(), ci.lower() + beyond[k]);
      for (size_t a = 0; a < len[i] && ci.cost[a] + ck.lower() < best; ++a) {
        const i64* ka = kpoints[i].data() + a * prob.n;
        for (size_t b = 0; b < len[k] && ci.cost[a] + ck.cost[b] < best; ++b) {
          const i64* zb = ck.point(b, prob.n);
          if (prob.dot_equals(ka, zb, t)) {
            best = ci.cost[a] + ck.cost[b];
            break;
          }
        }
      }
      if (!(node.cost + best < thr)) return false;
      out.P(i, k) = out.P(k, i) = best;
    }
  out.half = 0.5 * max_derangement_weight(out.P);
  out.other.assign(r, std::numeric_limits<double>::quiet_NaN());  // filled on demand by pair_others
  return true;
}

double pair_others(const Node& node, double total, PairBounds& pb, int i) {
  const double columns = total - node.cost - node.cand[i].lower();
  if (node.free.size() < 3) return columns;
  if (std::isnan(pb.other[i])) pb.other[i] = half_derangement_without(pb.P, i, nullptr);
  return std::max(columns, pb.other[i]);
}

double pair_screen(const PairBounds& pb, int p, const std::vector<double>& lower) {
  return lower.size() < 3 ? 0 : half_derangement_without(pb.P, p, &lower);
}

double root_bound(Lists& lists, Node& root, double thr) {
  if (!root.reduced) lists.reduce(root);
  double total = root.cost;
  for (int i = 0; i < static_cast<int>(root.free.size()); ++i) {
    if (root.cand[i].cost.empty()) lists.ensure(root, i, thr - total, 1);
    if (lists.stopped()) return 0;
    total += root.cand[i].lower();
  }
  // As in the search: pairs only where the column bound leaves room (easy instances skip the work).
  if (total >= thr - kPairSlack * lists.problem().s || root.free.size() < 3) return std::min(total, thr);
  PairBounds pb;
  if (!pair_bounds(lists, root, thr, total, pb)) return thr;
  if (lists.stopped()) return std::min(total, thr);
  return std::min(thr, std::max(total, root.cost + pb.half));
}

}  // namespace homap::matching_detail
