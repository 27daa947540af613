// Degraded maps (Fig. 12): the robust transport keeps the answer, and the confidence report never calls a wrong
// answer determined. On the paper's data (skipped when ../shared/data is absent) and on a synthetic torus.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>

#include <algorithm>
#include <complex>

#include "homap/degrade.h"
#include "homap/infer.h"
#include "homap/io.h"
#include "homap/maps.h"
#include "infer/problem.h"
#include "maps/transport.h"
#include "test_meshes.h"

using namespace homap;

namespace {

const std::string kRef = "reference/";

struct Pair {
  Surface a, b;
  PreparedPair prepared;
  Correspondences dense;
  MatrixXi truth;
};

Pair double_torus(const std::string& vtpm) {
  Surface a = read_surface(test::shared_data(kRef + "double_torus_round_iso.obj"));
  Surface b = read_surface(test::shared_data(kRef + "double_torus_blocky.obj"));
  PreparedPair prepared = prepare_pair(a, b);
  const auto map = vtpm_map(a, b, test::shared_data(kRef + vtpm));
  Correspondences dense = *map->correspondences();
  MatrixXi truth = infer_homology_map(a, b, prepared, *map).matching.homology_map;
  return Pair{std::move(a), std::move(b), std::move(prepared), std::move(dense), std::move(truth)};
}

// The double torus with its handle-twist map: the twist is the first thing noise destroys.
const Pair& handle_twist() {
  static const Pair p = double_torus("double_torus_round_iso_on_blocky_handle_twist.vtpm");
  return p;
}

InferResult degraded(const Pair& p, DegradeOptions o) {
  const auto map = make_correspondence_map(p.a, p.b, degrade_correspondences(p.a, p.b, p.dense, o), "samples");
  return infer_homology_map(p.a, p.b, p.prepared, *map);
}

}  // namespace

TEST(Robustness, ModeratelyDegradedHandleTwistKeepsTheTwist) {
  HOMAP_REQUIRE_SHARED(path, kRef + "double_torus_round_iso_on_blocky_handle_twist.vtpm");
  const Pair& p = handle_twist();
  for (std::uint64_t seed : {1, 2, 3}) {
    DegradeOptions outliers;
    outliers.outliers = 0.6;
    outliers.seed = seed;
    const InferResult r = degraded(p, outliers);
    EXPECT_EQ(r.matching.homology_map, p.truth) << "60 % outliers, seed " << seed;
    EXPECT_TRUE(r.confidence.determined()) << "60 % outliers, seed " << seed;
    EXPECT_LT(r.map_stats.inlier_share, 0.5);
    EXPECT_GT(r.map_stats.inlier_share, 0.3);

    DegradeOptions noise;
    noise.noise = 0.06;
    noise.seed = seed;
    EXPECT_EQ(degraded(p, noise).matching.homology_map, p.truth) << "6 % noise, seed " << seed;

    DegradeOptions sparse;
    sparse.keep = 150;
    sparse.seed = seed;
    EXPECT_EQ(degraded(p, sparse).matching.homology_map, p.truth) << "150 samples, seed " << seed;
  }
}

TEST(Robustness, WrongAnswersAreNeverReportedAsDetermined) {
  HOMAP_REQUIRE_SHARED(path, kRef + "double_torus_round_iso_on_blocky_handle_twist.vtpm");
  const Pair& p = handle_twist();
  int wrong = 0;
  // 16 % noise: displacements near 0.38 of the twisted tube's circumference, where the samples' phases around
  // the tube average out (docs/robustness.md); hopeless: 90 % outliers and 40 % noise together.
  for (std::uint64_t seed : {1, 2, 3}) {
    DegradeOptions dead_zone;
    dead_zone.noise = 0.16;
    dead_zone.seed = seed;
    DegradeOptions hopeless;
    hopeless.outliers = 0.9;
    hopeless.noise = 0.4;
    hopeless.seed = seed;
    for (const DegradeOptions& o : {dead_zone, hopeless}) {
      const InferResult r = degraded(p, o);
      EXPECT_FALSE(r.confidence.determined()) << "noise " << o.noise << ", outliers " << o.outliers;
      EXPECT_FALSE(r.confidence.warnings.empty());
      wrong += r.matching.homology_map != p.truth;
    }
  }
  EXPECT_GT(wrong, 0);  // the cases really are beyond what the map determines
}

