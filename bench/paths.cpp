// Homology-constrained shortest loops on the reference meshes: for every basis class, the loop through the
// root, the default sampled global search and (with --exact) the provably shortest loop. Plain program:
//   bench_paths [--exact] [--runs N] [mesh ...]   (default: every reference mesh in ../shared/data/reference)
// Prints one Markdown table row per mesh: CPU seconds (median over N runs) and total length, summed over the 2g
// basis classes.
#include <algorithm>
#include <ctime>
#include <cstdio>
#include <string>
#include <vector>

#include "homap/io.h"
#include "homap/paths.h"
#include "measure.h"

namespace {

// Process CPU time: the searches are single-threaded, and CPU time is robust to other load on a shared machine.
double cpu_seconds() { return double(std::clock()) / CLOCKS_PER_SEC; }

using homap::bench::median;

struct Measurement {
  double seconds = 0, length = 0;
  std::size_t states = 0;
};

/// All 2g basis classes searched with `through` / `options`; time, total length and states.
Measurement run_classes(const homap::Surface& s, const homap::HomologyBasis& basis,
                        const homap::PeriodCochains& cochains, homap::Index through,
                        homap::LoopSearchOptions options, int runs) {
  std::vector<double> times;
  Measurement m;
  for (int r = 0; r < runs; ++r) {
    homap::LoopSearchStats stats;
    options.stats = &stats;
    double length = 0;
    const double t0 = cpu_seconds();
    for (int i = 0; i < int(basis.loops.size()); ++i)
      length += homap::path_length(
          s, homap::shortest_loop_in_class(s, basis, cochains, Eigen::VectorXi::Unit(int(basis.loops.size()), i),
                                           through, options));
    times.push_back(cpu_seconds() - t0);
    m.length = length;
    m.states = stats.states;
  }
  m.seconds = median(times);
  return m;
}

}  // namespace

int main(int argc, char** argv) {
  bool exact = false;
  int runs = 3;
  std::vector<std::string> meshes;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--exact") {
      exact = true;
    } else if (arg == "--runs" && i + 1 < argc) {
      runs = std::max(1, std::atoi(argv[++i]));
    } else {
      meshes.push_back(arg);
    }
  }
  if (meshes.empty()) {
    const std::string ref = std::string(HOMAP_SHARED_DATA) + "/reference/";
    for (const char* name : {"donut.obj", "pretzel.obj", "double_torus_blocky.obj", "three_hole_smooth.obj",
                             "bob_tri.obj", "pyramid_frame.obj", "eiffel_tower.obj", "double_torus_round_iso.obj",
                             "shrec07_105.off", "shrec07_108.off", "komainu_a_25k.obj", "komainu_b_31k.obj"})
      meshes.push_back(ref + name);
  }
  std::printf("| mesh | V | g | basis length | through root: s / length / states | sampled (default): s / length "
              "/ states |%s\n",
              exact ? " exact (max_starts = 0): s / length / states |" : "");
  std::printf("|---|---|---|---|---|---|%s\n", exact ? "---|" : "");
  for (const std::string& path : meshes) {
    try {
      const homap::Surface s = homap::read_surface(path);
      const homap::HomologyBasis basis = homap::tree_cotree_basis(s);
      const double t0 = cpu_seconds();
      const homap::PeriodCochains cochains = homap::period_cochains(s, basis);
      const double t_cochains = cpu_seconds() - t0;
      double basis_length = 0;
      for (const auto& loop : basis.loops) basis_length += homap::path_length(s, loop);
      const Measurement root = run_classes(s, basis, cochains, basis.root, {}, runs);
      const Measurement sampled = run_classes(s, basis, cochains, -1, {}, runs);
      std::printf("| %s | %d | %d | %.4g | %.3f / %.4g / %zu | %.3f / %.4g / %zu |",
                  path.substr(path.find_last_of('/') + 1).c_str(), s.num_vertices(), s.genus(), basis_length,
                  root.seconds, root.length, root.states, sampled.seconds, sampled.length, sampled.states);
      if (exact) {
        homap::LoopSearchOptions all;
        all.max_starts = 0;
        const Measurement m = run_classes(s, basis, cochains, -1, all, 1);
        std::printf(" %.3f / %.4g / %zu |", m.seconds, m.length, m.states);
      }
      std::printf("   (cochains %.3f s)\n", t_cochains);
      std::fflush(stdout);
    } catch (const std::exception& e) {
      std::printf("| %s | error: %s |\n", path.c_str(), e.what());
    }
  }
  return 0;
}
