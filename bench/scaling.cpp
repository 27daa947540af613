// Scaling of the pipeline in the number of vertices and the genus (issue 19's table; BENCHMARKS.md "Scaling").
// Plain program:
//   bench_scaling [--sizes 10000,30000,100000,300000,1000000] [--genera 1,4,8,16] [--family ring-chain|plate]
//                 [--paper-transport] [--no-modulus-weights] [--reference] [--csv FILE]
// Each cell: a generated surface A (generate_surface, the given target vertex count and genus), B = a smooth
// non-rigid deformation of A with the same connectivity, and the dense vertex-to-point map A -> B that sends
// each vertex to itself (the true M: A's basis loops read in B's basis, which differs: the bases are geometric). One infer_homology_map with default options (or the paper's
// fixed-smoothness transport); per stage: wall seconds (StageTimings) and process CPU seconds (all threads,
// sampled at each stage's end), and the process's peak memory during the cell. Stages: basis = tree-cotree bases
// + intersection forms of A and B; harmonic = both harmonic bases (+ A's periodic potentials); transport = the
// map's transport and decoding (building the map, consensus weights included, is timed as `map`); solve; the
// confidence report; total = map + infer. The last lines fit time ≈ c·n^k per genus and stage (least squares in
// log-log over the sizes, CPU seconds).
// --reference adds, per cell, the stages the way the paper's code computes them, side by side with homap's in the
// same process: the harmonic bases from the normal equations of the [GY03] system (closed on faces, co-closed on
// vertices, dual periods; one |E| x |E| Cholesky factorization per surface) against homap's (one |V| x |V|
// Laplacian factorization), and the paper's fixed-smoothness interpolation with one factorization per field
// against homap's one factorization for all fields. Both report CPU seconds and the ratio reference / homap.
#include <sys/resource.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <fstream>
#include <map>
#include <optional>
#include <algorithm>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "homap/generate.h"
#include "homap/homology.h"
#include "homap/infer.h"
#include "homap/maps.h"
#include "homap/harmonic.h"
#include "homap/operators.h"
#include "maps/transport.h"
#include "../tests/test_meshes.h"
#include "measure.h"

