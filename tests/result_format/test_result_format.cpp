// result_format.h: write -> read round trips of result.json and the solve output keep every field; readers
// reject other formats, newer versions, missing keys and wrong shapes with messages naming source and key.
#include <gtest/gtest.h>

#include <functional>
#include <nlohmann/json.hpp>

#include "homap/error.h"
#include "homap/generate.h"
#include "homap/infer.h"
#include "homap/maps.h"
#include "homap/result_format.h"
#include "homap/testing.h"
#include "test_meshes.h"

namespace homap {
namespace {

using nlohmann::json;

/// Throws InputError whose message contains every fragment.
void expect_error(const std::function<void()>& f, const std::vector<std::string>& fragments) {
  try {
    f();
    ADD_FAILURE() << "no InputError; expected " << fragments[0];
  } catch (const InputError& e) {
    for (const std::string& s : fragments) EXPECT_NE(std::string(e.what()).find(s), std::string::npos) << e.what();
  }
}

struct Inferred {
  Surface torus = test::grid_torus(12, 8);
  InferResult result;
  std::string text;
  Inferred() {
    std::vector<SurfacePoint> image;  // a shift along the grid: a degree-one map, homology map I
    for (Index v = 0; v < torus.num_vertices(); ++v) image.push_back(vertex_point(torus, (v + 8) % torus.num_vertices()));
    const auto map = make_correspondence_map(torus, torus, vertex_correspondences(torus, image), "v2v");
    result = infer_homology_map(torus, torus, *map);
    text = result_json(result, torus, torus);
  }
};

const Inferred& inferred() {
  static const Inferred fx;
  return fx;
}

std::vector<std::vector<Index>> vertex_loops(const Surface& s, const HomologyBasis& basis) {
  std::vector<std::vector<Index>> out;
  for (const Loop& l : basis.loops) out.push_back(loop_vertices(s, l));
  return out;
}

TEST(ResultFormat, ResultRoundTripKeepsEveryField) {
  const Inferred& fx = inferred();
  const json written = json::parse(fx.text);
  EXPECT_EQ(written["format"], "homap-result");
  EXPECT_EQ(written["version"], kFormatVersion);
  const StoredResult back = parse_result(parse_json(fx.text, "r.json"), "r.json", fx.torus, fx.torus);
  EXPECT_EQ(back.source, "r.json");
  EXPECT_EQ(back.json, written);  // every key, as written
  EXPECT_EQ(back.genus, 1);
  EXPECT_EQ(back.homology_map, fx.result.matching.homology_map);
  ASSERT_TRUE(back.cohomology_map);
  EXPECT_EQ(*back.cohomology_map, fx.result.matching.cohomology_map);
  EXPECT_EQ(back.basis_a, vertex_loops(fx.torus, fx.result.basis_a));
  EXPECT_EQ(back.basis_b, vertex_loops(fx.torus, fx.result.basis_b));
  EXPECT_EQ(back.orientation, fx.result.orientation.orientation);
  // Numbers survive the text exactly.
  EXPECT_EQ(written["objective"].get<double>(), fx.result.matching.objective);
  EXPECT_EQ(written["solver"]["nodes"].get<long long>(), fx.result.matching.nodes);
  for (Index i = 0; i < 2; ++i)
    for (Index j = 0; j < 2; ++j)
      EXPECT_EQ(written["unconstrained_cohomology_map"][i][j].get<double>(), fx.result.problem.target(i, j));
  // Writing what was read gives the same text.
  EXPECT_EQ(back.json.dump(1) + "\n", fx.text);
}

TEST(ResultFormat, ResultsWithoutVersionAreRead) {
  json doc = json::parse(inferred().text);
  doc.erase("format");
  doc.erase("version");
  doc.erase("cohomology_map");
  doc.erase("orientation");
  const StoredResult back = parse_result(doc, "old.json");
  EXPECT_FALSE(back.cohomology_map);
  EXPECT_EQ(back.orientation, Orientation::Preserving);
}

TEST(ResultFormat, ResultReaderRejectsWithFileAndKey) {
  const json good = json::parse(inferred().text);
  const auto with = [&](const std::function<void(json&)>& edit) {
    json doc = good;
    edit(doc);
    return doc;
  };
  const auto rejects = [&](const json& doc, const std::vector<std::string>& fragments) {
    expect_error([&] { parse_result(doc, "r.json"); }, fragments);
  };
  rejects(with([](json& d) { d["version"] = 2; }), {"r.json: key 'version'", "version 2", "newer"});
  rejects(with([](json& d) { d["version"] = "1"; }), {"r.json: key 'version'", "positive integer"});
  rejects(with([](json& d) { d["format"] = "homap-solve"; }), {"r.json: key 'format'", "homap-result", "homap-solve"});
  rejects(with([](json& d) { d.erase("version"); }), {"r.json: key 'version' is missing"});
  rejects(with([](json& d) { d.erase("basis_b"); }), {"r.json: not a homap result: key 'basis_b' is missing"});
  rejects(with([](json& d) { d.erase("genus"), d.erase("homology_map"); }),
          {"r.json: not a homap result: keys 'genus', 'homology_map' are missing"});
  rejects(with([](json& d) { d["homology_map"] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}; }),
          {"r.json: key 'homology_map'", "2 x 2 matrix"});
  rejects(with([](json& d) { d["cohomology_map"][1][1] = 1.5; }), {"key 'cohomology_map'", "(1, 1) is not an integer"});
  rejects(with([](json& d) { d["homology_map"][0][0] = 1e12; }), {"key 'homology_map'", "(0, 0)"});
  rejects(with([](json& d) { d["homology_map"][0][0] = 4294967296ll; }), {"key 'homology_map'", "32-bit"});
  rejects(with([](json& d) { d["period_matrix"][0][1] = "x"; }), {"key 'period_matrix'", "finite number"});
  rejects(with([](json& d) { d["runner_up"] = {{"cohomology_map", {{1, 0}, {0, 1}}}, {"objective", 1.0},
                                               {"homology_map", {{1}}}}; }),
          {"key 'runner_up'.homology_map", "2 x 2"});
  rejects(with([](json& d) { d["runner_up"] = {{"cohomology_map", {{1, 0}, {0, 1}}}, {"objective", 1.0},
                                               {"differing_columns", {0, 2}}}; }),
          {"key 'runner_up'.differing_columns", "item 1 = 2"});
  rejects(with([](json& d) { d["uninformative_columns"] = {-1}; }), {"key 'uninformative_columns'"});
  rejects(with([](json& d) { d["orientation"] = "mirrored"; }), {"key 'orientation'", "mirrored"});
  rejects(with([](json& d) { d["orientation_evidence"]["other_cohomology_map"] = {{1}}; }),
          {"key 'orientation_evidence'.other_cohomology_map"});
  rejects(with([](json& d) { d["solver"]["gram"] = {{1.0}}; }), {"key 'solver'.gram", "2 x 2"});
  rejects(with([](json& d) { d["basis_a"][0][0] = "v"; }), {"key 'basis_a' loop 0 position 0", "not a vertex index"});
  rejects(json::array(), {"r.json: expected a JSON object"});
}

TEST(ResultFormat, ResultMustFitTheMeshes) {
  const Inferred& fx = inferred();
  const Surface bigger = test::grid_torus(14, 8), small = test::grid_torus(4, 3);
  // The recorded mesh sizes name the mismatch first.
  expect_error([&] { parse_result(parse_json(fx.text, "r.json"), "r.json", fx.torus, bigger); },
               {"r.json: key 'meshes': the result was computed for a mesh B with 96 vertices and 192 faces",
                "grid_torus has 112 vertices and 224 faces"});
  expect_error([&] { parse_result(parse_json(fx.text, "r.json"), "r.json", small, fx.torus); },
               {"mesh A with 96 vertices", "has 12 vertices and 24 faces"});
  // Without them (results written before the key existed) the basis loops still must fit.
  nlohmann::json old = parse_json(fx.text, "r.json");
  old.erase("meshes");
  expect_error([&] { parse_result(old, "r.json", fx.torus, bigger); }, {"r.json: key 'basis_b' loop"});
  expect_error([&] { parse_result(old, "r.json", small, fx.torus); }, {"r.json: key 'basis_a' loop", "is not a vertex of"});
  nlohmann::json bad = parse_json(fx.text, "r.json");
  bad["meshes"]["a"]["faces"] = "many";
  expect_error([&] { parse_result(bad, "r.json", fx.torus, fx.torus); }, {"r.json: key 'meshes': expected"});
  EXPECT_NO_THROW(parse_result(parse_json(fx.text, "r.json"), "r.json", fx.torus, fx.torus));
  GenerateOptions o;
  o.genus = 2;
  o.target_vertices = 600;
  const Surface two = generate_surface(o);
  expect_error([&] { parse_result(parse_json(fx.text, "r.json"), "r.json", fx.torus, two); }, {"r.json: genus 1 but B", "genus 2"});
}

TEST(ResultFormat, JsonTextErrorsNameTheSource) {
  expect_error([] { parse_json("{\"genus\": ", "broken.json"); }, {"broken.json: invalid JSON"});
  expect_error([] { parse_json(std::string(100000, '[') + std::string(100000, ']'), "deep.json"); },
               {"deep.json: invalid JSON: nested deeper than 64 levels"});
  expect_error([] { read_result("/nonexistent/r.json"); }, {"/nonexistent/r.json"});
  EXPECT_EQ(parse_json(std::string(64, '[') + std::string(64, ']'), "ok.json").size(), 1u);
}

MatchingResult solved() {
  const PlantedMatching inst = benchmark_matching_instance(2, 0.5, 1);
  MatchingOptions options;
  options.threads = 1;
  return solve_symplectic_matching(inst.problem, options);
}

TEST(SolveFormat, RoundTripKeepsEveryField) {
  const MatchingResult r = solved();
  ASSERT_TRUE(r.runner_up) << "the instance should have a runner-up within the gap";
  const std::string text = solve_json(r);
  const json doc = json::parse(text);
  EXPECT_EQ(doc["format"], "homap-solve");
  EXPECT_EQ(doc["version"], kFormatVersion);
  EXPECT_EQ(doc.size(), 14u);
  const MatchingResult back = parse_solve_output(doc, "s.json");
  EXPECT_EQ(back.cohomology_map, r.cohomology_map);
  EXPECT_EQ(back.homology_map, r.homology_map);
  EXPECT_EQ(back.objective, r.objective);
  EXPECT_EQ(back.lower_bound, r.lower_bound);
  EXPECT_EQ(back.status, r.status);
  EXPECT_EQ(back.nodes, r.nodes);
  EXPECT_EQ(*back.runner_up, *r.runner_up);
  EXPECT_EQ(*back.runner_up_homology_map, *r.runner_up_homology_map);
  EXPECT_EQ(back.runner_up_differing_columns, r.runner_up_differing_columns);
  EXPECT_EQ(back.runner_up_objective, r.runner_up_objective);
  EXPECT_EQ(back.runner_up_proven, r.runner_up_proven);
  EXPECT_EQ(back.unit, r.unit);
  EXPECT_EQ(back.uninformative_columns, r.uninformative_columns);
  EXPECT_EQ(back.seconds, r.seconds);
  EXPECT_EQ(solve_json(back), text);
}

TEST(SolveFormat, ReaderRejectsWithFileAndKey) {
  const json good = json::parse(solve_json(solved()));
  const auto rejects = [&](const std::function<void(json&)>& edit, const std::vector<std::string>& fragments) {
    json doc = good;
    edit(doc);
    expect_error([&] { parse_solve_output(doc, "s.json"); }, fragments);
  };
  rejects([](json& d) { d["version"] = 7; }, {"s.json: key 'version'", "newer"});
  rejects([](json& d) { d["format"] = "homap-result"; }, {"s.json: key 'format'", "homap-solve"});
  rejects([](json& d) { d.erase("nodes"); }, {"s.json: key 'nodes' is missing"});
  rejects([](json& d) { d["homology_map"].erase(0); }, {"s.json: key 'homology_map'", "4 x 4"});
  rejects([](json& d) { d["status"] = "done"; }, {"s.json: key 'status'", "done"});
  rejects([](json& d) { d["runner_up"].erase("differing_columns"); }, {"s.json: key 'runner_up'.differing_columns"});
  rejects([](json& d) { d["runner_up_proven"] = 1; }, {"s.json: key 'runner_up_proven'"});
  // Files written before the version: no format, version, runner_up_lower_bound, runner_up_proven, unit.
  json old = good;
  for (const char* key : {"format", "version", "runner_up_lower_bound", "runner_up_proven", "unit"}) old.erase(key);
  const MatchingResult back = parse_solve_output(old, "old.json");
  EXPECT_EQ(back.runner_up_objective, good["runner_up"]["objective"].get<double>());
  EXPECT_EQ(back.unit, 1);
}

TEST(SolveFormat, InstanceReaderNamesFileAndKey) {
  const PlantedMatching inst = benchmark_matching_instance(1, 0.1, 0);
  const auto matrix = [](const auto& m) {
    json rows = json::array();
    for (Index i = 0; i < m.rows(); ++i) {
      json row = json::array();
      for (Index j = 0; j < m.cols(); ++j) row.push_back(m(i, j));
      rows.push_back(row);
    }
    return rows;
  };
  json doc = {{"gram", matrix(inst.problem.gram)},
              {"target", matrix(inst.problem.target)},
              {"omega_a", matrix(inst.problem.omega_a)},
              {"omega_b", matrix(inst.problem.omega_b)}};
  const MatchingProblem p = parse_matching_problem(doc, "i.json");
  EXPECT_EQ(p.gram, inst.problem.gram);
  EXPECT_EQ(p.target, inst.problem.target);
  EXPECT_EQ(p.omega_a, inst.problem.omega_a);
  EXPECT_EQ(p.omega_b, inst.problem.omega_b);
  doc["omega_b"][0][1] = 0.5;
  expect_error([&] { parse_matching_problem(doc, "i.json"); }, {"i.json: \"omega_b\" entry (0, 1) is not an integer"});
  doc.erase("target");
  expect_error([&] { parse_matching_problem(doc, "i.json"); }, {"i.json: missing key \"target\""});
}

}  // namespace
}  // namespace homap
