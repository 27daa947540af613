// The least-squares transport of point correspondences (Sec. 5.5), the harmonic fill of operator maps, and
// transport_forms.
#include "maps/transport.h"
#include "maps/weighted_fit.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "homap/error.h"
#include "homap/harmonic.h"
#include "homap/limits.h"

namespace homap {
namespace maps_detail {

SparseMatrix smoothness_term(const Surface& b, double weight) {
  if (!(weight > 0) || !(weight <= limits::kMaxSmoothness))
    throw InputError("smoothness weight must be in (0, 1e6], got " + std::to_string(weight));
  const SparseMatrix L = cotan_laplacian(b);
  const Eigen::VectorXd m = lumped_mass(b);
  // M̃ = M / mean(M): B in units where the average vertex area is 1, so w neither depends on the mesh's units
  // nor on its resolution relative to the per-sample fitting terms.
  const double mean = m.mean();
  // A vertex whose faces all have zero area would make M⁻¹ infinite; give it a tiny share instead.
  const double floor = 1e-12 * mean;
  Eigen::VectorXd inverse_mass(m.size());
  for (Index v = 0; v < Index(m.size()); ++v) inverse_mass[v] = weight * mean / std::max(m[v], floor);
  return SparseMatrix(L * inverse_mass.asDiagonal() * L);
}

Eigen::MatrixXcd solve_complex(const PositiveDefiniteSolver& K, const Eigen::MatrixXcd& rhs) {
  const Index k = Index(rhs.cols());
  Eigen::MatrixXd parts(rhs.rows(), 2 * k);
  parts << rhs.real(), rhs.imag();
  const Eigen::MatrixXd x = K.solve(parts);
  Eigen::MatrixXcd z(rhs.rows(), k);
  z.real() = x.leftCols(k);
  z.imag() = x.rightCols(k);
  return z;
}

std::vector<char> near_zero_rows(const Eigen::MatrixXcd& z, double eps) {
  std::vector<char> bad(size_t(z.rows()), 0);
  for (Index v = 0; v < Index(z.rows()); ++v)
    for (Index j = 0; j < Index(z.cols()); ++j)
      if (!(std::abs(z(v, j)) >= eps)) bad[size_t(v)] = 1;  // also catches NaN
  return bad;
}

Index zero_near_zero(Eigen::MatrixXcd& z, double eps) {
  Index rows = 0;
  for (Index v = 0; v < Index(z.rows()); ++v) {
    bool small = false;
    for (Index j = 0; j < Index(z.cols()); ++j)
      if (std::abs(z(v, j)) < eps) {
        z(v, j) = 0;
        small = true;
      }
    rows += small;
  }
  return rows;
}

Index normalize_to_unit(Eigen::MatrixXcd& z, double eps) {
  const Index rows = zero_near_zero(z, eps);
  for (Index i = 0; i < z.size(); ++i)
    if (z.data()[i] != 0.0) z.data()[i] /= std::abs(z.data()[i]);
  return rows;
}

void fill_harmonically(const SparseMatrix& smoothness, Eigen::MatrixXcd& z, const std::vector<char>& bad,
                       const TransportOptions& options, TransportStats& stats) {
  const Index n = Index(z.rows());
  Index good = 0;
  for (char x : bad) good += !x;
  stats.filled = n - good;
  if (good == n) {
    stats.near_zero = normalize_to_unit(z, options.near_zero_modulus);
    return;
  }
  if (good == 0)
    throw InputError("input map (" + stats.kind + ") leaves every vertex of B empty or near zero");
  SparseMatrix K = smoothness;
  Eigen::MatrixXcd rhs = Eigen::MatrixXcd::Zero(n, z.cols());
  for (Index v = 0; v < n; ++v)
    if (!bad[size_t(v)]) {
      K.coeffRef(v, v) += 1.0;
      rhs.row(v) = z.row(v);
    }
  const PositiveDefiniteSolver solver(K);
  const Eigen::MatrixXcd fit = solve_complex(solver, rhs);
  for (Index v = 0; v < n; ++v)
    if (bad[size_t(v)]) z.row(v) = fit.row(v);
  stats.near_zero = normalize_to_unit(z, options.near_zero_modulus);
}

void check_fields(Index vertices_of_a, const Eigen::MatrixXcd& fields_on_a, const std::string& kind) {
  if (fields_on_a.rows() != vertices_of_a)
    throw InputError(kind + " map: fields have " + std::to_string(fields_on_a.rows()) + " rows, but A has " +
                     std::to_string(vertices_of_a) + " vertices");
}

}  // namespace maps_detail

namespace {
using namespace maps_detail;

// Barycentric evaluation matrix (|points| x |V|).
SparseMatrix evaluation_matrix(const Surface& s, const std::vector<SurfacePoint>& points, const char* side) {
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(3 * points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    const SurfacePoint& p = points[i];
    if (p.face < 0 || p.face >= s.num_faces())
      throw InputError(std::string("correspondence ") + std::to_string(i) + ": face " + std::to_string(p.face) +
                       " of " + side + " is out of range");
    if (!std::isfinite(p.u) || !std::isfinite(p.v))
      throw InputError(std::string("correspondence ") + std::to_string(i) + ": non-finite coordinates on " +
                       side);
    const double w[3] = {1 - p.u - p.v, p.u, p.v};
    for (int k = 0; k < 3; ++k)
      if (w[k] != 0) triplets.emplace_back(Index(i), s.F()(p.face, k), w[k]);
  }
  SparseMatrix P(Index(points.size()), s.num_vertices());
  P.setFromTriplets(triplets.begin(), triplets.end());
  return P;
}

class CorrespondenceMap final : public InputMap {
 public:
  CorrespondenceMap(const Surface& a, const Surface& b, const Correspondences& pairs, std::string kind,
                    Index clamped, const TransportOptions& options)
      : n_a_(a.num_vertices()), options_(options), pairs_(pairs) {
    stats_.kind = std::move(kind);
    stats_.samples = Index(pairs.on_a.size());
    stats_.clamped = clamped;
    if (pairs.on_a.empty()) throw InputError(stats_.kind + " map: no correspondences");
    if (pairs.on_a.size() != pairs.on_b.size())
      throw InputError(stats_.kind + " map: " + std::to_string(pairs.on_a.size()) + " points on A but " +
                       std::to_string(pairs.on_b.size()) + " on B");
    if (!options.automatic_smoothness &&
        !(options.smoothness_weight > 0 && options.smoothness_weight <= limits::kMaxSmoothness))
      throw InputError("smoothness weight must be in (0, 1e6], got " + std::to_string(options.smoothness_weight));
    P_a_ = evaluation_matrix(a, pairs.on_a, "A");
    weights_ = Eigen::VectorXd::Ones(Index(pairs.on_a.size()));
    if (options.consensus_weights) {
      const ConsensusWeights c = consensus_weights(a, b, pairs);
      weights_ = Eigen::Map<const Eigen::VectorXd>(c.weights.data(), Index(c.weights.size()));
      stats_.inlier_share = c.inlier_share;
    }
    fits_ = std::make_unique<WeightedFit>(
        evaluation_matrix(b, pairs.on_b, "B"), smoothness_term(b, 1.0),
        /*many_systems=*/options.automatic_smoothness);
    stats_.smoothness = options.smoothness_weight;
    chosen_smoothness_ = options.smoothness_weight;
  }

