// `homap transfer` end to end on a grid torus with hand-written result.json files: image classes checked by
// winding numbers (independent of the library's homology code), analytic lengths, and every bad-input path.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli/cli_harness.h"
#include "homap/io.h"
#include "test_meshes.h"

namespace fs = std::filesystem;

namespace homap {
namespace {

constexpr int kNu = 12, kNv = 6;

using Result = test::CliRun;

Index vid(int i, int j) { return ((i % kNu + kNu) % kNu) * kNv + ((j % kNv + kNv) % kNv); }

std::pair<int, int> windings(const std::vector<Index>& loop) {
  int di = 0, dj = 0;
  for (std::size_t k = 0; k < loop.size(); ++k) {
    const Index a = loop[k], b = loop[(k + 1) % loop.size()];
    int si = b / kNv - a / kNv, sj = b % kNv - a % kNv;
    si = si > 1 ? si - kNu : si < -1 ? si + kNu : si;
    sj = sj > 1 ? sj - kNv : sj < -1 ? sj + kNv : sj;
    di += si;
    dj += sj;
  }
  return {di / kNu, dj / kNv};
}

class TransferCli : public test::CliTest {
 protected:
  void SetUp() override {
    CliTest::SetUp();
    torus_ = test::grid_torus(kNu, kNv);
    write_mesh((dir_ / "torus.obj").string(), torus_.V(), torus_.F());
    const Surface other = test::grid_torus(kNu + 2, kNv);  // a second torus for a wrong-mesh error
    write_mesh((dir_ / "other.obj").string(), other.V(), other.F());
    for (int i = 0; i < kNu; ++i) equator_.push_back(vid(i, kNv / 2));
    for (int j = 0; j < kNv; ++j) meridian_.push_back(vid(0, j));
  }
  std::string write_result(const std::vector<std::vector<int>>& m) {
    nlohmann::json j;
    j["genus"] = 1;
    j["homology_map"] = m;
    j["basis_a"] = {equator_, meridian_};
    j["basis_b"] = {equator_, meridian_};
    const std::string path = (dir_ / "result.json").string();
    std::ofstream(path) << j.dump();
    return path;
  }
  Result run(const std::string& args) const { return CliTest::run("transfer " + args); }
  std::string out() const { return (dir_ / "loops_b.txt").string(); }
  std::string meshes() const { return (dir_ / "torus.obj").string() + " " + (dir_ / "torus.obj").string(); }

  Surface torus_ = test::grid_torus(3, 3);
  std::vector<Index> equator_, meridian_;
};

TEST_F(TransferCli, IdentityMapsBasisToShortestLoopsInTheSameClasses) {
  const std::string result = write_result({{1, 0}, {0, 1}});
  const Result r = run(result + " " + meshes() + " -o " + out());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto loops = read_vertex_loops(out());
  ASSERT_EQ(loops.size(), 2u);
  EXPECT_EQ(windings(loops[0]), std::make_pair(1, 0));
  EXPECT_EQ(windings(loops[1]), std::make_pair(0, 1));
  double length = 0;
  for (std::size_t k = 0; k < loops[1].size(); ++k) {
    const Index a = loops[1][k], b = loops[1][(k + 1) % loops[1].size()];
    ASSERT_GE(torus_.find_halfedge(a, b), 0) << "not an edge loop";
    length += (torus_.position(a) - torus_.position(b)).norm();
  }
  EXPECT_NEAR(length, kNv * 2 * 0.7 * std::sin(M_PI / kNv), 1e-9);  // a meridian circle
}

TEST_F(TransferCli, DehnTwistAndUserLoops) {
  const std::string result = write_result({{1, 1}, {0, 1}});  // f(a) = b1, f(a2) = b1 + b2
  ASSERT_EQ(run(result + " " + meshes() + " -o " + out()).exit_code, 0);
  auto loops = read_vertex_loops(out());
  ASSERT_EQ(loops.size(), 2u);
  EXPECT_EQ(windings(loops[0]), std::make_pair(1, 0));
  EXPECT_EQ(windings(loops[1]), std::make_pair(1, 1));
  // User loops on A: a meridian elsewhere and the reversed equator.
  const std::string user = (dir_ / "user.txt").string();
  std::ofstream(user) << "# two loops\n" << vid(5, 0) << " " << vid(5, 1) << " " << vid(5, 2) << " " << vid(5, 3)
                      << " " << vid(5, 4) << " " << vid(5, 5) << "\n"
                      << [&] {
                           std::string line;
                           for (int i = kNu - 1; i >= 0; --i) line += std::to_string(vid(i, 0)) + " ";
                           return line;
                         }() << "\n";
  const Result r = run(result + " " + meshes() + " --loops " + user + " --max-starts 0 -o " + out());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  loops = read_vertex_loops(out());
  ASSERT_EQ(loops.size(), 2u);
  EXPECT_EQ(windings(loops[0]), std::make_pair(1, 1));
  EXPECT_EQ(windings(loops[1]), std::make_pair(-1, 0));
}

TEST_F(TransferCli, BadInputExitsTwoWithoutOutput) {
  const std::string good = write_result({{1, 0}, {0, 1}});
  struct Case {
    std::string what, args, message;
  };
  const std::string bad_json = (dir_ / "bad.json").string();
  std::ofstream(bad_json) << "{ not json";
  const std::string no_map = (dir_ / "no_map.json").string();
  std::ofstream(no_map) << R"({"basis_a": [], "basis_b": []})";
  const std::string bad_loops = (dir_ / "bad_loops.txt").string();
  std::ofstream(bad_loops) << vid(0, 0) << " " << vid(6, 3) << " " << vid(2, 1) << "\n";
  const std::string far_loops = (dir_ / "far_loops.txt").string();
  std::ofstream(far_loops) << "0 1 100000\n";
  const std::string torus = (dir_ / "torus.obj").string(), other = (dir_ / "other.obj").string();
  for (const Case& c : std::vector<Case>{
           {"invalid JSON", bad_json + " " + meshes(), "invalid JSON"},
           {"missing homology_map", no_map + " " + meshes(), "homology_map"},
           {"missing result file", (dir_ / "nope.json").string() + " " + meshes(), "cannot open"},
           {"missing mesh", good + " " + torus + " " + (dir_ / "nope.obj").string(), "nope.obj"},
           {"basis on the wrong mesh", good + " " + other + " " + torus, "basis_a"},
           {"non-adjacent user loop", good + " " + meshes() + " --loops " + bad_loops, "loop 0"},
           {"user loop vertex out of range", good + " " + meshes() + " --loops " + far_loops, "100000"},
       }) {
    SCOPED_TRACE(c.what);
    const Result r = run(c.args + " -o " + out());
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out()));
  }
  // Not a homology map for these bases (Mᵀ Ω M = -Ω) and a wrong size.
  EXPECT_EQ(run(write_result({{0, 1}, {1, 0}}) + " " + meshes() + " -o " + out()).exit_code, 2);
  EXPECT_EQ(run(write_result({{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}) + " " + meshes() + " -o " + out()).exit_code, 2);
  EXPECT_FALSE(fs::exists(out()));
  EXPECT_EQ(run(good + " " + meshes()).exit_code, 2);  // -o is required
}

}  // namespace
}  // namespace homap
