// Viewer exports: cycles as OBJ / PLY polylines and meshes with per-vertex scalar fields as PLY properties.
#include <fmt/format.h>

#include <bit>
#include <cmath>
#include <cstring>
#include <functional>
#include <ostream>
#include <set>

#include "homap/error.h"
#include "homap/io.h"
#include "homap/report.h"
#include "homap/result_format.h"

namespace homap {
namespace {

template <class T>
void put_le(std::ostream& out, T value) {
  static_assert(std::is_arithmetic_v<T>);
  unsigned char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  if constexpr (std::endian::native == std::endian::big)
    for (size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(bytes[i], bytes[sizeof(T) - 1 - i]);
  out.write(reinterpret_cast<const char*>(bytes), sizeof(T));
}

void put_position(std::ostream& out, const Surface& s, Index v) {
  for (int c = 0; c < 3; ++c) put_le(out, float(s.V()(v, c)));
}

/// Binary PLY of the mesh: float x y z, then the vertex properties `properties` declares (written per vertex by
/// `vertex_values`), faces as uchar-counted int lists.
void write_mesh_ply(const std::string& path, const Surface& surface, const std::string& what,
                    const std::string& properties, const std::function<void(std::ostream&, Index)>& vertex_values) {
  write_atomically(
      path,
      [&](std::ostream& out) {
        out << "ply\nformat binary_little_endian 1.0\ncomment homap mesh " << surface.source() << " with " << what
            << "\nelement vertex " << surface.num_vertices()
            << "\nproperty float x\nproperty float y\nproperty float z\n"
            << properties << "element face " << surface.num_faces()
            << "\nproperty list uchar int vertex_indices\nend_header\n";
        for (Index v = 0; v < surface.num_vertices(); ++v) {
          put_position(out, surface, v);
          vertex_values(out, v);
        }
        for (Index f = 0; f < surface.num_faces(); ++f) {
          put_le(out, std::uint8_t(3));
          for (int k = 0; k < 3; ++k) put_le(out, std::int32_t(surface.F()(f, k)));
        }
      },
      true);
}

}  // namespace

std::array<unsigned char, 3> cycle_color(int j) {
  // tab10 without its gray (gray means "undefined" in the viewer), then golden-angle hues.
  static constexpr unsigned char kPalette[10][3] = {{31, 119, 180}, {255, 127, 14}, {44, 160, 44},  {214, 39, 40},
                                                    {148, 103, 189}, {140, 86, 75}, {227, 119, 194}, {188, 189, 34},
                                                    {23, 190, 207},  {57, 59, 121}};
  if (j >= 0 && j < 10) return {kPalette[j][0], kPalette[j][1], kPalette[j][2]};
  const double hue = std::fmod(0.61803398875 * std::max(j, 0), 1.0) * 6.0, s = 0.75, v = 0.85;
  const int sector = int(hue) % 6;
  const double f = hue - std::floor(hue), p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  const double rgb[6][3] = {{v, t, p}, {q, v, p}, {p, v, t}, {p, q, v}, {t, p, v}, {v, p, q}};
  auto byte = [](double x) { return (unsigned char)std::lround(255 * x); };
  return {byte(rgb[sector][0]), byte(rgb[sector][1]), byte(rgb[sector][2])};
}

void write_cycles_obj(const std::string& path, const Surface& surface,
                      const std::vector<std::vector<Index>>& loops) {
  check_vertex_loops(surface, loops, path + ": cycle");
  write_atomically(path, [&](std::ostream& out) {
    out << "# homap cycles on " << surface.source() << ": " << loops.size()
        << " closed polylines (l elements, first vertex repeated)\n";
    out.precision(9);
    size_t first = 1;  // OBJ indices are 1-based
    for (size_t j = 0; j < loops.size(); ++j) {
      out << "o cycle_" << j << "\n";
      for (Index v : loops[j])
        out << "v " << surface.V()(v, 0) << ' ' << surface.V()(v, 1) << ' ' << surface.V()(v, 2) << "\n";
      out << "l";
      for (size_t i = 0; i < loops[j].size(); ++i) out << ' ' << first + i;
      out << ' ' << first << "\n";
      first += loops[j].size();
    }
  });
}

namespace {

/// Polylines as binary PLY (the write_cycles_ply format); closed: an edge back from the last vertex to the first.
void write_polylines_ply_impl(const std::string& path, const Surface& surface,
                              const std::vector<std::vector<Index>>& lines, bool closed) {
  size_t vertices = 0, edges = 0;
  for (const auto& line : lines) vertices += line.size(), edges += closed ? line.size() : line.size() - 1;
  write_atomically(
      path,
      [&](std::ostream& out) {
        out << "ply\nformat binary_little_endian 1.0\ncomment homap " << (closed ? "cycles" : "paths") << " on "
            << surface.source() << "\nelement vertex " << vertices
            << "\nproperty float x\nproperty float y\nproperty float z\n"
            << "element edge " << edges
            << "\nproperty int vertex1\nproperty int vertex2\nproperty int cycle\n"
               "property uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n";
        for (const auto& line : lines)
          for (Index v : line) put_position(out, surface, v);
        int first = 0;
        for (size_t j = 0; j < lines.size(); ++j) {
          const auto color = cycle_color(int(j));
          const int n = int(lines[j].size());
          for (int i = 0; i < (closed ? n : n - 1); ++i) {
            put_le(out, std::int32_t(first + i));
            put_le(out, std::int32_t(first + (i + 1) % n));
            put_le(out, std::int32_t(j));
            for (unsigned char c : color) put_le(out, c);
          }
          first += n;
        }
      },
      true);
}

}  // namespace

void write_cycles_ply(const std::string& path, const Surface& surface,
                      const std::vector<std::vector<Index>>& loops) {
  check_vertex_loops(surface, loops, path + ": cycle");
  write_polylines_ply_impl(path, surface, loops, true);
}

void write_paths_ply(const std::string& path, const Surface& surface, const std::vector<std::vector<Index>>& paths) {
  for (size_t j = 0; j < paths.size(); ++j) {
    const auto& p = paths[j];
    if (p.size() < 2)
      throw InputError(fmt::format("{}: path {} needs at least 2 vertices, got {}", path, j, p.size()));
    for (size_t i = 0; i < p.size(); ++i) {
      if (p[i] < 0 || p[i] >= surface.num_vertices())
        throw InputError(fmt::format("{}: path {} position {}: vertex {} out of range ({} has {} vertices)", path, j,
                                     i, p[i], surface.source(), surface.num_vertices()));
      if (i > 0 && surface.find_halfedge(p[i - 1], p[i]) < 0)
        throw InputError(fmt::format("{}: path {} position {}: vertices {} and {} are not adjacent on {}", path, j,
                                     i - 1, p[i - 1], p[i], surface.source()));
    }
  }
  write_polylines_ply_impl(path, surface, paths, false);
}

void write_mesh_with_scalars_ply(const std::string& path, const Surface& surface,
                                 const std::vector<VertexField>& fields) {
  std::set<std::string> names;
  for (const auto& [name, values] : fields) {
    if (name.empty()) throw InputError(path + ": a vertex field has an empty name");
    for (char c : name)
      if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_')
        throw InputError(path + ": vertex field name '" + name + "' must use only [A-Za-z0-9_]");
    if (name == "x" || name == "y" || name == "z")
      throw InputError(path + ": vertex field name '" + name + "' clashes with a coordinate");
    if (!names.insert(name).second) throw InputError(path + ": vertex field name '" + name + "' given twice");
    if (values.size() != surface.num_vertices())
      throw InputError(path + ": vertex field '" + name + "' has " + std::to_string(values.size()) +
                       " values but " + surface.source() + " has " + std::to_string(surface.num_vertices()) +
                       " vertices");
    for (Index v = 0; v < values.size(); ++v)
      if (std::isinf(values[v]))
        throw InputError(path + ": vertex field '" + name + "' is infinite at vertex " + std::to_string(v));
  }
  std::string properties;
  for (const auto& field : fields) properties += "property float " + field.first + "\n";
  write_mesh_ply(path, surface, "per-vertex fields", properties, [&](std::ostream& out, Index v) {
    for (const auto& field : fields) put_le(out, float(field.second[v]));
  });
}

void write_mesh_with_colors_ply(const std::string& path, const Surface& surface,
                                const std::vector<std::array<unsigned char, 3>>& colors) {
  if (Index(colors.size()) != surface.num_vertices())
    throw InputError(path + ": " + std::to_string(colors.size()) + " vertex colors but " + surface.source() +
                     " has " + std::to_string(surface.num_vertices()) + " vertices");
  write_mesh_ply(path, surface, "per-vertex colors", "property uchar red\nproperty uchar green\nproperty uchar blue\n",
                 [&](std::ostream& out, Index v) {
                   for (unsigned char c : colors[std::size_t(v)]) put_le(out, c);
                 });
}

}  // namespace homap
