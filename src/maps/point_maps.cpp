// Readers of the point-correspondence kinds: vertex-to-point (.vtpm), vertex-to-vertex, landmarks, samples.
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <ostream>

#include "homap/error.h"
#include "homap/io.h"
#include "homap/maps.h"
#include "maps/text.h"

namespace homap {
using maps_detail::TextLines;

namespace {
// Barycentric excursions up to this size are rounding in the writer and get clamped; larger ones are errors.

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && std::equal(suffix.rbegin(), suffix.rend(), s.rbegin(),
                                                 [](char x, char y) { return std::tolower(x) == y; });
}

void check_has_image(const TextLines& lines, Index count, const char* what) {
  if (count == 0) throw InputError(lines.path() + ": empty map (" + what + ")");
}
}  // namespace

SurfacePoint vertex_point(const Surface& s, Index v) {
  if (v < 0 || v >= s.num_vertices())
    throw InputError(s.source() + ": vertex " + std::to_string(v) + " is out of range");
  const Index h = s.vertex_halfedge(v);  // tail(h) == v, i.e. corner h % 3 of face h / 3
  const int k = h % 3;
  return {Surface::face(h), k == 1 ? 1.0 : 0.0, k == 2 ? 1.0 : 0.0};
}

Eigen::Vector3d point_position(const Surface& s, const SurfacePoint& p) {
  const auto f = s.F().row(p.face);
  return (1 - p.u - p.v) * s.position(f[0]) + p.u * s.position(f[1]) + p.v * s.position(f[2]);
}

std::optional<bool> clamp_barycentric(double& u, double& v) {
  double w[3] = {1 - u - v, u, v};
  bool outside = false;
  for (double x : w) {
    if (!std::isfinite(x) || x < -kBarycentricTolerance || x > 1 + kBarycentricTolerance) return std::nullopt;
    outside |= x < 0 || x > 1;
  }
  if (!outside) return false;
  double sum = 0;
  for (double& x : w) sum += (x = std::clamp(x, 0.0, 1.0));
  u = w[1] / sum;
  v = w[2] / sum;
  return true;
}

namespace {
// Reads and clamps one barycentric pair; the error names what the coordinates are.
bool read_barycentric(const TextLines& lines, std::string_view tu, std::string_view tv, double& u, double& v) {
  u = lines.real(tu, "barycentric coordinate");
  v = lines.real(tv, "barycentric coordinate");
  const double u0 = u, v0 = v;
  const auto clamped = clamp_barycentric(u, v);
  if (!clamped)
    lines.fail("barycentric coordinates (" + std::to_string(u0) + ", " + std::to_string(v0) +
               ") are outside the triangle by more than 1e-3");
  return *clamped;
}

Index read_count(TextLines& lines, std::vector<std::string_view>& tokens, Index expected, const char* mesh) {
  if (!lines.next(tokens)) throw InputError(lines.path() + ": missing vertex count of " + mesh);
  lines.expect_tokens(tokens, 1, "a vertex count");
  const long long n = lines.integer(tokens[0], "vertex count");
  if (n != expected)
    lines.fail(std::string("map is for ") + std::to_string(n) + " vertices on " + mesh + ", but " + mesh +
               " has " + std::to_string(expected));
  return Index(n);
}
}  // namespace

// ---- 1. vtpm --------------------------------------------------------------------------------------------------

VertexToPointMap read_vtpm(const std::string& path, const Surface& a, const Surface& b) {
  TextLines lines(path);
  std::vector<std::string_view> t;
  const Index na = read_count(lines, t, a.num_vertices(), "A");
  read_count(lines, t, b.num_vertices(), "B");
  VertexToPointMap map;
  map.image.resize(size_t(na));
  Index read = 0, images = 0;
  while (lines.next(t)) {
    if (read == na) lines.fail("more than " + std::to_string(na) + " vertex lines (A has " + std::to_string(na) + ")");
    lines.expect_tokens(t, 4, "v0 v1 alpha beta");
    const Index v0 = lines.index(t[0], b.num_vertices(), "vertex v0 of B", -1);
    const Index v1 = lines.index(t[1], b.num_vertices(), "vertex v1 of B", -1);
    double alpha, beta;
    if (v0 == -1 || v1 == -1) {
      if (v0 != v1) lines.fail("a vertex without image must be written '-1 -1 0 0'");
      lines.real(t[2], "alpha"), lines.real(t[3], "beta");
      ++read;
      continue;
    }
    const Index h = b.find_halfedge(v0, v1);
    if (h < 0) lines.fail("(" + std::to_string(v0) + ", " + std::to_string(v1) + ") is not an edge of B");
    map.clamped += read_barycentric(lines, t[2], t[3], alpha, beta);
    // Corners of the face from v0 in its counter-clockwise order carry (1 − α − β, α, β).
    const int k = h % 3;
    double w[3];
    w[k] = 1 - alpha - beta;
    w[(k + 1) % 3] = alpha;
    w[(k + 2) % 3] = beta;
    map.image[size_t(read)] = {Surface::face(h), w[1], w[2]};
    ++read, ++images;
  }
  if (read < na)
    throw InputError(path + ": has " + std::to_string(read) + " vertex lines, but A has " + std::to_string(na) +
                     " vertices");
  check_has_image(lines, images, "every line is '-1 -1 0 0'");
  return map;
}

