// Extrinsic projection (Fig. 7): optional rigid alignment (Umeyama) and exact closest points on B's triangles
// through Embree's BVH point queries. Embree stays inside this file.
#include <embree3/rtcore.h>

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>
#include <exception>
#include <mutex>
#include <thread>
#include <tuple>

#include "homap/error.h"
#include "homap/maps.h"

namespace homap {
namespace {

struct ClosestPoint {
  double distance2 = std::numeric_limits<double>::infinity();
  double u = 0, v = 0;  // barycentric coordinates of corners 1 and 2
};

// Closest point of p on triangle (a, b, c) by Voronoi regions (Ericson, Real-Time Collision Detection §5.1.5),
// with guards for degenerate triangles.
ClosestPoint closest_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                 const Eigen::Vector3d& c) {
  auto at = [&](double u, double v) {
    ClosestPoint r;
    r.u = u, r.v = v;
    r.distance2 = (a + u * (b - a) + v * (c - a) - p).squaredNorm();
    return r;
  };
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return at(0, 0);
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return at(1, 0);
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0 && d1 - d3 > 0) return at(d1 / (d1 - d3), 0);
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return at(0, 1);
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0 && d2 - d6 > 0) return at(0, d2 / (d2 - d6));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0 && (d4 - d3) + (d5 - d6) > 0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return at(1 - w, w);
  }
  const double sum = va + vb + vc;
  if (sum > 0) return at(vb / sum, vc / sum);
  // Degenerate (zero-area) triangle: the best of its three edges.
  ClosestPoint best = at(0, 0);
  auto on_segment = [&](const Eigen::Vector3d& s, const Eigen::Vector3d& e, double us, double vs, double ue,
                        double ve) {
    const double len2 = (e - s).squaredNorm();
    const double t = len2 > 0 ? std::clamp((p - s).dot(e - s) / len2, 0.0, 1.0) : 0.0;
    const ClosestPoint r = at(us + t * (ue - us), vs + t * (ve - vs));
    if (r.distance2 < best.distance2) best = r;
  };
  on_segment(a, b, 0, 0, 1, 0);
  on_segment(b, c, 1, 0, 0, 1);
  on_segment(c, a, 0, 1, 0, 0);
  return best;
}

struct Query {
  const Surface* surface;
  Eigen::Vector3d point;
  double slack;  // covers float rounding of the query point and of Embree's boxes
  ClosestPoint best;
  Index face = -1;
};

float radius_for(const Query& q) {
  return float(std::sqrt(q.best.distance2) + q.slack);
}

bool closest_point_callback(RTCPointQueryFunctionArguments* args) {
  Query& q = *static_cast<Query*>(args->userPtr);
  const Index f = Index(args->primID);
  const auto F = q.surface->F().row(f);
  const ClosestPoint r =
      closest_on_triangle(q.point, q.surface->position(F[0]), q.surface->position(F[1]), q.surface->position(F[2]));
  if (r.distance2 < q.best.distance2) {
    q.best = r;
    q.face = f;
    args->query->radius = radius_for(q);
    return true;
  }
  return false;
}

