// `homap example` + `homap infer` end to end through the executable: a valid result file on success, exit code 2,
// a message naming the problem and no output file on bad usage or input.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli/cli_harness.h"

namespace fs = std::filesystem;

namespace {

using CommandResult = homap::test::CliRun;
using homap::test::product;
using homap::test::transpose;
using homap::test::run_cli;

class InferCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("homap_infer_cli_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    ASSERT_EQ(run_cli("example --out " + dir_.string() + " --vertices-a 1500 --vertices-b 2500", dir_).exit_code, 0);
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }
  static std::string in(const std::string& name) { return (dir_ / name).string(); }
  static inline fs::path dir_;
};

using Matrix = homap::test::IntMatrix;

}  // namespace

TEST_F(InferCli, WritesASymplecticResult) {
  const fs::path out = dir_ / "result.json";
  const CommandResult r =
      run_cli("infer " + in("A.obj") + " " + in("B.obj") + " --vtpm " + in("twist.vtpm") + " -o " + out.string(), dir_);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream file(out);
  const nlohmann::json j = nlohmann::json::parse(file);
  EXPECT_EQ(j["genus"], 2);
  EXPECT_EQ(j["status"], "optimal");
  EXPECT_EQ(j["uninformative_columns"], nlohmann::json::array());  // the example map sees every handle
  const Matrix M = j["homology_map"], omega_a = j["intersection_form_a"], omega_b = j["intersection_form_b"];
  EXPECT_EQ(product(transpose(M), product(omega_b, M)), omega_a);
  EXPECT_NE(r.err.find("[solve]"), std::string::npos) << "progress lines go to stderr";
}

TEST_F(InferCli, TwistChangesTheResult) {
  const fs::path plain = dir_ / "plain";
  ASSERT_EQ(run_cli("example --twists 0 --out " + plain.string() + " --vertices-a 1500 --vertices-b 2500", dir_)
                .exit_code,
            0);
  const auto matrix = [&](const fs::path& d) {
    const fs::path out = d / "r.json";
    EXPECT_EQ(run_cli("infer " + (d / "A.obj").string() + " " + (d / "B.obj").string() + " --vtpm " +
                            (d / "twist.vtpm").string() + " -q -o " + out.string(),
                        dir_)
                  .exit_code,
              0);
    std::ifstream file(out);
    return nlohmann::json::parse(file)["homology_map"];
  };
  EXPECT_NE(matrix(dir_), matrix(plain));
}

TEST_F(InferCli, ModulusWeightsAreTheDefaultWithAnOptOut) {
  const auto run = [&](const std::string& flag) {
    const fs::path out = dir_ / "mw.json";
    const CommandResult r = run_cli("infer " + in("A.obj") + " " + in("B.obj") + " --vtpm " + in("twist.vtpm") +
                                        " -q " + flag + " -o " + out.string(),
                                    dir_);
    EXPECT_EQ(r.exit_code, 0) << flag << ": " << r.err;
    std::ifstream file(out);
    return nlohmann::json::parse(file);
  };
  const nlohmann::json by_default = run(""), on = run("--modulus-weights"), off = run("--no-modulus-weights");
  EXPECT_EQ(by_default["settings"]["modulus_weights"], true);
  EXPECT_EQ(on["settings"]["modulus_weights"], true);
  EXPECT_EQ(off["settings"]["modulus_weights"], false);
  EXPECT_EQ(by_default["unconstrained_cohomology_map"], on["unconstrained_cohomology_map"]);
  EXPECT_NE(by_default["unconstrained_cohomology_map"], off["unconstrained_cohomology_map"]);
  EXPECT_EQ(by_default["homology_map"], off["homology_map"]);  // the clean map's answer either way
  const CommandResult both = run_cli("infer " + in("A.obj") + " " + in("B.obj") + " --vtpm " + in("twist.vtpm") +
                                         " --modulus-weights --no-modulus-weights -o " + (dir_ / "both.json").string(),
                                     dir_);
  EXPECT_EQ(both.exit_code, 2);
  EXPECT_NE(both.err.find("excludes"), std::string::npos) << both.err;
  EXPECT_FALSE(fs::exists(dir_ / "both.json"));
}

TEST_F(InferCli, BadUsageAndInputExitWithTwoAndWriteNothing) {
  const fs::path out = dir_ / "never.json";
  const std::string meshes = in("A.obj") + " " + in("B.obj") + " ";
  struct Case {
    std::string args, message;
  };
  const std::vector<Case> cases = {
      {meshes + "-o " + out.string(), "exactly one map source"},
      {meshes + "--vtpm " + in("twist.vtpm") + " --project -o " + out.string(), "exactly one map source"},
      {meshes + "--fmap " + in("twist.vtpm") + " -o " + out.string(), "--fmap needs"},
      {meshes + "--vtpm " + in("twist.vtpm") + " --objective fancy -o " + out.string(), "fancy"},
      {in("B.obj") + " " + in("A.obj") + " --vtpm " + in("twist.vtpm") + " -o " + out.string(), "twist.vtpm"},
      {meshes + "--vtpm " + in("missing.vtpm") + " -o " + out.string(), "missing.vtpm"},
      {meshes + "--vtpm " + in("twist.vtpm") + " --root-a 99999999 -o " + out.string(), "99999999"},
      // a p2p_21 file has one line per vertex of B, each a vertex of A
      {meshes + "--p2p-21 " + in("A.obj") + " -o " + out.string(), "one vertex of A or -1"},
      {meshes + "--p2p-21 " + in("short.p2p") + " -o " + out.string(), "but B has"},
  };
  std::ofstream(in("short.p2p")) << "0\n1\n2\n";
  for (const Case& c : cases) {
    const CommandResult r = run_cli("infer " + c.args, dir_);
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_FALSE(fs::exists(out)) << c.args;
  }
}

TEST_F(InferCli, GenusZeroIsTheEmptyMapAndExitsZero) {
  const std::string sphere = in("sphere.obj");
  ASSERT_EQ(run_cli("generate --genus 0 --resolution 800 -o " + sphere, dir_).exit_code, 0);
  const std::string out = in("sphere_result.json");
  const CommandResult r = run_cli("infer " + sphere + " " + sphere + " --project -o " + out, dir_);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream f(out);
  const nlohmann::json j = nlohmann::json::parse(f);
  EXPECT_EQ(j["genus"], 0);
  EXPECT_TRUE(j["homology_map"].empty());
  EXPECT_EQ(j["status"], "optimal");
}
