// Reading result.json: the schema of result_writer.cpp, checked key by key. Required keys are read into
// StoredResult; optional ones only need their documented type (the report shows them as they are).
#include <fmt/format.h>

#include <limits>

#include "homap/error.h"
#include "homap/result_format.h"
#include "result_format/json_values.h"

namespace homap {

using format_detail::int_matrix;
using format_detail::json;
using format_detail::key_path;

namespace {

using VertexLoops = std::vector<std::vector<Index>>;

/// n closed vertex sequences; on `s` (when given) every vertex must exist and consecutive ones be adjacent.
VertexLoops read_loops(const json& r, const std::string& key, size_t n, const Surface* s, const std::string& source) {
  const json& loops = r.at(key);
  const std::string where = key_path(source, key);
  if (!loops.is_array() || loops.size() != n)
    throw InputError(where + ": expected " + std::to_string(n) + " loops (2g), got " +
                     (loops.is_array() ? std::to_string(loops.size()) : std::string("no list")));
  VertexLoops out(n);
  for (size_t j = 0; j < n; ++j) {
    if (!loops[j].is_array()) throw InputError(where + ": loop " + std::to_string(j) + " is not a list");
    for (size_t i = 0; i < loops[j].size(); ++i) {
      const json& v = loops[j][i];
      const std::string at = where + " loop " + std::to_string(j) + " position " + std::to_string(i) + ": ";
      if (!v.is_number_integer() || v.get<long long>() < 0 || v.get<long long>() > std::numeric_limits<Index>::max())
        throw InputError(at + v.dump().substr(0, 80) + " is not a vertex index");
      if (s && v.get<long long>() >= s->num_vertices())
        throw InputError(at + v.dump() + " is not a vertex of " + s->source() + " (" +
                         std::to_string(s->num_vertices()) + " vertices)");
      out[j].push_back(Index(v.get<long long>()));
    }
  }
  if (s) check_vertex_loops(*s, out, where);
  return out;
}

/// The viewer reads support, columns[j].{support, agreement, fit} and warnings.
void check_confidence(const json& c, size_t n, const std::string& where) {
  if (!c.is_object() || !c.contains("support") || !c["support"].is_string())
    throw InputError(where + ": expected an object with a string \"support\"");
  if (c.contains("columns")) {
    const json& cols = c["columns"];
    if (!cols.is_array() || cols.size() != n)
      throw InputError(where + ".columns: expected an array of " + std::to_string(n) + " objects");
    for (size_t j = 0; j < n; ++j) {
      const json& col = cols[j];
      const auto number_or_null = [&](const char* k) {
        return col.contains(k) && (col[k].is_number() || col[k].is_null());
      };
      if (!col.is_object() || !col.contains("support") || !col["support"].is_string() || !number_or_null("agreement") ||
          !number_or_null("fit"))
        throw InputError(where + ".columns[" + std::to_string(j) +
                         "]: expected {\"support\": string, \"agreement\": number, \"fit\": number}");
    }
  }
  if (c.contains("warnings")) {
    if (!c["warnings"].is_array()) throw InputError(where + ".warnings: expected an array of strings");
    for (const json& w : c["warnings"])
      if (!w.is_string()) throw InputError(where + ".warnings: expected an array of strings");
  }
}

void check_runner_up(const json& ru, size_t n, const std::string& where) {
  if (ru.is_null()) return;
  if (!ru.is_object() || !ru.contains("cohomology_map") || !ru.contains("objective") || !ru["objective"].is_number())
    throw InputError(where + ": expected null or {\"cohomology_map\", \"objective\"}");
  int_matrix(ru["cohomology_map"], n, where + ".cohomology_map");
  if (ru.contains("homology_map")) int_matrix(ru["homology_map"], n, where + ".homology_map");
  if (ru.contains("differing_columns")) format_detail::column_list(ru["differing_columns"], n, where + ".differing_columns");
}

void check_orientation_evidence(const json& e, size_t n, const std::string& where) {
  if (!e.is_object()) throw InputError(where + ": expected an object");
  if (e.contains("other_cohomology_map") && !e["other_cohomology_map"].is_null())
    int_matrix(e["other_cohomology_map"], n, where + ".other_cohomology_map");
}

/// "meshes": {"a"|"b": {"vertices": int, "faces": int}}; with the meshes given, their sizes must match.
void check_meshes(const json& m, const std::string& where, const Surface* a, const Surface* b) {
  for (const char* side : {"a", "b"}) {
    const bool valid = m.is_object() && m.contains(side) && m[side].is_object() &&
                       m[side].contains("vertices") && m[side]["vertices"].is_number_integer() &&
                       m[side].contains("faces") && m[side]["faces"].is_number_integer();
    if (!valid)
      throw InputError(where + ": expected {\"a\": {\"vertices\": int, \"faces\": int}, \"b\": {...}}");
    const Surface* s = side[0] == 'a' ? a : b;
    const long long vertices = m[side]["vertices"].get<long long>(), faces = m[side]["faces"].get<long long>();
    if (s && (vertices != s->num_vertices() || faces != s->num_faces()))
      throw InputError(fmt::format("{}: the result was computed for a mesh {} with {} vertices and {} faces, but {} "
                                   "has {} vertices and {} faces (are these the meshes the result was computed on?)",
                                   where, side[0] == 'a' ? "A" : "B", vertices, faces, s->source(),
                                   s->num_vertices(), s->num_faces()));
  }
}

StoredResult parse(const json& r, const std::string& src, const Surface* a, const Surface* b) {
  if (!r.is_object()) throw InputError(src + ": expected a JSON object (the result of homap infer)");
  format_detail::check_format(r, kResultFormat, src);
  std::vector<std::string> missing;
  for (const char* key : {"genus", "homology_map", "basis_a", "basis_b"})
    if (!r.contains(key)) missing.push_back(fmt::format("'{}'", key));
  if (missing.size() == 1) throw InputError(src + ": not a homap result: key " + missing[0] + " is missing");
  if (!missing.empty()) {
    std::string list = missing[0];
    for (size_t k = 1; k < missing.size(); ++k) list += ", " + missing[k];
    throw InputError(src + ": not a homap result: keys " + list + " are missing");
  }
  if (!r["genus"].is_number_integer() || r["genus"].get<long long>() < 0 || r["genus"].get<long long>() > 1000)
    throw InputError(key_path(src, "genus") + ": expected a non-negative integer, got " + r["genus"].dump());
  StoredResult out;
  out.source = src;
  out.genus = r["genus"].get<int>();
  for (const Surface* s : {a, b})
    if (s && s->genus() != out.genus)
      throw InputError(src + ": genus " + std::to_string(out.genus) + " but " + (s == a ? "A" : "B") + " (" +
                       s->source() + ") has genus " + std::to_string(s->genus()) +
                       " (are these the meshes the result was computed on?)");
  if (r.contains("meshes")) check_meshes(r["meshes"], key_path(src, "meshes"), a, b);
  const size_t n = 2 * size_t(out.genus);
  out.homology_map = int_matrix(r["homology_map"], n, key_path(src, "homology_map"));
  if (r.contains("cohomology_map")) out.cohomology_map = int_matrix(r["cohomology_map"], n, key_path(src, "cohomology_map"));
  for (const char* key : {"intersection_form_a", "intersection_form_b"})
    if (r.contains(key)) int_matrix(r[key], n, key_path(src, key));
  for (const char* key : {"unconstrained_cohomology_map", "period_matrix"})
    if (r.contains(key)) format_detail::real_matrix(r[key], n, key_path(src, key));
  for (const char* key : {"objective", "lower_bound", "residual_constant", "runner_up_lower_bound"})
    if (r.contains(key) && !r[key].is_number()) throw InputError(key_path(src, key) + ": expected a number");
  if (r.contains("status") && !r["status"].is_string()) throw InputError(key_path(src, "status") + ": expected a string");
  if (r.contains("orientation")) {
    const json& o = r["orientation"];
    if (o != "preserving" && o != "reversing")
      throw InputError(key_path(src, "orientation") + ": expected \"preserving\" or \"reversing\", got " +
                       o.dump().substr(0, 80));
    out.orientation = o == "reversing" ? Orientation::Reversing : Orientation::Preserving;
  }
  if (r.contains("orientation_evidence"))
    check_orientation_evidence(r["orientation_evidence"], n, key_path(src, "orientation_evidence"));
  if (r.contains("runner_up")) check_runner_up(r["runner_up"], n, key_path(src, "runner_up"));
  if (r.contains("uninformative_columns"))
    format_detail::column_list(r["uninformative_columns"], n, key_path(src, "uninformative_columns"));
  if (r.contains("confidence")) check_confidence(r["confidence"], n, key_path(src, "confidence"));
  for (const char* key : {"timings", "map", "settings", "solver", "harmonic_residuals"})
    if (r.contains(key) && !r[key].is_object()) throw InputError(key_path(src, key) + ": expected an object");
  if (r.contains("solver") && r["solver"].contains("gram"))
    format_detail::real_matrix(r["solver"]["gram"], n, key_path(src, "solver") + ".gram");
  out.basis_a = read_loops(r, "basis_a", n, a, src);
  out.basis_b = read_loops(r, "basis_b", n, b, src);
  out.json = r;
  return out;
}

}  // namespace

StoredResult parse_result(const json& doc, const std::string& source) { return parse(doc, source, nullptr, nullptr); }
StoredResult parse_result(const json& doc, const std::string& source, const Surface& a, const Surface& b) {
  return parse(doc, source, &a, &b);
}
StoredResult parse_result_text(std::string_view text, const std::string& source) {
  return parse(parse_json(text, source), source, nullptr, nullptr);
}
StoredResult read_result(const std::string& path) { return parse(read_json_file(path), path, nullptr, nullptr); }
StoredResult read_result(const std::string& path, const Surface& a, const Surface& b) {
  return parse(read_json_file(path), path, &a, &b);
}

}  // namespace homap