class Bvh {
 public:
  explicit Bvh(const Surface& s) {
    device_ = rtcNewDevice(nullptr);
    if (!device_) throw NumericalError("Embree: cannot create a device");
    scene_ = rtcNewScene(device_);
    RTCGeometry geometry = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                                 3 * sizeof(float), size_t(s.num_vertices())));
    auto* triangles = static_cast<unsigned*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                                     3 * sizeof(unsigned), size_t(s.num_faces())));
    if (!vertices || !triangles) {
      rtcReleaseGeometry(geometry);
      release();
      throw NumericalError("Embree: cannot allocate buffers");
    }
    for (Index v = 0; v < s.num_vertices(); ++v)
      for (int k = 0; k < 3; ++k) vertices[3 * v + k] = float(s.V()(v, k));
    for (Index f = 0; f < s.num_faces(); ++f)
      for (int k = 0; k < 3; ++k) triangles[3 * f + k] = unsigned(s.F()(f, k));
    rtcCommitGeometry(geometry);
    rtcAttachGeometry(scene_, geometry);
    rtcReleaseGeometry(geometry);
    rtcCommitScene(scene_);
    if (rtcGetDeviceError(device_) != RTC_ERROR_NONE) {
      release();
      throw NumericalError("Embree: building the BVH failed");
    }
  }
  ~Bvh() { release(); }
  Bvh(const Bvh&) = delete;
  Bvh& operator=(const Bvh&) = delete;

  void query(Query& q) const {
    RTCPointQuery pq;
    pq.x = float(q.point.x()), pq.y = float(q.point.y()), pq.z = float(q.point.z());
    pq.time = 0;
    pq.radius = q.face >= 0 ? radius_for(q) : std::numeric_limits<float>::infinity();
    RTCPointQueryContext context;
    rtcInitPointQueryContext(&context);
    rtcPointQuery(scene_, &pq, &context, closest_point_callback, &q);
  }

 private:
  void release() {
    if (scene_) rtcReleaseScene(scene_);
    if (device_) rtcReleaseDevice(device_);
    scene_ = nullptr, device_ = nullptr;
  }
  RTCDevice device_ = nullptr;
  RTCScene scene_ = nullptr;
};

}  // namespace

std::vector<SurfacePoint> closest_points(const Surface& b, const MatrixX3d& points) {
  if (!points.allFinite()) throw InputError("closest_points: query points are not finite");
  const Bvh bvh(b);
  const double extent = std::max(b.V().cwiseAbs().maxCoeff(), points.size() ? points.cwiseAbs().maxCoeff() : 0.0);
  const double slack = 1e-6 * extent + 1e-30;
  const Index n = Index(points.rows());
  std::vector<SurfacePoint> result(static_cast<size_t>(n));
  auto work = [&](Index begin, Index end) {
    Query q{&b, Eigen::Vector3d::Zero(), slack, {}, -1};
    for (Index i = begin; i < end; ++i) {
      q.point = points.row(i).transpose();
      // Seed the radius with the previous answer's triangle (neighbouring vertices are usually close).
      if (q.face >= 0) {
        const auto F = b.F().row(q.face);
        q.best = closest_on_triangle(q.point, b.position(F[0]), b.position(F[1]), b.position(F[2]));
      }
      bvh.query(q);
      if (q.face < 0) throw NumericalError("closest_points: Embree found no triangle");
      result[size_t(i)] = {q.face, q.best.u, q.best.v};
    }
  };
  const Index threads = std::clamp<Index>(Index(std::thread::hardware_concurrency()), 1, std::max<Index>(1, n / 4096));
  std::vector<std::thread> pool;
  std::exception_ptr failure;
  std::mutex failure_mutex;
  for (Index t = 0; t < threads; ++t)
    pool.emplace_back([&, t] {
      try {
        work(n * t / threads, n * (t + 1) / threads);
      } catch (...) {
        std::lock_guard lock(failure_mutex);
        failure = std::current_exception();
      }
    });
  for (auto& thread : pool) thread.join();
  if (failure) std::rethrow_exception(failure);
  return result;
}

