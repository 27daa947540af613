// `homap homeomorphism` end to end on the bundled example (a handle-twisting map): the produced A -> B map
// re-infers the same M through `homap infer --vtpm`, the unconstrained construction loses the twist, the loop
// files read back as `--loops-a` files, the viewer exports (cut loops as OBJ/PLY polylines, refined meshes with
// checker colors) and the --report HTML parse back and match the loops, and every bad-input path exits 2
// leaving nothing behind.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <nlohmann/json.hpp>

#include "cli/cli_harness.h"
#include "homap/io.h"
#include "test_meshes.h"

namespace fs = std::filesystem;

namespace homap {
namespace {

nlohmann::json read_json(const fs::path& p) { return nlohmann::json::parse(test::read_text(p)); }

/// The JSON meta block of an HTML report (docs/report.md "File layout").
using test::report_meta;

/// The `l` elements of an OBJ as index lists (homap's mesh reader skips them).
std::vector<std::vector<long>> obj_lines(const fs::path& p) {
  std::istringstream in(test::read_text(p));
  std::vector<std::vector<long>> lines;
  for (std::string line; std::getline(in, line);) {
    std::istringstream tokens(line);
    std::string tag;
    if (!(tokens >> tag) || tag != "l") continue;
    lines.emplace_back();
    for (long i; tokens >> i;) lines.back().push_back(i);
  }
  return lines;
}

/// "element NAME COUNT" and "property TYPE NAME" lines of a PLY header.
std::string ply_header(const fs::path& p) {
  const std::string data = test::read_text(p);
  return data.substr(0, data.find("end_header"));
}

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

TEST_F(HomeomorphismCli, ReportAndExportsMatchTheLoops) {
  const fs::path out = dir_ / "views";
  const auto r = run(homeo("--vtpm " + file("twist.vtpm") + " -o " + out.string() + " --report " +
                           file("homeo.html") + " -q"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Surface refined[2] = {read_surface((out / "a_refined.obj").string()),
                              read_surface((out / "b_refined.obj").string())};
  const std::vector<std::vector<Index>> loops[2] = {read_vertex_loops((out / "loops_a.txt").string()),
                                                    read_vertex_loops((out / "loops_b.txt").string())};
  const auto summary = read_json(out / "homeomorphism.json");
  const nlohmann::json meta = report_meta(dir_ / "homeo.html");
  for (int s = 0; s < 2; ++s) {
    const std::string side = s ? "b" : "a";
    SCOPED_TRACE(side);
    ASSERT_EQ(loops[s].size(), 4u);
    std::size_t points = 0;
    for (const auto& loop : loops[s]) points += loop.size();
    // OBJ: one closed `l` per loop over its own `v` lines, at the refined mesh's vertex positions.
    const fs::path obj = out / ("cut_loops_" + side + ".obj");
    const MeshArrays polylines = read_mesh_arrays(obj.string());
    EXPECT_EQ(std::size_t(polylines.V.rows()), points);
    EXPECT_EQ(polylines.F.rows(), 0);
    const auto lines = obj_lines(obj);
    ASSERT_EQ(lines.size(), loops[s].size());
    long first = 1;
    for (std::size_t k = 0; k < lines.size(); ++k) {
      ASSERT_EQ(lines[k].size(), loops[s][k].size() + 1);
      EXPECT_EQ(lines[k].front(), lines[k].back());
      for (std::size_t i = 0; i < loops[s][k].size(); ++i)
        EXPECT_LT((polylines.V.row(lines[k][i] - 1) - refined[s].V().row(loops[s][k][i])).norm(), 1e-7);
      first += long(loops[s][k].size());
    }
    EXPECT_EQ(std::size_t(first - 1), points);
    // PLY: the same points, one edge per loop segment.
    const fs::path ply = out / ("cut_loops_" + side + ".ply");
    EXPECT_EQ(std::size_t(read_mesh_arrays(ply.string()).V.rows()), points);
    EXPECT_NE(ply_header(ply).find("element edge " + std::to_string(points) + "\n"), std::string::npos);
    // The refined mesh with checker colors reads back to the refined mesh's V (float precision) and F.
    const fs::path checker = out / (side + "_refined_checker.ply");
    const MeshArrays m = read_mesh_arrays(checker.string());
    EXPECT_EQ(m.F, refined[s].F());
    ASSERT_EQ(m.V.rows(), refined[s].num_vertices());
    EXPECT_LT((m.V - refined[s].V()).cwiseAbs().maxCoeff(), 1e-6 * refined[s].bounding_box_diagonal());
    EXPECT_NE(ply_header(checker).find("property uchar red\nproperty uchar green\nproperty uchar blue\n"),
              std::string::npos);
    // The report draws the same loops (a curve set with one curve of each loop's length per side, root marked).
    const auto& curves = meta["curves"][0][side];
    ASSERT_EQ(curves["lengths"].size(), loops[s].size());
    for (std::size_t k = 0; k < loops[s].size(); ++k) EXPECT_EQ(curves["lengths"][k], loops[s][k].size());
    EXPECT_EQ(curves["colors"], nlohmann::json({0, 1, 2, 3}));
    EXPECT_EQ(curves["mark_count"], 1);
    EXPECT_EQ(meta["texture"][side]["count"], 3 * read_surface(file(s ? "B.obj" : "A.obj")).num_vertices());
  }
  EXPECT_EQ(meta["sections"][0]["values"], summary);
  EXPECT_EQ(meta["cycles_visible"], false);
  EXPECT_EQ(meta["result"]["homology_map"], read_json(dir_ / "result.json")["homology_map"]);
}

TEST_F(HomeomorphismCli, BadReportPathExitsTwoAndWritesNothing) {
  fs::create_directories(dir_ / "a_directory");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {file("no_such_dir/report.html"), "no_such_dir"},
      {(dir_ / "a_directory").string(), "a_directory"},
      {file("A.obj"), "A.obj"},
  };
  for (const auto& [report, message] : cases) {
    SCOPED_TRACE(report);
    const auto r = run(homeo("-o " + file("bad_report") + " --report " + report));
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir_ / "bad_report")) << "the output directory was created";
    EXPECT_FALSE(fs::exists(dir_ / "no_such_dir"));
  }
  EXPECT_TRUE(fs::is_directory(dir_ / "a_directory"));
  EXPECT_GT(fs::file_size(dir_ / "A.obj"), 0u);
  // A report inside the output directory this run creates is fine.
  const auto inside = run(homeo("-o " + file("new_out") + " --report " + file("new_out/report.html") + " -q"));
  EXPECT_EQ(inside.exit_code, 0) << inside.err;
  EXPECT_TRUE(fs::exists(dir_ / "new_out" / "report.html"));
}

TEST_F(HomeomorphismCli, SmoothedAndPulledMapStaysBijectiveAndReinfersM) {
  const auto plain = run(homeo("--vtpm " + file("twist.vtpm") + " -o " + file("plain_for_smooth") + " -q"));
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  const auto r = run(homeo("--vtpm " + file("twist.vtpm") + " --smooth 4 --pull 4 -o " + file("smooth") + " -q"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto before = read_json(dir_ / "plain_for_smooth" / "homeomorphism.json");
  const auto after = read_json(dir_ / "smooth" / "homeomorphism.json");
  EXPECT_EQ(before["smoothing"]["iterations_a"].get<int>(), 0);
  EXPECT_GT(after["smoothing"]["iterations_a"].get<int>(), 0);
  EXPECT_LT(after["smoothing"]["stretch_a"].get<double>(), after["smoothing"]["stretch_a_before"].get<double>());
  EXPECT_FALSE(after["smoothing"]["pull_steps"].empty());
  EXPECT_LT(after["smoothing"]["pull_residual"].get<double>(),
            after["smoothing"]["pull_residual_before"].get<double>());
  // Verified inside (exit 0 means both embeddings passed the flip and area checks); positive areas reported.
  EXPECT_GT(after["min_area_ratio_b"].get<double>(), 0);
  ASSERT_EQ(run("infer " + file("A.obj") + " " + file("B.obj") + " --vtpm " + file("smooth/a_to_b.vtpm") + " -o " +
                file("smooth.json") + " -q")
                .exit_code,
            0);
  EXPECT_EQ(read_json(dir_ / "smooth.json")["homology_map"], read_json(dir_ / "result.json")["homology_map"]);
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
      {homeo("--smooth -1 -o " + file("bad")), "--smooth -1"},
      {homeo("--pull -1 --vtpm " + file("twist.vtpm") + " -o " + file("bad")), "--pull -1"},
      {homeo("--pull 3 -o " + file("bad")), "--pull needs --vtpm"},
      {homeo("-o " + file("A.obj")), "directory"},
      // Read after the output directory exists: the failed run must remove the directory it created.
      {homeo("--vtpm " + file("garbage.vtpm") + " -o " + file("bad")), "garbage.vtpm:1"},
  };
  { std::ofstream(file("garbage.vtpm")) << "garbage\n"; }
  for (const Case& c : cases) {
    SCOPED_TRACE(c.args);
    const auto r = run(c.args);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir_ / "bad")) << "a failed run left its output directory";
  }
}

}  // namespace
}  // namespace homap
