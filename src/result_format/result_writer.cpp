// Writing result.json (docs/result-format.md lists every key written here).
#include "homap/result_format.h"

#include "result_format/json_values.h"

namespace homap {

using format_detail::json;
using format_detail::matrix_json;

namespace {

json basis_json(const Surface& s, const HomologyBasis& basis) {
  json loops = json::array();
  for (const Loop& loop : basis.loops) loops.push_back(loop_vertices(s, loop));
  return loops;
}

}  // namespace

std::string result_json(const InferResult& r, const Surface& a, const Surface& b) {
  json j;
  j["format"] = std::string(kResultFormat);
  j["version"] = kFormatVersion;
  j["genus"] = r.genus;
  // The meshes' sizes, so that a tool applying the result to other meshes is told so (docs/result-format.md).
  j["meshes"] = {{"a", {{"vertices", a.num_vertices()}, {"faces", a.num_faces()}}},
                 {"b", {{"vertices", b.num_vertices()}, {"faces", b.num_faces()}}}};
  j["homology_map"] = matrix_json(r.matching.homology_map);
  j["cohomology_map"] = matrix_json(r.matching.cohomology_map);
  j["intersection_form_a"] = matrix_json(r.basis_a.intersection_form);
  j["intersection_form_b"] = matrix_json(r.basis_b.intersection_form);
  j["basis_a"] = basis_json(a, r.basis_a);
  j["basis_b"] = basis_json(b, r.basis_b);
  j["unconstrained_cohomology_map"] = matrix_json(r.problem.target);
  j["period_matrix"] = matrix_json(r.period_matrix);
  j["objective"] = r.matching.objective;
  j["lower_bound"] = r.matching.lower_bound;
  j["residual_constant"] = r.residual_constant;
  j["status"] = to_string(r.matching.status);
  j["orientation"] = to_string(r.orientation.orientation);
  {
    const OrientationEvidence& e = r.orientation;
    j["orientation_evidence"] = {{"mode", to_string(e.mode)},
                                 {"decided", e.decided},
                                 {"margin", e.margin},
                                 {"other_objective", e.other_objective},
                                 {"other_lower_bound", e.other_lower_bound},
                                 {"other_proven", e.other_proven},
                                 {"form_sign", e.form_sign}};
    j["orientation_evidence"]["other_cohomology_map"] =
        e.other_cohomology_map ? matrix_json(*e.other_cohomology_map) : json(nullptr);
  }
  if (r.matching.runner_up)
    j["runner_up"] = {{"cohomology_map", matrix_json(*r.matching.runner_up)},
                      {"homology_map", matrix_json(*r.matching.runner_up_homology_map)},
                      {"objective", r.matching.runner_up_objective},
                      {"differing_columns", r.matching.runner_up_differing_columns}};
  else
    j["runner_up"] = nullptr;
  j["runner_up_lower_bound"] = r.matching.runner_up_objective;
  j["uninformative_columns"] = r.matching.uninformative_columns;
  {
    json columns = json::array();
    for (const ColumnConfidence& c : r.confidence.columns)
      columns.push_back({{"agreement", c.agreement}, {"fit", c.fit}, {"support", to_string(c.support)}});
    j["confidence"] = {{"support", to_string(r.confidence.support)},
                       {"margin", r.confidence.margin},
                       {"resamples", r.confidence.resamples},
                       {"target_spread", r.confidence.target_spread},
                       {"evidence", r.confidence.evidence},
                       {"columns", columns},
                       {"warnings", r.confidence.warnings}};
  }
  j["settings"] = {{"objective", to_string(r.objective)},
                   {"metric", to_string(r.metric)},
                   {"orientation", to_string(r.orientation.mode)},
                   {"modulus_weights", r.modulus_weights}};
  j["solver"] = {{"nodes", r.matching.nodes},
                 {"seconds", r.matching.seconds},
                 {"gram", matrix_json(r.problem.gram)}};
  j["map"] = {{"kind", r.map_stats.kind},
              {"samples", r.map_stats.samples},
              {"clamped", r.map_stats.clamped},
              {"filled", r.map_stats.filled},
              {"near_zero", r.map_stats.near_zero},
              {"smoothness", r.map_stats.smoothness},
              {"inlier_share", r.map_stats.inlier_share}};
  if (const auto& al = r.map_stats.alignment) {
    j["map"]["alignment"] = {{"model", al->model},
                             {"chosen", al->chosen_automatically ? "auto" : "user"},
                             {"rotation", matrix_json(al->rotation)},
                             {"translation", {al->translation.x(), al->translation.y(), al->translation.z()}},
                             {"scale", al->scale},
                             {"rms_residual", al->rms_residual},
                             {"rigid_rms", al->rigid_rms},
                             {"similarity_rms", al->similarity_rms}};
  }
  j["harmonic_residuals"] = {
      {"a", {{"closedness", r.harmonic_a.closedness_residual},
             {"coclosedness", r.harmonic_a.coclosedness_residual},
             {"duality", r.harmonic_a.duality_residual}}},
      {"b", {{"closedness", r.harmonic_b.closedness_residual},
             {"coclosedness", r.harmonic_b.coclosedness_residual},
             {"duality", r.harmonic_b.duality_residual}}}};
  j["timings"] = {{"load", r.timings.load},           {"basis", r.timings.basis},
                  {"harmonic", r.timings.harmonic},   {"transport", r.timings.transport},
                  {"solve", r.timings.solve},         {"confidence", r.timings.confidence},
                  {"total", r.timings.total}};
  return j.dump(1) + "\n";
}

}  // namespace homap
