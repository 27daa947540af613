#include "result_format/json_values.h"

#include <climits>
#include <cmath>
#include <fstream>
#include <sstream>

#include "homap/error.h"
#include "homap/io.h"
#include "homap/result_format.h"

namespace homap {
namespace format_detail {

std::string key_path(const std::string& source, const std::string& key) { return source + ": key '" + key + "'"; }

namespace {

// Shape first (every row before allocating), then the entries.
void check_square(const json& m, size_t n, const std::string& where) {
  if (!m.is_array() || m.size() != n)
    throw InputError(where + ": expected a " + std::to_string(n) + " x " + std::to_string(n) + " matrix");
  for (size_t i = 0; i < n; ++i)
    if (!m[i].is_array() || m[i].size() != n)
      throw InputError(where + ": row " + std::to_string(i) + " is not a list of " + std::to_string(n) + " numbers");
}

std::string entry(size_t i, size_t j) { return "entry (" + std::to_string(i) + ", " + std::to_string(j) + ")"; }

}  // namespace

MatrixXi int_matrix(const json& m, size_t n, const std::string& where) {
  check_square(m, n, where);
  MatrixXi out(static_cast<Index>(n), static_cast<Index>(n));
  for (size_t i = 0; i < n; ++i)
    for (size_t j = 0; j < n; ++j) {
      const json& x = m[i][j];
      if (!x.is_number_integer()) throw InputError(where + ": " + entry(i, j) + " is not an integer");
      // Unsigned values beyond LLONG_MAX read as negative long long: compare as unsigned first.
      if ((x.is_number_unsigned() && x.get<unsigned long long>() > unsigned(INT_MAX)) || x.get<long long>() > INT_MAX ||
          x.get<long long>() < INT_MIN)
        throw InputError(where + ": " + entry(i, j) + " is beyond the range of a 32-bit integer");
      out(Index(i), Index(j)) = x.get<int>();
    }
  return out;
}

Eigen::MatrixXd real_matrix(const json& m, size_t n, const std::string& where) {
  check_square(m, n, where);
  Eigen::MatrixXd out(static_cast<Index>(n), static_cast<Index>(n));
  for (size_t i = 0; i < n; ++i)
    for (size_t j = 0; j < n; ++j) {
      const json& x = m[i][j];
      if (!(x.is_number() && std::isfinite(x.get<double>())))
        throw InputError(where + ": " + entry(i, j) + " is not a finite number");
      out(Index(i), Index(j)) = x.get<double>();
    }
  return out;
}

std::vector<int> column_list(const json& v, size_t n, const std::string& where) {
  if (!v.is_array()) throw InputError(where + ": expected a list of column indices");
  std::vector<int> out;
  for (size_t k = 0; k < v.size(); ++k) {
    if (!v[k].is_number_integer() || v[k].get<long long>() < 0 || v[k].get<long long>() >= (long long)n)
      throw InputError(where + ": item " + std::to_string(k) + " = " + v[k].dump() + " is not a column index in [0, " +
                       std::to_string(n) + ")");
    out.push_back(v[k].get<int>());
  }
  return out;
}

void check_format(const json& doc, std::string_view format, const std::string& source) {
  const bool has_format = doc.contains("format"), has_version = doc.contains("version");
  if (has_format && doc["format"] != std::string(format))
    throw InputError(key_path(source, "format") + ": expected \"" + std::string(format) + "\", got " +
                     doc["format"].dump().substr(0, 80));
  if (has_format != has_version)
    throw InputError(key_path(source, has_format ? "version" : "format") +
                     " is missing (files carry both \"format\" and \"version\", or neither)");
  if (has_version) {
    const json& v = doc["version"];
    if (!v.is_number_integer() || v.get<long long>() < 1)
      throw InputError(key_path(source, "version") + ": expected a positive integer, got " + v.dump().substr(0, 80));
    if (v.get<long long>() > kFormatVersion)
      throw InputError(key_path(source, "version") + ": version " + v.dump() + " of " + std::string(format) +
                       " is newer than this homap reads (" + std::to_string(kFormatVersion) + ")");
  }
}

}  // namespace format_detail

nlohmann::json parse_json(std::string_view text, const std::string& source) {
  constexpr int kMaxDepth = 64;  // the deepest homap file nests 4 levels; 1e5 levels would be a stack hazard
  struct TooDeep {};
  try {
    return nlohmann::json::parse(text, [](int depth, nlohmann::json::parse_event_t, nlohmann::json&) {
      if (depth > kMaxDepth) throw TooDeep{};
      return true;
    });
  } catch (const TooDeep&) {
    throw InputError(source + ": invalid JSON: nested deeper than " + std::to_string(kMaxDepth) + " levels");
  } catch (const nlohmann::json::exception& e) {
    std::string what = e.what();
    if (what.size() > 200) what = what.substr(0, 200) + "...";  // e.g. a 100000-digit number
    throw InputError(source + ": invalid JSON: " + what);
  }
}

nlohmann::json read_json_file(const std::string& path) {
  check_input_file(path);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(path + ": cannot read file");
  return parse_json(text.str(), path);
}

void check_vertex_loops(const Surface& s, const std::vector<std::vector<Index>>& loops, const std::string& what) {
  for (size_t j = 0; j < loops.size(); ++j) {
    const auto& loop = loops[j];
    const std::string where = what + " loop " + std::to_string(j);
    if (loop.size() < 2)
      throw InputError(where + ": a closed loop needs at least 2 vertices, got " + std::to_string(loop.size()));
    for (size_t i = 0; i < loop.size(); ++i)
      if (loop[i] < 0 || loop[i] >= s.num_vertices())
        throw InputError(where + " position " + std::to_string(i) + ": vertex " + std::to_string(loop[i]) +
                         " out of range (mesh " + s.source() + " has " + std::to_string(s.num_vertices()) +
                         " vertices)");
    for (size_t i = 0; i < loop.size(); ++i) {
      const Index u = loop[i], v = loop[(i + 1) % loop.size()];
      if (s.find_halfedge(u, v) < 0)
        throw InputError(where + " position " + std::to_string(i) + ": vertices " + std::to_string(u) + " and " +
                         std::to_string(v) + " are not adjacent on " + s.source() +
                         " (is this the mesh the loops were computed on?)");
    }
  }
}

}  // namespace homap
