// Candidate lists at a node (candidates.h): lattice reduction, enumeration, lazy inheritance, children.
#include "matching/candidates.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <utility>

#include "homap/error.h"
#include "matching/tuning.h"

namespace homap::matching_detail {
namespace {

/// Sets an inheriting list's frontier from its cursor; a fully scanned source ends (the list then continues
/// from the source's frontier, never below the floor).
void seek_frontier(Candidates& c) {
  const Candidates& src = *c.source;
  if (c.cursor < src.size()) {
    c.frontier = src.cost[c.cursor];
  } else {
    c.frontier = std::max(src.frontier, c.floor);
    c.source = nullptr;
  }
}

}  // namespace

Node Lists::fresh_root() const {
  Node root;
  for (int j = 0; j < p_.n; ++j) root.free.push_back(j);
  root.cand.resize(p_.n);
  for (auto& c : root.cand) c.z0 = VectorXl::Zero(p_.n);
  root.M = MatrixXl::Zero(p_.n, p_.n);
  root.B = MatrixXl::Identity(p_.n, p_.n);
  root.KB = p_.K;
  return root;
}

// M is unimodular, so the lattice {z : m_iᵀ K z = 0, i ∉ subset} is spanned by the columns `subset` of N⁻¹,
// N = MᵀK, and m_j lies in free column j's coset.
Node Lists::neighbourhood(const MatrixXl& M, const MatrixXl& Ninv, const std::vector<int>& subset) const {
  Node node;
  node.M = M;
  node.free = subset;
  node.cand.resize(subset.size());
  node.B.resize(p_.n, static_cast<Eigen::Index>(subset.size()));
  std::vector<char> in(p_.n, 0);
  for (size_t i = 0; i < subset.size(); ++i) {
    in[subset[i]] = 1;
    node.cand[i].z0 = M.col(subset[i]);
    node.B.col(static_cast<Eigen::Index>(i)) = Ninv.col(subset[i]);
  }
  node.KB = multiply(p_.K, node.B);
  for (int j = 0; j < p_.n; ++j)
    if (!in[j]) node.cost += p_.column_cost(j, M.col(j).data());
  return node;
}

Node Lists::make_child(const Node& node, int p, size_t e, const std::vector<double>* floors) const {
  const int d = static_cast<int>(node.B.cols());
  const i64* z = node.cand[p].point(e, p_.n);
  // w = zᵀ K B has gcd 1 (admissibility); Euclid by unimodular column operations V gives wᵀV = ±e_a.
  std::vector<i64> w(d);
  for (int k = 0; k < d; ++k) {
    i128 v = 0;
    for (int l = 0; l < p_.n; ++l) v += static_cast<i128>(z[l]) * node.KB(l, k);
    w[k] = narrow(v);
  }
  MatrixXl V = MatrixXl::Identity(d, d);
  int a = -1;
  for (;;) {
    a = -1;
    for (int k = 0; k < d; ++k)
      if (w[k] != 0 && (a < 0 || std::llabs(w[k]) < std::llabs(w[a]))) a = k;
    bool single = true;
    for (int k = 0; k < d; ++k) {
      if (k == a || w[k] == 0) continue;
      const i64 q = w[k] / w[a];
      w[k] -= q * w[a];
      for (int r = 0; r < d; ++r) V(r, k) = narrow(static_cast<i128>(V(r, k)) - static_cast<i128>(q) * V(r, a));
      if (w[k] != 0) single = false;
    }
    if (single) break;
  }
  if (a < 0 || std::llabs(w[a]) != 1) throw NumericalError("matching: inadmissible branching candidate");
  MatrixXl others(d, d - 1);
  for (int k = 0, o = 0; k < d; ++k)
    if (k != a) others.col(o++) = V.col(k);
  const VectorXl x = V.col(a) * w[a];
  const VectorXl Bx = multiply(node.B, MatrixXl(x));

  Node child;
  child.M = node.M;
  const int jp = node.free[p];
  for (int l = 0; l < p_.n; ++l) child.M(l, jp) = z[l];
  child.cost = node.cost + node.cand[p].cost[e];
  child.B = multiply(node.B, others);
  child.KB = multiply(node.KB, others);
  const VectorXl kz = p_.pairing_vector(z);
  for (size_t k = 0; k < node.free.size(); ++k) {
    if (static_cast<int>(k) == p) continue;
    const Candidates& ck = node.cand[k];
    const int jk = node.free[k];
    const i64 t = p_.T(jp, jk);
    Candidates nc;
    const i64 lift = narrow(static_cast<i128>(t) - p_.pairing(kz, ck.z0.data()));
    nc.z0.resize(p_.n);
    for (int l = 0; l < p_.n; ++l) nc.z0(l) = narrow(static_cast<i128>(ck.z0(l)) + static_cast<i128>(lift) * Bx(l));
    nc.floor = floors ? std::max(ck.floor, (*floors)[k]) : ck.floor;
    nc.source = &ck;
    nc.source_kz = kz;
    nc.source_t = t;
    nc.cursor = first_at_floor(ck, nc.floor);
    seek_frontier(nc);
    nc.visits = ck.visits;
    child.free.push_back(jk);
    child.cand.push_back(std::move(nc));
  }
  return child;
}

void Lists::reduce(Node& node) const {
  lll_reduce(node.B, p_.G);
  node.KB = multiply(p_.K, node.B);
  const Eigen::MatrixXd Bd = node.B.cast<double>();
  const Eigen::MatrixXd GB = p_.G * Bd;
  Eigen::LLT<Eigen::MatrixXd> llt(Bd.transpose() * GB);
  if (llt.info() != Eigen::Success) throw NumericalError("matching: sublattice Gram matrix is not positive definite");
  node.R = llt.matrixU();
  node.GBt = GB.transpose();
  node.reduced = true;
  for (size_t i = 0; i < node.free.size(); ++i) {  // recenter z0 near the target (keeps numbers small)
    auto& c = node.cand[i];
    const Eigen::VectorXd y = center(node, node.free[i], c.z0);
    VectorXl shift(y.size());
    for (Eigen::Index k = 0; k < y.size(); ++k) {
      if (!(std::abs(y(k)) < 1e9)) throw NumericalError("matching: coset offset out of range");
      shift(k) = static_cast<i64>(std::round(y(k)));
    }
    const VectorXl moved = multiply(node.B, MatrixXl(shift));
    for (int l = 0; l < p_.n; ++l) c.z0(l) = narrow(static_cast<i128>(c.z0(l)) + moved(l));
  }
}

/// y* minimizing (z0 + B y − c_j)ᵀ G (z0 + B y − c_j) over real y.
Eigen::VectorXd Lists::center(const Node& node, int j, const VectorXl& z0) const {
  const Eigen::VectorXd u = p_.C.col(j) - z0.cast<double>();
  Eigen::VectorXd y = node.GBt * u;
  node.R.transpose().triangularView<Eigen::Lower>().solveInPlace(y);
  node.R.triangularView<Eigen::Upper>().solveInPlace(y);
  return y;
}

/// The enumeration ball of free column i for costs below `radius`: centre y* in lattice coordinates,
/// squared radius and residual (cost = residual + distance², the residual being the coset's distance from c_j).
std::tuple<Eigen::VectorXd, double, double> Lists::coset_ball(const Node& node, int i, double radius) const {
  const Candidates& c = node.cand[i];
  const int j = node.free[i];
  Eigen::VectorXd y = center(node, j, c.z0);
  const Eigen::VectorXd r = p_.C.col(j) - c.z0.cast<double>() - node.B.cast<double>() * y;
  const double residual = std::max(0.0, r.dot(p_.G * r));
  return {std::move(y), radius - residual + 1e-9 * (std::abs(radius) + p_.s), residual};
}

/// z = z0 + B a: the coset point of free column i with lattice coordinates a.
void Lists::coset_point(const Node& node, int i, const std::vector<i64>& a, std::vector<i64>& z) const {
  const VectorXl& z0 = node.cand[i].z0;
  const Eigen::Index d = node.B.cols();
  for (int l = 0; l < p_.n; ++l) {
    long long v = z0(l);  // 64-bit with overflow checks; exact 128-bit only when needed
    bool fast = true;
    for (Eigen::Index k = 0; k < d && fast; ++k) {
      long long p;
      fast = !__builtin_mul_overflow(node.B(l, k), a[k], &p) && !__builtin_add_overflow(v, p, &v);
    }
    if (fast && v < kEntryLimit && v > -kEntryLimit) {
      z[l] = v;
      continue;
    }
    i128 w = z0(l);
    for (Eigen::Index k = 0; k < d; ++k) w += static_cast<i128>(node.B(l, k)) * a[k];
    z[l] = narrow(w);
  }
}

size_t first_at_floor(const Candidates& c, double floor) {
  return static_cast<size_t>(std::lower_bound(c.cost.begin(), c.cost.end(), floor) - c.cost.begin());
}

void Lists::pull(Node& node, int i, double radius, size_t want) const {
  Candidates& c = node.cand[i];
  while (c.source && c.size() < want) {
    const Candidates& src = *c.source;
    if (src.cost[c.cursor] >= radius) break;
    const i64* z = src.point(c.cursor, p_.n);
    if (p_.pairs_to(c.source_kz, z, c.source_t) && p_.admissible(node.KB, z)) {
      c.cost.push_back(src.cost[c.cursor]);
      c.points.insert(c.points.end(), z, z + p_.n);
    }
    ++c.cursor;
    seek_frontier(c);
  }
}

void Lists::detach(Node& node) const {
  for (int i = 0; i < static_cast<int>(node.free.size()); ++i) pull(node, i, kInf, SIZE_MAX);
}

/// Appends the admissible coset points with frontier <= cost < radius; false if the enumeration would
/// visit more than cap nodes (then nothing changes).
bool Lists::extend(Node& node, int i, double radius, long long cap) {
  Candidates& c = node.cand[i];
  const int j = node.free[i];
  const auto [y, ball, residual] = coset_ball(node, i, radius);
  // residual + q (q from the enumeration) is the cost up to rounding: points clearly inside the listed
  // frontier are skipped without forming them; the others get the exact cost, as everywhere else.
  const double margin = 1e-7 * (std::abs(radius) + p_.s) * (1 + static_cast<double>(c.z0.squaredNorm()));
  // Chunked flat storage: ball enumerations can emit millions of points; per-point vectors cost more to
  // allocate and free than the enumeration, and regrowing one huge vector copies hundreds of MB between
  // two deadline checks.
  constexpr size_t kChunk = 4096;  // points per chunk
  std::vector<std::pair<double, size_t>> fresh;  // (cost, index): a cache-friendly sort key
  std::vector<std::vector<i64>> chunks;
  auto fresh_point = [&](size_t e) { return chunks[e / kChunk].data() + (e % kChunk) * p_.n; };
  std::vector<i64> z(p_.n);
  long long visits = 0;
  const double started = budget_.elapsed();
  const bool complete = enumerate_ball(
      node.R, y, ball, cap,
      [&](const std::vector<i64>& coef, double q) {
        if (residual + q < c.frontier - margin) return;
        coset_point(node, i, coef, z);
        const double f = p_.column_cost(j, z.data());
        if (f >= c.frontier && f < radius && p_.admissible(node.KB, z.data())) {
          if (fresh.size() % kChunk == 0) chunks.emplace_back().reserve(kChunk * p_.n);
          chunks.back().insert(chunks.back().end(), z.begin(), z.end());
          fresh.emplace_back(f, fresh.size());
        }
      },
      &visits, [this] { return tick(); });
  if (!complete || tick()) return false;  // sorting a huge list past the deadline would overrun it
  std::sort(fresh.begin(), fresh.end(), [&](const auto& x, const auto& y) {  // by cost, then lexicographically
    if (x.first != y.first) return x.first < y.first;
    const i64 *px = fresh_point(x.second), *py = fresh_point(y.second);
    return std::lexicographical_compare(px, px + p_.n, py, py + p_.n);
  });
  c.cost.reserve(c.cost.size() + fresh.size());
  c.points.reserve(c.points.size() + fresh.size() * p_.n);
  // A point listed by first_point sits at the old frontier and is found again: skip that copy.
  const size_t tail = !c.cost.empty() && c.cost.back() >= c.frontier ? c.size() - 1 : SIZE_MAX;
  for (const auto& [f, e] : fresh) {
    const i64* pe = fresh_point(e);
    if (tail != SIZE_MAX && f == c.cost[tail] && std::equal(pe, pe + p_.n, c.point(tail, p_.n))) continue;
    c.cost.push_back(f);
    c.points.insert(c.points.end(), pe, pe + p_.n);
  }
  budget_.record_enumeration(budget_.elapsed() - started, visits);
  c.frontier = radius;
  c.visits = visits;
  return true;
}

/// Lists the cheapest admissible point below `radius` of an empty candidate list, by a shrinking-radius
/// search (growing balls from the frontier revisit every closer point each time, which is slow when the
/// coset lies far from the target). False if the search hit its visit cap (nothing changes then).
bool Lists::first_point(Node& node, int i, double radius, long long cap) {
  Candidates& c = node.cand[i];
  const int j = node.free[i];
  const auto [y, ball, residual] = coset_ball(node, i, radius);
  std::vector<i64> z(p_.n), coef;
  long long visits = 0;
  const double dist = closest_point(
      node.R, y, ball, cap,
      [&](const std::vector<i64>& a) {
        coset_point(node, i, a, z);
        return p_.admissible(node.KB, z.data()) && p_.column_cost(j, z.data()) >= c.floor;
      },
      coef, &visits, [this] { return tick(); });
  if (std::isnan(dist)) return false;
  c.visits = std::max(c.visits, visits);
  if (std::isinf(dist)) {  // no admissible point below the radius
    c.frontier = std::max(c.frontier, radius);
    return true;
  }
  coset_point(node, i, coef, z);
  const double f = p_.column_cost(j, z.data());
  c.cost.push_back(f);
  c.points.insert(c.points.end(), z.begin(), z.end());
  c.frontier = std::max(c.frontier, f);
  return true;
}

void Lists::ensure(Node& node, int i, double radius, size_t want, int max_splits, long long max_cap) {
  Candidates& c = node.cand[i];
  int splits = 0;
  pull(node, i, radius, want);
  if (c.source) return;  // want points below radius, or none inherited below it
  if (c.frontier < radius && c.size() < want && !node.reduced) reduce(node);
  if (c.cost.empty() && want >= 1 && c.frontier < radius) {
    first_point(node, i, radius, std::min(max_cap, kBaseCap * 64));
    if (tick()) return;
  }
  while (c.frontier < radius && c.size() < want) {
    if (c.frontier > 1e12 * (p_.s + 1)) {  // no admissible point anywhere near: a dead end
      c.frontier = kInf;
      return;
    }
    const bool grow = want != SIZE_MAX || !std::isfinite(radius);
    double target = grow ? std::min(radius, std::max(2 * c.frontier, c.frontier + p_.s / 2)) : radius;
    long long cap = std::min({max_cap, std::max(kBaseCap, 4 * c.visits), budget_.affordable_visits()});
    while (!extend(node, i, target, cap)) {
      if (++splits > max_splits) return;
      const double step = (target - c.frontier) / 4;
      if (step < 1e-9 * (p_.s + c.frontier))
        cap *= 4;
      else
        target = c.frontier + step;
      if (tick()) return;
    }
    if (tick()) return;
  }
}

}  // namespace homap::matching_detail
