// OFF and its [ST][C][N] variants: one vertex or face record per content line, comments anywhere.
#include <vector>

#include "io/mesh_readers.h"

namespace homap::io_detail {

/// OFF is token-based but written one record per line; we read one vertex or face per (non-comment) line
/// so that errors can name it. Comments ('#' to end of line) are allowed anywhere.
MeshArrays read_off(const std::string& path, std::string_view text) {
  LineCursor lines(text);
  std::string_view line, token;
  auto next_content_line = [&](std::string_view& out) {
    while (lines.next(out)) {
      const size_t hash = out.find('#');
      if (hash != std::string_view::npos) out = out.substr(0, hash);
      Tokens t(out);
      std::string_view first;
      if (t.next(first)) return true;
    }
    return false;
  };
  if (!next_content_line(line)) empty_file(path);
  Tokens header(line);
  header.next(token);
  // [ST][C][N][4][n]OFF: texture coordinates, colours and normals follow x y z and are ignored.
  std::string_view variant = token;  // [ST][C][N]OFF, by hand: no <regex> (docs/dependencies.md)
  if (variant.substr(0, 2) == "ST") variant.remove_prefix(2);
  if (variant.substr(0, 1) == "C") variant.remove_prefix(1);
  if (variant.substr(0, 1) == "N") variant.remove_prefix(1);
  if (variant != "OFF") {
    if (token.find("OFF") != std::string_view::npos)
      fail(path, lines.line_number(), "unsupported OFF variant " + quoted(token) + " (only 3D ASCII OFF)");
    fail(path, lines.line_number(), "expected the OFF header keyword, found " + quoted(token));
  }
  long long counts[3] = {0, 0, 0};
  int have = 0;
  if (header.next(token)) {
    if (token == "BINARY") fail(path, lines.line_number(), "binary OFF is not supported");
    do {
      if (have == 3) break;
      if (!parse_integer(token, counts[have]) || counts[have] < 0)
        fail(path, lines.line_number(), "header count " + quoted(token) + " is not a non-negative integer");
      ++have;
    } while (header.next(token));
  }
  if (have == 0) {
    if (!next_content_line(line)) fail(path, lines.line_number(), "truncated file: missing the vertex/face counts");
    Tokens t(line);
    while (have < 3 && t.next(token)) {
      if (!parse_integer(token, counts[have]) || counts[have] < 0)
        fail(path, lines.line_number(), "header count " + quoted(token) + " is not a non-negative integer");
      ++have;
    }
  }
  if (have < 2) fail(path, lines.line_number(), "expected the vertex and face counts");
  const long long nv = counts[0], nf = counts[1];
  if (nv == 0 && nf == 0) empty_file(path);
  if (nv > (1LL << 30) || nf > (1LL << 30)) fail(path, lines.line_number(), "vertex or face count too large");
  // Reserved within what the file can hold (a vertex line takes at least 6 bytes, a face line 8), so a huge
  // declared count in a small file ends in "truncated file", not in a huge allocation.
  const size_t bound = (text.size() - lines.position()) / 2;
  Builder b;
  b.xyz.reserve(std::min(size_t(3 * nv), bound));
  b.tris.reserve(std::min(size_t(3 * nf), bound));
  for (long long v = 0; v < nv; ++v) {
    if (!next_content_line(line))
      fail(path, lines.line_number(),
           "truncated file: expected " + std::to_string(nv) + " vertices, found " + std::to_string(v));
    Tokens t(line);
    double p[3];
    int k = 0;
    for (; k < 3 && t.next(token); ++k)
      if (!parse_double(token, p[k]))
        fail(path, lines.line_number(),
             "vertex " + std::to_string(v) + ": coordinate " + quoted(token) + " is not a number");
    if (k < 3)
      fail(path, lines.line_number(),
           "vertex " + std::to_string(v) + ": expected 3 coordinates, found " + std::to_string(k));
    if (!all_finite(p)) fail(path, lines.line_number(), "vertex " + std::to_string(v) + " has a non-finite coordinate");
    b.xyz.insert(b.xyz.end(), p, p + 3);
  }
  std::vector<Index> poly;
  for (long long f = 0; f < nf; ++f) {
    if (!next_content_line(line))
      fail(path, lines.line_number(),
           "truncated file: expected " + std::to_string(nf) + " faces, found " + std::to_string(f));
    const long ln = lines.line_number();
    Tokens t(line);
    long long k;
    t.next(token);
    if (!parse_integer(token, k) || k < 0)
      fail(path, ln, "face " + std::to_string(f) + ": vertex count " + quoted(token) + " is not an integer");
    if (k < 3) fail(path, ln, "face " + std::to_string(f) + " has " + std::to_string(k) + " vertices (at least 3 needed)");
    poly.clear();
    for (long long j = 0; j < k; ++j) {
      long long i;
      if (!t.next(token))
        fail(path, ln, "face " + std::to_string(f) + ": expected " + std::to_string(k) + " vertex indices, found " +
                           std::to_string(j));
      if (!parse_integer(token, i))
        fail(path, ln, "face " + std::to_string(f) + ": " + quoted(token) + " is not a vertex index");
      if (i < 0 || i >= nv)
        fail(path, ln, "face " + std::to_string(f) + " refers to vertex " + std::to_string(i) +
                           ", out of range [0, " + std::to_string(nv) + ")");
      poly.push_back(Index(i));
    }
    b.add_polygon(poly, ln);  // anything after the indices is a colour
  }
  return b.finish();
}

}  // namespace homap::io_detail
