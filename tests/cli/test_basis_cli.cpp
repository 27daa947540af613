// `homap basis` end to end: output JSON on a generated torus file and a reference mesh, usage errors.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli/cli_harness.h"
#include "homap/io.h"
#include "test_meshes.h"

namespace fs = std::filesystem;

namespace homap {
namespace {

using Result = test::CliRun;
using test::read_text;

class BasisCli : public test::CliTest {
 protected:
  Result run(const std::string& args) const { return CliTest::run("basis " + args); }
};

// Checks the JSON contract: closed vertex loops along edges, antisymmetric unimodular-looking Ω of size 2g.
void expect_valid_basis_json(const Surface& s, const nlohmann::json& json) {
  ASSERT_EQ(json.at("genus").get<int>(), s.genus());
  const auto& loops = json.at("basis");
  ASSERT_EQ(int(loops.size()), 2 * s.genus());
  for (const auto& loop : loops) {
    const std::vector<Index> v = loop.get<std::vector<Index>>();
    ASSERT_GE(v.size(), 2u);
    for (size_t i = 0; i < v.size(); ++i) EXPECT_GE(s.find_halfedge(v[i], v[(i + 1) % v.size()]), 0);
  }
  const auto omega = json.at("intersection_form").get<std::vector<std::vector<int>>>();
  ASSERT_EQ(int(omega.size()), 2 * s.genus());
  for (size_t i = 0; i < omega.size(); ++i)
    for (size_t j = 0; j < omega.size(); ++j) EXPECT_EQ(omega[i][j], -omega[j][i]);
  for (const char* key : {"closedness", "coclosedness", "duality"}) EXPECT_LT(json.at("residuals").at(key).get<double>(), 1e-8);
}

TEST_F(BasisCli, TorusFileWithRootAndLoops) {
  const Surface torus = test::grid_torus(12, 7);
  const std::string mesh = (dir_ / "torus.obj").string(), json_path = (dir_ / "basis.json").string();
  write_mesh(mesh, torus.V(), torus.F());
  const Result r = run(mesh + " --root 5 -o " + json_path);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("genus 1, 84 vertices, 252 edges, 168 faces"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("co-closedness"), std::string::npos);
  const nlohmann::json json = nlohmann::json::parse(read_text(json_path));
  expect_valid_basis_json(torus, json);
  EXPECT_EQ(json.at("root").get<int>(), 5);
  EXPECT_EQ(json.at("basis")[0][0].get<int>(), 5);

  // The longitude and meridian through vertex 0 as a user basis: Ω = [[0, 1], [-1, 0]].
  std::ofstream(dir_ / "loops.txt") << "# longitude, meridian\n0 7 14 21 28 35 42 49 56 63 70 77\n0 1 2 3 4 5 6 0\n";
  const Result user = run(mesh + " --loops " + (dir_ / "loops.txt").string() + " -o " + json_path);
  ASSERT_EQ(user.exit_code, 0) << user.err;
  const nlohmann::json user_json = nlohmann::json::parse(read_text(json_path));
  expect_valid_basis_json(torus, user_json);
  EXPECT_EQ(user_json.at("intersection_form"), nlohmann::json::parse("[[0, 1], [-1, 0]]"));
  EXPECT_EQ(user_json.at("basis")[1].size(), 7u);  // the repeated closing vertex was dropped
}

TEST_F(BasisCli, ReferenceMesh) {
  HOMAP_REQUIRE_SHARED(mesh, "reference/pretzel.obj");
  const std::string json_path = (dir_ / "basis.json").string();
  const Result r = run(mesh + " -q -o " + json_path);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  expect_valid_basis_json(read_surface(mesh), nlohmann::json::parse(read_text(json_path)));
}

TEST_F(BasisCli, UsageAndInputErrorsExitWith2AndWriteNothing) {
  const Surface torus = test::grid_torus(8, 5);
  const std::string mesh = (dir_ / "torus.off").string(), json_path = (dir_ / "basis.json").string();
  write_mesh(mesh, torus.V(), torus.F());
  std::ofstream(dir_ / "not_a_basis.txt") << "0 5 10 15 20 25 30 35\n1 6 11 16 21 26 31 36\n";
  std::ofstream(dir_ / "not_adjacent.txt") << "0 5 10 15 20 25 30 35\n0 1 3 4\n";
  const std::pair<std::string, std::string> cases[] = {
      {"", "MESH is required"},
      {(dir_ / "missing.obj").string(), "does not exist"},
      {mesh + " --frobnicate", "--frobnicate"},
      {mesh + " --root 40", "root vertex 40 is out of range"},
      {mesh + " --root -3", "--root"},
      {mesh + " --root 1 --loops " + (dir_ / "not_a_basis.txt").string(), "excludes"},
      {mesh + " --loops " + (dir_ / "not_a_basis.txt").string(), "do not form a basis of H1"},
      {mesh + " --loops " + (dir_ / "not_adjacent.txt").string(), "not adjacent"},
  };
  for (const auto& [args, message] : cases) {
    SCOPED_TRACE(args);
    const Result r = run(args + " -o " + json_path);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(json_path));
  }
}

}  // namespace
}  // namespace homap