RigidTransform rigid_alignment(const Surface& a, const Surface& b, const Correspondences& pairs, bool with_scale) {
  const Index n = Index(pairs.on_a.size());
  if (Index(pairs.on_b.size()) != n)
    throw InputError("rigid alignment: " + std::to_string(n) + " points on A but " +
                     std::to_string(pairs.on_b.size()) + " on B");
  if (n < 3) throw InputError("rigid alignment needs at least 3 point pairs, got " + std::to_string(n));
  Eigen::Matrix3Xd src(3, n), dst(3, n);
  for (Index i = 0; i < n; ++i) {
    for (const auto& [s, p, side] : {std::tuple{&a, &pairs.on_a[size_t(i)], "A"}, std::tuple{&b, &pairs.on_b[size_t(i)], "B"}})
      if (p->face < 0 || p->face >= s->num_faces())
        throw InputError(std::string("rigid alignment: point ") + std::to_string(i) + " has a face out of range on " + side);
    src.col(i) = point_position(a, pairs.on_a[size_t(i)]);
    dst.col(i) = point_position(b, pairs.on_b[size_t(i)]);
  }
  for (const auto& [points, side] : {std::pair{&src, "A"}, std::pair{&dst, "B"}}) {
    const Eigen::Matrix3Xd centered = points->colwise() - points->rowwise().mean();
    // On a dynamic-size copy: JacobiSVD<Matrix3Xd> costs far more compile time (docs/dependencies.md).
    const Eigen::Vector3d sigma = Eigen::JacobiSVD<Eigen::MatrixXd>(centered).singularValues();
    if (!(sigma[1] > 1e-9 * sigma[0]))
      throw InputError(std::string("rigid alignment: the points on ") + side +
                       " are (nearly) collinear; the rotation is not determined");
  }
  const Eigen::Matrix4d T = Eigen::umeyama(src, dst, with_scale);
  RigidTransform result;
  result.scale = with_scale ? T.block<3, 3>(0, 0).col(0).norm() : 1.0;
  result.rotation = T.block<3, 3>(0, 0) / result.scale;
  result.translation = T.block<3, 1>(0, 3);
  double sum2 = 0;
  for (Index i = 0; i < n; ++i) sum2 += (result(src.col(i)) - dst.col(i)).squaredNorm();
  result.rms_residual = std::sqrt(sum2 / double(n));
  return result;
}

AlignmentChoice choose_alignment(const Surface& a, const Surface& b, const Correspondences& pairs, AlignScale scale) {
  AlignmentChoice c;
  const RigidTransform rigid = rigid_alignment(a, b, pairs, false);
  const RigidTransform similarity = rigid_alignment(a, b, pairs, true);
  c.rigid_rms = rigid.rms_residual;
  c.similarity_rms = similarity.rms_residual;
  if (scale == AlignScale::Auto) {
    const double k = double(pairs.on_a.size());
    const double ratio = (c.rigid_rms * c.rigid_rms) / std::max(c.similarity_rms * c.similarity_rms, 1e-300);
    c.scaled = 3 * k * std::log(std::max(ratio, 1.0)) > 2;
  } else {
    c.scaled = scale == AlignScale::Similarity;
  }
  c.transform = c.scaled ? similarity : rigid;
  return c;
}

namespace {
// The projection's correspondences with the alignment in its stats.
class AlignedProjection final : public InputMap {
 public:
  AlignedProjection(std::unique_ptr<InputMap> map, AlignmentStats alignment)
      : map_(std::move(map)), alignment_(std::move(alignment)) {}
  Eigen::MatrixXcd transport(const Eigen::MatrixXcd& fields_on_a, TransportStats& stats) const override {
    Eigen::MatrixXcd z = map_->transport(fields_on_a, stats);
    stats.alignment = alignment_;
    return z;
  }
  std::string kind() const override { return map_->kind(); }
  const Correspondences* correspondences() const override { return map_->correspondences(); }
  std::vector<Eigen::MatrixXcd> resampled_transports(const Eigen::MatrixXcd& fields_on_a) const override {
    return map_->resampled_transports(fields_on_a);
  }

 private:
  std::unique_ptr<InputMap> map_;
  AlignmentStats alignment_;
};
}  // namespace

std::unique_ptr<InputMap> projection_map(const Surface& a, const Surface& b, const ProjectionOptions& options) {
  MatrixX3d points = a.V();
  std::optional<AlignmentStats> alignment;
  if (options.align_with) {
    const AlignmentChoice c = choose_alignment(a, b, *options.align_with, options.scale);
    const RigidTransform& T = c.transform;
    for (Index v = 0; v < a.num_vertices(); ++v) points.row(v) = T(a.position(v)).transpose();
    alignment = AlignmentStats{T.rotation, T.translation, T.scale, T.rms_residual, c.rigid_rms, c.similarity_rms,
                               c.scaled ? "similarity" : "rigid", options.scale == AlignScale::Auto};
  }
  const std::vector<SurfacePoint> image = closest_points(b, points);
  auto map = make_correspondence_map(a, b, vertex_correspondences(a, image), "projection", 0, options.transport);
  if (!alignment) return map;
  return std::make_unique<AlignedProjection>(std::move(map), std::move(*alignment));
}

}  // namespace homap
