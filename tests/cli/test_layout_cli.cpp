// `homap layout` end to end on the bundled example (a handle-twisting map) and, with the shared data, the double
// torus handle twist against its identity map: the written paths read back on the written refined meshes, B's
// cycle classes are M times A's, and every bad-input path exits 2 leaving no output directory behind.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli/cli_harness.h"
#include "homap/io.h"
#include "test_meshes.h"

namespace fs = std::filesystem;

namespace homap {
namespace {

nlohmann::json read_json(const fs::path& p) { return nlohmann::json::parse(test::read_text(p)); }

/// A layout file around basis loop k of a result's basis_a: three nodes on the loop joined by its arcs (given
/// paths) and a node at the vertex of A farthest from the loop, joined to two of them by computed paths.
std::string loop_layout(const nlohmann::json& result, const Surface& a, int k) {
  const std::vector<Index> loop = result["basis_a"][std::size_t(k)].get<std::vector<Index>>();
  const std::size_t n = loop.size(), cut[4] = {0, n / 3, 2 * n / 3, n};
  double best = -1;
  Index far = 0;
  for (Index v = 0; v < a.num_vertices(); ++v) {
    double d = 1e300;
    for (Index w : loop) d = std::min(d, (a.position(v) - a.position(w)).norm());
    if (d > best) best = d, far = v;
  }
  std::ostringstream out;
  out << "# around basis loop " << k << "\n";
  for (int i = 0; i < 3; ++i) out << "node " << loop[cut[i]] << "\n";
  out << "node " << far << "  # the far node\n";
  for (int i = 0; i < 3; ++i) {
    out << "edge " << i << " " << (i + 1) % 3;
    for (std::size_t j = cut[i]; j <= cut[i + 1]; ++j) out << " " << loop[j % n];
    out << "\n";
  }
  out << "edge 3 0\nedge 1 3\n";
  return out.str();
}

using Matrix = test::IntMatrix;
Matrix as_matrix(const nlohmann::json& j) { return j.get<Matrix>(); }
/// Columns as written in layout.json ("classes_a": one list per cycle) to a matrix (rows = coordinates).
Matrix from_columns(const nlohmann::json& j) { return test::transpose(j.get<Matrix>()); }

class LayoutCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = test::make_scratch_dir("homap-layout-cli");
    ASSERT_EQ(test::run_cli("example --out " + dir_.string() + " -q", dir_).exit_code, 0);
    ASSERT_EQ(run("infer " + file("A.obj") + " " + file("B.obj") + " --vtpm " + file("twist.vtpm") + " -o " +
                  file("result.json") + " -q")
                  .exit_code,
              0);
    const Surface a = read_surface(file("A.obj"));
    std::ofstream(file("layout.txt")) << loop_layout(read_json(dir_ / "result.json"), a, 0);
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }
  static std::string file(const std::string& name) { return (dir_ / name).string(); }
  static test::CliRun run(const std::string& args) { return test::run_cli(args, dir_); }
  static std::string layout(const std::string& layout_file, const std::string& extra) {
    return "layout " + file("result.json") + " " + file("A.obj") + " " + file("B.obj") + " " + layout_file + " " +
           extra;
  }
  static inline fs::path dir_;
};

