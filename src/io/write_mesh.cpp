// Atomic writers for OBJ, OFF and PLY.
#include <algorithm>
#include <charconv>
#include <cstring>
#include <ostream>
#include <vector>

#include "homap/error.h"
#include "homap/io.h"

#include "text.h"

namespace homap {
namespace {
using io_detail::lowercase_extension;

/// Shortest decimal text that reads back to exactly x.
void put_double(std::string& out, double x) {
  char buffer[32];
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, x);
  out.append(buffer, r.ptr);
}

void put_int(std::string& out, long long x) {
  char buffer[24];
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, x);
  out.append(buffer, r.ptr);
}

// Text is built in chunks and flushed, so a 1M-vertex file does not need one huge string.
void write_text(std::ostream& os, const MatrixX3d& V, const MatrixX3i& F, bool obj, bool ply) {
  std::string out;
  out.reserve(1 << 20);
  auto flush = [&](bool force) {
    if (force || out.size() > (1u << 20) - 256) {
      os.write(out.data(), std::streamsize(out.size()));
      out.clear();
    }
  };
  if (ply) {
    out += "ply\nformat ascii 1.0\ncomment written by homap\nelement vertex " + std::to_string(V.rows()) +
           "\nproperty double x\nproperty double y\nproperty double z\nelement face " + std::to_string(F.rows()) +
           "\nproperty list uchar int vertex_indices\nend_header\n";
  } else if (!obj) {
    out += "OFF\n" + std::to_string(V.rows()) + " " + std::to_string(F.rows()) + " 0\n";
  } else {
    out += "# written by homap: " + std::to_string(V.rows()) + " vertices, " + std::to_string(F.rows()) + " faces\n";
  }
  for (Index v = 0; v < V.rows(); ++v) {
    if (obj) out += "v ";
    for (int c = 0; c < 3; ++c) {
      if (c) out += ' ';
      put_double(out, V(v, c));
    }
    out += '\n';
    flush(false);
  }
  for (Index f = 0; f < F.rows(); ++f) {
    out += obj ? "f " : "3 ";
    for (int c = 0; c < 3; ++c) {
      if (c) out += ' ';
      put_int(out, obj ? F(f, c) + 1LL : F(f, c));
    }
    out += '\n';
    flush(false);
  }
  flush(true);
}

void write_binary_ply(std::ostream& os, const MatrixX3d& V, const MatrixX3i& F) {
  os << "ply\nformat binary_little_endian 1.0\ncomment written by homap\nelement vertex " << V.rows()
     << "\nproperty double x\nproperty double y\nproperty double z\nelement face " << F.rows()
     << "\nproperty list uchar int vertex_indices\nend_header\n";
  static_assert(sizeof(double) == 8 && sizeof(Index) == 4);
  // V is row-major, so its storage is exactly the vertex records.
  os.write(reinterpret_cast<const char*>(V.data()), std::streamsize(V.size() * sizeof(double)));
  std::vector<char> faces(size_t(F.rows()) * 13);
  for (Index f = 0; f < F.rows(); ++f) {
    char* p = faces.data() + 13 * size_t(f);
    p[0] = 3;
    std::memcpy(p + 1, F.data() + 3 * size_t(f), 12);
  }
  os.write(faces.data(), std::streamsize(faces.size()));
}

}  // namespace

void write_mesh(const std::string& path, const MatrixX3d& V, const MatrixX3i& F, bool binary_ply) {
  const std::string ext = lowercase_extension(path);
  if (ext != ".obj" && ext != ".off" && ext != ".ply")
    throw InputError(path + ": unknown mesh format '" + ext + "' (expected .obj, .off or .ply)");
  const bool binary = ext == ".ply" && binary_ply;
  write_atomically(
      path,
      [&](std::ostream& os) {
        if (binary) write_binary_ply(os, V, F);
        else write_text(os, V, F, ext == ".obj", ext == ".ply");
      },
      binary);
}

}  // namespace homap
