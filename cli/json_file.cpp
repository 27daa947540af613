#include "json_file.h"

#include <fstream>

#include "homap/error.h"
#include "homap/io.h"

namespace homap::cli {

nlohmann::json read_json_file(const std::string& path) {
  check_input_file(path);
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open file");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    std::string what = e.what();
    if (what.size() > 200) what = what.substr(0, 200) + "...";  // e.g. a 100000-digit number
    throw InputError(path + ": invalid JSON: " + what);
  }
}

}  // namespace homap::cli