TEST(Robustness, CrossValidationSmoothsNoiseAndInterpolatesSparseSamples) {
  HOMAP_REQUIRE_SHARED(path, kRef + "double_torus_round_iso_on_blocky_handle_twist.vtpm");
  const Pair& p = handle_twist();
  DegradeOptions noisy;
  noisy.noise = 0.2;
  DegradeOptions sparse;
  sparse.keep = 24;
  const double w_noisy = degraded(p, noisy).map_stats.smoothness, w_sparse = degraded(p, sparse).map_stats.smoothness;
  EXPECT_GE(w_noisy, 1.0);
  EXPECT_LE(w_sparse, 0.1);
}

TEST(Robustness, ConsensusWeightsSeparatePermutedImagesOnASyntheticTorus) {
  // Identity map of a torus onto itself, 2000 samples, 70 % of the images permuted: the consistent 30 % keep
  // weight ~1, the permuted ones lose it, and the fitted inlier share is 0.3.
  const Surface t = test::grid_torus(80, 40);
  Correspondences dense;
  for (Index v = 0; v < t.num_vertices(); ++v) dense.on_a.push_back(vertex_point(t, v)), dense.on_b.push_back(vertex_point(t, v));
  DegradeOptions o;
  o.samples = 2000;
  o.outliers = 0.7;
  o.seed = 9;
  const Correspondences c = degrade_correspondences(t, t, dense, o);
  const maps_detail::ConsensusWeights w = maps_detail::consensus_weights(t, t, c);
  EXPECT_NEAR(w.inlier_share, 0.3, 0.03);
  double in = 0, out = 0;
  int n_in = 0, n_out = 0;
  for (size_t i = 0; i < c.on_a.size(); ++i) {
    const bool consistent = c.on_a[i].face == c.on_b[i].face && c.on_a[i].u == c.on_b[i].u && c.on_a[i].v == c.on_b[i].v;
    (consistent ? in : out) += w.weights[i];
    (consistent ? n_in : n_out) += 1;
  }
  EXPECT_EQ(n_in, 600);
  EXPECT_GT(in / n_in, 0.9);
  EXPECT_LT(out / n_out, 0.05);
  // Without outliers nothing is down-weighted.
  o.outliers = 0;
  const maps_detail::ConsensusWeights clean = maps_detail::consensus_weights(t, t, degrade_correspondences(t, t, dense, o));
  EXPECT_GT(clean.inlier_share, 0.97);
}

TEST(Robustness, ANearTieIsAmbiguousEvenWhenTheResamplesAgree) {
  // 24 samples of the identity map (bench_robustness's sparsity cell 24, seed 3): the answer is right and the
  // three resamples agree, but the runner-up is within the measured noise, so the report must not claim it.
  HOMAP_REQUIRE_SHARED(path, kRef + "double_torus_round_iso_on_blocky_id.vtpm");
  const Pair p = double_torus("double_torus_round_iso_on_blocky_id.vtpm");
  DegradeOptions sparse;
  sparse.keep = 24;
  sparse.seed = 1000003ull * 3 + 7919ull * 7 + 31ull * 2 + 1;
  const InferResult r = degraded(p, sparse);
  EXPECT_EQ(r.matching.homology_map, p.truth);
  ASSERT_TRUE(r.matching.runner_up.has_value());
  EXPECT_LT(r.confidence.evidence, kNearTieEvidence);
  EXPECT_FALSE(r.confidence.determined());
  for (int j : r.matching.runner_up_differing_columns)
    EXPECT_EQ(r.confidence.columns[size_t(j)].support, Support::Ambiguous) << "column " << j;
  bool warned = false;
  for (const std::string& w : r.confidence.warnings) warned |= w.find("near tie") != std::string::npos;
  EXPECT_TRUE(warned);
}

