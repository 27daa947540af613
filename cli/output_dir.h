#pragma once
// The output directory of a subcommand that writes several files: created once the inputs are known to be
// usable, removed again when the run then fails (shared by field and layout).
#include <fmt/format.h>

#include <filesystem>
#include <string>
#include <system_error>
#include <utility>

#include "homap/error.h"

namespace homap::cli {

/// Creates `dir` if missing (InputError when it cannot be a directory). A failed run leaves no trace: the
/// OutputBatch rolls its files back, and a directory this run created goes with them (remove() only removes it
/// while empty). Declare it before the batch, so that it is destroyed after the rollback; keep() on success.
class OutputDirectory {
 public:
  explicit OutputDirectory(std::string dir) : dir_(std::move(dir)) {
    std::error_code error;
    const bool existed = std::filesystem::exists(dir_, error);
    std::filesystem::create_directories(dir_, error);
    if (error || !std::filesystem::is_directory(dir_))
      throw InputError(fmt::format("cannot write {}: {}", dir_, error ? error.message() : "not a directory"));
    created_ = !existed;
  }
  ~OutputDirectory() {
    std::error_code ignored;
    if (created_) std::filesystem::remove(dir_, ignored);
  }
  OutputDirectory(const OutputDirectory&) = delete;
  OutputDirectory& operator=(const OutputDirectory&) = delete;
  void keep() { created_ = false; }  ///< the run succeeded
  std::string file(const std::string& name) const { return (std::filesystem::path(dir_) / name).string(); }

 private:
  std::string dir_;
  bool created_ = false;
};

/// Whether `file` (a report path) lies directly in `dir`: such a path can only be checked once the directory
/// exists; any other is checked before it is made, so that a bad path leaves nothing.
inline bool lies_in(const std::string& file, const std::string& dir) {
  std::error_code ec_file, ec_dir;
  const bool inside = std::filesystem::weakly_canonical(std::filesystem::absolute(file), ec_file).parent_path() ==
                      std::filesystem::weakly_canonical(std::filesystem::absolute(dir), ec_dir);
  return inside && !ec_file && !ec_dir;
}

}  // namespace homap::cli
