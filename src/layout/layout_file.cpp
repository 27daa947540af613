// Layout files (docs/layout.md): `node V` and `edge I J [V0 ... Vk]` lines; the nodes on B, one vertex a line.
#include <fmt/format.h>

#include <unordered_map>

#include "homap/layout.h"
#include "io/text.h"

namespace homap {
namespace {

using io_detail::fail;

/// The line without its comment, split into tokens.
std::vector<std::string_view> tokens_of(std::string_view line) {
  const std::size_t hash = line.find('#');
  if (hash != std::string_view::npos) line = line.substr(0, hash);
  io_detail::Tokens tokens(line);
  std::vector<std::string_view> out;
  std::string_view token;
  while (tokens.next(token)) out.push_back(token);
  return out;
}

long long integer(std::string_view token, const std::string& path, long line, const char* what, long long count,
                  const char* range) {
  long long v = 0;
  if (!io_detail::parse_integer(token, v)) fail(path, line, fmt::format("{} {} is not an integer", what, io_detail::quoted(token)));
  if (v < 0 || v >= count) fail(path, line, fmt::format("{} {} is out of range ({})", what, v, range));
  return v;
}

}  // namespace

Layout read_layout(const std::string& path, const Surface& a) {
  const std::string contents = io_detail::read_file_contents(path);
  io_detail::LineCursor lines(io_detail::skip_byte_order_mark(contents));
  Layout layout;
  layout.source = path;
  std::unordered_map<Index, int> node_of_vertex;
  const std::string vertices_of_a = fmt::format("{} has {} vertices", a.source(), a.num_vertices());
  std::string_view line;
  while (lines.next(line)) {
    const long n = lines.line_number();
    const std::vector<std::string_view> t = tokens_of(line);
    if (t.empty()) continue;
    if (t[0] == "node") {
      if (t.size() != 2) fail(path, n, "expected `node VERTEX`");
      const Index v = Index(integer(t[1], path, n, "vertex", a.num_vertices(), vertices_of_a.c_str()));
      const auto [it, inserted] = node_of_vertex.emplace(v, int(layout.nodes.size()));
      if (!inserted)
        fail(path, n, fmt::format("vertex {} is already node {} (line {})", v, it->second,
                                  layout.node_lines[std::size_t(it->second)]));
      layout.nodes.push_back(v);
      layout.node_lines.push_back(int(n));
    } else if (t[0] == "edge") {
      if (t.size() < 3) fail(path, n, "expected `edge NODE NODE [VERTEX ...]`");
      const std::string nodes = fmt::format("{} nodes defined above", layout.nodes.size());
      LayoutEdge edge;
      edge.from = int(integer(t[1], path, n, "node", Index(layout.nodes.size()), nodes.c_str()));
      edge.to = int(integer(t[2], path, n, "node", Index(layout.nodes.size()), nodes.c_str()));
      edge.line = int(n);
      if (edge.from == edge.to) fail(path, n, fmt::format("edge from node {} to itself", edge.from));
      for (std::size_t i = 3; i < t.size(); ++i)
        edge.path.push_back(Index(integer(t[i], path, n, "vertex", a.num_vertices(), vertices_of_a.c_str())));
      if (!edge.path.empty()) {
        const Index first = layout.nodes[std::size_t(edge.from)], last = layout.nodes[std::size_t(edge.to)];
        if (edge.path.size() < 2 || edge.path.front() != first || edge.path.back() != last)
          fail(path, n, fmt::format("the path must run from node {}'s vertex {} to node {}'s vertex {}", edge.from,
                                    first, edge.to, last));
        for (std::size_t i = 0; i + 1 < edge.path.size(); ++i)
          if (a.find_halfedge(edge.path[i], edge.path[i + 1]) < 0)
            fail(path, n, fmt::format("the path is not a path of edges of A: vertices {} and {} are not adjacent in {}",
                                      edge.path[i], edge.path[i + 1], a.source()));
      }
      layout.edges.push_back(std::move(edge));
    } else {
      fail(path, n, fmt::format("unknown statement {} (expected `node` or `edge`)", io_detail::quoted(t[0])));
    }
  }
  if (layout.nodes.empty()) throw InputError(path + ": no nodes");
  if (layout.edges.empty()) throw InputError(path + ": no edges");
  return layout;
}

std::vector<Index> read_layout_nodes(const std::string& path, const Surface& b, std::size_t count) {
  const std::string contents = io_detail::read_file_contents(path);
  io_detail::LineCursor lines(io_detail::skip_byte_order_mark(contents));
  std::vector<Index> nodes;
  std::unordered_map<Index, long> line_of;
  const std::string range = fmt::format("{} has {} vertices", b.source(), b.num_vertices());
  std::string_view line;
  while (lines.next(line)) {
    const long n = lines.line_number();
    const std::vector<std::string_view> t = tokens_of(line);
    if (t.empty()) continue;
    if (t.size() != 1) fail(path, n, "expected one vertex of B per line");
    const Index v = Index(integer(t[0], path, n, "vertex", b.num_vertices(), range.c_str()));
    const auto [it, inserted] = line_of.emplace(v, n);
    if (!inserted) fail(path, n, fmt::format("vertex {} is already node {}'s (line {})", v,
                                             std::find(nodes.begin(), nodes.end(), v) - nodes.begin(), it->second));
    nodes.push_back(v);
  }
  if (nodes.size() != count)
    throw InputError(fmt::format("{}: {} vertices for the layout's {} nodes", path, nodes.size(), count));
  return nodes;
}

}  // namespace homap
