// Hungarian method (shortest augmenting paths with potentials) on the negated weights; the diagonal gets
// a cost larger than any derangement can save, so it is never chosen when r ≥ 2.
#include "matching/assignment.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "homap/error.h"

namespace homap::matching_detail {

double max_derangement_weight(const Eigen::MatrixXd& P, std::vector<int>* sigma) {
  const int r = static_cast<int>(P.rows());
  if (r < 2 || P.cols() != r) throw NumericalError("max_derangement_weight: needs a square matrix of size >= 2");
  double span = 0;
  for (int i = 0; i < r; ++i)
    for (int j = 0; j < r; ++j)
      if (i != j) {
        if (!std::isfinite(P(i, j))) throw NumericalError("max_derangement_weight: non-finite weight");
        span = std::max(span, std::abs(P(i, j)));
      }
  const double forbidden = 4.0 * r * (span + 1);
  auto cost = [&](int i, int j) { return i == j ? forbidden : -P(i, j); };

  // 1-based rows/columns; column 0 is the virtual start of each augmenting path.
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<double> u(r + 1, 0), v(r + 1, 0);
  std::vector<int> row_of(r + 1, 0), way(r + 1, 0);
  for (int i = 1; i <= r; ++i) {
    row_of[0] = i;
    int j0 = 0;
    std::vector<double> slack(r + 1, kInf);
    std::vector<char> used(r + 1, 0);
    do {
      used[j0] = 1;
      const int i0 = row_of[j0];
      double delta = kInf;
      int j1 = 0;
      for (int j = 1; j <= r; ++j) {
        if (used[j]) continue;
        const double c = cost(i0 - 1, j - 1) - u[i0] - v[j];
        if (c < slack[j]) slack[j] = c, way[j] = j0;
        if (slack[j] < delta) delta = slack[j], j1 = j;
      }
      for (int j = 0; j <= r; ++j) {
        if (used[j]) u[row_of[j]] += delta, v[j] -= delta;
        else slack[j] -= delta;
      }
      j0 = j1;
    } while (row_of[j0] != 0);
    do {
      const int j1 = way[j0];
      row_of[j0] = row_of[j1];
      j0 = j1;
    } while (j0);
  }
  std::vector<int> s(r);
  for (int j = 1; j <= r; ++j) s[row_of[j] - 1] = j - 1;
  // Summing the chosen weights (not the potentials) keeps the value an exact sum of entries of P.
  double total = 0;
  for (int i = 0; i < r; ++i) {
    if (s[i] == i) throw NumericalError("max_derangement_weight: no derangement found");
    total += P(i, s[i]);
  }
  if (sigma) *sigma = std::move(s);
  return total;
}

}  // namespace homap::matching_detail
