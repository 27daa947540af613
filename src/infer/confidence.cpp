// Confidence of an inference: resampled inferences, the fit of each column and the runner-up margin.
#include <Eigen/Cholesky>
#include <chrono>
#include <cmath>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include "homap/infer.h"
#include "infer/problem.h"

namespace homap {

AnswerConfidence assess_confidence(const Surface& /*a*/, const Surface& b, const PreparedPair& prepared,
                                   const InputMap& map, const InferResult& r, const InferOptions& options) {
  const Index n = 2 * r.genus;
  const MatchingResult& m = r.matching;
  const Eigen::MatrixXd& G = r.problem.gram;
  const Eigen::MatrixXd& C = r.problem.target;
  AnswerConfidence c;
  c.columns.resize(size_t(n));
  c.margin = (m.runner_up_objective - m.objective) / m.unit;
  for (Index j = 0; j < n; ++j) {
    const Eigen::VectorXd mj = m.cohomology_map.col(j).cast<double>();
    const Eigen::VectorXd e = C.col(j) - mj;
    c.columns[size_t(j)].fit = std::sqrt(e.dot(G * e) / mj.dot(G * mj));
  }
  if (options.confidence_resamples > 0) {
    MatchingOptions quick = options.matching;
    quick.runner_up = false;
    quick.progress = nullptr;
    quick.threads = 1;
    quick.time_limit = std::min(options.matching.time_limit, 2.0);
    std::vector<int> agree(size_t(n), 0);
    for (const Eigen::MatrixXcd& z : map.resampled_transports(prepared.potentials_a, r.map_stats.smoothness,
                                                              options.confidence_resamples, options.resample_share,
                                                              0x5EED5EEDull)) {
      const MatchingProblem problem =
          infer_detail::matching_problem(prepared, b, decode_forms(b, z), options.objective, options.metric);
      const MatrixXi s = solve_symplectic_matching(problem, quick).cohomology_map;
      for (Index j = 0; j < n; ++j) {
        const Eigen::VectorXd e = problem.target.col(j) - C.col(j);
        c.target_spread += e.dot(G * e) / double(n);
      }
      ++c.resamples;
      for (Index j = 0; j < n; ++j) agree[size_t(j)] += s.col(j) == m.cohomology_map.col(j);
    }
    for (Index j = 0; j < n && c.resamples > 0; ++j) c.columns[size_t(j)].agreement = double(agree[size_t(j)]) / c.resamples;
    if (c.resamples > 0) {
      c.target_spread /= c.resamples;
      // Half-samples scatter about as much around the full estimate as the full estimate scatters around its
      // expectation, so target_spread estimates σ² = E[eᵀ G e] / n of C's errors e; for Gaussian errors with
      // covariance (σ² / n)·n G⁻¹ the log-likelihood ratio of answer and runner-up is their gap / (2σ²).
      c.evidence = (m.runner_up_objective - m.objective) / (2 * std::max(c.target_spread, 1e-300));
    }
  }
  std::vector<int> unstable, loose;
  for (Index j = 0; j < n; ++j) {
    ColumnConfidence& col = c.columns[size_t(j)];
    const bool uninformative = std::find(m.uninformative_columns.begin(), m.uninformative_columns.end(), int(j)) !=
                               m.uninformative_columns.end();
    col.determined = col.agreement == 1 && col.fit <= kMaxColumnFit && !uninformative;
    if (col.agreement < 1) unstable.push_back(int(j));
    if (col.fit > kMaxColumnFit) loose.push_back(int(j));
    c.determined &= col.determined;
  }
  if (!unstable.empty())
    c.warnings.push_back(fmt::format("column(s) {} change when the inference is repeated on random halves of the "
                                     "correspondences", fmt::join(unstable, ", ")));
  if (!loose.empty())
    c.warnings.push_back(fmt::format("the transported classes of column(s) {} are far from any integer class (the "
                                     "map is too degraded there to pin them down)", fmt::join(loose, ", ")));
  if (!m.uninformative_columns.empty())
    c.warnings.push_back(fmt::format("the map carries no information about column(s) {}",
                                     fmt::join(m.uninformative_columns, ", ")));
  if (c.margin < kMinMargin) {
    c.determined = false;
    c.warnings.push_back(fmt::format("the runner-up is almost as good as the answer (margin {:.2g} lattice units, "
                                     "needs {:.2g})", c.margin, kMinMargin));
  }
  return c;
}

}  // namespace homap