  Eigen::MatrixXcd transport(const Eigen::MatrixXcd& fields_on_a, TransportStats& stats) const override {
    check_fields(n_a_, fields_on_a, stats_.kind);
    stats = stats_;
    const Eigen::MatrixXcd data = P_a_ * fields_on_a;
    if (options_.automatic_smoothness) {
      SmoothnessChoice choice = cross_validated_smoothness(*fits_, weights_, data);
      stats.smoothness = choice.weight;
      folds_ = {fields_on_a, std::move(choice.fold_fits)};
    }
    chosen_smoothness_ = stats.smoothness;
    Eigen::MatrixXcd z = fits_->fit(weights_, stats.smoothness, data);
    stats.near_zero = zero_near_zero(z, options_.near_zero_modulus);
    return z;
  }

  const Correspondences* correspondences() const override { return &pairs_; }
  std::string kind() const override { return stats_.kind; }

  std::vector<Eigen::MatrixXcd> resampled_transports(const Eigen::MatrixXcd& fields_on_a) const override {
    check_fields(n_a_, fields_on_a, stats_.kind);
    if (folds_.fields.size() != fields_on_a.size() || folds_.fields != fields_on_a) {
      const Eigen::MatrixXcd data = P_a_ * fields_on_a;
      folds_ = {fields_on_a, {}};
      for (const Eigen::VectorXd& c : fold_weights(weights_))
        folds_.fits.push_back(fits_->refit(c, weights_, chosen_smoothness_, data));
    }
    std::vector<Eigen::MatrixXcd> out = folds_.fits;
    for (Eigen::MatrixXcd& z : out) zero_near_zero(z, options_.near_zero_modulus);
    return out;
  }

 private:
  Index n_a_;
  TransportOptions options_;
  Correspondences pairs_;
  TransportStats stats_;
  SparseMatrix P_a_;
  Eigen::VectorXd weights_;  // consensus weights c_i
  std::unique_ptr<WeightedFit> fits_;
  // The fold fits of the last fields transported (cross-validation computes them anyway).
  struct Folds {
    Eigen::MatrixXcd fields;
    std::vector<Eigen::MatrixXcd> fits;
  };
  mutable Folds folds_;
  mutable double chosen_smoothness_ = 0;
};

}  // namespace

std::unique_ptr<InputMap> make_correspondence_map(const Surface& a, const Surface& b, Correspondences pairs,
                                                  std::string kind, Index clamped,
                                                  const TransportOptions& options) {
  return std::make_unique<CorrespondenceMap>(a, b, pairs, std::move(kind), clamped, options);
}

Eigen::MatrixXd transport_forms(const Surface& a, const Surface& b, const Eigen::MatrixXd& forms_on_a,
                                const InputMap& map, TransportStats& stats) {
  if (forms_on_a.rows() != a.num_edges())
    throw InputError("transport_forms: forms have " + std::to_string(forms_on_a.rows()) + " rows, but A has " +
                     std::to_string(a.num_edges()) + " edges");
  const Eigen::MatrixXcd z_a = periodic_potentials(a, forms_on_a);
  return decode_forms(b, map.transport(z_a, stats));
}

}  // namespace homap
