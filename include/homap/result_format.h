#pragma once
// The JSON files homap writes and reads back, in one place (docs/result-format.md): result.json of
// `homap infer` (format "homap-result") and the output of `homap solve` (format "homap-solve"), each with a
// schema version, and the instance `homap solve` reads. Every reader throws InputError naming the source
// (a file path), the key and what is wrong; none crashes on hostile input.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "homap/infer.h"
#include "homap/matching.h"
#include "homap/surface.h"

namespace homap {

inline constexpr std::string_view kResultFormat = "homap-result";
inline constexpr std::string_view kSolveFormat = "homap-solve";
/// The version both formats carry. Readers accept it, and files without "format" and "version" (written before
/// the schema was versioned, same keys); a newer version is refused rather than misread.
inline constexpr int kFormatVersion = 1;

// ---- result.json -------------------------------------------------------------------------------------------

/// The result as result.json text.
std::string result_json(const InferResult& result, const Surface& a, const Surface& b);

/// A result.json read and checked against the schema: genus, homology_map (2g x 2g integers), basis_a and
/// basis_b (2g closed vertex sequences each) are required; every other documented key that is present has its
/// documented type and shape.
struct StoredResult {
  std::string source;     ///< prefixes error messages
  nlohmann::json json;    ///< the whole document (the report shows every key)
  int genus = 0;
  MatrixXi homology_map;
  std::optional<MatrixXi> cohomology_map;  ///< M̄ = M⁻ᵀ when stored (every result homap writes has it)
  std::vector<std::vector<Index>> basis_a, basis_b;
  Orientation orientation = Orientation::Preserving;  ///< results without the key are preserving
};
StoredResult parse_result(const nlohmann::json& doc, const std::string& source);
StoredResult parse_result_text(std::string_view text, const std::string& source);
StoredResult read_result(const std::string& path);
/// The same, also checking that the result fits the meshes A and B it was computed on: the same genus, and
/// basis loops whose vertices exist and whose consecutive vertices (closing pair included) are adjacent.
StoredResult parse_result(const nlohmann::json& doc, const std::string& source, const Surface& a, const Surface& b);
StoredResult read_result(const std::string& path, const Surface& a, const Surface& b);

/// Throws InputError "<what> loop j position i: ..." when a vertex is out of range, a loop has fewer than 2
/// vertices, or two consecutive vertices (closing pair included) are not joined by an edge of `s`.
void check_vertex_loops(const Surface& s, const std::vector<std::vector<Index>>& loops, const std::string& what);

// ---- homap solve -------------------------------------------------------------------------------------------

/// The instance `homap solve` reads: gram, target (square real), omega_a, omega_b (square integer).
MatchingProblem parse_matching_problem(const nlohmann::json& doc, const std::string& source);
MatchingProblem read_matching_problem(const std::string& path);

/// The solver's answer as `homap solve` writes it (and `homap.solve` returns it).
std::string solve_json(const MatchingResult& result);
/// The fields solve_json writes, read back (first_incumbent_objective and proof_seconds are not stored).
MatchingResult parse_solve_output(const nlohmann::json& doc, const std::string& source);

// ---- JSON text ---------------------------------------------------------------------------------------------

/// Parses JSON text; syntax errors, numbers beyond a double and nesting deeper than any homap file (64 levels)
/// are InputError "<source>: invalid JSON: ...".
nlohmann::json parse_json(std::string_view text, const std::string& source);
/// The same for a regular file (InputError naming the path when it is missing or unreadable).
nlohmann::json read_json_file(const std::string& path);

}  // namespace homap
