// Symplectic matching solver benchmark: genus x noise table on planted instances (BENCHMARKS.md).
//   bench_matching [--instances N] [--time-limit S] [--genera 1,2,3] [--no-runner-up] [--threads T]
//                  [--runner-up-seconds S] [--per-instance]
// Noise is Gaussian in the G-metric (e_jᵀ G e_j ~ σ² χ²_n), G has condition number 10–100 and det 1,
// even instances use Ω = J, odd ones Ω = Uᵀ J U (random unimodular U, different on both sides);
// "degen" = σ 0.1 with a quarter of the columns of C set to zero (undersampled handles).
// --per-instance also prints one line per instance before its cell's row (status, nodes, exact objectives):
// two builds give identical lines wherever a solve ends by proof before any clock-based trigger (refactorings).
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "cell_args.h"
#include "measure.h"
#include "homap/matching.h"
#include "homap/testing.h"

namespace {

using homap::bench::maximum;
using homap::bench::median;
const auto ms = homap::bench::format_seconds;

}  // namespace

int main(int argc, char** argv) {
  int instances = 5;
  double time_limit = 2.0;
  bool runner_up = true;
  int threads = 0;
  double runner_up_seconds = homap::MatchingOptions{}.runner_up_time_limit;
  bool per_instance = false;
  std::vector<int> genera = {1, 2, 3, 4, 6, 8, 12, 16};
  std::vector<double> sigmas = {0.05, 0.1, 0.2, 0.3, 0.4, 0.6, 1.0, -1.0};  // -1: degenerate
  auto usage = [] {
    std::fprintf(stderr,
                 "usage: bench_matching [--instances N] [--time-limit S] [--genera 1,2] [--sigmas 0.3,degen] "
                 "[--no-runner-up] [--threads T] [--runner-up-seconds S] [--per-instance]\n");
    return 2;
  };
  for (int a = 1; a < argc; ++a) try {
    if (!std::strcmp(argv[a], "--instances") && a + 1 < argc) instances = std::atoi(argv[++a]);
    else if (!std::strcmp(argv[a], "--time-limit") && a + 1 < argc) time_limit = std::atof(argv[++a]);
    else if (!std::strcmp(argv[a], "--no-runner-up")) runner_up = false;
    else if (!std::strcmp(argv[a], "--threads") && a + 1 < argc) threads = std::stoi(argv[++a]);
    else if (!std::strcmp(argv[a], "--runner-up-seconds") && a + 1 < argc) runner_up_seconds = std::stod(argv[++a]);
    else if (!std::strcmp(argv[a], "--per-instance")) per_instance = true;
    else if (!std::strcmp(argv[a], "--genera") && a + 1 < argc) genera = homap::bench::parse_genera(argv[++a]);
    else if (!std::strcmp(argv[a], "--sigmas") && a + 1 < argc) sigmas = homap::bench::parse_sigmas(argv[++a]);
    else return usage();
  } catch (const std::exception&) {  // a list entry that is not a number
    std::fprintf(stderr, "bench_matching: bad value for %s\n", argv[a - 1]);
    return usage();
  }
  if (instances < 1 || !(time_limit >= 0) || !(runner_up_seconds >= 0) || genera.empty() || sigmas.empty() ||
      threads < 0)
    return usage();
  char ru_text[64] = "off";
  if (runner_up) std::snprintf(ru_text, sizeof ru_text, "on (gap 4s, extra budget %g s)", runner_up_seconds);
  std::printf("instances per cell: %d, time limit %.1f s, runner-up %s, threads %d (0: one per core)\n\n", instances,
              time_limit, ru_text, threads);
  std::printf("| g | sigma | proven | t_proof med | t_proof max | t_total med | t_total max | nodes med | nodes max "
              "| <= planted | obj/planted med | obj/planted max | cert. gap med (unproven) | runner-up found |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (int g : genera)
    for (double sigma : sigmas) {
      std::vector<double> t_proof, t_total, nodes, gaps, ratios;
      int proven = 0, le_planted = 0, ru = 0;
      for (int k = 0; k < instances; ++k) {
        const homap::PlantedMatching inst = homap::benchmark_matching_instance(g, sigma, k);
        homap::MatchingOptions options;
        options.time_limit = time_limit;
        options.runner_up = runner_up;
        options.threads = threads;
        options.runner_up_time_limit = runner_up_seconds;
        const homap::MatchingResult r = homap::solve_symplectic_matching(inst.problem, options);
        const bool opt = r.status == homap::MatchingStatus::Optimal;
        proven += opt;
        t_proof.push_back(r.proof_seconds);
        t_total.push_back(r.seconds);
        nodes.push_back(static_cast<double>(r.nodes));
        if (!opt) gaps.push_back((r.objective - r.lower_bound) / std::max(r.objective, 1e-12));
        const double planted = homap::matching_objective(inst.problem, inst.planted);
        le_planted += r.objective <= planted + 1e-9;
        ratios.push_back(r.objective / std::max(planted, 1e-12));
        ru += r.runner_up.has_value();
        if (per_instance)
          std::printf("  g=%d sigma=%g k=%d %s nodes=%lld objective=%.17g lower=%.17g runner_up=%s%.17g proven=%d "
                      "first=%.17g (%s)\n",
                      g, sigma, k, to_string(r.status).c_str(), r.nodes, r.objective, r.lower_bound,
                      r.runner_up ? "" : "none:", r.runner_up_objective, int(r.runner_up_proven),
                      r.first_incumbent_objective, ms(r.seconds).c_str());
      }
      char sig[16];
      if (sigma < 0) std::snprintf(sig, sizeof sig, "degen");
      else std::snprintf(sig, sizeof sig, "%.2f", sigma);
      char gap[32] = "-";
      if (!gaps.empty()) std::snprintf(gap, sizeof gap, "%.0f%%", 100 * median(gaps));
      std::printf("| %d | %s | %d/%d | %s | %s | %s | %s | %.0f | %.0f | %d/%d | %.2f | %.2f | %s | %d/%d |\n", g, sig,
                  proven, instances, ms(median(t_proof)).c_str(), ms(maximum(t_proof)).c_str(),
                  ms(median(t_total)).c_str(), ms(maximum(t_total)).c_str(), median(nodes), maximum(nodes),
                  le_planted, instances, median(ratios), maximum(ratios), gap, ru, instances);
      std::fflush(stdout);
    }
  return 0;
}
