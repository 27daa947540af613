// homap solve instance.json [-o result.json] [--time-limit S]: the exact symplectic matching solver alone.
// Input keys: gram (G), target (C), omega_a, omega_b (lists of lists); the output: solve_json
// (docs/result-format.md).
#include <fmt/format.h>

#include <iostream>

#include "command.h"
#include "options.h"
#include "homap/error.h"
#include "homap/io.h"
#include "homap/matching.h"
#include "homap/result_format.h"

namespace homap::cli {
namespace {

struct SolveArgs {
  std::string input, output;
  double time_limit = 60;
  double runner_up_gap = 4;
  bool no_runner_up = false;
  int threads = 0;
};

int run(const SolveArgs& args) {
  if (!args.output.empty()) check_output_path(args.output, {args.input});
  const MatchingProblem problem = read_matching_problem(args.input);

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

  const std::string text = solve_json(r);
  if (args.output.empty())
    std::cout << text;
  else
    write_atomically(args.output, [&](std::ostream& os) { os << text; });
  if (Log::level > 0)
    std::cerr << fmt::format("solve: {}, objective {:.6g}, lower bound {:.6g}, {} nodes, {:.3f} s\n",
                             to_string(r.status), r.objective, r.lower_bound, r.nodes, r.seconds);
  return 0;
}

const Registration solve_registration{Command{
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