namespace {

using namespace homap;
using bench::peak_memory_mb;
using bench::process_cpu_seconds;
using bench::reset_peak_memory;

std::vector<long> parse_list(const char* text) {
  std::vector<long> out;
  std::stringstream list(text);
  for (std::string item; std::getline(list, item, ',');) out.push_back(std::stol(item));
  return out;
}

const std::vector<std::string> kStages = {"map", "basis", "harmonic", "transport", "solve", "confidence", "total"};

struct Cell {
  int genus = 0;
  Index vertices = 0;
  std::map<std::string, double> wall, cpu;
  double peak_mb = 0;
  bool correct = false;
  std::string support;
};

// The paper's formulation of Sec. 5.3: min ‖d1 α‖² + ‖d0ᵀ⋆ α‖² + Σ_i (∮_{a_i} α − δ_ij)² by its normal
// equations (an exact solution exists, so the weighting does not matter).
Eigen::MatrixXd reference_harmonic_basis(const Surface& s, const HomologyBasis& basis) {
  const SparseMatrix d0 = exterior_derivative0(s), d1 = exterior_derivative1(s);
  const Eigen::VectorXd star = cotan_edge_weights(s);
  const SparseMatrix codiff = SparseMatrix(d0.transpose()) * star.asDiagonal();
  const Index k = Index(basis.loops.size());
  std::vector<Eigen::Triplet<double>> periods;
  for (Index i = 0; i < k; ++i) {
    const Eigen::VectorXi chain = loop_chain(s, basis.loops[size_t(i)]);
    for (Index e = 0; e < chain.size(); ++e)
      if (chain[e]) periods.emplace_back(i, e, double(chain[e]));
  }
  SparseMatrix P(k, s.num_edges());
  P.setFromTriplets(periods.begin(), periods.end());
  const SparseMatrix normal = SparseMatrix(d1.transpose() * d1) + SparseMatrix(codiff.transpose() * codiff) +
                              SparseMatrix(P.transpose() * P);
  const PositiveDefiniteSolver solver(normal);
  return solver.solve(Eigen::MatrixXd(P.transpose() * Eigen::MatrixXd::Identity(k, k)));
}

struct ReferenceComparison {
  double harmonic_homap = 0, harmonic_reference = 0, transport_homap = 0, transport_reference = 0;
  double form_difference = 0;  // max |α_homap − α_reference| over both surfaces
};

ReferenceComparison compare_with_reference(const Surface& a, const Surface& b, const std::vector<SurfacePoint>& image,
                                           const InferResult& result) {
  ReferenceComparison r;
  double cpu = process_cpu_seconds();
  const HarmonicBasis ha = harmonic_basis(a, result.basis_a), hb = harmonic_basis(b, result.basis_b);
  r.harmonic_homap = process_cpu_seconds() - cpu;
  cpu = process_cpu_seconds();
  const Eigen::MatrixXd ra = reference_harmonic_basis(a, result.basis_a),
                        rb = reference_harmonic_basis(b, result.basis_b);
  r.harmonic_reference = process_cpu_seconds() - cpu;
  r.form_difference = std::max((ra - ha.forms).cwiseAbs().maxCoeff(), (rb - hb.forms).cwiseAbs().maxCoeff());

  TransportOptions paper;
  paper.automatic_smoothness = false;
  paper.consensus_weights = false;
  const Correspondences pairs = vertex_correspondences(a, image);
  cpu = process_cpu_seconds();
  {
    const std::unique_ptr<InputMap> map = make_correspondence_map(a, b, pairs, "vtpm", 0, paper);
    TransportStats stats;
    (void)map->transport(result.potentials_a, stats);
  }
  r.transport_homap = process_cpu_seconds() - cpu;
  // The same least squares, Σ|P_b z − P_a z_a|² + w zᴴ L M̃⁻¹ L z, factorized once per field.
  cpu = process_cpu_seconds();
  {
    std::vector<Eigen::Triplet<double>> ta, tb;
    for (size_t i = 0; i < pairs.on_a.size(); ++i)
      for (int side = 0; side < 2; ++side) {
        const Surface& s = side ? b : a;
        const SurfacePoint& p = side ? pairs.on_b[i] : pairs.on_a[i];
        const double w[3] = {1 - p.u - p.v, p.u, p.v};
        for (int c = 0; c < 3; ++c)
          if (w[c] != 0) (side ? tb : ta).emplace_back(Index(i), s.F()(p.face, c), w[c]);
      }
    SparseMatrix P_a(Index(pairs.on_a.size()), a.num_vertices()), P_b(Index(pairs.on_b.size()), b.num_vertices());
    P_a.setFromTriplets(ta.begin(), ta.end());
    P_b.setFromTriplets(tb.begin(), tb.end());
    const SparseMatrix K = SparseMatrix(P_b.transpose() * P_b) +
                           maps_detail::smoothness_term(b, paper.smoothness_weight);
    const Eigen::MatrixXcd rhs = SparseMatrix(P_b.transpose()) * (P_a * result.potentials_a);
    for (Index j = 0; j < rhs.cols(); ++j) {
      const PositiveDefiniteSolver solver(K);
      (void)maps_detail::solve_complex(solver, rhs.col(j));
    }
  }
  r.transport_reference = process_cpu_seconds() - cpu;
  return r;
}

Cell run_cell(int genus, Index target, SurfaceFamily family, bool paper_transport, bool modulus_weights,
              std::optional<ReferenceComparison>* reference) {
  GenerateOptions g;
  g.genus = genus;
  g.target_vertices = target;
  g.family = family;
  const Surface a = generate_surface(g);
  const Surface b = test::deformed(a);
  Cell cell;
  cell.genus = genus;
  cell.vertices = a.num_vertices();
  for (const std::string& s : kStages) cell.wall[s] = cell.cpu[s] = 0;
  std::vector<SurfacePoint> image(size_t(a.num_vertices()));
  for (Index v = 0; v < a.num_vertices(); ++v) image[size_t(v)] = vertex_point(b, v);

  reset_peak_memory();
  TransportOptions transport;
  if (paper_transport) {
    transport.automatic_smoothness = false;
    transport.consensus_weights = false;
  }
  double cpu = process_cpu_seconds();
  const double cpu0 = cpu;
  const auto t0 = bench::Clock::now();
  const std::unique_ptr<InputMap> map =
      make_correspondence_map(a, b, vertex_correspondences(a, image), "vtpm", 0, transport);
  cell.wall["map"] = bench::seconds_since(t0);
  cell.cpu["map"] = process_cpu_seconds() - cpu;
  cpu = process_cpu_seconds();
  InferOptions options;
  options.modulus_weights = modulus_weights && !paper_transport;
  options.on_stage = [&](const std::string& stage, double) {
    const double now = process_cpu_seconds();
    cell.cpu[stage] += now - cpu;
    cpu = now;
  };
  const InferResult result = infer_homology_map(a, b, *map, options);
  cell.wall["basis"] = result.timings.basis;
  cell.wall["harmonic"] = result.timings.harmonic;
  cell.wall["transport"] = result.timings.transport;
  cell.wall["solve"] = result.timings.solve;
  cell.wall["confidence"] = result.timings.confidence;
  cell.wall["total"] = bench::seconds_since(t0);
  cell.cpu["total"] = process_cpu_seconds() - cpu0;
  cell.peak_mb = peak_memory_mb();
  // The identity on shared connectivity: column k of the true M is the class of A's k-th basis loop, read on B.
  const MatrixXi& M = result.matching.homology_map;
  MatrixXi truth(M.rows(), M.cols());
  for (Index k = 0; k < Index(result.basis_a.loops.size()); ++k)
    truth.col(k) = homology_coordinates(b, result.basis_b, result.basis_a.loops[size_t(k)]);
  cell.correct = M == truth;
  cell.support = to_string(result.confidence.support);
  if (reference) *reference = compare_with_reference(a, b, image, result);
  return cell;
}

// Least-squares slope of log y over log x.
double fitted_exponent(const std::vector<double>& x, const std::vector<double>& y) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int n = 0;
  for (size_t i = 0; i < x.size(); ++i) {
    if (!(y[i] > 0)) continue;
    const double lx = std::log(x[i]), ly = std::log(y[i]);
    sx += lx, sy += ly, sxx += lx * lx, sxy += lx * ly, ++n;
  }
  if (n < 2) return NAN;
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<long> sizes = {10000, 30000, 100000, 300000, 1000000}, genera = {1, 4, 8, 16};
  SurfaceFamily family = SurfaceFamily::RingChain;
  bool paper_transport = false, reference = false, modulus_weights = true;
  std::string csv_path;
  for (int i = 1; i < argc; ++i) {
    const bool value = i + 1 < argc;
    if (!std::strcmp(argv[i], "--sizes") && value) sizes = parse_list(argv[++i]);
    else if (!std::strcmp(argv[i], "--genera") && value) genera = parse_list(argv[++i]);
    else if (!std::strcmp(argv[i], "--family") && value) {
      const std::string f = argv[++i];
      if (f != "ring-chain" && f != "plate") {
        std::fprintf(stderr, "bench_scaling: --family must be ring-chain or plate, got %s\n", f.c_str());
        return 2;
      }
      family = f == "plate" ? SurfaceFamily::PerforatedPlate : SurfaceFamily::RingChain;
    } else if (!std::strcmp(argv[i], "--paper-transport")) paper_transport = true;
    else if (!std::strcmp(argv[i], "--no-modulus-weights")) modulus_weights = false;
    else if (!std::strcmp(argv[i], "--reference")) reference = true;
    else if (!std::strcmp(argv[i], "--csv") && value) csv_path = argv[++i];
    else {
      std::fprintf(stderr,
                   "usage: bench_scaling [--sizes N,N,...] [--genera G,G,...] [--family ring-chain|plate] "
                   "[--paper-transport] [--no-modulus-weights] [--reference] [--csv FILE]\n");
      return 2;
    }
  }
  std::FILE* csv = csv_path.empty() ? nullptr : std::fopen(csv_path.c_str(), "w");
  if (!csv_path.empty() && !csv) {
    std::fprintf(stderr, "bench_scaling: cannot write %s\n", csv_path.c_str());
    return 2;
  }
  if (csv) {
    std::fprintf(csv, "genus,vertices");
    for (const std::string& s : kStages) std::fprintf(csv, ",%s_wall,%s_cpu", s.c_str(), s.c_str());
    std::fprintf(csv, ",peak_mb,correct,support\n");
  }
  std::printf("Seconds as wall / CPU (process, all threads). Transport: %s.\n\n",
              paper_transport ? "paper (fixed w = 1e-3, no consensus)" : "default");
  std::printf("| g | V |");
  for (const std::string& s : kStages) std::printf(" %s |", s.c_str());
  std::printf(" peak MB | M right | support |\n|---|---|");
  for (size_t i = 0; i < kStages.size(); ++i) std::printf("---|");
  std::printf("---|---|---|\n");
  std::map<int, std::vector<Cell>> by_genus;
  std::vector<std::pair<Cell, ReferenceComparison>> comparisons;
  for (long g : genera)
    for (long n : sizes) {
      std::optional<ReferenceComparison> comparison;
      const Cell c = run_cell(int(g), Index(n), family, paper_transport, modulus_weights, reference ? &comparison : nullptr);
      if (comparison) comparisons.emplace_back(c, *comparison);
      std::printf("| %d | %ld |", c.genus, long(c.vertices));
      for (const std::string& s : kStages) std::printf(" %.3f / %.3f |", c.wall.at(s), c.cpu.at(s));
      std::printf(" %.0f | %s | %s |\n", c.peak_mb, c.correct ? "yes" : "NO", c.support.c_str());
      std::fflush(stdout);
      if (csv) {
        std::fprintf(csv, "%d,%ld", c.genus, long(c.vertices));
        for (const std::string& s : kStages) std::fprintf(csv, ",%.4f,%.4f", c.wall.at(s), c.cpu.at(s));
        std::fprintf(csv, ",%.0f,%d,%s\n", c.peak_mb, int(c.correct), c.support.c_str());
        std::fflush(csv);
      }
      by_genus[c.genus].push_back(c);
    }
  std::printf("\nFitted exponent k of CPU time ~ n^k (least squares over the sizes):\n\n| g |");
  for (const std::string& s : kStages) std::printf(" %s |", s.c_str());
  std::printf("\n|---|");
  for (size_t i = 0; i < kStages.size(); ++i) std::printf("---|");
  std::printf("\n");
  for (const auto& [g, cells] : by_genus) {
    std::printf("| %d |", g);
    for (const std::string& s : kStages) {
      std::vector<double> x, y;
      for (const Cell& c : cells) {
        x.push_back(double(c.vertices));
        y.push_back(c.cpu.at(s));
      }
      std::printf(" %.2f |", fitted_exponent(x, y));
    }
    std::printf("\n");
  }
  if (reference) {
    std::printf("\nThe paper's formulation side by side (CPU seconds, both surfaces' harmonic bases; the paper's "
                "transport of all 2g fields):\n\n");
    std::printf("| g | V | harmonic homap | harmonic reference | ratio | max form difference | transport homap "
                "(one factorization) | transport reference (one per field) | ratio |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|\n");
    for (const auto& [c, r] : comparisons)
      std::printf("| %d | %ld | %.3f | %.3f | %.1f | %.1e | %.3f | %.3f | %.1f |\n", c.genus, long(c.vertices),
                  r.harmonic_homap, r.harmonic_reference, r.harmonic_reference / r.harmonic_homap, r.form_difference,
                  r.transport_homap, r.transport_reference, r.transport_reference / r.transport_homap);
  }
  if (csv) std::fclose(csv);
  return 0;
}
