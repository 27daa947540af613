#pragma once
// The target moved onto the real symplectic group: a primal guide for the exact search. The noise of C splits
// into a part normal to {S : Sᵀ K S = T} (removed by projecting) and a tangent part (kept); per column this
// leaves ~(2g+1)/(4g) of the squared noise, so far fewer integer points lie closer to a column of S than the
// wanted column does (0.6^g fewer for the volume of a ball in 2g dimensions).
#include <Eigen/Core>
#include <optional>

namespace homap::matching_detail {

/// Σ_j (x_j − y_j)ᵀ G (x_j − y_j): the matching objective's metric between real matrices.
double metric_distance(const Eigen::MatrixXd& G, const Eigen::MatrixXd& X, const Eigen::MatrixXd& Y);

struct RealProjection {
  Eigen::MatrixXd S;      ///< the local minimizer reached
  double distance = 0;    ///< Σ_j (s_j − c_j)ᵀ G (s_j − c_j)
  double residual = 0;    ///< ‖Sᵀ K S − T‖_F (tiny once converged)
  int steps = 0;          ///< iterations, including the (at most four) that only raised the penalty
};

/// A local minimizer of Σ_j (s_j − c_j)ᵀ G (s_j − c_j) over real S with Sᵀ K S = T (K, T antisymmetric and
/// invertible), by Gauss–Newton SQP steps from `start` (an integer feasible matrix is a good start): each step
/// is the exact minimizer of the objective on the linearized constraint (a Lyapunov equation, O(n³)),
/// shortened until obj + μ‖Sᵀ K S − T‖_F drops; where no step drops it while S is still off the group, μ grows
/// tenfold (up to 10⁴ μ). nullopt if Kᵀ S becomes singular or numbers non-finite.
std::optional<RealProjection> nearest_real_symplectic(const Eigen::MatrixXd& G, const Eigen::MatrixXd& C,
                                                      const Eigen::MatrixXd& K, const Eigen::MatrixXd& T,
                                                      const Eigen::MatrixXd& start, double mu,
                                                      int max_steps = 100);

}  // namespace homap::matching_detail
