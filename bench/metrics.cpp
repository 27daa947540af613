// The inner product W of Eq. (18): plain edge sum (the paper, `--metric edges`) vs the discrete L² product of
// 1-forms (cotan Hodge star, `--metric hodge`), on every reference pair.
//   1. Full maps: objective, runner-up, ambiguity margins, whether both metrics give the same M.
//   2. Robustness: each point map degraded (random subsets, noisy images; fixed seeds), counting per metric how
//      often the full-map M survives.
// Margins: "rel." = (runner-up − objective) / objective (matching objectives, without the M-independent residual
// constant), meaningless when the objective is ≈ 0; "/ s" = (runner-up − objective) / s with s = det(G)^{1/n}, the
// lattice's cost unit. Both are invariant under scaling W, so they compare across metrics. A leading ">" means no
// runner-up within the search gap (the number is then a bound).
// Usage: bench_metrics [seeds=5] [data_dir=../shared/data/reference ("" = default)] [pair name substring]
// (prints Markdown tables)
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <iostream>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#include "homap/infer.h"
#include "homap/io.h"
#include "homap/maps.h"
#include "reference_pairs.h"

using namespace homap;

namespace {

// One way of degrading a point map. Landmark maps have 9–29 points, so they get their own subset sizes.
struct Degradation {
  std::string label;
  double keep = 1;   // fraction of the correspondences kept (at least 3)
  double noise = 0;  // σ of the image displacement, in units of B's bounding-box diagonal
};

const std::vector<Degradation> kDenseDegradations = {
    {"keep 20%", 0.20, 0}, {"keep 5%", 0.05, 0},  {"keep 2%", 0.02, 0},   {"keep 1%", 0.01, 0},
    {"keep 0.5%", 0.005, 0}, {"noise 1%", 1, 0.01}, {"noise 3%", 1, 0.03}, {"noise 10%", 1, 0.10}};
const std::vector<Degradation> kLandmarkDegradations = {
    {"keep 80%", 0.8, 0}, {"keep 60%", 0.6, 0}, {"keep 40%", 0.4, 0},
    {"noise 1%", 1, 0.01}, {"noise 3%", 1, 0.03}, {"noise 10%", 1, 0.10}};

const FormMetric kMetrics[] = {FormMetric::EdgeSum, FormMetric::Hodge};

// A random subset of the pairs (kept in their original order) and/or images displaced by isotropic Gaussian
// noise and re-projected onto B, the degradations of tests/infer/test_infer_reference.cpp. There is no public
// degradation routine in the library, so it lives here.
Correspondences degrade(const Surface& b, const Correspondences& clean, const Degradation& d, unsigned seed) {
  std::mt19937 rng(seed);
  const Index n = Index(clean.on_a.size());
  Correspondences out;
  if (d.keep < 1) {
    std::vector<Index> idx(n);
    std::iota(idx.begin(), idx.end(), 0);
    std::shuffle(idx.begin(), idx.end(), rng);
    idx.resize(std::min<Index>(n, std::max<Index>(3, Index(std::lround(d.keep * n)))));
    std::sort(idx.begin(), idx.end());
    for (Index i : idx) {
      out.on_a.push_back(clean.on_a[i]);
      out.on_b.push_back(clean.on_b[i]);
    }
  } else {
    out = clean;
  }
  if (d.noise > 0) {
    std::normal_distribution<double> gauss(0.0, d.noise * b.bounding_box_diagonal() / std::sqrt(3.0));
    MatrixX3d displaced(out.on_b.size(), 3);
    for (Index i = 0; i < Index(out.on_b.size()); ++i)
      displaced.row(i) =
          (point_position(b, out.on_b[i]) + Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng))).transpose();
    out.on_b = closest_points(b, displaced);
  }
  return out;
}

// The runner-up objective as printed: ">x" when no runner-up was found within the gap (x is then the bound).
std::string runner_up_text(const MatchingResult& m) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%s%.4g", m.runner_up ? "" : ">", m.runner_up_objective);
  return buf;
}

struct Tally {
  int same = 0, time_limit = 0, runs = 0;
};

}  // namespace

