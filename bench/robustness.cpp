// The Fig. 12 robustness sweep on every dense reference pair: 2400 samples of the dense map, degraded by geodesic
// noise, outliers (permuted images) or sparsity (k samples kept), several seeds per level; every answer is
// compared with the answer on the undegraded dense map. Prints, per pair and degradation, the correct seeds and
// the seeds reported as determined at each level, the breaking point (largest level at which every seed is
// correct and so is every milder level), the time per run, and how the confidence report did overall.
//
// Usage: bench_robustness [--quick] [--seeds N] [--pairs SUBSTR[,SUBSTR...]] [--kinds noise,outliers,sparsity]
//                         [--samples N] [--workers N] [--csv FILE] [--data DIR] [--smoothness auto|W]
//                         [--no-consensus] [--[no-]modulus-weights] [--no-resample] [--example DIR] [--columns FILE]
// --columns FILE: one row per run and column of the answer (fit, agreement, support, where the target lies along
// the column's one constraint-preserving move; docs/confidence.md, bench/confidence_blockers.py reads it).
// --quick: 3 seeds and every other level (for development). Default data: ../shared/data/reference.
// The paper's transport: --smoothness 0.001 --no-consensus.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <complex>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "homap/degrade.h"
#include "homap/infer.h"
#include "homap/io.h"
#include "homap/maps.h"
#include "measure.h"

using namespace homap;

namespace {

using bench::Clock;
using bench::seconds_since;

struct DensePair {
  std::string name, a, b, vtpm;  // vtpm empty: closest-point projection of A onto B
};

// The reference pairs; --example DIR appends `homap example --out DIR`'s pair (a twist in a narrow band).
std::vector<DensePair> pairs = {
    {"double torus id", "double_torus_round_iso.obj", "double_torus_blocky.obj",
     "double_torus_round_iso_on_blocky_id.vtpm"},
    {"double torus handle twist", "double_torus_round_iso.obj", "double_torus_blocky.obj",
     "double_torus_round_iso_on_blocky_handle_twist.vtpm"},
    {"double torus half twist", "double_torus_round_iso.obj", "double_torus_blocky.obj",
     "double_torus_round_iso_on_blocky_half_twist.vtpm"},
    {"double torus full twist", "double_torus_round_iso.obj", "double_torus_blocky.obj",
     "double_torus_round_iso_on_blocky_full_twist.vtpm"},
    {"bob -> donut", "bob_tri.obj", "donut.obj", "bob_tri_on_donut.vtpm"},
    {"pretzel -> three hole", "pretzel.obj", "three_hole_smooth.obj", "pretzel_on_three_hole_smooth.vtpm"},
    {"komainu projection", "komainu_a_25k.obj", "komainu_b_31k.obj", ""},
};

enum class Kind { Noise, Outliers, Sparsity };
const char* kind_name(Kind k) { return k == Kind::Noise ? "noise" : k == Kind::Outliers ? "outliers" : "sparsity"; }

// Levels from mild to severe.
std::vector<double> levels(Kind k, bool quick) {
  std::vector<double> l;
  if (k == Kind::Noise) l = {0, 0.02, 0.04, 0.08, 0.12, 0.16, 0.20, 0.24, 0.28, 0.32, 0.40, 0.48};
  if (k == Kind::Outliers) l = {0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9};
  if (k == Kind::Sparsity) l = {2400, 1200, 600, 300, 150, 100, 50, 24, 16, 12, 8, 6, 4};
  if (quick) {
    std::vector<double> q;
    for (size_t i = 0; i < l.size(); i += 2) q.push_back(l[i]);
    if (q.back() != l.back()) q.push_back(l.back());
    l = q;
  }
  return l;
}

std::string level_label(Kind k, double x) {
  char buf[32];
  if (k == Kind::Sparsity)
    std::snprintf(buf, sizeof buf, "%d", int(x));
  else
    std::snprintf(buf, sizeof buf, "%d%%", int(std::lround(100 * x)));
  return buf;
}

struct Args {
  bool quick = false;
  int seeds = 5, workers = 2;
  Index samples = 2400;
  std::vector<std::string> pairs;
  std::vector<Kind> kinds = {Kind::Noise, Kind::Outliers, Kind::Sparsity};
  std::string csv, columns, data = HOMAP_SHARED_DATA "/reference", example;
  TransportOptions transport;
  bool resample = true, modulus_weights = InferOptions{}.modulus_weights;
};

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string x; std::getline(in, x, ',');) out.push_back(x);
  return out;
}

