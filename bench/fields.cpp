// Field transfer between the komainu meshes (25k -> 31k vertices, Fig. 8), the issue-18 target (≤ 1 s). Plain
// program:  bench_fields [--runs N]
// Not timed: the homology map (homap's inference from closed-point projection, as bench_pipeline's komainu row)
// and the cross field on A (designed with eight −1/4 cones). Timed, median over N runs (wall clock):
//   harmonic: both harmonic bases, the class of a per-face field on A (L2 projection), M̄, the field on B;
//   direction: the analysis on A (indices, turning numbers) and the trivial-connection design on B;
//   transfer: both, i.e. what `homap field --face-vectors ... --direction-field ...` computes after loading.
// Singular vertices are carried to the nearest vertex of B (the meshes are aligned; `homap field` uses the map).
#include <cstdio>
#include <string>
#include <vector>

#include "homap/fields.h"
#include "homap/infer.h"
#include "homap/io.h"
#include "homap/maps.h"
#include "measure.h"

using namespace homap;

int main(int argc, char** argv) {
  int runs = 5;
  for (int i = 1; i < argc; ++i)
    if (std::string(argv[i]) == "--runs" && i + 1 < argc) runs = std::max(1, std::atoi(argv[++i]));
  const std::string dir = std::string(HOMAP_SHARED_DATA) + "/reference/";
  const Surface a = read_surface(dir + "komainu_a_25k.obj");
  const Surface b = read_surface(dir + "komainu_b_31k.obj");
  const auto map = projection_map(a, b, {});
  const InferResult inferred = infer_homology_map(a, b, *map, {});
  const MatrixXi& m = inferred.matching.homology_map;

  std::vector<std::pair<Index, int>> cones;
  for (int i = 0; i < 8; ++i) cones.push_back({Index((i + 0.5) * a.num_vertices() / 8), -1});
  Eigen::VectorXi index = Eigen::VectorXi::Zero(a.num_vertices());
  for (const auto& [v, k] : cones) index[v] = k;
  Eigen::VectorXi t(m.rows());
  for (Index i = 0; i < t.size(); ++i) t[i] = int(i % 3) - 1;
  const DirectionField on_a = design_direction_field(a, inferred.basis_a, 4, index, t);
  std::vector<Index> image(size_t(a.num_vertices()), -1);
  for (const auto& [v, k] : cones) {
    Index best = 0;
    for (Index w = 1; w < b.num_vertices(); ++w)
      if ((b.position(w) - a.position(v)).squaredNorm() < (b.position(best) - a.position(v)).squaredNorm()) best = w;
    image[size_t(v)] = best;
  }
  const MatrixX3d vectors_a = face_vectors_of_angles(a, on_a.angles);  // as a (non-harmonic) vector field

  std::vector<double> harmonic_s, direction_s, total_s;
  DirectionFieldTransfer last;
  Eigen::VectorXd y;
  for (int r = 0; r < runs; ++r) {
    const auto t0 = bench::Clock::now();
    const HarmonicBasis ha = harmonic_basis(a, inferred.basis_a), hb = harmonic_basis(b, inferred.basis_b);
    const Eigen::VectorXd x = harmonic_coefficients_of_face_vectors(a, ha, vectors_a);
    y = transfer_harmonic_field(b, hb, m, x).coefficients;
    const double t_harmonic = bench::seconds_since(t0);
    const auto t1 = bench::Clock::now();
    last = transfer_direction_field(a, inferred.basis_a, b, inferred.basis_b, m, on_a.angles, 4, image);
    direction_s.push_back(bench::seconds_since(t1));
    harmonic_s.push_back(t_harmonic);
    total_s.push_back(bench::seconds_since(t0));
  }
  std::printf("| pair | V_A | V_B | g | harmonic s | direction s | transfer s | cones on B realized | turning on B | "
              "Dirichlet energy A / B |\n|---|---|---|---|---|---|---|---|---|---|\n");
  std::string turning;
  for (Index i = 0; i < last.on_b.analysis.turning_numbers.size(); ++i) {
    if (i) turning += ' ';
    turning += std::to_string(last.on_b.analysis.turning_numbers[i]);
  }
  std::printf("| komainu 25k -> 31k | %d | %d | %d | %.3f | %.3f | %.3f | %s | [%s] (M̄ t_A: %s) | %.1f / %.1f |\n",
              a.num_vertices(), b.num_vertices(), a.genus(), bench::median(harmonic_s), bench::median(direction_s),
              bench::median(total_s), last.on_b.unrealized.empty() ? "yes" : "no", turning.c_str(),
              last.on_b.turning_realized ? "equal" : "differ", last.on_a.dirichlet_energy,
              last.on_b.analysis.dirichlet_energy);
  return 0;
}
