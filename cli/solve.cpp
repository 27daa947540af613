// homap solve instance.json [-o result.json] [--time-limit S]: the exact symplectic matching solver alone.
// Input keys: gram (G), target (C), omega_a, omega_b (lists of lists). Output keys: cohomology_map,
// homology_map, objective, lower_bound, status, nodes, runner_up ({cohomology_map, objective} or null),
// uninformative_columns (columns of C nearest to 0), seconds.
#include <fmt/format.h>

#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "command.h"
#include "json_file.h"
#include "options.h"
#include "homap/error.h"
#include "homap/io.h"
#include "homap/matching.h"

namespace homap::cli {
namespace {

using nlohmann::json;

struct SolveArgs {
  std::string input, output;
  double time_limit = 60;
  double runner_up_gap = 4;
  bool no_runner_up = false;
  int threads = 0;
};

/// A rows x cols matrix from a list of lists; `integral` requires integers. Errors name file, key, entry.
template <class Matrix>
Matrix read_matrix(const json& doc, const std::string& file, const char* key, bool integral) {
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

json to_json(const MatrixXi& M) {
  json rows = json::array();
  for (Eigen::Index i = 0; i < M.rows(); ++i) {
    json row = json::array();
    for (Eigen::Index j = 0; j < M.cols(); ++j) row.push_back(M(i, j));
    rows.push_back(row);
  }
  return rows;
}

int run(const SolveArgs& args) {
  if (!args.output.empty()) check_output_path(args.output, {args.input});
  const json doc = read_json_file(args.input);
  if (!doc.is_object()) throw InputError(args.input + ": expected a JSON object with keys gram, target, omega_a, omega_b");
  MatchingProblem problem;
  problem.gram = read_matrix<Eigen::MatrixXd>(doc, args.input, "gram", false);
  problem.target = read_matrix<Eigen::MatrixXd>(doc, args.input, "target", false);
  problem.omega_a = read_matrix<MatrixXi>(doc, args.input, "omega_a", true);
  problem.omega_b = read_matrix<MatrixXi>(doc, args.input, "omega_b", true);

  MatchingOptions options;
  options.time_limit = args.time_limit;
  options.runner_up = !args.no_runner_up;
  options.runner_up_gap = args.runner_up_gap;
  options.threads = args.threads;
  if (Log::level > 0)
    options.progress = [](double t, double best, double lower, long long nodes) {
      std::cerr << fmt::format("solve: {:.1f} s, best {:.6g}, lower bound {:.6g}, {} nodes\n", t, best, lower, nodes);
    };
  MatchingResult r;
  try {
    r = solve_symplectic_matching(problem, options);
  } catch (const InputError& e) {
    throw InputError(args.input + ": " + e.what());
  }

  json out;
  out["cohomology_map"] = to_json(r.cohomology_map);
  out["homology_map"] = to_json(r.homology_map);
  out["objective"] = r.objective;
  out["lower_bound"] = r.lower_bound;
  out["status"] = to_string(r.status);
  out["nodes"] = r.nodes;
  if (r.runner_up)
    out["runner_up"] = json{{"cohomology_map", to_json(*r.runner_up)},
                            {"homology_map", to_json(*r.runner_up_homology_map)},
                            {"objective", r.runner_up_objective},
                            {"differing_columns", r.runner_up_differing_columns}};
  else
    out["runner_up"] = nullptr;
  out["uninformative_columns"] = r.uninformative_columns;
  out["seconds"] = r.seconds;
  const std::string text = out.dump(2) + "\n";
  if (args.output.empty())
    std::cout << text;
  else
    write_atomically(args.output, [&](std::ostream& os) { os << text; });
  if (Log::level > 0)
    std::cerr << fmt::format("solve: {}, objective {:.6g}, lower bound {:.6g}, {} nodes, {:.3f} s\n",
                             to_string(r.status), r.objective, r.lower_bound, r.nodes, r.seconds);
  return 0;
}

const Registration registration{Command{
    "solve", "Solve one symplectic matching instance exactly (JSON: gram, target, omega_a, omega_b)",
    [](CLI::App& sub) -> std::function<int()> {
      auto args = std::make_shared<SolveArgs>();
      sub.add_option("instance", args->input, "instance JSON with keys gram, target, omega_a, omega_b")->required();
      sub.add_option("-o,--output", args->output, "result JSON (default: standard output)");
      sub.add_option("--time-limit", args->time_limit, "seconds; then the best matrix and a certified bound return")
          ->capture_default_str()
          ->check(finite_in(0, 1e9));
      sub.add_option("--runner-up-gap", args->runner_up_gap, "search the runner-up up to best + gap·det(G)^{1/n}")
          ->capture_default_str()
          ->check(finite_in(0, 1e6));
      sub.add_flag("--no-runner-up", args->no_runner_up, "do not search the runner-up");
      sub.add_option("--threads", args->threads, "search threads (0: one per core; the answer is the same for any)")
          ->capture_default_str()
          ->check(CLI::Range(0, MatchingOptions::kMaxThreads));
      return [args] { return run(*args); };
    }}};

}  // namespace
}  // namespace homap::cli
