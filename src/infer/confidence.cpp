// Confidence of an inference: resampled inferences and the fit of each column (docs/confidence.md).
#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include "homap/infer.h"
#include "infer/problem.h"

namespace homap {

std::string to_string(Support s) {
  return s == Support::Determined ? "determined" : s == Support::Completed ? "completed" : "ambiguous";
}

AnswerConfidence assess_confidence(const Surface& b, const PreparedPair& prepared, const InputMap& map,
                                   const InferResult& r, const InferOptions& options) {
  const Index n = 2 * r.genus;
  const MatchingResult& m = r.matching;
  const Eigen::MatrixXd& G = r.problem.gram;
  const Eigen::MatrixXd& C = r.problem.target;
  AnswerConfidence c;
  c.columns.resize(size_t(n));
  for (Index j = 0; j < n; ++j) {
    const Eigen::VectorXd mj = m.cohomology_map.col(j).cast<double>();
    const Eigen::VectorXd e = C.col(j) - mj;
    c.columns[size_t(j)].fit = std::sqrt(e.dot(G * e) / mj.dot(G * mj));
  }
  // The resampled and cross-check inferences: no runner-up, one thread, at most 2 s each.
  MatchingOptions quick = options.matching;
  quick.runner_up = false;
  quick.progress = nullptr;
  quick.threads = 1;
  quick.time_limit = std::min(options.matching.time_limit, 2.0);
  if (options.resample) {
    std::vector<int> agree(size_t(n), 0);
    double spread = 0;
    for (const Eigen::MatrixXcd& z : map.resampled_transports(prepared.potentials_a)) {
      const MatchingProblem problem =
          infer_detail::matching_problem(prepared, b, decode_forms(b, z), options.objective, options.metric,
                                         r.orientation.orientation, nullptr, nullptr,
                                         r.modulus_weights ? &z : nullptr);
      const MatrixXi answer = solve_symplectic_matching(problem, quick).cohomology_map;
      for (Index j = 0; j < n; ++j) {
        agree[size_t(j)] += answer.col(j) == m.cohomology_map.col(j);
        const Eigen::VectorXd e = problem.target.col(j) - C.col(j);
        spread += e.dot(G * e) / double(n);
      }
      ++c.resamples;
    }
    if (c.resamples > 0) {
      for (Index j = 0; j < n; ++j) c.columns[size_t(j)].agreement = double(agree[size_t(j)]) / c.resamples;
      // Fits without a third of the data scatter around the full estimate about half as much as it scatters
      // around its expectation (subsampling without replacement at 2/3: Var(sub − full) = Var(full) (1/f − 1)).
      c.target_spread = 2 * spread / c.resamples;
      c.evidence = (m.runner_up_objective - m.objective) / (2 * std::max(c.target_spread, 1e-300));
    }
  }
  c.margin = (m.runner_up_objective - m.objective) / m.unit;

  // Modulus weights discount low-modulus regions, which can hold a concentrated twist's evidence: where the plain
  // fit answers otherwise, the map does not decide between them (docs/robustness.md).
  std::vector<int> weight_dependent;
  if (r.modulus_weights) {
    const MatchingProblem unweighted = infer_detail::matching_problem(
        prepared, b, r.transported_forms, options.objective, options.metric, r.orientation.orientation);
    const MatrixXi plain = solve_symplectic_matching(unweighted, quick).cohomology_map;
    for (Index j = 0; j < n; ++j) {
      if (plain.col(j) != m.cohomology_map.col(j)) weight_dependent.push_back(int(j));
      // The answer must fit the plain target too: where the weighted one is closer to a wrong answer than the
      // plain one (homap example's twist lost to 80 % outliers: fit 0.26 weighted, 0.33 plain), the plain says so.
      const Eigen::VectorXd mj = m.cohomology_map.col(j).cast<double>();
      const Eigen::VectorXd e = unweighted.target.col(j) - mj;
      c.columns[size_t(j)].fit = std::max(c.columns[size_t(j)].fit, std::sqrt(e.dot(G * e) / mj.dot(G * mj)));
    }
  }

  const bool near_tie = c.resamples > 0 && m.runner_up && c.evidence < kNearTieEvidence;
  const auto contains = [](const std::vector<int>& v, Index j) { return std::find(v.begin(), v.end(), int(j)) != v.end(); };
  std::vector<int> unstable, loose, tied;
  for (Index j = 0; j < n; ++j) {
    ColumnConfidence& col = c.columns[size_t(j)];
    const bool uninformative = contains(m.uninformative_columns, j);
    if (near_tie && contains(m.runner_up_differing_columns, j)) {
      col.support = Support::Ambiguous;
      if (col.agreement == 1) tied.push_back(int(j));
    }
    if (contains(weight_dependent, j)) col.support = Support::Ambiguous;
    if (col.agreement < 1) {
      col.support = Support::Ambiguous;
      unstable.push_back(int(j));
    } else if ((col.fit > kMaxColumnFit || uninformative) && col.support != Support::Ambiguous) {
      col.support = Support::Completed;
      if (!uninformative) loose.push_back(int(j));
    }
    c.support = std::max(c.support, col.support);
  }
  if (!unstable.empty())
    c.warnings.push_back(fmt::format("column(s) {} change when the inference is repeated without a third of the "
                                     "correspondences: the map does not determine them",
                                     fmt::join(unstable, ", ")));
  if (!weight_dependent.empty())
    c.warnings.push_back(fmt::format("column(s) {} differ from the answer without modulus weights: the map does not "
                                     "decide between the two",
                                     fmt::join(weight_dependent, ", ")));
  if (!tied.empty())
    c.warnings.push_back(fmt::format("near tie: the runner-up differs in column(s) {} and is within the measured noise "
                                     "(evidence {:.2g} < {:g}: at least {:.0f} % as likely as the answer)",
                                     fmt::join(tied, ", "), c.evidence, kNearTieEvidence,
                                     100 * std::exp(-c.evidence)));
  if (!loose.empty())
    c.warnings.push_back(fmt::format("the transported classes of column(s) {} are far from the answer (the map is too "
                                     "degraded there); the constraint completed them with the simplest compatible "
                                     "classes",
                                     fmt::join(loose, ", ")));
  if (!m.uninformative_columns.empty())
    c.warnings.push_back(fmt::format("the map carries no information about column(s) {}; the constraint completed "
                                     "them with the simplest compatible classes",
                                     fmt::join(m.uninformative_columns, ", ")));
  if (infer_detail::orientation_warnings(r.orientation, c.warnings)) c.support = Support::Ambiguous;
  return c;
}

}  // namespace homap
