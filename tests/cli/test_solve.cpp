// homap solve: a planted genus-2 instance round trip (result verified here by integer arithmetic) and every
// bad-input path (exit 2, a message naming the key, no output file).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>

#include "cli/cli_harness.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

using homap::test::CliRun;
using homap::test::run_cli;

using Mat = homap::test::IntMatrix;
using homap::test::product;
using homap::test::transpose;

const Mat J = {{0, 0, 1, 0}, {0, 0, 0, 1}, {-1, 0, 0, 0}, {0, -1, 0, 0}};
// A symplectic matrix (M J Mᵀ = J): product of transvections, checked in the test.
const Mat planted = {{1, 1, 1, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 1, -1, 1}};

json instance() {
  const double noise[4][4] = {{0.05, -0.1, 0.02, 0.0}, {0.1, 0.03, -0.04, 0.08}, {-0.06, 0.0, 0.09, -0.02},
                              {0.01, -0.07, 0.0, 0.05}};
  json target = json::array();
  for (int i = 0; i < 4; ++i) {
    json row = json::array();
    for (int j = 0; j < 4; ++j) row.push_back(planted[i][j] + noise[i][j]);
    target.push_back(row);
  }
  json gram = {{2.0, 0.3, 0.0, 0.1}, {0.3, 1.0, 0.2, 0.0}, {0.0, 0.2, 1.5, -0.3}, {0.1, 0.0, -0.3, 0.8}};
  return {{"gram", gram}, {"target", target}, {"omega_a", J}, {"omega_b", J}};
}

class SolveCli : public homap::test::CliTest {
 protected:
  fs::path write(const json& doc, const std::string& name = "instance.json") {
    std::ofstream(dir_ / name) << doc.dump();
    return dir_ / name;
  }
};

TEST_F(SolveCli, SolvesPlantedInstanceAndWritesAllKeys) {
  ASSERT_EQ(product(product(planted, J), transpose(planted)), J);
  const fs::path in = write(instance());
  const fs::path out = dir_ / "result.json";
  const CliRun r = run_cli("solve " + in.string() + " -o " + out.string() + " --time-limit 10", dir_);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  json res = json::parse(std::ifstream(out));
  for (const char* key : {"format", "version", "cohomology_map", "homology_map", "objective", "lower_bound", "status",
                          "nodes", "runner_up", "runner_up_lower_bound", "runner_up_proven", "unit",
                          "uninformative_columns", "seconds"})
    EXPECT_TRUE(res.contains(key)) << key;
  EXPECT_EQ(res.size(), 14u);
  EXPECT_EQ(res["format"], "homap-solve");
  EXPECT_EQ(res["version"], 1);
  EXPECT_EQ(res["uninformative_columns"], json::array());  // a good target: every column informative
  const Mat M = res["cohomology_map"].get<Mat>();
  const Mat H = res["homology_map"].get<Mat>();
  EXPECT_EQ(M, planted);
  EXPECT_EQ(product(product(M, J), transpose(M)), J);
  EXPECT_EQ(product(transpose(M), H), (Mat{{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}}));  // H = M^{-T}
  EXPECT_EQ(res["status"], "optimal");
  EXPECT_NEAR(res["objective"].get<double>(), res["lower_bound"].get<double>(), 1e-9);
  EXPECT_GT(res["nodes"].get<long long>(), 0);
  if (!res["runner_up"].is_null()) {
    const Mat R = res["runner_up"]["cohomology_map"].get<Mat>();
    EXPECT_NE(R, M);
    EXPECT_EQ(product(product(R, J), transpose(R)), J);
    EXPECT_GE(res["runner_up"]["objective"].get<double>(), res["objective"].get<double>());
  }
  // Without -o the same JSON goes to stdout.
  const CliRun to_stdout = run_cli("solve " + in.string(), dir_);
  ASSERT_EQ(to_stdout.exit_code, 0) << to_stdout.err;
  json again = json::parse(to_stdout.out);
  EXPECT_EQ(again["cohomology_map"], res["cohomology_map"]);
}

TEST_F(SolveCli, BadInputsExitTwoWithoutOutput) {
  struct Case {
    std::string name;
    std::function<void(json&)> edit;
    std::string expect;
  };
  const std::vector<Case> cases = {
      {"missing", [](json& d) { d.erase("gram"); }, "gram"},
      {"ragged", [](json& d) { d["target"][1] = json::array({1.0, 2.0}); }, "target"},
      {"string", [](json& d) { d["target"][0][0] = "x"; }, "target"},
      {"fractional", [](json& d) { d["omega_a"][0][2] = 0.5; }, "omega_a"},
      {"not_unimodular", [](json& d) { d["omega_b"] = json{{0, 0, 2, 0}, {0, 0, 0, 1}, {-2, 0, 0, 0}, {0, -1, 0, 0}}; },
       "unimodular"},
      {"not_antisymmetric", [](json& d) { d["omega_a"][0][1] = 1; }, "antisymmetric"},
      {"not_spd", [](json& d) { d["gram"][0][0] = -5.0; }, "positive definite"},
      {"shape", [](json& d) { d["omega_b"] = json{{0, 1}, {-1, 0}}; }, "omega_b"},
  };
  for (const Case& c : cases) {
    json doc = instance();
    c.edit(doc);
    const fs::path in = write(doc, c.name + ".json");
    const fs::path out = dir_ / (c.name + ".out.json");
    const CliRun r = run_cli("solve " + in.string() + " -o " + out.string(), dir_);
    EXPECT_EQ(r.exit_code, 2) << c.name << ": " << r.err;
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << c.name << ": " << r.err;
    EXPECT_NE(r.err.find(in.filename().string()), std::string::npos) << c.name << ": " << r.err;
    EXPECT_FALSE(fs::exists(out)) << c.name;
  }
  std::ofstream(dir_ / "broken.json") << "{\"gram\": [[1, 0], [0";
  EXPECT_EQ(run_cli("solve " + (dir_ / "broken.json").string(), dir_).exit_code, 2);
  EXPECT_EQ(run_cli("solve " + (dir_ / "absent.json").string(), dir_).exit_code, 2);
  EXPECT_EQ(run_cli("solve " + write(instance()).string() + " --time-limit -1", dir_).exit_code, 2);
  EXPECT_EQ(run_cli("solve " + write(instance()).string() + " --threads -1", dir_).exit_code, 2);
  EXPECT_EQ(run_cli("solve " + write(instance()).string() + " --threads two", dir_).exit_code, 2);
  const CliRun many = run_cli("solve " + write(instance()).string() + " --threads 5000", dir_);
  EXPECT_EQ(many.exit_code, 2);
  EXPECT_NE(many.err.find("not in range 0 to 1024"), std::string::npos) << many.err;
}

TEST_F(SolveCli, ThreadCountGivesTheSameResult) {
  const fs::path in = write(instance());
  json results[2];
  for (int t = 0; t < 2; ++t) {
    const fs::path out = dir_ / ("result" + std::to_string(t) + ".json");
    const CliRun r = run_cli("solve " + in.string() + " -o " + out.string() + " --threads " + std::to_string(t + 1), dir_);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    results[t] = json::parse(std::ifstream(out));
  }
  for (const char* key : {"cohomology_map", "objective", "nodes", "runner_up", "status"})
    EXPECT_EQ(results[0][key], results[1][key]) << key;
}

}  // namespace
