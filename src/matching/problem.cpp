#include "matching/problem.h"

#include <Eigen/Cholesky>
#include <cmath>

#include "matching/transvections.h"

namespace homap::matching_detail {

Problem::Problem(const Eigen::MatrixXd& G_, const Eigen::MatrixXd& C_, const MatrixXl& K_, const MatrixXl& T_)
    : n(static_cast<int>(G_.rows())), G(G_), C(C_), K(K_), T(T_) {
  Eigen::LLT<Eigen::MatrixXd> llt(G);
  double logdet = 0;
  for (int i = 0; i < n; ++i) logdet += 2 * std::log(llt.matrixL()(i, i));
  s = std::exp(logdet / n);
  Tinv = *unimodular_inverse(T);  // T is unimodular (validated): Ω_A
  right_dirs = transvection_directions(T);
  left_dirs = transvection_directions(K);
}

}  // namespace homap::matching_detail
