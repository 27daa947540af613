// The HTML report: one self-contained file = a JSON metadata block (result + palette + sizes), the geometry and
// any fields as base64 little-endian Float32/Uint32/Int32 arrays in <script type="application/octet-stream">
// blocks, and the viewer bundle (three.js + OrbitControls + viewer.js), inlined at build time (report/viewer/).
#include <bit>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <ostream>

#include "homap/error.h"
#include "homap/io.h"
#include "homap/report.h"
#include "homap/result_format.h"
#include "report/blobs.h"
#include "report/overlays.h"

namespace homap {
namespace report_detail {
extern const char* const kViewerScript;
extern const std::size_t kViewerScriptSize;
}  // namespace report_detail

std::string_view report_viewer_script() {
  return {report_detail::kViewerScript, report_detail::kViewerScriptSize};
}

namespace {

using nlohmann::json;

/// Streams bytes as base64 (RFC 4648, padded), in blocks so a 1M-face mesh never exists twice as text.
void write_base64(std::ostream& out, const unsigned char* data, size_t n) {
  static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  constexpr size_t kBlock = 3 * 16384;
  std::string text;
  text.reserve(kBlock / 3 * 4);
  for (size_t start = 0; start < n; start += kBlock) {
    const size_t end = std::min(n, start + kBlock);
    text.clear();
    size_t i = start;
    for (; i + 3 <= end; i += 3) {
      const unsigned w = (unsigned(data[i]) << 16) | (unsigned(data[i + 1]) << 8) | data[i + 2];
      text += kAlphabet[w >> 18];
      text += kAlphabet[(w >> 12) & 63];
      text += kAlphabet[(w >> 6) & 63];
      text += kAlphabet[w & 63];
    }
    if (i < end) {  // only in the last block, since kBlock is a multiple of 3
      const unsigned w = (unsigned(data[i]) << 16) | (i + 1 < end ? unsigned(data[i + 1]) << 8 : 0u);
      text += kAlphabet[w >> 18];
      text += kAlphabet[(w >> 12) & 63];
      text += i + 1 < end ? kAlphabet[(w >> 6) & 63] : '=';
      text += '=';
    }
    out.write(text.data(), std::streamsize(text.size()));
  }
}

using report_detail::Blobs;

void validate_field(const ReportField& field, size_t j, const Surface& a, const Surface& b) {
  const std::string what = "report: field " + std::to_string(j) + (field.name.empty() ? "" : " (" + field.name + ")");
  if (field.name.empty()) throw InputError(what + " has no name");
  if (field.n != 1 && field.n != 2 && field.n != 4)
    throw InputError(what + ": n = " + std::to_string(field.n) + ", expected 1 (vectors), 2 (lines) or 4 (crosses)");
  if (field.vectors_a.rows() == 0 && field.vectors_b.rows() == 0)
    throw InputError(what + " has vectors on neither side");
  for (const auto& [vectors, index, s, name] : {std::tuple{&field.vectors_a, &field.index_a, &a, "A"},
                                                std::tuple{&field.vectors_b, &field.index_b, &b, "B"}}) {
    if (vectors->rows() != 0 && vectors->rows() != s->num_faces())
      throw InputError(what + " has " + std::to_string(vectors->rows()) + " vectors on " + name + " but " +
                       s->source() + " has " + std::to_string(s->num_faces()) + " faces");
    for (Index f = 0; f < vectors->rows(); ++f)
      if (!vectors->row(f).allFinite())
        throw InputError(what + ": the vector of face " + std::to_string(f) + " on " + name + " is not finite");
    if (index->size() == 0) continue;
    if (vectors->rows() == 0) throw InputError(what + " has singularities on " + name + " but no vectors there");
    if (index->size() != s->num_vertices())
      throw InputError(what + " has " + std::to_string(index->size()) + " vertex indices on " + name + " but " +
                       s->source() + " has " + std::to_string(s->num_vertices()) + " vertices");
  }
}

/// Checks that the result fits the meshes (result_format.h) and that the optional inputs fit too.
void validate(const ReportInputs& in) {
  if (!in.a || !in.b) throw InputError("report: both surfaces A and B are required");
  const StoredResult result = parse_result(in.result, in.result_source, *in.a, *in.b);
  const size_t n = 2 * size_t(result.genus);
  if (!in.image_cycles_b.empty()) {
    if (in.image_cycles_b.size() != n)
      throw InputError("report: " + std::to_string(in.image_cycles_b.size()) + " image cycles on B given, expected " +
                       std::to_string(n) + " (one per basis cycle of A)");
    check_vertex_loops(*in.b, in.image_cycles_b, "report: image cycle on B,");
  }
  if (!in.samples_a.empty() && !in.samples_b.empty() && in.samples_a.size() != in.samples_b.size())
    throw InputError("report: " + std::to_string(in.samples_a.size()) + " samples on A but " +
                     std::to_string(in.samples_b.size()) + " on B (they are pairs)");
  for (const auto* samples : {&in.samples_a, &in.samples_b})
    for (size_t i = 0; i < samples->size(); ++i)
      if (!(*samples)[i].allFinite())
        throw InputError(std::string("report: sample ") + std::to_string(i) + " on " +
                         (samples == &in.samples_a ? "A" : "B") + " is not finite");
  for (const auto& [p, s, name] : {std::tuple{&in.potentials_a, in.a, "A"}, std::tuple{&in.potentials_b, in.b, "B"}}) {
    if (p->size() == 0) continue;
    if (p->rows() != s->num_vertices())
      throw InputError(std::string("report: potentials on ") + name + " have " + std::to_string(p->rows()) +
                       " rows but " + s->source() + " has " + std::to_string(s->num_vertices()) + " vertices");
    for (Eigen::Index j = 0; j < p->cols(); ++j)
      for (Eigen::Index v = 0; v < p->rows(); ++v)
        if (std::isinf((*p)(v, j)))
          throw InputError(std::string("report: potential ") + std::to_string(j) + " on " + name +
                           " is infinite at vertex " + std::to_string(v));
  }
  if (in.potentials_a.size() && in.potentials_b.size() && in.potentials_a.cols() != in.potentials_b.cols())
    throw InputError("report: " + std::to_string(in.potentials_a.cols()) + " potentials on A but " +
                     std::to_string(in.potentials_b.cols()) + " on B (column j on A is carried to column j on B)");
  for (size_t j = 0; j < in.fields.size(); ++j) validate_field(in.fields[j], j, *in.a, *in.b);
  report_detail::validate_overlays(in);
}

json surface_meta(const Surface& s, const std::vector<Eigen::Vector3d>& samples, const Eigen::MatrixXd& potentials,
                  Blobs& blobs) {
  std::vector<float> positions(size_t(s.num_vertices()) * 3);
  for (Index v = 0; v < s.num_vertices(); ++v)
    for (int c = 0; c < 3; ++c) positions[3 * size_t(v) + c] = float(s.V()(v, c));
  std::vector<std::uint32_t> faces(size_t(s.num_faces()) * 3);
  for (Index f = 0; f < s.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) faces[3 * size_t(f) + k] = std::uint32_t(s.F()(f, k));
  json meta = {{"name", s.source()},
               {"vertices", s.num_vertices()},
               {"faces", s.num_faces()},
               {"positions", blobs.add(std::move(positions), "f32")},
               {"triangles", blobs.add(std::move(faces), "u32")},
               {"samples", nullptr},
               {"potentials", nullptr},
               {"potential_count", potentials.size() ? potentials.cols() : 0}};
  if (!samples.empty()) {
    std::vector<float> points;
    points.reserve(samples.size() * 3);
    for (const auto& p : samples)
      for (int c = 0; c < 3; ++c) points.push_back(float(p[c]));
    meta["samples"] = blobs.add(std::move(points), "f32");
  }
  if (potentials.size()) {  // column-major: potential j is contiguous
    std::vector<float> values(size_t(potentials.size()));
    for (Eigen::Index j = 0; j < potentials.cols(); ++j)
      for (Eigen::Index v = 0; v < potentials.rows(); ++v)
        values[size_t(j * potentials.rows() + v)] = float(potentials(v, j));
    meta["potentials"] = blobs.add(std::move(values), "f32");
  }
  return meta;
}

/// One side of a field: its per-face vectors and its singular vertices as (vertex, index numerator) pairs.
json field_side_meta(const MatrixX3d& vectors, const Eigen::VectorXi& index, Blobs& blobs) {
  if (vectors.rows() == 0) return nullptr;
  std::vector<float> values(size_t(vectors.rows()) * 3);
  for (Index f = 0; f < vectors.rows(); ++f)
    for (int c = 0; c < 3; ++c) values[3 * size_t(f) + c] = float(vectors(f, c));
  std::vector<std::int32_t> singular;
  for (Index v = 0; v < index.size(); ++v)
    if (index[v] != 0) {
      singular.push_back(std::int32_t(v));
      singular.push_back(index[v]);
    }
  const size_t count = singular.size() / 2;
  return {{"vectors", blobs.add(std::move(values), "f32")},
          {"singularities", count ? blobs.add(std::move(singular), "i32") : json(nullptr)},
          {"singularity_count", count}};
}

json fields_meta(const std::vector<ReportField>& fields, Blobs& blobs) {
  json list = json::array();
  for (const ReportField& f : fields)
    list.push_back({{"name", f.name},
                    {"n", f.n},
                    {"a", field_side_meta(f.vectors_a, f.index_a, blobs)},
                    {"b", field_side_meta(f.vectors_b, f.index_b, blobs)}});
  return list;
}

/// JSON inside <script>: "</" must not appear literally (it could close the element); "<\/" is the same JSON.
std::string script_safe(std::string text) {
  std::string out;
  out.reserve(text.size());
  for (size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '<' && i + 1 < text.size() && text[i + 1] == '/') {
      out += "<\\/";
      ++i;
    } else {
      out += text[i];
    }
  }
  return out;
}

std::string html_escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '&': out += "&amp;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string file_name(const std::string& path) { return std::filesystem::path(path).filename().string(); }

}  // namespace