TEST_F(LayoutCli, WritesPathsOnTheRefinedMeshesWithTheImageClasses) {
  const auto r = run(layout(file("layout.txt"), "--vtpm " + file("twist.vtpm") + " -o " + file("out") + " --report " +
                            file("layout.html")));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* name : {"a_refined.obj", "b_refined.obj", "paths_a.txt", "paths_b.txt", "layout_a.obj",
                           "layout_b.obj", "layout_a.ply", "layout_b.ply", "layout.json"})
    EXPECT_TRUE(fs::exists(dir_ / "out" / name)) << name;
  const auto summary = read_json(dir_ / "out" / "layout.json");
  EXPECT_EQ(summary["format"], "homap-layout");
  EXPECT_TRUE(summary["classes_match"].get<bool>());
  const Matrix m = as_matrix(read_json(dir_ / "result.json")["homology_map"]);
  const Matrix classes_a = from_columns(summary["classes_a"]);
  EXPECT_EQ(from_columns(summary["classes_b"]), test::product(m, classes_a));
  ASSERT_EQ(summary["cycles"].size(), 2u);  // 5 edges, 4 nodes
  // The path files: one vertex sequence per edge on the refined mesh, consecutive vertices adjacent, ending at
  // the nodes listed in layout.json.
  for (const char* side : {"a", "b"}) {
    SCOPED_TRACE(side);
    const Surface s = read_surface(file(std::string("out/") + side + "_refined.obj"));
    EXPECT_EQ(s.genus(), 2);
    std::ifstream in(file(std::string("out/paths_") + side + ".txt"));
    std::vector<std::vector<Index>> paths;
    for (std::string line; std::getline(in, line);) {
      if (line.empty() || line[0] == '#') continue;
      std::istringstream words(line);
      paths.emplace_back(std::istream_iterator<Index>(words), std::istream_iterator<Index>());
    }
    ASSERT_EQ(paths.size(), 5u);
    const auto nodes = summary[std::string("nodes_") + side].get<std::vector<Index>>();
    const int from[5] = {0, 1, 2, 3, 1}, to[5] = {1, 2, 0, 0, 3};
    for (int k = 0; k < 5; ++k) {
      EXPECT_EQ(paths[k].front(), nodes[from[k]]);
      EXPECT_EQ(paths[k].back(), nodes[to[k]]);
      for (std::size_t i = 0; i + 1 < paths[k].size(); ++i) EXPECT_GE(s.find_halfedge(paths[k][i], paths[k][i + 1]), 0);
    }
    // The PLY polylines: the paths' vertices in order (float positions), n - 1 edges per path of n vertices.
    const std::string ply = file(std::string("out/layout_") + side + ".ply");
    const MeshArrays polylines = read_mesh_arrays(ply);
    std::size_t points = 0, edges = 0, row = 0;
    for (const auto& path : paths) {
      points += path.size(), edges += path.size() - 1;
      for (Index v : path) {
        ASSERT_LT(row, std::size_t(polylines.V.rows()));
        EXPECT_LT((polylines.V.row(Index(row++)).transpose() - s.position(v)).norm(), 1e-5 * s.bounding_box_diagonal());
      }
    }
    EXPECT_EQ(std::size_t(polylines.V.rows()), points);
    const std::string data = test::read_text(ply);
    EXPECT_NE(data.substr(0, data.find("end_header")).find("element edge " + std::to_string(edges) + "\n"),
              std::string::npos);
    // The report: one open curve per layout edge, through as many points as the path has, the nodes marked.
    const nlohmann::json meta = test::report_meta(dir_ / "layout.html");
    const nlohmann::json& curves = meta["curves"][0];
    EXPECT_FALSE(curves["closed"].get<bool>());
    ASSERT_EQ(curves[side]["lengths"].size(), paths.size());
    for (std::size_t k = 0; k < paths.size(); ++k) EXPECT_EQ(curves[side]["lengths"][k], paths[k].size());
    EXPECT_EQ(curves[side]["mark_count"], nodes.size());
  }
  // The polylines: one `l` element per edge.
  const std::string obj = test::read_text(dir_ / "out" / "layout_b.obj");
  std::size_t lines = 0;
  for (std::size_t p = 0; (p = obj.find("\nl ", p)) != std::string::npos; ++p) ++lines;
  EXPECT_EQ(lines, 5u);
}

