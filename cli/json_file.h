#pragma once
// Reading JSON input files for the subcommands: every failure is an InputError naming the file.
#include <nlohmann/json.hpp>
#include <string>

namespace homap::cli {

/// The parsed file; refuses non-regular files, and reports syntax errors and numbers beyond a double
/// (1e400, 100000-digit integers) as InputError "<path>: invalid JSON: ...".
nlohmann::json read_json_file(const std::string& path);

}  // namespace homap::cli
