// The report of a layout transfer (homap layout --report): the layout's paths and nodes on both original
// surfaces (edge k in palette color k on A and on B), over the result's usual panel.
#include <filesystem>

#include "homap/report.h"

namespace homap {
namespace {

/// A side's paths as open curves on the original surface (every refined vertex lies on an original face).
ReportCurveSide layout_paths_on_original(const LayoutSide& side) {
  ReportCurveSide out;
  for (const auto& path : side.paths) {
    std::vector<SurfacePoint> curve;
    for (Index v : path) curve.push_back(side.mesh.original_point_of_vertex(v));
    out.curves.push_back(std::move(curve));
  }
  for (Index v : side.nodes) out.marks.push_back(side.mesh.original_point_of_vertex(v));
  return out;
}

}  // namespace

ReportInputs layout_report(const StoredResult& result, const Surface& a, const Surface& b, const LayoutTransfer& t,
                           const nlohmann::json& summary) {
  ReportInputs in = stored_result_report(result, a, b, false);
  const auto file_name = [](const Surface& s) { return std::filesystem::path(s.source()).filename().string(); };
  in.title = "homap layout: " + file_name(a) + " \u2192 " + file_name(b);
  in.cycles_visible = false;  // the layout's edges use the same palette
  in.curves.push_back({"layout edges (edge k: color k on A and B; nodes marked)", false,
                       layout_paths_on_original(t.a), layout_paths_on_original(t.b)});
  in.sections.emplace_back("Layout", summary);
  return in;
}

}  // namespace homap