TEST_F(LayoutCli, DoubleTorusTwistAgainstIdentityAndWithoutTheConstraint) {
  HOMAP_REQUIRE_SHARED(vtpm, "reference/double_torus_round_iso_on_blocky_handle_twist.vtpm");
  const std::string a = test::shared_data("reference/double_torus_round_iso.obj");
  const std::string b = test::shared_data("reference/double_torus_blocky.obj");
  const auto map = [](const std::string& m) {
    return test::shared_data("reference/double_torus_round_iso_on_blocky_" + m + ".vtpm");
  };
  for (const char* m : {"handle_twist", "id"})
    ASSERT_EQ(run("infer " + a + " " + b + " --vtpm " + map(m) + " -o " + file(std::string("dt_") + m + ".json") + " -q")
                  .exit_code,
              0);
  const Matrix m_twist = as_matrix(read_json(dir_ / "dt_handle_twist.json")["homology_map"]);
  const Matrix m_id = as_matrix(read_json(dir_ / "dt_id.json")["homology_map"]);
  int k = 0;
  while (k < 4 && test::transpose(m_twist)[std::size_t(k)] == test::transpose(m_id)[std::size_t(k)]) ++k;
  ASSERT_LT(k, 4);
  std::ofstream(file("dt_layout.txt")) << loop_layout(read_json(dir_ / "dt_handle_twist.json"), read_surface(a), k);
  const auto lay = [&](const char* m, const std::string& extra) {
    return "layout " + file(std::string("dt_") + m + ".json") + " " + a + " " + b + " " + file("dt_layout.txt") +
           " --vtpm " + map(m) + " -q " + extra;
  };
  ASSERT_EQ(run(lay("handle_twist", "-o " + file("dt_twist"))).exit_code, 0);
  ASSERT_EQ(run(lay("id", "-o " + file("dt_id"))).exit_code, 0);
  ASSERT_EQ(run(lay("handle_twist", "--no-homology-constraint -o " + file("dt_plain"))).exit_code, 0);
  const auto twist = read_json(dir_ / "dt_twist" / "layout.json"), id = read_json(dir_ / "dt_id" / "layout.json"),
             plain = read_json(dir_ / "dt_plain" / "layout.json");
  const Matrix classes_a = from_columns(twist["classes_a"]);
  EXPECT_EQ(from_columns(id["classes_a"]), classes_a);
  EXPECT_EQ(from_columns(twist["classes_b"]), test::product(m_twist, classes_a));
  EXPECT_EQ(from_columns(id["classes_b"]), test::product(m_id, classes_a));
  EXPECT_NE(from_columns(twist["classes_b"]), from_columns(id["classes_b"]));
  EXPECT_FALSE(plain["classes_match"].get<bool>());
  EXPECT_NE(from_columns(plain["classes_b"]), test::product(m_twist, classes_a));
}

TEST_F(LayoutCli, BadInputExitsTwoAndLeavesNothing) {
  const Surface torus = test::grid_torus(12, 6);
  write_mesh(file("torus.obj"), torus.V(), torus.F());
  const std::string text = test::read_text(dir_ / "layout.txt");
  // Crossing given paths: a second copy of edge 0's path between nodes 0 and 1.
  const std::size_t at = text.find("edge 0 1");
  std::ofstream(file("crossing.txt")) << text << text.substr(at, text.find('\n', at) - at + 1);
  std::ofstream(file("unknown.txt")) << "node 0\nnode 99999999\nedge 0 1\n";
  std::ofstream(file("repeated.txt")) << "node 0\nnode 5\nnode 0\nedge 0 1\n";
  std::ofstream(file("self.txt")) << "node 0\nnode 5\nedge 1 1\n";
  std::ofstream(file("nodes_b.txt")) << "1\n2\n";
  struct Case {
    std::string args, message;
  };
  const std::string bad = " -o " + file("bad");
  const std::vector<Case> cases = {
      {"layout " + file("result.json") + " " + file("A.obj") + " " + file("torus.obj") + " " + file("layout.txt") + bad,
       "genus mismatch"},
      {"layout " + file("result.json") + " " + file("B.obj") + " " + file("A.obj") + " " + file("layout.txt") + bad,
       "the result was computed for a mesh A with"},
      {layout(file("crossing.txt"), bad), "crossing.txt:11: edge 5 (nodes 0–1): the given paths share the edge"},
      {layout(file("unknown.txt"), bad), "unknown.txt:2: vertex 99999999 is out of range"},
      {layout(file("repeated.txt"), bad), "repeated.txt:3: vertex 0 is already node 0 (line 1)"},
      {layout(file("self.txt"), bad), "self.txt:3: edge from node 1 to itself"},
      {layout(file("layout.txt"), "--nodes-b " + file("nodes_b.txt") + bad), "2 vertices for the layout's 4 nodes"},
      {layout(file("layout.txt"), "--nodes-b " + file("nodes_b.txt") + " --vtpm " + file("twist.vtpm") + bad),
       "not both"},
      {layout(file("missing.txt"), bad), "missing.txt"},
      {layout(file("layout.txt"), "-o " + file("A.obj")), "directory"},
      {layout(file("layout.txt"), "--vtpm " + file("twist.vtpm") + " --report " + file("no_such_dir/r.html") + bad),
       "no_such_dir"},
      {layout(file("layout.txt"), "--vtpm " + file("twist.vtpm") + " --report " + file("A.obj") + bad), "A.obj"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.args);
    const auto r = run(c.args);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir_ / "bad"));
  }
  // A search budget too small for the constrained closing edges: exit 3, the option named, nothing left behind.
  const auto r = run(layout(file("layout.txt"), "--vtpm " + file("twist.vtpm") + " --max-states 20" + bad));
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find("--max-states"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "bad"));
}

}  // namespace
}  // namespace homap
