#include <gtest/gtest.h>

#include <cstdio>

#include "homap/error.h"
#include "homap/generate.h"
#include "homap/harmonic.h"
#include "homap/io.h"
#include "homap/operators.h"
#include "test_meshes.h"

namespace homap {
namespace {

const char* const kReferenceMeshes[] = {
    "reference/double_torus_round_iso.obj", "reference/double_torus_blocky.obj", "reference/bob_tri.obj",
    "reference/donut.obj",                  "reference/pretzel.obj",             "reference/three_hole_smooth.obj",
    "reference/pyramid_frame.obj",          "reference/eiffel_tower.obj",        "reference/shrec07_108.off",
    "reference/shrec07_105.off",            "reference/komainu_a_25k.obj",       "reference/komainu_b_31k.obj",
};

constexpr double kTolerance = 1e-8;

// Residuals recomputed here from the operators, not trusted from the struct.
void expect_harmonic_and_dual(const Surface& s, const HomologyBasis& basis, const HarmonicBasis& h) {
  const Index k = Index(basis.loops.size());
  ASSERT_EQ(h.forms.rows(), s.num_edges());
  ASSERT_EQ(h.forms.cols(), k);
  EXPECT_LT(h.closedness_residual, kTolerance);
  EXPECT_LT(h.coclosedness_residual, kTolerance);
  EXPECT_LT(h.duality_residual, kTolerance);
  const SparseMatrix d0 = exterior_derivative0(s), d1 = exterior_derivative1(s);
  const Eigen::VectorXd w = cotan_edge_weights(s);
  EXPECT_LT((d1 * h.forms).cwiseAbs().maxCoeff(), kTolerance);
  const Eigen::MatrixXd divergence = d0.transpose() * w.asDiagonal() * h.forms;
  const double scale = (d0.cwiseAbs().transpose() * (w.asDiagonal() * h.forms).cwiseAbs()).maxCoeff();
  EXPECT_LT(divergence.cwiseAbs().maxCoeff() / scale, kTolerance);
  EXPECT_LT((loop_integrals(s, basis.loops, h.forms) - Eigen::MatrixXd::Identity(k, k)).cwiseAbs().maxCoeff(),
            kTolerance);
  // Harmonic = ⋆-orthogonal to exact forms, hence the shortest representative of its class.
  const Eigen::VectorXd psi = Eigen::VectorXd::Random(s.num_vertices());
  for (Index j = 0; j < k; ++j) {
    const Eigen::VectorXd a = h.forms.col(j), b = a + 1e-3 * d0 * psi;
    EXPECT_LT(a.dot(w.asDiagonal() * a), b.dot(w.asDiagonal() * b));
  }
}

// Returns max |α| over all edges and forms (the round trip requires it below 1/2).
double expect_periodic_round_trip(const Surface& s, const HarmonicBasis& h) {
  const double max_value = h.forms.cwiseAbs().maxCoeff();
  EXPECT_LT(max_value, 0.5);
  const Eigen::MatrixXcd z = periodic_potentials(s, h.forms);
  EXPECT_LT((z.cwiseAbs().array() - 1.0).abs().maxCoeff(), 1e-12);
  EXPECT_LT((decode_forms(s, z) - h.forms).cwiseAbs().maxCoeff(), 1e-9);
  // Another root gives the same field up to a constant phase per column.
  const Eigen::MatrixXd phi = integrate_potentials(s, h.forms, s.num_vertices() - 1);
  for (Index j = 0; j < h.forms.cols(); ++j) {
    const std::complex<double> phase = std::polar(1.0, 2 * M_PI * phi(0, j)) / z(0, j);
    for (Index v = 0; v < s.num_vertices(); v += 17)
      EXPECT_LT(std::abs(std::polar(1.0, 2 * M_PI * phi(v, j)) - phase * z(v, j)), 1e-9);
  }
  return max_value;
}

TEST(Harmonic, TorusResidualsAndRoundTrip) {
  for (const auto& [nu, nv] : {std::pair{16, 8}, std::pair{40, 13}, std::pair{7, 5}}) {
    const Surface s = test::grid_torus(nu, nv);
    const HomologyBasis basis = tree_cotree_basis(s);
    const HarmonicBasis h = harmonic_basis(s, basis);
    expect_harmonic_and_dual(s, basis, h);
    expect_periodic_round_trip(s, h);
  }
}

TEST(Harmonic, TorusOfRevolutionHasTheRotationForm) {
  // Rotating the grid by one step in i maps the surface onto itself, so the harmonic form dual to the meridian
  // (∮_longitude = 1, ∮_meridian = 0) is invariant: equal on every copy of an edge, and 1/nu on each i-step.
  const int nu = 18, nv = 7;
  const Surface s = test::grid_torus(nu, nv);
  std::vector<Index> lon, mer;
  for (int i = 0; i < nu; ++i) lon.push_back(i * nv);
  for (int j = 0; j < nv; ++j) mer.push_back(j);
  const HomologyBasis basis = basis_from_vertex_loops(s, {lon, mer});
  const HarmonicBasis h = harmonic_basis(s, basis);
  expect_harmonic_and_dual(s, basis, h);
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const Index p = i * nv + j, q = ((i + 1) % nu) * nv + j;
      const Index e = s.edge(s.find_halfedge(p, q));
      EXPECT_NEAR(s.sign(s.find_halfedge(p, q)) * h.forms(e, 0), 1.0 / nu, 1e-12);
      const Index r = i * nv + (j + 1) % nv, e_mer = s.edge(s.find_halfedge(p, r));
      EXPECT_NEAR(h.forms(e_mer, 0), 0.0, 1e-12);  // the rotation form vanishes along meridians
    }
}

TEST(Harmonic, BasisChangeTransformsFormsByInverseTranspose) {
  // b_j = Σ_i C_ij a_i implies α_b = α_a C⁻ᵀ: the harmonic representative depends only on the classes.
  const Surface s = test::grid_torus(23, 11);
  const HomologyBasis a = tree_cotree_basis(s, {.root = 0});
  HomologyBasis b = tree_cotree_basis(s, {.root = 0});
  // A different basis of the same H1: b_0 = a_0 followed by a_1 twice, b_1 = a_1.
  b.loops[0] = a.loops[0];
  b.loops[0].insert(b.loops[0].end(), a.loops[1].begin(), a.loops[1].end());
  b.loops[0].insert(b.loops[0].end(), a.loops[1].begin(), a.loops[1].end());
  b.intersection_form = intersection_form(s, b.loops);
  MatrixXi C(2, 2);
  for (Index j = 0; j < 2; ++j) C.col(j) = homology_coordinates(s, a, b.loops[j]);
  ASSERT_EQ(C(1, 0), 2);
  const HarmonicBasis ha = harmonic_basis(s, a), hb = harmonic_basis(s, b);
  expect_harmonic_and_dual(s, b, hb);
  const Eigen::MatrixXd expected = ha.forms * unimodular_inverse(C).transpose().cast<double>();
  EXPECT_LT((hb.forms - expected).cwiseAbs().maxCoeff(), 1e-10);
}

TEST(Harmonic, SphereHasNoForms) {
  MatrixX3d V(4, 3);
  V << 1, 1, 1, 1, -1, -1, -1, 1, -1, -1, -1, 1;
  MatrixX3i F(4, 3);
  F << 0, 1, 2, 0, 2, 3, 0, 3, 1, 1, 3, 2;
  const Surface s(V, F);
  const HarmonicBasis h = harmonic_basis(s, tree_cotree_basis(s));
  EXPECT_EQ(h.forms.rows(), s.num_edges());
  EXPECT_EQ(h.forms.cols(), 0);
}

TEST(Harmonic, GeneratedSurfaces) {
  for (const int genus : {2, 5}) {
    SCOPED_TRACE(genus);
    const Surface s = generate_surface({.genus = genus, .target_vertices = 4000});
    const HomologyBasis basis = tree_cotree_basis(s);
    const HarmonicBasis h = harmonic_basis(s, basis);
    expect_harmonic_and_dual(s, basis, h);
    expect_periodic_round_trip(s, h);
  }
}

TEST(Harmonic, ReferenceMeshes) {
  HOMAP_REQUIRE_SHARED(probe, "reference/donut.obj");
  for (const char* file : kReferenceMeshes) {
    SCOPED_TRACE(file);
    const Surface s = read_surface(test::shared_data(file));
    const HomologyBasis basis = tree_cotree_basis(s);
    const HarmonicBasis h = harmonic_basis(s, basis);
    expect_harmonic_and_dual(s, basis, h);
    const double max_value = expect_periodic_round_trip(s, h);
    std::printf("%-40s closed %.2e  coclosed %.2e  duality %.2e  max|alpha| %.3f\n", file, h.closedness_residual,
                h.coclosedness_residual, h.duality_residual, max_value);
  }
}

TEST(PeriodicEncoding, DecodeHandlesScaleAndZeros) {
  const Surface s = test::grid_torus(10, 6);
  const HarmonicBasis h = harmonic_basis(s, tree_cotree_basis(s));
  Eigen::MatrixXcd z = 3.0 * periodic_potentials(s, h.forms);
  EXPECT_LT((decode_forms(s, z) - h.forms).cwiseAbs().maxCoeff(), 1e-12);
  z(s.E()(0, 0), 0) = 0.0;
  const Eigen::MatrixXd decoded = decode_forms(s, z);
  EXPECT_EQ(decoded(0, 0), 0.0);
  EXPECT_NEAR(decoded(0, 1), h.forms(0, 1), 1e-12);
}

TEST(PeriodicEncoding, IntegrationFollowsTheForm) {
  // An exact form integrates back to its potential (up to the root's value).
  const Surface s = test::grid_torus(9, 5);
  const Eigen::MatrixXd potential = Eigen::MatrixXd::Random(s.num_vertices(), 2);
  const Eigen::MatrixXd forms = exterior_derivative0(s) * potential;
  const Eigen::MatrixXd phi = integrate_potentials(s, forms, 4);
  EXPECT_LT((phi - (potential.rowwise() - potential.row(4))).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT(loop_integrals(s, tree_cotree_basis(s).loops, forms).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(PeriodicEncoding, RejectsMismatchedInput) {
  const Surface s = test::grid_torus(6, 5);
  const Eigen::MatrixXd bad(s.num_edges() + 1, 2);
  EXPECT_THROW(integrate_potentials(s, bad), InputError);
  EXPECT_THROW(periodic_potentials(s, bad), InputError);
  EXPECT_THROW(loop_integrals(s, {}, bad), InputError);
  EXPECT_THROW(integrate_potentials(s, Eigen::MatrixXd::Zero(s.num_edges(), 1), s.num_vertices()), InputError);
  EXPECT_THROW(decode_forms(s, Eigen::MatrixXcd::Zero(s.num_vertices() - 1, 1)), InputError);
  EXPECT_THROW(loop_integrals(s, {Loop{s.num_halfedges()}}, Eigen::MatrixXd::Zero(s.num_edges(), 1)), InputError);
  HomologyBasis wrong = tree_cotree_basis(s);
  wrong.intersection_form = MatrixXi::Zero(1, 1);
  EXPECT_THROW(harmonic_basis(s, wrong), InputError);
}

}  // namespace
}  // namespace homap