Args parse(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string k = argv[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw std::invalid_argument(k + " needs a value");
      return argv[++i];
    };
    if (k == "--quick") {
      a.quick = true;
      a.seeds = 3;
    } else if (k == "--seeds") {
      a.seeds = std::stoi(value());
    } else if (k == "--workers") {
      a.workers = std::max(1, std::stoi(value()));
    } else if (k == "--samples") {
      a.samples = std::stoi(value());
    } else if (k == "--pairs") {
      a.pairs = split(value());
    } else if (k == "--kinds") {
      a.kinds.clear();
      for (const std::string& x : split(value()))
        a.kinds.push_back(x == "noise" ? Kind::Noise : x == "outliers" ? Kind::Outliers : Kind::Sparsity);
    } else if (k == "--csv") {
      a.csv = value();
    } else if (k == "--columns") {
      a.columns = value();
    } else if (k == "--data") {
      a.data = value();
    } else if (k == "--example") {
      a.example = std::filesystem::absolute(value()).string();
    } else if (k == "--smoothness") {
      const std::string v = value();
      a.transport.automatic_smoothness = v == "auto";
      if (v != "auto") a.transport.smoothness_weight = std::stod(v);
    } else if (k == "--no-resample") {
      a.resample = false;
    } else if (k == "--modulus-weights" || k == "--no-modulus-weights") {
      a.modulus_weights = k == "--modulus-weights";
    } else if (k == "--no-consensus") {
      a.transport.consensus_weights = false;
    } else {
      throw std::invalid_argument("unknown option " + k);
    }
  }
  return a;
}

struct Run {
  size_t pair;
  Kind kind;
  size_t level;
  int seed;
  bool correct = false, determined = false, failed = false;
  double ratio = 0, seconds = 0, margin = 0, evidence = 0, spread = 0, min_agreement = 1, max_fit = 0, smoothness = 0, inlier_share = 1;
  double max_angle = 0;  // largest sine of the G-angle between a column of C and of the answer (scale-free fit)
  double max_deviation = 0;  // largest |C_ij − M̄_ij|: how far the worst coordinate is from rounding to the answer
  int uninformative = 0;
  std::string answer;  // the homology map M, row by row ("1 0 0 1"), to compare runs of two builds
  bool covered = true;  // every class's potential sampled at better than half-turn spacing (every_class_sampled)
  std::string error;
  std::vector<std::string> column_rows;  // --columns: one CSV row per column of the answer
};

// The paper's sparsity criterion, "every handle gets a sample", made exact: for each of A's cohomology classes j,
// the phases of its periodic potential z_j at the kept samples leave no gap of half a turn or more on the circle.
// A handle without a sample shows as a class whose sampled phases bunch up (its potential is nearly constant off
// the handle); with a gap of half a turn the samples fit a field that does not wind around it just as well.
bool every_class_sampled(const Surface& a, const Eigen::MatrixXcd& za, const std::vector<SurfacePoint>& on_a) {
  std::vector<double> phase(on_a.size());
  for (Index j = 0; j < za.cols(); ++j) {
    for (size_t i = 0; i < on_a.size(); ++i) {
      const SurfacePoint& p = on_a[i];
      const auto f = a.F().row(p.face);
      const std::complex<double> z = (1 - p.u - p.v) * za(f[0], j) + p.u * za(f[1], j) + p.v * za(f[2], j);
      phase[i] = std::arg(z) / (2 * M_PI) + 0.5;  // in [0, 1]
    }
    std::sort(phase.begin(), phase.end());
    double gap = phase.empty() ? 1 : 1 - phase.back() + phase.front();
    for (size_t i = 1; i < phase.size(); ++i) gap = std::max(gap, phase[i] - phase[i - 1]);
    if (gap >= 0.5) return false;
  }
  return true;
}


struct PairData {
  std::unique_ptr<Surface> a, b;
  std::unique_ptr<PreparedPair> prepared;
  Correspondences dense;
  MatrixXi truth, truth_cohomology;
  bool dense_determined = false;  // the undegraded map determines its answer (pretzel's does not: Fig. 11)
};

}  // namespace

