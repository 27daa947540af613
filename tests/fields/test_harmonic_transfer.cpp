// Integration along paths, per-face vectors of 1-forms, the class of a form or face field, and its transfer.
#include <gtest/gtest.h>

#include <random>

#include "homap/error.h"
#include "homap/fields.h"
#include "homap/generate.h"
#include "homap/operators.h"
#include "test_meshes.h"

namespace homap {
namespace {

Surface genus2() { return generate_surface({2, 1500, SurfaceFamily::RingChain}); }

Eigen::VectorXd random_vector(Index n, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal;
  Eigen::VectorXd x(n);
  for (Index i = 0; i < n; ++i) x[i] = normal(rng);
  return x;
}

// M = I + u uᵀ Ω is symplectic for Ω (a transvection: a Dehn twist's action on homology).
MatrixXi transvection(const MatrixXi& omega, const Eigen::VectorXi& u) {
  return MatrixXi::Identity(omega.rows(), omega.cols()) + u * u.transpose() * omega;
}

template <class F>
void expect_input_error(F f, const std::string& fragment) {
  try {
    f();
    FAIL() << "no InputError (expected: " << fragment << ")";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(Integrate, BasisFormsAlongVertexLoopsAreTheIdentity) {
  const Surface s = test::grid_torus();
  const HomologyBasis basis = tree_cotree_basis(s);
  const HarmonicBasis h = harmonic_basis(s, basis);
  for (size_t i = 0; i < basis.loops.size(); ++i) {
    const Path p = path_from_vertices(s, loop_vertices(s, basis.loops[i]), true, "loop");
    const Eigen::RowVectorXd x = integrate_along(s, h.forms, p);
    for (Index j = 0; j < x.size(); ++j) EXPECT_NEAR(x[j], i == size_t(j) ? 1 : 0, 1e-9);
  }
}

TEST(Integrate, ExactFormAlongOpenPathIsThePotentialDifference) {
  const Surface s = test::grid_torus();
  const Eigen::VectorXd phi = random_vector(s.num_vertices(), 3);
  const Eigen::VectorXd form = exterior_derivative0(s) * phi;
  const std::vector<Index> vertices{0, 1, 2, 14, 26};  // grid neighbours (nv = 12)
  const Path p = path_from_vertices(s, vertices, false, "path");
  EXPECT_NEAR(integrate_along(s, form, p)[0], phi[26] - phi[0], 1e-12);
}

TEST(Integrate, BadInput) {
  const Surface s = test::grid_torus();
  const Eigen::VectorXd form = Eigen::VectorXd::Ones(s.num_edges());
  expect_input_error([&] { path_from_vertices(s, {0, 5}, false, "p"); }, "position 0: vertices 0 and 5 are not joined");
  expect_input_error([&] { path_from_vertices(s, {0, 1, 100000}, false, "p"); }, "position 2 has vertex 100000");
  expect_input_error([&] { path_from_vertices(s, {0}, true, "p"); }, "at least 2");
  expect_input_error([&] { check_halfedge_path(s, {0, 0}, false, "p"); }, "ends at vertex");
  expect_input_error([&] { check_halfedge_path(s, {-1}, false, "p"); }, "halfedge -1");
  const Path open = path_from_vertices(s, {0, 1, 2}, false, "p");
  expect_input_error([&] { check_halfedge_path(s, open, true, "p"); }, "does not close");
  expect_input_error([&] { integrate_along(s, Eigen::VectorXd::Ones(3), open); }, "3 values");
  Eigen::VectorXd bad = form;
  bad[s.edge(open[1])] = std::nan("");
  expect_input_error([&] { integrate_along(s, bad, open); }, "non-finite");
}

TEST(FaceVectors, GradientOfALinearFunctionIsItsTangentialPart) {
  const Surface s = genus2();
  const Eigen::Vector3d g(0.3, -1.2, 0.7);
  const Eigen::VectorXd phi = s.V() * g;
  const MatrixX3d w = face_vectors_of_form(s, exterior_derivative0(s) * phi);
  for (Index f = 0; f < s.num_faces(); ++f) {
    const Eigen::Vector3d n = s.face_normal(f);
    EXPECT_LT((w.row(f).transpose() - (g - g.dot(n) * n)).norm(), 1e-9 * g.norm());
  }
}

TEST(HarmonicClass, ClosedFormPeriodsIgnoreExactParts) {
  const Surface s = genus2();
  const HomologyBasis basis = tree_cotree_basis(s);
  const HarmonicBasis h = harmonic_basis(s, basis);
  const Eigen::VectorXd x = random_vector(4, 7);
  const Eigen::VectorXd form = h.forms * x + exterior_derivative0(s) * random_vector(s.num_vertices(), 8);
  EXPECT_LT((periods_of_closed_form(s, basis, form) - x).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(HarmonicClass, NonClosedFormIsRefusedWithItsDefect) {
  const Surface s = genus2();
  const HomologyBasis basis = tree_cotree_basis(s);
  Eigen::VectorXd form = harmonic_basis(s, basis).forms.col(0);
  form[17] += 0.5;
  expect_input_error([&] { periods_of_closed_form(s, basis, form); }, "not closed: max_f |d1 α| / max_e |α| = ");
  expect_input_error([&] { periods_of_closed_form(s, basis, Eigen::VectorXd::Zero(5)); }, "5 values");
  form = Eigen::VectorXd::Zero(s.num_edges());
  form[3] = std::numeric_limits<double>::infinity();
  expect_input_error([&] { periods_of_closed_form(s, basis, form); }, "edge 3 has a non-finite");
}

// Crouzeix–Raviart function (values at edge midpoints): ∇ψ_f = −2 Σ_k m_k ∇λ_k, m_k on the edge opposite k.
MatrixX3d rotated_cr_gradient(const Surface& s, const Eigen::VectorXd& midpoint_values) {
  MatrixX3d out(s.num_faces(), 3);
  for (Index f = 0; f < s.num_faces(); ++f) {
    const Eigen::Vector3d n = s.face_normal(f);
    Eigen::Vector3d g = Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k) {
      const Index opposite_edge = s.edge(3 * f + (k + 1) % 3);  // halfedge from F(f,k+1) to F(f,k+2)
      const Eigen::Vector3d grad =
          n.cross(s.position(s.F()(f, (k + 2) % 3)) - s.position(s.F()(f, (k + 1) % 3))) / (2 * s.face_area(f));
      g += -2 * midpoint_values[opposite_edge] * grad;
    }
    out.row(f) = n.cross(g).transpose();
  }
  return out;
}

TEST(HarmonicClass, FaceFieldProjectionIgnoresGradientsAndRotatedGradients) {
  const Surface s = genus2();
  const HomologyBasis basis = tree_cotree_basis(s);
  const HarmonicBasis h = harmonic_basis(s, basis);
  const Eigen::VectorXd x = random_vector(4, 11);
  MatrixX3d field = face_vectors_of_form(s, h.forms * x);
  EXPECT_LT((harmonic_coefficients_of_face_vectors(s, h, field) - x).cwiseAbs().maxCoeff(), 1e-8);
  // Neither a PL gradient (exact) nor a rotated Crouzeix–Raviart gradient (co-exact) moves the class.
  field += face_vectors_of_form(s, exterior_derivative0(s) * random_vector(s.num_vertices(), 12));
  field += rotated_cr_gradient(s, 0.3 * random_vector(s.num_edges(), 13));
  EXPECT_LT((harmonic_coefficients_of_face_vectors(s, h, field) - x).cwiseAbs().maxCoeff(), 1e-8);
  // Normal components are ignored.
  for (Index f = 0; f < s.num_faces(); ++f) field.row(f) += 5 * s.face_normal(f).transpose();
  EXPECT_LT((harmonic_coefficients_of_face_vectors(s, h, field) - x).cwiseAbs().maxCoeff(), 1e-8);
  field(7, 1) = std::nan("");
  expect_input_error([&] { harmonic_coefficients_of_face_vectors(s, h, field); }, "face 7");
  expect_input_error([&] { harmonic_coefficients_of_face_vectors(s, h, MatrixX3d::Zero(4, 3)); }, "4 rows");
}

TEST(HarmonicTransfer, PeriodsAlongImageLoopsMatch) {
  // The algebra needs only Mᵀ Ω_B M = Ω_A: B onto itself through a transvection (a Dehn twist's action), so
  // that the image loops differ from the basis loops. The reference pairs are in python/tests/test_fields.py.
  const Surface a = genus2();
  const Surface b = generate_surface({2, 2500, SurfaceFamily::PerforatedPlate});
  const HomologyBasis basis_a = tree_cotree_basis(a), basis_b = tree_cotree_basis(b);
  const HarmonicBasis ha = harmonic_basis(a, basis_a), hb = harmonic_basis(b, basis_b);
  const MatrixXi omega_b = basis_b.intersection_form;
  Eigen::VectorXi u(4);
  u << 1, 0, -1, 1;
  const MatrixXi m = transvection(omega_b, u);
  ASSERT_EQ(m.transpose() * omega_b * m, omega_b);
  const Eigen::VectorXd x = random_vector(4, 21);
  const HarmonicField on_a = harmonic_field(b, hb, x);
  const HarmonicField on_b = transfer_harmonic_field(b, hb, m, x);
  for (Index i = 0; i < 4; ++i) {
    const Eigen::VectorXi h_b = m.col(i);
    const Loop loop = shortest_loop_in_class(b, basis_b, h_b);
    EXPECT_NEAR(integrate_along(b, on_b.form, loop)[0], integrate_along(b, on_a.form, basis_b.loops[size_t(i)])[0],
                1e-8);
  }
  // Identity: the input's class comes back, and the vectors are those of the form.
  const HarmonicField same = transfer_harmonic_field(a, ha, MatrixXi::Identity(4, 4), x);
  EXPECT_LT((same.coefficients - x).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((harmonic_coefficients_of_face_vectors(a, ha, same.vectors) - x).cwiseAbs().maxCoeff(), 1e-8);
  expect_input_error([&] { transfer_harmonic_field(b, hb, m, Eigen::VectorXd::Zero(3)); }, "expected 2g = 4");
  expect_input_error([&] { transfer_harmonic_field(b, hb, MatrixXi::Identity(2, 2), x); }, "2 x 2");
  MatrixXi singular = m;
  singular.col(0).setZero();
  EXPECT_THROW(transfer_harmonic_field(b, hb, singular, x), InputError);
}

}  // namespace
}  // namespace homap
