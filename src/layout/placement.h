#pragma once
// Where the layout's nodes go on B (internal to the layout stage).
#include <vector>

#include "cut_graph/period_mesh.h"
#include "homap/layout.h"

namespace homap::layout_detail {

/// The node vertices on B per `options` (docs/layout.md), refining `pm` (still the unrefined B when called)
/// where two image points have the same nearest vertex. InputError for bad or coinciding nodes.
std::vector<Index> place_nodes(cut_detail::PeriodMesh& pm, const Surface& a, const Layout& layout,
                               const LayoutOptions& options);

}  // namespace homap::layout_detail
