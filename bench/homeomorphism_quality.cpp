// Distortion and re-inference of the homeomorphism with and without smoothing (docs/homeomorphism.md
// "Smoothing"). Plain program:
//   bench_homeomorphism_quality [--smooth N] [--only SUBSTRING] [--example DIR]   (DIR: `homap example --out DIR`)
// Per case and smoothing (0 and N): the L2 stretch and smallest area ratio of both embeddings, the distance of the
// a_to_b images to the input map's images (mean / max over A's vertices, relative to B's bounding-box diagonal;
// for the generated pairs the input map is the identity vertex map, whose homology map is I, not the twist), and
// whether `infer` on a_to_b returns M, with the margin max |C - M̄| (entrywise; M is a close call near 0.5).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <optional>
#include <algorithm>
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

std::string only;
int smooth = 10;

std::vector<std::vector<Index>> vertex_loops(const Surface& s, const HomologyBasis& basis) {
  std::vector<std::vector<Index>> out;
  for (const Loop& loop : basis.loops) out.push_back(loop_vertices(s, loop));
  return out;
}

void run_case(const std::string& name, const Surface& a, const HomologyBasis& ba, const Surface& b,
              const HomologyBasis& bb, const MatrixXi& m, const std::vector<SurfacePoint>& input, bool with_targets = true) {
  if (name.find(only) == std::string::npos) return;
  for (int mode = 0; mode < 4; ++mode) {
    // 0: Tutte; 1: stretch smoothing; 2: pull toward the input map; 3: both.
    HomeomorphismOptions o;
    const int smoothing = mode;
    o.smoothing = mode % 2 ? smooth : 0;
    if (mode >= 2 && with_targets) o.targets = input, o.pull_rounds = smooth;
    if (mode >= 2 && !with_targets) continue;
    const auto t0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    std::optional<Homeomorphism> built;
    try {
      built.emplace(homeomorphism(a, ba, b, bb, m, o));
    } catch (const std::exception& e) {
      std::printf("| %s | %d | error: %s |\n", name.c_str(), smoothing, e.what());
      continue;
    }
    const Homeomorphism& h = *built;
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double cpu = double(std::clock() - c0) / CLOCKS_PER_SEC;
    double mean = 0, worst = 0;
    Index counted = 0;
    for (Index v = 0; v < a.num_vertices(); ++v) {
      if (input[v].face < 0) continue;
      const double d = (point_position(b, h.a_to_b[v]) - point_position(b, input[v])).norm();
      mean += d, worst = std::max(worst, d), ++counted;
    }
    const double diag = b.bounding_box_diagonal();
    InferOptions io;
    io.loops_a = vertex_loops(a, ba);
    io.loops_b = vertex_loops(b, bb);
    io.matching.time_limit = 30;
    const auto map = make_correspondence_map(a, b, vertex_correspondences(a, h.a_to_b), "vtpm");
    const InferResult r = infer_homology_map(a, b, *map, io);
    const double gap =
        (r.problem.target - unimodular_inverse(m).transpose().cast<double>()).cwiseAbs().maxCoeff();
    std::printf("| %s | %d | %d / %d | %.1f / %.1f | %.1e / %.1e | %.3f / %.3f | %s | %.2f | %.2f / %.2f | %.3f -> %.3f (%d) |\n",
                name.c_str(), smoothing, h.smoothing_a.iterations, h.smoothing_b.iterations,
                h.smoothing_a.stretch_after, h.smoothing_b.stretch_after, h.embedding_a.min_area_ratio,
                h.embedding_b.min_area_ratio, mean / double(counted) / diag, worst / diag,
                r.matching.homology_map == m ? "M" : "other", gap, wall, cpu, h.pull.residual_before, h.pull.residual_after,
                int(h.pull.steps.size()));
    std::fflush(stdout);
  }
}

