// Procedural closed surfaces: a coarse genus-g quad control mesh (a thickened grid of cells with g cells
// left out), refined by Catmull-Clark subdivision and, to tune the vertex count by factors of 3, by sqrt(3)
// subdivision (generate/subdivide.h).
#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "generate/subdivide.h"
#include "homap/error.h"
#include "homap/generate.h"

namespace homap {
namespace {

/// A slab over a rectangular grid of cells: cell (i, j) spans [xs[i], xs[i+1]] x [ys[j], ys[j+1]]; the
/// solid cells are thickened to [-thickness/2, thickness/2]. Each bounded empty region adds one handle.
struct Layout {
  std::vector<double> xs, ys;
  std::vector<char> solid;  // nx * ny, cell (i, j) at j * nx + i
  double thickness = 1;
  int nx() const { return int(xs.size()) - 1; }
  int ny() const { return int(ys.size()) - 1; }
  bool is_solid(int i, int j) const { return i >= 0 && j >= 0 && i < nx() && j < ny() && solid[j * nx() + i]; }
};

std::vector<double> cumulative(const std::vector<double>& widths) {
  std::vector<double> xs{0};
  for (double w : widths) xs.push_back(xs.back() + w);
  for (double& x : xs) x -= xs.back() / 2;  // centred
  return xs;
}

/// Control quads of the thickened layout, outward oriented (top counter-clockwise seen from +z).
using Control = subdivision::QuadMesh;

Control thicken(const Layout& L) {
  Control c;
  std::vector<int> top((L.nx() + 1) * (L.ny() + 1), -1), bottom(top.size(), -1);
  auto id = [&](int i, int j) { return j * (L.nx() + 1) + i; };
  auto vertex = [&](std::vector<int>& side, int i, int j, double z) {
    int& v = side[id(i, j)];
    if (v < 0) {
      v = int(c.points.size());
      c.points.push_back({L.xs[i], L.ys[j], z});
    }
    return v;
  };
  const double h = L.thickness / 2;
  for (int j = 0; j < L.ny(); ++j)
    for (int i = 0; i < L.nx(); ++i) {
      if (!L.is_solid(i, j)) continue;
      const int corner[4][2] = {{i, j}, {i + 1, j}, {i + 1, j + 1}, {i, j + 1}};  // counter-clockwise
      std::array<int, 4> t, b;
      for (int k = 0; k < 4; ++k) {
        t[k] = vertex(top, corner[k][0], corner[k][1], h);
        b[k] = vertex(bottom, corner[k][0], corner[k][1], -h);
      }
      c.quads.push_back(t);
      c.quads.push_back({b[3], b[2], b[1], b[0]});
      // Walls on cell sides facing an empty cell: side k runs corner k -> k+1; its outer neighbour:
      const int neighbour[4][2] = {{i, j - 1}, {i + 1, j}, {i, j + 1}, {i - 1, j}};
      for (int k = 0; k < 4; ++k)
        if (!L.is_solid(neighbour[k][0], neighbour[k][1]))
          c.quads.push_back({t[(k + 1) % 4], t[k], b[k], b[(k + 1) % 4]});
    }
  return c;
}

/// g handles in a row: thick round rings (material bars as thick as they are wide) around large holes,
/// bent along an arc so that long chains stay compact.
Layout ring_chain(int genus) {
  Layout L;
  if (genus == 0) {
    L.xs = cumulative({1.0});
    L.ys = cumulative({1.0});
    L.solid = {1};
    L.thickness = 1.0;
    return L;
  }
  std::vector<double> wx;
  for (int k = 0; k < 2 * genus + 1; ++k) wx.push_back(k % 2 ? 1.1 : 0.5);
  L.xs = cumulative(wx);
  L.ys = cumulative({0.5, 1.1, 0.5});
  L.solid.assign((2 * genus + 1) * 3, 1);
  for (int k = 0; k < genus; ++k) L.solid[1 * (2 * genus + 1) + 2 * k + 1] = 0;
  L.thickness = 0.5;
  return L;
}

/// A flat plate with g small holes on a near-square grid (rows of ceil(sqrt g)).
Layout perforated_plate(int genus) {
  Layout L;
  const int cols = std::max(1, int(std::ceil(std::sqrt(double(genus)))));
  const int rows = std::max(1, (genus + cols - 1) / cols);
  std::vector<double> wx, wy;
  for (int k = 0; k < 2 * cols + 1; ++k) wx.push_back(k % 2 ? 0.7 : (k == 0 || k == 2 * cols ? 1.0 : 0.8));
  for (int k = 0; k < 2 * rows + 1; ++k) wy.push_back(k % 2 ? 0.7 : (k == 0 || k == 2 * rows ? 1.0 : 0.8));
  L.xs = cumulative(wx);
  L.ys = cumulative(wy);
  L.solid.assign(wx.size() * wy.size(), 1);
  for (int k = 0; k < genus; ++k) L.solid[(2 * (k / cols) + 1) * int(wx.size()) + 2 * (k % cols) + 1] = 0;
  L.thickness = 0.45;
  return L;
}

/// Bends the chain along a circular arc in the xy-plane (keeps lengths along x).
void bend(Control& c, double total_angle) {
  if (total_angle <= 0) return;
  double xmin = 1e300, xmax = -1e300;
  for (const auto& p : c.points) xmin = std::min(xmin, p[0]), xmax = std::max(xmax, p[0]);
  const double radius = (xmax - xmin) / total_angle;
  for (auto& p : c.points) {
    const double a = p[0] / radius, r = radius - p[1];
    p = {r * std::sin(a), radius - r * std::cos(a), p[2]};
  }
}

struct Counts {
  double v, e, f;
};
Counts catmull_clark(Counts c) { return {c.v + c.e + c.f, 2 * c.e + 4 * c.f, 4 * c.f}; }  // of a quad mesh
Counts triangulate(Counts c) { return {c.v, c.e + c.f, 2 * c.f}; }
Counts sqrt3(Counts c) { return {c.v + c.f, c.e + 3 * c.f, 3 * c.f}; }

/// Splits each quad along its shorter diagonal (the better-shaped pair of triangles).
std::vector<std::array<int, 3>> triangulate_quads(const subdivision::QuadMesh& mesh) {
  std::vector<std::array<int, 3>> triangles;
  triangles.reserve(2 * mesh.quads.size());
  auto squared_distance = [&](int a, int b) {
    const double x = mesh.points[a][0] - mesh.points[b][0], y = mesh.points[a][1] - mesh.points[b][1],
                 z = mesh.points[a][2] - mesh.points[b][2];
    return x * x + y * y + z * z;
  };
  for (const auto& q : mesh.quads) {
    if (squared_distance(q[0], q[2]) <= squared_distance(q[1], q[3])) {
      triangles.push_back({q[0], q[1], q[2]});
      triangles.push_back({q[0], q[2], q[3]});
    } else {
      triangles.push_back({q[0], q[1], q[3]});
      triangles.push_back({q[1], q[2], q[3]});
    }
  }
  return triangles;
}

}  // namespace

Surface generate_surface(const GenerateOptions& options) {
  if (options.genus < 0 || options.genus > 64)
    throw InputError("generate: genus " + std::to_string(options.genus) + " is outside [0, 64]");
  if (options.target_vertices < 8 || options.target_vertices > 20'000'000)
    throw InputError("generate: target vertex count " + std::to_string(options.target_vertices) +
                     " is outside [8, 20000000]");
  const bool ring = options.family == SurfaceFamily::RingChain;
  Control control = thicken(ring ? ring_chain(options.genus) : perforated_plate(options.genus));
  if (ring) bend(control, std::min(0.35 * options.genus, 2.4));

  // Pick (Catmull-Clark steps, sqrt3 steps <= 4) whose predicted vertex count is closest to the target; at
  // least one step, so that the blocky control mesh is always smoothed. Counts of the closed control mesh:
  // each quad has 4 edges, each edge 2 quads.
  const Counts control_counts{double(control.points.size()), 2.0 * double(control.quads.size()),
                              double(control.quads.size())};
  int best_cc = 1, best_s3 = 0;
  double best_error = 1e300;
  Counts c = control_counts;
  for (int cc = 0; cc <= 14; ++cc) {
    if (cc > 0) c = catmull_clark(c);
    Counts t = triangulate(c);
    for (int s3 = 0; s3 <= 4; ++s3) {
      const double error = std::abs(std::log(t.v / double(options.target_vertices)));
      if (cc + s3 > 0 && error < best_error - 1e-9) best_error = error, best_cc = cc, best_s3 = s3;
      t = sqrt3(t);
    }
    if (c.v > 4.0 * options.target_vertices) break;
  }

  subdivision::QuadMesh quads = subdivision::catmull_clark(control, best_cc);
  std::vector<std::array<int, 3>> triangles = triangulate_quads(quads);
  quads.quads = {};
  subdivision::TriangleMesh mesh{std::move(quads.points), std::move(triangles)};
  if (best_s3 > 0) mesh = subdivision::sqrt3(mesh, best_s3);
  MatrixX3d V(Index(mesh.points.size()), 3);
  for (size_t v = 0; v < mesh.points.size(); ++v)
    V.row(Index(v)) << mesh.points[v][0], mesh.points[v][1], mesh.points[v][2];
  MatrixX3i F(Index(mesh.triangles.size()), 3);
  for (size_t f = 0; f < mesh.triangles.size(); ++f)
    F.row(Index(f)) << mesh.triangles[f][0], mesh.triangles[f][1], mesh.triangles[f][2];
  const std::string name = std::string(ring ? "ring-chain" : "plate") + "-genus" + std::to_string(options.genus);
  Surface s(std::move(V), std::move(F), name);
  if (s.genus() != options.genus)
    throw NumericalError("generate: internal: produced genus " + std::to_string(s.genus()) + " instead of " +
                         std::to_string(options.genus));
  return s;
}

}  // namespace homap
