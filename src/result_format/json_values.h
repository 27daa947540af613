#pragma once
// JSON <-> Eigen for the formats (matrices are lists of rows) and the checks every reader shares.
#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "homap/matching.h"
#include "homap/surface.h"

namespace homap::format_detail {

using nlohmann::json;

template <class Matrix>
json matrix_json(const Matrix& m) {
  json rows = json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    json row = json::array();
    for (Eigen::Index j = 0; j < m.cols(); ++j) row.push_back(m(i, j));
    rows.push_back(row);
  }
  return rows;
}

/// "<source>: key '<key>'": how every message about a key of a result or solve output begins.
std::string key_path(const std::string& source, const std::string& key);

/// The n x n matrix `m` (integers within int, or finite numbers); InputError "<where>: ..." naming the entry.
MatrixXi int_matrix(const json& m, size_t n, const std::string& where);
Eigen::MatrixXd real_matrix(const json& m, size_t n, const std::string& where);
/// A list of distinct-or-not column indices in [0, n).
std::vector<int> column_list(const json& v, size_t n, const std::string& where);

/// Checks "format" and "version" when present: a file of another format or a newer version is refused.
void check_format(const json& doc, std::string_view format, const std::string& source);

}  // namespace homap::format_detail
