// Wavefront OBJ: v and f records; polygons fan-triangulated, v/vt/vn by position, negative indices relative.
#include <cstring>
#include <vector>

#include "io/mesh_readers.h"

namespace homap::io_detail {

MeshArrays read_obj(const std::string& path, std::string_view text) {
  Builder b;
  {
    // One memchr-speed pass sizes the arrays, so that 1M-vertex files do not grow them by repeated copies.
    size_t vertex_lines = 0, face_lines = 0;
    for (size_t at = 0; at < text.size();) {
      const char c = text[at];
      vertex_lines += c == 'v' && at + 1 < text.size() && (text[at + 1] == ' ' || text[at + 1] == '\t');
      face_lines += c == 'f';
      const void* end = std::memchr(text.data() + at, '\n', text.size() - at);
      at = end ? size_t(static_cast<const char*>(end) - text.data()) + 1 : text.size();
    }
    b.xyz.reserve(3 * vertex_lines);
    b.tris.reserve(3 * face_lines);  // triangles; polygons grow it further
    b.tri_line.reserve(face_lines);
  }
  LineCursor lines(text);
  std::string_view line, token;
  std::vector<Index> poly;
  // Positive indices may refer to vertices defined later in the file: they are range-checked at the end.
  Index max_positive = -1;
  long faces = 0;
  while (lines.next(line)) {
    Tokens tokens(line);
    if (!tokens.next(token) || token.front() == '#') continue;
    const long ln = lines.line_number();
    if (token == "v") {
      double p[3];
      int k = 0;
      for (; k < 3 && tokens.next(token); ++k)
        if (!parse_double(token, p[k]))
          fail(path, ln, "vertex " + std::to_string(b.num_vertices()) + ": coordinate " + quoted(token) +
                             " is not a number");
      if (k < 3)
        fail(path, ln, "vertex " + std::to_string(b.num_vertices()) + ": expected 3 coordinates, found " +
                           std::to_string(k));
      if (!all_finite(p))
        fail(path, ln, "vertex " + std::to_string(b.num_vertices()) + " has a non-finite coordinate");
      b.xyz.insert(b.xyz.end(), p, p + 3);
    } else if (token == "f") {
      poly.clear();
      while (tokens.next(token)) {
        // v, v/vt, v/vt/vn or v//vn: only the position index matters.
        const std::string_view position = token.substr(0, token.find('/'));
        long long i;
        if (!parse_integer(position, i))
          fail(path, ln, "face " + std::to_string(faces) + ": " + quoted(token) + " is not a vertex index");
        if (i == 0) fail(path, ln, "face " + std::to_string(faces) + ": vertex index 0 (OBJ indices start at 1)");
        if (i < 0) {  // relative to the vertices read so far
          if (-i > b.num_vertices())
            fail(path, ln, "face " + std::to_string(faces) + ": relative vertex index " + std::to_string(i) +
                               " reaches before the first vertex (" + std::to_string(b.num_vertices()) +
                               " vertices defined so far)");
          poly.push_back(Index(b.num_vertices() + i));
        } else {
          if (i > (1LL << 31) - 1)
            fail(path, ln, "face " + std::to_string(faces) + ": vertex index " + std::to_string(i) + " is too large");
          poly.push_back(Index(i - 1));
          max_positive = std::max(max_positive, poly.back());
        }
      }
      if (poly.size() < 3)
        fail(path, ln, "face " + std::to_string(faces) + " has " + std::to_string(poly.size()) +
                           " vertices (at least 3 needed)");
      b.add_polygon(poly, ln);
      ++faces;
    }
    // vt, vn, vp, o, g, s, usemtl, mtllib, l (polylines), p and other statements carry nothing for a surface.
  }
  if (b.num_vertices() == 0 && faces == 0) empty_file(path);
  if (max_positive >= b.num_vertices()) {
    // Report the first face (in file order) that uses a missing vertex.
    size_t t = 0;
    while (b.tris[t] < b.num_vertices()) ++t;
    long face = 0;  // polygons are one per line: count line changes among the earlier triangles
    for (size_t k = 1; k <= t / 3; ++k) face += b.tri_line[k] != b.tri_line[k - 1];
    fail(path, b.tri_line[t / 3], "face " + std::to_string(face) + " refers to vertex " + std::to_string(b.tris[t] + 1) +
                                      " (1-based), but the file has only " + std::to_string(b.num_vertices()) +
                                      " vertices");
  }
  return b.finish();
}

}  // namespace homap::io_detail
