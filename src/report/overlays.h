#pragma once
// What the report draws over the surfaces besides the result's cycles: curve sets (polylines with a color per
// curve and marked points), a carried checker texture, and extra panel sections (docs/report.md).
#include <nlohmann/json.hpp>

#include "homap/cut_graph.h"
#include "homap/report.h"
#include "report/blobs.h"

namespace homap::report_detail {

/// InputError naming the curve set / texture / section and the element that does not fit the surfaces.
void validate_overlays(const ReportInputs& in);
/// Palette entries the curves need (largest color index + 1; 0 without curves).
int curve_palette_size(const ReportInputs& in);
/// Adds the keys "curves", "texture", "cycles_visible", "sections" to `meta`, each only when present.
void add_overlays_meta(const ReportInputs& in, nlohmann::json& meta, Blobs& blobs);

/// Vertex sequences and marked vertices of a refined mesh as curves on its original surface (every refined
/// vertex lies on an original face).
ReportCurveSide curves_on_original(const RefinedSurface& mesh, const std::vector<std::vector<Index>>& curves,
                                   const std::vector<Index>& marks);

}  // namespace homap::report_detail
