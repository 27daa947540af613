#pragma once
// Names of layout elements in messages: "<file>:<line>: edge k (nodes i–j)".
#include <fmt/format.h>

#include <string>

#include "homap/layout.h"

namespace homap::layout_detail {

inline std::string edge_name(const Layout& layout, int k) {
  const LayoutEdge& e = layout.edges[std::size_t(k)];
  const std::string where = e.line > 0 ? fmt::format("{}:{}: ", layout.source, e.line) : layout.source + ": ";
  return fmt::format("{}edge {} (nodes {}–{})", where, k, e.from, e.to);
}

inline std::string node_name(const Layout& layout, std::size_t i) {
  return i < layout.node_lines.size() && layout.node_lines[i] > 0
             ? fmt::format("{}:{}", layout.source, layout.node_lines[i])
             : layout.source;
}

}  // namespace homap::layout_detail
