#pragma once
// Mesh and loop file I/O. Vertex order is always file order (input maps refer to vertices by index).
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include "homap/surface.h"

namespace homap {

/// Raw arrays as read from a file, before any topological validation.
struct MeshArrays {
  MatrixX3d V;
  MatrixX3i F;
  /// File line (1-based) of the polygon each triangle of F came from; empty for binary files.
  std::vector<int> face_line;
};

/// Reads OBJ, OFF or PLY (ASCII or binary), chosen by extension. Polygons are fan-triangulated without
/// renumbering vertices: polygon (p0, p1, ..., pk) gives triangles (p0, pj, pj+1). Throws InputError
/// "<file>:<line>: ..." (binary PLY: "<file>: byte N: ...") on malformed, truncated or empty files, bad
/// indices and non-finite coordinates. OBJ: `v`, `f` with `v`, `v/vt`, `v/vt/vn`, `v//vn` and negative
/// (relative) indices; other statements are ignored. OFF: [ST][C][N]OFF headers, '#' comments, extra
/// per-vertex values ignored. PLY: ascii / binary_little_endian / binary_big_endian; vertex x y z of any
/// scalar type, face vertex_indices (or vertex_index) list of any type; other properties and elements skipped.
MeshArrays read_mesh_arrays(const std::string& path);

/// read_mesh_arrays + Surface validation (errors are prefixed with the file name).
Surface read_surface(const std::string& path);

/// Writes OBJ, OFF or PLY by extension, atomically. ASCII coordinates use the shortest representation that
/// reads back to the same double (so every format round-trips exactly). PLY is binary little-endian
/// (double coordinates, int32 indices) unless `binary_ply` is false.
void write_mesh(const std::string& path, const MatrixX3d& V, const MatrixX3i& F, bool binary_ply = true);

/// Checks that `path` is a regular file and returns its size in bytes. Directories, devices, FIFOs and sockets
/// are refused with an InputError naming the file: inputs are read whole, and /dev/zero or a pipe has no end.
std::uintmax_t check_input_file(const std::string& path);

/// Throws InputError if `path` cannot be an output: its directory is missing or not writable, it is a
/// directory, or it is the same file as one of `inputs`. Call before the work, so that it fails early.
void check_output_path(const std::string& path, const std::vector<std::string>& inputs = {});

/// Writes a file atomically: `write` fills a temporary file next to `path`, which is then renamed onto it; on
/// any exception, and on SIGINT/SIGTERM/SIGHUP (where no other handler is installed), the temporary is removed
/// and `path` is untouched. Symbolic links are followed (the temporary sits next to the link's target, the link
/// stays); devices, FIFOs and /proc/self/fd links (/dev/stdout) are written in place and never replaced.
void write_atomically(const std::string& path, const std::function<void(std::ostream&)>& write,
                      bool binary = false);

/// Makes the files written on this thread while it lives (write_atomically, write_mesh, the report writers)
/// one all-or-nothing set: each is written to its temporary at once, but the temporaries replace their targets
/// only in commit(), after all of them were written (and after the in-place streams). Destroyed without
/// commit() (an exception), it removes them all.
class OutputBatch {
 public:
  OutputBatch();
  ~OutputBatch();
  OutputBatch(const OutputBatch&) = delete;
  OutputBatch& operator=(const OutputBatch&) = delete;
  void commit();
  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

/// Loops file: one closed loop per line as whitespace-separated 0-based vertex indices (first vertex not
/// repeated; a repeated closing vertex is accepted and dropped). '#' starts a comment.
std::vector<std::vector<Index>> read_vertex_loops(const std::string& path);

}  // namespace homap