TEST(Robustness, ModulusWeightsIgnoreWhereTheTransportCancelledOut) {
  // Identity torus, exact fields except on a band of a quarter of the long way around, where the transported
  // values do not wind and have modulus 0.05 (contradicting data averaged out). Unweighted, the band pulls each
  // winding column toward 0; weighted by |z_p| |z_q|, the rest of the torus mostly fixes the class.
  const Surface t = test::grid_torus(48, 16);
  const PreparedPair prepared = prepare_pair(t, t);
  Eigen::MatrixXcd z = prepared.potentials_a;
  for (Index v = 0; v < t.num_vertices(); ++v)
    if (v / 16 < 12) z.row(v).setConstant(0.05);
  const Eigen::MatrixXd Y = decode_forms(t, z);
  const auto target = [&](const Eigen::MatrixXcd* fields) {
    return infer_detail::matching_problem(prepared, t, Y, Objective::Alignment, FormMetric::EdgeSum,
                                          Orientation::Preserving, nullptr, nullptr, fields)
        .target;
  };
  const Eigen::MatrixXd identity = Eigen::MatrixXd::Identity(2, 2);
  const double plain = (target(nullptr) - identity).norm(), weighted = (target(&z) - identity).norm();
  // The penalty on the exact part (kExactPenalty, far above the band's |z_p| |z_q| = 0.0025) keeps the band
  // from carrying the class the way a real twist band would; it still pulls a little (measured 0.26 -> 0.16).
  EXPECT_GT(plain, 0.2);
  EXPECT_LT(weighted, 0.7 * plain);
}

// The fit of Eq. (18) with or without fields (modulus weights) under `metric`.
Eigen::MatrixXd fitted_target(const PreparedPair& prepared, const Surface& t, const Eigen::MatrixXcd& z,
                              const Eigen::MatrixXcd* fields, FormMetric metric = FormMetric::EdgeSum) {
  return infer_detail::matching_problem(prepared, t, decode_forms(t, z), Objective::Alignment, metric,
                                        Orientation::Preserving, nullptr, nullptr, fields)
      .target;
}

Eigen::MatrixXcd unit_modulus(Eigen::MatrixXcd z) {
  for (Index i = 0; i < z.size(); ++i) z.data()[i] /= std::abs(z.data()[i]);
  return z;
}

TEST(Robustness, ModulusWeightsWithUnitModuliGiveThePlainHodgeFit) {
  // Unit moduli (operator maps, exact samples) and the Hodge metric, in which B's harmonic forms are orthogonal
  // to every exact form: the exact part of the weighted fit has nothing to take up. A map that is not an isometry
  // (a smooth reparametrization of the identity) so that the decoded forms do have an exact part.
  const Surface t = test::grid_torus(40, 14);
  const PreparedPair prepared = prepare_pair(t, t);
  Eigen::MatrixXcd z = prepared.potentials_a;
  for (Index v = 0; v < t.num_vertices(); ++v)
    z.row(v) *= std::exp(std::complex<double>(
        0, 0.8 * std::sin(2 * M_PI * double(v / 14) / 40) * (1 + std::cos(2 * M_PI * double(v % 14) / 14))));
  const Eigen::MatrixXd plain = fitted_target(prepared, t, z, nullptr, FormMetric::Hodge);
  EXPECT_LT((fitted_target(prepared, t, z, &z, FormMetric::Hodge) - plain).norm(), 1e-6 * plain.norm());
  // Not vacuous: the decoded forms have an exact part, and varying moduli do move the weighted fit.
  const Eigen::MatrixXd Y = decode_forms(t, z);
  EXPECT_GT((Y - prepared.harmonic_b.forms * plain).norm(), 0.1 * Y.norm());
  Eigen::MatrixXcd varying = z;
  for (Index v = 0; v < t.num_vertices(); ++v) varying.row(v) *= v / 14 < 20 ? 1.0 : 0.1;
  EXPECT_GT((fitted_target(prepared, t, z, &varying, FormMetric::Hodge) - plain).norm(), 1e-3);
}

