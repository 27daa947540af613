// Exact inverse transpose of a unimodular integer matrix, and the columns in which two answers differ.
#include <Eigen/LU>
#include <cmath>

#include "homap/error.h"
#include "homap/matching.h"

namespace homap {

MatrixXi homology_map_of(const MatrixXi& cohomology_map) {
  const Eigen::Index n = cohomology_map.rows();
  if (cohomology_map.cols() != n) throw InputError("homology_map_of: the matrix is not square");
  if (n == 0) return MatrixXi(0, 0);
  // The entries of a unimodular matrix's inverse are integers (cofactors); a floating-point inverse rounds to
  // them for every matrix the solver can return, and the exact product below proves it.
  const Eigen::MatrixXd inv = cohomology_map.cast<double>().fullPivLu().inverse();
  MatrixXi H(n, n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) {
      const double x = std::round(inv(j, i));
      if (!(std::abs(x) < 1e9)) throw NumericalError("homology_map_of: the matrix is not unimodular");
      H(i, j) = int(x);
    }
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) {
      long long s = 0;
      for (Eigen::Index k = 0; k < n; ++k) s += (long long)H(k, i) * cohomology_map(k, j);
      if (s != (i == j)) throw NumericalError("homology_map_of: the matrix is not unimodular");
    }
  return H;
}

std::vector<int> differing_columns(const MatrixXi& x, const MatrixXi& y) {
  std::vector<int> out;
  for (Eigen::Index j = 0; j < x.cols(); ++j)
    if (x.col(j) != y.col(j)) out.push_back(int(j));
  return out;
}

}  // namespace homap