void write_report_html(std::ostream& out, const ReportInputs& in) {
  validate(in);
  const int g = in.result["genus"].get<int>();
  Blobs blobs;
  json palette = json::array();
  for (int j = 0; j < std::max(2 * g, report_detail::curve_palette_size(in)); ++j) {
    const auto c = cycle_color(j);
    palette.push_back({c[0], c[1], c[2]});
  }
  json image_cycles = nullptr;
  if (!in.image_cycles_b.empty()) image_cycles = in.image_cycles_b;
  const std::string title =
      in.title.empty() ? "homap: " + file_name(in.a->source()) + " \u2192 " + file_name(in.b->source()) : in.title;
  json meta = {{"format", "homap-report-1"},
                     {"title", title},
                     {"result_source", in.result_source},
                     {"result", in.result},
                     {"palette", palette},
                     {"a", surface_meta(*in.a, in.samples_a, in.potentials_a, blobs)},
                     {"b", surface_meta(*in.b, in.samples_b, in.potentials_b, blobs)},
                     {"image_cycles_b", image_cycles}};
  // Only reports that have them carry these keys (a report without fields is the same as before they existed).
  if (!in.fields.empty()) meta["fields"] = fields_meta(in.fields, blobs);
  report_detail::add_overlays_meta(in, meta, blobs);
  if (!in.samples_label.empty() || !in.potentials_note.empty())
    meta["labels"] = {{"samples", in.samples_label}, {"potentials", in.potentials_note}};
  out << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      << "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
      << "<title>" << html_escape(title) << "</title>\n</head>\n<body>\n"
      << "<noscript>This homap report needs JavaScript and WebGL.</noscript>\n"
      << "<script type=\"application/json\" id=\"homap-meta\">" << script_safe(meta.dump()) << "</script>\n";
  for (const auto& blob : blobs.list) {
    out << "<script type=\"application/octet-stream\" id=\"" << blob.id << "\" data-dtype=\"" << blob.dtype << "\">";
    write_base64(out, blob.bytes.data(), blob.bytes.size());
    out << "</script>\n";
  }
  out << "<script>\n" << report_viewer_script() << "\n</script>\n</body>\n</html>\n";
  if (!out) throw std::runtime_error("report: writing the HTML failed");
}

void write_report_html(const std::string& path, const ReportInputs& inputs) {
  validate(inputs);  // before creating any file
  write_atomically(path, [&](std::ostream& out) { write_report_html(out, inputs); }, true);
}

}  // namespace homap
