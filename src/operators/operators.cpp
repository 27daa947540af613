#include "homap/operators.h"

#include <dlfcn.h>

#include <Eigen/CholmodSupport>
#include <cstdlib>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "homap/error.h"

namespace homap {
namespace {

// Matrix size from which the solver orders with METIS nested dissection instead of AMD (see the constructor).
constexpr Index kNestedDissectionThreshold = 100000;
// With many numeric factorizations of one pattern, METIS's slower analysis pays off earlier.
constexpr Index kNestedDissectionThresholdReused = 20000;

// Surface guarantees every angle in [1e-5, π − 1e-5] (homap/limits.h), so |cot| <= 1e5 and sine > 0.
double cotangent(const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return a.dot(b) / a.cross(b).norm(); }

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
    w[s.edge(h)] += 0.5 * cotangent(s.position(s.tail(h)) - o, s.position(s.head(h)) - o);
  }
  return w;
}

SparseMatrix cotan_laplacian(const Surface& s) {
  // Assembled straight into compressed column storage (rows sorted per column): on 1M-vertex meshes this is
  // ~20x faster than going through 12M triplets.
  const Index n = s.num_vertices(), ne = s.num_edges();
  const Eigen::VectorXd w = cotan_edge_weights(s);
  SparseMatrix L(n, n);
  L.resizeNonZeros(n + 2 * ne);
  int* outer = L.outerIndexPtr();
  int* inner = L.innerIndexPtr();
  double* value = L.valuePtr();
  std::fill(outer, outer + n + 1, 0);
  for (Index e = 0; e < ne; ++e) ++outer[s.E()(e, 0) + 1], ++outer[s.E()(e, 1) + 1];
  for (Index v = 0; v < n; ++v) outer[v + 1] += outer[v] + 1;  // + 1: the diagonal
  std::vector<int> fill(outer, outer + n);
  for (Index v = 0; v < n; ++v) inner[fill[v]] = v, value[fill[v]++] = 0.0;
  for (Index e = 0; e < ne; ++e) {
    const Index i = s.E()(e, 0), j = s.E()(e, 1);
    value[outer[i]] += w[e];
    value[outer[j]] += w[e];
    inner[fill[i]] = j, value[fill[i]++] = -w[e];
    inner[fill[j]] = i, value[fill[j]++] = -w[e];
  }
  for (Index v = 0; v < n; ++v)  // insertion sort: columns hold degree + 1 entries
    for (int k = outer[v] + 1; k < outer[v + 1]; ++k)
      for (int m = k; m > outer[v] && inner[m - 1] > inner[m]; --m) {
        std::swap(inner[m - 1], inner[m]);
        std::swap(value[m - 1], value[m]);
      }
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

namespace {
// Multithreaded OpenBLAS gains nothing on the small dense blocks of surface Laplacians (komainu_b_31k harmonic
// basis on an idle 2-core machine: 0.25 s with 1 thread, 0.24 s with 2) and loses badly when the cores are
// busy (load 7: 0.9 s vs 3.6 s, threads spin). OpenBLAS reads OPENBLAS_NUM_THREADS before main, so set it
// through its API, looked up at run time so that any BLAS works. The user's explicit OPENBLAS_NUM_THREADS wins.
void use_single_threaded_blas() {
  static const bool done = [] {
    if (std::getenv("OPENBLAS_NUM_THREADS") != nullptr) return true;
    using SetThreads = void (*)(int);
    if (auto set = reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"))) set(1);
    return true;
  }();
  (void)done;
}
}  // namespace

struct PositiveDefiniteSolver::Impl {
  Eigen::CholmodSupernodalLLT<SparseMatrix, Eigen::Lower> llt;
  Index n = 0;
};

PositiveDefiniteSolver::PositiveDefiniteSolver(const SparseMatrix& A, Reuse reuse) : impl_(std::make_unique<Impl>()) {
  const bool many = reuse == Reuse::Many;
  use_single_threaded_blas();
  if (A.rows() != A.cols())
    throw NumericalError("PositiveDefiniteSolver: matrix is " + std::to_string(A.rows()) + " x " +
                         std::to_string(A.cols()) + ", not square");
  impl_->n = Index(A.rows());
  if (impl_->n == 0) return;
  cholmod_common& common = impl_->llt.cholmod();
  common.print = 0;  // failures surface as NumericalError, not as CHOLMOD's stderr warnings
  // One fill-reducing ordering instead of CHOLMOD's default "AMD, then METIS if AMD looks poor": AMD is by far the
  // cheapest to compute and good enough for small meshes; on large meshes nested dissection (METIS) gives 2-3x
  // less fill and flops, which outweighs its slower analysis.
  common.nmethods = 1;
  const Index nested_dissection_from = many ? kNestedDissectionThresholdReused : kNestedDissectionThreshold;
  common.method[0].ordering = impl_->n < nested_dissection_from ? CHOLMOD_AMD : CHOLMOD_METIS;
  common.postorder = 1;
  if (many) {
    // Larger relaxed supernodes than CHOLMOD's defaults (nrelax 4/16/48, zrelax 0.8/0.1/0.05): more explicit zeros
    // in the factor, but larger dense blocks for BLAS-3; faster on the point-map fits' bi-Laplacian systems
    // (measured in docs/transport.md, "Cost").
    common.nrelax[0] = 32;
    common.nrelax[1] = 96;
    common.nrelax[2] = 192;
    common.zrelax[0] = 0.9;
    common.zrelax[1] = 0.4;
    common.zrelax[2] = 0.2;
  }
  impl_->llt.analyzePattern(A);  // reads the lower triangle only
  if (common.status < CHOLMOD_OK && common.method[0].ordering != CHOLMOD_AMD) {  // e.g. CHOLMOD built without METIS
    common.method[0].ordering = CHOLMOD_AMD;
    impl_->llt.analyzePattern(A);
  }
  if (common.status < CHOLMOD_OK)
    throw NumericalError("PositiveDefiniteSolver: CHOLMOD analysis failed (status " + std::to_string(common.status) +
                         (common.status == CHOLMOD_OUT_OF_MEMORY ? ", out of memory" : "") + ")");
  refactorize(A);
}

void PositiveDefiniteSolver::refactorize(const SparseMatrix& A) {
  if (A.rows() != impl_->n || A.cols() != impl_->n)
    throw NumericalError("PositiveDefiniteSolver::refactorize: matrix is " + std::to_string(A.rows()) + " x " +
                         std::to_string(A.cols()) + ", expected " + std::to_string(impl_->n) + " x " +
                         std::to_string(impl_->n));
  if (impl_->n == 0) return;
  for (Index k = 0; k < A.nonZeros(); ++k)
    if (!std::isfinite(A.valuePtr()[k])) throw NumericalError("PositiveDefiniteSolver: matrix has non-finite entries");
  cholmod_common& common = impl_->llt.cholmod();
  impl_->llt.factorize(A);
  if (common.status < CHOLMOD_OK)
    throw NumericalError("PositiveDefiniteSolver: CHOLMOD factorization failed (status " +
                         std::to_string(common.status) +
                         (common.status == CHOLMOD_OUT_OF_MEMORY ? ", out of memory" : "") + ")");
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