int main(int argc, char** argv) {
  Args args;
  try {
    args = parse(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "bench_robustness: " << e.what() << "\n";
    return 2;
  }
  if (!std::filesystem::exists(args.data)) {
    std::cout << "bench_robustness: skipped, no reference data at " << args.data << "\n";
    return 0;
  }
  if (!args.example.empty())
    pairs.push_back({"example twist", args.example + "/A.obj", args.example + "/B.obj", args.example + "/twist.vtpm"});
  const auto in_data = [&](const std::string& f) { return !f.empty() && f[0] == '/' ? f : args.data + "/" + f; };
  std::vector<size_t> chosen;
  for (size_t i = 0; i < pairs.size(); ++i) {
    bool take = args.pairs.empty();
    for (const std::string& p : args.pairs) take |= pairs[i].name.find(p) != std::string::npos;
    if (take) chosen.push_back(i);
  }
  InferOptions infer_options;
  infer_options.matching.threads = 1;
  infer_options.matching.time_limit = 10;
  infer_options.resample = args.resample;
  infer_options.modulus_weights = args.modulus_weights;

  // Surfaces, bases, dense maps and their answers.
  std::map<std::string, std::pair<std::shared_ptr<Surface>, std::shared_ptr<Surface>>> meshes;
  std::vector<PairData> data(pairs.size());
  const auto t_setup = Clock::now();
  for (size_t i : chosen) {
    const DensePair& p = pairs[i];
    PairData& d = data[i];
    d.a = std::make_unique<Surface>(read_surface(in_data(p.a)));
    d.b = std::make_unique<Surface>(read_surface(in_data(p.b)));
    d.prepared = std::make_unique<PreparedPair>(prepare_pair(*d.a, *d.b, infer_options));
    std::unique_ptr<InputMap> map = p.vtpm.empty() ? projection_map(*d.a, *d.b, {})
                                                   : vtpm_map(*d.a, *d.b, in_data(p.vtpm));
    d.dense = *map->correspondences();
    const InferResult dense = infer_homology_map(*d.a, *d.b, *d.prepared, *map, infer_options);
    d.truth = dense.matching.homology_map;
    d.truth_cohomology = dense.matching.cohomology_map;
    d.dense_determined = dense.confidence.determined();
  }
  std::printf("setup %.1f s (%zu pairs)\n", seconds_since(t_setup),
              chosen.size());

  std::vector<Run> runs;
  for (size_t i : chosen)
    for (Kind k : args.kinds) {
      const std::vector<double> l = levels(k, args.quick);
      for (size_t li = 0; li < l.size(); ++li)
        for (int s = 0; s < args.seeds; ++s) {
          Run r;
          r.pair = i, r.kind = k, r.level = li, r.seed = s;
          runs.push_back(r);
        }
    }

  std::atomic<size_t> next{0};
  std::mutex print;
  const auto t_sweep = Clock::now();
  const auto work = [&] {
    for (size_t q; (q = next++) < runs.size();) {
      Run& run = runs[q];
      const PairData& d = data[run.pair];
      const double x = levels(run.kind, args.quick)[run.level];
      DegradeOptions o;
      o.samples = args.samples;
      o.seed = 1000003ull * run.seed + 7919ull * run.level + 31ull * std::uint64_t(run.kind) + 1;
      if (run.kind == Kind::Noise) o.noise = x;
      if (run.kind == Kind::Outliers) o.outliers = x;
      if (run.kind == Kind::Sparsity) o.keep = std::min(Index(x), args.samples);
      const auto t0 = Clock::now();
      try {
        Correspondences c = degrade_correspondences(*d.a, *d.b, d.dense, o);
        run.covered = every_class_sampled(*d.a, d.prepared->potentials_a, c.on_a);
        const auto map = make_correspondence_map(*d.a, *d.b, std::move(c), "samples", 0, args.transport);
        const InferResult r = infer_homology_map(*d.a, *d.b, *d.prepared, *map, infer_options);
        run.correct = r.matching.homology_map == d.truth;
        run.determined = r.confidence.determined();
        run.margin = r.confidence.margin;
        run.evidence = r.confidence.evidence;
        run.spread = r.confidence.target_spread;
        for (const ColumnConfidence& c : r.confidence.columns) {
          run.min_agreement = std::min(run.min_agreement, c.agreement);
          run.max_fit = std::max(run.max_fit, c.fit);
        }
        const Eigen::MatrixXd& G = r.problem.gram;
        for (Index j = 0; j < G.cols(); ++j) {
          const Eigen::VectorXd c = r.problem.target.col(j), m = r.matching.cohomology_map.col(j).cast<double>();
          const double cos2 = std::pow(c.dot(G * m), 2) / std::max(1e-300, c.dot(G * c) * m.dot(G * m));
          run.max_angle = std::max(run.max_angle, std::sqrt(std::max(0.0, 1 - cos2)));
          run.max_deviation = std::max(run.max_deviation, (c - m).cwiseAbs().maxCoeff());
        }
        for (Index i = 0; i < r.matching.homology_map.rows(); ++i)
          for (Index j = 0; j < r.matching.homology_map.cols(); ++j)
            run.answer.append(run.answer.empty() ? "" : " ").append(std::to_string(r.matching.homology_map(i, j)));
        if (!args.columns.empty()) {
          // Per column: the only move of column j alone that keeps M̄ Ω_A M̄ᵀ = Ω_B is m_j + t v_j with
          // v_j = M̄ Ω_A e_j; t_hat is where the target lies along it, in lattice steps.
          const MatrixXi& M = r.matching.cohomology_map;
          const Eigen::MatrixXd V = (M * r.problem.omega_a).cast<double>();
          const auto has = [](const std::vector<int>& v, Index j) {
            return std::find(v.begin(), v.end(), int(j)) != v.end();
          };
          for (Index j = 0; j < G.cols(); ++j) {
            const Eigen::VectorXd c = r.problem.target.col(j), m = M.col(j).cast<double>(), v = V.col(j);
            const Eigen::VectorXd t = d.truth_cohomology.col(j).cast<double>();
            const double vv = v.dot(G * v), mm = m.dot(G * m);
            const double t_hat = v.dot(G * (c - m)) / vv;
            const Eigen::VectorXd perp = (c - m) - t_hat * v;
            const Eigen::VectorXd dt = t - m;
            const double t_true = v.dot(G * dt) / vv;
            const bool along = (dt - t_true * v).norm() < 1e-9;
            const ColumnConfidence& cc = r.confidence.columns[size_t(j)];
            std::ostringstream row;
            row << j << ',' << (M.col(j) == d.truth_cohomology.col(j)) << ',' << cc.fit << ',' << cc.agreement << ','
                << to_string(cc.support) << ',' << has(r.matching.uninformative_columns, j) << ','
                << has(r.matching.runner_up_differing_columns, j) << ',' << vv << ',' << mm << ','
                << t_hat << ',' << std::sqrt(perp.dot(G * perp) / mm) << ',' << c.dot(G * m) / mm << ','
                << (along ? t_true : std::nan("")) << ',' << r.confidence.target_spread;
            run.column_rows.push_back(row.str());
          }
        }
        run.smoothness = r.map_stats.smoothness;
        run.inlier_share = r.map_stats.inlier_share;
        run.uninformative = int(r.matching.uninformative_columns.size());
        run.ratio = (r.matching.runner_up_objective + r.residual_constant) /
                    std::max(1e-300, r.matching.objective + r.residual_constant);
      } catch (const std::exception& e) {
        run.failed = true;
        run.error = e.what();
      }
      run.seconds = seconds_since(t0);
    }
  };
  std::vector<std::thread> pool;
  for (int w = 0; w < args.workers; ++w) pool.emplace_back(work);
  for (auto& t : pool) t.join();
  const double sweep_seconds = seconds_since(t_sweep);

  // Tables.
  int wrong_determined = 0, wrong = 0, correct_below = 0, correct_below_determined = 0;
  int correct_below_dense = 0, correct_below_dense_determined = 0;  // pairs whose undegraded answer is determined
  std::printf("\ncells: correct/seeds (determined/seeds); breaking point = largest level with every seed correct"
              " and every milder level too\n");
  for (size_t i : chosen)
    for (Kind k : args.kinds) {
      const std::vector<double> l = levels(k, args.quick);
      std::vector<int> ok(l.size()), det(l.size()), n(l.size()), cov(l.size()), cov_ok(l.size());
      std::vector<double> secs;
      for (const Run& r : runs)
        if (r.pair == i && r.kind == k) {
          ok[r.level] += r.correct;
          det[r.level] += r.determined;
          n[r.level] += 1;
          cov[r.level] += r.covered;
          cov_ok[r.level] += r.covered && r.correct;
          secs.push_back(r.seconds);
          if (!r.correct) {
            ++wrong;
            wrong_determined += r.determined;
          }
          if (r.failed) std::fprintf(stderr, "%s %s %zu seed %d: %s\n", pairs[i].name.c_str(), kind_name(k), r.level,
                                     r.seed, r.error.c_str());
        }
      // The largest level before the first one with a wrong seed (among covered seeds only: `covered`).
      const auto breaking = [&](const std::vector<int>& good, const std::vector<int>& all) {
        for (size_t li = 0; li < l.size(); ++li)
          if (good[li] < all[li]) return li;
        return l.size();
      };
      const size_t broken = breaking(ok, n), broken_covered = breaking(cov_ok, cov);
      for (const Run& r : runs)
        if (r.pair == i && r.kind == k && r.level < broken && r.correct) {
          ++correct_below;
          correct_below_determined += r.determined;
          if (data[i].dense_determined) {
            ++correct_below_dense;
            correct_below_dense_determined += r.determined;
          }
        }
      std::sort(secs.begin(), secs.end());
      std::printf("%-26s %-9s break %-6s %5.2f s/run |", pairs[i].name.c_str(), kind_name(k),
                  broken == 0 ? "none" : level_label(k, l[broken - 1]).c_str(), secs[secs.size() / 2]);
      for (size_t li = 0; li < l.size(); ++li)
        std::printf(" %s %d(%d)", level_label(k, l[li]).c_str(), ok[li], det[li]);
      if (k == Kind::Sparsity) {
        // The paper's criterion: correct whenever every handle got a sample.
        std::printf("\n%-26s %-9s break %-6s (runs with every class sampled) |", "", "", 
                    broken_covered == 0 ? "none" : level_label(k, l[broken_covered - 1]).c_str());
        for (size_t li = 0; li < l.size(); ++li)
          std::printf(" %s %d/%d", level_label(k, l[li]).c_str(), cov_ok[li], cov[li]);
      }
      std::printf("\n");
    }
  std::printf("\nconfidence: wrong answers reported as determined %d of %d; correct answers below the breaking "
              "point reported as determined %d of %d\n",
              wrong_determined, wrong, correct_below_determined, correct_below);
  std::printf("            of them on pairs whose undegraded map determines its answer: %d of %d\n",
              correct_below_dense_determined, correct_below_dense);
  std::printf("sweep %.1f s, %zu runs, %d workers\n", sweep_seconds, runs.size(), args.workers);
  if (!args.csv.empty()) {
    std::ofstream out(args.csv);
    out << "pair,kind,level,seed,correct,determined,ratio,margin,evidence,spread,min_agreement,max_fit,uninformative,smoothness,"
           "inlier_share,covered,max_angle,max_deviation,seconds,error,answer\n";
    for (const Run& r : runs)
      out << '"' << pairs[r.pair].name << "\"," << kind_name(r.kind) << ','
          << levels(r.kind, args.quick)[r.level] << ',' << r.seed << ',' << r.correct << ',' << r.determined << ','
          << r.ratio << ',' << r.margin << ',' << r.evidence << ',' << r.spread << ',' << r.min_agreement << ',' << r.max_fit << ',' << r.uninformative << ','
          << r.smoothness << ',' << r.inlier_share << ',' << r.covered << ',' << r.max_angle << ',' << r.max_deviation << ',' << r.seconds << ",\"" << r.error << "\"," << r.answer << '\n';
  }
  if (!args.columns.empty()) {
    std::ofstream out(args.columns);
    out << "pair,kind,level,seed,correct,determined,evidence,column,column_correct,fit,agreement,support,uninformative,"
           "runner_up_differs,vv,mm,t_hat,perp_fit,radial,t_true,target_spread\n";
    for (const Run& r : runs)
      for (const std::string& row : r.column_rows)
        out << '"' << pairs[r.pair].name << "\"," << kind_name(r.kind) << ',' << levels(r.kind, args.quick)[r.level]
            << ',' << r.seed << ',' << r.correct << ',' << r.determined << ',' << r.evidence << ',' << row << '\n';
  }
  return 0;
}
