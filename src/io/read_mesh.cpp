// OBJ, OFF and PLY readers. Hand-written (not OpenMesh's readers) so that every error names the file, the
// line and the element; whole-file buffers and std::from_chars keep a 1M-vertex file well under a second.
#include <algorithm>
#include <bit>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <vector>

#include "homap/io.h"
#include "io/text.h"

namespace homap {
namespace io_detail {

std::string read_file_contents(const std::string& path) {
  const std::uintmax_t size = check_input_file(path);
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (!file) throw InputError("cannot open " + path + ": " + std::strerror(errno));
  // Straight into the string's buffer (the size from stat; a file that grew meanwhile is read to its end).
  std::string data(size_t(size), '\0');
  size_t have = std::fread(data.data(), 1, data.size(), file);
  data.resize(have);
  char buffer[1 << 16];
  for (size_t got; (got = std::fread(buffer, 1, sizeof buffer, file)) > 0;) data.append(buffer, got);
  const bool failed = std::ferror(file);
  std::fclose(file);
  if (failed) throw InputError("cannot read " + path + ": read error");
  return data;
}

}  // namespace io_detail

namespace {
using namespace io_detail;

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

[[noreturn]] void empty_file(const std::string& path) {
  throw InputError(path + ": empty file: no vertices and no faces found");
}

// ---------------------------------------------------------------------------------------------- OBJ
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

// ---------------------------------------------------------------------------------------------- OFF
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

// ---------------------------------------------------------------------------------------------- PLY
enum class PlyType { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

bool ply_type(std::string_view name, PlyType& type) {
  static const std::pair<const char*, PlyType> names[] = {
      {"char", PlyType::Int8},     {"int8", PlyType::Int8},      {"uchar", PlyType::UInt8},
      {"uint8", PlyType::UInt8},   {"short", PlyType::Int16},    {"int16", PlyType::Int16},
      {"ushort", PlyType::UInt16}, {"uint16", PlyType::UInt16},  {"int", PlyType::Int32},
      {"int32", PlyType::Int32},   {"uint", PlyType::UInt32},    {"uint32", PlyType::UInt32},
      {"float", PlyType::Float32}, {"float32", PlyType::Float32}, {"double", PlyType::Float64},
      {"float64", PlyType::Float64}};
  for (const auto& [n, t] : names)
    if (name == n) {
      type = t;
      return true;
    }
  return false;
}

size_t ply_size(PlyType t) {
  switch (t) {
    case PlyType::Int8: case PlyType::UInt8: return 1;
    case PlyType::Int16: case PlyType::UInt16: return 2;
    case PlyType::Int32: case PlyType::UInt32: case PlyType::Float32: return 4;
    case PlyType::Float64: return 8;
  }
  return 0;
}

struct PlyProperty {
  std::string name;
  PlyType type = PlyType::Float32;
  bool is_list = false;
  PlyType count_type = PlyType::UInt8;
};

struct PlyElement {
  std::string name;
  long long count = 0;
  long header_line = 0;
  std::vector<PlyProperty> properties;
};

template <class T>
T load(const char* p, bool swap) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, p, sizeof(T));
  if (swap) std::reverse(bytes, bytes + sizeof(T));
  T value;
  std::memcpy(&value, bytes, sizeof(T));
  return value;
}

double load_as_double(const char* p, PlyType t, bool swap) {
  switch (t) {
    case PlyType::Int8: return load<int8_t>(p, swap);
    case PlyType::UInt8: return load<uint8_t>(p, swap);
    case PlyType::Int16: return load<int16_t>(p, swap);
    case PlyType::UInt16: return load<uint16_t>(p, swap);
    case PlyType::Int32: return load<int32_t>(p, swap);
    case PlyType::UInt32: return load<uint32_t>(p, swap);
    case PlyType::Float32: return load<float>(p, swap);
    case PlyType::Float64: return load<double>(p, swap);
  }
  return 0;
}

/// Reads element items value by value, from ASCII lines or binary bytes, with errors naming the item.
class PlyBody {
 public:
  PlyBody(const std::string& path, std::string_view text, size_t start, long header_lines, int format)
      : path_(path), text_(text), lines_(text, start, header_lines), pos_(start), format_(format) {}

  // Starts item `index` of `element`; `found` counts completed items for truncation messages.
  void begin_item(const PlyElement& e, long long index) {
    element_ = &e;
    index_ = index;
    if (format_ != 0) return;
    std::string_view line;
    do {
      if (!lines_.next(line))
        fail(path_, lines_.line_number(), "truncated file: expected " + std::to_string(e.count) + " " + e.name +
                                              " elements, found " + std::to_string(index));
      tokens_ = Tokens(line);
      std::string_view probe;
      Tokens copy = tokens_;
      if (copy.next(probe)) break;  // skip blank lines
    } while (true);
  }

