// How much the projection of the target onto the real symplectic group helps the matching solver
// (BENCHMARKS.md, docs/solver.md "Projected target"), on the benchmark's planted instances:
//   bench_projection [--genera 12,16] [--sigmas 0.3,0.4] [--instances N] [--search-seconds S]
// Per instance: squared G-distances of the planted matrix M* from C and from the projection S, of S from C; the
// projection's residual, steps and time; and log₁₀ of the number of integer points nearer (in the G-metric) to
// a column of the target than M*'s column, summed over the columns (a lower bound of the search effort; "≥"
// where a column's count hit the cap). With --search-seconds, the exact solver also runs on target S alone (and
// the seconds until its incumbent reached the planted matrix's objective on S).
#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <vector>

#include "cell_args.h"
#include "homap/matching.h"
#include "homap/testing.h"
#include "matching/lattice.h"
#include "matching/symplectic_projection.h"

namespace {
using homap::matching_detail::i64;
using homap::matching_detail::metric_distance;

// Σ_j log₁₀(1 + #{z ∈ Zⁿ : |z − t_j|_G < |m*_j − t_j|_G}); `capped` when some count reached `cap`.
double summed_log_ranks(const Eigen::MatrixXd& G, const Eigen::MatrixXd& target, const Eigen::MatrixXd& planted,
                        long long cap, bool& capped) {
  const Eigen::MatrixXd R = Eigen::LLT<Eigen::MatrixXd>(G).matrixU();
  double sum = 0;
  for (Eigen::Index j = 0; j < target.cols(); ++j) {
    const Eigen::VectorXd d = planted.col(j) - target.col(j);
    long long count = 0;
    const bool complete = homap::matching_detail::enumerate_ball(
        R, target.col(j), d.dot(G * d) * (1 - 1e-12), cap, [&](const std::vector<i64>&, double) { ++count; });
    capped = capped || !complete;
    sum += std::log10(1.0 + static_cast<double>(count));
  }
  return sum;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<int> genera{4, 8, 12, 16};
  std::vector<double> sigmas{0.3, 0.6};
  int instances = 3;
  double search_seconds = 0;
  auto usage = [] {
    std::fprintf(stderr, "usage: bench_projection [--genera 12,16] [--sigmas 0.3,0.4] [--instances N] "
                         "[--search-seconds S]\n");
    return 2;
  };
  for (int a = 1; a < argc; ++a) try {
      const bool has_value = a + 1 < argc;
      if (!std::strcmp(argv[a], "--genera") && has_value) genera = homap::bench::parse_genera(argv[++a]);
      else if (!std::strcmp(argv[a], "--sigmas") && has_value) sigmas = homap::bench::parse_sigmas(argv[++a]);
      else if (!std::strcmp(argv[a], "--instances") && has_value) instances = std::stoi(argv[++a]);
      else if (!std::strcmp(argv[a], "--search-seconds") && has_value) search_seconds = std::stod(argv[++a]);
      else return usage();
    } catch (const std::exception&) {  // an entry that is not a number
      std::fprintf(stderr, "bench_projection: bad value for %s\n", argv[a - 1]);
      return usage();
    }
  if (instances < 1 || !(search_seconds >= 0) || genera.empty() || sigmas.empty()) return usage();
  std::printf("| g | sigma | k | d(M*, C) | d(M*, S) | ratio | d(S, C) | residual | steps | ms | log10 ranks C | "
              "log10 ranks S |%s\n", search_seconds > 0 ? " search on S | obj/planted | s to planted on S |" : "");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|%s\n", search_seconds > 0 ? "---|---|---|" : "");
  for (int g : genera)
    for (double sigma : sigmas)
      for (int k = 0; k < instances; ++k) {
        const homap::PlantedMatching inst = homap::benchmark_matching_instance(g, sigma, k);
        const homap::MatchingProblem& p = inst.problem;
        const Eigen::MatrixXd K = p.omega_b.cast<double>().inverse(), T = p.omega_a.cast<double>().inverse();
        const Eigen::MatrixXd planted = inst.planted.cast<double>();
        const auto start = std::chrono::steady_clock::now();
        const auto proj = homap::matching_detail::nearest_real_symplectic(p.gram, p.target, K, T, p.target, 100);
        const double ms = 1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (!proj) {
          std::printf("| %d | %.2f | %d | projection failed |\n", g, sigma, k);
          continue;
        }
        const double dc = metric_distance(p.gram, planted, p.target),
                     ds = metric_distance(p.gram, planted, proj->S);
        bool capped_c = false, capped_s = false;
        const double rc = summed_log_ranks(p.gram, p.target, planted, 1000000, capped_c);
        const double rs = summed_log_ranks(p.gram, proj->S, planted, 1000000, capped_s);
        std::printf("| %d | %.2f | %d | %.1f | %.1f | %.2f | %.1f | %.1e | %d | %.1f | %s%.1f | %s%.1f |", g, sigma, k,
                    dc, ds, ds / dc, proj->distance, proj->residual, proj->steps, ms, capped_c ? "≥" : "", rc,
                    capped_s ? "≥" : "", rs);
        if (search_seconds > 0) {
          homap::MatchingProblem on_s = p;
          on_s.target = proj->S;
          homap::MatchingOptions options;
          options.time_limit = search_seconds;
          options.runner_up = false;
          // When the incumbent first reached the planted matrix's objective on S (progress reports come at least
          // every 0.5 s and at every level, so this is accurate to about that).
          const double planted_on_s = homap::matching_objective(on_s, inst.planted);
          double reached = -1;
          auto note = [&](double t, double best) {
            if (reached < 0 && best <= planted_on_s * (1 + 1e-12)) reached = t;
          };
          options.progress = [&](double t, double best, double, long long) { note(t, best); };
          const homap::MatchingResult r = homap::solve_symplectic_matching(on_s, options);
          note(r.seconds, r.objective);
          char when[32] = "-";
          if (reached >= 0) std::snprintf(when, sizeof when, "%.2f", reached);
          std::printf(" %s | %.2f | %s |", homap::to_string(r.status).c_str(),
                      homap::matching_objective(p, r.cohomology_map) / homap::matching_objective(p, inst.planted), when);
        }
        std::printf("\n");
        std::fflush(stdout);
      }
}
