// Runs the homap binary on every bad-input file of tests/data: exit code 2, a message naming the element,
// and no output file.
#include <gtest/gtest.h>

#include <filesystem>

#include "cli/cli_harness.h"
#include "homap/io.h"

namespace fs = std::filesystem;

namespace {

using RunResult = homap::test::CliRun;
using homap::test::CliTest;
using homap::test::run_cli;

std::string data(const std::string& name) { return std::string(HOMAP_TEST_DATA) + "/" + name; }

}  // namespace

TEST_F(CliTest, BasisRejectsEveryBadInputWithExitCode2AndNoOutput) {
  const std::pair<const char*, const char*> cases[] = {
      {"index_out_of_range.obj", "vertex 9"},
      {"index_out_of_range.off", "face 3 refers to vertex 7"},
      {"degenerate_face.obj", "face 3 is degenerate"},
      {"non_manifold_edge.obj", "edge (0, 1) is non-manifold"},
      {"non_manifold_vertex.obj", "vertex 0 is non-manifold"},
      {"inconsistent_orientation.obj", "face 5 "},
      {"non_orientable.obj", "non-orientable"},
      {"boundary_two_loops.obj", "2 boundary loops"},
      {"two_components.obj", "2 connected components"},
      {"isolated_vertex.obj", "vertex 4 is isolated"},
      {"non_finite.obj", "vertex 2 has a non-finite coordinate"},
      {"non_finite.off", "vertex 3 has a non-finite coordinate"},
      {"empty.obj", "empty file"},
      {"empty.ply", "empty file"},
      {"truncated.off", "expected 4 faces, found 3"},
      {"truncated.ply", "expected 4 vertex elements, found 3"},
      {"malformed_token.obj", "malformed_token.obj:3:"},
      {"missing_file.obj", "missing_file.obj"},  // CLI11 or read_surface: either names the file
  };
  for (const auto& [file, element] : cases) {
    const fs::path out = dir_ / "out.json";
    const RunResult r = run_cli("basis " + data(file) + " -o " + out.string(), dir_);
    EXPECT_EQ(r.exit_code, 2) << file << ": " << r.err;
    EXPECT_NE(r.err.find(element), std::string::npos) << file << ": " << r.err;
    EXPECT_NE(r.err.find(file), std::string::npos) << "the message should name the file: " << r.err;
    EXPECT_FALSE(fs::exists(out)) << file;
    EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 0) << "left files behind";
  }
}

TEST_F(CliTest, GenerateWritesAReadableSurfaceOfTheRequestedGenus) {
  for (const std::string ext : {"obj", "off", "ply"}) {
    const fs::path out = dir_ / ("g3." + ext);
    const RunResult r = run_cli("generate --genus 3 --family plate --resolution 2000 -o " + out.string(), dir_);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const homap::Surface s = homap::read_surface(out.string());
    EXPECT_EQ(s.genus(), 3);
    EXPECT_GT(s.num_vertices(), 2000 / 1.5);
    EXPECT_LT(s.num_vertices(), 2000 * 1.5);
  }
}

TEST_F(CliTest, GenerateUsageErrorsExit2WithoutOutput) {
  const fs::path out = dir_ / "x.obj";
  const std::string bad[] = {"generate --genus 2 --family donut -o " + out.string(),
                             "generate --genus -1 -o " + out.string(),
                             "generate --genus 2 --resolution 0 -o " + out.string(),
                             "generate --genus 2 --bogus -o " + out.string(),
                             "generate --genus 2",
                             "generate --genus 2 -o " + (dir_ / "x.stl").string(),
                             "generate --genus 2 -o " + (dir_ / "no" / "dir.obj").string()};
  for (const std::string& args : bad) {
    const RunResult r = run_cli(args, dir_);
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.err;
    EXPECT_FALSE(r.err.empty()) << args;
    EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 0) << args;
  }
}
