// The columns in which two answers differ.
#include "homap/matching.h"

namespace homap {

std::vector<int> differing_columns(const MatrixXi& x, const MatrixXi& y) {
  std::vector<int> out;
  for (Eigen::Index j = 0; j < x.cols(); ++j)
    if (x.col(j) != y.col(j)) out.push_back(int(j));
  return out;
}

}  // namespace homap
