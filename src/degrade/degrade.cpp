// Sampling, outliers and geodesic noise for degrading a map (Fig. 12's protocol).
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>
#include <vector>

#include "homap/degrade.h"
#include "homap/error.h"

namespace homap {
namespace {

// SplitMix64: small, fast, and the same sequence on every platform (std:: distributions are not).
class Random {
 public:
  explicit Random(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  double uniform() { return double(next() >> 11) * 0x1.0p-53; }  // [0, 1)
  /// Uniform in [0, n), without modulo bias.
  size_t below(size_t n) {
    const std::uint64_t limit = ~std::uint64_t(0) - (~std::uint64_t(0) % n);
    std::uint64_t x;
    do x = next();
    while (x >= limit);
    return size_t(x % n);
  }

 private:
  std::uint64_t state_;
};

// The first k entries of a uniformly random permutation of 0..n-1 (partial Fisher–Yates).
std::vector<size_t> choose(size_t n, size_t k, Random& rng) {
  std::vector<size_t> order(n);
  std::iota(order.begin(), order.end(), size_t(0));
  for (size_t i = 0; i < k; ++i) std::swap(order[i], order[i + rng.below(n - i)]);
  order.resize(k);
  return order;
}

// A unit tangent vector of face f at a uniformly random angle.
Eigen::Vector3d random_direction(const Surface& s, Index f, Random& rng) {
  const Eigen::Vector3d n = s.face_normal(f);
  const Eigen::Vector3d e = (s.position(s.F()(f, 1)) - s.position(s.F()(f, 0))).normalized();
  const double angle = 2 * M_PI * rng.uniform();
  return std::cos(angle) * e + std::sin(angle) * n.cross(e);
}

}  // namespace

Correspondences degrade_correspondences(const Surface& a, const Surface& b, const Correspondences& dense,
                                        const DegradeOptions& o) {
  if (dense.on_a.empty() || dense.on_a.size() != dense.on_b.size())
    throw InputError("degrade: the input map has no correspondences");
  for (size_t i = 0; i < dense.on_a.size(); ++i)
    if (dense.on_a[i].face < 0 || dense.on_a[i].face >= a.num_faces() || dense.on_b[i].face < 0 ||
        dense.on_b[i].face >= b.num_faces())
      throw InputError("degrade: correspondence " + std::to_string(i) + " has a face out of range");
  if (o.samples < 1) throw InputError("degrade: samples must be at least 1, got " + std::to_string(o.samples));
  if (o.keep && *o.keep < 1) throw InputError("degrade: keep must be at least 1, got " + std::to_string(*o.keep));
  // A map with fewer correspondences than `samples` caps the draw (and then keep), but keeping more than was
  // asked to be drawn is a contradictory request, not something to round silently.
  if (o.keep && *o.keep > o.samples)
    throw InputError("degrade: keep (" + std::to_string(*o.keep) + ") is more than the samples drawn (" +
                     std::to_string(o.samples) + ")");
  if (!(o.outliers >= 0 && o.outliers <= 1))
    throw InputError("degrade: outliers must be a fraction in [0, 1], got " + std::to_string(o.outliers));
  if (!(o.noise >= 0 && o.noise <= 10))
    throw InputError("degrade: noise must be in [0, 10] bounding-box diagonals, got " + std::to_string(o.noise));
  Random rng(o.seed);
  const size_t drawn = std::min(dense.on_a.size(), size_t(o.samples));
  std::vector<size_t> pick = choose(dense.on_a.size(), drawn, rng);
  if (o.keep && size_t(*o.keep) < pick.size()) {
    std::vector<size_t> kept;
    for (size_t i : choose(pick.size(), size_t(*o.keep), rng)) kept.push_back(pick[i]);
    pick = std::move(kept);
  }
  Correspondences out;
  for (size_t i : pick) {
    out.on_a.push_back(dense.on_a[i]);
    out.on_b.push_back(dense.on_b[i]);
  }
  const size_t wrong = size_t(std::llround(o.outliers * double(pick.size())));
  if (wrong >= 2) {  // a single image cannot be permuted
    // Sattolo's algorithm: a uniformly random cyclic permutation of the chosen images, so none stays put.
    std::vector<size_t> who = choose(pick.size(), wrong, rng);
    std::vector<SurfacePoint> images;
    for (size_t i : who) images.push_back(out.on_b[i]);
    for (size_t i = wrong - 1; i > 0; --i) std::swap(images[i], images[rng.below(i)]);
    for (size_t k = 0; k < wrong; ++k) out.on_b[who[k]] = images[k];
  }
  if (o.noise > 0) {
    const double length = o.noise * b.bounding_box_diagonal();
    for (SurfacePoint& p : out.on_b) p = trace_geodesic(b, p, random_direction(b, p.face, rng), length).end;
  }
  return out;
}

}  // namespace homap
