#include "homap/operators.h"

#include <Eigen/CholmodSupport>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "homap/error.h"

namespace homap {
namespace {

// |cot| ≤ 1e5 keeps weights finite on (near-)degenerate triangles; a regular triangle's cotangents are O(1),
// so the bound only bites on angles below ~1e-5 rad.
constexpr double kMaxCotangent = 1e5;

double clamped_cotangent(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const double sine = a.cross(b).norm(), cosine = a.dot(b);
  if (!(sine > 0)) return cosine >= 0 ? kMaxCotangent : -kMaxCotangent;
  return std::clamp(cosine / sine, -kMaxCotangent, kMaxCotangent);
}

}  // namespace

SparseMatrix exterior_derivative0(const Surface& s) {
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(2 * size_t(s.num_edges()));
  for (Index e = 0; e < s.num_edges(); ++e) {
    triplets.emplace_back(e, s.E()(e, 0), -1.0);
    triplets.emplace_back(e, s.E()(e, 1), 1.0);
  }
  SparseMatrix d0(s.num_edges(), s.num_vertices());
  d0.setFromTriplets(triplets.begin(), triplets.end());
  return d0;
}

SparseMatrix exterior_derivative1(const Surface& s) {
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(size_t(s.num_halfedges()));
  for (Index h = 0; h < s.num_halfedges(); ++h) triplets.emplace_back(Surface::face(h), s.edge(h), double(s.sign(h)));
  SparseMatrix d1(s.num_faces(), s.num_edges());
  d1.setFromTriplets(triplets.begin(), triplets.end());
  return d1;
}

Eigen::VectorXd cotan_edge_weights(const Surface& s) {
  Eigen::VectorXd w = Eigen::VectorXd::Zero(s.num_edges());
  for (Index h = 0; h < s.num_halfedges(); ++h) {
    // h = 3f+k spans corners k, k+1 of face f; its opposite corner k+2 is head(next(h)).
    const Eigen::Vector3d o = s.position(s.head(Surface::next(h)));
    w[s.edge(h)] += 0.5 * clamped_cotangent(s.position(s.tail(h)) - o, s.position(s.head(h)) - o);
  }
  return w;
}

SparseMatrix cotan_laplacian(const Surface& s) {
  const Eigen::VectorXd w = cotan_edge_weights(s);
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(4 * size_t(s.num_edges()));
  for (Index e = 0; e < s.num_edges(); ++e) {
    const Index i = s.E()(e, 0), j = s.E()(e, 1);
    triplets.emplace_back(i, i, w[e]);
    triplets.emplace_back(j, j, w[e]);
    triplets.emplace_back(i, j, -w[e]);
    triplets.emplace_back(j, i, -w[e]);
  }
  SparseMatrix L(s.num_vertices(), s.num_vertices());
  L.setFromTriplets(triplets.begin(), triplets.end());
  return L;
}

Eigen::VectorXd lumped_mass(const Surface& s) {
  Eigen::VectorXd m = Eigen::VectorXd::Zero(s.num_vertices());
  for (Index f = 0; f < s.num_faces(); ++f) {
    const double third = s.face_area(f) / 3.0;
    for (int k = 0; k < 3; ++k) m[s.F()(f, k)] += third;
  }
  return m;
}

struct PositiveDefiniteSolver::Impl {
  Eigen::CholmodSupernodalLLT<SparseMatrix, Eigen::Lower> llt;
  Index n = 0;
};

PositiveDefiniteSolver::PositiveDefiniteSolver(const SparseMatrix& A) : impl_(std::make_unique<Impl>()) {
  if (A.rows() != A.cols())
    throw NumericalError("PositiveDefiniteSolver: matrix is " + std::to_string(A.rows()) + " x " +
                         std::to_string(A.cols()) + ", not square");
  impl_->n = Index(A.rows());
  if (impl_->n == 0) return;
  for (Index k = 0; k < A.nonZeros(); ++k)
    if (!std::isfinite(A.valuePtr()[k])) throw NumericalError("PositiveDefiniteSolver: matrix has non-finite entries");
  impl_->llt.cholmod().print = 0;  // failures surface as NumericalError, not as CHOLMOD's stderr warnings
  impl_->llt.compute(A);           // reads the lower triangle only
  if (impl_->llt.info() != Eigen::Success)
    throw NumericalError("PositiveDefiniteSolver: CHOLMOD factorization failed (matrix of size " +
                         std::to_string(impl_->n) + " is not positive definite)");
}

PositiveDefiniteSolver::~PositiveDefiniteSolver() = default;

Eigen::MatrixXd PositiveDefiniteSolver::solve(const Eigen::MatrixXd& rhs) const {
  if (rhs.rows() != impl_->n)
    throw NumericalError("PositiveDefiniteSolver::solve: right-hand side has " + std::to_string(rhs.rows()) +
                         " rows, expected " + std::to_string(impl_->n));
  if (impl_->n == 0 || rhs.cols() == 0) return Eigen::MatrixXd::Zero(rhs.rows(), rhs.cols());
  Eigen::MatrixXd x = impl_->llt.solve(rhs);
  if (impl_->llt.info() != Eigen::Success || !x.allFinite())
    throw NumericalError("PositiveDefiniteSolver::solve: CHOLMOD solve failed");
  return x;
}

Index PositiveDefiniteSolver::size() const { return impl_->n; }

}  // namespace homap
