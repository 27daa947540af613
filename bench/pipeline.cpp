// End-to-end timing of `infer` on every reference pair: per-stage medians over several runs.
// Usage: bench_pipeline [runs=5] [data_dir=../shared/data/reference]   (prints a Markdown table)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

#include "homap/infer.h"
#include "homap/io.h"
#include "homap/maps.h"

using namespace homap;

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

struct Pair {
  std::string name, a, b;
  std::function<std::unique_ptr<InputMap>(const Surface&, const Surface&, const std::string&)> map;
};

}  // namespace

int main(int argc, char** argv) {
  const int runs = argc > 1 ? std::max(1, std::atoi(argv[1])) : 5;
  const std::string dir = argc > 2 ? argv[2] : std::string(HOMAP_SHARED_DATA) + "/reference";
  if (!std::filesystem::exists(dir)) {
    std::cerr << "bench_pipeline: " << dir << " is absent; nothing to measure\n";
    return 0;
  }
  const auto vtpm = [](std::string file) {
    return [file](const Surface& a, const Surface& b, const std::string& d) { return vtpm_map(a, b, d + "/" + file); };
  };
  const std::vector<Pair> pairs = {
      {"double torus id (Fig. 2)", "double_torus_round_iso.obj", "double_torus_blocky.obj",
       vtpm("double_torus_round_iso_on_blocky_id.vtpm")},
      {"double torus handle twist (Fig. 2)", "double_torus_round_iso.obj", "double_torus_blocky.obj",
       vtpm("double_torus_round_iso_on_blocky_handle_twist.vtpm")},
      {"double torus half twist (Fig. 2)", "double_torus_round_iso.obj", "double_torus_blocky.obj",
       vtpm("double_torus_round_iso_on_blocky_half_twist.vtpm")},
      {"double torus full twist (Fig. 18)", "double_torus_round_iso.obj", "double_torus_blocky.obj",
       vtpm("double_torus_round_iso_on_blocky_full_twist.vtpm")},
      {"bob -> donut vtpm (Fig. 5)", "bob_tri.obj", "donut.obj", vtpm("bob_tri_on_donut.vtpm")},
      {"bob -> donut landmarks", "bob_tri.obj", "donut.obj",
       [](const Surface& a, const Surface& b, const std::string& d) {
         return landmark_map(a, b, d + "/bob_tri_donut.pinned", d + "/donut_bob.pinned");
       }},
      {"pretzel -> three hole (Fig. 11)", "pretzel.obj", "three_hole_smooth.obj",
       vtpm("pretzel_on_three_hole_smooth.vtpm")},
      {"pyramid -> eiffel landmarks (Fig. 9)", "pyramid_frame.obj", "eiffel_tower.obj",
       [](const Surface& a, const Surface& b, const std::string& d) {
         return landmark_map(a, b, d + "/pyramid_frame.pinned", d + "/eiffel_tower.pinned");
       }},
      {"shrec07 108 -> 105 projection (Fig. 7)", "shrec07_108.off", "shrec07_105.off",
       [](const Surface& a, const Surface& b, const std::string& d) {
         ProjectionOptions o;
         o.align_with = read_landmarks(d + "/shrec07_108.vts", d + "/shrec07_105.vts", a, b);
         return projection_map(a, b, o);
       }},
      {"komainu 25k -> 31k projection (Fig. 8 meshes)", "komainu_a_25k.obj", "komainu_b_31k.obj",
       [](const Surface& a, const Surface& b, const std::string&) { return projection_map(a, b); }},
  };
  std::printf("| pair | g | V_A | V_B | load | basis | harmonic | map+transport | solve | total | status | nodes |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const Pair& p : pairs) {
    std::vector<double> load, basis, harmonic, transport, solve, total;
    std::string status;
    long long nodes = 0;
    Index va = 0, vb = 0;
    int genus = 0;
    for (int run = 0; run < runs; ++run) {
      const auto t0 = std::chrono::steady_clock::now();
      const Surface a = read_surface(dir + "/" + p.a);
      const Surface b = read_surface(dir + "/" + p.b);
      const auto t1 = std::chrono::steady_clock::now();
      const auto map = p.map(a, b, dir);
      const auto t2 = std::chrono::steady_clock::now();
      const InferResult r = infer_homology_map(a, b, *map);
      const auto t3 = std::chrono::steady_clock::now();
      const double map_s = std::chrono::duration<double>(t2 - t1).count();
      load.push_back(std::chrono::duration<double>(t1 - t0).count());
      basis.push_back(r.timings.basis);
      harmonic.push_back(r.timings.harmonic);
      transport.push_back(map_s + r.timings.transport);
      solve.push_back(r.timings.solve);
      total.push_back(std::chrono::duration<double>(t3 - t0).count());
      status = to_string(r.matching.status);
      nodes = r.matching.nodes;
      va = a.num_vertices(), vb = b.num_vertices(), genus = r.genus;
    }
    std::printf("| %s | %d | %d | %d | %.3f | %.3f | %.3f | %.3f | %.4f | %.3f | %s | %lld |\n", p.name.c_str(), genus,
                va, vb, median(load), median(basis), median(harmonic), median(transport), median(solve),
                median(total), status.c_str(), nodes);
    std::fflush(stdout);
  }
  std::printf("\nmedians of %d runs, seconds\n", runs);
  return 0;
}
