// PLY, ASCII and binary (either byte order): vertex x/y/z and face vertex_indices lists; other elements and
// properties are skipped by their declared sizes.
#include <bit>
#include <cstring>
#include <vector>

#include "io/mesh_readers.h"

namespace homap::io_detail {

namespace {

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

}  // namespace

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

}  // namespace homap::io_detail