  double value(PlyType t, const std::string& what) {
    if (format_ == 0) {
      std::string_view token;
      if (!tokens_.next(token))
        fail(path_, lines_.line_number(), item() + ": missing value for " + what);
      double v;
      if (!parse_double(token, v))
        fail(path_, lines_.line_number(), item() + ": " + what + " " + quoted(token) + " is not a number");
      return v;
    }
    const size_t n = ply_size(t);
    if (pos_ + n > text_.size())
      throw InputError(path_ + ": byte " + std::to_string(pos_) + ": truncated file: expected " +
                       std::to_string(element_->count) + " " + element_->name + " elements, found " +
                       std::to_string(index_));
    const double v = load_as_double(text_.data() + pos_, t, format_ == 2);
    pos_ += n;
    return v;
  }

  std::string where() const {
    return format_ == 0 ? path_ + ":" + std::to_string(lines_.line_number()) + ": "
                        : path_ + ": byte " + std::to_string(pos_) + ": ";
  }
  long line() const { return format_ == 0 ? lines_.line_number() : 0; }
  std::string item() const { return element_->name + " " + std::to_string(index_); }

 private:
  const std::string& path_;
  std::string_view text_;
  LineCursor lines_;
  Tokens tokens_{""};
  size_t pos_;
  int format_;  // 0 ascii, 1 binary little endian, 2 binary big endian (after host adjustment: 2 = swap)
  const PlyElement* element_ = nullptr;
  long long index_ = 0;
};

MeshArrays read_ply(const std::string& path, std::string_view text) {
  if (text.empty()) empty_file(path);
  LineCursor lines(text);
  std::string_view line, token;
  if (!lines.next(line) || line != "ply") fail(path, 1, "expected the PLY magic line 'ply'");
  int format = -1;
  std::vector<PlyElement> elements;
  bool ended = false;
  while (!ended && lines.next(line)) {
    const long ln = lines.line_number();
    Tokens t(line);
    if (!t.next(token)) continue;
    if (token == "comment" || token == "obj_info") continue;
    if (token == "format") {
      t.next(token);
      if (token == "ascii") format = 0;
      else if (token == "binary_little_endian") format = 1;
      else if (token == "binary_big_endian") format = 2;
      else fail(path, ln, "unknown PLY format " + quoted(token));
    } else if (token == "element") {
      PlyElement e;
      std::string_view count;
      if (!t.next(token) || !t.next(count) || !parse_integer(count, e.count) || e.count < 0)
        fail(path, ln, "malformed element declaration");
      e.name = std::string(token);
      e.header_line = ln;
      elements.push_back(std::move(e));
    } else if (token == "property") {
      if (elements.empty()) fail(path, ln, "property declared before any element");
      PlyProperty p;
      t.next(token);
      if (token == "list") {
        p.is_list = true;
        if (!t.next(token) || !ply_type(token, p.count_type)) fail(path, ln, "unknown list count type " + quoted(token));
        if (p.count_type == PlyType::Float32 || p.count_type == PlyType::Float64)
          fail(path, ln, "list count type must be an integer type");
        if (!t.next(token) || !ply_type(token, p.type)) fail(path, ln, "unknown list item type " + quoted(token));
      } else if (!ply_type(token, p.type)) {
        fail(path, ln, "unknown property type " + quoted(token));
      }
      if (!t.next(token)) fail(path, ln, "property without a name");
      p.name = std::string(token);
      elements.back().properties.push_back(std::move(p));
    } else if (token == "end_header") {
      ended = true;
    } else {
      fail(path, ln, "unexpected header line " + quoted(line));
    }
  }
  if (!ended) fail(path, lines.line_number(), "truncated header: no end_header line");
  if (format < 0) fail(path, lines.line_number(), "the header has no format line");
  // Host is little endian on every supported platform; big-endian files need byte swaps.
  static_assert(std::endian::native == std::endian::little, "PLY byte order assumes a little-endian host");

  // Reserved within what the body can hold (a value takes at least one byte), so a huge declared count in a
  // small file ends in "truncated file", not in a huge allocation.
  const size_t bound = text.size() - lines.position();
  Builder b;
  b.record_lines = format == 0;
  PlyBody body(path, text, lines.position(), lines.line_number(), format);
  bool have_vertices = false;
  long long num_faces = 0;
  std::vector<Index> poly;
  for (const PlyElement& e : elements) {
    const bool is_vertex = e.name == "vertex", is_face = e.name == "face";
    if ((is_vertex || is_face) && e.count > (1LL << 31) - 1)
      fail(path, e.header_line, "element " + e.name + " " + std::to_string(e.count) + ": more than 2^31 - 1");
    int xyz_slot[3] = {-1, -1, -1}, index_list = -1;
    for (size_t i = 0; i < e.properties.size(); ++i) {
      const PlyProperty& p = e.properties[i];
      if (is_vertex && !p.is_list)
        for (int c = 0; c < 3; ++c)
          if (p.name == std::string(1, char('x' + c))) xyz_slot[c] = int(i);
      if (is_face && p.is_list && (p.name == "vertex_indices" || p.name == "vertex_index")) index_list = int(i);
    }
    if (is_vertex) {
      if (xyz_slot[0] < 0 || xyz_slot[1] < 0 || xyz_slot[2] < 0)
        fail(path, e.header_line, "the vertex element lacks an x, y or z property");
      have_vertices = true;
      b.xyz.reserve(std::min(size_t(3 * e.count), bound));
    }
    if (is_face) {
      if (index_list < 0) fail(path, e.header_line, "the face element lacks a vertex_indices list property");
      if (!have_vertices) fail(path, e.header_line, "the face element precedes the vertex element");
      num_faces = e.count;
      b.tris.reserve(std::min(size_t(3 * e.count), bound));
    }
    for (long long item = 0; item < e.count && !e.properties.empty(); ++item) {
      body.begin_item(e, item);
      double p[3] = {0, 0, 0};
      for (size_t i = 0; i < e.properties.size(); ++i) {
        const PlyProperty& prop = e.properties[i];
        if (!prop.is_list) {
          const double v = body.value(prop.type, prop.name);
          for (int c = 0; c < 3; ++c)
            if (xyz_slot[c] == int(i)) p[c] = v;
          continue;
        }
        const double count = body.value(prop.count_type, prop.name + " count");
        if (count < 0 || count != std::floor(count))
          throw InputError(body.where() + body.item() + ": invalid list length " + std::to_string(count));
        const bool indices = int(i) == index_list;
        if (indices) poly.clear();
        for (long long j = 0; j < (long long)count; ++j) {
          const double v = body.value(prop.type, prop.name);
          if (!indices) continue;
          if (v < 0 || v >= double(b.num_vertices()) || v != std::floor(v))
            throw InputError(body.where() + "face " + std::to_string(item) + " refers to vertex " +
                             std::to_string(v).substr(0, std::to_string(v).find('.')) + ", out of range [0, " +
                             std::to_string(b.num_vertices()) + ")");
          poly.push_back(Index(v));
        }
        if (indices && poly.size() < 3)
          throw InputError(body.where() + "face " + std::to_string(item) + " has " + std::to_string(poly.size()) +
                           " vertices (at least 3 needed)");
      }
      if (is_vertex) {
        if (!all_finite(p)) throw InputError(body.where() + "vertex " + std::to_string(item) + " has a non-finite coordinate");
        b.xyz.insert(b.xyz.end(), p, p + 3);
      }
      if (is_face) b.add_polygon(poly, body.line());
    }
  }
  if (b.num_vertices() == 0 && num_faces == 0) empty_file(path);
  return b.finish();
}

}  // namespace

