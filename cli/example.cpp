// homap example --out DIR: the bundled example. Two different-looking genus-2 surfaces and a map between them
// that twists one handle: A is a generated chain of two rings; B is an independently generated (remeshed) copy
// bent and bulged by a smooth deformation; the map sends each vertex of A through a Dehn twist about the
// first ring's tube, then the deformation, then the closest point of B.
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <iostream>

#include "command.h"
#include "homap/error.h"
#include "homap/generate.h"
#include "homap/io.h"
#include "homap/maps.h"

namespace homap::cli {
namespace {

struct ExampleArgs {
  std::string out = "example";
  Index vertices_a = 6000, vertices_b = 9000;
  int twists = 1;
};

// Coordinates in the principal frame of A: axis 0 along the chain, axis 2 across its thickness.
struct Frame {
  Eigen::Vector3d center;
  Eigen::Matrix3d axes;  // columns
  Eigen::Vector3d to_local(const Eigen::Vector3d& p) const { return axes.transpose() * (p - center); }
  Eigen::Vector3d to_world(const Eigen::Vector3d& q) const { return center + axes * q; }
};

Frame principal_frame(const MatrixX3d& V) {
  Frame f;
  f.center = V.colwise().mean().transpose();
  const MatrixX3d X = V.rowwise() - f.center.transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(X.transpose() * X);
  f.axes.col(0) = eig.eigenvectors().col(2);
  f.axes.col(1) = eig.eigenvectors().col(1);
  f.axes.col(2) = f.axes.col(0).cross(f.axes.col(1));
  return f;
}

// A Dehn twist about the tube at the chain's first end: in the slab |y| < w around the cross-section y = 0,
// x < x_hole, points turn about the tube's core (axis along y) by 2π·twists·s((y + w) / 2w). The tube is not
// round, so the radius is rescaled by the cross-section's radius profile ρ(angle) to stay on the surface.
struct TubeTwist {
  static constexpr int kBins = 72;
  double x_hole = 0, cx = 0, cz = 0, w = 0;
  int twists = 1;
  std::vector<double> radius;  // ρ per angle bin
  double profile(double angle) const {
    const double t = (angle + M_PI) / (2 * M_PI) * kBins - 0.5;
    const int i0 = int(std::floor(t));
    const double f = t - i0;
    return (1 - f) * radius[(i0 % kBins + kBins) % kBins] + f * radius[((i0 + 1) % kBins + kBins) % kBins];
  }
  Eigen::Vector3d operator()(const Eigen::Vector3d& q) const {
    if (q.x() >= x_hole || std::abs(q.y()) >= w) return q;
    const double t = (q.y() + w) / (2 * w), s = t * t * t * (t * (6 * t - 15) + 10);  // smootherstep
    const double dx = q.x() - cx, dz = q.z() - cz, angle = std::atan2(dz, dx);
    const double turned = angle + 2 * M_PI * twists * s;
    const double rho = std::hypot(dx, dz) * profile(std::remainder(turned, 2 * M_PI)) / profile(angle);
    return {cx + rho * std::cos(turned), q.y(), cz + rho * std::sin(turned)};
  }
};

TubeTwist find_tube(const std::vector<Eigen::Vector3d>& local, int twists) {
  double ymin = 1e300, ymax = -1e300;
  for (const auto& q : local) ymin = std::min(ymin, q.y()), ymax = std::max(ymax, q.y());
  const double eps = 0.02 * (ymax - ymin);
  std::vector<Eigen::Vector3d> slab;
  for (const auto& q : local)
    if (std::abs(q.y()) < eps) slab.push_back(q);
  std::sort(slab.begin(), slab.end(), [](const auto& p, const auto& q) { return p.x() < q.x(); });
  if (slab.size() < 8) throw NumericalError("example: could not find the first tube's cross-section");
  // The first hole is the first large gap in x along the cross-section y = 0.
  size_t gap = 0;
  double widest = 0;
  for (size_t i = 1; i < slab.size() / 2; ++i)
    if (slab[i].x() - slab[i - 1].x() > widest) widest = slab[i].x() - slab[i - 1].x(), gap = i;
  TubeTwist twist;
  twist.twists = twists;
  twist.x_hole = 0.5 * (slab[gap - 1].x() + slab[gap].x());
  for (size_t i = 0; i < gap; ++i) twist.cx += slab[i].x() / gap, twist.cz += slab[i].z() / gap;
  twist.w = 1.2 * (twist.x_hole - slab.front().x());
  // Radius profile of the tube's cross-section, from A's vertices near it (mean per angle bin).
  std::vector<double> sum(TubeTwist::kBins, 0), count(TubeTwist::kBins, 0);
  for (const auto& q : local)
    if (q.x() < twist.x_hole && std::abs(q.y()) < 0.25 * twist.w) {
      const double dx = q.x() - twist.cx, dz = q.z() - twist.cz;
      const int bin = std::min(TubeTwist::kBins - 1, int((std::atan2(dz, dx) + M_PI) / (2 * M_PI) * TubeTwist::kBins));
      sum[bin] += std::hypot(dx, dz), count[bin] += 1;
    }
  twist.radius.resize(TubeTwist::kBins);
  for (int i = 0; i < TubeTwist::kBins; ++i) {
    int j = 0;  // nearest non-empty bin
    while (count[(i + j) % TubeTwist::kBins] == 0 && count[(i - j + TubeTwist::kBins) % TubeTwist::kBins] == 0) ++j;
    const int k = count[(i + j) % TubeTwist::kBins] > 0 ? (i + j) % TubeTwist::kBins : (i - j + TubeTwist::kBins) % TubeTwist::kBins;
    twist.radius[i] = sum[k] / count[k];
  }
  return twist;
}

// Smooth deformation that makes B look different: bends the chain upwards and makes it bulge in the middle.
Eigen::Vector3d deform(const Eigen::Vector3d& q, double length) {
  const double u = q.x() / length;
  return {q.x() * (1 + 0.1 * u * u), q.y() * (1 + 0.35 * std::cos(M_PI * u)), q.z() + 0.45 * length * u * u};
}

int run_example(const ExampleArgs& o) {
  std::error_code error;
  std::filesystem::create_directories(o.out, error);
  if (error || !std::filesystem::is_directory(o.out))
    throw InputError("--out " + o.out + ": cannot create the folder (" +
                     (error ? error.message() : std::string("a file of that name exists")) + ")");
  const std::string pa = o.out + "/A.obj", pb = o.out + "/B.obj", pm = o.out + "/twist.vtpm";
  for (const std::string& path : {pa, pb, pm}) check_output_path(path);
  const Surface a = generate_surface({2, o.vertices_a, SurfaceFamily::RingChain});
  const Surface b0 = generate_surface({2, o.vertices_b, SurfaceFamily::RingChain});
  const Frame frame = principal_frame(a.V());
  std::vector<Eigen::Vector3d> local_a(a.num_vertices());
  for (Index v = 0; v < a.num_vertices(); ++v) local_a[v] = frame.to_local(a.position(v));
  double length = 0;
  for (const auto& q : local_a) length = std::max(length, std::abs(q.x()));
  MatrixX3d VB(b0.num_vertices(), 3);
  for (Index v = 0; v < b0.num_vertices(); ++v)
    VB.row(v) = frame.to_world(deform(frame.to_local(b0.position(v)), length)).transpose();
  const Surface b(VB, b0.F(), "B");

  const TubeTwist twist = find_tube(local_a, o.twists);
  MatrixX3d targets(a.num_vertices(), 3);
  for (Index v = 0; v < a.num_vertices(); ++v)
    targets.row(v) = frame.to_world(deform(twist(local_a[v]), length)).transpose();
  const std::vector<SurfacePoint> image = closest_points(b, targets);

  OutputBatch outputs;  // all three files or none
  write_mesh(pa, a.V(), a.F());
  write_mesh(pb, b.V(), b.F());
  write_vtpm(pm, b, image);
  outputs.commit();
  std::cout << fmt::format("A: {} ({} vertices, genus {})\nB: {} ({} vertices, genus {})\nmap: {} ({}-fold Dehn "
                           "twist about one handle, then closest-point projection)\n",
                           pa, a.num_vertices(), a.genus(), pb, b.num_vertices(), b.genus(), pm, o.twists);
  return 0;
}

const Registration example_registration{Command{
    "example", "Write the bundled example: two genus-2 surfaces A, B and a handle-twisting map A -> B (.vtpm)",
    [](CLI::App& sub) -> std::function<int()> {
      auto o = std::make_shared<ExampleArgs>();
      sub.add_option("--out", o->out, "output folder (default: example)");
      sub.add_option("--vertices-a", o->vertices_a, "approximate vertex count of A")->check(CLI::Range(500, 2000000));
      sub.add_option("--vertices-b", o->vertices_b, "approximate vertex count of B")->check(CLI::Range(500, 2000000));
      // Two or more turns in the slab fold the projected map (measured: a 2-fold twist reads as 1), so the
      // example offers only what it can build faithfully.
      sub.add_option("--twists", o->twists, "Dehn twists about the handle: -1, 0 or 1 (default 1)")
          ->check(CLI::Range(-1, 1));
      return [o] { return run_example(*o); };
    }}};

}  // namespace
}  // namespace homap::cli