void write_vtpm(const std::string& path, const Surface& b, const std::vector<SurfacePoint>& image) {
  for (size_t i = 0; i < image.size(); ++i)
    if (image[i].face < -1 || image[i].face >= b.num_faces())
      throw InputError(path + ": image of vertex " + std::to_string(i) + " has face " +
                       std::to_string(image[i].face) + " out of range");
  write_atomically(path, [&](std::ostream& out) {
    out << image.size() << '\n' << b.num_vertices() << '\n' << std::setprecision(17);
    for (const SurfacePoint& p : image) {
      if (p.face < 0) {
        out << "-1 -1 0 0\n";
        continue;
      }
      // Halfedge corner 0 -> corner 1 of the face: α = u, β = v.
      out << b.F()(p.face, 0) << ' ' << b.F()(p.face, 1) << ' ' << p.u << ' ' << p.v << '\n';
    }
  });
}

Correspondences vertex_correspondences(const Surface& a, const std::vector<SurfacePoint>& image) {
  Correspondences pairs;
  for (Index i = 0; i < Index(image.size()); ++i)
    if (image[size_t(i)].face >= 0) {
      pairs.on_a.push_back(vertex_point(a, i));
      pairs.on_b.push_back(image[size_t(i)]);
    }
  return pairs;
}

std::unique_ptr<InputMap> vtpm_map(const Surface& a, const Surface& b, const std::string& path,
                                   const TransportOptions& options) {
  const VertexToPointMap map = read_vtpm(path, a, b);
  return make_correspondence_map(a, b, vertex_correspondences(a, map.image), "vtpm", map.clamped, options);
}

// ---- 2. v2v ---------------------------------------------------------------------------------------------------

namespace {
// One vertex of `to` (or -1) per line, one line per vertex of `from`.
std::vector<Index> read_vertex_map(const std::string& path, const Surface& from, const Surface& to,
                                   const std::string& from_name, const std::string& to_name) {
  TextLines lines(path);
  std::vector<std::string_view> t;
  std::vector<Index> target;
  Index images = 0;
  const std::string vertex_of_to = "vertex of " + to_name, layout = "one vertex of " + to_name + " or -1";
  while (lines.next(t)) {
    if (Index(target.size()) == from.num_vertices())
      lines.fail("more lines than the " + std::to_string(from.num_vertices()) + " vertices of " + from_name);
    lines.expect_tokens(t, 1, layout.c_str());
    target.push_back(lines.index(t[0], to.num_vertices(), vertex_of_to.c_str(), -1));
    images += target.back() >= 0;
  }
  if (Index(target.size()) != from.num_vertices())
    throw InputError(path + ": has " + std::to_string(target.size()) + " lines, but " + from_name + " has " +
                     std::to_string(from.num_vertices()) + " vertices");
  check_has_image(lines, images, "every line is -1");
  return target;
}
}  // namespace

std::vector<Index> read_v2v(const std::string& path, const Surface& a, const Surface& b) {
  return read_vertex_map(path, a, b, "A", "B");
}

std::vector<Index> read_p2p_21(const std::string& path, const Surface& a, const Surface& b) {
  return read_vertex_map(path, b, a, "B", "A");
}

Correspondences p2p_21_correspondences(const Surface& a, const Surface& b, const std::vector<Index>& source_of_b) {
  if (Index(source_of_b.size()) != b.num_vertices())
    throw InputError("p2p_21 map: " + std::to_string(source_of_b.size()) + " entries, but B has " +
                     std::to_string(b.num_vertices()) + " vertices");
  Correspondences pairs;
  for (Index v = 0; v < Index(source_of_b.size()); ++v) {
    const Index s = source_of_b[size_t(v)];
    if (s < 0) continue;
    if (s >= a.num_vertices())
      throw InputError("p2p_21 map: entry " + std::to_string(v) + " is vertex " + std::to_string(s) +
                       ", but A has " + std::to_string(a.num_vertices()) + " vertices");
    pairs.on_a.push_back(vertex_point(a, s));
    pairs.on_b.push_back(vertex_point(b, v));
  }
  if (pairs.on_a.empty()) throw InputError("p2p_21 map: empty map (every entry is -1)");
  return pairs;
}

std::unique_ptr<InputMap> p2p_21_map(const Surface& a, const Surface& b, const std::string& path,
                                     const TransportOptions& options) {
  return make_correspondence_map(a, b, p2p_21_correspondences(a, b, read_p2p_21(path, a, b)), "p2p_21", 0, options);
}

std::unique_ptr<InputMap> v2v_map(const Surface& a, const Surface& b, const std::string& path,
                                  const TransportOptions& options) {
  const std::vector<Index> target = read_v2v(path, a, b);
  std::vector<SurfacePoint> image(target.size());
  for (size_t i = 0; i < target.size(); ++i)
    if (target[i] >= 0) image[i] = vertex_point(b, target[i]);
  return make_correspondence_map(a, b, vertex_correspondences(a, image), "v2v", 0, options);
}