MeshArrays read_mesh_arrays(const std::string& path) {
  const std::string ext = lowercase_extension(path);
  if (ext != ".obj" && ext != ".off" && ext != ".ply")
    throw InputError(path + ": unknown mesh format '" + ext + "' (expected .obj, .off or .ply)");
  const std::string contents = read_file_contents(path);
  const std::string_view text = skip_byte_order_mark(contents);
  if (ext == ".obj") return read_obj(path, text);
  if (ext == ".off") return read_off(path, text);
  return read_ply(path, text);
}

Surface read_surface(const std::string& path) {
  MeshArrays arrays = read_mesh_arrays(path);
  const std::vector<int> face_line = std::move(arrays.face_line);
  try {
    return Surface(std::move(arrays.V), std::move(arrays.F), path);
  } catch (const InputError& e) {
    // Surface names triangles by index; for text formats also say which file line the triangle came from.
    const std::string message = e.what();
    const auto digit = [&](size_t i) { return i < message.size() && message[i] >= '0' && message[i] <= '9'; };
    size_t at = message.find("face ");  // the first "face <number>"
    while (at != std::string::npos && !digit(at + 5)) at = message.find("face ", at + 1);
    if (!face_line.empty() && at != std::string::npos) {
      size_t end = at + 5;
      while (digit(end)) ++end;
      const std::string number = message.substr(at + 5, end - at - 5);
      const size_t f = number.size() < 10 ? std::stoul(number) : face_line.size();
      if (f < face_line.size()) throw InputError(message + " [face " + number + " is on line " +
                                                 std::to_string(face_line[f]) + "]");
    }
    throw;
  }
}

}  // namespace homap
