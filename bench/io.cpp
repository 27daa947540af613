// Mesh I/O and generation timings (plain program; numbers go to BENCHMARKS.md "Mesh I/O and generation").
// Usage: bench_io [--quick]   (--quick skips the 1M-vertex cases)
#include <sys/resource.h>

#include <ctime>
#include <cstdio>
#include <filesystem>
#include <fmt/format.h>
#include <string>

#include "homap/generate.h"
#include "homap/io.h"

using namespace homap;

namespace {

double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

// Process CPU time (everything here is single-threaded): on a shared, loaded machine wall time is
// inflated by other jobs, CPU time much less so.
template <class F>
double best_of(int runs, F&& f) {
  double best = 1e300;
  for (int i = 0; i < runs; ++i) {
    const double c0 = cpu_seconds();
    f();
    best = std::min(best, cpu_seconds() - c0);
  }
  return best;
}

double peak_rss_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024.0;
}

}  // namespace

int main(int argc, char** argv) {
  const bool quick = argc > 1 && std::string(argv[1]) == "--quick";
  const std::string ref = std::string(HOMAP_SHARED_DATA) + "/reference/";
  fmt::print("All times: process CPU seconds (best run).\n\n## reference meshes: read_surface (parse + validation), best of 5\n");
  fmt::print("{:<30} {:>8} {:>10}\n", "mesh", "verts", "ms");
  for (const char* name : {"donut.obj", "pretzel.obj", "double_torus_blocky.obj", "three_hole_smooth.obj",
                           "bob_tri.obj", "pyramid_frame.obj", "eiffel_tower.obj", "double_torus_round_iso.obj",
                           "shrec07_105.off", "shrec07_108.off", "komainu_a_25k.obj", "komainu_b_31k.obj"}) {
    if (!std::filesystem::exists(ref + name)) {
      fmt::print("{:<30} (absent)\n", name);
      continue;
    }
    Index n = 0;
    const double t = best_of(5, [&] { n = read_surface(ref + name).num_vertices(); });
    fmt::print("{:<30} {:>8} {:>10.2f}\n", name, n, 1e3 * t);
  }

  fmt::print("\n## generate_surface, best of 3 (1 run for 1M)\n");
  fmt::print("{:<12} {:>5} {:>9} {:>9} {:>10}\n", "family", "genus", "target", "verts", "s");
  for (const Index target : {Index(100'000), Index(1'000'000)}) {
    if (quick && target > 200'000) continue;
    for (const auto family : {SurfaceFamily::RingChain, SurfaceFamily::PerforatedPlate})
      for (const int genus : {2, 8}) {
        Index n = 0;
        const double t = best_of(target > 200'000 ? 1 : 3, [&] {
          n = generate_surface({genus, target, family}).num_vertices();
        });
        fmt::print("{:<12} {:>5} {:>9} {:>9} {:>10.3f}\n", family == SurfaceFamily::RingChain ? "ring-chain" : "plate",
                   genus, target, n, t);
      }
  }

  const Index big = quick ? 100'000 : 1'000'000;
  fmt::print("\n## {}-vertex target genus-8 ring chain: write / read / validate, best of 3\n", big);
  const Surface s = generate_surface({8, big, SurfaceFamily::RingChain});
  const std::string dir = std::filesystem::temp_directory_path().string();
  fmt::print("{:<6} {:>9} {:>10} {:>10} {:>12} {:>10}\n", "format", "MB", "write s", "parse s", "validate s", "read_surface s");
  for (const std::string ext : {"obj", "off", "ply"}) {
    const std::string path = dir + "/homap_bench_io." + ext;
    const double tw = best_of(3, [&] { write_mesh(path, s.V(), s.F()); });
    MeshArrays arrays;
    const double tp = best_of(3, [&] { arrays = read_mesh_arrays(path); });
    const double tv = best_of(3, [&] { Surface copy(arrays.V, arrays.F, path); });
    const double tr = best_of(3, [&] { read_surface(path); });
    fmt::print("{:<6} {:>9.1f} {:>10.3f} {:>10.3f} {:>12.3f} {:>10.3f}\n", ext,
               std::filesystem::file_size(path) / 1e6, tw, tp, tv, tr);
    std::filesystem::remove(path);
  }
  fmt::print("({} vertices, {} faces; peak RSS of this process {:.0f} MB)\n", s.num_vertices(), s.num_faces(),
             peak_rss_mb());
}