// ---- 3. landmarks ---------------------------------------------------------------------------------------------

namespace {
std::vector<Index> read_landmark_file(const std::string& path, const Surface& s, const char* mesh) {
  TextLines lines(path);
  std::vector<std::string_view> t;
  std::vector<Index> vertices;
  const bool vts = ends_with(path, ".vts");
  const std::string what = std::string("landmark vertex of ") + mesh;
  while (lines.next(t)) {
    if (vts) {
      lines.expect_tokens(t, 4, "vertex x y z");
      for (int k = 1; k < 4; ++k) lines.real(t[size_t(k)], "coordinate");
    } else {
      lines.expect_tokens(t, 1, "one vertex index");
    }
    vertices.push_back(lines.index(t[0], s.num_vertices(), what.c_str()));
  }
  check_has_image(lines, Index(vertices.size()), "no landmarks");
  return vertices;
}
}  // namespace

Correspondences read_landmarks(const std::string& path_a, const std::string& path_b, const Surface& a,
                               const Surface& b) {
  const std::vector<Index> la = read_landmark_file(path_a, a, "A"), lb = read_landmark_file(path_b, b, "B");
  if (la.size() != lb.size())
    throw InputError(path_a + " has " + std::to_string(la.size()) + " landmarks but " + path_b + " has " +
                     std::to_string(lb.size()) + "; landmarks are paired by line");
  Correspondences pairs;
  for (size_t i = 0; i < la.size(); ++i) {
    pairs.on_a.push_back(vertex_point(a, la[i]));
    pairs.on_b.push_back(vertex_point(b, lb[i]));
  }
  return pairs;
}

Correspondences read_landmark_pairs(const std::string& path, const Surface& a, const Surface& b) {
  TextLines lines(path);
  std::vector<std::string_view> t;
  Correspondences pairs;
  while (lines.next(t)) {
    lines.expect_tokens(t, 2, "vertex of A, vertex of B");
    pairs.on_a.push_back(vertex_point(a, lines.index(t[0], a.num_vertices(), "landmark vertex of A")));
    pairs.on_b.push_back(vertex_point(b, lines.index(t[1], b.num_vertices(), "landmark vertex of B")));
  }
  check_has_image(lines, Index(pairs.on_a.size()), "no landmark pairs");
  return pairs;
}

std::unique_ptr<InputMap> landmark_map(const Surface& a, const Surface& b, const std::string& path_a,
                                       const std::string& path_b, const TransportOptions& options) {
  return make_correspondence_map(a, b, read_landmarks(path_a, path_b, a, b), "landmarks", 0, options);
}

std::unique_ptr<InputMap> landmark_map(const Surface& a, const Surface& b, const std::string& pairs_path,
                                       const TransportOptions& options) {
  return make_correspondence_map(a, b, read_landmark_pairs(pairs_path, a, b), "landmarks", 0, options);
}

// ---- 4. samples -----------------------------------------------------------------------------------------------

SampleCorrespondences read_samples(const std::string& path, const Surface& a, const Surface& b) {
  TextLines lines(path);
  std::vector<std::string_view> t;
  SampleCorrespondences samples;
  while (lines.next(t)) {
    lines.expect_tokens(t, 6, "fa ua va fb ub vb");
    SurfacePoint pa, pb;
    pa.face = lines.index(t[0], a.num_faces(), "face of A");
    samples.clamped += read_barycentric(lines, t[1], t[2], pa.u, pa.v);
    pb.face = lines.index(t[3], b.num_faces(), "face of B");
    samples.clamped += read_barycentric(lines, t[4], t[5], pb.u, pb.v);
    samples.pairs.on_a.push_back(pa);
    samples.pairs.on_b.push_back(pb);
  }
  check_has_image(lines, Index(samples.pairs.on_a.size()), "no samples");
  return samples;
}

void write_samples(const std::string& path, const Correspondences& pairs) {
  if (pairs.on_a.size() != pairs.on_b.size())
    throw InputError(path + ": " + std::to_string(pairs.on_a.size()) + " points on A but " +
                     std::to_string(pairs.on_b.size()) + " on B");
  write_atomically(path, [&](std::ostream& out) {
    out << "# fa ua va fb ub vb\n" << std::setprecision(17);
    for (size_t i = 0; i < pairs.on_a.size(); ++i) {
      const SurfacePoint &p = pairs.on_a[i], &q = pairs.on_b[i];
      out << p.face << ' ' << p.u << ' ' << p.v << ' ' << q.face << ' ' << q.u << ' ' << q.v << '\n';
    }
  });
}

std::unique_ptr<InputMap> samples_map(const Surface& a, const Surface& b, const std::string& path,
                                      const TransportOptions& options) {
  SampleCorrespondences samples = read_samples(path, a, b);
  return make_correspondence_map(a, b, std::move(samples.pairs), "samples", samples.clamped, options);
}

}  // namespace homap
