// End-to-end timing of `infer` on every reference pair: per-stage medians over several runs.
// Usage: bench_pipeline [runs=5] [data_dir=../shared/data/reference] [--paper-transport] [--no-modulus-weights]
// (a Markdown table)
// --paper-transport: the paper's fixed smoothness (w = 1e-3), no consensus weights, no resampled inferences, and
// Eq. (18) unweighted (no modulus weights).
// --answers FILE: also writes each pair's answer of the last run (M, chosen smoothness, objective, confidence per
// column) to FILE, to compare the answers of two builds.
#include <algorithm>
#include <chrono>
#include <ctime>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

#include "homap/infer.h"
#include "homap/io.h"
#include "homap/maps.h"
#include "measure.h"
#include "reference_pairs.h"

using namespace homap;

namespace {

using bench::median;
using bench::process_cpu_seconds;

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> positional;
  bool paper = false, modulus_weights = InferOptions{}.modulus_weights;
  std::string answers_file;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--paper-transport")
      paper = true;
    else if (arg == "--modulus-weights" || arg == "--no-modulus-weights")
      modulus_weights = arg == "--modulus-weights";
    else if (arg == "--answers" && i + 1 < argc)
      answers_file = argv[++i];
    else
      positional.push_back(arg);
  }
  const int runs = positional.size() > 0 ? std::max(1, std::atoi(positional[0].c_str())) : 5;
  const std::string dir = positional.size() > 1 ? positional[1] : std::string(HOMAP_SHARED_DATA) + "/reference";
  TransportOptions transport;
  InferOptions options;
  options.modulus_weights = modulus_weights;
  if (paper) {
    transport.automatic_smoothness = false;
    transport.consensus_weights = false;
    options.resample = false;
    options.modulus_weights = false;
  }
  if (!std::filesystem::exists(dir)) {
    std::cerr << "bench_pipeline: " << dir << " is absent; nothing to measure\n";
    return 0;
  }
  const std::vector<bench::ReferencePair> pairs = bench::reference_pairs(transport);
  std::ofstream answers;
  if (!answers_file.empty()) answers.open(answers_file);
  std::printf("| pair | g | V_A | V_B | load | basis | harmonic | map+transport | solve | confidence | total | CPU | status "
              "| support |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const bench::ReferencePair& p : pairs) {
    std::vector<double> load, basis, harmonic, transport, solve, confidence, total, cpu;
    std::string status, support, answer;
    Index va = 0, vb = 0;
    int genus = 0;
    for (int run = 0; run < runs; ++run) {
      const double cpu0 = process_cpu_seconds();
      const auto t0 = std::chrono::steady_clock::now();
      const Surface a = read_surface(dir + "/" + p.a);
      const Surface b = read_surface(dir + "/" + p.b);
      const auto t1 = std::chrono::steady_clock::now();
      const auto map = p.map(a, b, dir);
      const auto t2 = std::chrono::steady_clock::now();
      const InferResult r = infer_homology_map(a, b, *map, options);
      const auto t3 = std::chrono::steady_clock::now();
      const double map_s = std::chrono::duration<double>(t2 - t1).count();
      load.push_back(std::chrono::duration<double>(t1 - t0).count());
      basis.push_back(r.timings.basis);
      harmonic.push_back(r.timings.harmonic);
      transport.push_back(map_s + r.timings.transport);
      solve.push_back(r.timings.solve);
      confidence.push_back(r.timings.confidence);
      total.push_back(std::chrono::duration<double>(t3 - t0).count());
      cpu.push_back(process_cpu_seconds() - cpu0);
      status = to_string(r.matching.status);
      support = paper ? "-" : to_string(r.confidence.support);
      va = a.num_vertices(), vb = b.num_vertices(), genus = r.genus;
      char buf[160];
      std::snprintf(buf, sizeof buf, " | w %g | objective %.12g | runner-up %.12g | support %s |", r.map_stats.smoothness,
                    r.matching.objective, r.matching.runner_up_objective, support.c_str());
      answer = p.name + " | M";
      for (Index i = 0; i < r.matching.homology_map.size(); ++i)
        answer.append(" ").append(std::to_string(r.matching.homology_map.data()[i]));
      answer += buf;
      for (const ColumnConfidence& c : r.confidence.columns) {
        std::snprintf(buf, sizeof buf, " %s (agreement %.3f, fit %.6f)", to_string(c.support).c_str(), c.agreement, c.fit);
        answer += buf;
      }
    }
    std::printf("| %s | %d | %d | %d | %.3f | %.3f | %.3f | %.3f | %.4f | %.3f | %.3f | %.3f | %s | %s |\n", p.name.c_str(),
                genus, va, vb, median(load), median(basis), median(harmonic), median(transport), median(solve),
                median(confidence), median(total), median(cpu), status.c_str(), support.c_str());
    std::fflush(stdout);
    if (answers.is_open()) answers << answer << '\n' << std::flush;
  }
  std::printf("\nmedians of %d runs, seconds\n", runs);
  return 0;
}
