#pragma once
// Shared by the CLI tests: run the built homap executable (HOMAP_CLI_PATH) with its exit code and output
// captured, in a scratch folder per test; integer matrices of result files.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace homap::test {

namespace fs = std::filesystem;

struct CliRun {
  int exit_code = -1;  ///< -1 when the process did not exit normally
  std::string out, err;
};

inline std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// Runs `homap <args>` through the shell. stdout and stderr pass through files in `dir` that are removed
/// afterwards, so a test can check that a failing command left nothing behind.
inline CliRun run_cli(const std::string& args, const fs::path& dir) {
  const fs::path out = dir / ".homap-stdout", err = dir / ".homap-stderr";
  const std::string command =
      std::string(HOMAP_CLI_PATH) + " " + args + " > " + out.string() + " 2> " + err.string();
  const int status = std::system(command.c_str());
  CliRun run{WIFEXITED(status) ? WEXITSTATUS(status) : -1, read_text(out), read_text(err)};
  fs::remove(out);
  fs::remove(err);
  return run;
}

/// A new empty folder <temp>/<prefix>-XXXXXX.
inline fs::path make_scratch_dir(const std::string& prefix) {
  std::string pattern = (fs::temp_directory_path() / (prefix + "-XXXXXX")).string();
  if (!mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp failed for " + pattern);
  return pattern;
}

/// A test with its own scratch folder dir_, removed afterwards.
class CliTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = make_scratch_dir("homap-cli"); }
  void TearDown() override { fs::remove_all(dir_); }
  CliRun run(const std::string& args) const { return run_cli(args, dir_); }
  fs::path dir_;
};

/// Homology maps and intersection forms as read from result files.
using IntMatrix = std::vector<std::vector<long long>>;
inline IntMatrix product(const IntMatrix& x, const IntMatrix& y) {
  IntMatrix z(x.size(), std::vector<long long>(y[0].size(), 0));
  for (size_t i = 0; i < x.size(); ++i)
    for (size_t k = 0; k < y.size(); ++k)
      for (size_t j = 0; j < y[0].size(); ++j) z[i][j] += x[i][k] * y[k][j];
  return z;
}
inline IntMatrix transpose(const IntMatrix& x) {
  IntMatrix t(x[0].size(), std::vector<long long>(x.size()));
  for (size_t i = 0; i < x.size(); ++i)
    for (size_t j = 0; j < x[0].size(); ++j) t[j][i] = x[i][j];
  return t;
}

/// The metadata JSON a report embeds (script id "homap-meta"), e.g. its curve sets.
inline nlohmann::json report_meta(const fs::path& p) {
  const std::string html = read_text(p), tag = "id=\"homap-meta\">";
  const std::size_t start = html.find(tag) + tag.size();
  std::string text = html.substr(start, html.find("</script>", start) - start);
  for (std::size_t at; (at = text.find("<\\/")) != std::string::npos;) text.replace(at, 3, "</");
  return nlohmann::json::parse(text);
}

}  // namespace homap::test
