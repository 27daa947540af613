#pragma once
// What the per-format mesh readers share: the triangle builder and their entry points (read_mesh.cpp dispatches).
#include <string>
#include <string_view>
#include <vector>

#include "homap/io.h"
#include "io/text.h"

namespace homap::io_detail {


/// Accumulates vertices and fan-triangulated polygons; the fan (p0, pk, pk+1) keeps the file's vertex indices.
struct Builder {
  std::vector<double> xyz;
  std::vector<Index> tris;
  std::vector<int> tri_line;
  bool record_lines = true;

  Index num_vertices() const { return Index(xyz.size() / 3); }
  void add_polygon(const std::vector<Index>& poly, long line) {
    for (size_t k = 1; k + 1 < poly.size(); ++k) {
      tris.insert(tris.end(), {poly[0], poly[k], poly[k + 1]});
      if (record_lines) tri_line.push_back(int(line));
    }
  }
  MeshArrays finish() {
    MeshArrays out;
    out.V = Eigen::Map<const MatrixX3d>(xyz.data(), Index(xyz.size() / 3), 3);
    out.F = Eigen::Map<const MatrixX3i>(tris.data(), Index(tris.size() / 3), 3);
    if (record_lines) out.face_line = std::move(tri_line);
    return out;
  }
};

[[noreturn]] inline void empty_file(const std::string& path) {
  throw InputError(path + ": empty file: no vertices and no faces found");
}

MeshArrays read_obj(const std::string& path, std::string_view text);
MeshArrays read_off(const std::string& path, std::string_view text);
MeshArrays read_ply(const std::string& path, std::string_view text);

}  // namespace homap::io_detail
