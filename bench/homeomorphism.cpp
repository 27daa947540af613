// Compatible cut graphs + homeomorphism A <-> B (docs/homeomorphism.md). Plain program:
//   bench_homeomorphism [--runs N] [--only SUBSTRING] [--dump DIR]   (--only: the cases whose name contains
//   SUBSTRING; --dump: per case DIR/<case>.txt with the loops' lengths, classes and boundary words and both maps'
//   points in space, to compare two builds' outputs)
// For each case: M is inferred first (not timed), then homeomorphism() is timed (wall clock, median of N runs;
// the stage split is from the median run; CPU s = process CPU time, median). Prints one Markdown table row per case, with the vertices the
// refinement added on each side.
#include <algorithm>
#include <cctype>
#include <chrono>
#include <ctime>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "homap/generate.h"
#include "homap/homeomorphism.h"
#include "homap/infer.h"
#include "homap/io.h"
#include "homap/maps.h"
#include "../tests/test_meshes.h"

namespace {

using namespace homap;

using test::deformed;

std::string only;  // --only: run the cases whose name contains this
std::string dump;  // --dump: directory for the per-case outputs

void write_dump(const std::string& name, const Surface& a, const Surface& b, const Homeomorphism& h) {
  std::string file = name;
  for (char& c : file)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  std::ofstream out(dump + "/" + file + ".txt");
  out.precision(17);
  for (const LoopSystem* side : {&h.cut.a, &h.cut.b}) {
    const Surface& s = side->mesh.surface;
    out << "side vertices " << s.num_vertices() << " faces " << s.num_faces() << " root " << side->root << "\n";
    for (std::size_t k = 0; k < side->loops.size(); ++k) {
      const auto& loop = side->loops[k];
      double length = 0;
      for (std::size_t i = 0; i < loop.size(); ++i)
        length += (s.position(loop[i]) - s.position(loop[(i + 1) % loop.size()])).norm();
      out << "loop " << k << " vertices " << loop.size() << " length " << length << " class "
          << side->classes.col(Index(k)).transpose() << "\n";
    }
    out << "word";
    for (int c : side->boundary_word) out << ' ' << c;
    out << "\n";
  }
  auto points = [&](const Surface& s, const std::vector<SurfacePoint>& map) {
    for (const SurfacePoint& p : map) {
      const Eigen::Vector3d x = (1 - p.u - p.v) * s.position(s.F()(p.face, 0)) + p.u * s.position(s.F()(p.face, 1)) +
                                p.v * s.position(s.F()(p.face, 2));
      out << x.transpose() << "\n";
    }
  };
  out << "a_to_b\n";
  points(b, h.a_to_b);
  out << "b_to_a\n";
  points(a, h.b_to_a);
}

bool selected(const std::string& name) { return name.find(only) != std::string::npos; }

void run_case(const std::string& name, const Surface& a, const HomologyBasis& ba, const Surface& b,
              const HomologyBasis& bb, const MatrixXi& m, int runs) {
  if (!selected(name)) return;
  std::vector<std::pair<double, Homeomorphism>> results;
  std::vector<double> cpu;  // process CPU seconds per run (the machine is shared: wall time depends on the load)
  for (int r = 0; r < runs; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    Homeomorphism h = homeomorphism(a, ba, b, bb, m);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    cpu.push_back(double(std::clock() - c0) / CLOCKS_PER_SEC);
    results.emplace_back(s, std::move(h));
  }
  std::sort(results.begin(), results.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  std::sort(cpu.begin(), cpu.end());
  const auto& [seconds, h] = results[results.size() / 2];
  if (!dump.empty()) write_dump(name, a, b, h);
  std::printf("| %s | %d | %d / %d | %.3f | %.3f | %.3f | %.3f | %.3f | %d / %d | %.1e / %.1e |\n", name.c_str(),
              a.genus(), a.num_vertices(), b.num_vertices(), h.cut_seconds, h.embed_seconds, h.locate_seconds, seconds,
              cpu[cpu.size() / 2],
              int(h.cut.a.vertices_added()), int(h.cut.b.vertices_added()), h.embedding_a.min_area_ratio,
              h.embedding_b.min_area_ratio);
  std::fflush(stdout);
}

void reference(const std::string& name, const std::string& fa, const std::string& fb, const std::string& map,
               int runs) {
  if (!selected(name)) return;
  const std::string dir = std::string(HOMAP_SHARED_DATA) + "/reference/";
  const Surface a = read_surface(dir + fa), b = read_surface(dir + fb);
  std::unique_ptr<InputMap> input =
      map.empty() ? projection_map(a, b) : vtpm_map(a, b, dir + map);
  const InferResult r = infer_homology_map(a, b, *input);
  run_case(name, a, r.basis_a, b, r.basis_b, r.matching.homology_map, runs);
}

}  // namespace

int main(int argc, char** argv) {
  int runs = 3;
  for (int i = 1; i < argc; ++i)
    if (!std::strcmp(argv[i], "--runs") && i + 1 < argc) runs = std::max(1, std::atoi(argv[++i]));
    else if (!std::strcmp(argv[i], "--only") && i + 1 < argc) only = argv[++i];
    else if (!std::strcmp(argv[i], "--dump") && i + 1 < argc) dump = argv[++i];
  std::printf("| case | g | vertices A / B | cut graphs s | embeddings s | overlay s | total s | CPU s | added A / B | min area A / B |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
  try {
    reference("double torus id", "double_torus_round_iso.obj", "double_torus_blocky.obj",
              "double_torus_round_iso_on_blocky_id.vtpm", runs);
    reference("double torus handle twist", "double_torus_round_iso.obj", "double_torus_blocky.obj",
              "double_torus_round_iso_on_blocky_handle_twist.vtpm", runs);
    reference("komainu (projection map)", "komainu_a_25k.obj", "komainu_b_31k.obj", "", runs);
  } catch (const std::exception& e) {
    std::printf("| reference pairs | error: %s |\n", e.what());
  }
  for (int g : {8}) {
    if (!selected("generated ring chain, deformed copy, M = I") &&
        !selected("generated ring chain, deformed copy, handle twist"))
      break;
    GenerateOptions o;
    o.genus = g;
    o.target_vertices = 100000;
    const Surface a = generate_surface(o), b = deformed(a);
    const HomologyBasis ba = tree_cotree_basis(a);
    std::vector<std::vector<Index>> loops;
    for (const Loop& l : ba.loops) loops.push_back(loop_vertices(a, l));
    const HomologyBasis bb = basis_from_vertex_loops(b, loops);
    const MatrixXi id = MatrixXi::Identity(2 * g, 2 * g);
    try {
      run_case("generated ring chain, deformed copy, M = I", a, ba, b, bb, id, runs);
      Eigen::VectorXi c = Eigen::VectorXi::Zero(2 * g);
      c[0] = 1;
      run_case("generated ring chain, deformed copy, handle twist", a, ba, b, bb,
               id + c * (c.transpose() * ba.intersection_form), runs);
    } catch (const std::exception& e) {
      std::printf("| generated genus %d | error: %s |\n", g, e.what());
    }
  }
  return 0;
}
