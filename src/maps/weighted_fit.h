#pragma once
// The weighted least-squares fits behind point-map transport (private to the maps stage).
#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

#include "homap/operators.h"

namespace homap::maps_detail {

/// Work done by a WeightedFit (for tests and benchmarks).
struct FitCounters {
  int factorizations = 0;  ///< numeric factorizations (the first one includes the symbolic analysis)
  int iterations = 0;      ///< conjugate-gradient iterations of refit(), in all
  int fallbacks = 0;       ///< refits whose iterations did not converge and that were factorized instead
  int dense_iterations = 0;  ///< conjugate-gradient iterations of the large dense fits (chunks of columns, in all)
};

/// min Σ_i c_i |(P_b z)_i − d_i|² + w zᴴ S z for any non-negative weights c and any w > 0, one column of d per
/// field. Every such system has the sparsity pattern of S (it contains the face-neighbour pattern of P_bᵀ P_b),
/// so all fits share one symbolic factorization; the numeric one is redone only when c or w change. Not safe for
/// concurrent use.
class WeightedFit {
 public:
  /// `many_systems`: several systems will be factorized (cross-validation), so a costlier symbolic analysis
  /// that makes each numeric factorization cheaper pays off (PositiveDefiniteSolver::Reuse::Many).
  /// `iterative_from`: from this many vertices of B, when every vertex of B carries a sample (a dense map), fits
  /// are solved by Jacobi-preconditioned conjugate gradients instead of factorized (see iterative()).
  WeightedFit(SparseMatrix P_b, SparseMatrix unit_smoothness, bool many_systems = true,
              Index iterative_from = kIterativeFrom);
  /// Unnormalized fields on B (|V_B| x d.cols()). The system must be positive definite (some c_i > 0).
  Eigen::MatrixXcd fit(const Eigen::VectorXd& c, double w, const Eigen::MatrixXcd& d) const;
  /// The same fit, for weights c that differ from `base` (also positive definite) in few samples (a
  /// cross-validation fold of a sparse map): the system of c is then a low-rank change of that of base, and
  /// conjugate gradients preconditioned by base's factorization at w, started from base's fit, converge in
  /// about as many iterations as samples changed. Used when refits_iteratively(changed samples, d.cols()), to a
  /// relative residual of kRefitTolerance per column; otherwise, or when the iterations do not converge in
  /// 2 (changed + 1) + 2, factorized like fit().
  Eigen::MatrixXcd refit(const Eigen::VectorXd& c, const Eigen::VectorXd& base, double w,
                         const Eigen::MatrixXcd& d) const;
  /// Whether the expected iterations cost less than a factorization: (changed + 2) solves of 2 · fields real
  /// columns within kRefitSolveBudget single-column solves (a numeric factorization of these systems costs
  /// about 70–120 of them; docs/transport.md, "Cost").
  static bool refits_iteratively(Index changed, Index fields) { return (changed + 2) * 2 * fields <= kRefitSolveBudget; }
  const SparseMatrix& evaluation() const { return P_b_; }
  /// Large dense maps: the factor of these systems (two-ring stencil) grows like |V_B|^1.5 in time and faster
  /// than |V_B| in memory, while with a sample at every vertex the data term keeps them well conditioned, so
  /// conjugate gradients with the diagonal as preconditioner converge in a number of iterations that does not
  /// grow with |V_B| (docs/transport.md, "Cost"). Then fit() and refit() of d iterate (when iterative(d.cols())) to a relative residual of
  /// kIterativeTolerance per column, each started from the last solution for the same weights c (another w,
  /// cross-validation's next grid point) or else the last solution of any c, and return the last solution
  /// exactly when asked again for the same c and w; a fit that does not converge within kIterationLimit is
  /// factorized instead (counted in fallbacks).
  /// Iterations cost in proportion to the fields, a factorization serves all of them: iterated only while the
  /// 2 · fields real columns are at most kIteratedColumns · sqrt(|V_B| / iterative_from) (32 columns, genus 8, at
  /// 100k vertices; 101, genus 25, at 1M).
  bool iterative(Index fields) const {
    return iterative_ && double(2 * fields) <= kIteratedColumns * std::sqrt(double(S_.rows()) / double(iterative_from_));
  }
  const FitCounters& counters() const { return counters_; }

  static constexpr Index kRefitSolveBudget = 64;
  static constexpr double kRefitTolerance = 1e-12;
  static constexpr Index kIterativeFrom = 50000;
  static constexpr double kIterativeTolerance = 1e-8;
  static constexpr int kIterationLimit = 500;
  static constexpr double kIteratedColumns = 22.6;

 private:
  void factor(const Eigen::VectorXd& c, double w) const;
  SparseMatrix assemble(const Eigen::VectorXd& c, double w) const;
  // The iterative fit of iterative(); false when it did not converge.
  bool iterate(const Eigen::VectorXd& c, double w, const Eigen::MatrixXcd& d, Eigen::MatrixXcd& z) const;
  // Jacobi-preconditioned conjugate gradients on W real columns at once, from x; false when not converged.
  template <int W>
  bool conjugate_gradients(const SparseMatrix& K, const Eigen::VectorXd& inverse_diagonal, const Eigen::MatrixXd& b,
                           Eigen::MatrixXd& x) const;
  Eigen::MatrixXcd dense_fit(const Eigen::VectorXd& c, double w, const Eigen::MatrixXcd& d) const;
  // (w S + P_bᵀ diag(c) P_b) x for real columns x, without assembling the matrix.
  Eigen::MatrixXd apply(const Eigen::VectorXd& c, double w, const Eigen::MatrixXd& x) const;

  SparseMatrix P_b_, P_bt_, S_;
  // For each sample, the positions in S_'s value array of the 3 x 3 entries P_bᵀ diag(c) P_b adds to (row-major
  // over the sample's nonzeros), so a system is assembled by a scatter into w S's values; empty when some entry
  // is outside S's pattern (then the sparse product is used).
  std::vector<Index> scatter_;
  bool many_systems_;
  mutable std::unique_ptr<PositiveDefiniteSolver> solver_;
  mutable Eigen::VectorXd factored_c_;
  mutable double factored_w_ = 0;
  mutable FitCounters counters_;
  bool iterative_ = false;
  Index iterative_from_ = kIterativeFrom;
  // iterative(): the last solution per weights c (the folds and the full map), most recent last.
  struct Solution {
    Eigen::VectorXd c;
    double w = 0;
    std::uint64_t d_hash = 0;  // of the data d it fits
    Eigen::MatrixXcd z;
  };
  mutable std::vector<Solution> solutions_;
};

}  // namespace homap::maps_detail