TEST(Robustness, ModulusWeightsApplyToPointMapsWithTheAlignmentObjectiveOnly) {
  // On by default, and recorded as used: operator maps transport unit moduli (nothing to weight), the integral
  // objective has no per-edge fit. Those get the plain fit exactly, whatever the option says.
  const Surface t = test::grid_torus(24, 10);
  const PreparedPair prepared = prepare_pair(t, t);
  InferOptions on, off;
  off.modulus_weights = false;
  ASSERT_TRUE(on.modulus_weights);
  const Eigen::MatrixXd phi = laplacian_eigenbasis(t, 12);
  const auto fmap = make_functional_map(t, t, Eigen::MatrixXd::Identity(12, 12), phi, phi);
  const InferResult f_on = infer_homology_map(t, t, prepared, *fmap, on);
  EXPECT_FALSE(f_on.modulus_weights);
  EXPECT_EQ(f_on.problem.target, infer_homology_map(t, t, prepared, *fmap, off).problem.target);
  // A point map that is not an isometry (vertex v to v + 1 along the short way on every other ring), so that
  // the decoded forms have an exact part the weighted fit takes up: on moves C, off is the plain fit.
  Correspondences pairs;
  for (Index v = 0; v < t.num_vertices(); ++v) {
    pairs.on_a.push_back(vertex_point(t, v));
    pairs.on_b.push_back(vertex_point(t, (v / 10) % 2 ? v - v % 10 + (v % 10 + 1) % 10 : v));
  }
  const auto points = make_correspondence_map(t, t, pairs, "v2v");
  const InferResult p_on = infer_homology_map(t, t, prepared, *points, on);
  const InferResult p_off = infer_homology_map(t, t, prepared, *points, off);
  EXPECT_TRUE(p_on.modulus_weights);
  EXPECT_FALSE(p_off.modulus_weights);
  EXPECT_EQ(p_on.matching.homology_map, p_off.matching.homology_map);
  EXPECT_GT((p_on.problem.target - p_off.problem.target).norm(), 1e-9);
  InferOptions integral = on;
  integral.objective = Objective::Integral;
  EXPECT_FALSE(infer_homology_map(t, t, prepared, *points, integral).modulus_weights);
  // Above the size limit the default is the plain fit, exactly; a limit of 0 (no limit) applies the weights.
  InferOptions small_limit = on;
  small_limit.modulus_weights_max_size = 2 * t.num_vertices() - 1;  // genus 1: 2g |V_B| = 2 |V_B|
  const InferResult p_limited = infer_homology_map(t, t, prepared, *points, small_limit);
  EXPECT_FALSE(p_limited.modulus_weights);
  EXPECT_EQ(p_limited.problem.target, p_off.problem.target);
  small_limit.modulus_weights_max_size = 2 * t.num_vertices();
  EXPECT_TRUE(infer_homology_map(t, t, prepared, *points, small_limit).modulus_weights);
  small_limit.modulus_weights_max_size = 0;
  EXPECT_EQ(infer_homology_map(t, t, prepared, *points, small_limit).problem.target, p_on.problem.target);
}