void reference(const std::string& name, const std::string& fa, const std::string& fb, const std::string& vtpm) {
  if (name.find(only) == std::string::npos) return;
  const std::string dir = std::string(HOMAP_SHARED_DATA) + "/reference/";
  const Surface a = read_surface(dir + fa), b = read_surface(dir + fb);
  std::unique_ptr<InputMap> input = vtpm.empty() ? projection_map(a, b) : vtpm_map(a, b, dir + vtpm);
  std::vector<SurfacePoint> image(a.num_vertices(), SurfacePoint{-1, 0, 0});
  const Correspondences* pairs = input->correspondences();
  for (std::size_t i = 0; i < pairs->on_a.size(); ++i) {
    const SurfacePoint& p = pairs->on_a[i];
    const double w[3] = {1 - p.u - p.v, p.u, p.v};
    image[a.F()(p.face, int(std::max_element(w, w + 3) - w))] = pairs->on_b[i];
  }
  const InferResult r = infer_homology_map(a, b, *input);
  run_case(name, a, r.basis_a, b, r.basis_b, r.matching.homology_map, image);
}

}  // namespace

int main(int argc, char** argv) {
  std::string example;
  for (int i = 1; i < argc; ++i)
    if (!std::strcmp(argv[i], "--smooth") && i + 1 < argc) smooth = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--only") && i + 1 < argc) only = argv[++i];
    else if (!std::strcmp(argv[i], "--example") && i + 1 < argc) example = argv[++i];
  std::printf("| case | smoothing | iterations A / B | stretch A / B | min area A / B | distance to input mean / max | "
              "infer | max abs(C - M̄) | wall / CPU s |\n|---|---|---|---|---|---|---|---|---|\n");
  try {
    for (const char* m : {"id", "handle_twist", "half_twist", "full_twist"})
      reference(std::string("double torus ") + m, "double_torus_round_iso.obj", "double_torus_blocky.obj",
                std::string("double_torus_round_iso_on_blocky_") + m + ".vtpm");
    reference("komainu (projection map)", "komainu_a_25k.obj", "komainu_b_31k.obj", "");
  } catch (const std::exception& e) {
    std::printf("| reference pairs | error: %s |\n", e.what());
  }
  if (!example.empty() && std::string("bundled example").find(only) != std::string::npos) {
    const Surface a = read_surface(example + "/A.obj"), b = read_surface(example + "/B.obj");
    const auto input = vtpm_map(a, b, example + "/twist.vtpm");
    const InferResult r = infer_homology_map(a, b, *input);
    run_case("bundled example", a, r.basis_a, b, r.basis_b, r.matching.homology_map,
             read_vtpm(example + "/twist.vtpm", a, b).image);
  }
  for (int g : {4, 5, 6, 7, 8}) {
    GenerateOptions o;
    o.genus = g;
    o.target_vertices = 2500;
    o.family = g % 2 ? SurfaceFamily::RingChain : SurfaceFamily::PerforatedPlate;
    const Surface a = generate_surface(o), b = test::deformed(a);
    const HomologyBasis ba = tree_cotree_basis(a);
    const HomologyBasis bb = basis_from_vertex_loops(b, vertex_loops(a, ba));
    std::vector<SurfacePoint> identity;
    for (Index v = 0; v < a.num_vertices(); ++v) identity.push_back(vertex_point(b, v));
    const MatrixXi id = MatrixXi::Identity(2 * g, 2 * g);
    Eigen::VectorXi c = Eigen::VectorXi::Zero(2 * g);
    c[0] = 1;
    try {
      run_case("generated genus " + std::to_string(g) + ", M = I", a, ba, b, bb, id, identity);
      run_case("generated genus " + std::to_string(g) + ", handle twist", a, ba, b, bb,
               id + c * (c.transpose() * ba.intersection_form), identity, false);
    } catch (const std::exception& e) {
      std::printf("| generated genus %d | error: %s |\n", g, e.what());
    }
  }
  return 0;
}
