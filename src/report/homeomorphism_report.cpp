// The report of a homeomorphism (homap homeomorphism --report): cut loops on both original surfaces and a
// checker on A carried to B by the map, over the result's usual panel.
#include <filesystem>

#include "homap/report.h"
#include "report/overlays.h"

namespace homap {
namespace {

MatrixX3d positions_on(const Surface& s, const std::vector<SurfacePoint>& points) {
  MatrixX3d p(Index(points.size()), 3);
  for (std::size_t i = 0; i < points.size(); ++i) p.row(Index(i)) = point_position(s, points[i]).transpose();
  return p;
}

}  // namespace

ReportInputs homeomorphism_report(const StoredResult& result, const Surface& a, const Surface& b,
                                  const Homeomorphism& h, const nlohmann::json& summary) {
  ReportInputs in = stored_result_report(result, a, b, false);
  const auto file_name = [](const Surface& s) { return std::filesystem::path(s.source()).filename().string(); };
  in.title = "homap homeomorphism: " + file_name(a) + " \u2192 " + file_name(b);
  in.cycles_visible = false;  // the cut loops use the same palette
  in.curves.push_back({"cut loops (loop k: color k on A and B)", true,
                       report_detail::curves_on_original(h.cut.a.mesh, h.cut.a.loops, {h.cut.a.root}),
                       report_detail::curves_on_original(h.cut.b.mesh, h.cut.b.loops, {h.cut.b.root})});
  in.texture.name = "checkerboard on A, carried to B by b_to_a";
  in.texture.pattern = checker_pattern(a.V());
  in.texture.coords_a = a.V();
  in.texture.coords_b = positions_on(a, h.b_to_a);
  in.sections.emplace_back("Homeomorphism", summary);
  return in;
}

std::vector<std::array<unsigned char, 3>> homeomorphism_checker_colors(const Surface& a, const Homeomorphism& h,
                                                                       bool a_side) {
  const CheckerPattern pattern = checker_pattern(a.V());
  const Surface& refined = (a_side ? h.cut.a : h.cut.b).mesh.surface;
  const MatrixX3d coords = a_side ? refined.V() : positions_on(a, refined_vertex_images(h, false));
  std::vector<std::array<unsigned char, 3>> colors(std::size_t(coords.rows()));
  for (Index v = 0; v < coords.rows(); ++v) colors[std::size_t(v)] = checker_color(pattern, coords.row(v).transpose());
  return colors;
}

}  // namespace homap
