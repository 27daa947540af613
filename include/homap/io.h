#pragma once
// Mesh and loop file I/O. Vertex order is always file order (input maps refer to vertices by index).
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

#include "homap/surface.h"

namespace homap {

/// Raw arrays as read from a file, before any topological validation.
struct MeshArrays {
  MatrixX3d V;
  MatrixX3i F;
};

/// Reads OBJ, OFF or PLY (ASCII or binary), chosen by extension. Polygons are fan-triangulated without
/// renumbering vertices. Throws InputError "<file>:<line>: ..." on malformed or truncated files.
MeshArrays read_mesh_arrays(const std::string& path);

/// read_mesh_arrays + Surface validation (errors are prefixed with the file name).
Surface read_surface(const std::string& path);

/// Writes OBJ, OFF or PLY (binary little-endian) by extension, atomically.
void write_mesh(const std::string& path, const MatrixX3d& V, const MatrixX3i& F);

/// Writes a file atomically: `write` fills a temporary file next to `path`, which is then renamed onto it.
/// On any exception the temporary is removed and `path` is untouched.
void write_atomically(const std::string& path, const std::function<void(std::ostream&)>& write,
                      bool binary = false);

/// Loops file: one closed loop per line as whitespace-separated 0-based vertex indices (first vertex not
/// repeated; a repeated closing vertex is accepted and dropped). '#' starts a comment.
std::vector<std::vector<Index>> read_vertex_loops(const std::string& path);

}  // namespace homap
