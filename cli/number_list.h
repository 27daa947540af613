#pragma once
// Vectors given as option values ("1 0 -1 0", "1,2,3,4" or "[1 2 3 4]"), checked for count and finiteness.
#include <fmt/format.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "homap/error.h"

namespace homap::cli {

/// `expected` finite numbers separated by blanks or commas (brackets ignored); InputError naming the option.
inline Eigen::VectorXd parse_number_list(const std::string& text, Eigen::Index expected, const std::string& option) {
  std::string cleaned = text;
  for (char& c : cleaned)
    if (c == ',' || c == '[' || c == ']') c = ' ';
  std::istringstream in(cleaned);
  std::vector<double> values;
  std::string token;
  while (in >> token) {
    size_t used = 0;
    double x = 0;
    try {
      x = std::stod(token, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != token.size() || !std::isfinite(x))
      throw InputError(fmt::format("{} \"{}\": \"{}\" is not a finite number", option, text, token));
    values.push_back(x);
  }
  if (Eigen::Index(values.size()) != expected)
    throw InputError(fmt::format("{} \"{}\": {} numbers, expected 2g = {}", option, text, values.size(), expected));
  return Eigen::Map<Eigen::VectorXd>(values.data(), expected);
}

/// The same, every entry an integer.
inline Eigen::VectorXi parse_integer_list(const std::string& text, Eigen::Index expected, const std::string& option) {
  const Eigen::VectorXd x = parse_number_list(text, expected, option);
  for (Eigen::Index i = 0; i < x.size(); ++i)
    if (x[i] != std::round(x[i]) || std::abs(x[i]) > 1e9)
      throw InputError(fmt::format("{} \"{}\": entry {} ({}) is not an integer", option, text, i, x[i]));
  return x.cast<int>();
}

}  // namespace homap::cli