TEST(Robustness, ModulusWeightsKeepATwistInANarrowLowModulusBand) {
  // homap example's failure of the former harmonic-only weighting (docs/robustness.md): every field gains one
  // extra turn around the long way within a band of 3 of 48 rings, where noise would lower the transported
  // modulus to 0.2 (the samples there wind fast). The band holds all of the twist's evidence; the rest of the
  // torus looks untwisted. The fit with an exact part keeps the twisted class; the harmonic-only weighted fit (the
  // limit of an infinite exact penalty, computed here) loses most of it.
  const Surface t = test::grid_torus(48, 16);
  const PreparedPair prepared = prepare_pair(t, t);
  Eigen::MatrixXcd twisted = prepared.potentials_a, lowered;
  for (Index v = 0; v < t.num_vertices(); ++v) {
    const double ring = double(v / 16), s = std::clamp((ring - 20) / 3, 0.0, 1.0);  // 0 -> 1 across rings 20..23
    twisted.row(v) *= std::exp(std::complex<double>(0, 2 * M_PI * s));
  }
  lowered = twisted;
  for (Index v = 0; v < t.num_vertices(); ++v)
    if (v / 16 >= 20 && v / 16 <= 23) lowered.row(v) *= 0.5;
  const Eigen::MatrixXd truth = fitted_target(prepared, t, twisted, nullptr);  // the twisted class, unit moduli
  const Eigen::MatrixXd untwisted = fitted_target(prepared, t, prepared.potentials_a, nullptr);
  ASSERT_GT((truth - untwisted).norm(), 0.9);  // the twist moves the target by about one unit
  const Eigen::MatrixXd kept = fitted_target(prepared, t, lowered, &lowered);
  EXPECT_LT((kept - truth).norm(), 0.2 * (truth - untwisted).norm());  // measured 0.12 of the twist
  // Harmonic-only weighted least squares of the same forms: column j in W_j = |z_j(p)| |z_j(q)|.
  const Eigen::MatrixXd& BB = prepared.harmonic_b.forms;
  const Eigen::MatrixXd Y = decode_forms(t, lowered);
  Eigen::MatrixXd harmonic_only(BB.cols(), Y.cols());
  for (Index j = 0; j < Y.cols(); ++j) {
    Eigen::VectorXd w(t.num_edges());
    for (Index e = 0; e < t.num_edges(); ++e)
      w[e] = std::abs(lowered(t.E()(e, 0), j)) * std::abs(lowered(t.E()(e, 1), j));
    const Eigen::MatrixXd WB = w.asDiagonal() * BB;
    harmonic_only.col(j) = (BB.transpose() * WB).llt().solve(WB.transpose() * Y.col(j));
  }
  EXPECT_GT((harmonic_only - truth).norm(), 0.5 * (truth - untwisted).norm());  // measured 0.73
}

TEST(Robustness, ModulusWeightsAreDeterministic) {
  const Surface t = test::grid_torus(24, 12);
  const PreparedPair prepared = prepare_pair(t, t);
  Eigen::MatrixXcd z = prepared.potentials_a;
  for (Index v = 0; v < t.num_vertices(); ++v) z.row(v) *= 0.3 + 0.7 * double(v % 5) / 4;
  EXPECT_EQ(fitted_target(prepared, t, z, &z), fitted_target(prepared, t, z, &z));
  // Rescaling every modulus by one factor rescales W_j and the penalty's share, not the class: close, not equal.
  Eigen::MatrixXcd half = 0.5 * unit_modulus(z);
  EXPECT_LT((fitted_target(prepared, t, half, &half) - fitted_target(prepared, t, z, nullptr)).norm(), 0.05);
}

TEST(Robustness, ModulusWeightsKeepKomainusHandlesUnderNoise) {
  // Komainu by projection, 24 % noise: without the weights the transport loses every column and the completion
  // swaps the handles (bench_robustness: 0 of 5 seeds right at 24 %); with them the class survives to 40 %.
  HOMAP_REQUIRE_SHARED(path, kRef + "komainu_b_31k.obj");
  const Surface a = read_surface(test::shared_data(kRef + "komainu_a_25k.obj"));
  const Surface b = read_surface(test::shared_data(kRef + "komainu_b_31k.obj"));
  const PreparedPair prepared = prepare_pair(a, b);
  const auto dense = projection_map(a, b, {});
  const MatrixXi truth = infer_homology_map(a, b, prepared, *dense).matching.homology_map;
  InferOptions weighted, plain;
  plain.modulus_weights = false;
  ASSERT_TRUE(weighted.modulus_weights);  // the default
  DegradeOptions noise;
  noise.noise = 0.24;
  noise.seed = 1;
  const auto map =
      make_correspondence_map(a, b, degrade_correspondences(a, b, *dense->correspondences(), noise), "samples");
  EXPECT_EQ(infer_homology_map(a, b, prepared, *map, weighted).matching.homology_map, truth);
  EXPECT_NE(infer_homology_map(a, b, prepared, *map, plain).matching.homology_map, truth);
}
