// Homology and harmonic bases: time and peak memory per stage (plain program; numbers go to BENCHMARKS.md,
// section "Homology and harmonic bases").
// Usage: bench_basis [--quick] [--cli PATH_TO_HOMAP] [--keep DIR]
//   --quick  skips the 1M-vertex surfaces
//   --cli    also times the whole `homap basis` command (a child process, via /usr/bin/time) on every generated
//            surface
//   --keep   leaves the generated OBJ files in DIR (default: a temporary folder, removed at exit)
#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>

#include <chrono>
#include <ctime>
#include <cstdio>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "homap/generate.h"
#include "homap/harmonic.h"
#include "homap/homology.h"
#include "homap/io.h"
#include "homap/operators.h"
#include "measure.h"

extern char** environ;

using namespace homap;
using bench::Clock;
using bench::peak_memory_mb;
using bench::process_cpu_seconds;
using bench::reset_peak_memory;
using bench::seconds_since;
namespace fs = std::filesystem;

namespace {

struct Stage {
  double seconds = 0, peak_mb = 0, cpu_seconds = 0;
};
template <class F>
Stage measure(F&& f) {
  reset_peak_memory();
  const double cpu0 = process_cpu_seconds();
  const auto t0 = Clock::now();
  f();
  return {seconds_since(t0), peak_memory_mb(), process_cpu_seconds() - cpu0};
}
std::string wall_cpu(const Stage& stage) { return fmt::format("{:.3f} / {:.3f}", stage.seconds, stage.cpu_seconds); }

void print_header() {
  fmt::print("Seconds as wall / CPU (all threads).\n\n");
  fmt::print("| mesh | g | V | load | basis + Ω | Ω alone | harmonic basis | (of which factor + solve) | peak MB | "
             "longest loop |\n");
  fmt::print("|---|---|---|---|---|---|---|---|---|---|\n");
}

void run_case(const std::string& name, const std::string& path) {
  std::optional<Surface> s;
  const Stage load = measure([&] { s.emplace(read_surface(path)); });
  HomologyBasis basis;
  const Stage tree_cotree = measure([&] { basis = tree_cotree_basis(*s); });
  MatrixXi omega;
  const Stage form = measure([&] { omega = intersection_form(*s, basis.loops); });
  HarmonicBasis harmonic;
  const Stage forms = measure([&] { harmonic = harmonic_basis(*s, basis); });
  // The factorization and solve alone, for the breakdown.
  SparseMatrix L = cotan_laplacian(*s) + SparseMatrix(lumped_mass(*s).asDiagonal()) * 1e-8;
  const Eigen::MatrixXd rhs = Eigen::MatrixXd::Ones(s->num_vertices(), Index(basis.loops.size()));
  const Stage solve = measure([&] { PositiveDefiniteSolver(L).solve(rhs); });
  size_t longest = 0;
  for (const Loop& loop : basis.loops) longest = std::max(longest, loop.size());
  const double peak = std::max({load.peak_mb, tree_cotree.peak_mb, form.peak_mb, forms.peak_mb});
  fmt::print("| {} | {} | {} | {} | {} | {} | {} | ({}) | {:.0f} | {} |\n", name, s->genus(), s->num_vertices(),
             wall_cpu(load), wall_cpu(tree_cotree), wall_cpu(form), wall_cpu(forms), wall_cpu(solve), peak, longest);
  if (std::max({harmonic.closedness_residual, harmonic.coclosedness_residual, harmonic.duality_residual}) > 1e-8)
    fmt::print("  WARNING: residuals {:.2e} {:.2e} {:.2e}\n", harmonic.closedness_residual,
               harmonic.coclosedness_residual, harmonic.duality_residual);
  std::fflush(stdout);
}

// Runs `cli basis mesh -q` as a child of /usr/bin/time (a child spawned from this big process would inherit its
// peak RSS); returns wall seconds, the command's peak RSS and its CPU time.
Stage run_cli(const std::string& cli, const std::string& mesh, const fs::path& dir) {
  const std::string report = (dir / "time.txt").string();
  std::vector<std::string> args = {"/usr/bin/time", "-f", "%M %U %S", "-o", report, cli, "basis", mesh, "-q"};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  const auto t0 = Clock::now();
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, args[0].c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) return {-1, -1, -1};
  int status = 0;
  waitpid(pid, &status, 0);
  const double wall = seconds_since(t0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) return {-1, -1, -1};
  double kb = 0, user = 0, sys = 0;
  std::ifstream(report) >> kb >> user >> sys;
  return {wall, kb / 1024.0, user + sys};
}

}  // namespace

int main(int argc, char** argv) {
  bool quick = false;
  std::string cli, keep;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--quick") quick = true;
    else if (a == "--cli" && i + 1 < argc) cli = argv[++i];
    else if (a == "--keep" && i + 1 < argc) keep = argv[++i];
    else {
      fmt::print(stderr, "usage: bench_basis [--quick] [--cli PATH_TO_HOMAP] [--keep DIR]\n");
      return 2;
    }
  }
  print_header();
  const std::string ref = std::string(HOMAP_SHARED_DATA) + "/reference/";
  for (const char* name : {"donut.obj", "pretzel.obj", "double_torus_blocky.obj", "three_hole_smooth.obj",
                           "bob_tri.obj", "pyramid_frame.obj", "eiffel_tower.obj", "double_torus_round_iso.obj",
                           "shrec07_105.off", "shrec07_108.off", "komainu_a_25k.obj", "komainu_b_31k.obj"})
    if (fs::exists(ref + name)) run_case(name, ref + name);

  const fs::path dir = keep.empty() ? fs::temp_directory_path() / fmt::format("homap-bench-basis-{}", getpid())
                                    : fs::path(keep);
  fs::create_directories(dir);
  std::vector<std::pair<std::string, std::string>> generated;
  for (const Index vertices : {Index(100000), Index(1000000)}) {
    if (quick && vertices > 100000) continue;
    for (const int genus : {2, 8}) {
      const Surface s = generate_surface({.genus = genus, .target_vertices = vertices});
      const std::string name = fmt::format("ring_chain_g{}_{}k", genus, vertices / 1000);
      const std::string path = (dir / (name + ".obj")).string();
      write_mesh(path, s.V(), s.F());
      run_case(name + ".obj", path);
      generated.emplace_back(name, path);
    }
  }
  if (!cli.empty()) {
    fmt::print("\n| whole `homap basis MESH -q` | wall s | CPU s | peak MB |\n|---|---|---|---|\n");
    for (const auto& [name, path] : generated) {
      const Stage whole = run_cli(cli, path, dir);
      fmt::print("| {} | {:.2f} | {:.2f} | {:.0f} |\n", name, whole.seconds, whole.cpu_seconds, whole.peak_mb);
      std::fflush(stdout);
    }
  }
  if (keep.empty()) fs::remove_all(dir);
  return 0;
}