int main(int argc, char** argv) {
  const int seeds = argc > 1 ? std::max(1, std::atoi(argv[1])) : 5;
  const std::string dir = argc > 2 && *argv[2] ? argv[2] : std::string(HOMAP_SHARED_DATA) + "/reference";
  const std::string filter = argc > 3 ? argv[3] : "";
  if (!std::filesystem::exists(dir)) {
    std::cerr << "bench_metrics: " << dir << " is absent; nothing to measure\n";
    return 0;
  }
  const std::vector<bench::ReferencePair> all_pairs = bench::reference_pairs();
  std::vector<bench::ReferencePair> pairs;
  std::vector<unsigned> pair_ids;  // position in all_pairs, so that the seeds do not depend on the filter
  for (size_t i = 0; i < all_pairs.size(); ++i)
    if (all_pairs[i].name.find(filter) != std::string::npos) {
      pairs.push_back(all_pairs[i]);
      pair_ids.push_back(unsigned(i));
    }

  InferOptions full_options;  // the CLI defaults: 60 s limit, runner-up within 4s
  InferOptions degraded_options;
  degraded_options.matching.time_limit = 10;
  degraded_options.matching.runner_up = false;  // only M matters here

  struct Reference {
    MatrixXi M[2];
    bool agree = false;
    std::vector<Tally> tally[2];  // per degradation
  };
  std::vector<Reference> refs(pairs.size());

  std::printf("### Full maps\n\n");
  std::printf("| pair | g | metric | status | objective | runner-up | margin rel. | margin / s | same M as other "
              "metric | max abs(C − periods) | solve s |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (size_t k = 0; k < pairs.size(); ++k) {
    const bench::ReferencePair& p = pairs[k];
    const Surface a = read_surface(dir + "/" + p.a);
    const Surface b = read_surface(dir + "/" + p.b);
    const auto map = p.map(a, b, dir);
    InferResult r[2];
    for (int m = 0; m < 2; ++m) {
      InferOptions o = full_options;
      o.metric = kMetrics[m];
      r[m] = infer_homology_map(a, b, *map, o);
      refs[k].M[m] = r[m].matching.homology_map;
    }
    refs[k].agree = refs[k].M[0] == refs[k].M[1];
    for (int m = 0; m < 2; ++m) {
      const MatchingResult& mr = r[m].matching;
      const double gap = mr.runner_up_objective - mr.objective;
      // C (the W-projection of f(B_A) onto B's harmonic forms) vs the period integrals ∮_{b_i} f(a_j) of Eq. (16).
      const double c_vs_periods = (r[m].problem.target - r[m].period_matrix).cwiseAbs().maxCoeff();
      std::printf("| %s | %d | %s | %s | %.4g | %s | %s%.3g | %s%.3g | %s | %.2g | %.4f |\n", p.name.c_str(),
                  r[m].genus, to_string(kMetrics[m]).c_str(), to_string(mr.status).c_str(), mr.objective,
                  runner_up_text(mr).c_str(), mr.runner_up ? "" : ">", gap / mr.objective,
                  mr.runner_up ? "" : ">", gap / mr.unit, refs[k].agree ? "yes" : "no", c_vs_periods,
                  r[m].timings.solve);
    }
    std::fflush(stdout);
  }

  std::printf("\n### Degraded maps: runs (of %d seeds) whose M equals the full-map M, edges / hodge\n\n", seeds);
  for (bool landmark_kind : {false, true}) {
    const std::vector<Degradation>& levels = landmark_kind ? kLandmarkDegradations : kDenseDegradations;
    std::vector<size_t> rows;
    for (size_t k = 0; k < pairs.size(); ++k)
      if (pairs[k].landmarks == landmark_kind) rows.push_back(k);
    if (rows.empty()) continue;
    std::printf("| %s | n |", landmark_kind ? "landmark pair" : "dense pair");
    for (const Degradation& d : levels) std::printf(" %s |", d.label.c_str());
    std::printf("\n|---|---|");
    for (size_t i = 0; i < levels.size(); ++i) std::printf("---|");
    std::printf("\n");
    std::vector<Tally> total[2];
    total[0].resize(levels.size()), total[1].resize(levels.size());
    for (size_t k : rows) {
      const bench::ReferencePair& p = pairs[k];
      Reference& ref = refs[k];
      const Surface a = read_surface(dir + "/" + p.a);
      const Surface b = read_surface(dir + "/" + p.b);
      const auto map = p.map(a, b, dir);
      if (!map->correspondences()) continue;  // every reference map is a point map
      const Correspondences clean = *map->correspondences();
      ref.tally[0].assign(levels.size(), {});
      ref.tally[1].assign(levels.size(), {});
      for (size_t l = 0; l < levels.size(); ++l) {
        for (int s = 0; s < seeds; ++s) {
          const unsigned seed = 1000 * (pair_ids[k] + 1) + 100 * unsigned(l) + unsigned(s);
          const auto degraded = make_correspondence_map(a, b, degrade(b, clean, levels[l], seed), "degraded");
          for (int m = 0; m < 2; ++m) {
            InferOptions o = degraded_options;
            o.metric = kMetrics[m];
            const InferResult r = infer_homology_map(a, b, *degraded, o);
            Tally& t = ref.tally[m][l];
            ++t.runs;
            t.same += r.matching.homology_map == ref.M[m];
            t.time_limit += r.matching.status != MatchingStatus::Optimal;
          }
        }
        if (ref.agree)
          for (int m = 0; m < 2; ++m) {
            total[m][l].same += ref.tally[m][l].same;
            total[m][l].runs += ref.tally[m][l].runs;
            total[m][l].time_limit += ref.tally[m][l].time_limit;
          }
      }
      std::printf("| %s%s | %zu |", p.name.c_str(), ref.agree ? "" : " (metrics disagree on the full map: own M)",
                  clean.on_a.size());
      for (size_t l = 0; l < levels.size(); ++l) {
        std::printf(" %d / %d", ref.tally[0][l].same, ref.tally[1][l].same);
        const int tl = ref.tally[0][l].time_limit + ref.tally[1][l].time_limit;
        if (tl) std::printf(" (%d t.l.)", tl);
        std::printf(" |");
      }
      std::printf("\n");
      std::fflush(stdout);
    }
    std::printf("| **total** (pairs where both metrics agree on the full map) | |");
    for (size_t l = 0; l < levels.size(); ++l)
      std::printf(" **%d / %d** of %d |", total[0][l].same, total[1][l].same, total[0][l].runs);
    std::printf("\n\n");
  }
  std::printf("seeds %d; degraded solves: 10 s limit, no runner-up; \"t.l.\" = solves stopped at the limit\n", seeds);
  return 0;
}
