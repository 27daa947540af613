// The report of a layout transfer (homap layout --report): the layout's paths and nodes on both original
// surfaces (edge k in palette color k on A and on B), over the result's usual panel.
#include <filesystem>

#include "homap/report.h"
#include "report/overlays.h"

namespace homap {

ReportInputs layout_report(const StoredResult& result, const Surface& a, const Surface& b, const LayoutTransfer& t,
                           const nlohmann::json& summary) {
  ReportInputs in = stored_result_report(result, a, b, false);
  const auto file_name = [](const Surface& s) { return std::filesystem::path(s.source()).filename().string(); };
  in.title = "homap layout: " + file_name(a) + " \u2192 " + file_name(b);
  in.cycles_visible = false;  // the layout's edges use the same palette
  in.curves.push_back({"layout edges (edge k: color k on A and B; nodes marked)", false,
                       report_detail::curves_on_original(t.a.mesh, t.a.paths, t.a.nodes),
                       report_detail::curves_on_original(t.b.mesh, t.b.paths, t.b.nodes)});
  in.sections.emplace_back("Layout", summary);
  return in;
}

}  // namespace homap
