// `homap homeomorphism` end to end on the bundled example (a handle-twisting map): the produced A -> B map
// re-infers the same M through `homap infer --vtpm`, the unconstrained construction loses the twist, the loop
// files read back as `--loops-a` files, and every bad-input path exits 2 leaving nothing behind.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "cli/cli_harness.h"
#include "homap/io.h"
#include "test_meshes.h"

namespace fs = std::filesystem;

namespace homap {
namespace {

nlohmann::json read_json(const fs::path& p) { return nlohmann::json::parse(test::read_text(p)); }

class HomeomorphismCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = test::make_scratch_dir("homap-homeo-cli");
    ASSERT_EQ(test::run_cli("example --out " + dir_.string() + " -q", dir_).exit_code, 0);
    ASSERT_EQ(run("infer " + file("A.obj") + " " + file("B.obj") + " --vtpm " + file("twist.vtpm") + " -o " +
                  file("result.json") + " -q")
                  .exit_code,
              0);
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }
  static std::string file(const std::string& name) { return (dir_ / name).string(); }
  static test::CliRun run(const std::string& args) { return test::run_cli(args, dir_); }
  static std::string homeo(const std::string& extra) {
    return "homeomorphism " + file("result.json") + " " + file("A.obj") + " " + file("B.obj") + " " + extra;
  }
  static inline fs::path dir_;
};

TEST_F(HomeomorphismCli, ProducedMapCarriesTheTwistAndThePlainOneLosesIt) {
  const auto r = run(homeo("--vtpm " + file("twist.vtpm") + " -o " + file("out") + " -q"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* name : {"a_to_b.vtpm", "b_to_a.vtpm", "a_refined.obj", "b_refined.obj", "loops_a.txt",
                           "loops_b.txt", "homeomorphism.json"})
    EXPECT_TRUE(fs::exists(dir_ / "out" / name)) << name;
  ASSERT_EQ(run("infer " + file("A.obj") + " " + file("B.obj") + " --vtpm " + file("out/a_to_b.vtpm") + " -o " +
                file("again.json") + " -q")
                .exit_code,
            0);
  const auto m = read_json(dir_ / "result.json")["homology_map"];
  EXPECT_EQ(read_json(dir_ / "again.json")["homology_map"], m);
  // B -> A is readable by `infer --vtpm` with the meshes swapped.
  EXPECT_EQ(run("infer " + file("B.obj") + " " + file("A.obj") + " --vtpm " + file("out/b_to_a.vtpm") + " -o " +
                file("back.json") + " -q")
                .exit_code,
            0);
  // The loop files are loop files on the refined meshes: 2g loops each, starting at the root.
  const Surface ra = read_surface(file("out/a_refined.obj"));
  const auto loops = read_vertex_loops(file("out/loops_a.txt"));
  ASSERT_EQ(loops.size(), 4u);
  const auto summary = read_json(dir_ / "out" / "homeomorphism.json");
  for (const auto& loop : loops) EXPECT_EQ(loop.front(), summary["root_a"].get<Index>());
  EXPECT_EQ(ra.genus(), 2);
  EXPECT_TRUE(summary["classes_match"].get<bool>());

  const auto plain = run(homeo("--no-homology-constraint -o " + file("plain") + " -q"));
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  ASSERT_EQ(run("infer " + file("A.obj") + " " + file("B.obj") + " --vtpm " + file("plain/a_to_b.vtpm") + " -o " +
                file("plain.json") + " -q")
                .exit_code,
            0);
  EXPECT_NE(read_json(dir_ / "plain.json")["homology_map"], m) << "plain shortest loops should lose the twist";
  EXPECT_FALSE(read_json(dir_ / "plain" / "homeomorphism.json")["classes_match"].get<bool>());
}

TEST_F(HomeomorphismCli, BadInputExitsTwoAndWritesNothing) {
  const Surface torus = test::grid_torus(12, 6);
  write_mesh(file("torus.obj"), torus.V(), torus.F());
  struct Case {
    std::string args, message;
  };
  const std::vector<Case> cases = {
      {"homeomorphism " + file("result.json") + " " + file("A.obj") + " " + file("torus.obj") + " -o " +
           file("bad"),
       "genus mismatch"},
      {"homeomorphism " + file("result.json") + " " + file("B.obj") + " " + file("A.obj") + " -o " + file("bad"),
       "the result was computed for a mesh A with"},
      {homeo("--root-a 99999999 -o " + file("bad")), "--root-a"},
      {homeo("--root-b 99999999 -o " + file("bad")), "--root-b"},
      {homeo("-o " + file("A.obj")), "directory"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.args);
    const auto r = run(c.args);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir_ / "bad" / "a_to_b.vtpm"));
  }
}

}  // namespace
}  // namespace homap
