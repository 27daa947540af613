// Field files: 1-forms (one value per edge, or `i j value` lines), per-face angles or vectors, PLY with per-face
// vectors. Errors name the file and line.
#include <fmt/format.h>

#include <ostream>
#include <string>
#include <vector>

#include "homap/error.h"
#include "homap/fields.h"
#include "homap/io.h"
#include "io/text.h"

namespace homap {
namespace {

struct Row {
  long line;
  std::vector<double> values;
};

std::vector<Row> read_rows(const std::string& path) {
  using namespace io_detail;
  check_input_file(path);
  const std::string contents = read_file_contents(path);
  LineCursor lines(skip_byte_order_mark(contents));
  std::string_view line, token;
  std::vector<Row> rows;
  while (lines.next(line)) {
    const size_t hash = line.find('#');
    if (hash != std::string_view::npos) line = line.substr(0, hash);
    Tokens tokens(line);
    Row row{long(lines.line_number()), {}};
    while (tokens.next(token)) {
      double x;
      if (!parse_double(token, x)) fail(path, row.line, quoted(token) + " is not a number");
      if (!std::isfinite(x)) fail(path, row.line, quoted(token) + " is not finite");
      row.values.push_back(x);
    }
    if (!row.values.empty()) rows.push_back(std::move(row));
  }
  if (rows.empty()) throw InputError(path + ": empty file: no values found");
  return rows;
}

}  // namespace

Eigen::VectorXd read_edge_form(const std::string& path, const Surface& s) {
  const std::vector<Row> rows = read_rows(path);
  const size_t columns = rows[0].values.size();
  if (columns != 1 && columns != 3)
    io_detail::fail(path, rows[0].line, "expected one value per line (homap's edge order) or `i j value`, got " +
                                            std::to_string(columns) + " numbers");
  Eigen::VectorXd form(s.num_edges());
  if (columns == 1) {
    for (const Row& r : rows)
      if (r.values.size() != 1) io_detail::fail(path, r.line, "expected one value (as line " + std::to_string(rows[0].line) + ")");
    if (Index(rows.size()) != s.num_edges())
      throw InputError(fmt::format("{}: {} values, but {} has {} edges (one value per edge, in homap's edge order)",
                                   path, rows.size(), s.source(), s.num_edges()));
    for (Index e = 0; e < s.num_edges(); ++e) form[e] = rows[size_t(e)].values[0];
    return form;
  }
  std::vector<long> seen(size_t(s.num_edges()), 0);
  for (const Row& r : rows) {
    if (r.values.size() != 3) io_detail::fail(path, r.line, "expected `i j value`");
    const double fi = r.values[0], fj = r.values[1];
    if (fi != std::round(fi) || fj != std::round(fj) || fi < 0 || fj < 0 || fi >= s.num_vertices() ||
        fj >= s.num_vertices())
      io_detail::fail(path, r.line, fmt::format("`{} {}` are not two vertex indices of {} (0..{})", fi, fj,
                                                s.source(), s.num_vertices() - 1));
    const Index h = s.find_halfedge(Index(fi), Index(fj));
    if (h < 0) io_detail::fail(path, r.line, fmt::format("vertices {} and {} are not joined by an edge", fi, fj));
    const Index e = s.edge(h);
    if (seen[size_t(e)])
      io_detail::fail(path, r.line, fmt::format("edge {}-{} was already given on line {}", fi, fj, seen[size_t(e)]));
    seen[size_t(e)] = r.line;
    form[e] = s.sign(h) * r.values[2];
  }
  for (Index e = 0; e < s.num_edges(); ++e)
    if (!seen[size_t(e)])
      throw InputError(fmt::format("{}: edge {}-{} has no value (every edge must be given once)", path, s.E()(e, 0),
                                   s.E()(e, 1)));
  return form;
}

void write_edge_form(const std::string& path, const Surface& s, const Eigen::VectorXd& form) {
  write_atomically(path, [&](std::ostream& out) {
    out << "# 1-form: i j value (the value on the edge from vertex i to vertex j)\n";
    for (Index e = 0; e < s.num_edges(); ++e) out << fmt::format("{} {} {}\n", s.E()(e, 0), s.E()(e, 1), form[e]);
  });
}

FaceFieldFile read_face_field(const std::string& path, const Surface& s) {
  const std::vector<Row> rows = read_rows(path);
  FaceFieldFile out;
  out.columns = int(rows[0].values.size());
  if (out.columns != 1 && out.columns != 3)
    io_detail::fail(path, rows[0].line, "expected one angle or three vector components per line, got " +
                                            std::to_string(out.columns) + " numbers");
  if (Index(rows.size()) != s.num_faces())
    throw InputError(fmt::format("{}: {} rows, but {} has {} faces (one row per face)", path, rows.size(), s.source(),
                                 s.num_faces()));
  out.values.resize(s.num_faces(), out.columns);
  for (Index f = 0; f < s.num_faces(); ++f) {
    const Row& r = rows[size_t(f)];
    if (int(r.values.size()) != out.columns)
      io_detail::fail(path, r.line, fmt::format("face {}: {} numbers, expected {} as on line {}", f, r.values.size(),
                                                out.columns, rows[0].line));
    for (int c = 0; c < out.columns; ++c) out.values(f, c) = r.values[size_t(c)];
  }
  return out;
}

void write_face_rows(const std::string& path, const Eigen::MatrixXd& rows, const std::string& header) {
  write_atomically(path, [&](std::ostream& out) {
    size_t start = 0;
    while (start < header.size()) {
      const size_t end = header.find('\n', start);
      out << "# " << header.substr(start, end == std::string::npos ? std::string::npos : end - start) << "\n";
      if (end == std::string::npos) break;
      start = end + 1;
    }
    for (Index f = 0; f < rows.rows(); ++f) {
      for (Index c = 0; c < rows.cols(); ++c) out << (c ? " " : "") << fmt::format("{}", rows(f, c));
      out << "\n";
    }
  });
}

void write_face_field_ply(const std::string& path, const Surface& s, const MatrixX3d& vectors,
                          const Eigen::VectorXi& vertex_index) {
  if (vectors.rows() != s.num_faces()) throw InputError("write_face_field_ply: one vector per face needed");
  const bool with_index = vertex_index.size() > 0;
  write_atomically(path, [&](std::ostream& out) {
    out << "ply\nformat ascii 1.0\ncomment homap field: per-face vector (vx, vy, vz)"
        << (with_index ? "; per-vertex singularity index in units of 1/n" : "") << "\n";
    out << "element vertex " << s.num_vertices() << "\nproperty double x\nproperty double y\nproperty double z\n";
    if (with_index) out << "property int index\n";
    out << "element face " << s.num_faces() << "\nproperty list uchar int vertex_indices\n"
        << "property double vx\nproperty double vy\nproperty double vz\nend_header\n";
    for (Index v = 0; v < s.num_vertices(); ++v) {
      out << fmt::format("{} {} {}", s.V()(v, 0), s.V()(v, 1), s.V()(v, 2));
      if (with_index) out << " " << vertex_index[v];
      out << "\n";
    }
    for (Index f = 0; f < s.num_faces(); ++f)
      out << fmt::format("3 {} {} {} {} {} {}\n", s.F()(f, 0), s.F()(f, 1), s.F()(f, 2), vectors(f, 0), vectors(f, 1),
                         vectors(f, 2));
  });
}

std::vector<Index> nearest_corners(const Surface& b, const std::vector<Index>& face,
                                   const std::vector<Eigen::Vector2d>& uv) {
  if (face.size() != uv.size()) throw InputError("nearest_corners: face and uv differ in length");
  std::vector<Index> out(face.size(), -1);
  for (size_t i = 0; i < face.size(); ++i) {
    const Index f = face[i];
    if (f < 0) continue;
    if (f >= b.num_faces()) throw InputError("point " + std::to_string(i) + ": face " + std::to_string(f) + " out of range");
    const Eigen::Vector3d p0 = b.position(b.F()(f, 0)), p1 = b.position(b.F()(f, 1)), p2 = b.position(b.F()(f, 2));
    const Eigen::Vector3d x = (1 - uv[i][0] - uv[i][1]) * p0 + uv[i][0] * p1 + uv[i][1] * p2;
    int best = 0;
    double best_distance = (x - p0).squaredNorm();
    for (int k = 1; k < 3; ++k) {
      const double d = (x - b.position(b.F()(f, k))).squaredNorm();
      if (d < best_distance) best = k, best_distance = d;
    }
    out[i] = b.F()(f, best);
  }
  return out;
}

}  // namespace homap
