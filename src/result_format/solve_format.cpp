// The files of `homap solve`: the instance it reads and the answer it writes (docs/result-format.md).
#include <cmath>
#include <fmt/format.h>

#include "homap/error.h"
#include "homap/result_format.h"
#include "result_format/json_values.h"

namespace homap {

using format_detail::int_matrix;
using format_detail::json;
using format_detail::key_path;
using format_detail::matrix_json;

namespace {

/// A square matrix from a list of lists; `integral` requires integers. Errors name file, key, entry.
template <class Matrix>
Matrix instance_matrix(const json& doc, const std::string& file, const char* key, bool integral) {
  if (!doc.contains(key)) throw InputError(file + ": missing key \"" + key + "\"");
  const json& rows = doc.at(key);
  if (!rows.is_array()) throw InputError(file + ": \"" + key + "\" must be a list of lists");
  const size_t n = rows.size();
  for (size_t i = 0; i < n; ++i)  // all rows before allocating n x n
    if (!rows[i].is_array() || rows[i].size() != n)
      throw InputError(fmt::format("{}: \"{}\" row {} must be a list of {} numbers (the matrix is square)", file,
                                   key, i, n));
  Matrix M(n, n);
  for (size_t i = 0; i < n; ++i) {
    const json& row = rows[i];
    for (size_t j = 0; j < n; ++j) {
      const json& v = row[j];
      if (!v.is_number())
        throw InputError(fmt::format("{}: \"{}\" entry ({}, {}) is not a number", file, key, i, j));
      if (integral) {
        const double d = v.get<double>();
        if (!v.is_number_integer() && !(std::isfinite(d) && d == std::round(d)))
          throw InputError(fmt::format("{}: \"{}\" entry ({}, {}) is not an integer", file, key, i, j));
        if (std::abs(d) > 1e9) throw InputError(fmt::format("{}: \"{}\" entry ({}, {}) is too large", file, key, i, j));
        M(i, j) = static_cast<typename Matrix::Scalar>(std::llround(d));
      } else {
        M(i, j) = v.get<double>();
      }
    }
  }
  return M;
}

const json& required(const json& doc, const char* key, const std::string& source) {
  if (!doc.contains(key)) throw InputError(key_path(source, key) + " is missing (expected the output of homap solve)");
  return doc[key];
}

double number(const json& doc, const char* key, const std::string& source) {
  const json& v = required(doc, key, source);
  if (!v.is_number()) throw InputError(key_path(source, key) + ": expected a number, got " + v.dump().substr(0, 80));
  return v.get<double>();
}

}  // namespace

MatchingProblem parse_matching_problem(const json& doc, const std::string& source) {
  if (!doc.is_object()) throw InputError(source + ": expected a JSON object with keys gram, target, omega_a, omega_b");
  MatchingProblem problem;
  problem.gram = instance_matrix<Eigen::MatrixXd>(doc, source, "gram", false);
  problem.target = instance_matrix<Eigen::MatrixXd>(doc, source, "target", false);
  problem.omega_a = instance_matrix<MatrixXi>(doc, source, "omega_a", true);
  problem.omega_b = instance_matrix<MatrixXi>(doc, source, "omega_b", true);
  return problem;
}

MatchingProblem read_matching_problem(const std::string& path) {
  return parse_matching_problem(read_json_file(path), path);
}

std::string solve_json(const MatchingResult& r) {
  json out;
  out["format"] = std::string(kSolveFormat);
  out["version"] = kFormatVersion;
  out["cohomology_map"] = matrix_json(r.cohomology_map);
  out["homology_map"] = matrix_json(r.homology_map);
  out["objective"] = r.objective;
  out["lower_bound"] = r.lower_bound;
  out["status"] = to_string(r.status);
  out["nodes"] = r.nodes;
  if (r.runner_up)
    out["runner_up"] = json{{"cohomology_map", matrix_json(*r.runner_up)},
                            {"homology_map", matrix_json(*r.runner_up_homology_map)},
                            {"objective", r.runner_up_objective},
                            {"differing_columns", r.runner_up_differing_columns}};
  else
    out["runner_up"] = nullptr;
  out["runner_up_lower_bound"] = r.runner_up_objective;
  out["runner_up_proven"] = r.runner_up_proven;
  out["unit"] = r.unit;
  out["uninformative_columns"] = r.uninformative_columns;
  out["seconds"] = r.seconds;
  return out.dump(2) + "\n";
}

MatchingResult parse_solve_output(const json& doc, const std::string& source) {
  if (!doc.is_object()) throw InputError(source + ": expected a JSON object (the output of homap solve)");
  format_detail::check_format(doc, kSolveFormat, source);
  const json& m = required(doc, "cohomology_map", source);
  const size_t n = m.is_array() ? m.size() : 0;
  MatchingResult r;
  r.cohomology_map = int_matrix(m, n, key_path(source, "cohomology_map"));
  r.homology_map = int_matrix(required(doc, "homology_map", source), n, key_path(source, "homology_map"));
  r.objective = number(doc, "objective", source);
  r.lower_bound = number(doc, "lower_bound", source);
  const json& status = required(doc, "status", source);
  if (status != "optimal" && status != "time_limit" && status != "cutoff")
    throw InputError(key_path(source, "status") + ": expected \"optimal\", \"time_limit\" or \"cutoff\", got " +
                     status.dump().substr(0, 80));
  r.status = status == "optimal"  ? MatchingStatus::Optimal
             : status == "cutoff" ? MatchingStatus::Cutoff
                                  : MatchingStatus::TimeLimit;
  const json& nodes = required(doc, "nodes", source);
  if (!nodes.is_number_integer() || nodes.get<long long>() < 0)
    throw InputError(key_path(source, "nodes") + ": expected a non-negative integer");
  r.nodes = nodes.get<long long>();
  const json& ru = required(doc, "runner_up", source);
  const std::string ru_key = key_path(source, "runner_up");
  if (!ru.is_null()) {
    if (!ru.is_object()) throw InputError(ru_key + ": expected null or an object");
    for (const char* key : {"cohomology_map", "homology_map", "objective", "differing_columns"})
      if (!ru.contains(key)) throw InputError(ru_key + "." + key + " is missing");
    r.runner_up = int_matrix(ru["cohomology_map"], n, ru_key + ".cohomology_map");
    r.runner_up_homology_map = int_matrix(ru["homology_map"], n, ru_key + ".homology_map");
    if (!ru["objective"].is_number()) throw InputError(ru_key + ".objective: expected a number");
    r.runner_up_differing_columns = format_detail::column_list(ru["differing_columns"], n, ru_key + ".differing_columns");
  }
  // Written since version 1 (older files lack them): the bound alone, whether it is proven, the lattice unit.
  r.runner_up_objective = doc.contains("runner_up_lower_bound") ? number(doc, "runner_up_lower_bound", source)
                          : r.runner_up                         ? ru["objective"].get<double>()
                                                                : 0;
  if (doc.contains("runner_up_proven")) {
    if (!doc["runner_up_proven"].is_boolean()) throw InputError(key_path(source, "runner_up_proven") + ": expected true or false");
    r.runner_up_proven = doc["runner_up_proven"].get<bool>();
  }
  if (doc.contains("unit")) r.unit = number(doc, "unit", source);
  r.uninformative_columns =
      format_detail::column_list(required(doc, "uninformative_columns", source), n, key_path(source, "uninformative_columns"));
  r.seconds = number(doc, "seconds", source);
  return r;
}

}  // namespace homap
